"""The thread count a task's Rust batches use: the Dask worker's own, so a worker does not run a
pool of every core of its machine beside the other workers.

A ``LocalCluster(n_workers=2, threads_per_worker=1)`` of the user's own, or ``dask worker
--nthreads 1`` on a node, gives each task ``threads=1``; ``score_dataset``'s embedded cluster also
sets ``RAYON_NUM_THREADS``, but a user's cluster usually does not, and every batch call of a task
(``score_batch``, ``min_friction_batch``, a registered measure that passes
``MeasureOptions.threads`` on) now gets the count explicitly.
"""

from __future__ import annotations

from typing import Optional

__all__ = ["worker_threads"]


def worker_threads() -> Optional[int]:
    """The thread count of the Dask worker running the current task, or ``None`` outside a worker
    (or without ``distributed``): then the batches use all cores, or ``RAYON_NUM_THREADS``."""
    try:
        from distributed import get_worker
    except ImportError:
        return None
    try:
        worker = get_worker()
    except ValueError:  # "No worker found": not inside a task
        return None
    state = getattr(worker, "state", None)
    n = getattr(state, "nthreads", None) if state is not None else None
    if n is None:  # distributed before the WorkerState refactor (2022.11)
        n = getattr(worker, "nthreads", None)
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        return None
    return n
