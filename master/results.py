"""Results files: ``results.csv`` with a ``time`` column and one column per
``component.variable``, readable by ``fmpy.util.read_csv``."""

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


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """Read a results file written by :func:`write_csv` (or by the master)."""
    from fmpy.util import read_csv as fmpy_read_csv

    table = fmpy_read_csv(str(path))
    return {name: np.asarray(table[name]) for name in table.dtype.names}
