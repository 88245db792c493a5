"""The in-process engine: the co-simulation master's sampling rules, written once, for
components stepped in this process (the slave classes of ``auv-fmi run --in-process``,
auv_fmi.running.in_process, or the pure cores of the studies, auv_fmi.running.cores).

The rules are those of master.simulation.Simulation (its ``advance`` and
``_multi_rate``): macro step k runs from t_k to t_{k+1}, both computed as
master.timing.communication_time does; a component with a step of n base steps steps
at t_k for k a multiple of n, over [t_k, t_{k+n}] (n = 1: every step, over
t_{k+1} - t_k, so that t + h is exactly the next communication point). Gauss-Seidel: in
the step order, each due component reads its inputs just before its step and shows its
outputs right after it, so a later component sees them at once. Jacobi: every due
component reads what all showed at t_k before any steps, and shows its outputs when the
run reaches the end of its step. A row is recorded after every ``output_every`` macro
steps, with the outputs shown then.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from master.timing import communication_times

#: macro steps per block of communication points computed at once
CHUNK = 4096


class Block(Protocol):
    """A component as the engine drives it (one with ``reads`` False has no inputs to
    read and is not asked to)."""

    def pull(self) -> None:
        """Read the inputs from the outputs the connected components show."""

    def step(self, t: float, h: float) -> None:
        """Advance from t over h with the inputs read last."""

    def publish(self) -> None:
        """Show the outputs of the step just made to the other components."""


@dataclass(frozen=True)
class Timing:
    """The macro steps of a run: ``steps`` of ``step`` from ``start``, a row every
    ``output_every`` of them."""

    start: float
    stop: float
    step: float
    steps: int
    output_every: int = 1

    @classmethod
    def over(cls, stop: float, step: float, start: float = 0.0) -> Timing:
        """The steps from ``start`` to ``stop``, which must be a whole number of them."""
        steps = round((stop - start) / step)
        if steps < 1 or abs(start + steps * step - stop) > 1e-9 * max(1.0, abs(stop)):
            raise ValueError(f"stop time {stop} is not start time {start} plus a whole "
                             f"number of steps {step}")
        return cls(start, stop, step, steps)


def advance(blocks: Sequence[tuple[Block, int]], timing: Timing, jacobi: bool,
            record: Callable[[float], None],
            progress: Callable[[float, float, float], object] | None = None) -> None:
    """Run ``blocks`` (in the step order, each with its step in base steps) over every
    macro step of ``timing``; ``record(t)`` after each ``output_every`` of them,
    ``progress(t, start, stop)`` after each (a result of False ends the run there)."""
    calls = [(block.pull if getattr(block, "reads", True) else None, block.step,
              block.publish, n) for block, n in blocks]
    multi_rate = any(n != 1 for _, n in blocks)
    output_every, longest = timing.output_every, max([n for _, n in blocks], default=1)
    for first in range(0, timing.steps, CHUNK):
        last = min(timing.steps, first + CHUNK)
        # t_first ... t_{last + longest}, each exactly what communication_time(k) gives
        times = communication_times(first, last + longest, timing.start,
                                    timing.step).tolist()
        for k in range(first, last):
            t, t_next = times[k - first], times[k + 1 - first]
            h = t_next - t
            due = [call for call in calls if k % call[3] == 0] if multi_rate else calls
            if jacobi:
                for pull, _, _, _ in due:
                    if pull is not None:
                        pull()
                for _, step, _, n in due:
                    step(t, h if n == 1 else times[k + n - first] - t)
                for _, _, publish, n in calls:
                    if (k + 1) % n == 0:
                        publish()
            else:
                for pull, step, publish, n in due:
                    if pull is not None:
                        pull()
                    step(t, h if n == 1 else times[k + n - first] - t)
                    publish()
            if (k + 1) % output_every == 0:
                record(t_next)
            if progress is not None and progress(t_next, timing.start, timing.stop) is False:
                return
