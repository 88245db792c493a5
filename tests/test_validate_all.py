"""``fmpy validate`` on every FMU that ``auv-fmi build`` makes: no problems, units included."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from auv_fmi.build import C_FMUS, FMUS, have_c_toolchain

NAMES = [spec.identifier for spec in FMUS] + (list(C_FMUS) if have_c_toolchain() else [])


@pytest.mark.parametrize("identifier", NAMES)
def test_fmpy_validate_reports_no_problems(fmu_dir, identifier):
    fmpy_command = Path(sys.executable).with_name("fmpy")  # the console script of this env
    done = subprocess.run([str(fmpy_command), "validate", str(fmu_dir / f"{identifier}.fmu")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "No problems found" in done.stdout
