"""Results files: ``results.csv`` with a ``time`` column and one column per
``component.variable``; String values quoted (RFC 4180). A file without String columns
is also readable by ``fmpy.util.read_csv``."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def write_csv(path: Path, results: dict[str, np.ndarray]) -> Path:
    """Write ``results`` (``time`` first) to ``path``, in the same format as the
    master's streamed results (master.recorder.Recorder)."""
    from master.recorder import Recorder

    names = [name for name in results if name != "time"]
    columns = [np.asarray(results[name], float).tolist() for name in names]
    recorder = Recorder(names, 0, path, keep=False)
    try:
        for i, time in enumerate(np.asarray(results["time"], float).tolist()):
            recorder.record(time, [column[i] for column in columns])
    finally:
        recorder.close()
    return path


def _column_name(header: str) -> str:
    """``component.variable`` for a column header: ours as it is, ecos's
    ``component::variable[REAL]`` translated."""
    name = header.strip()
    if "::" in name:
        component, variable = name.split("::", 1)
        name = f"{component.strip()}.{variable.split('[')[0].strip()}"
    return name


def _numeric_rows(lines, columns: int) -> np.ndarray | None:
    """The rest of ``lines`` as a (rows, columns) float64 array if every value is a
    number (numpy parses repr() exactly); None otherwise (strings, ragged rows, no rows),
    which the csv module then reads with its own messages."""
    import warnings

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # "input contained no data"
            table = np.loadtxt(lines, delimiter=",", ndmin=2, dtype=np.float64,
                               comments=None)
    except (ValueError, UserWarning):
        return None
    return table if table.shape[1] == columns else None


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """Read a results file written by :func:`write_csv`, by the master or by ecos: a
    float64 array per numeric column, an array of str per String (quoted) column."""
    import csv

    with open(path, newline="", encoding="utf-8") as f:
        header = next(csv.reader(f), None)
        if not header:
            raise ValueError(f"{path}: no header line")
        names = [_column_name(name) for name in header]
        numbers = _numeric_rows(f, len(names))
        if numbers is not None:  # the common case, parsed in C
            return {name: numbers[:, i].copy() for i, name in enumerate(names)}
        f.seek(0)
        next(csv.reader(f))
        try:
            rows = list(csv.reader(f, quoting=csv.QUOTE_NONNUMERIC))
        except (ValueError, csv.Error) as error:  # an unquoted value that is no number
            raise ValueError(f"{path}: not a results file: {error}") from None
    for number, row in enumerate(rows, start=2):
        if len(row) != len(names):
            raise ValueError(f"{path}, line {number}: {len(row)} values for {len(names)} "
                             "columns")
    results = {}
    for i, name in enumerate(names):
        column = [row[i] for row in rows]
        if all(isinstance(value, float) for value in column):
            results[name] = np.array(column, dtype=np.float64)
        else:
            results[name] = np.array([str(value) for value in column], dtype=object)
    return results
