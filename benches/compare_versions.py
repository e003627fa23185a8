#!/usr/bin/env python3
"""Two builds of graspq on the same grasps, in one run: are the values the same, bit for bit,
and is either slower?

Each build is a Python interpreter with its own graspq wheel installed (e.g. a virtualenv per
commit). The grasps are the random sets of ``compare_qhull.py`` (seeded PCwF grasps, mu = 0.5,
4, 8 and 16 contacts); every round runs each build once, alternating, so drift on a shared
machine hits both alike. A build times ``distance_batch`` on one thread for the exact ``w1`` and
``wm`` at the default certificate and for 8-edge cones in the classic frame (GraspIt!'s), and
returns its values; the script fails if the two builds' values differ anywhere, and prints the
median time per grasp of each and their ratio.

    python benches/compare_versions.py OLD_PYTHON NEW_PYTHON [--count 50] [--rounds 5]
"""

import argparse
import json
import statistics
import subprocess
import sys

WORKER = r"""
import hashlib, json, sys, time
import numpy as np
import graspq as gq
count, seed = int(sys.argv[1]), int(sys.argv[2])
out = {}
for m in (4, 8, 16):
    rng = np.random.default_rng(seed + m)
    p = rng.normal(size=(count, m, 3))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    n = -p
    for name, kw in (("w1", dict(criterion="w1")), ("wm", dict(criterion="wm")),
                     ("lin8", dict(criterion="w1", cone_edges=8, torque_origin=[0, 0, 0], length_scale=1.0))):
        t = time.perf_counter()
        d = gq.distance_batch(p, n, mu=0.5, threads=1, **kw)
        dt = (time.perf_counter() - t) / count
        out[f"{name}/c{m}"] = [dt, hashlib.sha256(np.ascontiguousarray(d).tobytes()).hexdigest()]
print(json.dumps(out))
"""


def run(python, count, seed):
    r = subprocess.run([python, "-c", WORKER, str(count), str(seed)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{python} failed:\n{r.stderr}")
    return json.loads(r.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rounds", type=int, default=5)
    a = ap.parse_args()
    times = {"old": {}, "new": {}}
    digests = {"old": {}, "new": {}}
    for _ in range(a.rounds):
        for which, python in (("old", a.old), ("new", a.new)):
            for key, (dt, digest) in run(python, a.count, a.seed).items():
                times[which].setdefault(key, []).append(dt)
                digests[which][key] = digest
    differ = [k for k in digests["old"] if digests["old"][k] != digests["new"][k]]
    print(f"{a.count} grasps per set, {a.rounds} alternating rounds, one thread; median per grasp")
    print(f"{'set':10} {'old':>10} {'new':>10} {'new/old':>8}")
    for key in times["old"]:
        o, n = statistics.median(times["old"][key]), statistics.median(times["new"][key])
        print(f"{key:10} {o * 1e6:8.1f}us {n * 1e6:8.1f}us {n / o:8.3f}")
    if differ:
        sys.exit(f"values differ between the builds: {differ}")
    print("values: identical, bit for bit, in every set")


if __name__ == "__main__":
    main()
