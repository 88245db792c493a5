"""Results files: ``results.csv`` with a ``time`` column and one column per
``component.variable``, readable by ``fmpy.util.read_csv``."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def write_csv(path: Path, results: dict[str, np.ndarray]) -> Path:
    """Write ``results`` (``time`` first) to ``path`` with full double precision."""
    names = ["time", *[name for name in results if name != "time"]]
    table = np.column_stack([np.asarray(results[name], float) for name in names])
    path.parent.mkdir(parents=True, exist_ok=True)
    header = ",".join(f'"{name}"' for name in names)
    np.savetxt(path, table, delimiter=",", header=header, comments="", fmt="%.17g")
    return path


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """Read a results file written by :func:`write_csv` (or by the master)."""
    from fmpy.util import read_csv as fmpy_read_csv

    table = fmpy_read_csv(str(path))
    return {name: np.asarray(table[name]) for name in table.dtype.names}
