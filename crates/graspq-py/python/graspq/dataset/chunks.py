"""Chunks and their files: how an object's grasps are cut, where each chunk's rows go, and how
a file is written so that it is either absent or complete.

Object ``name`` with ``B`` grasps and chunk size ``c`` has the chunks ``[k c, min((k+1) c, B))``;
chunk ``[start, stop)`` is the file ``out/name/part-{start:012d}-{stop:012d}.parquet``. The cut
depends only on ``B`` and ``c`` (``c`` is recorded in ``out/_run.json``), so every grasp has one
chunk and every chunk one file name, in every run.

A chunk is written to a temporary file in the same folder (``.tmp-...``: a name Parquet readers
skip), flushed to disk, then renamed over the final name (``os.replace``, atomic on POSIX file
systems). A killed writer leaves at most a temporary file, never a partial chunk. A chunk
written twice (a task rerun by Dask after its worker died just after the rename) is replaced by
the same bytes: the values are deterministic. A chunk is *complete* when its file exists and its
Parquet footer says it holds ``stop - start`` rows.

Grasps whose measures raised are written too, with null measures, and listed in the file's
key-value metadata (``graspq.errors``), so a rerun that skips the file still reports them.
"""

from __future__ import annotations

import json
import os
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

__all__ = ["Chunk", "ERRORS_KEY", "chunk_file", "cut", "read_complete", "remove_temporaries", "write_atomic"]

ERRORS_KEY = b"graspq.errors"
TMP_PREFIX = ".tmp-"


@dataclass(frozen=True)
class Chunk:
    """Grasps ``[start, stop)`` of object ``name``, written to ``path``."""

    name: str
    start: int
    stop: int
    path: Path


def chunk_file(out: Path, name: str, start: int, stop: int) -> Path:
    """The file of chunk ``[start, stop)`` of object ``name``."""
    return out / name / f"part-{start:012d}-{stop:012d}.parquet"


def cut(out: Path, name: str, count: int, size: int) -> list[Chunk]:
    """The chunks of an object of ``count`` grasps at chunk size ``size``."""
    return [
        Chunk(name, s, min(s + size, count), chunk_file(out, name, s, min(s + size, count)))
        for s in range(0, count, size)
    ]


def read_complete(chunk: Chunk) -> Optional[list[dict[str, Any]]]:
    """The grasp errors recorded in ``chunk``'s file if the file is complete, else None."""
    import pyarrow.parquet as pq  # type: ignore[import-untyped]

    try:
        meta = pq.read_metadata(chunk.path)
    except (OSError, ValueError):
        return None
    if meta.num_rows != chunk.stop - chunk.start:
        return None
    kv = meta.metadata or {}
    raw = kv.get(ERRORS_KEY)
    return list(json.loads(raw)) if raw else []


def write_atomic(table: Any, path: Path) -> None:
    """Writes the pyarrow ``table`` to ``path`` atomically (temporary file, fsync, rename)."""
    import pyarrow.parquet as pq

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{TMP_PREFIX}{path.name}.{uuid.uuid4().hex}")
    try:
        with open(tmp, "wb") as f:
            pq.write_table(table, f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def remove_temporaries(folder: Path) -> int:
    """Deletes the temporary files a killed writer left in ``folder``; returns how many."""
    n = 0
    if folder.is_dir():
        for entry in os.scandir(folder):
            if entry.name.startswith(TMP_PREFIX):
                Path(entry.path).unlink(missing_ok=True)
                n += 1
    return n
