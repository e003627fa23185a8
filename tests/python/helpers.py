"""Helpers shared by the Python tests."""

import _thread
import contextlib
import signal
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
    unless the block has ended first; Ctrl-C raises `KeyboardInterrupt` in the block whatever
    SIGINT disposition the test run inherited.

    A background job of a non-interactive shell (`cmd &` in a script, as some CI runners start
    their steps) begins with SIGINT ignored. Python then installs no handler, so
    `_thread.interrupt_main()` does nothing and a real SIGINT is dropped: an interrupt test
    would wait out minutes of work and fail. So Python's default handler is installed for the
    block, and the inherited disposition restored afterwards.
    """
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(delay, deliver)
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
