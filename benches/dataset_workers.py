#!/usr/bin/env python3
"""Two one-thread Dask workers against one, on a cluster made as a user makes it:
``LocalCluster(n_workers=n, threads_per_worker=1)`` without ``RAYON_NUM_THREADS``, so
only the dataset layer's ``threads=`` (the worker's own thread count) keeps each worker to its
core. Before the fix, each worker's Rust pool took every core and 2 workers ran 1.04x one on 2
cores; the target is >= 1.6x. Not a test (timings on a shared machine are not assertions).

    python -m graspq.dataset.generate /tmp/d --grasps 400     # from the repository root
    python benches/dataset_workers.py /tmp/d/manifest.json [--rounds 2]

It prints each run's wall time and the ratio of the best 1-worker time to the best 2-worker
time, with the load average (other work on the machine lowers the ratio).
"""

import argparse
import logging
import os
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("manifest")
    ap.add_argument("--rounds", type=int, default=2)
    args = ap.parse_args()

    from distributed import Client, LocalCluster

    import graspq.dataset as gd

    os.environ.pop("RAYON_NUM_THREADS", None)
    best = {}
    with tempfile.TemporaryDirectory(prefix="graspq-workers-") as tmp:
        for r in range(args.rounds):
            for n in (1, 2) if r % 2 == 0 else (2, 1):
                with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                                  silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
                    s = gd.score_dataset(args.manifest, os.path.join(tmp, f"out-{n}-{r}"), client=client,
                                         progress=False)
                assert s.ok, str(s)
                best[n] = min(best.get(n, float("inf")), s.seconds)
                print(f"round {r + 1}, {n} worker(s): {s.seconds:.2f} s for {s.scored} grasps "
                      f"(load {os.getloadavg()[0]:.2f}, {os.cpu_count()} cores)", flush=True)
    print(f"2 workers over 1: {best[1] / best[2]:.2f}x (best of {args.rounds})")


if __name__ == "__main__":
    main()
