"""The task a worker runs for one chunk: score its grasps and write its file atomically.

It reads the object's mesh and arrays through the worker's cache (:mod:`.cache`: once per worker
process), slices the chunk's rows, calls each measure function once on the whole chunk (the
built-in one is the GIL-free :func:`graspq.score_batch`, on the worker's own thread count:
:mod:`.workers`), and writes the Parquet file with :func:`.chunks.write_atomic`. The rows a
measure function reports it could not score (:data:`.measures.ROW_ERRORS`; graspq's batch
calls with ``on_error="skip"``) get null values in that function's columns and an error entry,
every other grasp its value. Only a function that raises on the chunk (a registered one) is
retried on halves of the chunk until the grasps that raise are alone. A task never raises for bad data:
it returns a :class:`dict` saying what happened, so one object's problem cannot stop the run.
"""

from __future__ import annotations

import dataclasses
import json
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

import numpy as np
import numpy.typing as npt

import graspq as gq

from . import cache
from .chunks import ERRORS_KEY, Chunk, read_complete, write_atomic
from .measures import ROW_ERRORS, Column, MeasureFn, MeasureOptions, renamed_row
from .workers import worker_threads

__all__ = ["ChunkTask", "run_chunk"]


@dataclass(frozen=True)
class ChunkTask:
    """Everything a worker needs for one chunk (small: paths and settings, no arrays)."""

    chunk: Chunk
    mesh: Path
    grasps: Path
    count: int
    settings: dict[str, Any]
    tol: Optional[float]
    columns: tuple[Column, ...]


def _failure(task: ChunkTask, stage: str, e: BaseException, t0: float) -> dict[str, Any]:
    return {
        "name": task.chunk.name,
        "start": task.chunk.start,
        "stop": task.chunk.stop,
        "status": "failed",
        "rows": 0,
        "errors": [
            {
                "object": task.chunk.name,
                "start": task.chunk.start,
                "stop": task.chunk.stop,
                "grasp": None,
                "stage": stage,
                "measures": [c.name for c in task.columns],
                "error": type(e).__name__,
                "message": str(e),
            }
        ],
        "seconds": time.perf_counter() - t0,
        "pid": os.getpid(),
    }


def _columns_of(
    fn: MeasureFn,
    names: tuple[str, ...],
    obj: gq.Mesh,
    p: npt.NDArray[np.float64],
    n: npt.NDArray[np.float64],
    mu: npt.NDArray[np.float64],
    t: Optional[npt.NDArray[np.float64]],
    options: MeasureOptions,
) -> tuple[dict[str, npt.NDArray[Any]], list[tuple[int, BaseException]]]:
    """``fn`` on one batch, its result checked: every name asked for, each a ``(B,)`` array,
    and the rows it could not score (:data:`.measures.ROW_ERRORS`), by index in the batch."""
    got = fn(obj, p, n, mu, dataclasses.replace(options, tangents=t, columns=names))
    out = {}
    for name in names:
        if name not in got:
            raise ValueError(f"measure function {getattr(fn, '__name__', fn)!r} returned no column {name!r}")
        a = np.asarray(got[name])
        if a.shape != (p.shape[0],):
            raise ValueError(f"measure {name!r}: shape {a.shape}, expected ({p.shape[0]},)")
        out[name] = a
    bad = [(int(g), e) for g, e in got.get(ROW_ERRORS, ())]  # type: ignore[attr-defined]
    if any(not 0 <= g < p.shape[0] for g, _ in bad):
        raise ValueError(f"measure function {getattr(fn, '__name__', fn)!r} reported a row outside the batch")
    return out, bad


def _score(
    fn: MeasureFn,
    names: tuple[str, ...],
    obj: gq.Mesh,
    arrays: tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], Optional[npt.NDArray[np.float64]]],
    options: MeasureOptions,
    lo: int,
    hi: int,
    values: dict[str, npt.NDArray[Any]],
    valid: npt.NDArray[np.bool_],
    failed: list[tuple[int, BaseException]],
) -> None:
    """Fills rows ``[lo, hi)`` of ``values``; the rows ``fn`` reports it could not score are
    failed (their messages name them within ``[lo, hi)``); bisects round the grasps that raise."""
    p, n, mu, t = arrays
    try:
        got, bad = _columns_of(fn, names, obj, p[lo:hi], n[lo:hi], mu[lo:hi], None if t is None else t[lo:hi], options)
    except Exception as e:
        if hi - lo == 1:
            valid[lo] = False
            failed.append((lo, renamed_row(e, 0, lo)))
            return
        mid = (lo + hi) // 2
        _score(fn, names, obj, arrays, options, lo, mid, values, valid, failed)
        _score(fn, names, obj, arrays, options, mid, hi, values, valid, failed)
        return
    for name in names:
        values[name][lo:hi] = got[name]
    for g, err in bad:
        valid[lo + g] = False
        failed.append((lo + g, renamed_row(err, g, lo + g)))


def _global_message(message: str, grasp: int, local: int, rows: dict[str, npt.NDArray[np.float64]]) -> str:
    """The message of chunk row ``local`` with its entries indexed as in the object's whole
    arrays, grasp ``grasp``: ``points[local, 1] is not finite`` becomes
    ``points[grasp, 1, 2] is not finite`` (grasp, contact, coordinate), ``normals[local, 1] has
    norm 2`` becomes ``normals[grasp, 1] has norm 2``, ``mu[local] ...`` becomes
    ``mu[grasp] ...``; a ``grasp local: `` prefix is dropped (the row names the grasp)."""
    m = re.match(rf"^(\w+)\[{local}, (\d+)\](.*)$", message, re.S)
    if m is None:
        m1 = re.match(rf"^(\w+)\[{local}\](.*)$", message, re.S)
        if m1 is not None:
            return f"{m1.group(1)}[{grasp}]{m1.group(2)}"
        return re.sub(rf"^grasp {local}: ", "", message)
    item, i, rest = m.group(1), int(m.group(2)), m.group(3)
    row = rows.get(item)
    if row is not None and rest.startswith(" is not finite") and i < len(row):
        bad = np.flatnonzero(~np.isfinite(row[i]))
        if bad.size:
            return f"{item}[{grasp}, {i}, {int(bad[0])}]{rest}"
    return f"{item}[{grasp}, {i}]{rest}"


def _table(task: ChunkTask, values: dict[str, Any], valid: dict[str, Any], errors: list[dict[str, Any]]) -> Any:
    import pyarrow as pa  # type: ignore[import-untyped]

    c = task.chunk
    b = c.stop - c.start
    fields = [pa.field("object", pa.string(), nullable=False), pa.field("grasp", pa.int64(), nullable=False)]
    arrays = [pa.array([c.name] * b, pa.string()), pa.array(np.arange(c.start, c.stop, dtype=np.int64))]
    for col in task.columns:
        typ = {"float64": pa.float64(), "bool": pa.bool_(), "int64": pa.int64()}[col.dtype]
        mask = ~valid[col.name]
        arrays.append(pa.array(values[col.name], typ, mask=mask if mask.any() else None))
        fields.append(pa.field(col.name, typ))
    meta = {b"graspq.settings": json.dumps({**task.settings, "tol": task.tol}).encode()}
    if errors:
        meta[ERRORS_KEY] = json.dumps(errors).encode()
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields, metadata=meta))


def run_chunk(task: ChunkTask) -> dict[str, Any]:
    """Scores and writes one chunk (see the module docs); returns its report."""
    t0 = time.perf_counter()
    c = task.chunk
    done = read_complete(c)
    if done is not None:  # written by an earlier attempt of this task (a lost worker's)
        return {"name": c.name, "start": c.start, "stop": c.stop, "status": "skipped", "rows": 0,
                "errors": done, "seconds": time.perf_counter() - t0, "pid": os.getpid()}
    try:
        obj = cache.mesh(task.mesh)
    except Exception as e:
        return _failure(task, "mesh", e, t0)
    try:
        a = cache.grasp_arrays(task.grasps)
        if a.count != task.count:
            raise ValueError(f"{task.grasps}: {a.count} grasps, {task.count} when the run was planned (changed?)")
        rows = slice(c.start, c.stop)
        p = np.ascontiguousarray(a.points[rows], dtype=np.float64)
        n = np.ascontiguousarray(a.normals[rows], dtype=np.float64)
        if a.mu is None:
            mu = np.full(c.stop - c.start, task.settings["mu"], dtype=np.float64)
        else:
            mu = np.ascontiguousarray(a.mu[rows], dtype=np.float64)
        t = None if a.tangents is None else np.ascontiguousarray(a.tangents[rows], dtype=np.float64)
    except Exception as e:
        return _failure(task, "arrays", e, t0)
    b = c.stop - c.start
    options = MeasureOptions(
        contact=task.settings["contact"],
        mu_s=task.settings["mu_s"],
        kn=task.settings["kn"],
        kt=task.settings["kt"],
        tol=task.tol,
        tangents=None,
        columns=(),
        threads=worker_threads(),
    )
    values: dict[str, Any] = {}
    valid: dict[str, Any] = {}
    errors: list[dict[str, Any]] = []
    groups: dict[MeasureFn, list[Column]] = {}
    for col in task.columns:
        groups.setdefault(col.fn, []).append(col)
        values[col.name] = np.zeros(b, dtype={"float64": np.float64, "bool": bool, "int64": np.int64}[col.dtype])
    for fn, cols in groups.items():
        names = tuple(col.name for col in cols)
        ok = np.ones(b, dtype=bool)
        failed: list[tuple[int, BaseException]] = []
        _score(fn, names, obj, (p, n, mu, t), options, 0, b, values, ok, failed)
        for name in names:
            valid[name] = ok
        for g, err in sorted(failed, key=lambda x: x[0]):
            errors.append({
                "object": c.name, "start": c.start, "stop": c.stop, "grasp": c.start + g, "stage": "score",
                "measures": list(names), "error": type(err).__name__,
                "message": _global_message(str(err), c.start + g, g, {"points": p[g], "normals": n[g]}
                                           | ({} if t is None else {"tangents": t[g]})),
            })
    try:
        write_atomic(_table(task, values, valid, errors), c.path)
    except Exception as e:
        return _failure(task, "write", e, t0)
    return {"name": c.name, "start": c.start, "stop": c.stop, "status": "written", "rows": b,
            "errors": errors, "seconds": time.perf_counter() - t0, "pid": os.getpid()}
