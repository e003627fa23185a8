"""The one argument convention of graspq's array functions (docs/design.md, "Arguments").

The data a call is computed from is positional: the object, then the contact arrays (``points``,
``normals``; ``contact_types`` for :func:`optimize_grasp`). Everything else is keyword-only,
with the same default wherever it appears: ``mu=0.5``, ``mu_s=0.0``, ``contact="pcwf"``,
``criterion="w1"``, ``tol=None`` (the core's default), ``threads=None`` (all cores).

The native functions of :mod:`graspq._graspq` take their options positionally too; they are
wrapped here so that ``inspect.signature`` (and so ``help`` and stubtest) shows, and every call
obeys, the keyword-only signature. An option passed positionally is a ``TypeError`` that says
which arguments are positional.
"""

from __future__ import annotations

import functools
import inspect
from typing import Any, Callable, Mapping, Sequence

__all__ = ["keyword_options", "DEFAULTS"]

#: The defaults every array function shares (where it takes the option).
DEFAULTS: Mapping[str, Any] = {"mu": 0.5, "mu_s": 0.0}


def keyword_options(
    native: Callable[..., Any],
    data: Sequence[str],
    shown: Mapping[str, Any] = {},
) -> Callable[..., Any]:
    """``native`` with ``data`` positional and every other parameter keyword-only, ``mu`` and
    ``mu_s`` defaulting to :data:`DEFAULTS`. ``shown`` gives the signature the native defaults
    its text signature leaves as ``...``."""
    name = native.__name__
    old = inspect.signature(native)
    params = []
    for p in old.parameters.values():
        if p.name in data:
            params.append(p.replace(kind=inspect.Parameter.POSITIONAL_OR_KEYWORD))
        else:
            default = DEFAULTS.get(p.name, shown.get(p.name, p.default))
            params.append(p.replace(kind=inspect.Parameter.KEYWORD_ONLY, default=default))
    assert [p.name for p in params[: len(data)]] == list(data), (name, data)
    sig = old.replace(parameters=params)
    fill = {p.name: DEFAULTS[p.name] for p in params if p.name in DEFAULTS}

    @functools.wraps(native)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        if len(args) > len(data):
            raise TypeError(
                f"{name}() takes {len(data)} positional arguments ({', '.join(data)}) and "
                f"{len(args)} were given: every option is keyword-only (e.g. mu=0.5)"
            )
        bound = sig.bind(*args, **kwargs)  # TypeError for a missing, unknown or repeated argument
        call = {**fill, **bound.arguments}
        return native(**call)

    wrapper.__module__ = "graspq"  # pickled by reference as graspq.<name> (e.g. sent to a Dask task)
    wrapper.__signature__ = sig  # type: ignore[attr-defined]
    del wrapper.__wrapped__  # inspect.signature shows the new signature, not the native one
    return wrapper
