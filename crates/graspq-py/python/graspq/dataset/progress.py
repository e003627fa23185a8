"""A one-line text progress bar on stderr (no dependency): chunks, grasps, rate and time left."""

from __future__ import annotations

import sys
import time
from typing import Optional, TextIO

__all__ = ["Progress"]


class Progress:
    """Redrawn at most every ``interval`` seconds (each update on a terminal, every 5 s
    otherwise, so a log file gets a line now and then rather than thousands)."""

    def __init__(self, chunks: int, grasps: int, enabled: bool = True, stream: Optional[TextIO] = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        self.chunks, self.grasps = chunks, grasps
        self.done_chunks = self.done_grasps = self.failed = 0
        self.t0 = time.perf_counter()
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.interval = 0.1 if self.tty else 5.0
        self.last = -1e9

    def update(self, grasps: int, failed: bool = False) -> None:
        """One more chunk finished with ``grasps`` grasps written."""
        self.done_chunks += 1
        self.done_grasps += grasps
        self.failed += int(failed)
        now = time.perf_counter()
        if now - self.last >= self.interval or self.done_chunks == self.chunks:
            self.last = now
            self._draw(now)

    def _draw(self, now: float) -> None:
        if not self.enabled:
            return
        width = 30
        frac = self.done_chunks / self.chunks if self.chunks else 1.0
        bar = "#" * int(frac * width) + "-" * (width - int(frac * width))
        dt = max(now - self.t0, 1e-9)
        rate = self.done_grasps / dt
        left = (self.grasps - self.done_grasps) / rate if rate > 0 else float("nan")
        fail = f", {self.failed} failed" if self.failed else ""
        text = (f"[{bar}] {self.done_chunks}/{self.chunks} chunks{fail}, "
                f"{self.done_grasps}/{self.grasps} grasps, {rate:.0f} grasps/s, {left:.0f} s left")
        self.stream.write(("\r" + text) if self.tty else (text + "\n"))
        self.stream.flush()

    def close(self) -> None:
        """Ends the bar's line."""
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()
