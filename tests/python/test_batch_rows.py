"""Batches that keep their good rows: ``on_error="skip"`` on every batch call of the wheel.

A batch with bad grasps of several kinds (a NaN point, a normal that is not unit, a negative
``mu``, contacts all at one point) returns its other rows, equal to the calls on each grasp alone,
and lists the bad ones by row, in order, with the exception a single call raises; the default
``on_error="raise"`` raises the first of them, as before."""

from pathlib import Path

import numpy as np
import pytest

import graspq as gq

OBJECTS = Path(__file__).resolve().parents[2] / "examples" / "objects"
BAD = [1, 4, 5, 9]


def spoiled(b: int = 12, seed: int = 5):
    """`b` random 4-contact grasps on the unit sphere, `mu` per contact, and grasps 1, 4, 5, 9
    spoiled four different ways."""
    r = np.random.default_rng(seed)
    v = r.normal(size=(b, 4, 3))
    v /= np.linalg.norm(v, axis=2, keepdims=True)
    p, n, mu = v.copy(), -v, np.full((b, 4), 0.5)
    p[1, 2, 1] = np.nan
    n[4, 0] *= 2.0
    mu[5, 3] = -0.1
    p[9, :] = p[9, 0]
    n[9, :] = n[9, 0]
    return p, n, mu


def test_distance_batch_skips_bad_rows_and_keeps_the_others():
    p, n, mu = spoiled()
    with pytest.raises(gq.NonFiniteError, match=r"^points\[1, 2\] is not finite"):
        gq.distance_batch(p, n, mu=mu)
    for crit in ("w1", "wm"):
        d, u, errors = gq.distance_batch(p, n, mu=mu, criterion=crit, return_u=True, on_error="skip")
        assert [g for g, _ in errors] == BAD
        kinds = [type(e) for _, e in errors]
        assert kinds == [gq.NonFiniteError, gq.NotUnitError, gq.OutOfRangeError, gq.DegenerateError]
        assert str(errors[1][1]).startswith("normals[4, 0] has norm")
        assert str(errors[2][1]) == "mu[5, 3] must be >= 0 (got -0.1)"
        assert str(errors[3][1]).startswith("grasp 9: ")
        assert np.isnan(d[BAD]).all() and np.isnan(u[BAD]).all()
        for g in sorted(set(range(len(p))) - set(BAD)):
            alone = gq.distance_batch(p[g : g + 1], n[g : g + 1], mu=mu[g : g + 1], criterion=crit)
            assert d[g] == alone[0]
        d_only, errors_only = gq.distance_batch(p, n, mu=mu, criterion=crit, on_error="skip")
        assert np.array_equal(d_only, d, equal_nan=True) and len(errors_only) == len(BAD)
    with pytest.raises(gq.UnknownNameError, match="on_error"):
        gq.distance_batch(p, n, on_error="ignore")


def test_min_friction_and_robust_quality_batches_skip_bad_rows():
    p, n, mu = spoiled(10)
    mu_star, errors = gq.min_friction_batch(p, n, on_error="skip")
    assert [g for g, _ in errors] == [1, 4, 9]  # mu* takes no mu
    assert np.isnan(mu_star[[1, 4, 9]]).all()
    for g in (0, 2, 3, 5, 6, 7, 8):
        assert mu_star[g] == gq.min_friction_batch(p[g : g + 1], n[g : g + 1])[0]
    kw = dict(position_sigma=0.01, normal_sigma=0.02, samples=8, seed=3)
    with pytest.raises(gq.NonFiniteError):
        gq.robust_quality_batch(p, n, mu=mu, **kw)
    qs, errors = gq.robust_quality_batch(p, n, mu=mu, on_error="skip", **kw)
    assert [g for g, _ in errors] == BAD
    assert [q is None for q in qs] == [g in BAD for g in range(10)]
    for g in (0, 2, 3, 6):
        alone = gq.robust_quality_batch(p[g : g + 1], n[g : g + 1], mu=mu[g : g + 1], **kw)[0]
        assert np.array_equal(qs[g].values, alone.values) and qs[g].mean == alone.mean


def test_score_batch_skips_bad_rows():
    mesh = gq.Mesh.load(OBJECTS / "cuboid.obj")
    p, n = mesh.sample_contacts(40, seed=2)
    p, n = p.reshape(10, 4, 3).copy(), n.reshape(10, 4, 3).copy()
    p[3, 1, 0] = np.inf
    n[6, 2] = 0.0
    with pytest.raises(gq.NonFiniteError, match=r"^points\[3, 1\]"):
        gq.score_batch(mesh, p, n, tol=1e-3)
    s, errors = gq.score_batch(mesh, p, n, tol=1e-3, on_error="skip")
    assert [g for g, _ in errors] == [3, 6]
    assert len(s) == 10 and np.isnan(s.w1[[3, 6]]).all() and not s.force_closure[[3, 6]].any()
    assert np.isnan(s.q[[3, 6]]).all()
    ok = [0, 1, 2, 4, 5, 7, 8, 9]
    ref = gq.score_batch(mesh, p[ok], n[ok], tol=1e-3)
    for c in ("w1", "wm", "w1_graspit", "wm_graspit", "q", "force_closure"):
        assert np.array_equal(getattr(s, c)[ok], getattr(ref, c)), c
