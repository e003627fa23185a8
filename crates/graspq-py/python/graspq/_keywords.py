"""The one argument convention of graspq's array functions (issue 23, item 11; docs/design.md).

The data a call is computed from is positional: the object, then the contact arrays (``points``,
``normals``; ``contact_types`` for :func:`optimize_grasp`). Everything else is keyword-only,
with the same default wherever it appears: ``mu=0.5``, ``mu_s=0.0``, ``contact="pcwf"``,
``criterion="w1"``, ``tol=None`` (the core's default), ``threads=None`` (all cores).

Before, ``mu`` was the third positional argument of ``distance_batch`` and the robust-quality
functions and a keyword with default 0.5 of ``score``; options of every array function could
be passed positionally in their old order. That still works for one release: the options are
mapped to their old names and a ``DeprecationWarning`` says which to pass as keywords. The
native functions of :mod:`graspq._graspq` are wrapped here; ``inspect.signature`` (and so
``help`` and stubtest) shows the new signature.
"""

from __future__ import annotations

import functools
import inspect
import warnings
from typing import Any, Callable, Mapping, Sequence

__all__ = ["keyword_options", "DEFAULTS"]

#: The defaults every array function shares (where it takes the option).
DEFAULTS: Mapping[str, Any] = {"mu": 0.5, "mu_s": 0.0}


def keyword_options(
    native: Callable[..., Any],
    data: Sequence[str],
    old_order: Sequence[str],
    shown: Mapping[str, Any] = {},
) -> Callable[..., Any]:
    """``native`` with ``data`` positional and every other parameter keyword-only, ``mu`` and
    ``mu_s`` defaulting to :data:`DEFAULTS`; ``old_order`` is the order its options could be
    passed positionally before, still accepted with a ``DeprecationWarning``. ``shown`` gives
    the signature the native defaults its text signature leaves as ``...``."""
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
    assert set(old_order) <= set(old.parameters), (name, old_order)
    sig = old.replace(parameters=params)
    fill = {p.name: DEFAULTS[p.name] for p in params if p.name in DEFAULTS}

    @functools.wraps(native)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        if len(args) > len(data):
            extra = args[len(data):]
            if len(extra) > len(old_order):
                raise TypeError(
                    f"{name}() takes {len(data)} positional arguments ({', '.join(data)}); "
                    f"{len(args)} were given"
                )
            names = list(old_order[: len(extra)])
            for option, value in zip(names, extra):
                if option in kwargs:
                    raise TypeError(f"{name}() got multiple values for argument {option!r}")
                kwargs[option] = value
            args = args[: len(data)]
            warnings.warn(
                f"{name}(): passing {', '.join(names)} positionally is deprecated and stops working in "
                f"the next release; pass {', '.join(f'{o}=...' for o in names)} as keywords (graspq's "
                f"array functions take only {', '.join(data)} positionally)",
                DeprecationWarning,
                stacklevel=2,
            )
        bound = sig.bind(*args, **kwargs)  # TypeError for a missing, unknown or repeated argument
        call = {**fill, **bound.arguments}
        return native(**call)

    wrapper.__module__ = "graspq"  # pickled by reference as graspq.<name> (e.g. sent to a Dask task)
    wrapper.__signature__ = sig  # type: ignore[attr-defined]
    del wrapper.__wrapped__  # inspect.signature shows the new signature, not the native one
    return wrapper
