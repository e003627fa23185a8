"""Python tests of the ZQ wrench-space distances (run from inside tests/python)."""

import math

import numpy as np
import pytest

import graspq as gq


def cuboid(s1: float, s2: float) -> gq.Grasp:
    x = [1.0, 0.0, 0.0]
    c = lambda p, n: gq.Contact.pcwf(p, n, 0.2, tangent=x)  # noqa: E731
    return gq.Grasp(
        [
            c([s1, 15.0, 0.0], [0.0, -1.0, 0.0]),
            c([s1, -15.0, 0.0], [0.0, 1.0, 0.0]),
            c([-s2, 0.0, 15.0], [0.0, 0.0, -1.0]),
            c([-s2, 0.0, -15.0], [0.0, 0.0, 1.0]),
        ]
    )


def sphere_batch(b: int, m: int, seed: int = 3):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(b, m, 3))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    return p, -p


def test_zq_example1_corner_values():
    g = cuboid(40.0, 40.0)
    d1, dm = g.distance("w1"), g.distance("wm")
    assert d1.force_closure and dm.force_closure
    assert abs(d1.d) < abs(dm.d)
    assert np.linalg.norm(d1.u) == pytest.approx(1.0, rel=1e-12)
    assert d1.d <= d1.bound and d1.gap == pytest.approx(d1.bound - d1.d)
    # the worst direction attains the value: q(u*) = d
    q, _ = g.objective(d1.u, "w1")
    assert q == pytest.approx(d1.d, rel=1e-12)
    # the gradient (eqs. 46-47) is the objective's, by central differences at a generic u
    u = np.random.default_rng(4).normal(size=6)
    for crit in ("w1", "wm"):
        _, grad = g.objective(u, crit)
        h = 1e-6
        fd = [(g.objective(u + h * e, crit)[0] - g.objective(u - h * e, crit)[0]) / (2 * h) for e in np.eye(6)]
        np.testing.assert_allclose(grad, fd, rtol=1e-6, atol=1e-6)
    # linearised 4-sided cones are inner approximations
    assert g.distance("w1", cone_edges=4).d > d1.d
    # invariant form: R is the mean distance to the centroid
    assert g.length_scale == pytest.approx(math.hypot(40.0, 15.0))


def test_om_identity_matches_enumeration():
    g = cuboid(10.0, 20.0)
    rng = np.random.default_rng(0)
    for _ in range(20):
        u = rng.normal(size=6)
        q, _ = g.objective(u, "wm")
        assert q == pytest.approx(g.q_wm_enumerated(u), rel=1e-12, abs=1e-12)


def test_frame_and_unit_invariance():
    p, n = sphere_batch(1, 5, seed=11)
    rot, _ = np.linalg.qr(np.random.default_rng(1).normal(size=(3, 3)))
    if np.linalg.det(rot) < 0:
        rot[:, 0] *= -1
    shift = np.array([3.0, -2.0, 0.5])
    base = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.5) for pi, ni in zip(p[0], n[0])])
    moved = gq.Grasp([gq.Contact.pcwf(rot @ pi + shift, rot @ ni, 0.5) for pi, ni in zip(p[0], n[0])])
    scaled = gq.Grasp([gq.Contact.pcwf(7.0 * pi, ni, 0.5) for pi, ni in zip(p[0], n[0])])
    for crit in ("w1", "wm"):
        a, b, c = base.distance(crit), moved.distance(crit), scaled.distance(crit)
        tol = a.gap + b.gap + 1e-8 * abs(a.d)
        assert abs(a.d - b.d) <= tol
        assert abs(7.0 * a.d - c.d) <= 7.0 * a.gap + c.gap + 1e-8 * abs(c.d)


def test_batch_matches_single_and_threads():
    p, n = sphere_batch(12, 4)
    d = gq.distance_batch(p, n, mu=0.5)
    assert d.shape == (12,)
    for k in range(12):
        g = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.5) for pi, ni in zip(p[k], n[k])])
        assert d[k] == g.distance("w1").d
    d2, u = gq.distance_batch(p, n, mu=0.5, criterion="wm", threads=2, return_u=True)
    assert u.shape == (12, 6) and u.flags["C_CONTIGUOUS"]
    np.testing.assert_allclose(np.linalg.norm(u, axis=1), 1.0, rtol=1e-12)
    np.testing.assert_array_equal(d2, gq.distance_batch(p, n, mu=0.5, criterion="wm", threads=1))
    # non-force-closure grasps: d1 == dM >= 0
    nfc = d >= 0
    np.testing.assert_allclose(d[nfc], d2[nfc], rtol=1e-9, atol=1e-12)
    # classic form with N = 8 linearised cones (GraspIt!'s epsilon is -d for force closure)
    lin = gq.distance_batch(p, n, mu=0.5, torque_origin=[0, 0, 0], length_scale=1.0, cone_edges=8)
    for k in range(12):
        g = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.5) for pi, ni in zip(p[k], n[k])], [0, 0, 0], 1.0)
        assert lin[k] == g.distance("w1", cone_edges=8).d
        # pyramids inside the cones: never more negative than the exact cones (same frame)
        assert lin[k] >= g.distance("w1").d - 1e-9 * abs(lin[k])


def test_planar_and_soft_fingers_and_classic_metrics():
    pts = [[math.cos(a), math.sin(a)] for a in (0.0, 2.1, 4.2)]
    g = gq.Grasp([gq.Contact.pcwf(p, [-p[0], -p[1]], 0.3) for p in pts])
    assert g.planar
    r = g.distance("w1")
    assert r.force_closure and np.linalg.norm(r.u) == pytest.approx(1.0, rel=1e-12)
    assert g.objective(r.u, "w1")[0] == pytest.approx(r.d, rel=1e-12)
    G = g.grasp_matrix()
    assert G.shape == (3, 6)  # a normal and a tangent column per contact
    # the normal force's wrench of contact 0 in the invariant form (eqs. 28-32): torques about
    # the centroid r0 (eq. 31), forces scaled by the mean distance R to it (eq. 32)
    P = np.array(pts)
    r0 = P.mean(axis=0)
    R = np.linalg.norm(P - r0, axis=1).mean()
    n0, d0 = -P[0], P[0] - r0
    np.testing.assert_allclose(G[:, 0], [R * n0[0], R * n0[1], d0[0] * n0[1] - d0[1] * n0[0]], atol=1e-12)
    assert g.length_scale == pytest.approx(R, rel=1e-12)
    np.testing.assert_allclose(g.torque_origin, r0, atol=1e-15)
    s = gq.Grasp(
        [
            gq.Contact.sfce([0, 0, 1], [0, 0, -1], 0.3, 0.1),
            gq.Contact.sfcl([0, 0, -1], [0, 0, 1], 0.3, 0.1),
        ]
    )
    G = s.grasp_matrix()
    assert G.shape == (6, 8)  # normal, two tangents and the spin per soft finger
    # the spin column is [0; n], not scaled by R (docs/design.md, soft fingers)
    np.testing.assert_allclose(G[:, 3], [0, 0, 0, 0, 0, -1], atol=1e-12)
    sv = np.linalg.svd(G, compute_uv=False)
    assert s.min_singular_value() == pytest.approx(sv.min(), rel=1e-9, abs=1e-12)
    assert s.isotropy() == pytest.approx(sv.min() / sv.max(), rel=1e-9, abs=1e-12)
    assert s.ellipsoid_volume() == pytest.approx(math.pi**3 / 6 * np.prod(sv), rel=1e-9, abs=1e-12)
    assert s.distance("wm").force_closure  # antipodal soft fingers: spin friction resists twist


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: gq.Contact.pcwf([math.nan, 0, 0], [0, 0, 1], 0.5), gq.NonFiniteError, "p[0] is not finite (got NaN)"),
        (lambda: gq.Contact.pcwf([0, 0, 0], [0, 0, 0], 0.5), gq.NotUnitError, "normals[0] has norm 0"),
        (lambda: gq.Contact.pcwf([0, 0, 0], [0, 0, 2], 0.5), gq.NotUnitError, "normals[0] has norm 2"),
        (lambda: gq.Contact.pcwf([0, 0, 0], [0, 0, 1], -0.5), gq.OutOfRangeError, "mu[0] must be >= 0 (got -0.5)"),
        (lambda: gq.Contact.sfcl([0, 0, 0], [0, 0, 1], 0.5, -1.0), gq.OutOfRangeError, "mu_s[0] must be >= 0 (got -1)"),
        (
            lambda: gq.Contact.pcwf([0, 0, 0], [0, 0, 1], 0.5, tangent=[0.6, 0, 0.8]),
            gq.NotOrthogonalError,
            "tangents[0] is not orthogonal to the normal",
        ),
        (
            lambda: gq.Grasp([gq.Contact.fpc([1, 1, 1], [0, 0, 1]), gq.Contact.fpc([1, 1, 1], [1, 0, 0])]),
            gq.DegenerateError,
            "contacts is degenerate",
        ),
        (lambda: gq.Grasp([]), gq.EmptyError, "contacts is empty: at least 2 needed"),
        (lambda: cuboid(0, 0).distance("w3"), gq.UnknownNameError, 'criterion "w3" is not known'),
        (lambda: gq.Contact.sfcl([0, 0], [0, 1], 0.5, 0.1), gq.UnknownNameError, "planar grasps have no soft fingers"),
        (
            lambda: gq.distance_batch(np.zeros((2, 3)), np.zeros((2, 3)), mu=0.5),
            gq.ShapeError,
            "points has shape (2, 3), expected (B, m, 3) or (B, m, 2)",
        ),
        (
            lambda: gq.distance_batch(*sphere_batch(2, 3), mu=0.5, threads=0),
            gq.OutOfRangeError,
            "threads[0] must be >= 1 (got 0)",
        ),
    ],
)
def test_errors(call, error, message):
    with pytest.raises(error) as e:
        call()
    assert message in str(e.value)
    # exactly that class: not a sibling kind
    assert type(e.value) is error


def test_enumeration_too_large():
    p, n = sphere_batch(1, 21, seed=5)
    g = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.5) for pi, ni in zip(p[0], n[0])])
    # a resource limit, as docs/limits.md says, not an input out of range
    with pytest.raises(gq.ResourceLimitError, match=r"^contacts = 21 exceeds the limit of 20"):
        g.q_wm_enumerated(np.ones(6))



def tetra_sphere_grasp() -> gq.Grasp:
    """Four PCwF contacts (mu = 0.5) at a regular tetrahedron's vertices on the unit sphere,
    normals inward: force closure."""
    v = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float) / math.sqrt(3)
    return gq.Grasp([gq.Contact.pcwf(p, -p, 0.5) for p in v])


def zq_example1() -> gq.Grasp:
    return cuboid(40.0, 40.0)


# The core polishes the exact-cone value after a loose search, so `d` does not depend on
# `tol` (ZQ Example 1's d(0, W_c^1) at tol = 1e-3 once missed by ~3e-4; that case led to the
# polish's Levenberg-Marquardt fallback).
@pytest.mark.parametrize(
    "make, crit",
    [
        (tetra_sphere_grasp, "w1"),
        (tetra_sphere_grasp, "wm"),
        (zq_example1, "wm"),
        (zq_example1, "w1"),
    ],
)
def test_loose_tol_same_value_wider_certificate(make, crit):
    g = make()
    audit, default, loose = g.distance(crit, tol=1e-10), g.distance(crit), g.distance(crit, tol=1e-3)
    assert audit.force_closure and default.force_closure and loose.force_closure
    # the certificate of width tol (the default's is 1e-4), and every interval holds the truth
    for r, width in ((audit, 1e-10), (default, 1e-4), (loose, 1e-3)):
        assert r.certified
        assert r.d <= r.bound and r.bound - r.d <= width * abs(r.d)
        assert r.gap == pytest.approx(r.bound - r.d)
        assert audit.d <= r.bound and r.d <= audit.bound
    # None is the core default; positional order (criterion, cone_edges, tol) is kept
    assert g.distance(crit, None, None).d == default.d
    assert g.distance(crit, None, 1e-3).d == loose.d
    # the value itself does not depend on tol
    assert loose.d == pytest.approx(audit.d, rel=1e-9, abs=0)
    assert default.d == pytest.approx(audit.d, rel=1e-9, abs=0)


def test_tol_in_batch_equals_per_grasp_calls():
    p, n = sphere_batch(12, 4)
    for crit in ("w1", "wm"):
        d, u = gq.distance_batch(p, n, mu=0.5, criterion=crit, return_u=True, tol=1e-3)
        for k in range(12):
            g = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.5) for pi, ni in zip(p[k], n[k])])
            r = g.distance(crit, tol=1e-3)
            assert d[k] == r.d
            np.testing.assert_array_equal(u[k], r.u)
            if r.force_closure and r.certified:
                assert r.bound - r.d <= 1e-3 * abs(r.d)
        # the default batch is the tol=None batch
        np.testing.assert_array_equal(
            gq.distance_batch(p, n, mu=0.5, criterion=crit), gq.distance_batch(p, n, mu=0.5, criterion=crit, tol=None)
        )


@pytest.mark.parametrize("bad", [0.0, -1.0, 1.0, 1.5, math.nan, math.inf])
def test_bad_tol_is_out_of_range_naming_tol(bad):
    g = tetra_sphere_grasp()
    p, n = sphere_batch(2, 4)
    for call in (
        lambda: g.distance("w1", tol=bad),
        lambda: g.distance("wm", cone_edges=8, tol=bad),
        lambda: gq.distance_batch(p, n, mu=0.5, tol=bad),
    ):
        with pytest.raises(gq.OutOfRangeError, match=r"tol\[0\] must be in \(0, 1\)"):
            call()


def test_return_u_decides_the_return_type():
    p, n = sphere_batch(3, 4)
    d = gq.distance_batch(p, n, mu=0.5)
    assert isinstance(d, np.ndarray) and d.shape == (3,)
    d2, u = gq.distance_batch(p, n, mu=0.5, return_u=True)
    np.testing.assert_array_equal(d2, d)
    for k in range(3):
        g = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.5) for pi, ni in zip(p[k], n[k])])
        assert g.objective(u[k], "w1")[0] == pytest.approx(d[k], rel=1e-9, abs=1e-12)


def test_names_are_parsed_in_any_case_by_the_core():
    g = cuboid(40.0, 40.0)
    assert g.distance("WM").d == g.distance("wm").d
    p, n = sphere_batch(2, 4)
    np.testing.assert_array_equal(gq.distance_batch(p, n, mu=0.5, contact="PCWF"), gq.distance_batch(p, n, mu=0.5))
    assert gq.Contact.sfce([0, 0, 1], [0, 0, -1], 0.3, 0.1).model == "sfce"
    assert gq.Contact.pcwf([1, 0], [-1, 0], 0.3).model == "pcwf"
