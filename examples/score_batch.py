"""Scoring many grasps at once: score_batch and distance_batch against one-grasp calls.

Both batch calls run on all cores with the GIL released and give, grasp for grasp, what the
one-grasp calls give: score_batch the measures of graspq.score (ZQ's d(0, W_c^1), d(0, W_c^M)
in the invariant and GraspIt! frames, LBR's stiffness Q), distance_batch the distance of
graspq.Grasp(...).distance.

Run: python examples/score_batch.py
"""

import pathlib

import numpy as np

import graspq as gq

HERE = pathlib.Path(__file__).resolve().parent
mesh = gq.Mesh.load(HERE / "objects" / "cuboid.obj")  # ZQ Example 1's 80 x 30 x 30 cuboid

# 200 grasps of 4 contacts sampled on the surface (area-weighted, inward normals).
B, m = 200, 4
p, n = mesh.sample_contacts(B * m, seed=7)
P, N = p.reshape(B, m, 3), n.reshape(B, m, 3)

batch = gq.score_batch(mesh, P, N, mu=0.5, tol=1e-3)  # a ScoreBatch of (B,) arrays
print(f"{len(batch)} grasps scored; {batch.force_closure.mean():.1%} are force closure")
print(f"best d(0, W_c^1) = {batch.w1.min():.4f}, best Q = {np.nanmax(batch.q):.4f}")
assert len(batch) == B and batch.w1.shape == (B,)
assert np.array_equal(batch.force_closure, batch.w1 < 0)
assert np.all(batch.wm <= batch.w1 + 1e-9)  # W_c^1 is inside W_c^M: |d_M| >= |d_1|

# The batch is the one-grasp score, grasp for grasp.
for g in range(0, B, 20):
    s = gq.score(mesh, P[g], N[g], mu=0.5, tol=1e-3)
    assert s.force_closure == batch.force_closure[g]
    for name in ("w1", "wm", "w1_graspit", "wm_graspit", "q"):
        assert abs(getattr(s, name) - getattr(batch, name)[g]) <= 1e-9 * (1 + abs(getattr(s, name))), name

# distance_batch: the distances alone, from numpy arrays (here with a full certificate).
d = gq.distance_batch(P, N, mu=0.5, criterion="w1", tol=1e-10)
for g in range(0, B, 20):
    r = gq.Grasp([gq.Contact.pcwf(P[g, i], N[g, i], 0.5) for i in range(m)]).distance("w1", tol=1e-10)
    assert abs(r.d - d[g]) <= 1e-9 * (1 + abs(r.d)), (g, r.d, d[g])
    assert abs(r.d - batch.w1[g]) <= 1e-2 * (1 + abs(r.d))  # the score's tol = 1e-3 certificate
print(f"distance_batch: {np.count_nonzero(d < 0)} of {B} force closure, first d = {np.round(d[:3], 4)}")

# Per-grasp friction coefficients broadcast: one mu per grasp, or one per contact.
mu = np.linspace(0.1, 1.0, B)
d_mu = gq.distance_batch(P, N, mu=mu, criterion="w1", tol=1e-10)
g = B - 1
r = gq.Grasp([gq.Contact.pcwf(P[g, i], N[g, i], mu[g]) for i in range(m)]).distance("w1", tol=1e-10)
assert abs(r.d - d_mu[g]) <= 1e-9 * (1 + abs(r.d))
print(f"with mu = {mu[g]:.1f} grasp {g} has d = {d_mu[g]:.4f}")
