"""``score_dataset``: plan the chunks, skip the complete ones, score the rest on Dask, report.

The driver reads only the manifest and the ``.npz`` headers; the workers read the meshes and
arrays themselves (a file system shared by the driver and the workers is assumed, as for any
Dask job reading files) and write their chunks straight into ``out``. At most a few tasks per
core are in flight at a time, so the scheduler holds a bounded number of tasks whatever the
dataset's size.
"""

from __future__ import annotations

import json
import math
import os
import time
import uuid
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, Optional, Sequence, Union

from .arrays import ArraysError, npz_shapes
from .chunks import Chunk, cut, read_complete, remove_temporaries, write_atomic
from .manifest import Manifest, ManifestError, load_manifest
from .measures import Column, resolve
from .progress import Progress
from .summary import DatasetError, DatasetSummary, write_errors
from .task import ChunkTask, run_chunk

__all__ = ["RUN_FILE", "default_chunk", "local_cluster", "score_dataset"]

RUN_FILE = "_run.json"
FORMAT = 1


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def default_chunk(grasps: int, cores: int) -> int:
    """About sixteen chunks per core (so the last ones balance: the cost of a grasp varies
    tenfold, force-closure grasps being the dearest), 16 to 1024 grasps each (1024 grasps are
    seconds of one core, so the per-task cost of Dask and Parquet, milliseconds, stays below
    1 %)."""
    return max(16, min(1024, math.ceil(grasps / (16 * max(cores, 1)))))


@contextmanager
def local_cluster(workers: Optional[int] = None) -> Iterator[Any]:
    """A ``Client`` of a fresh ``LocalCluster`` on every core of this machine, closed on exit:
    ``workers`` worker processes (default: Dask's choice for this many cores) of ``cores //
    workers`` threads each, with ``RAYON_NUM_THREADS`` set to that so the Rust batches of one
    process use its share of the cores and no more."""
    import logging

    from distributed import Client, LocalCluster
    from distributed.deploy.utils import nprocesses_nthreads

    cores = _cores()
    if workers is None:
        workers = nprocesses_nthreads(cores)[0]
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be a positive integer, got {workers!r}")
    threads = max(1, cores // workers)
    cluster = LocalCluster(
        n_workers=workers,
        threads_per_worker=threads,
        processes=True,
        dashboard_address=":0",
        silence_logs=logging.ERROR,
        env={"RAYON_NUM_THREADS": str(threads)},
    )
    try:
        with Client(cluster) as client:
            yield client
    finally:
        cluster.close()


def _workers(client: Any) -> dict[str, Any]:
    try:
        info = client.scheduler_info(n_workers=-1)
    except TypeError:  # distributed before 2025: every worker by default
        info = client.scheduler_info()
    return dict(info.get("workers", {}))


def _check_record(out: Path, record: dict[str, Any], chunk: Optional[int]) -> Optional[int]:
    """Checks this run's settings against those ``out`` was written with; returns the recorded
    chunk size (None for a new folder)."""
    path = out / RUN_FILE
    if not path.exists():
        return None
    old = json.loads(path.read_text(encoding="utf-8"))
    for key in ("settings", "tol", "measures"):
        if old.get(key) != record[key]:
            raise ValueError(
                f"{out} holds a run with {key} = {old.get(key)!r}, this run has {record[key]!r}: "
                "resume with the same settings, or write to another folder"
            )
    for name, count in record["objects"].items():
        if name in old.get("objects", {}) and old["objects"][name] != count:
            raise ValueError(
                f"{out}: object {name!r} had {old['objects'][name]} grasps, now {count}: its arrays changed; "
                "delete its folder to rescore it"
            )
    recorded = int(old["chunk"])
    if chunk is not None and chunk != recorded:
        raise ValueError(f"{out} was cut in chunks of {recorded} grasps, this run asks for {chunk}")
    record["objects"] = {**old.get("objects", {}), **record["objects"]}
    return recorded


def _plan(m: Manifest) -> tuple[list[tuple[Any, int]], list[DatasetError]]:
    """The objects that can be scored (entry, grasp count) and the errors of the others."""
    ok, errors = [], []
    for o in m.objects:
        if o.problem is not None or o.mesh is None or o.grasps is None:
            errors.append(DatasetError(o.name, "manifest", "ManifestError", o.problem or "incomplete entry"))
            continue
        if not o.mesh.is_file():
            errors.append(DatasetError(o.name, "mesh", "FileNotFoundError", f"{o.mesh}: no such file"))
            continue
        try:
            count = npz_shapes(o.grasps)["points"][0]
        except ArraysError as e:
            errors.append(DatasetError(o.name, "arrays", "ArraysError", str(e)))
            continue
        ok.append((o, count))
    return ok, errors


def _check_settings(m: Manifest, tol: Optional[float]) -> None:
    """Scores one grasp (four tetrahedral contacts on a unit sphere) with the manifest's
    settings, so settings that cannot score any grasp (``sfcl`` with ``mu_s = 0``, ...) stop
    the run with one message instead of an error per grasp."""
    import numpy as np

    import graspq as gq

    v = np.array([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], dtype=float) / np.sqrt(3)
    try:
        gq.score_batch(gq.Sphere([0.0, 0.0, 0.0], 1.0), v[None], -v[None], contact=m.contact,  # type: ignore[arg-type, call-overload]
                       mu=m.mu, mu_s=m.mu_s, kn=m.kn, kt=m.kt, tol=tol)
    except gq.GraspqError as e:
        raise ManifestError(f"{m.path}: these settings cannot score a grasp: {e}") from e


def _check_args(tol: Optional[float], chunk: Optional[int]) -> None:
    if tol is not None and (isinstance(tol, bool) or not isinstance(tol, (int, float)) or not 0 < tol < 1):
        raise ValueError(f"tol must be None or in (0, 1), got {tol!r}")
    if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1):
        raise ValueError(f"chunk must be None or a positive integer, got {chunk!r}")


def score_dataset(
    manifest: Union[str, "os.PathLike[str]"],
    out: Union[str, "os.PathLike[str]"],
    client: Optional[Any] = None,
    measures: Optional[Sequence[str]] = None,
    tol: Optional[float] = None,
    chunk: Optional[int] = None,
    progress: bool = True,
    *,
    workers: Optional[int] = None,
) -> DatasetSummary:
    """Scores every grasp of every object of ``manifest`` into the Parquet dataset ``out``.

    ``client``: a ``dask.distributed.Client`` to run on, used as is; None starts a
    ``LocalCluster`` on all cores (``workers`` processes, see :func:`local_cluster`) and closes
    it after. ``measures``: registered column names (None: ``w1``, ``wm``, ``w1_graspit``,
    ``wm_graspit``, ``q``, ``force_closure``, those of :func:`graspq.score_batch`). ``tol``: the
    distances' certificate width (None: the core default). ``chunk``: grasps per task (None:
    :func:`default_chunk`; a rerun keeps the size ``out`` was cut with). ``progress``: a
    progress bar on stderr.

    Complete chunks of an earlier run are skipped, so a rerun resumes. Objects that cannot be
    scored are reported in the summary and in ``out/_errors.parquet`` and the others go on.
    Raises ``ValueError`` (:class:`ManifestError` among them) only for a manifest or arguments
    that cannot be used at all, or an ``out`` written with other settings."""
    t0 = time.perf_counter()
    _check_args(tol, chunk)
    if client is not None and workers is not None:
        raise ValueError("workers sizes the embedded LocalCluster; a given client has its own workers")
    m = load_manifest(manifest)
    _check_settings(m, tol)
    columns: tuple[Column, ...] = resolve(measures)
    outp = Path(out).resolve()
    outp.mkdir(parents=True, exist_ok=True)
    objects, errors = _plan(m)
    record: dict[str, Any] = {
        "format": FORMAT,
        "settings": m.settings(),
        "tol": tol,
        "measures": [c.name for c in columns],
        "objects": {o.name: count for o, count in objects},
    }
    recorded = _check_record(outp, record, chunk)
    total = sum(count for _, count in objects)
    with (local_cluster(workers) if client is None else _given(client)) as c:
        info = _workers(c)
        cores = sum(int(w.get("nthreads", 1)) for w in info.values()) or 1
        size = recorded or chunk or default_chunk(total, cores)
        record["chunk"] = size
        write_atomic_text(outp / RUN_FILE, json.dumps(record, indent=1, sort_keys=True))
        summary = DatasetSummary(outp, len(m.objects), total, 0, chunk=size, workers=len(info), cores=cores)
        todo: list[ChunkTask] = []
        for o, count in objects:
            remove_temporaries(outp / o.name)
            (outp / o.name).mkdir(exist_ok=True)
            for ch in cut(outp, o.name, count, size):
                summary.chunks += 1
                done = read_complete(ch)
                if done is None:
                    todo.append(ChunkTask(ch, o.mesh, o.grasps, count, m.settings(), tol, columns))
                else:
                    summary.skipped += 1
                    errors.extend(DatasetError.of(e) for e in done)
        bar = Progress(len(todo), sum(t.chunk.stop - t.chunk.start for t in todo), enabled=progress)
        try:
            for r in _run(c, todo, window=max(4, 3 * cores)):
                errors.extend(DatasetError.of(e) for e in r["errors"])
                if r["status"] == "written":
                    summary.written += 1
                    summary.scored += r["rows"]
                elif r["status"] == "skipped":
                    summary.skipped += 1
                else:
                    summary.failed += 1
                bar.update(r["rows"], failed=r["status"] == "failed")
        finally:
            bar.close()
    summary.errors = errors
    write_errors(outp, errors)
    summary.seconds = time.perf_counter() - t0
    return summary


@contextmanager
def _given(client: Any) -> Iterator[Any]:
    yield client


def write_atomic_text(path: Path, text: str) -> None:
    """Writes ``text`` to ``path`` atomically (temporary file, fsync, rename)."""
    tmp = path.with_name(f".tmp-{path.name}.{uuid.uuid4().hex}")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _lost(task: ChunkTask, e: BaseException) -> dict[str, Any]:
    ch: Chunk = task.chunk
    return {
        "name": ch.name, "start": ch.start, "stop": ch.stop, "status": "failed", "rows": 0,
        "errors": [{"object": ch.name, "start": ch.start, "stop": ch.stop, "grasp": None, "stage": "worker",
                    "measures": [c.name for c in task.columns], "error": type(e).__name__, "message": str(e)}],
    }


def _run(client: Any, todo: list[ChunkTask], window: int) -> Iterator[dict[str, Any]]:
    """Runs the tasks with at most ``window`` in flight; yields each one's report as it ends."""
    from distributed import as_completed

    token = uuid.uuid4().hex[:12]
    queue = iter(todo)
    ac = as_completed()
    tasks: dict[str, ChunkTask] = {}

    def submit() -> None:
        task = next(queue, None)
        if task is not None:
            key = f"graspq-chunk-{token}-{task.chunk.name}-{task.chunk.start}"
            tasks[key] = task
            ac.add(client.submit(run_chunk, task, key=key, pure=False))

    for _ in range(window):
        submit()
    try:
        for future in ac:
            task = tasks.pop(future.key)
            try:
                report = future.result()
            except Exception as e:  # Dask gave up on the task (e.g. KilledWorker)
                report = _lost(task, e)
            future.release()
            submit()
            yield report
    except BaseException:
        for f in list(ac.futures):
            f.cancel()
        raise
