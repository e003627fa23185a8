"""The measure registry: which columns a dataset run can compute, and the function computing them.

A *measure function* scores a batch of grasps of one object and returns one ``(B,)`` array per
column it was asked for::

    def fn(object: graspq.Mesh, points, normals, mu, options: MeasureOptions) -> Mapping[str, ndarray]

``points`` and ``normals`` are float64 ``(B, m, 3)``, ``mu`` is float64 ``(B,)`` (the manifest's
``mu`` or the archive's per-grasp ``mu``), ``options`` carries the rest (contact model, ``mu_s``,
springs, ``tol``, optional ``tangents`` and ``columns``, the names wanted of this function).
One function may provide several columns: it is called once per chunk for all of them. It may
also return, under the key :data:`ROW_ERRORS`, a list of ``(row, exception)`` pairs: the rows of
the batch it could not score (what graspq's batch calls return with ``on_error="skip"``); those
rows get null values and an error entry, the others their values. A function that raises
instead is retried on halves of the chunk until the rows that raise are alone.

The built-in function wraps :func:`graspq.score_batch` (ZQ eqs. 36-37 in the invariant frame
eqs. 28-32 and GraspIt!'s eqs. 5-7, LBR's stiffness quality ``Q``) and provides ``w1``, ``wm``,
``w1_graspit``, ``wm_graspit``, ``q`` and ``force_closure``. A second built-in, not computed unless asked for, is
``min_friction``: the minimal friction coefficient ``mu*`` for force closure of each grasp
(:func:`graspq.min_friction_batch`; ZQ eqs. 8, 36), the label GraspNet-1Billion gives its grasps
by trying ten values of ``mu``. More measures are added with :func:`register_measure`, e.g.::

    register_measure({"p_force_closure": "float64"}, robust_columns)

The function travels to the workers with each task (pickled by reference: define it in an
importable module, or it is pickled by value by cloudpickle), so a registration in the driver
process is enough.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Optional, Sequence

import numpy as np
import numpy.typing as npt

import graspq as gq

__all__ = [
    "BUILTIN",
    "ROW_ERRORS",
    "Column",
    "DTYPES",
    "MeasureFn",
    "MeasureOptions",
    "OPTIONAL",
    "dtype_of",
    "register_measure",
    "registered",
    "resolve",
    "min_friction_columns",
    "score_batch_columns",
]

#: The Parquet types a measure column may have.
DTYPES = ("float64", "bool", "int64")


@dataclass(frozen=True)
class MeasureOptions:
    """Everything a measure function may need besides the object, points, normals and ``mu``."""

    contact: str
    mu_s: float
    kn: float
    kt: float
    tol: Optional[float]
    tangents: Optional[npt.NDArray[np.float64]]
    columns: tuple[str, ...]
    #: The thread count for the batch calls of this task: the Dask worker's own
    #: (:func:`graspq.dataset.workers.worker_threads`), ``None`` outside a worker (all cores).
    #: A registered measure that calls a graspq batch function should pass it as ``threads=``.
    threads: Optional[int] = None


MeasureFn = Callable[
    [gq.Mesh, npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], MeasureOptions],
    Mapping[str, Any],  # (B,) arrays, and optionally ROW_ERRORS: [(row, exception), ...]
]


@dataclass(frozen=True)
class Column:
    """A registered column: its name, Parquet type and the function computing it."""

    name: str
    dtype: str
    fn: MeasureFn


#: The key under which a measure function returns the rows it could not score.
ROW_ERRORS = "row_errors"


def score_batch_columns(
    object: gq.Mesh,
    points: npt.NDArray[np.float64],
    normals: npt.NDArray[np.float64],
    mu: npt.NDArray[np.float64],
    options: MeasureOptions,
) -> dict[str, Any]:
    """The columns of :func:`graspq.score_batch` asked for in ``options.columns``.

    Grasps of equal ``mu`` are scored in one call (one call in all for the manifest's ``mu``);
    each grasp's value depends on that grasp alone, so it is the value of a direct
    ``score_batch`` call on the whole object, bit for bit. ``q`` is computed only if asked for
    (the stiffness costs time). Tangents are not used: the exact cones of ZQ eqs. 1-4 are
    symmetric about the normal."""
    want = options.columns
    stiffness = "q" in want
    contact: Any = options.contact  # a name graspq checks (the manifest's)
    b = points.shape[0]
    out: dict[str, Any] = {
        c: np.empty(b, dtype=bool if c == "force_closure" else np.float64) for c in want
    }
    errors: list[tuple[int, BaseException]] = []
    finite = np.isfinite(mu)
    for g in np.flatnonzero(~finite):
        got = "NaN" if np.isnan(mu[g]) else ("inf" if mu[g] > 0 else "-inf")  # as graspq writes it
        errors.append((int(g), gq.NonFiniteError(f"mu[{int(g)}] is not finite (got {got})")))
    values = np.unique(mu[finite])
    for value in values:
        rows = np.arange(b) if len(values) == 1 and finite.all() else np.flatnonzero(mu == value)
        s, bad = gq.score_batch(
            object,
            points[rows],
            normals[rows],
            contact=contact,
            mu=float(value),
            mu_s=options.mu_s,
            kn=options.kn,
            kt=options.kt,
            stiffness=stiffness,
            tol=options.tol,
            threads=options.threads,
            on_error="skip",
        )
        for c in want:
            out[c][rows] = getattr(s, c)
        errors.extend((int(rows[g]), renamed_row(e, g, int(rows[g]))) for g, e in bad)
    if not finite.all():
        for c in want:
            out[c][~finite] = False if c == "force_closure" else np.nan
    out[ROW_ERRORS] = sorted(errors, key=lambda x: x[0])
    return out


def renamed_row(e: BaseException, old: int, new: int) -> BaseException:
    """``e`` of row ``old`` of a batch, its message naming row ``new`` of the batch it came from
    instead: ``points[old, i]...`` becomes ``points[new, i]...``, ``mu[old]`` ``mu[new]``,
    ``grasp old: `` ``grasp new: ``. The same exception class (a plain ``ValueError`` for one
    that cannot be built from a message)."""
    msg = str(e)
    new_msg = re.sub(rf"^(\w+)\[{old}(?=[,\]])", rf"\g<1>[{new}", msg)
    new_msg = re.sub(rf"^grasp {old}: ", f"grasp {new}: ", new_msg)
    if new_msg == msg:
        return e
    try:
        return type(e)(new_msg)
    except Exception:
        return ValueError(new_msg)


def min_friction_columns(
    object: gq.Mesh,
    points: npt.NDArray[np.float64],
    normals: npt.NDArray[np.float64],
    mu: npt.NDArray[np.float64],
    options: MeasureOptions,
) -> dict[str, Any]:
    """The ``min_friction`` column: ``mu*`` of every grasp (:func:`graspq.min_friction_batch`;
    the grasps' own ``mu`` is what is computed, so it is not used; ``mu_s`` is kept for soft
    fingers). Each value depends on its grasp alone, so it equals a direct
    ``min_friction_batch`` call on the whole object, bit for bit."""
    soft = options.contact in ("sfcl", "sfce")
    contact: Any = options.contact  # a name graspq checks (the manifest's)
    mu_star, errors = gq.min_friction_batch(
        points,
        normals,
        contact=contact,
        mu_s=options.mu_s if soft else None,
        threads=options.threads,
        on_error="skip",
    )
    return {"min_friction": mu_star, ROW_ERRORS: errors}


#: The built-in columns computed by default, in their order.
BUILTIN: tuple[str, ...] = ("w1", "wm", "w1_graspit", "wm_graspit", "q", "force_closure")

#: The built-in columns computed only when asked for.
OPTIONAL: tuple[str, ...] = ("min_friction",)

_REGISTRY: dict[str, Column] = {
    name: Column(name, "bool" if name == "force_closure" else "float64", score_batch_columns) for name in BUILTIN
}
_REGISTRY["min_friction"] = Column("min_friction", "float64", min_friction_columns)
_DEFAULT: list[str] = list(BUILTIN)


def register_measure(columns: Mapping[str, str], fn: MeasureFn, *, default: bool = False) -> None:
    """Registers ``fn`` as the function computing ``columns`` (name -> ``"float64"``, ``"bool"``
    or ``"int64"``). With ``default=True`` the columns are also computed when
    ``score_dataset(measures=None)``. A name already registered raises ``ValueError``, as do
    the reserved names ``object`` and ``grasp``."""
    for name, dtype in columns.items():
        if name in ("object", "grasp") or not name.isidentifier():
            raise ValueError(f"measure name {name!r} is reserved or not an identifier")
        if name in _REGISTRY:
            raise ValueError(f"measure {name!r} is already registered")
        if dtype not in DTYPES:
            raise ValueError(f"measure {name!r}: dtype must be float64, bool or int64, got {dtype!r}")
    for name, dtype in columns.items():
        _REGISTRY[name] = Column(name, dtype, fn)
        if default:
            _DEFAULT.append(name)


def registered() -> tuple[str, ...]:
    """Every registered column name, built-ins first."""
    return tuple(_REGISTRY)


def dtype_of(name: str) -> str:
    """The Parquet type of the registered column ``name``."""
    return _REGISTRY[name].dtype


def resolve(measures: Optional[Sequence[str]]) -> tuple[Column, ...]:
    """The columns named by ``measures`` (None: the default ones), in that order; an unknown or
    repeated name raises ``ValueError`` listing the registered ones."""
    names = list(_DEFAULT) if measures is None else list(measures)
    if isinstance(measures, str):
        raise ValueError(f"measures must be a list of names, got the string {measures!r}")
    if not names:
        raise ValueError("measures must name at least one measure")
    unknown = [n for n in names if n not in _REGISTRY]
    if unknown:
        raise ValueError(f"unknown measures {unknown}; registered: {list(_REGISTRY)}")
    if len(set(names)) != len(names):
        raise ValueError(f"measures {names} name a measure twice")
    return tuple(_REGISTRY[n] for n in names)
