"""A text progress bar on a terminal, shown only for runs longer than a few seconds."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import TextIO


def simulated_time(t: float, start: float, stop: float) -> str:
    return f"t = {t:8.2f} s"


class ProgressBar:
    """Call with (position, start, stop) after each step (of a run: simulated time; of a
    sweep: runs done, 0, runs); draws on ``stream`` if it is a terminal, from ``delay``
    seconds of wall time on. ``describe`` gives the text after the percentage."""

    def __init__(self, stream: TextIO = sys.stderr, delay: float = 2.0, width: int = 30,
                 describe: Callable[[float, float, float], str] = simulated_time):
        self.stream, self.width, self.describe = stream, width, describe
        self.enabled = stream.isatty()
        self.began = time.monotonic()
        self.delay = delay
        self._next = self.began + delay
        self.shown = False

    def __call__(self, t: float, start: float, stop: float, force: bool = False) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if now < self._next and not force:
            return
        self._next = now + 0.2
        fraction = min(1.0, (t - start) / (stop - start))
        filled = int(self.width * fraction)
        elapsed = now - self.began
        eta = elapsed * (1.0 - fraction) / fraction if fraction > 0 else 0.0
        self.stream.write(f"\r[{'#' * filled}{'.' * (self.width - filled)}] "
                          f"{100 * fraction:5.1f} %  {self.describe(t, start, stop)}  "
                          f"ETA {eta:5.0f} s")
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()
