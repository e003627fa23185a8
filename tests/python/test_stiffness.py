"""Python tests of the stiffness capability (LBR): values, numpy shapes/order, every error class."""

import math

import numpy as np
import pytest

import graspq as gq


def pentagon(a=1.0):
    """Vertices A, B, C, D, E (clockwise from the top) of the regular pentagon of edge a."""
    r = a / (2.0 * math.sin(math.pi / 5.0))
    t = math.pi / 2.0 - 2.0 * math.pi / 5.0 * np.arange(5)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def inward(p, q):
    n = np.array([q[1] - p[1], p[0] - q[0]])
    return n / np.linalg.norm(n)


def example1(lam, a=1.0, k=1.0):
    v = pentagon(a)
    A, B, C, D, E = v
    pts = np.array([(C + D) / 2, A + lam * (B - A), A + lam * (E - A)])
    nrm = np.array([inward(C, D), inward(A, B), inward(E, A)])
    return gq.spring_stiffness(pts, nrm, k, k), v


def test_example1_q_is_2_34k():
    for a, k in [(1.0, 1.0), (0.2, 5.0e3)]:
        K, v = example1(1.0, a, k)
        q = gq.stiffness_quality(K, v)
        assert f"{q.q / k:.2f}" == "2.34"
        assert q.limiting == "rotational"
        assert q.farthest_vertex == [0]
        np.testing.assert_allclose(q.sigma, [3 * k, 3 * k], rtol=1e-12)
        assert q.mu_eq.shape == (1,) and q.rho_max.shape == (1,)
        assert q.q == pytest.approx(q.mu_eq[0], rel=1e-15)


def test_example1_matrix_entries_and_mirtich_canny():
    K0, v = example1(0.0)
    K1, _ = example1(1.0)
    assert f"{K0[0, 2]:.2f}" == "-1.01"
    assert f"{K1[0, 2] - K0[0, 2]:.2f}" == "1.18"
    assert f"{K0[2, 2]:.2f}" == "1.92"
    acd = v[[0, 2, 3]]
    K = gq.spring_stiffness(acd, -acd / np.linalg.norm(acd, axis=1, keepdims=True), 1.0, 1.0)
    q = gq.stiffness_quality(K, v).q
    assert f"{q:.2f}" == "1.98"
    assert f"{100 * (gq.stiffness_quality(K1, v).q / q - 1):.0f}" == "18"


def test_limiting_vertex_switch_near_0_86():
    lo, hi = 0.5, 1.0
    for _ in range(50):
        m = 0.5 * (lo + hi)
        K, v = example1(m)
        if gq.stiffness_quality(K, v).farthest_vertex == [0]:
            hi = m
        else:
            lo = m
    assert f"{lo:.2f}" == "0.86"


def test_shapes_and_c_order():
    K, v = example1(0.7)
    assert K.shape == (3, 3) and K.dtype == np.float64 and K.flags["C_CONTIGUOUS"]
    p = gq.principal_stiffness(K)
    assert p.dim == 2 and p.sigma.shape == (2,) and p.mu.shape == (1,)
    assert p.v.shape == (1, 2) and p.axis_point.shape == (1, 2) and p.center.shape == (2,)
    np.testing.assert_allclose(p.sigma_directions @ p.sigma_directions.T, np.eye(2), atol=1e-14)
    # The centre of compliance is the contact centroid (equal springs), and K there is block-diagonal.
    Kc = gq.transform_stiffness(K, p.center)
    assert Kc.flags["C_CONTIGUOUS"]
    assert abs(Kc[0, 2]) < 1e-13 and abs(Kc[1, 2]) < 1e-13
    assert Kc[2, 2] == pytest.approx(p.mu[0], rel=1e-12)
    # A Fortran-ordered, integer or list input is read by value, not by memory layout.
    Kf = np.asfortranarray(K)
    assert gq.stiffness_quality(Kf, v).q == gq.stiffness_quality(K.tolist(), v.tolist()).q
    d = gq.max_deflection(K, v)
    assert d.wrench.shape == (3,) and d.displacement.shape == (2,)
    assert float(d) == pytest.approx(np.linalg.norm(d.displacement), rel=1e-12)


def test_spatial_invariance_and_shapes():
    rng = np.random.default_rng(7)
    pts = rng.uniform(-1, 1, (4, 3))
    nrm = rng.normal(size=(4, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    K = gq.spring_stiffness(pts, nrm, np.array([1.0, 2.0, 1.5, 1.2]), 0.5)
    assert K.shape == (6, 6) and K.flags["C_CONTIGUOUS"]
    np.testing.assert_allclose(K, K.T, atol=1e-14)
    verts = rng.uniform(-2, 2, (8, 3))
    q = gq.stiffness_quality(K, verts)
    assert q.center is None and q.axis_point.shape == (3, 3)
    # Definition 2: Q = min(σ_min, μ_eq,min), and `limiting` names the term that attains it
    assert q.q == min(q.sigma.min(), q.mu_eq.min())
    assert q.limiting == ("translational" if q.sigma.min() <= q.mu_eq.min() else "rotational")
    p = gq.principal_stiffness(K)
    assert p.center is None
    # σ = eig K11, μ = eig K_V with K_V = K22 − K12ᵀ K11⁻¹ K12 (Definition 1), ascending
    K11, K12, K22 = K[:3, :3], K[:3, 3:], K[3:, 3:]
    np.testing.assert_allclose(p.sigma, np.linalg.eigvalsh(K11), rtol=1e-10)
    np.testing.assert_allclose(p.mu, np.linalg.eigvalsh(K22 - K12.T @ np.linalg.solve(K11, K12)), rtol=1e-10)
    np.testing.assert_allclose(p.omega @ p.omega.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(q.mu, p.mu, rtol=1e-10)
    # eq. 9: μ_eq,i = μ_i / (ρ_max,i² + pitch_i²)
    np.testing.assert_allclose(q.mu_eq, q.mu / (q.rho_max**2 + q.pitch**2), rtol=1e-10)
    # Random frame change, vertices moved consistently: p' = R_wᵀ (p − R0 d_b).
    th = 0.9
    Rw = np.array([[1, 0, 0], [0, math.cos(th), -math.sin(th)], [0, math.sin(th), math.cos(th)]])
    d_b = np.array([0.3, -1.0, 0.5])
    Kb = gq.transform_stiffness(K, d_b, Rw)
    qb = gq.stiffness_quality(Kb, (verts - d_b) @ Rw)
    np.testing.assert_allclose(qb.mu_eq, q.mu_eq, rtol=1e-9)
    assert qb.q == pytest.approx(q.q, rel=1e-9)
    axes = p.energy_semi_axes
    np.testing.assert_allclose(axes["wrench_torque"], np.sqrt(2 * p.mu))


def test_frictionless_and_lemma3_and_hertz():
    pts = np.array([[1.0, 0.0], [-0.5, 0.8], [-0.5, -0.8]])
    nrm = -pts / np.linalg.norm(pts, axis=1, keepdims=True)
    Kf = gq.frictionless_stiffness(pts, nrm, 2.0)
    np.testing.assert_allclose(Kf[:2, :2], 2.0 * nrm.T @ nrm, atol=1e-14)
    assert abs(Kf[2, 2]) < 1e-14  # normals through the origin: no rotational stiffness
    # Equilateral triangle of side s, fingers at the edge midpoints: ζ = 1/4, a = s/√3.
    s = 2.0
    tri = np.array([[0, 0], [s, 0], [s / 2, s * math.sqrt(3) / 2]])
    mids = (tri + np.roll(tri, -1, axis=0)) / 2
    c = tri.mean(axis=0)
    ns = (c - mids) / np.linalg.norm(c - mids, axis=1, keepdims=True)
    K3 = gq.three_finger_stiffness(mids, ns, 1.0, f_total=0.3, finger_radius=0.1)
    assert K3[2, 2] == pytest.approx(0.3 * (2 * s / math.sqrt(3) / 4 + 0.1), rel=1e-12)
    # Steel ball (R = 5 mm) on a steel flat at 100 N: k = (6 E*² R F)^(1/3).
    e = 1 / (2 * (1 - 0.3**2) / 210e9)
    k = gq.hertz_stiffness(100.0, 210e9, 0.3, 5e-3, 210e9, 0.3)
    assert k == pytest.approx((6 * e * e * 5e-3 * 100.0) ** (1 / 3), rel=1e-13)


K_GOOD = np.diag([3.0, 3.0, 1.0])
V_GOOD = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]])


def test_error_non_finite():
    K = K_GOOD.copy()
    K[0, 1] = np.nan
    with pytest.raises(gq.NonFiniteError, match=r"^K\[0, 1\] is not finite \(got NaN\)$"):
        gq.stiffness_quality(K, V_GOOD)


def test_error_not_symmetric():
    K = K_GOOD.copy()
    K[0, 2] = 0.5
    with pytest.raises(gq.NotSymmetricError, match=r"\(0, 2\)"):
        gq.principal_stiffness(K)


def test_error_not_positive_definite_names_eigenvalue():
    with pytest.raises(gq.NotPositiveDefiniteError, match="eigenvalue 0 .* -2"):
        gq.stiffness_quality(np.diag([3.0, -2.0, 1.0]), V_GOOD)
    with pytest.raises(ValueError):  # every graspq error is a ValueError
        gq.max_deflection(np.zeros((6, 6)), np.ones((2, 3)))


def test_error_shapes():
    with pytest.raises(gq.ShapeError, match="K"):
        gq.stiffness_quality(np.eye(4), V_GOOD)
    with pytest.raises(gq.ShapeError, match="vertices"):
        gq.stiffness_quality(K_GOOD, np.ones((3, 3)))
    with pytest.raises(gq.ShapeError, match="normals"):
        gq.spring_stiffness(np.ones((3, 2)), np.ones((2, 2)), 1.0, 1.0)
    with pytest.raises(gq.ShapeError, match="kn"):
        gq.spring_stiffness(np.ones((3, 2)), np.tile([0.0, 1.0], (3, 1)), [1.0, 2.0], 1.0)


def test_error_empty_and_degenerate_vertices():
    with pytest.raises(gq.EmptyError, match="vertices"):
        gq.stiffness_quality(K_GOOD, np.zeros((0, 2)))
    with pytest.raises(gq.DegenerateError, match="vertices"):
        gq.stiffness_quality(K_GOOD, np.ones((4, 2)))


def test_error_zero_and_non_unit_normals():
    with pytest.raises(gq.NotUnitError, match=r"normals\[1\] has norm 0"):
        gq.frictionless_stiffness([[0.0, 0.0], [1.0, 0.0]], [[0.0, 1.0], [0.0, 0.0]], 1.0)
    with pytest.raises(gq.NotUnitError):
        gq.spring_stiffness([[0.0, 0.0, 0.0]], [[0.0, 0.0, 2.0]], 1.0, 1.0)


def test_error_negative_stiffness_and_bad_rotation():
    with pytest.raises(gq.OutOfRangeError, match="kt"):
        gq.spring_stiffness([[0.0, 0.0]], [[0.0, 1.0]], 1.0, -1.0)
    with pytest.raises(gq.OutOfRangeError, match="young_modulus"):
        gq.hertz_stiffness(1.0, -5.0, 0.3, 1.0, 1e9, 0.3)
    with pytest.raises(gq.OutOfRangeError, match="R_w"):
        gq.transform_stiffness(K_GOOD, [0.0, 0.0], np.diag([1.0, 2.0]))
