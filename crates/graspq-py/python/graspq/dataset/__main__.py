"""``python -m graspq.dataset MANIFEST OUT [--scheduler ADDRESS] [--workers N] ...``

Scores the manifest's objects into the Parquet dataset OUT with a progress bar on stderr and the
summary on stdout. Exit status: 0 when every grasp was scored, 1 when some object or grasp is in
the errors table (the others are written), 2 for unusable arguments or manifest.
"""

from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The CLI; returns the exit status."""
    ap = argparse.ArgumentParser(prog="python -m graspq.dataset", description=__doc__.split("\n\n")[1])
    ap.add_argument("manifest", help="the manifest (JSON); see docs/dataset.md")
    ap.add_argument("out", help="the output folder (a Parquet dataset; a rerun resumes it)")
    ap.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler to run on (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, metavar="N", help="worker processes of the LocalCluster (default: Dask's choice)")
    ap.add_argument("--measures", metavar="NAMES", help="comma-separated measures (default: every score_batch measure)")
    ap.add_argument("--tol", type=float, help="certificate width of the distances (default: the core's)")
    ap.add_argument("--chunk", type=int, help="grasps per task (default: about 8 chunks per core, at most 1024)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)
    if args.scheduler and args.workers is not None:
        ap.error("--workers is for the LocalCluster; with --scheduler the cluster has its own workers")

    from . import score_dataset

    measures = [m.strip() for m in args.measures.split(",")] if args.measures else None
    try:
        if args.scheduler:
            from distributed import Client

            with Client(args.scheduler) as client:
                summary = score_dataset(args.manifest, args.out, client=client, measures=measures,
                                        tol=args.tol, chunk=args.chunk, progress=not args.no_progress)
        else:
            summary = score_dataset(args.manifest, args.out, measures=measures, tol=args.tol, chunk=args.chunk,
                                    progress=not args.no_progress, workers=args.workers)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(summary)
    return 0 if summary.ok else 1


if __name__ == "__main__":
    sys.exit(main())
