"""The callable every graspq pickle refers to (``src/pickle.rs``): a plain
Python function, so a pickle names ``graspq._pickle._rebuild`` whatever the extension module's
own name."""

from __future__ import annotations

from typing import Any

from . import _graspq  # type: ignore[attr-defined]  # the native module has no stub of its own


def _rebuild(name: str, state: Any) -> Any:
    """The graspq object of class ``name`` pickled with ``state`` (its ``__reduce__``)."""
    return _graspq._rebuild(name, state)
