"""The communication points of a run: t_k on libcosim's integer nanosecond grid.

Shared by the master's Python loop (master.simulation), its C loop (master.hotloop) and
the in-process engine (auv_fmi.running.engine), so that every loop steps at the same
instants.
"""

from __future__ import annotations

import numpy as np


def nanosecond_grid(start: float, step: float) -> tuple[int, int] | None:
    """(start, step) in whole nanoseconds, or None when they are not whole nanoseconds."""
    start_ns, step_ns = round(start * 1e9), round(step * 1e9)
    if start_ns / 1e9 == start and step_ns / 1e9 == step and abs(start_ns) < 2**53:
        return start_ns, step_ns
    return None


def communication_time(k: int, start: float, step: float) -> float:
    """t_k = start + k step, computed on an integer nanosecond grid when start and step are
    whole nanoseconds (as libcosim does): t_k is then the double nearest to the exact
    decimal time (22.65, not 22.650000000000002), with no accumulated round-off, and the
    same instants as other masters that count in nanoseconds."""
    grid = nanosecond_grid(start, step)
    if grid is not None:
        return (grid[0] + k * grid[1]) / 1e9
    return start + k * step


def communication_times(first: int, last: int, start: float, step: float) -> np.ndarray:
    """t_first .. t_last (both included), each what :func:`communication_time` gives, in
    one NumPy operation on the nanosecond grid (int64, while it is exact)."""
    grid = nanosecond_grid(start, step)
    if grid is not None and abs(grid[0]) + last * abs(grid[1]) < 2**53:
        return (grid[0] + np.arange(first, last + 1, dtype=np.int64) * grid[1]) / 1e9
    return np.array([communication_time(k, start, step) for k in range(first, last + 1)])
