"""The Python API for the fmpy user (auv_fmi.simulate, auv_fmi.variables): fmpy's
argument names, a structured array as the result, one FMU given directly, inputs as time
series interpolated as fmpy does, and a callback that can stop the run."""

from __future__ import annotations

from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.simulation import Input

import auv_fmi
from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master.errors import MasterError
from master.inputs import InputSeries
from master.system import Endpoint

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    if not have_c_toolchain():
        pytest.skip("needs a C compiler and cmake")
    folder = tmp_path_factory.mktemp("api")
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    build_c_fmu("Stopper", DATA / "stopper_c", folder)
    return folder


def test_the_package_exports_its_api():
    for name in ("simulate", "variables", "tracking_metrics", "run_metrics", "plot_figures",
                 "default_window", "__version__"):
        assert name in auv_fmi.__all__ and hasattr(auv_fmi, name)


def test_a_system_gives_a_structured_array(paper_ssd):
    result = auv_fmi.simulate(paper_ssd, stop_time=2.0, step_size=0.02, output_interval=0.1,
                              start_values={"plant.m_u": 250.0},
                              output=["plant.x", "controller.tau_u"])
    assert isinstance(result, np.ndarray)
    assert result.dtype.names == ("time", "plant.x", "controller.tau_u")
    assert len(result) == 21 and result["time"][-1] == 2.0


def test_one_fmu_is_named_as_fmpy_names_it_and_gives_fmpys_result(lab):
    ours = auv_fmi.simulate(lab / "Stopper.fmu", start_values={"stop_at": 0.3})
    theirs = fmpy.simulate_fmu(str(lab / "Stopper.fmu"), start_values={"stop_at": 0.3})
    assert ours.dtype.names == theirs.dtype.names == ("time", "t", "steps")
    np.testing.assert_allclose(ours["time"], theirs["time"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(ours["steps"], theirs["steps"])


def test_inputs_are_interpolated_as_fmpy_interpolates_them(lab):
    signals = np.array([(0.0, 0.0, 1), (0.35, 2.0, 1), (0.35, 4.0, 5), (1.0, -1.0, 7)],
                       dtype=[("time", float), ("a.r_in", float), ("a.i_in", np.int32)])
    checked = auv_fmi.running.api.Runner(lab / "AllTypes.fmu").checked
    checked.variables["a"] = checked.variables.pop("AllTypes")  # name the component "a"
    series = InputSeries(signals, checked, set())
    times, table = signals["time"], np.stack([signals["a.r_in"]])
    ints = np.stack([signals["a.i_in"]])
    for t in (-1.0, 0.0, 0.1, 0.2, 0.35, 0.5, 0.999, 1.0, 2.0):
        values = series.values_at(t)
        real, _ = Input.interpolate(t, times, table, discrete=False, after_event=True)
        integer, _ = Input.interpolate(t, times, ints, discrete=True, after_event=True)
        assert values[Endpoint("a", "r_in")] == real[0], t
        assert values[Endpoint("a", "i_in")] == integer[0], t


def test_inputs_drive_the_fmu(lab):
    ramp = np.array([(0.0, 0.0), (1.0, 2.0)], dtype=[("time", float), ("r_in", float)])
    result = auv_fmi.simulate(lab / "AllTypes.fmu", input=ramp, stop_time=1.0,
                              step_size=0.1, output=["r_out", "r_in"])
    # r_out = 1.5 r_in, computed from the input the step held (set at its start)
    np.testing.assert_allclose(result["r_out"][1:], 1.5 * 2.0 * result["time"][:-1],
                               atol=1e-12)


def test_bad_inputs_are_refused(lab):
    wrong = np.array([(0.0, 1.0)], dtype=[("time", float), ("r_out", float)])
    with pytest.raises(MasterError, match=r"input: AllTypes\.r_out is output, not an input"):
        auv_fmi.simulate(lab / "AllTypes.fmu", input=wrong)
    backwards = np.array([(1.0, 1.0), (0.0, 1.0)], dtype=[("time", float), ("r_in", float)])
    with pytest.raises(MasterError, match="'time' must be finite and non-decreasing"):
        auv_fmi.simulate(lab / "AllTypes.fmu", input=backwards)
    with pytest.raises(MasterError, match="nope"):
        auv_fmi.simulate(lab / "AllTypes.fmu", start_values={"nope": 1.0})


def test_step_finished_can_stop_the_run(lab):
    seen = []

    def callback(time, runner):
        seen.append(time)
        return time < 0.05

    result = auv_fmi.simulate(lab / "AllTypes.fmu", stop_time=1.0, step_finished=callback)
    assert result["time"][-1] == 0.05 and seen[-1] == 0.05


def test_variables_lists_every_variable_with_its_value(fmu_dir):
    rows = auv_fmi.variables(fmu_dir / "ARCController.fmu")
    counts = {c: sum(r["causality"] == c for r in rows) for c in ("parameter", "input",
                                                                  "output")}
    assert counts == {"parameter": 109, "input": 28, "output": 19}
    tau = next(r for r in rows if r["name"] == "tau_u_max")
    assert tau["value"] == 500.0 and tau["unit"] == "N" and tau["component"] == "ARCController"


def test_variables_of_a_system_apply_its_bindings(paper_ssd):
    rows = auv_fmi.variables(paper_ssd)
    assert {r["component"] for r in rows} == {"reference", "controller", "plant"}
    m_u = next(r for r in rows if r["component"] == "plant" and r["name"] == "m_u")
    assert m_u["value"] == 215.0 and m_u["unit"] == "kg"


def test_the_public_names_are_at_the_top_of_the_package():
    """auv_fmi.simulate, auv_fmi.Runner and the rest stay where users import them, whatever
    the package's layout inside."""
    import master

    assert auv_fmi.Runner is master.Runner
    for name in auv_fmi.__all__:
        assert callable(getattr(auv_fmi, name)) or name == "__version__", name
