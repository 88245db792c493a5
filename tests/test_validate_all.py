"""Every FMU that ``auv-fmi build`` makes passes two validators: ``fmpy validate`` (units
included) and the stricter checker of fmu-manipulation-toolbox (``fmutool -check``), which
also applies the FMI 2.0 rules that fmpy misses: the table of allowed combinations of
causality, variability and initial (FMI 2.0 section 2.2.7) and the start-value rules."""

from __future__ import annotations

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from auv_fmi.packaging.build import C_FMUS, PYTHON_FMUS, c_fmu_version, have_c_toolchain

NAMES = [spec.identifier for spec in PYTHON_FMUS] + (list(C_FMUS) if have_c_toolchain()
                                                     else [])
VERSIONS = {spec.identifier: f"{spec.fmi_version}.0" for spec in PYTHON_FMUS} | {
    name: c_fmu_version(name) for name in C_FMUS}
SCRIPTS = Path(sys.executable).parent  # the console scripts of this environment


def fmutool_check(fmu: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(SCRIPTS / "fmutool"), "-input", str(fmu), "-check"],
                          capture_output=True, text=True)


@pytest.mark.parametrize("identifier", NAMES)
def test_fmpy_validate_reports_no_problems(fmu_dir, identifier):
    done = subprocess.run([str(SCRIPTS / "fmpy"), "validate",
                           str(fmu_dir / f"{identifier}.fmu")], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "No problems found" in done.stdout


@pytest.mark.parametrize("identifier", NAMES)
def test_fmi_semantic_checker_reports_no_problems(fmu_dir, identifier):
    done = fmutool_check(fmu_dir / f"{identifier}.fmu")
    output = done.stdout + done.stderr
    version = VERSIONS[identifier]
    assert done.returncode == 0, output
    assert f"compliant with FMI-{version}" in output  # the XSD schema
    assert f"No semantic error against the FMI-{version[0]} standard" in output
    assert "ERROR" not in output


def test_the_checker_rejects_initial_on_an_input(fmu_dir, tmp_path):
    """What AUVPlantC's description had until it was fixed: initial="exact" on its
    continuous inputs, which FMI 2.0 forbids and fmpy validate accepts."""
    source = fmu_dir / ("AUVPlantC.fmu" if "AUVPlantC" in NAMES else "AUVPlant.fmu")
    broken = tmp_path / source.name
    with zipfile.ZipFile(source) as original, zipfile.ZipFile(broken, "w") as copy:
        for info in original.infolist():
            data = original.read(info)
            if info.filename == "modelDescription.xml":
                data = re.sub(rb'(name="tau_u"[^>]*causality="input")', rb'\1 initial="exact"',
                              data, count=1)
                assert b'initial="exact"' in data
            copy.writestr(info, data)
    done = fmutool_check(broken)
    assert done.returncode != 0
    assert ("Variable 'tau_u': initial must not be set with causality='input' and "
            "variability='continuous'") in done.stdout + done.stderr
