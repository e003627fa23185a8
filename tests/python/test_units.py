"""Units must not change answers (stiffness and fixtures, through the wheel): the reported cases at
extreme scales, and seeded random grasps in random frames and units 1e-6..1e6 (homogeneity and
frame invariance to 1e-9). Answers too large for a float are errors, never inf or NaN."""

import math

import numpy as np
import pytest

import graspq as gq

QUAD = np.array([[0.0, 0.0], [1.0, 0.0], [0.7, 0.6], [0.15, 0.45]])
RTOL = 1e-9


def pentagon():
    r = 0.5 / math.sin(math.pi / 5.0)
    t = math.pi / 2.0 - 2.0 * math.pi / 5.0 * np.arange(5)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def example1():
    """LBR Example 1 at lambda = 1 (k_n = k_t = 1) and the pentagon's vertices."""
    v = pentagon()
    a, b, c, d, e = v

    def inward(p, q):
        n = np.array([q[1] - p[1], p[0] - q[0]])
        return n / np.linalg.norm(n)

    pts = np.array([(c + d) / 2, b, e])
    nrm = np.array([inward(c, d), inward(a, b), inward(e, a)])
    return gq.spring_stiffness(pts, nrm, 1.0, 1.0), v


def box_grasp():
    pts = np.array([[1.0, 0.2, 0.1], [-1.0, -0.1, 0.2], [0.3, 0.5, -0.1], [-0.2, -0.5, 0.3]])
    nrm = np.array([[-1.0, 0, 0], [1.0, 0, 0], [0, -1.0, 0], [0, 0.6, 0.8]])
    K = gq.spring_stiffness(pts, nrm, np.array([2.0, 1.0, 1.5, 1.0]), 0.7)
    v = np.array([[x, y, z] for x in (-1, 1) for y in (-0.5, 0.5) for z in (-0.4, 0.4)], float)
    return K, v


def in_units(K, sf, sl):
    """K with forces x sf and lengths x sl: entry (r, c) x sf * sl**(1 - t_r - t_c)."""
    nt = 2 if K.shape[0] == 3 else 3
    t = (np.arange(K.shape[0]) < nt).astype(int)
    return K * sf * sl ** (1 - t[:, None] - t[None, :]).astype(float)


def rot2(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def rot3(w):
    """Rodrigues: the rotation by |w| about w."""
    th = np.linalg.norm(w)
    k = w / th
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(th) * kx + (1 - math.cos(th)) * kx @ kx


# ---- the reported cases ------------------------------------------------------------------


@pytest.mark.parametrize("s", [1e-200, 1e-14, 1e13, 1e155, 1e300])
def test_planar_quality_scales_with_k(s):
    K, v = example1()
    a, b = gq.stiffness_quality(K, v), gq.stiffness_quality(K * s, v)
    assert b.q == pytest.approx(a.q * s, rel=RTOL)
    np.testing.assert_allclose(b.sigma, a.sigma * s, rtol=RTOL)
    np.testing.assert_allclose(b.mu, a.mu * s, rtol=RTOL)
    np.testing.assert_allclose(b.mu_eq, a.mu_eq * s, rtol=RTOL)
    np.testing.assert_allclose(b.rho_max, a.rho_max, rtol=RTOL)
    np.testing.assert_allclose(b.center, a.center, atol=1e-12)
    assert np.all(np.isfinite(b.sigma)) and b.limiting == a.limiting


@pytest.mark.parametrize("s", [1e-200, 1e-14, 1e13, 1e155, 1e300])
def test_spatial_quality_and_deflection_scale_with_k(s):
    K, v = box_grasp()
    a, b = gq.stiffness_quality(K, v), gq.stiffness_quality(K * s, v)
    assert b.q == pytest.approx(a.q * s, rel=RTOL)  # K x 1e155 moved Q/s by 25 %
    np.testing.assert_allclose(b.mu_eq, a.mu_eq * s, rtol=RTOL)
    np.testing.assert_allclose(b.pitch, a.pitch, atol=1e-12)
    da, db = gq.max_deflection(K, v), gq.max_deflection(K * s, v)
    assert np.all(np.isfinite(db.wrench))  # was NaN at 1e-200, inf at 1e300
    assert db.value == pytest.approx(da.value / s, rel=RTOL)
    np.testing.assert_allclose(db.wrench, da.wrench, atol=1e-12)
    np.testing.assert_allclose(db.displacement * s, da.displacement, rtol=RTOL, atol=1e-15)


@pytest.mark.parametrize("k", [1e13, 1e-14, 1e-200, 1e200])
def test_example4_at_extreme_stiffness(k):
    r = gq.optimal_fixture(QUAD, fingers=4, k=k)
    assert r.status == "optimal"
    assert f"{r.q / k:.4f}" == "1.6838"
    assert r.q == pytest.approx(1.6837722339831624 * k, rel=RTOL)


@pytest.mark.parametrize("b", [1e7, 1e-7, 1e-150, 1e150])
def test_example4_at_extreme_sizes(b):
    r = gq.optimal_fixture(QUAD * b, fingers=4)
    assert r.status == "optimal"
    assert r.q == pytest.approx(1.6837722339831624, rel=RTOL)
    np.testing.assert_allclose(r.center, np.array([0.5, 0.125]) * b, rtol=1e-6)


def test_example4_shifted_is_the_rounded_polygons_answer():
    t = np.array([1e6, -1e6])
    shifted = QUAD + t
    a, b = gq.optimal_fixture(shifted, fingers=4), gq.optimal_fixture(shifted - t, fingers=4)
    assert a.q == b.q  # exactly: the fixture is computed relative to the polygon
    np.testing.assert_allclose(a.center - t, b.center, atol=1e-9)
    assert a.q == pytest.approx(1.6837722339831624, rel=RTOL)


def test_hertz_is_homogeneous():
    k0 = gq.hertz_stiffness(100.0, 210e9, 0.3, 5e-3, 70e9, 0.3)
    for s in [1e-200, 1e180]:  # forces x s: moduli x s, k x s
        k = gq.hertz_stiffness(100.0 * s, 210e9 * s, 0.3, 5e-3, 70e9 * s, 0.3)
        assert k == pytest.approx(k0 * s, rel=RTOL)
    for l in [1e-7, 1e100]:  # lengths x l: moduli / l^2, radii x l, k / l
        k = gq.hertz_stiffness(100.0, 210e9 / l**2, 0.3, 5e-3 * l, 70e9 / l**2, 0.3)
        assert k == pytest.approx(k0 / l, rel=RTOL)


def test_answers_too_large_for_a_float_are_errors():
    with pytest.raises(gq.OutOfRangeError, match="max_deflection"):
        gq.max_deflection(np.eye(6) * 1e-300, [[1e10, 0, 0], [-1e10, 0, 0]])
    with pytest.raises(gq.OutOfRangeError):
        gq.transform_stiffness(np.eye(3) * 1e300, [1e10, 0.0])
    with pytest.raises(gq.OutOfRangeError, match="mu"):
        gq.optimal_fixture(QUAD * 1e200, fingers=4)


def test_validation_does_not_depend_on_the_length_unit():
    # diag(1, 1, 1) with lengths x 1e-8: eigenvalues spread by 1e16, yet as definite as before.
    q = gq.stiffness_quality(np.diag([1e8, 1e8, 1e-8]), [[1e-8, 0.0], [0.0, 1e-8]])
    assert q.q == pytest.approx(1e8, rel=RTOL)


# ---- seeded random grasps, frames and units ---------------------------------------------


def spd(rng, n):
    L = rng.uniform(-2, 2, (n, n))
    return L @ L.T + 0.5 * np.eye(n)


def test_random_planar_grasps_in_random_frames_and_units():
    rng = np.random.default_rng(20261214)
    for _ in range(40):
        K, v = spd(rng, 3), rng.uniform(-3, 3, (rng.integers(3, 9), 2))
        d, th = rng.uniform(-3, 3, 2), rng.uniform(-3.2, 3.2)
        sf, sl = 10.0 ** rng.uniform(-6, 6, 2)
        Rw = rot2(th)
        Kb = in_units(gq.transform_stiffness(K, d, Rw), sf, sl)
        vb = (v - d) @ Rw * sl  # the vertices in the new frame: R_w^T (p - d_b), then units
        a, b = gq.stiffness_quality(K, v), gq.stiffness_quality(Kb, vb)
        assert b.q == pytest.approx(a.q * sf / sl, rel=RTOL)
        np.testing.assert_allclose(b.sigma, a.sigma * sf / sl, rtol=RTOL)
        np.testing.assert_allclose(b.mu, a.mu * sf * sl, rtol=RTOL)
        np.testing.assert_allclose(b.mu_eq, a.mu_eq * sf / sl, rtol=RTOL)
        np.testing.assert_allclose(b.rho_max, a.rho_max * sl, rtol=RTOL)
        np.testing.assert_allclose(b.center, (a.center - d) @ Rw * sl, atol=RTOL * sl * a.rho_max[0])


def test_random_spatial_grasps_in_random_frames_and_units():
    rng = np.random.default_rng(7)
    for _ in range(40):
        K, v = spd(rng, 6), rng.uniform(-3, 3, (rng.integers(4, 9), 3))
        d, Rw = rng.uniform(-3, 3, 3), rot3(rng.uniform(-3, 3, 3))
        sf, sl = 10.0 ** rng.uniform(-6, 6, 2)
        Kb = in_units(gq.transform_stiffness(K, d, Rw), sf, sl)
        vb = (v - d) @ Rw * sl
        a, b = gq.stiffness_quality(K, v), gq.stiffness_quality(Kb, vb)
        assert b.q == pytest.approx(a.q * sf / sl, rel=RTOL)
        np.testing.assert_allclose(b.sigma, a.sigma * sf / sl, rtol=RTOL)
        np.testing.assert_allclose(b.mu, a.mu * sf * sl, rtol=RTOL)
        np.testing.assert_allclose(b.mu_eq, a.mu_eq * sf / sl, rtol=RTOL)
        np.testing.assert_allclose(b.rho_max, a.rho_max * sl, rtol=RTOL)


def random_convex(rng, n):
    t = np.sort(rng.uniform(0, 2 * math.pi, n))
    ax, ay = rng.uniform(0.8, 1.6), rng.uniform(0.6, 1.2)
    return np.stack([ax * np.cos(t), ay * np.sin(t)], axis=1)


def test_random_fixtures_in_random_frames_and_units():
    rng = np.random.default_rng(99)
    for _ in range(8):
        v = random_convex(rng, 6)
        size, stiff = 10.0 ** rng.uniform(-6, 6, 2)
        R, shift = rot2(rng.uniform(-3.2, 3.2)), rng.uniform(-100, 100, 2) * size
        w = v @ R.T * size + shift
        # Four fingers: Q x k. Three fingers with f_total x k*size (mu_eq ~ f_T/L): Q x k.
        for fingers, f_t in [(4, 1.0), (3, stiff * size)]:
            a = gq.optimal_fixture(v, fingers=fingers, finger_radius=0.05)
            b = gq.optimal_fixture(w, fingers=fingers, k=stiff, f_total=f_t, finger_radius=0.05 * size)
            assert b.status == a.status
            assert b.q == pytest.approx(a.q * stiff, rel=RTOL)
            if fingers == 3 and a.found:  # the three-finger optimum is unique: it moves along
                np.testing.assert_allclose(b.center, a.center @ R.T * size + shift, atol=RTOL * size)
                np.testing.assert_allclose(b.points, a.points @ R.T * size + shift, atol=RTOL * size)
                np.testing.assert_allclose(b.preloads, a.preloads * f_t, rtol=RTOL)
