"""A text progress bar on a terminal, shown only for runs longer than a few seconds."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressBar:
    """Call with (time, start time, stop time) after each step; draws on ``stream`` if it
    is a terminal, from ``delay`` seconds of wall time on."""

    def __init__(self, stream: TextIO = sys.stderr, delay: float = 2.0, width: int = 30):
        self.stream, self.width = stream, width
        self.enabled = stream.isatty()
        self.began = time.monotonic()
        self.delay = delay
        self._next = self.began + delay
        self.shown = False

    def __call__(self, t: float, start: float, stop: float) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if now < self._next:
            return
        self._next = now + 0.2
        fraction = min(1.0, (t - start) / (stop - start))
        filled = int(self.width * fraction)
        elapsed = now - self.began
        eta = elapsed * (1.0 - fraction) / fraction if fraction > 0 else 0.0
        self.stream.write(f"\r[{'#' * filled}{'.' * (self.width - filled)}] "
                          f"{100 * fraction:5.1f} %  t = {t:8.2f} s  ETA {eta:5.0f} s")
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()
