#!/usr/bin/env python3
"""graspq vs scipy's qhull (GraspIt!'s epsilon), side by side on the same seeded grasps.

For each contact count (4, 8, 16) it draws random PCwF grasps (mu = 0.5, points uniform on the
unit sphere, inward normals, a random first tangent passed to both sides), builds the 8-edge
linearised primitive wrenches exactly as GraspIt!/Dex-Net do (edge j = n + mu (cos t_j o +
sin t_j t), wrench (f, (r - o) x f / L) with o = 0, L = 1), and computes

* scipy: the qhull epsilon = smallest facet offset of the convex hull (0 if not force closure);
* graspq: -d(0, W_c^1) of the same linearised grasp (classic form), and the exact-cone value,
  with the default certificate (tol 1e-10) and with a loose one (`--tol`, default 1e-3; the
  value is the same up to ~1e-9 in nearly every grasp, only the certificate is wider).

It checks that the two epsilons agree (1e-9 relative for force-closure grasps) and prints, for
this one run, the mean time per grasp of a whole batch with the ratio of those means, then the
median time per grasp with each grasp timed alone (graspq as a batch of one: the ~µs Python
call is included) with the ratio of the medians. scipy is a benchmark-only
dependency: `pip install scipy` next to the graspq wheel.

    python benches/compare_qhull.py [--count 50] [--seed 1] [--tol 1e-3]
"""

import argparse
import time

import numpy as np
from scipy.spatial import ConvexHull

import graspq as gq


def grasps(rng, count, m):
    p = rng.normal(size=(count, m, 3))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    n = -p
    t = rng.normal(size=(count, m, 3))
    t -= np.sum(t * n, axis=2, keepdims=True) * n
    t /= np.linalg.norm(t, axis=2, keepdims=True)
    return p, n, t


def qhull_epsilon(p, n, t, mu, edges):
    t2 = np.cross(n, t)
    th = 2 * np.pi * np.arange(edges) / edges
    f = n[:, None, :] + mu * (np.cos(th)[None, :, None] * t[:, None, :] + np.sin(th)[None, :, None] * t2[:, None, :])
    tau = np.cross(p[:, None, :], f)
    w = np.concatenate([f, tau], axis=2).reshape(-1, 6)
    try:
        hull = ConvexHull(w)
    except Exception:
        return 0.0
    off = -hull.equations[:, -1]
    return float(off.min()) if off.min() > 0 else 0.0


def median_time(fn, count):
    """Median over k of the time of fn(k), seconds."""
    ts = []
    for k in range(count):
        t0 = time.perf_counter()
        fn(k)
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--edges", type=int, default=8)
    ap.add_argument("--tol", type=float, default=1e-3)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    mu = 0.5
    print(f"{args.count} random PCwF grasps per row, mu = {mu}, {args.edges}-edge cones, seed {args.seed}")
    print("mean per grasp over a batch:")
    medians = []
    print(f"{'m':>3} {'FC':>6} {'max rel diff':>13} {'qhull ms':>10} {'graspq lin ms':>14} {'ratio':>8} {'graspq exact ms':>16} {'ratio':>8} {'exact tol=' + format(args.tol, 'g') + ' ms':>19} {'ratio':>8}")
    for m in (4, 8, 16):
        p, n, t = grasps(rng, args.count, m)
        t0 = time.perf_counter()
        eps = np.array([qhull_epsilon(p[k], n[k], t[k], mu, args.edges) for k in range(args.count)])
        tq = (time.perf_counter() - t0) / args.count
        t0 = time.perf_counter()
        d = gq.distance_batch(p, n, mu, tangents=t, torque_origin=[0.0, 0.0, 0.0], length_scale=1.0, cone_edges=args.edges, threads=1)
        tg = (time.perf_counter() - t0) / args.count
        t0 = time.perf_counter()
        gq.distance_batch(p, n, mu, tangents=t, torque_origin=[0.0, 0.0, 0.0], length_scale=1.0, threads=1)
        te = (time.perf_counter() - t0) / args.count
        t0 = time.perf_counter()
        gq.distance_batch(p, n, mu, tangents=t, torque_origin=[0.0, 0.0, 0.0], length_scale=1.0, threads=1, tol=args.tol)
        tl = (time.perf_counter() - t0) / args.count
        fc = eps > 0
        ours = np.where(d < 0, -d, 0.0)
        rel = np.abs(ours[fc] - eps[fc]) / eps[fc] if fc.any() else np.zeros(1)
        mismatch = int(np.sum((d < 0) != fc))
        print(f"{m:>3} {int(fc.sum()):>3}/{args.count:<3} {rel.max():>13.2e} {tq * 1e3:>10.3f} {tg * 1e3:>14.3f} {tq / tg:>8.1f} {te * 1e3:>16.3f} {tq / te:>8.1f} {tl * 1e3:>19.3f} {tq / tl:>8.1f}")
        if rel.max() > 1e-9 or mismatch:
            raise SystemExit(f"epsilon mismatch for m = {m}: max rel diff {rel.max():.3e}, {mismatch} closure disagreements")
        frame = dict(torque_origin=[0.0, 0.0, 0.0], length_scale=1.0, threads=1)
        one = lambda k, **kw: gq.distance_batch(p[k : k + 1], n[k : k + 1], mu, tangents=t[k : k + 1], **frame, **kw)
        mq = median_time(lambda k: qhull_epsilon(p[k], n[k], t[k], mu, args.edges), args.count)
        mg = median_time(lambda k: one(k, cone_edges=args.edges), args.count)
        me = median_time(lambda k: one(k), args.count)
        ml = median_time(lambda k: one(k, tol=args.tol), args.count)
        medians.append((m, mq, mg, me, ml))
    print("median per grasp, each grasp timed alone:")
    print(f"{'m':>3} {'qhull ms':>10} {'graspq lin ms':>14} {'ratio':>8} {'graspq exact ms':>16} {'ratio':>8} {'exact tol=' + format(args.tol, 'g') + ' ms':>19} {'ratio':>8}")
    for m, mq, mg, me, ml in medians:
        print(f"{m:>3} {mq * 1e3:>10.3f} {mg * 1e3:>14.3f} {mq / mg:>8.1f} {me * 1e3:>16.3f} {mq / me:>8.1f} {ml * 1e3:>19.3f} {mq / ml:>8.1f}")


if __name__ == "__main__":
    main()
