"""Meshes, primitives, scoring and grasp search from Python (graspq.mesh bindings)."""

import math

import numpy as np
import pytest

import graspq as gq


def box_mesh():
    return gq.Box([1.0, -2.0, 0.5], [40.0, 15.0, 15.0]).to_mesh(2)


def tetra():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int64)
    return v, f


def test_trimesh_style_arrays_and_mass_properties():
    v, f = tetra()
    m = gq.Mesh(v, f)  # trimesh's mesh.vertices (float64) and mesh.faces (int64)
    assert m.volume == pytest.approx(1 / 6)
    np.testing.assert_allclose(m.center_of_mass, [0.25, 0.25, 0.25], atol=1e-15)
    assert m.faces.dtype == np.int64
    np.testing.assert_array_equal(m.faces, f)
    # the hull of a tetrahedron is its four vertices
    np.testing.assert_array_equal(np.unique(m.hull_vertices, axis=0), np.unique(v, axis=0))
    b = box_mesh()
    np.testing.assert_allclose(b.center_of_mass, [1.0, -2.0, 0.5], atol=1e-10)
    assert b.max_radius == pytest.approx(math.sqrt(40**2 + 15**2 + 15**2))
    c, r = b.bounding_sphere
    assert r == pytest.approx(b.max_radius)
    np.testing.assert_allclose(c, [1.0, -2.0, 0.5], atol=1e-9)


def test_sampling_is_seeded_unit_inward_and_on_the_surface():
    m = gq.Sphere([0.0, 0.0, 0.0], 2.0).to_mesh(16)
    p, n = m.sample_contacts(300, seed=4)
    p2, n2 = m.sample_contacts(300, seed=4)
    np.testing.assert_array_equal(p, p2)
    np.testing.assert_array_equal(n, n2)
    assert not np.array_equal(p, m.sample_contacts(300, seed=5)[0])
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    assert np.all(np.einsum("ij,ij->i", n, -p) > 0)  # inward: towards the centre
    q, _ = m.project(p)
    np.testing.assert_allclose(q, p, atol=1e-9)


def test_projection_raycast_and_antipodal_pairs():
    m = box_mesh()
    q, n = m.project([[100.0, 1.0, 4.5]])
    np.testing.assert_allclose(q, [[41.0, 1.0, 4.5]], atol=1e-10)
    np.testing.assert_allclose(n, [[-1.0, 0.0, 0.0]], atol=1e-12)
    hit = m.cast_ray([200.0, 0.0, 1.0], [-1.0, 0.0, 0.0])
    assert hit is not None
    np.testing.assert_allclose(hit[0], [41.0, 0.0, 1.0], atol=1e-10)
    assert m.cast_ray([200.0, 0.0, 1.0], [1.0, 0.0, 0.0]) is None
    pts, nrm = m.sample_antipodal(50, 0.3, seed=2)
    assert pts.shape == (50, 2, 3)
    d = pts[:, 1] - pts[:, 0]
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    cmax = 1 / math.sqrt(1 + 0.3**2)
    assert np.all(np.einsum("ij,ij->i", nrm[:, 0], d) >= cmax - 1e-9)
    assert np.all(np.einsum("ij,ij->i", nrm[:, 1], -d) >= cmax - 1e-9)


def test_primitive_contact_frames():
    s1 = gq.Sphere([0.0, 0.0, -68.0], 100.0)
    a = 23 * math.pi / 50
    r, n, o, t = s1.contact([a, 0.0])
    np.testing.assert_allclose(r, [100 * math.cos(a), 0, 100 * math.sin(a) - 68], atol=1e-12)
    np.testing.assert_allclose(n, [-math.cos(a), 0, -math.sin(a)], atol=1e-12)
    np.testing.assert_allclose(np.cross(o, t), n, atol=1e-12)
    cyl = gq.Cylinder([0.0, 0.0, 0.0], (8.0, 10.0), (40.0, 120.0))
    r, n, o, t = cyl.contact([[80.0, 0.0], [80.0, math.pi / 2]])
    np.testing.assert_allclose(r, [[8, 80, 0], [0, 80, 10]], atol=1e-12)
    np.testing.assert_allclose(n, [[-1, 0, 0], [0, 0, -1]], atol=1e-12)
    assert isinstance(cyl, gq.Primitive)
    np.testing.assert_allclose(cyl.param_bounds, [[40, 120], [0, 2 * math.pi]])
    e = gq.Ellipsoid([0.0, 0.0, 0.0], [20.0, 20.0, 50.0])
    assert e.contact([0.0, 1.5 * math.pi])[0] == pytest.approx([0, -20, 0], abs=1e-12)


def test_box_mesh_and_analytic_box_score_the_same():
    b = gq.Box([5.0, -3.0, 2.0], [40.0, 15.0, 15.0])
    m = b.to_mesh(4)
    params = [[2, 0, 30], [3, 0, 30], [4, -25, 0], [5, -25, 0]]
    r, n, _, _ = b.contact(np.array(params, dtype=float))
    sa = gq.score(b, r, n, contact="pcwf", mu=0.2)
    q, qn = m.project(r)
    sm = gq.score(m, q, qn, contact="pcwf", mu=0.2)
    for k in ("w1", "wm", "w1_graspit", "wm_graspit", "q"):
        assert getattr(sa, k) == pytest.approx(getattr(sm, k), rel=1e-5, abs=1e-10)
    assert sa.force_closure and sa.w1 < 0 and sa.wm <= sa.w1
    # the invariant distances are those of the grasp itself (ZQ eqs. 28-32)
    g = gq.Grasp([gq.Contact.pcwf(p, nn, 0.2) for p, nn in zip(q, qn)])
    assert sm.w1 == g.distance("w1").d and sm.wm == g.distance("wm").d
    batch = gq.score_batch(m, np.stack([q, q]), np.stack([qn, qn]), contact="pcwf", mu=0.2)
    assert len(batch) == 2
    np.testing.assert_array_equal(batch.w1, [sm.w1] * 2)
    np.testing.assert_array_equal(batch.wm_graspit, [sm.wm_graspit] * 2)
    np.testing.assert_array_equal(batch.q, [sm.q] * 2)
    np.testing.assert_array_equal(batch.force_closure, [True, True])
    assert batch.force_closure.dtype == np.bool_
    # without springs there is no Q
    bare = gq.score(m, q, qn, mu=0.2, stiffness=False)
    assert bare.q is None and bare.w1 == sm.w1
    assert gq.score_batch(m, np.stack([q]), np.stack([qn]), mu=0.2, stiffness=False).q is None


def test_hammer_search_from_python():
    s1 = gq.Sphere([0, 0, -68], 100)
    s2 = gq.Sphere([0, 0, 68], 100)
    s3 = gq.Ellipsoid([0, 0, 0], [20, 20, 50])
    s4 = gq.Cylinder([0, 0, 0], (8, 10), (40, 120))
    x0 = [23 * math.pi / 50, 0, -23 * math.pi / 50, math.pi, 0, 1.5 * math.pi, 80, math.pi / 2, 80, 1.5 * math.pi]
    bounds = [(x, x) for x in x0[:6]] + [(40, 120), (0, math.pi), (40, 120), (math.pi, 2 * math.pi)]
    kinds = ["fpc", "fpc", "fpc", "sfcl", "sfcl"]
    prims = [s1, s2, s3, s4, s4]
    r = gq.optimize_grasp(prims, kinds, initial=x0, bounds=bounds, criterion="w1", starts=3, seed=1, mu=0.2, mu_s=0.4, max_iter=15)
    assert r.value < -0.26  # better than the start (−0.2657)
    assert len(r.history) == 3 and r.history[r.best].value == r.value
    assert r.value == min(t.value for t in r.history)
    np.testing.assert_array_equal(r.params, r.history[r.best].params)
    np.testing.assert_array_equal(r.history[0].start, x0)
    # the best grasp's contacts are the primitives' frames at its parameters
    for i, prim in enumerate(prims):
        p, n, _, _ = prim.contact(r.params[2 * i : 2 * i + 2])
        np.testing.assert_allclose(r.points[i], p, atol=1e-12)
        np.testing.assert_allclose(r.normals[i], n, atol=1e-12)
    # and its value is the certified distance of that grasp (to the search's certificate)
    g = gq.Grasp([gq.Contact.fpc(r.points[i], r.normals[i]) for i in range(3)]
                 + [gq.Contact.sfcl(r.points[i], r.normals[i], 0.2, 0.4) for i in (3, 4)])
    assert r.value == pytest.approx(g.distance("w1").d, rel=1e-3)
    # every trial: one certified evaluation per accepted step at least, besides the start
    for t in r.history:
        assert t.evaluations >= t.iterations + 1 and t.value <= t.start_value
    assert sum(t.screened + t.local_looks for t in r.history) > 0
    plain = gq.optimize_grasp(prims, kinds, initial=x0, bounds=bounds, criterion="w1", starts=3, seed=1, mu=0.2, mu_s=0.4, max_iter=15, local_look=False)
    assert all(t.screened == 0 and t.local_looks == 0 for t in plain.history)
    assert plain.value < -0.26
    assert sum(t.evaluations for t in plain.history) > sum(t.evaluations for t in r.history)
    again = gq.optimize_grasp(prims, kinds, initial=x0, bounds=bounds, criterion="w1", starts=3, seed=1, mu=0.2, mu_s=0.4, max_iter=15)
    np.testing.assert_array_equal(r.params, again.params)
    # no initial point: the centre of the bounds, which x0 is
    centred = gq.optimize_grasp(prims, kinds, bounds=bounds, criterion="w1", starts=3, seed=1, mu=0.2, mu_s=0.4, max_iter=15)
    np.testing.assert_array_equal(centred.params, r.params)


def test_mesh_search_from_python():
    m = gq.Box([0, 0, 0], [40, 15, 15]).to_mesh(3)
    init = np.array([[35, 15, 5], [30, -15, -3], [20, 4, 15], [38, -2, -15]], dtype=float)
    r = gq.optimize_grasp(m, ["pcwf"] * 4, initial=init, criterion="w1", starts=2, seed=3, mu=0.3, max_iter=10)
    h0 = r.history[0]
    assert h0.value < h0.start_value
    q, _ = m.project(init)
    np.testing.assert_allclose(h0.start, q.ravel(), atol=1e-5)  # settled into the triangles
    q, nq = m.project(r.points)
    np.testing.assert_allclose(q, r.points, atol=1e-9)
    # the returned points project back onto the triangles whose normals were scored
    np.testing.assert_array_equal(nq, r.normals)
    assert r.value == pytest.approx(gq.score(m, r.points, r.normals, mu=0.3).w1, rel=1e-3)
    # Without initial points every start is a seeded sample: start 0 changes, start 1 is the
    # same (the starts of `graspq mesh search --starts 2 --seed 3`).
    s = gq.optimize_grasp(m, ["pcwf"] * 4, initial=None, criterion="w1", starts=2, seed=3, mu=0.3, max_iter=10)
    assert not np.array_equal(s.history[0].start, h0.start)
    np.testing.assert_array_equal(s.history[1].start, r.history[1].start)
    assert s.history[1].value == r.history[1].value
    again = gq.optimize_grasp(m, ["pcwf"] * 4, criterion="w1", starts=2, seed=3, mu=0.3, max_iter=10)
    np.testing.assert_array_equal(again.params, s.params)


def test_bad_meshes_raise_clear_errors():
    v, f = tetra()
    with pytest.raises(gq.EmptyError):
        gq.Mesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))
    bad = v.copy()
    bad[2, 1] = np.nan
    with pytest.raises(gq.NonFiniteError, match=r"^vertices\[2, 1\] is not finite \(got NaN\)$"):
        gq.Mesh(bad, f)
    oor = f.copy()
    oor[3, 1] = 9
    with pytest.raises(gq.OutOfRangeError, match=r"faces\[10\]"):
        gq.Mesh(v, oor)
    deg = f.copy()
    deg[1] = [0, 1, 1]
    with pytest.raises(gq.DegenerateError, match="triangle 1"):
        gq.Mesh(v, deg)
    with pytest.raises(gq.DegenerateError, match="open"):
        gq.Mesh(v, f[:3])
    with pytest.raises(gq.ShapeError):
        gq.Mesh(v[:, :2], f)
    with pytest.raises(FileNotFoundError, match="No such file or directory"):
        gq.Mesh.load("/nonexistent/graspq/x.obj")
    with pytest.raises(gq.OutOfRangeError):
        gq.Sphere([0, 0, 0], -1.0)
    with pytest.raises(gq.OutOfRangeError):
        box_mesh().sample_antipodal(3, -0.5)
    with pytest.raises(gq.UnknownNameError):
        gq.score(box_mesh(), np.zeros((2, 3)) + [[41, 0, 0], [-39, 0, 0]], [[-1, 0, 0], [1, 0, 0]], contact="nope")
    with pytest.raises(gq.NotUnitError):
        box_mesh().cast_ray([0, 0, 0], [0, 0, 0])
    with pytest.raises(gq.ShapeError):
        gq.Box([0, 0, 0], [1, 1, 1]).contact([0.0, 0.0])
    with pytest.raises(TypeError):
        gq.score("not an object", np.zeros((1, 3)), np.zeros((1, 3)))
    for criterion in ("w1", "q"):  # no primitives: a graspq error, not an IndexError
        with pytest.raises(gq.EmptyError):
            gq.optimize_grasp([], [], initial=[], criterion=criterion)


def test_load_obj_and_stl(tmp_path):
    m = box_mesh()
    obj = "".join(f"v {x} {y} {z}\n" for x, y, z in m.vertices) + "".join(
        f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in m.faces
    )
    (tmp_path / "box.obj").write_text(obj)
    assert gq.Mesh.load(str(tmp_path / "box.obj")).volume == pytest.approx(m.volume, rel=1e-6)
    lines = ["solid b"]
    for a, b, c in m.faces:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += [f"vertex {x} {y} {z}" for x, y, z in m.vertices[[a, b, c]]]
        lines += ["endloop", "endfacet"]
    (tmp_path / "box.stl").write_text("\n".join(lines + ["endsolid b"]) + "\n")
    assert gq.Mesh.load(tmp_path / "box.stl").volume == pytest.approx(m.volume, rel=1e-6)


def test_score_tol_keeps_the_values_and_rejects_bad_tol():
    b = gq.Box([5.0, -3.0, 2.0], [40.0, 15.0, 15.0])
    r, n, _, _ = b.contact(np.array([[2, 0, 30], [3, 0, 30], [4, -25, 0], [5, -25, 0]], dtype=float))
    tight, loose = gq.score(b, r, n, mu=0.2), gq.score(b, r, n, mu=0.2, tol=1e-3)
    assert loose.force_closure and tight.force_closure
    for k in ("w1", "wm", "wm_graspit"):
        assert getattr(loose, k) == pytest.approx(getattr(tight, k), rel=1e-9, abs=0), k
    # ZQ Example 1's grasp: a known miss of the core's polish for d(0, W_c^1) at tol = 1e-3
    # (see test_wrench.POLISH_MISS); the value is still within the certificate's width
    assert loose.w1_graspit == pytest.approx(tight.w1_graspit, rel=1e-3, abs=0)
    batch = gq.score_batch(b, np.stack([r, r]), np.stack([n, n]), mu=0.2, tol=1e-3)
    for k in ("w1", "wm", "w1_graspit", "wm_graspit"):
        np.testing.assert_array_equal(getattr(batch, k), [getattr(loose, k)] * 2)
    for bad in (0.0, -1.0, 1.5, math.nan):
        with pytest.raises(gq.OutOfRangeError, match="tol"):
            gq.score(b, r, n, mu=0.2, tol=bad)
        with pytest.raises(gq.OutOfRangeError, match="tol"):
            gq.score_batch(b, np.stack([r]), np.stack([n]), mu=0.2, tol=bad)


def test_stiffness_search_on_primitives_uses_the_whole_object():
    # Q needs the object's hull and centre of mass: a list of primitives is one assembly (a part
    # listed once per contact counts once), scored like the mesh of the union of the parts.
    big, small = gq.Sphere([0, 0, 0], 10), gq.Sphere([30, 0, 0], 5)
    mb, ms = big.to_mesh(48), small.to_mesh(48)
    union = gq.Mesh(np.vstack([mb.vertices, ms.vertices]), np.vstack([mb.faces, ms.faces + len(mb.vertices)]))
    x0 = [0.3, 0.2, 0.1, 2.4, -0.4, 4.0, 0.2, 3.0]
    r = gq.optimize_grasp([big, big, big, small], ["pcwf"] * 4, initial=x0, criterion="q", starts=2, seed=4, mu=0.5, max_iter=5)
    sc = gq.score(union, r.points, r.normals, contact="pcwf", mu=0.5)
    assert sc.q is not None and r.value < 0
    assert r.value == pytest.approx(-sc.q, rel=1e-9)
    # the big sphere alone (what the search used to take) gives a different Q
    alone = gq.score(big, r.points, r.normals, contact="pcwf", mu=0.5)
    assert alone.q is not None and abs(alone.q - sc.q) > 1e-3 * abs(sc.q)


def test_results_are_objects_not_dicts():
    # dict access was an alias of the attributes in an unreleased version; it is gone
    b = gq.Box([5.0, -3.0, 2.0], [40.0, 15.0, 15.0])
    r, n, _, _ = b.contact(np.array([[2, 0, 30], [3, 0, 30], [4, -25, 0], [5, -25, 0]], dtype=float))
    s = gq.score(b, r, n, mu=0.2)
    with pytest.raises(TypeError, match="not subscriptable"):
        s["w1"]  # noqa: B018
    res = gq.optimize_grasp(b.to_mesh(2), ["pcwf"] * 3, starts=1, max_iter=1)
    with pytest.raises(TypeError, match="not subscriptable"):
        res["value"]  # noqa: B018
    with pytest.raises(TypeError, match="not subscriptable"):
        res.history[0]["value"]  # noqa: B018
    row = gq.optimal_fixture([[0, 0], [1, 0], [0.7, 0.6], [0.15, 0.45]], fingers=4).table[0]
    assert row.edges == [0, 0, 1, 3]
    with pytest.raises(TypeError, match="not subscriptable"):
        row["edges"]  # noqa: B018
    batch = gq.score_batch(b, r[None], n[None], mu=0.2)
    with pytest.raises(TypeError, match="not subscriptable"):
        batch["w1"]  # noqa: B018
