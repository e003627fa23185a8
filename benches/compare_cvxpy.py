#!/usr/bin/env python3
"""graspq vs cvxpy on one ray and one contact-force solve, same model, same run.

For each contact model (fpc, pcwf, sfcl, sfce) it draws seeded 4-contact grasps (points uniform
on the unit sphere, inward normals, mu = 0.5, mu_s = 0.1; FPC on 4 contacts is never force
closure, so its ray is still a real solve and its balance mostly infeasible) and times,
interleaved per grasp:

* graspq: ``g.ray(w, criterion="w1")`` and ``g.contact_forces(w, objective="sum")``;
* cvxpy: the same exact-cone SOCPs built from the raw points and normals (world forces f_i,
  spins s_i, cones of ZQ eqs. 1-4), built and solved with cvxpy's default solver each time, as
  a user of cvxpy would.

It checks that both sides agree (t and value to 1e-5 relative) and prints the medians and the
ratio (target: graspq >= 50x faster). cvxpy is a benchmark-only dependency.

    python benches/compare_cvxpy.py [--count 20] [--seed 1]
"""

import argparse
import statistics
import time

import cvxpy as cp
import numpy as np

import graspq as gq


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def cvx_problem(kind, p, n, mu, mu_s, w, ray):
    cons, fns, wrench = [], [], 0
    for i in range(len(p)):
        f, s = cp.Variable(3), cp.Variable()
        fn = n[i] @ f
        ft = f - np.outer(n[i], n[i]) @ f
        if kind == "fpc":
            cons += [ft == 0, fn >= 0, s == 0]
        elif kind == "pcwf":
            cons += [cp.norm(ft) <= mu * fn, s == 0]
        elif kind == "sfcl":
            cons += [cp.norm(ft) / mu + cp.abs(s) / mu_s <= fn]
        else:
            cons += [cp.norm(cp.hstack([ft / mu, s / mu_s])) <= fn]
        wrench = wrench + cp.hstack([f, skew(p[i]) @ f + s * n[i]])
        fns.append(fn)
    if ray:
        t = cp.Variable()
        prob = cp.Problem(cp.Maximize(t), cons + [wrench == t * w, sum(fns) <= 1])
    else:
        prob = cp.Problem(cp.Minimize(sum(fns)), cons + [wrench + w == 0])
    prob.solve()
    return prob.value, prob.status


def grasp(kind, p, n):
    def one(i):
        if kind == "fpc":
            return gq.Contact.fpc(p[i], n[i])
        if kind == "pcwf":
            return gq.Contact.pcwf(p[i], n[i], 0.5)
        return getattr(gq.Contact, kind)(p[i], n[i], 0.5, 0.1)

    return gq.Grasp([one(i) for i in range(len(p))])


def timed(f):
    t0 = time.perf_counter()
    v = f()
    return time.perf_counter() - t0, v


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    print(f"cvxpy {cp.__version__}, default solver; graspq {gq.__version__}; {args.count} grasps of 4 contacts")
    print(f"{'model':6} {'problem':15} {'graspq median':>14} {'cvxpy median':>13} {'ratio':>8}")
    worst = np.inf
    for kind in ["fpc", "pcwf", "sfcl", "sfce"]:
        times = {("ray", "g"): [], ("ray", "c"): [], ("forces", "g"): [], ("forces", "c"): []}
        for _ in range(args.count):
            p = rng.normal(size=(4, 3))
            p /= np.linalg.norm(p, axis=1, keepdims=True)
            n = -p
            w = rng.normal(size=6)
            g = grasp(kind, p, n)
            tg, r = timed(lambda: g.ray(w, criterion="w1"))
            tc, (t_cvx, _) = timed(lambda: cvx_problem(kind, p, n, 0.5, 0.1, w, True))
            times[("ray", "g")].append(tg)
            times[("ray", "c")].append(tc)
            assert abs(r.t - t_cvx) <= 1e-5 * max(abs(t_cvx), 1e-3), (kind, r.t, t_cvx)
            tg, f = timed(lambda: g.contact_forces(w, objective="sum"))
            tc, (v_cvx, status) = timed(lambda: cvx_problem(kind, p, n, 0.5, 0.1, w, False))
            times[("forces", "g")].append(tg)
            times[("forces", "c")].append(tc)
            if f.feasible:
                assert abs(f.value - v_cvx) <= 1e-5 * abs(v_cvx), (kind, f.value, v_cvx)
            else:
                assert status.startswith("infeasible"), (kind, status)
        for prob in ["ray", "forces"]:
            mg = statistics.median(times[(prob, "g")])
            mc = statistics.median(times[(prob, "c")])
            worst = min(worst, mc / mg)
            name = "ray w1" if prob == "ray" else "contact_forces"
            print(f"{kind:6} {name:15} {mg * 1e6:11.1f} us {mc * 1e3:10.2f} ms {mc / mg:7.0f}x")
    print(f"smallest ratio {worst:.0f}x (target >= 50x)")


if __name__ == "__main__":
    main()
