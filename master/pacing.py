"""Real-time pacing: a co-simulation held to the wall clock, as libcosim's real-time mode
(``enable_real_time_simulation``, a target real-time factor) and OMSimulator's
``--realTime`` hold theirs, for a controller FMU tried against hardware in the loop or a
live view.

After macro step k ends at simulated time t_{k+1}, the master waits until the wall clock
reads wall_0 + (t_{k+1} - t_0) / factor. A step that ends later than that is late: it is
counted (with its lateness), not slept after, and the next step is due at its own time,
so one slow step does not shift the rest. Where the steps run in C (master.hotloop) the
loop returns to Python after every step while pacing, so that the lateness of any step
stays within that step.

The clock and the sleep are arguments, so that the logic is tested with a fake clock
(tests/test_pacing.py), independent of the machine's speed.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from master.errors import ConfigurationError

#: late steps named in the summary (the first ones): their times and lateness
NAMED = 20
#: a step within this of its time [s] is on time (no sleep shorter than it is asked for)
EARLY = 1e-6


def check_factor(factor: float) -> float:
    """``factor`` as a float if it is a finite number > 0, else ConfigurationError."""
    try:
        value = float(factor)
    except (TypeError, ValueError):
        raise ConfigurationError(f"real-time factor {factor!r} is not a number") from None
    if not (math.isfinite(value) and value > 0.0):
        raise ConfigurationError(f"real-time factor {value} must be a finite number > 0")
    return value


class Pacer:
    """Holds simulated time to ``factor`` times the wall clock."""

    def __init__(self, factor: float = 1.0,
                 clock: Callable[[], float] = time.perf_counter,
                 sleep: Callable[[float], None] = time.sleep):
        self.factor = check_factor(factor)
        self.clock, self.sleep = clock, sleep
        self.t0: float | None = None
        self.wall0 = 0.0
        self.time = 0.0  # the simulated time paced last
        self.steps = 0
        self.late = 0
        self.largest = 0.0  # s, the largest lateness
        self.named: list[tuple[float, float]] = []  # (t, lateness) of the first late steps

    def start(self, t0: float) -> None:
        """The run starts at simulated time ``t0``, now."""
        self.t0, self.time = t0, t0
        self.wall0 = self.clock()

    def due(self, t: float) -> float:
        """The wall time at which simulated time ``t`` is due."""
        return self.wall0 + (t - self.t0) / self.factor

    def pace(self, t: float) -> None:
        """A step ended at simulated time ``t``: wait until it is due, or count it late."""
        if self.t0 is None:
            self.start(t)
            return
        self.steps += 1
        self.time = t
        target = self.due(t)
        lateness = self.clock() - target
        if lateness > 0.0:
            self.late += 1
            self.largest = max(self.largest, lateness)
            if len(self.named) < NAMED:
                self.named.append((t, lateness))
            return
        while lateness < -EARLY:  # sleep() may return early (a signal) or late
            self.sleep(-lateness)
            lateness = self.clock() - target

    def summary(self) -> dict:
        """What run.json and the printed summary give: the factor asked and achieved, the
        late steps, the largest lateness, the first late steps' times."""
        wall = self.clock() - self.wall0
        simulated = 0.0 if self.t0 is None else self.time - self.t0
        return {"factor": self.factor,
                "achieved": simulated / wall if wall > 0.0 else math.inf,
                "wall_time": wall, "steps": self.steps, "late_steps": self.late,
                "largest_lateness": self.largest,
                "late": [{"time": t, "lateness": late} for t, late in self.named]}



def line(summary: dict) -> str:
    """One line for the printed summary of a run's :meth:`Pacer.summary`."""
    s = summary
    first = "" if not s["late"] else f", the first at t = {s['late'][0]['time']:.6g} s"
    return (f"real time: factor {s['factor']:g} asked, {s['achieved']:.4g} achieved "
            f"({s['wall_time']:.3f} s wall); {s['late_steps']} of {s['steps']} steps late, "
            f"the largest by {1e3 * s['largest_lateness']:.3g} ms{first}")
