"""Task wrench sets (Grasp.task_scale) against the independent cvxpy ray model of
test_forces.py: for an ellipsoid S = {T v}, lambda = min over unit v of t(T v), attained at the
worst direction; a segment (T of one column) is min(t(w), t(-w)); a polytope is the least ray
of its vertices; T = I is -d of the classic frame. Run from inside tests/python."""

import numpy as np
import pytest

import graspq as gq
from test_forces import KINDS, closure_case, cvx_ray, rel

pytest.importorskip("cvxpy")


def unit(rng, k):
    v = rng.normal(size=k)
    return v / np.linalg.norm(v)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("criterion", ["w1", "wm"])
def test_an_ellipsoid_scale_is_the_least_ray_of_its_points(kind, criterion):
    g, p, n, mu, mu_s, about = closure_case(7 + KINDS.index(kind), kind)
    rng = np.random.default_rng(3)
    T = np.eye(6) + 0.3 * rng.normal(size=(6, 6))
    s = g.task_scale(ellipsoid=T, about=about, criterion=criterion)
    assert s.certified and 0 < s.bound <= s.scale
    worst = s.worst
    assert worst.shape == (6,)
    # the worst point of S leaves W at lambda: its ray (independent model) is lambda
    t = cvx_ray(kind, p, n, mu, mu_s, about, worst, criterion)
    assert rel(t, s.scale) < 2e-5, (t, s.scale)
    # and every other point of S leaves later
    for _ in range(6):
        w = T @ unit(rng, 6)
        assert cvx_ray(kind, p, n, mu, mu_s, about, w, criterion) >= s.bound * (1 - 1e-6)


@pytest.mark.parametrize("kind", ["pcwf", "sfce"])
def test_a_segment_is_the_shorter_of_its_two_rays(kind):
    g, p, n, mu, mu_s, about = closure_case(31, kind)
    rng = np.random.default_rng(5)
    for _ in range(3):
        w = rng.normal(size=6)
        s = g.task_scale(ellipsoid=w.reshape(6, 1), about=about)
        want = min(cvx_ray(kind, p, n, mu, mu_s, about, w, "w1"), cvx_ray(kind, p, n, mu, mu_s, about, -w, "w1"))
        assert s.certified and rel(s.scale, want) < 1e-6, (s, want)


def test_a_polytope_scale_is_its_least_vertex_ray_and_the_identity_is_minus_d():
    g, p, n, mu, mu_s, about = closure_case(41, "sfcl")
    rng = np.random.default_rng(9)
    W = rng.normal(size=(5, 6))
    s = g.task_scale(wrenches=W, about=about, criterion="wm")
    rays = [cvx_ray("sfcl", p, n, mu, mu_s, about, w, "wm") for w in W]
    assert isinstance(s.worst, int) and s.worst == int(np.argmin(rays))
    assert rel(s.scale, min(rays)) < 1e-6 and s.bound >= s.scale
    # T = I: -d of the classic frame about the same point (closure_case builds it so)
    eye = g.task_scale(ellipsoid=np.eye(6), about=about)
    assert abs(eye.scale + g.distance().d) <= 1e-9 * eye.scale


def test_a_section_of_a_pinch_is_mu_and_planar_grasps_work():
    mu = 0.3
    g = gq.Grasp([gq.Contact.pcwf([0, 0, 1], [0, 0, -1], mu), gq.Contact.pcwf([0, 0, -1], [0, 0, 1], mu)])
    T = np.zeros((6, 2))
    T[0, 0] = T[1, 1] = 1.0
    assert abs(g.task_scale(ellipsoid=T).scale - mu) < 1e-7
    assert g.task_scale(ellipsoid=np.eye(6)).scale == 0.0
    pts = np.array([[1.0, 0.0], [-0.5, 0.8], [-0.5, -0.8]])
    pg = gq.Grasp([gq.Contact.pcwf(q, -q / np.linalg.norm(q), 0.4) for q in pts])
    e = pg.task_scale(ellipsoid=np.eye(3))
    assert e.certified and abs(e.scale + gq.Grasp(pg_contacts(pts), torque_origin=[0, 0], length_scale=1).distance().d) < 1e-9
    w = pg.task_scale(wrenches=[[1, 0, 0], [0, 1, 0]])
    assert w.scale > 0 and w.worst in (0, 1)


def pg_contacts(pts):
    return [gq.Contact.pcwf(q, -q / np.linalg.norm(q), 0.4) for q in pts]


def test_bad_task_sets_raise_value_errors_by_name():
    g, *_ = closure_case(3, "pcwf")
    with pytest.raises(gq.ShapeError, match="ellipsoid"):
        g.task_scale(ellipsoid=np.eye(5))
    with pytest.raises(gq.NonFiniteError, match="ellipsoid"):
        g.task_scale(ellipsoid=np.full((6, 6), np.nan))
    with pytest.raises(gq.DegenerateError, match="rank"):
        g.task_scale(ellipsoid=np.zeros((6, 2)))
    with pytest.raises(gq.ShapeError, match="wrenches"):
        g.task_scale(wrenches=np.ones((2, 5)))
    with pytest.raises(gq.EmptyError, match="wrenches"):
        g.task_scale(wrenches=np.zeros((0, 6)))
    with pytest.raises(gq.NonFiniteError, match="about"):
        g.task_scale(ellipsoid=np.eye(6), about=[0, np.inf, 0])
    with pytest.raises(TypeError, match="exactly one"):
        g.task_scale()
    with pytest.raises(TypeError, match="exactly one"):
        g.task_scale(ellipsoid=np.eye(6), wrenches=np.eye(6))
