"""Error messages name things as the caller did: the argument's name, the
index per axis of the array as passed, the real lower bound, the real shape."""

import math
import re

import numpy as np
import pytest

import graspq as gq

NAN = float("nan")
E = [0.0, 0.0, 1.0]
P = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])


def ring(m: int) -> gq.Grasp:
    a = 2 * math.pi * np.arange(m) / m
    p = np.stack([np.cos(a), np.sin(a), np.zeros(m)], axis=1)
    return gq.Grasp([gq.Contact.pcwf(p[i], -p[i], 0.5) for i in range(m)])


def raises(cls: type, message: str, call) -> None:
    with pytest.raises(cls) as e:
        call()
    assert str(e.value) == message


def test_one_contact_names_its_arguments_and_the_coordinate() -> None:
    raises(gq.NonFiniteError, "p[1] is not finite (got NaN)", lambda: gq.Contact.pcwf([0.1, NAN, 0], E, 0.5))
    raises(gq.NonFiniteError, "n[2] is not finite (got inf)", lambda: gq.Contact.fpc([0, 0, 0], [0, 0, math.inf]))
    raises(
        gq.NonFiniteError,
        "tangent[0] is not finite (got NaN)",
        lambda: gq.Contact.sfcl([0, 0, 0], E, 0.5, 0.1, tangent=[NAN, 1, 0]),
    )
    raises(gq.NonFiniteError, "p[0] is not finite (got -inf)", lambda: gq.Contact.pcwf([-math.inf, 0], [0, 1], 0.5))


def test_matrices_are_indexed_per_axis() -> None:
    K = np.eye(6)
    K[3, 5] = NAN
    raises(gq.NonFiniteError, "K[3, 5] is not finite (got NaN)", lambda: gq.principal_stiffness(K))
    T = np.zeros((6, 3))
    T[4, 2] = math.inf
    raises(gq.NonFiniteError, "ellipsoid[4, 2] is not finite (got inf)", lambda: ring(4).task_scale(ellipsoid=T))
    mesh = gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(1)
    raises(
        gq.NonFiniteError,
        "points[1, 0] is not finite (got NaN)",
        lambda: mesh.project([[0.0, 0, 0], [NAN, 0, 0]]),
    )
    v = mesh.vertices.copy()
    v[5, 2] = NAN
    raises(gq.NonFiniteError, "vertices[5, 2] is not finite (got NaN)", lambda: gq.Mesh(v, mesh.faces))
    f = mesh.faces.astype(np.float64)
    f[3, 1] = NAN
    raises(gq.NonFiniteError, "faces[3, 1] is not finite (got NaN)", lambda: gq.Mesh(mesh.vertices, f))


def test_counts_state_their_real_lower_bound() -> None:
    g = ring(4)
    raises(gq.OutOfRangeError, "cone_edges[0] must be >= 3 (got -1)", lambda: g.distance(cone_edges=-1))
    raises(gq.OutOfRangeError, "cone_edges[0] must be >= 3 (got 2)", lambda: g.distance(cone_edges=2))
    raises(
        gq.OutOfRangeError,
        "threads[0] must be >= 1 (got -1)",
        lambda: gq.distance_batch(P[None], -P[None], mu=0.5, threads=-1),
    )
    raises(
        gq.OutOfRangeError,
        "samples[0] must be >= 1 (got -2)",
        lambda: gq.robust_quality_batch(P[None], -P[None], mu=0.5, samples=-2),
    )
    raises(gq.OutOfRangeError, "cone_edges[0] must be >= 3 (got -1000000000000000000000000000000)", lambda: g.distance(cone_edges=-(10**30)))


def test_to_mesh_below_its_minimum_raises_instead_of_clamping() -> None:
    for r in (-1, 0, 1, 2):
        raises(gq.OutOfRangeError, f"resolution[0] must be >= 3 (got {r})", lambda: gq.Sphere([0, 0, 0], 1.0).to_mesh(r))
    raises(gq.OutOfRangeError, "resolution[0] must be >= 1 (got 0)", lambda: gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(0))
    assert len(gq.Sphere([0, 0, 0], 1.0).to_mesh(3).faces) == 2 * 3 * 6 - 2 * 6  # 3 bands, 6 around
    assert len(gq.Box([0, 0, 0], [1, 1, 1]).to_mesh(1).faces) == 12


def test_a_coefficient_array_is_reported_with_its_real_shape() -> None:
    p = np.broadcast_to(P, (2, 4, 3))
    raises(
        gq.ShapeError,
        "mu has shape (5, 5), expected a scalar, (2,) or (2, 4)",
        lambda: gq.distance_batch(p, -p, mu=np.full((5, 5), 0.5)),
    )
    raises(
        gq.ShapeError,
        "mu_s has shape (2, 4, 1), expected a scalar, (2,) or (2, 4)",
        lambda: gq.distance_batch(p, -p, mu=0.5, contact="sfcl", mu_s=np.full((2, 4, 1), 0.1)),
    )
    # the accepted shapes still work
    assert gq.distance_batch(p, -p, mu=np.full((2, 4), 0.5)).shape == (2,)


def test_the_subset_enumeration_beyond_its_limit_is_a_resource_limit() -> None:
    u = [1.0, 0, 0, 0, 0, 0]
    assert ring(20).q_wm_enumerated(u) > -math.inf
    raises(
        gq.ResourceLimitError,
        "contacts = 21 exceeds the limit of 20: the enumeration of W_c^M would visit 2^21 - 1 = 2097151 subsets",
        lambda: ring(21).q_wm_enumerated(u),
    )


def test_a_mesh_of_another_format_is_an_unsupported_format(tmp_path) -> None:
    f = tmp_path / "x.ply"
    f.write_text("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")
    with pytest.raises(gq.ParseError) as e:
        gq.Mesh.load(f)
    assert str(e.value) == (
        f'cannot parse {f}: unsupported format ".ply": graspq reads .obj (Wavefront) and .stl (ASCII or binary); '
        'convert the mesh first (e.g. trimesh.load(path).export("mesh.stl"))'
    )


def test_a_grasp_says_how_many_contacts_its_form_needs() -> None:
    raises(gq.EmptyError, "contacts is empty: at least 2 needed", lambda: gq.Grasp([]))
    raises(gq.EmptyError, "contacts is empty: at least 1 needed", lambda: gq.Grasp([], length_scale=1.0))
    one = gq.Contact.pcwf([1.0, 0, 0], [-1.0, 0, 0], 0.5)
    with pytest.raises(gq.DegenerateError) as e:
        gq.Grasp([one])
    assert re.match(r"^contacts is degenerate: a single contact has no invariant torque scale", str(e.value))
    assert "at least 2 contacts at distinct points" in str(e.value)
    # the classic form takes one contact (never force closure)
    assert not gq.Grasp([one], length_scale=1.0).distance().force_closure
