"""Loads near the float range through the wheel: rays, contact forces and
task scales are unit-consistent from |w| = 1e-300 to 1e300, checked against the same load at
|w| = 1, and contacts far from the default torque origin are accepted as `distance` accepts them
(run from inside tests/python)."""

import numpy as np
import pytest

import graspq as gq

P = np.array([[4, 0, 0], [-4, 2, 0], [0, 6, 2], [2, -6, -4.0]])
N = -P / np.linalg.norm(P, axis=1, keepdims=True)
W = np.array([0.3, -0.5, 0.8, 0.2, -0.1, 0.4])


def grasp(scale=1.0):
    return gq.Grasp([gq.Contact.pcwf(scale * P[i], N[i], 0.5) for i in range(4)])


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b))


@pytest.mark.parametrize("k", [1e155, 1e300, 1e-250, 1e-300])
def test_rays_forces_and_task_scales_scale_with_the_load(k):
    g = grasp()
    r1, f1 = g.ray(-W), g.contact_forces(W)
    s1 = g.task_scale(wrenches=[-W])
    assert r1.t > 0.1 and f1.feasible and rel(f1.value * r1.t, 1.0) < 1e-7
    r = g.ray(-k * W)
    assert rel(r.t * k, r1.t) < 1e-7, (r.t * k, r1.t)
    f = g.contact_forces(k * W)
    assert f.feasible and f.solved and rel(f.value / k, f1.value) < 1e-7
    assert np.all(np.isfinite(f.forces)) and f.gap < 1e-6 * f.value
    s = g.task_scale(wrenches=[-k * W])
    assert rel(s.scale * k, s1.scale) < 1e-7
    e1 = g.task_scale(ellipsoid=np.eye(6))
    e = g.task_scale(ellipsoid=k * np.eye(6))
    assert e1.scale > 0 and rel(e.scale * k, e1.scale) < 1e-3, (e.scale * k, e1.scale)


def test_powers_of_two_give_the_same_bits():
    g = grasp()
    r1, f1 = g.ray(W, criterion="wm"), g.contact_forces(W, objective="max")
    for j in (-1000, -300, 300, 1000):
        k = 2.0**j
        assert g.ray(k * W, criterion="wm").t == r1.t / k
        assert g.contact_forces(k * W, objective="max").value == f1.value * k


def test_contacts_far_from_the_origin_are_accepted():
    lam = 1e101
    big = grasp(lam)
    assert big.distance("w1").force_closure
    w = np.concatenate([W[:3], W[3:] * lam])
    assert rel(big.ray(w).t, grasp().ray(W).t) < 1e-7
    assert big.contact_forces(w).feasible


def test_an_answer_no_float_holds_is_an_error():
    with pytest.raises(gq.OutOfRangeError, match=r"w\[2\] must be large enough"):
        grasp().ray(1e-320 * W)
    m = np.finfo(float).max
    with pytest.raises(gq.OutOfRangeError, match=r"w_ext\[2\] must be small enough"):
        grasp().contact_forces([0.5 * m, -0.5 * m, m, 0, 0, 0])
