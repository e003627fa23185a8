"""Fixtures shared by the Python tests."""

import signal

import pytest


@pytest.fixture
def sigint_raises():
    """Ctrl-C raises `KeyboardInterrupt` during the test, whatever SIGINT disposition the test
    run inherited.

    A background job of a non-interactive shell (`cmd &` in a script, as some CI runners start
    their steps) begins with SIGINT ignored. Python then installs no handler, so
    `_thread.interrupt_main()` does nothing and a real SIGINT is dropped. An interrupt test
    would then wait out minutes of work and fail. The previous disposition is restored
    afterwards.
    """
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
