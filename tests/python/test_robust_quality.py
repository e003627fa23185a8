"""Robust quality: the zero-noise limit, determinism, statistics against a numpy sampler
evaluated with gq.distance_batch, the batch, errors."""

import math

import numpy as np
import pytest

import graspq as gq


def four_finger():
    a = np.array([0.0, 1.7, 3.1, 4.6])
    p = np.stack([np.cos(a), np.sin(a), 0.3 * np.sin(2 * a)], axis=1)
    n = -p + np.array([0.0, 0.0, 0.1])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return p, n


def test_zero_noise_is_the_nominal_grasp():
    p, n = four_finger()
    for mu, fc in [(0.5, True), (0.0, False)]:
        d = gq.distance_batch(p[None], n[None], mu=mu)[0]
        r = gq.robust_quality(p, n, mu=mu, samples=12)
        assert r.samples == 12 and r.values.shape == (12,)
        assert np.all(r.values == d)
        assert r.p_force_closure == (1.0 if fc else 0.0)
        assert r.std == 0.0 and r.quantiles.shape == (5,) and np.all(r.quantiles == d)


def test_same_seed_same_bits_whatever_the_threads():
    p, n = four_finger()
    kw = dict(position_sigma=0.03, normal_sigma=0.1, mu_sigma=0.05, samples=30, seed=9)
    a = gq.robust_quality(p, n, mu=0.4, threads=1, **kw)
    b = gq.robust_quality(p, n, mu=0.4, threads=2, **kw)
    assert np.array_equal(a.values, b.values) and a.mean == b.mean and a.p_interval == b.p_interval
    c = gq.robust_quality(p, n, mu=0.4, threads=2, **{**kw, "seed": 10})
    assert not np.array_equal(a.values, c.values)


def test_statistics_agree_with_a_numpy_sampler():
    p, n = four_finger()
    mu, sp, sn, sm, k = 0.3, 0.08, 0.25, 0.15, 300
    r = gq.robust_quality(p, n, mu=mu, position_sigma=sp, normal_sigma=sn, mu_sigma=sm, samples=k, seed=5)
    rng = np.random.default_rng(2024)
    pp = p[None] + sp * rng.normal(size=(k, 4, 3))
    g = rng.normal(size=(k, 4, 3))
    g -= np.sum(g * n[None], axis=2, keepdims=True) * n[None]
    nn = n[None] + sn * g
    nn /= np.linalg.norm(nn, axis=2, keepdims=True)
    mus = np.maximum(0.0, mu + sm * rng.normal(size=k))
    d = gq.distance_batch(pp, nn, mu=mus)
    p_ref = np.mean(d < 0)
    assert 0.05 < p_ref < 0.95
    assert abs(r.p_force_closure - p_ref) <= 4 * math.sqrt(2 * p_ref * (1 - p_ref) / k)
    assert abs(r.mean - d.mean()) <= 4 * math.sqrt((r.std**2 + d.var(ddof=1)) / k)
    assert r.std == pytest.approx(np.std(r.values, ddof=1), rel=1e-12)
    assert np.allclose(r.quantiles, np.quantile(r.values, [0.05, 0.25, 0.5, 0.75, 0.95]), rtol=0, atol=1e-15)
    lo, hi = r.p_interval
    assert lo <= r.p_force_closure <= hi


def test_batch_equals_singles():
    p, n = four_finger()
    pb = np.stack([p, p * 1.1])
    nb = np.stack([n, n])
    kw = dict(position_sigma=0.02, normal_sigma=0.05, samples=10, seed=3)
    rs = gq.robust_quality_batch(pb, nb, mu=[0.4, 0.2], **kw)
    assert len(rs) == 2
    for k, mu in enumerate([0.4, 0.2]):
        s = gq.robust_quality(pb[k], nb[k], mu=mu, **kw)
        assert np.array_equal(s.values, rs[k].values)


@pytest.mark.parametrize(
    "kw, error",
    [
        (dict(position_sigma=-0.1), gq.OutOfRangeError),
        (dict(samples=0), gq.OutOfRangeError),
        (dict(normal_sigma=float("nan")), gq.NonFiniteError),
        (dict(criterion="w2"), gq.UnknownNameError),
    ],
)
def test_errors(kw, error):
    p, n = four_finger()
    with pytest.raises(error):
        gq.robust_quality(p, n, mu=0.4, **kw)


def test_an_object_reprojects_the_samples_mesh_or_primitive():
    a = np.array([0.0, 1.7, 3.1, 4.6])
    p = np.stack([np.cos(a), np.sin(a), 0.3 * np.sin(2 * a)], axis=1)
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    kw = dict(position_sigma=0.05, samples=40, seed=11)
    sphere = gq.Sphere([0, 0, 0], 1.0)
    exact = gq.robust_quality(p, -p, mu=0.5, object=sphere, **kw)
    meshed = gq.robust_quality(p, -p, mu=0.5, object=sphere.to_mesh(256), **kw)
    free = gq.robust_quality(p, -p, mu=0.5, **kw)
    # the primitive is projected exactly; a fine mesh of it agrees to its chord error
    assert abs(meshed.mean - exact.mean) < 2e-3 * abs(exact.mean)
    assert abs(free.mean - exact.mean) > 1e-6
    box = gq.Box([0, 0, 0], [1, 1, 1])
    assert np.isfinite(gq.robust_quality(p, -p, mu=0.5, object=box, **kw).mean)
    with pytest.raises(TypeError):
        gq.robust_quality(p, -p, mu=0.5, object="sphere", **kw)


def test_the_interval_contains_its_estimate_at_the_ends():
    """At p = 1 the Wilson upper end was 0.9999999999999998."""
    p, n = four_finger()
    for samples in (10, 13, 25, 100):
        always = gq.robust_quality(p, n, mu=0.5, samples=samples)
        assert always.p_force_closure == 1.0 and always.p_interval[1] == 1.0
        assert always.p_interval[0] <= 1.0
        never = gq.robust_quality(p, n, mu=0.0, samples=samples)
        assert never.p_force_closure == 0.0 and never.p_interval[0] == 0.0
    r = gq.robust_quality(p, n, mu=0.3, position_sigma=0.08, normal_sigma=0.25, samples=40, seed=5)
    lo, hi = r.p_interval
    assert 0.0 <= lo <= r.p_force_closure <= hi <= 1.0

