"""Where the process that calls the FMUs is: which component, which FMI call, at which
simulation time, kept in memory that the parent process shares (master.isolation), so
that when an FMU kills or hangs that process the parent can say where it happened.

Written before every FMI call (``Slave.call``, the instantiation, loading a binary): a
dictionary lookup and two stores into a shared float64 array, 0.3-0.4 us here. Each
distinct (component, call) gets a code the first time it is seen; its text goes into a
table in the same memory, which the parent reads after the child is gone.
"""

from __future__ import annotations

import math
import mmap

#: float64 slots at the start: the call's code, its time, rows written, rows consumed, and
#: the heap's bytes written and consumed (positions counted from the start, never wrapped)
HEAD = 8
CODE, TIME, WRITTEN, CONSUMED, HEAP_WRITTEN, HEAP_CONSUMED = 0, 1, 2, 3, 4, 5
NAMES = 512  # distinct (component, call) texts
NAME_BYTES = 192
TABLE_OFFSET = HEAD * 8
RING_OFFSET = TABLE_OFFSET + NAMES * NAME_BYTES


class Crumb:
    """The shared record of the current FMI call; after it the ring of recorded rows
    (``rows`` rows of ``row_size`` bytes) and the heap of ``heap`` bytes that holds the
    rows' String and Binary values (master.isolation packs both)."""

    def __init__(self, row_size: int, rows: int, heap: int = 0):
        self.row_size, self.rows, self.heap = row_size, rows, heap
        self.heap_offset = RING_OFFSET + row_size * rows
        # anonymous memory: the pages are allocated when first written
        self.memory = mmap.mmap(-1, self.heap_offset + max(8, heap))
        self.head = memoryview(self.memory)[:TABLE_OFFSET].cast("d")
        self.head[CODE] = -1.0
        self.head[TIME] = math.nan
        self._codes: dict[tuple[str, str], int] = {}

    def code(self, component: str, what: str) -> int:
        """The code of (component, call), registered in the shared table on first use."""
        key = (component, what)
        code = self._codes.get(key)
        if code is None:
            code = min(len(self._codes), NAMES - 1)
            text = f"{component}\0{what}".encode("utf-8", "replace")[: NAME_BYTES - 1]
            start = TABLE_OFFSET + code * NAME_BYTES
            self.memory[start: start + NAME_BYTES] = text.ljust(NAME_BYTES, b"\0")
            self._codes[key] = code
        return code

    def mark(self, component: str, what: str, time: float | None = None) -> None:
        """The process is about to make ``what`` on ``component`` (at ``time``)."""
        self.head[CODE] = self.code(component, what)
        if time is not None:
            self.head[TIME] = time

    def where(self) -> tuple[str | None, str | None, float | None]:
        """(component, call, time) of the last mark; Nones before the first."""
        code = int(self.head[CODE])
        time = self.head[TIME]
        time = None if math.isnan(time) else time
        if code < 0:
            return None, None, time
        start = TABLE_OFFSET + code * NAME_BYTES
        text = self.memory[start: start + NAME_BYTES].rstrip(b"\0").decode("utf-8",
                                                                         "replace")
        component, _, what = text.partition("\0")
        return component, what, time

    def close(self) -> None:
        self.head.release()
        self.memory.close()


#: Set in the process that calls the FMUs when its parent watches it (master.isolation).
CURRENT: Crumb | None = None
