"""Progress on a terminal with tqdm, the field's convention: a run's simulated time, a
sweep's or a study's runs. Drawn only on a terminal (not in a pipe, a log or CI) and not
with ``-q``; tqdm is imported only when a bar is drawn (the command's start-up stays
short)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Iterator
from typing import TextIO, TypeVar

T = TypeVar("T")
#: the bar's look: percentage, bar, what it counts, time left
BAR_FORMAT = "{percentage:5.1f} % |{bar:30}| {postfix}  ETA {remaining}"


def simulated_time(t: float, start: float, stop: float) -> str:
    return f"t = {t:8.2f} s"


def shown(stream: TextIO, quiet: bool) -> bool:
    """Whether a bar is drawn on ``stream``: a terminal, and not quiet."""
    return not quiet and stream.isatty()


class ProgressBar:
    """Call with (position, start, stop) after each step (of a run: simulated time; of a
    sweep: runs done, 0, runs); draws a tqdm bar on ``stream`` if it is a terminal and not
    ``quiet``, from ``delay`` seconds of wall time on (tqdm's delay). ``describe`` gives
    the text after the bar."""

    def __init__(self, stream: TextIO = sys.stderr, delay: float = 2.0,
                 describe: Callable[[float, float, float], str] = simulated_time,
                 quiet: bool = False):
        self.stream, self.delay, self.describe = stream, delay, describe
        self.enabled = shown(stream, quiet)
        self._bar = None

    def __call__(self, t: float, start: float, stop: float, force: bool = False) -> None:
        if not self.enabled:
            return
        if self._bar is None:
            from tqdm import tqdm

            self._bar = tqdm(total=stop - start, file=self.stream, delay=self.delay,
                             bar_format=BAR_FORMAT, mininterval=0.2, dynamic_ncols=True)
        bar = self._bar
        bar.n = min(t - start, stop - start)
        bar.set_postfix_str(self.describe(t, start, stop), refresh=False)
        if force:
            bar.refresh()
        else:
            bar.update(0)  # redraws when mininterval has passed

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def track(items: Iterable[T], total: int, what: str, quiet: bool = False,
          stream: TextIO = sys.stderr) -> Iterator[T]:
    """``items`` as they come, with a bar of ``total`` ``what`` (e.g. "runs") on a
    terminal unless ``quiet``."""
    if not shown(stream, quiet):
        yield from items
        return
    from tqdm import tqdm

    with tqdm(items, total=total, file=stream, unit=f" {what}", mininterval=0.2,
              dynamic_ncols=True) as bar:
        yield from bar
