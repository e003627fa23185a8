#!/usr/bin/env python3
"""Scoring on a mesh at dataset scale: `score_batch` with every measure (w1 and wm in the
invariant and the classic frame, GraspIt!'s 8-edge epsilons, the stiffness quality Q) on
seeded 4-contact grasps sampled on one of the example objects, all cores, at the default
certificate, at `tol 1e-3` and in audit mode (`tol 1e-10`), in one run. The target is
10 000 grasps in <= 1 s on 2 cores at the default.

    python benches/score_mesh.py [--grasps 10000] [--object examples/objects/mug.obj] [--repeat 3]
"""

import argparse
import time

import graspq as gq


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=10000)
    ap.add_argument("--object", default="examples/objects/mug.obj")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    mesh = gq.Mesh.load(args.object)
    p, n = mesh.sample_contacts(4 * args.grasps, seed=1)
    P, N = p.reshape(args.grasps, 4, 3), n.reshape(args.grasps, 4, 3)
    print(f"{args.grasps} sampled 4-contact PCwF grasps (mu = 0.5) on {args.object}, every measure, all cores")
    base = None
    for label, tol, repeat in (("default", None, args.repeat), ("tol 1e-3", 1e-3, args.repeat), ("audit", 1e-10, 1)):
        best = float("inf")
        for _ in range(repeat):
            t0 = time.perf_counter()
            s = gq.score_batch(mesh, P, N, mu=0.5, tol=tol)
            best = min(best, time.perf_counter() - t0)
        base = base or best
        print(f"{label:>9}: {best:7.2f} s (best of {repeat}), {best / base:5.2f}x the default; "
              f"force closure {s.force_closure.mean():.3f}")


if __name__ == "__main__":
    main()
