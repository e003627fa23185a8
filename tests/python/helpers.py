"""Helpers shared by the Python tests (fixtures are in conftest.py)."""

import _thread
import contextlib
import threading
from collections.abc import Callable, Iterator

import numpy as np


def regular(n: int) -> np.ndarray:
    """The regular `n`-gon on the unit circle, counter-clockwise, `(n, 2)`."""
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return np.stack([np.cos(a), np.sin(a)], axis=1)


@contextlib.contextmanager
def delivered_after(
    delay: float, deliver: Callable[[], object] = _thread.interrupt_main
) -> Iterator[None]:
    """Runs `deliver` (by default a simulated Ctrl-C) on a timer thread `delay` s into the block,
    unless the block has ended first."""
    timer = threading.Timer(delay, deliver)
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
