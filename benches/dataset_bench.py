#!/usr/bin/env python3
"""graspq.dataset at scale: Dask overhead, scaling over worker processes, and the
per-core rates behind the cost model of docs/dataset.md, all in one run.

It generates a dataset from examples/objects with ``python -m graspq.dataset.generate``'s code
(sampled and antipodal 4-contact grasps, ``--grasps`` of each kind per object, >= 10 000 in all
by default) and, in ``--rounds`` interleaved rounds (the order rotates each round, so drift on a
shared machine hits every variant alike), times:

* **direct**: ``score_batch`` on each object's whole arrays in this process, all cores (the
  Rust batch on rayon) — the baseline, no Dask, no Parquet, no file reading;
* **1 worker**: ``score_dataset`` on a LocalCluster of one worker process, one thread,
  ``RAYON_NUM_THREADS=1``;
* **2 workers**: the same on two such processes (all cores of a 2-core machine).

Both clusters are started (and their workers warmed: imports) before the timing; each run
writes a fresh output folder, with the same chunk size. It reports medians of the rounds:
grasps per second, the overhead of 2 workers over direct per grasp (issue target <= 10 %) and
2 workers over 1 (target >= 1.6x), and checks that the dataset equals the direct values bit for
bit. Then, in the one-thread worker, on the same ``--subset`` grasps of each object, grasps per
core-second of: ``score_batch`` with every measure and without ``q``; ``distance_batch`` for
``w1`` and ``wm`` alone; GraspIt!'s 8-edge epsilon by graspq and by scipy's qhull (ConvexHull
facet offsets, as benches/compare_qhull.py; the two must agree to 1e-9) — and extrapolates a
GraspNet-1Billion-sized job (1.1e9 grasps) from them.

    pip install scipy   # next to the wheel and graspq[dataset]
    python benches/dataset_bench.py [--grasps 1700] [--rounds 3] [--subset 150] [--tol T]

(benches/dataset_workers.py times 2 workers against 1 on a cluster without RAYON_NUM_THREADS.)
"""

import argparse
import json
import os
import pathlib
import statistics
import sys
import tempfile
import time

import numpy as np

import graspq as gq
from graspq.dataset import default_chunk, score_dataset
from graspq.dataset.generate import generate

ROOT = pathlib.Path(__file__).resolve().parents[1]
GRASPNET = 1.1e9  # GraspNet-1Billion: ~1.1 billion grasp labels (the figure)
MEASURES = ("w1", "wm", "w1_graspit", "wm_graspit", "q", "force_closure")


def load(manifest):
    doc = json.loads(manifest.read_text())
    out = []
    for o in doc["objects"]:
        a = np.load(manifest.parent / o["grasps"])
        out.append((o["name"], manifest.parent / o["mesh"], a["points"], a["normals"]))
    return doc, out


def direct(objects, mu, tol):
    res = {}
    for name, mesh_path, p, n in objects:
        mesh = gq.Mesh.load(mesh_path)
        res[name] = gq.score_batch(mesh, p, n, mu=mu, tol=tol)
    return res


def tangent_of(n):
    a = np.eye(3)[np.argmin(np.abs(n), axis=-1)]
    t = a - np.sum(a * n, axis=-1, keepdims=True) * n
    return t / np.linalg.norm(t, axis=-1, keepdims=True)


def qhull_epsilon(w):
    from scipy.spatial import ConvexHull

    try:
        hull = ConvexHull(w)
    except Exception:
        return 0.0
    off = -hull.equations[:, -1]
    return float(off.min()) if off.min() > 0 else 0.0


def graspit_wrenches(p, n, t, mu, origin, scale, edges=8):
    """GraspIt!'s primitive wrenches of one grasp: 8-edge cones, torques about the centre of
    mass divided by the max radius (ZQ eqs. 5-7)."""
    t2 = np.cross(n, t)
    th = 2 * np.pi * np.arange(edges) / edges
    f = n[:, None, :] + mu * (np.cos(th)[None, :, None] * t[:, None, :] + np.sin(th)[None, :, None] * t2[:, None, :])
    tau = np.cross(p[:, None, :] - origin, f) / scale
    return np.concatenate([f, tau], axis=2).reshape(-1, 6)


def per_core_rates(objects, mu, tol, subset):
    """Grasps per core-second of each measure on the first ``subset`` grasps of each object,
    in this process (run in a RAYON_NUM_THREADS=1 worker: one core)."""
    rates = {}

    def timed(label, fn):
        t0 = time.perf_counter()
        out = fn()
        rates[label] = rates.get(label, 0.0) + (time.perf_counter() - t0)
        return out

    count = boundary = 0
    worst = 0.0
    for _, mesh_path, p, n in objects:
        mesh = gq.Mesh.load(mesh_path)
        p, n = p[:subset], n[:subset]
        count += len(p)
        timed("score_batch, every measure", lambda: gq.score_batch(mesh, p, n, mu=mu, tol=tol))
        timed("score_batch without q", lambda: gq.score_batch(mesh, p, n, mu=mu, tol=tol, stiffness=False))
        timed("w1 alone (distance_batch)", lambda: gq.distance_batch(p, n, mu=mu, criterion="w1", threads=1, tol=tol))
        timed("wm alone (distance_batch)", lambda: gq.distance_batch(p, n, mu=mu, criterion="wm", threads=1, tol=tol))
        t = tangent_of(n)
        origin, scale = mesh.center_of_mass, mesh.max_radius
        d = timed("GraspIt! 8-edge epsilon, graspq", lambda: gq.distance_batch(
            p, n, mu=mu, criterion="w1", threads=1, tangents=t, cone_edges=8, torque_origin=origin,
            length_scale=scale, tol=1e-10))
        eps = timed("GraspIt! 8-edge epsilon, scipy qhull", lambda: np.array([
            qhull_epsilon(graspit_wrenches(p[g], n[g], t[g], mu, origin, scale)) for g in range(len(p))]))
        ours = np.where(d < 0, -d, 0.0)
        # qhull's offsets carry rounding: a boundary grasp (graspq d = 0) may get eps ~ 1e-17
        fc = eps > 1e-12
        boundary += int(np.sum((d < 0) != fc))
        if np.any(((d < 0) != fc) & (np.abs(d) > 1e-12)):
            raise RuntimeError("graspq and qhull disagree on force closure")
        if fc.any():
            worst = max(worst, float(np.max(np.abs(ours[fc] - eps[fc]) / eps[fc])))
    if worst > 1e-9:
        raise RuntimeError(f"graspq and qhull epsilons differ by {worst:.2e} relative")
    return {k: count / v for k, v in rates.items()}, count, worst, boundary


def cpu_seconds():
    return time.process_time()


def warm():
    import pyarrow.parquet  # noqa: F401

    import graspq.dataset.task  # noqa: F401

    return os.getpid()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasps", type=int, default=1700, help="grasps of each kind per object (default 1700)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--subset", type=int, default=150, help="grasps per object for the per-core rates")
    ap.add_argument("--tol", type=float, default=None)
    args = ap.parse_args()

    import logging

    from distributed import Client, LocalCluster

    logging.getLogger("distributed").setLevel(logging.ERROR)

    tmp = pathlib.Path(tempfile.mkdtemp(prefix="graspq-dataset-bench-"))
    os.chdir(ROOT)
    manifest = generate(tmp / "data", grasps=args.grasps, objects=ROOT / "examples" / "objects")
    doc, objects = load(manifest)
    total = sum(len(p) for _, _, p, _ in objects)
    mu = doc["mu"]
    chunk = default_chunk(total, 2)
    print(f"dataset: {len(objects)} objects, {total} grasps (4 contacts, sampled and antipodal, mu = {mu}), "
          f"tol {args.tol or 'default'}, chunks of {chunk}; {os.cpu_count()} cores; load {os.getloadavg()}")
    if total < 10_000:
        print("warning: fewer than 10 000 grasps; the overhead target is stated on >= 10 000", file=sys.stderr)

    env = {"RAYON_NUM_THREADS": "1"}
    kw = dict(threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40, env=env)
    cluster1 = LocalCluster(n_workers=1, **kw)
    cluster2 = LocalCluster(n_workers=2, **kw)
    times = {"direct": [], "1 worker": [], "2 workers": []}
    cpus = {"direct": [], "1 worker": [], "2 workers": []}
    loads = []
    rates = []
    with Client(cluster1) as one, Client(cluster2) as two:
        one.run(warm)
        two.run(warm)
        variants = ["direct", "1 worker", "2 workers"]
        for r in range(args.rounds):
            loads.append(os.getloadavg()[0])
            order = variants[r % 3:] + variants[: r % 3]
            for v in order:
                if v == "direct":
                    c0, t0 = time.process_time(), time.perf_counter()
                    ref = direct(objects, mu, args.tol)
                    times[v].append(time.perf_counter() - t0)
                    cpus[v].append(time.process_time() - c0)
                    print(f"  round {r + 1} {v}: {times[v][-1]:.2f} s, {cpus[v][-1]:.2f} CPU-s "
                          f"(load {os.getloadavg()[0]:.2f})", flush=True)
                else:
                    out = tmp / f"out-{v.replace(' ', '')}-{r}"
                    client = one if v == "1 worker" else two
                    w0, c0 = client.run(cpu_seconds), time.process_time()
                    s = score_dataset(manifest, out, client=client, tol=args.tol, chunk=chunk, progress=False)
                    c1, w1 = time.process_time(), client.run(cpu_seconds)
                    assert s.ok and s.scored == total, str(s)
                    times[v].append(s.seconds)
                    cpus[v].append(c1 - c0 + sum(w1[k] - w0[k] for k in w1))
                    print(f"  round {r + 1} {v}: {times[v][-1]:.2f} s, {cpus[v][-1]:.2f} CPU-s "
                          f"(load {os.getloadavg()[0]:.2f})", flush=True)
            if r == 0:
                import pyarrow.compute as pc
                import pyarrow.parquet as pq

                t = pq.read_table(tmp / "out-2workers-0")
                for name, _, p, _ in objects:
                    x = t.filter(pc.equal(t["object"], name)).sort_by("grasp")
                    assert x["grasp"].to_pylist() == list(range(len(p)))
                    for m in MEASURES:
                        if not np.array_equal(x[m].to_numpy(), getattr(ref[name], m), equal_nan=m != "force_closure"):
                            raise RuntimeError(f"{name}.{m}: the dataset differs from score_batch")
            rates.append(one.submit(per_core_rates, objects, mu, args.tol, args.subset, pure=False).result())
            print(f"round {r + 1}: " + ", ".join(f"{v} {times[v][-1]:.2f} s" for v in variants)
                  + f"; load {loads[-1]:.2f}", flush=True)
        # Dask's background CPU (event loops, heartbeats, system monitor) of the idle 2-worker
        # cluster and this driver (its scheduler): it grows with wall time, so with the load
        w0, c0, t0 = two.run(cpu_seconds), time.process_time(), time.perf_counter()
        time.sleep(10)
        w1, c1, idle_wall = two.run(cpu_seconds), time.process_time(), time.perf_counter() - t0
        idle = (c1 - c0 + sum(w1[k] - w0[k] for k in w1)) / idle_wall
    cluster1.close()
    cluster2.close()

    med = {v: statistics.median(ts) for v, ts in times.items()}
    cpu = {v: statistics.median(ts) for v, ts in cpus.items()}
    print(f"\nmedians of {args.rounds} rounds (load average at round starts: {', '.join(f'{x:.2f}' for x in loads)}):")
    for v in med:
        print(f"  {v:>9}: {med[v]:7.2f} s wall, {total / med[v]:7.0f} grasps/s; {cpu[v]:7.2f} CPU-s "
              f"({1e3 * cpu[v] / total:.2f} CPU-ms per grasp), {cpu[v] / med[v]:.2f} cores used on average")
    print(f"  2 workers over direct score_batch, per grasp: wall {100 * (med['2 workers'] / med['direct'] - 1):+.1f} %, "
          f"CPU {100 * (cpu['2 workers'] / cpu['direct'] - 1):+.1f} % (target <= 10 %; includes Dask, reading the "
          "arrays, planning, Parquet writes, the errors table; CPU counts the driver and every worker process)")
    background = idle * med["2 workers"]
    print(f"  Dask's background while idle: {idle:.3f} cores (2 workers and the driver's scheduler), so "
          f"{background:.2f} CPU-s of the 2-worker run's {cpu['2 workers'] - cpu['direct']:+.2f} CPU-s over direct; "
          f"the rest, {100 * ((cpu['2 workers'] - background) / cpu['direct'] - 1):+.1f} %, is per chunk")
    print(f"  2 workers over 1 worker: wall {med['1 worker'] / med['2 workers']:.2f}x (target >= 1.6x); "
          f"the work in CPU-s, 2 x {cpu['1 worker']:.2f} / {cpu['2 workers']:.2f} = "
          f"{2 * cpu['1 worker'] / cpu['2 workers']:.2f}x is the speedup on two idle cores less the tail's imbalance")
    print("  the 2-worker dataset equals direct score_batch bit for bit (round 1)")

    count = rates[0][1]
    labels = list(rates[0][0])
    per_core = {k: statistics.median(r[0][k] for r in rates) for k in labels}
    print(f"\ngrasps per core-second (one thread; {count} grasps: the first {args.subset} of each object; "
          f"median of {len(rates)}; graspq and qhull epsilons agree to {max(r[2] for r in rates):.1e}, "
          f"{rates[0][3]} boundary grasps with qhull eps < 1e-12 and graspq d = 0):")
    for k, v in per_core.items():
        print(f"  {k:<38} {v:9.0f}")
    print(f"\nextrapolated: a GraspNet-1Billion-sized job ({GRASPNET:.1e} grasps of 4 contacts like these), "
          "core-hours and wall time on N cores at the measured 2-worker efficiency")
    eff = med["1 worker"] / med["2 workers"] / 2
    print(f"  (efficiency {eff:.2f} per core from 1 -> 2 workers; a cluster's is not measured here)")
    for k in ("score_batch, every measure", "w1 alone (distance_batch)", "GraspIt! 8-edge epsilon, scipy qhull"):
        ch = GRASPNET / per_core[k] / 3600
        walls = ", ".join(f"{n} cores {ch / (n * eff):,.0f} h" for n in (2, 64, 1024))
        print(f"  {k:<38} {ch:12,.0f} core-h; {walls}")


if __name__ == "__main__":
    main()
