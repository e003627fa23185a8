#!/usr/bin/env python3
"""graspq vs scipy's qhull (GraspIt!'s epsilon), side by side on the same grasps, in one run.

Two grasp sets:

* **random**: for 4, 8 and 16 contacts, seeded PCwF grasps (mu = 0.5, points uniform on the unit
  sphere, inward normals, a random first tangent passed to both sides);
* **symmetric**: the grasps people try first and where an exact method has ties to break — ZQ
  Example 1's cuboid at several `s1 + s2`, regular tetrahedral and octahedral contacts on a
  sphere, three contacts at 120° round a cylinder, and two antipodal pairs on a box at several
  offsets (crossed, and both on the same pair of faces as a two-fingered parallel jaw).

For every grasp it builds the 8-edge linearised primitive wrenches exactly as GraspIt!/Dex-Net do
(edge j = n + mu (cos t_j o + sin t_j t), wrench (f, r x f) with the torque origin at 0 and unit
length), and computes

* scipy: the qhull epsilon = smallest facet offset of the convex hull (0 if not force closure);
* graspq: -d(0, W_c^1) of the same linearised grasp (it must agree with qhull to 1e-9), and the
  exact-cone `W_c^1` and `W_c^M` at the default certificate (tol 1e-4) and in audit mode
  (tol 1e-10).

It prints the same-run ratios that the speed targets are stated in (batch means, one thread),
two threads against one, and how often the default's `d` differs from the audit value by more
than 1e-9 relative. Only a disagreement with qhull fails the run; the targets are reported.
scipy is a benchmark-only dependency: `pip install scipy` next to the graspq wheel.

    python benches/compare_qhull.py [--count 50] [--seed 1] [--repeat 5]
"""

import argparse
import time

import numpy as np
from scipy.spatial import ConvexHull

import graspq as gq

MU = 0.5
FRAME = dict(torque_origin=[0.0, 0.0, 0.0], length_scale=1.0)
AUDIT = 1e-10


def random_grasps(rng, count, m):
    p = rng.normal(size=(count, m, 3))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    n = -p
    t = rng.normal(size=(count, m, 3))
    t -= np.sum(t * n, axis=2, keepdims=True) * n
    t /= np.linalg.norm(t, axis=2, keepdims=True)
    return p, n, t


def tangent_of(n):
    """A deterministic unit tangent of n (the axis least aligned with n, projected)."""
    a = np.eye(3)[int(np.argmin(np.abs(n)))]
    t = a - np.dot(a, n) * n
    return t / np.linalg.norm(t)


def symmetric_grasps():
    """(name, points, normals) of the symmetric set; the normals point into the object."""
    out = []
    hx, hy, hz = 40.0, 15.0, 15.0  # ZQ Example 1's cuboid, mm
    for s in (0.0, 20.0, 40.0, 60.0, 80.0):
        p = [(s, hy, 0), (s, -hy, 0), (0, 0, hz), (0, 0, -hz)]
        n = [(0, -1, 0), (0, 1, 0), (0, 0, -1), (0, 0, 1)]
        out.append((f"zq cuboid s1+s2={s:g}", p, n))
    tetra = np.array([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]) / np.sqrt(3)
    out.append(("sphere tetrahedral", tetra, -tetra))
    octa = np.vstack([np.eye(3), -np.eye(3)])
    out.append(("sphere octahedral", octa, -octa))
    th = 2 * np.pi * np.arange(3) / 3
    cyl = np.stack([np.cos(th), np.sin(th), np.zeros(3)], axis=1)
    out.append(("cylinder 3 at 120deg", cyl, -cyl))
    bx, by, bz = 1.0, 0.5, 0.5
    for a, b in ((0.0, 0.0), (0.3, 0.0), (0.5, 0.5), (0.8, -0.2)):
        p = [(a, by, 0), (a, -by, 0), (-b, 0, bz), (-b, 0, -bz)]
        n = [(0, -1, 0), (0, 1, 0), (0, 0, -1), (0, 0, 1)]
        out.append((f"box crossed pairs {a:g},{b:g}", p, n))
    for a in (0.2, 0.6):
        p = [(a, by, 0), (a, -by, 0), (-a, by, 0), (-a, -by, 0)]
        n = [(0, -1, 0), (0, 1, 0), (0, -1, 0), (0, 1, 0)]
        out.append((f"box parallel jaw +-{a:g}", p, n))
    res = []
    for name, p, n in out:
        p = np.asarray(p, float)
        n = np.asarray(n, float)
        t = np.array([tangent_of(v) for v in n])
        res.append((name, p, n, t))
    return res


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


def mean_time(fn, repeat):
    """The smallest over `repeat` runs of fn()'s time, seconds, with fn's last result.

    The minimum of a few repeats is the least noisy estimate of a batch's cost on a shared
    machine; each run is itself a mean over a whole batch."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def distances(p, n, t, criterion="w1", **kw):
    return gq.distance_batch(p, n, mu=MU, criterion=criterion, tangents=t, **FRAME, **kw)


def check_epsilon(label, eps, d):
    fc = eps > 0
    ours = np.where(d < 0, -d, 0.0)
    rel = np.abs(ours[fc] - eps[fc]) / eps[fc] if fc.any() else np.zeros(1)
    mismatch = int(np.sum((d < 0) != fc))
    if rel.max() > 1e-9 or mismatch:
        raise SystemExit(f"epsilon mismatch for {label}: max rel diff {rel.max():.3e}, {mismatch} closure disagreements")
    return int(fc.sum()), float(rel.max())


def differs(a, b):
    """How many entries of a differ from b by more than 1e-9 relative."""
    return int(np.sum(np.abs(a - b) > 1e-9 * np.maximum(np.abs(b), 1e-300)))


def random_rows(args):
    rng = np.random.default_rng(args.seed)
    print(f"random: {args.count} PCwF grasps per row, mu = {MU}, {args.edges}-edge cones, seed {args.seed}; "
          f"batch mean per grasp (best of {args.repeat}), one thread unless stated")
    head = (f"{'m':>3} {'FC':>7} {'qhull ms':>9} {'8-edge':>7} {'w1 ms':>8} {'vs qhull':>9} "
            f"{'audit ms':>9} {'vs qhull':>9} {'wm/w1':>6} {'2 thr':>6} {'d moved':>8} {'d<0? ms':>8} {'d<med? ms':>9}")
    print(head)
    rows = []
    for m in (4, 8, 16):
        p, n, t = random_grasps(rng, args.count, m)
        tq, eps = mean_time(lambda: np.array([qhull_epsilon(p[k], n[k], t[k], MU, args.edges) for k in range(args.count)]), args.repeat)
        tg, dl = mean_time(lambda: distances(p, n, t, cone_edges=args.edges, threads=1), args.repeat)
        fc, _ = check_epsilon(f"m = {m}", eps, dl)
        te, d1 = mean_time(lambda: distances(p, n, t, threads=1), args.repeat)
        ta, d1a = mean_time(lambda: distances(p, n, t, threads=1, tol=AUDIT), args.repeat)
        tm, dm = mean_time(lambda: distances(p, n, t, "wm", threads=1), args.repeat)
        _, dma = mean_time(lambda: distances(p, n, t, "wm", threads=1, tol=AUDIT), 1)
        t2, _ = mean_time(lambda: distances(p, n, t, threads=2), args.repeat)
        moved = differs(d1, d1a) + differs(dm, dma)
        # threshold queries: "is it force closure?" and "is it better than the median?"
        tau = float(np.median(d1))
        tz, dz = mean_time(lambda: distances(p, n, t, threads=1, threshold=0.0), args.repeat)
        tt, dt = mean_time(lambda: distances(p, n, t, threads=1, threshold=tau), args.repeat)
        wrong = int(np.sum((dz < 0) != (d1a < 0)) + np.sum((dt < tau) != (d1a < tau)))
        if wrong:
            raise SystemExit(f"threshold queries disagree with the audit values on {wrong} grasps (m = {m})")
        rows.append((m, tq / tg, tq / te, tm / te, te / t2, moved, te / tz, te / tt))
        print(f"{m:>3} {fc:>3}/{args.count:<3} {tq / args.count * 1e3:>9.3f} {tq / tg:>6.0f}x {te / args.count * 1e3:>8.3f} "
              f"{tq / te:>8.1f}x {ta / args.count * 1e3:>9.3f} {tq / ta:>8.1f}x {tm / te:>6.2f} {te / t2:>5.2f}x "
              f"{moved:>4}/{2 * args.count} {tz / args.count * 1e3:>8.3f} {tt / args.count * 1e3:>9.3f}")
    return rows


def symmetric_rows(args):
    print(f"\nsymmetric: each grasp timed alone (best of {args.repeat}), mu = {MU}, one thread, default tol")
    print(f"{'grasp':<28} {'FC':>3} {'qhull ms':>9} {'w1 ms':>8} {'vs qhull':>9} {'wm ms':>8} {'audit w1 ms':>12} {'d moved':>8}")
    rows = []
    for name, p, n, t in symmetric_grasps():
        P, N, T = p[None], n[None], t[None]
        tq, eps = mean_time(lambda: qhull_epsilon(p, n, t, MU, args.edges), args.repeat)
        dl = distances(P, N, T, cone_edges=args.edges, threads=1)
        check_epsilon(name, np.array([eps]), dl)
        tw, d1 = mean_time(lambda: distances(P, N, T, threads=1), args.repeat)
        tm, _ = mean_time(lambda: distances(P, N, T, "wm", threads=1), args.repeat)
        ta, d1a = mean_time(lambda: distances(P, N, T, threads=1, tol=AUDIT), max(1, args.repeat // 2))
        rows.append((name, tq, tw))
        print(f"{name:<28} {'yes' if d1[0] < 0 else 'no':>3} {tq * 1e3:>9.3f} {tw * 1e3:>8.3f} {tq / tw:>8.1f}x "
              f"{tm * 1e3:>8.3f} {ta * 1e3:>12.3f} {differs(d1, d1a):>8}")
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--edges", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    rand = random_rows(args)
    sym = symmetric_rows(args)
    times = np.array([tw for _, _, tw in sym])
    worst = min(sym, key=lambda r: r[1] / r[2])
    print("\nspeed targets (same run):")
    print(f"  1. exact w1 >= 50x qhull (batch mean): " + ", ".join(f"m={m}: {r:.1f}x" for m, _, r, *_ in rand))
    print(f"  2. symmetric: every grasp >= 5x qhull: worst {worst[0]} at {worst[1] / worst[2]:.2f}x; "
          f"slowest / median = {times.max() / np.median(times):.1f} (target <= 20)")
    print(f"  3. wm <= 3x w1: " + ", ".join(f"m={m}: {r:.2f}" for m, _, _, r, *_ in rand))
    print(f"  4. 8-edge >= 50x qhull: " + ", ".join(f"m={m}: {r:.0f}x" for m, r, *_ in rand)
          + "; two threads >= 1.8x one: " + ", ".join(f"m={m}: {r:.2f}x" for m, _, _, _, r, *_ in rand))
    print("  threshold queries (w1, same decisions as the audit values): is d < 0? "
          + ", ".join(f"m={r[0]}: {r[6]:.1f}x faster" for r in rand)
          + "; is d < median? " + ", ".join(f"m={r[0]}: {r[7]:.1f}x" for r in rand))
    moved = sum(r[5] for r in rand)
    print(f"  default d differs from audit d by > 1e-9 rel: {moved} of {6 * args.count} random distances")


if __name__ == "__main__":
    main()
