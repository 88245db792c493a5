"""master.isolation's shared ring and heap, in one process: rows of every recorded type
go in and come out as they were, also when the ring and the heap wrap around, and a row
too large for the heap is refused with a message naming the way out."""

from __future__ import annotations

import pytest

from master.crumb import Crumb
from master.errors import ConfigurationError, SimulationError
from master.isolation import Layout, RingRecorder, _take_rows
from master.recorder import Recorder

KINDS = ["Real", "Int64", "UInt64", "Boolean", "String", "Binary", "Float32"]
NAMES = [f"c.{kind.lower()}" for kind in KINDS]


def _rows(n: int) -> list[tuple[float, list]]:
    return [(0.1 * k, [k / 3, -(2**62) - k, 2**64 - 1 - k, k % 2 == 1,
                       None if k % 4 == 3 else "é" * (k % 5) + f"row {k}",
                       None if k % 3 == 2 else bytes(range(k % 7)) + b"\xff", 0.5 * k])
            for k in range(n)]


def test_rows_of_every_type_survive_the_ring_and_the_heap_wrapping():
    layout = Layout(KINDS, NAMES)
    crumb = Crumb(layout.row.size, rows=3, heap=40)  # both wrap many times over 25 rows
    child, parent = RingRecorder(crumb, layout), Recorder(NAMES, 25, kinds=KINDS)
    direct = Recorder(NAMES, 25, kinds=KINDS)
    try:
        for time, values in _rows(25):
            child.record(time, values)
            direct.record(time, values)
            if child.count % 2 == 0:
                _take_rows(crumb, parent, layout)
        _take_rows(crumb, parent, layout)
    finally:
        crumb.close()
    assert parent.count == 25 == child.count
    got, want = parent.results().table, direct.results().table
    assert got.dtype == want.dtype
    for name in want.dtype.names:
        assert list(got[name]) == list(want[name]), name
    assert got["c.binary"][2] is None and got["c.string"][3] == ""


def test_a_row_larger_than_the_heap_is_refused():
    layout = Layout(["String"], ["c.s"])
    crumb = Crumb(layout.row.size, rows=4, heap=16)
    try:
        with pytest.raises(SimulationError, match=r"t = 0.5 s are 17 bytes, more than the "
                                                  r"16 .* --no-isolate"):
            RingRecorder(crumb, layout).record(0.5, ["x" * 17])
    finally:
        crumb.close()


def test_a_type_the_ring_does_not_hold_is_named():
    with pytest.raises(ConfigurationError, match=r"c\.clock of type Clock"):
        Layout(["Real", "Clock"], ["c.r", "c.clock"])
