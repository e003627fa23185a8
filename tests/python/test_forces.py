"""Ray shooting and least contact forces against an independent cvxpy
model written here from the raw points and normals (cvxpy is a test-only dependency), plus the
identities sum f_n = 1/t_w1(-w_ext), max f_n = 1/t_wm(-w_ext) and t(-u*) = -d (run from inside
tests/python)."""

import numpy as np
import pytest

import graspq as gq

cp = pytest.importorskip("cvxpy")

KINDS = ["fpc", "pcwf", "sfcl", "sfce"]
HALF = np.array([1.0, 0.7, 0.5])


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def box_contacts(rng, m):
    """m contacts on the faces of a box (half sizes HALF), inward normals."""
    p, n = [], []
    for i in range(m):
        axis, sign = (i % 6) // 2, (1.0 if i % 2 == 0 else -1.0)
        x = (rng.uniform(-0.9, 0.9, 3)) * HALF
        x[axis] = sign * HALF[axis]
        v = np.zeros(3)
        v[axis] = -sign
        p.append(x)
        n.append(v)
    return np.array(p), np.array(n)


def make_grasp(kind, p, n, mu, mu_s, **frame):
    def one(i):
        if kind == "fpc":
            return gq.Contact.fpc(p[i], n[i])
        if kind == "pcwf":
            return gq.Contact.pcwf(p[i], n[i], mu[i])
        return getattr(gq.Contact, kind)(p[i], n[i], mu[i], mu_s[i])

    return gq.Grasp([one(i) for i in range(len(p))], **frame)


def closure_case(seed, kind):
    """A force-closure spatial grasp in a random frame: (grasp, p, n, mu, mu_s, about)."""
    rng = np.random.default_rng(seed)
    m = 9 if kind == "fpc" else 4
    for _ in range(500):
        p, n = box_contacts(rng, m)
        rot, shift = random_rotation(rng), rng.uniform(-3, 3, 3)
        p, n = p @ rot.T + shift, n @ rot.T
        about = shift + rng.uniform(-0.3, 0.3, 3)
        mu = rng.uniform(0.2, 0.7, m)
        mu_s = rng.uniform(0.05, 0.25, m)
        g = make_grasp(kind, p, n, mu, mu_s, torque_origin=about, length_scale=1.0)
        if g.distance().force_closure:
            return g, p, n, mu, mu_s, about
    raise AssertionError("no force-closure grasp")


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def cvx_contacts(kind, p, n, mu, mu_s, about):
    """The independent model: per contact a world force f and spin s in the cone of ZQ
    eqs. 1-4; returns (wrench expression, normal forces, constraints)."""
    cons, fns, wrench = [], [], 0
    for i in range(len(p)):
        f = cp.Variable(3)
        s = cp.Variable()
        fn = n[i] @ f
        ft = f - np.outer(n[i], n[i]) @ f
        if kind == "fpc":
            cons += [ft == 0, fn >= 0, s == 0]
        elif kind == "pcwf":
            cons += [cp.norm(ft) <= mu[i] * fn, s == 0]
        elif kind == "sfcl":
            cons += [cp.norm(ft) / mu[i] + cp.abs(s) / mu_s[i] <= fn]
        else:
            cons += [cp.norm(cp.hstack([ft / mu[i], s / mu_s[i]])) <= fn]
        torque = skew(p[i] - about) @ f + s * n[i]
        wrench = wrench + cp.hstack([f, torque])
        fns.append(fn)
    return wrench, fns, cons


def cvx_ray(kind, p, n, mu, mu_s, about, w, criterion):
    wrench, fns, cons = cvx_contacts(kind, p, n, mu, mu_s, about)
    t = cp.Variable()
    cons.append(wrench == t * w)
    cons += [sum(fns) <= 1] if criterion == "w1" else [fn <= 1 for fn in fns]
    prob = cp.Problem(cp.Maximize(t), cons)
    prob.solve()
    return prob.value


def cvx_forces(kind, p, n, mu, mu_s, about, w_ext, objective):
    wrench, fns, cons = cvx_contacts(kind, p, n, mu, mu_s, about)
    cons.append(wrench + w_ext == 0)
    obj = sum(fns) if objective == "sum" else cp.max(cp.hstack(fns))
    prob = cp.Problem(cp.Minimize(obj), cons)
    prob.solve()
    return prob.value


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b))


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("criterion,objective", [("w1", "sum"), ("wm", "max")])
def test_ray_and_forces_match_an_independent_cvxpy_model(kind, criterion, objective):
    for seed in range(3):
        g, p, n, mu, mu_s, about = closure_case(100 * seed + KINDS.index(kind), kind)
        rng = np.random.default_rng(seed)
        w = rng.normal(size=6)
        r = g.ray(w, about=about, criterion=criterion)
        assert r.solved and r.t > 0
        assert rel(r.t, cvx_ray(kind, p, n, mu, mu_s, about, w, criterion)) < 1e-6
        f = g.contact_forces(w, about=about, objective=objective)
        assert f.feasible and f.solved
        assert rel(f.value, cvx_forces(kind, p, n, mu, mu_s, about, w, objective)) < 1e-6
        assert f.forces.shape == (len(p), 3) and f.spins.shape == (len(p),)
        # balance residual from the raw data
        F = f.forces.sum(axis=0)
        T = sum(np.cross(p[i] - about, f.forces[i]) + f.spins[i] * n[i] for i in range(len(p)))
        assert np.allclose(np.concatenate([F, T]), -w, atol=1e-7 * np.linalg.norm(w))


def planar_case(seed, kind):
    rng = np.random.default_rng(seed)
    m = 6 if kind == "fpc" else 3
    half = np.array([1.0, 0.6])
    for _ in range(500):
        p, n = [], []
        for i in range(m):
            axis, sign = (i % 4) // 2, (1.0 if i % 2 == 0 else -1.0)
            x = rng.uniform(-0.9, 0.9, 2) * half
            x[axis] = sign * half[axis]
            v = np.zeros(2)
            v[axis] = -sign
            p.append(x)
            n.append(v)
        a = rng.uniform(0, 2 * np.pi)
        rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
        shift = rng.uniform(-3, 3, 2)
        p, n = np.array(p) @ rot.T + shift, np.array(n) @ rot.T
        mu = rng.uniform(0.2, 0.7, m)
        about = shift + rng.uniform(-0.3, 0.3, 2)
        cs = [gq.Contact.fpc(p[i], n[i]) if kind == "fpc" else gq.Contact.pcwf(p[i], n[i], mu[i]) for i in range(m)]
        g = gq.Grasp(cs, torque_origin=about, length_scale=1.0)
        if g.distance().force_closure:
            return g, p, n, mu, about
    raise AssertionError("no planar force-closure grasp")


def cvx_planar(kind, p, n, mu, about, w, criterion=None, objective=None):
    cons, fns, wrench = [], [], 0
    for i in range(len(p)):
        fn, ft = cp.Variable(), cp.Variable()
        tan = np.array([-n[i][1], n[i][0]])
        f = fn * n[i] + ft * tan
        cons += [ft == 0, fn >= 0] if kind == "fpc" else [cp.abs(ft) <= mu[i] * fn]
        r = p[i] - about
        wrench = wrench + cp.hstack([f[0], f[1], r[0] * f[1] - r[1] * f[0]])
        fns.append(fn)
    if criterion is not None:
        t = cp.Variable()
        cons.append(wrench == t * w)
        cons += [sum(fns) <= 1] if criterion == "w1" else [fn <= 1 for fn in fns]
        prob = cp.Problem(cp.Maximize(t), cons)
    else:
        cons.append(wrench + w == 0)
        obj = sum(fns) if objective == "sum" else cp.max(cp.hstack(fns))
        prob = cp.Problem(cp.Minimize(obj), cons)
    prob.solve()
    return prob.value


@pytest.mark.parametrize("kind", ["fpc", "pcwf"])
@pytest.mark.parametrize("criterion,objective", [("w1", "sum"), ("wm", "max")])
def test_planar_matches_cvxpy(kind, criterion, objective):
    for seed in range(3):
        g, p, n, mu, about = planar_case(seed, kind)
        w = np.random.default_rng(seed + 50).normal(size=3)
        r = g.ray(w, about=about, criterion=criterion)
        assert r.forces.shape == (len(p), 2)
        assert rel(r.t, cvx_planar(kind, p, n, mu, about, w, criterion=criterion)) < 1e-6
        f = g.contact_forces(w, about=about, objective=objective)
        assert rel(f.value, cvx_planar(kind, p, n, mu, about, w, objective=objective)) < 1e-6


@pytest.mark.parametrize("kind", KINDS)
def test_identities(kind):
    g, p, n, mu, mu_s, about = closure_case(7 + KINDS.index(kind), kind)
    w_ext = np.random.default_rng(1).normal(size=6)
    for criterion, objective in [("w1", "sum"), ("wm", "max")]:
        f = g.contact_forces(w_ext, about=about, objective=objective)
        r = g.ray(-w_ext, about=about, criterion=criterion)
        assert rel(f.value, 1.0 / r.t) < 1e-7
        d = g.distance(criterion, tol=1e-10)
        assert rel(g.ray(-d.u, about=about, criterion=criterion).t, -d.d) < 1e-7


def test_infeasible_and_errors():
    g = gq.Grasp([gq.Contact.fpc([-1, 0, 0], [1, 0, 0]), gq.Contact.fpc([1, 0, 0], [-1, 0, 0])])
    f = g.contact_forces([0, 1, 0, 0, 0, 0])
    assert not f.feasible and f.value == np.inf and f.gap == 0.0
    assert np.all(f.forces == 0)
    assert g.ray([0, 0, 1, 0, 0, 0]).t == 0.0
    with pytest.raises(gq.NonFiniteError, match=r"w\[2\]"):
        g.ray([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(gq.OutOfRangeError, match="w"):
        g.ray(np.zeros(6))
    with pytest.raises(gq.NonFiniteError, match="about"):
        g.contact_forces(np.ones(6), about=[0, np.inf, 0])
    with pytest.raises(gq.ShapeError):
        g.ray(np.ones(3))
    with pytest.raises(gq.UnknownNameError):
        g.contact_forces(np.ones(6), objective="min")
