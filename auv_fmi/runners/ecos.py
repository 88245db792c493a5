"""Run an SSP archive with ecos (PyPI ``ecospy``): a native co-simulation engine in a
separate process, i.e. our pythonfmu FMUs in a host that is not Python.

Recipe (docs/importing.md): the ``ecos`` binary itself needs oneTBB (PyPI ``tbb``) on
``LD_LIBRARY_PATH``. The FMUs need nothing: their binary starts the Python they were
built with (fmu_common/python_host.c), so ecos runs in a minimal environment, without
``LD_PRELOAD``, ``PYTHONHOME`` or ``PYTHONPATH``.
"""

from __future__ import annotations

import csv
import importlib.util
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np


def ecos_binary() -> Path:
    """The ecos executable shipped in the ecospy wheel (found without importing ecospy,
    whose import needs oneTBB on the library path of this process)."""
    spec = importlib.util.find_spec("ecospy")
    if spec is None or spec.origin is None:
        raise FileNotFoundError("ecospy is not installed (pip install ecospy tbb)")
    return Path(spec.origin).parent / "binaries" / "ecos"


def host_environment() -> dict[str, str]:
    """A minimal environment for ecos: a system PATH, HOME, and oneTBB (from the tbb
    wheel in this environment) on LD_LIBRARY_PATH; nothing for Python."""
    return {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp"),
            "LD_LIBRARY_PATH": str(Path(sys.prefix) / "lib")}


def run_ecos(archive: Path, stop_time: float, step: float, timeout: float = 900.0
             ) -> dict[str, np.ndarray]:
    """Simulate ``archive`` with ecos; ``time`` and ``component.variable`` columns."""
    with tempfile.TemporaryDirectory(prefix="auv_fmi_ecos_") as folder:
        binary = Path(folder) / "ecos"
        shutil.copy(ecos_binary(), binary)  # the wheel installs it without the exec bit
        binary.chmod(binary.stat().st_mode | stat.S_IXUSR)
        local = Path(folder) / archive.name
        shutil.copy(archive, local)
        done = subprocess.run(
            [str(binary), "simulate", "--path", local.name, "--stopTime", repr(stop_time),
             "--stepSize", repr(step), "--noParallel", "-l", "warn"],
            cwd=folder, env=host_environment(), capture_output=True, text=True,
            timeout=timeout)
        output = local.with_suffix(".csv")
        if done.returncode != 0 or not output.is_file():
            raise RuntimeError(f"ecos failed with exit code {done.returncode}:\n"
                               f"{done.stdout[-2000:]}{done.stderr[-2000:]}")
        with output.open() as f:
            reader = csv.reader(f)
            header = [h.strip() for h in next(reader)]
            table = np.array([[float(x) for x in row] for row in reader])
    results = {"time": table[:, header.index("time")]}
    for i, name in enumerate(header):
        if "::" in name:
            component, variable = name.split("::", 1)
            results[f"{component}.{variable.split('[')[0]}"] = table[:, i]
    return results
