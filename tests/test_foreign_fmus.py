"""FMUs not made with pythonfmu: a small C FMU with other port names, and the C plant."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from auv_fmi.packaging.build import COMMON, FmuSpec, build_all, build_c_fmu, have_c_toolchain
from master import simulate

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")


@pytest.fixture(scope="module")
def mixed(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("mixed")
    build_all(folder, (FmuSpec("FirstOrder", DATA / "slave_firstorder_for_tests.py",
                               (COMMON,)),))
    build_c_fmu("Integrator", DATA / "integrator_c", folder)
    shutil.copy(DATA / "mixed.ssd", folder / "mixed.ssd")
    return folder / "mixed.ssd"


def test_c_fmu_with_other_port_names_through_ssp(mixed):
    """a: y' = -a y + b u with u = 1 held; sum: level' = gain drive, drive <- a.y."""
    h = 0.01
    results = simulate(mixed, step=h)
    t = results.time
    a, b, x0, gain, level0 = 0.5, 2.0, 3.0, 0.25, -1.0
    y = x0 * np.exp(-a * t) + b / a * (1.0 - np.exp(-a * t))  # exact for u held at 1
    np.testing.assert_allclose(results["a.y"], y, rtol=0, atol=1e-12)
    # the integrator steps first (it reads a): over [t_k, t_k+1] it holds drive = y(t_k)
    level = level0 + gain * h * np.concatenate([[0.0], np.cumsum(y[:-1])])
    np.testing.assert_allclose(results["sum.level"], level, rtol=0, atol=1e-12)
    assert results.info["order"] == ["sum", "a"]
    assert math.isclose(results["sum.level"][-1], level0 + gain * h * y[:-1].sum())


def test_c_plant_metrics_equal_the_python_plant(paper_ssd, record_property):
    cplant = paper_ssd.with_name("paper_cplant.ssd")
    shutil.copy(Path(__file__).resolve().parent.parent / "systems" / "paper_cplant.ssd", cplant)
    record = ["plant.x", "plant.y", "plant.z"]
    python_plant = simulate(paper_ssd, record=record, stop_time=60.0)
    c_plant = simulate(cplant, record=record, stop_time=60.0)
    worst = max(float(np.abs(python_plant[n] - c_plant[n]).max()) for n in record)
    record_property("max_position_difference_c_vs_python", worst)
    print(f"\nC plant vs Python plant, 60 s: max |position difference| {worst:.3e} m")
    assert worst <= 1e-6


def test_c_plant_rejects_invalid_parameter_and_input(paper_ssd):
    from master.errors import SimulationError

    cplant = paper_ssd.with_name("paper_cplant.ssd")
    shutil.copy(Path(__file__).resolve().parent.parent / "systems" / "paper_cplant.ssd", cplant)
    with pytest.raises(SimulationError, match=r"component plant: fmi2ExitInitializationMode "
                                              r"failed .*parameter m_u = -1\.0 must be > 0"):
        simulate(cplant, stop_time=1.0, parameters={"plant.m_u": -1.0})
