"""The minimal friction mu* for force closure: closed forms, the bracket with Grasp.distance,
the batch against single calls, errors."""

import math

import numpy as np
import pytest

import graspq as gq


def fc(points, normals, mu, make=gq.Contact.pcwf):
    """Force closure certified by the distance: its upper bound is negative."""
    g = gq.Grasp([make(p, n, mu) for p, n in zip(points, normals)])
    return g.distance(tol=1e-10).bound < 0.0


def tilted_pair(theta):
    n = [math.cos(theta), math.sin(theta)]
    return [[-1.0, 0.0], [1.0, 0.0]], [n, [-n[0], -n[1]]]


@pytest.mark.parametrize("theta", [0.1, 0.4, 1.0])
def test_planar_tilted_pair_needs_tan_theta(theta):
    p, n = tilted_pair(theta)
    g = gq.Grasp([gq.Contact.pcwf(pi, ni, 0.1) for pi, ni in zip(p, n)])
    mu = g.min_friction()
    assert mu == pytest.approx(math.tan(theta), rel=2e-9)
    lower, upper, certified = g.min_friction_interval()
    assert certified and lower <= mu <= upper <= lower * (1 + 1e-9)
    assert fc(p, n, mu * (1 + 1e-6))
    assert not fc(p, n, mu * (1 - 1e-6))


def test_two_point_contacts_in_space_need_infinite_friction():
    g = gq.Grasp([gq.Contact.pcwf([-1, 0, 0], [1, 0, 0], 0.5), gq.Contact.pcwf([1, 0, 0], [-1, 0, 0], 0.5)])
    assert g.min_friction() == math.inf


def random_grasps(b, m, seed):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(b, m, 3))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    n = -p + 0.4 * rng.normal(size=(b, m, 3))
    n /= np.linalg.norm(n, axis=2, keepdims=True)
    return p, n


@pytest.mark.parametrize("contact", ["pcwf", "sfcl", "sfce"])
def test_bracket_and_batch_equals_singles(contact):
    p, n = random_grasps(6, 4, seed=11)
    mu_s = 0.05
    make = {
        "pcwf": gq.Contact.pcwf,
        "sfcl": lambda p, n, mu: gq.Contact.sfcl(p, n, mu, mu_s),
        "sfce": lambda p, n, mu: gq.Contact.sfce(p, n, mu, mu_s),
    }[contact]
    batch = gq.min_friction_batch(p, n, contact=contact, mu_s=mu_s, threads=2)
    assert batch.shape == (6,)
    assert np.array_equal(batch, gq.min_friction_batch(p, n, contact=contact, mu_s=mu_s, threads=1))
    finite = 0
    for k in range(6):
        g = gq.Grasp([make(pi, ni, 1.0) for pi, ni in zip(p[k], n[k])])
        assert g.min_friction() == batch[k]
        lower, upper, _ = g.min_friction_interval()
        if math.isfinite(upper) and lower > 0:
            finite += 1
            assert fc(p[k], n[k], upper * (1 + 1e-6), make)
            assert not fc(p[k], n[k], lower * (1 - 1e-6), make)
    assert finite >= 2


def test_errors_raise_the_value_error_subclasses():
    p, n = random_grasps(2, 3, seed=1)
    with pytest.raises(gq.ShapeError):
        gq.min_friction_batch(p, n[:, :2])
    with pytest.raises(gq.UnknownNameError):
        gq.min_friction_batch(p, n, contact="sticky")
    bad = p.copy()
    bad[1, 2, 0] = np.nan
    with pytest.raises(gq.NonFiniteError):
        gq.min_friction_batch(bad, n)
    with pytest.raises(gq.OutOfRangeError):
        gq.min_friction_batch(p, n, contact="sfcl", mu_s=-1.0)
