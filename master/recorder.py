"""Observer that records variables at every output point, in memory and/or streamed to
``results.csv`` as the run goes (so that a crash loses at most the last buffer).

Columns keep their FMI type: in memory a NumPy structured array (as fmpy's
``simulate_fmu`` returns) with float64 for Real, int32 for Integer, int64 for Enumeration,
bool for Boolean, str objects for String, and for FMI 3.0 the NumPy type of the same name
(float32 ... uint64) and bytes objects for Binary; in the CSV numbers as master.csv_text
writes them (the shortest decimal that reads back as the same double), Booleans as 1/0,
Strings quoted with any quote doubled (RFC 4180), Binary values as quoted hexadecimal.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator, Mapping
from pathlib import Path

import numpy as np

from master.csv_stream import CsvStream
from master.csv_text import cell, line, rows_text

FLUSH_ROWS = 200
#: From this many expected rows on, a file of Real columns is written by a child process
#: (master.csv_stream), in parallel with the run.
STREAM_ROWS = 2000
FLOAT64 = ("Real", "Float64")
#: Rows allocated at first; the table doubles when it is full, so a long run (or a huge
#: stop time) never allocates its whole length up front.
FIRST_ROWS = 1 << 16
DTYPES = {"Real": np.float64, "Integer": np.int32, "Enumeration": np.int64,
          "Boolean": np.bool_, "String": object, "Float32": np.float32,
          "Float64": np.float64, "Int8": np.int8, "UInt8": np.uint8, "Int16": np.int16,
          "UInt16": np.uint16, "Int32": np.int32, "UInt32": np.uint32, "Int64": np.int64,
          "UInt64": np.uint64, "Binary": object}


class Results(Mapping):
    """Recorded arrays by name: ``time`` and ``component.variable``."""

    def __init__(self, names: list[str], table: np.ndarray | None, info: dict | None = None):
        self.names = names
        self._names = ["time", *names]
        #: the rows, a structured array with one field per name (None with keep=False)
        self.table = table
        #: how the run was made: system, settings, step order, parameter values
        self.info = info or {}

    @property
    def kept(self) -> bool:
        """False when the run streamed its rows to a file only."""
        return self.table is not None

    def __getitem__(self, name: str) -> np.ndarray:
        if self.table is None:
            raise KeyError(f"{name}: the run kept no results in memory (keep=False)")
        if name not in self.table.dtype.names:
            raise KeyError(name)
        return self.table[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    @property
    def time(self) -> np.ndarray:
        return self["time"]


def _quote(value: object) -> str:
    text = value if isinstance(value, str) else ""
    return '"' + text.replace('"', '""') + '"'


class Recorder:
    """Rows of (time, values...) to an in-memory table and/or a CSV file. ``kinds`` gives
    the FMI type of each column (default: all Real). ``stream=False`` writes the file in
    this process whatever its size: an isolated run's parent (master.isolation) only
    watches the child that makes the FMU calls, so it formats the rows itself, as they
    come, in parallel with the run, without a writer process to start."""

    def __init__(self, names: list[str], rows: int, path: Path | None = None,
                 keep: bool = True, kinds: list[str] | None = None, stream: bool = True):
        self.names = names
        kinds = kinds or ["Real"] * len(names)
        self.dtype = np.dtype([("time", np.float64)] +
                              [(name, DTYPES[kind]) for name, kind in zip(names, kinds)])
        self.table = np.zeros(max(1, min(rows, FIRST_ROWS)), self.dtype) if keep else None
        self.count = 0
        self.last_time: float | None = None  # of the last recorded row
        #: column indexes (in values) of the String columns, decoded from bytes, and of the
        #: Binary columns, kept as bytes (hexadecimal in the CSV)
        self._strings = [i for i, kind in enumerate(kinds) if kind == "String"]
        self._binaries = [i for i, kind in enumerate(kinds) if kind == "Binary"]
        #: Boolean columns, written as 1/0 (an FMI 3.0 Boolean is read as True/False)
        self._booleans = [i for i, kind in enumerate(kinds) if kind == "Boolean"]
        self._file = None
        self._stream: CsvStream | None = None
        self._lines: list[str] = []
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            self._file = path.open("w", encoding="utf-8", newline="\n")
            self._file.write(",".join(_quote(n) for n in ["time", *names]) + "\n")
            if stream and rows >= STREAM_ROWS and sys.executable and \
                    all(k in FLOAT64 for k in kinds):
                try:
                    self._stream = CsvStream(path, len(names) + 1)
                except OSError:  # no child process here: write in this one
                    self._stream = None
                else:
                    self._file.close()
                    self._file = None

    def record(self, time: float, values: list) -> None:
        if self._stream is not None and self.table is None:  # the fast path: floats only
            self._send(time, values)
            self.count += 1
            self.last_time = time
            return
        if self._strings or self._binaries:
            values = list(values)
            for i in self._strings:
                value = values[i]
                values[i] = value.decode("utf-8", "replace") if isinstance(value, bytes) \
                    else ("" if value is None else str(value))
        if self.table is not None:
            if self.count == len(self.table):
                self._grow(1)
            self.table[self.count] = (time, *values)
        if self._stream is not None:
            self._send(time, values)
        elif self._file is not None:
            if self._strings or self._binaries or self._booleans:
                cells = [cell(time), *map(cell, values)]
                for i in self._booleans:
                    cells[i + 1] = "1" if values[i] else "0"
                for i in self._strings:
                    cells[i + 1] = _quote(values[i])
                for i in self._binaries:
                    cells[i + 1] = _quote(bytes(values[i] or b"").hex())
                self._lines.append(",".join(cells))
            else:
                self._lines.append(line([time, *values]))
            if len(self._lines) >= FLUSH_ROWS:
                self.flush()
        self.count += 1
        self.last_time = time

    def record_block(self, rows: np.ndarray) -> None:
        """Rows of (time, values ...) at once, every column Real (master.hotloop): the
        same table and file as :meth:`record` row by row, without a Python call per row."""
        n = len(rows)
        if self.table is not None:
            self._grow(n)
            self.table.view(np.float64).reshape(len(self.table), -1)[
                self.count: self.count + n] = rows
        if self._stream is not None:
            self._stream.block.frombytes(np.ascontiguousarray(rows).tobytes())
            self._send_if_full()
        elif self._file is not None and n:
            self.flush()
            self._file.flush()  # what the text layer holds (the header) goes first
            self._file.buffer.write(rows_text(rows))  # ASCII: the bytes as they are
        if n:
            self.count += n
            self.last_time = float(rows[-1, 0])

    def _grow(self, n: int) -> None:
        """Double the table until ``n`` more rows fit."""
        while self.count + n > len(self.table):
            grown = np.zeros(2 * len(self.table), self.dtype)
            grown[: self.count] = self.table
            self.table = grown

    def _send(self, time: float, values: list) -> None:
        """A row to the child writer, which gets FLUSH_ROWS rows at a time."""
        block = self._stream.block
        block.append(time)
        block.extend(values)
        self._send_if_full()

    def _send_if_full(self) -> None:
        if len(self._stream.block) >= FLUSH_ROWS * (len(self.names) + 1):
            self._stream.send()

    def flush(self) -> None:
        if self._stream is not None:
            self._stream.send()
        if self._file is not None and self._lines:
            self._file.write("\n".join(self._lines) + "\n")
            self._file.flush()
            self._lines.clear()

    def close(self) -> None:
        """Write every row still buffered and close the file (waiting for the writer)."""
        self.flush()
        if self._file is not None:
            self._file.close()
            self._file = None
        if self._stream is not None:
            stream, self._stream = self._stream, None
            stream.close()

    def results(self, info: dict | None = None) -> Results:
        table = None if self.table is None else self.table[: self.count]
        return Results(self.names, table, info)
