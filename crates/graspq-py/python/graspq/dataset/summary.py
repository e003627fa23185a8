"""What a run did: the :class:`DatasetSummary` that ``score_dataset`` returns and the CLI prints,
and the errors table ``out/_errors.parquet`` (one row per error; none when all went well).

Errors table columns: ``object`` (name), ``start``, ``stop`` (the chunk, null for an object that
could not be planned), ``grasp`` (null unless one grasp raised), ``stage`` (``manifest``: the
entry is malformed; ``mesh``: the mesh cannot be read; ``arrays``: the ``.npz`` is missing,
unreadable or of the wrong shape; ``score``: a measure raised on that grasp; ``write``: the
chunk's file could not be written; ``worker``: Dask gave up on the task), ``measures`` (the
columns concerned, comma-separated), ``error`` (the exception's class) and ``message``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

__all__ = ["DatasetError", "DatasetSummary", "ERRORS_FILE", "write_errors"]

ERRORS_FILE = "_errors.parquet"


@dataclass(frozen=True)
class DatasetError:
    """One row of the errors table (see the module docs)."""

    object: str
    stage: str
    error: str
    message: str
    start: Optional[int] = None
    stop: Optional[int] = None
    grasp: Optional[int] = None
    measures: str = ""

    @staticmethod
    def of(d: dict[str, Any]) -> "DatasetError":
        """From a task's error dict."""
        m = d.get("measures") or []
        return DatasetError(
            object=d["object"], stage=d["stage"], error=d["error"], message=d["message"],
            start=d.get("start"), stop=d.get("stop"), grasp=d.get("grasp"),
            measures=m if isinstance(m, str) else ",".join(m),
        )


@dataclass
class DatasetSummary:
    """The outcome of :func:`graspq.dataset.score_dataset`.

    ``grasps`` counts the grasps of the objects that could be planned; ``chunks`` their chunks,
    of which ``written`` were scored in this run, ``skipped`` were complete already and
    ``failed`` have no file (rerun to retry them); ``scored`` grasps were written in this run
    in ``seconds`` of wall time. ``errors`` lists every row of the errors table."""

    out: Path
    objects: int
    grasps: int
    chunks: int
    written: int = 0
    skipped: int = 0
    failed: int = 0
    scored: int = 0
    seconds: float = 0.0
    chunk: int = 0
    workers: int = 0
    cores: int = 0
    errors: list[DatasetError] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """Whether every grasp of every object was scored without error."""
        return not self.errors

    @property
    def failed_objects(self) -> list[str]:
        """The names of the objects with at least one error, in manifest order of first error."""
        return list(dict.fromkeys(e.object for e in self.errors))

    @property
    def grasps_per_second(self) -> float:
        """Grasps written per second of wall time in this run."""
        return self.scored / self.seconds if self.seconds > 0 else 0.0

    def __str__(self) -> str:
        lines = [
            f"{self.objects} objects, {self.grasps} grasps in {self.chunks} chunks of <= {self.chunk}"
            f" on {self.workers} workers ({self.cores} cores)",
            f"written {self.written} chunks ({self.scored} grasps, {self.grasps_per_second:.0f} grasps/s),"
            f" skipped {self.skipped} complete, failed {self.failed}; {self.seconds:.1f} s",
        ]
        if self.errors:
            lines.append(f"{len(self.errors)} errors (table: {self.out / ERRORS_FILE}):")
            by_object: dict[str, list[DatasetError]] = {}
            for e in self.errors:
                by_object.setdefault(e.object, []).append(e)
            for name, errs in by_object.items():
                first = errs[0]
                where = f" grasp {first.grasp}" if first.grasp is not None else ""
                more = f" (+{len(errs) - 1} more)" if len(errs) > 1 else ""
                lines.append(f"  {name}: {first.stage}{where}: {first.error}: {first.message}{more}")
        else:
            lines.append("no errors")
        return "\n".join(lines)


def write_errors(out: Path, errors: list[DatasetError]) -> Path:
    """Writes the errors table atomically (replacing the previous run's); returns its path."""
    import pyarrow as pa  # type: ignore[import-untyped]

    from .chunks import write_atomic

    schema = pa.schema([
        ("object", pa.string()), ("start", pa.int64()), ("stop", pa.int64()), ("grasp", pa.int64()),
        ("stage", pa.string()), ("measures", pa.string()), ("error", pa.string()), ("message", pa.string()),
    ])
    cols = {n: [getattr(e, n) for e in errors] for n in schema.names}
    path = out / ERRORS_FILE
    write_atomic(pa.Table.from_pydict(cols, schema=schema), path)
    return path
