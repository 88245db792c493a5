"""Observer that records variables at every output point, in memory and/or streamed to
``results.csv`` as the run goes (so that a crash loses at most the last buffer)."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path

import numpy as np

FLUSH_ROWS = 200


class Results(Mapping):
    """Recorded arrays by name: ``time`` and ``component.variable``."""

    def __init__(self, names: list[str], table: np.ndarray | None, info: dict | None = None):
        self.names = names
        self._index = {name: i for i, name in enumerate(["time", *names])}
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
        return self.table[:, self._index[name]]

    def __iter__(self) -> Iterator[str]:
        return iter(self._index)

    def __len__(self) -> int:
        return len(self._index)

    @property
    def time(self) -> np.ndarray:
        return self["time"]


class Recorder:
    """Rows of (time, values...) to an in-memory table and/or a CSV file."""

    def __init__(self, names: list[str], rows: int, path: Path | None = None,
                 keep: bool = True):
        self.names = names
        self.table = np.empty((rows, len(names) + 1)) if keep else None
        self.count = 0
        self._file = None
        self._lines: list[str] = []
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            self._file = path.open("w", encoding="utf-8", newline="\n")
            self._file.write(",".join(f'"{n}"' for n in ["time", *names]) + "\n")

    def record(self, time: float, values: list[float]) -> None:
        if self.table is not None:
            row = self.table[self.count]
            row[0] = time
            row[1:] = values
        if self._file is not None:
            self._lines.append(",".join(map(repr, [time, *values])))
            if len(self._lines) >= FLUSH_ROWS:
                self.flush()
        self.count += 1

    def flush(self) -> None:
        if self._file is not None and self._lines:
            self._file.write("\n".join(self._lines) + "\n")
            self._file.flush()
            self._lines.clear()

    def close(self) -> None:
        self.flush()
        if self._file is not None:
            self._file.close()
            self._file = None

    def results(self, info: dict | None = None) -> Results:
        table = None if self.table is None else self.table[: self.count]
        return Results(self.names, table, info)
