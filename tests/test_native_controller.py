"""ARCControllerC and HelixReferenceC back to back with the Python FMUs and cores: the
same interface, the same outputs on the same inputs, the same closed loop within 1e-9 m,
the same errors and messages (auv_fmi.studies.back_to_back, docs/native.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from auv_fmi.packaging.c_model import MODELS, files
from auv_fmi.studies.back_to_back import CASES, closed_loop, open_loop
from controller_fmu import OUTPUTS, REFERENCE_INPUTS, STATE_INPUTS
from controller_fmu.core import ESTIMATE_INPUTS
from reference_fmu.core import OUTPUT_NAMES
from tests.fmu_tools import interface, model_errors

PAIRS = [("ARCController", "ARCControllerC"), ("HelixReference", "HelixReferenceC")]


def test_the_interface_files_are_the_ones_written_from_the_python_slaves():
    for model in MODELS.values():
        for path, text in files(model).items():
            assert path.read_text(encoding="utf-8") == text, \
                f"{path} is stale: run python -m auv_fmi.packaging.c_model"


@pytest.mark.parametrize(("python", "native"), PAIRS)
def test_the_c_fmu_has_the_variables_of_the_python_fmu(fmu_dir, python, native):
    """Names, value references, types, causality, variability, initial, start values,
    units and descriptions, and the default experiment."""
    expected, got = interface(fmu_dir / f"{python}.fmu"), interface(fmu_dir / f"{native}.fmu")
    assert got == expected
    assert len(got[0]) == (156 if python == "ARCController" else 18)


def test_the_c_fmus_need_no_python_and_ship_their_sources(fmu_dir, tmp_path):
    """The binary links libm and libc only (no libpython); the C sources are in the FMU."""
    import shutil
    import subprocess
    import zipfile

    if shutil.which("readelf") is None:
        pytest.skip("no readelf")
    for _, native in PAIRS:
        with zipfile.ZipFile(fmu_dir / f"{native}.fmu") as archive:
            names = archive.namelist()
            binary = tmp_path / f"{native}.so"
            binary.write_bytes(archive.read(f"binaries/linux64/{native}.so"))
        assert any(n.startswith("sources/") and n.endswith(".c") for n in names)
        assert not any(n.startswith("resources/") for n in names)
        dynamic = subprocess.run(["readelf", "-d", str(binary)], capture_output=True,
                                 text=True, check=True).stdout
        needed = {line.split("[")[1].split("]")[0] for line in dynamic.splitlines()
                  if "(NEEDED)" in line}
        assert needed <= {"libm.so.6", "libc.so.6"}, needed


def test_open_loop_every_output_agrees_to_round_off(fmu_dir):
    """The Python core and the C FMU on the inputs of the in-process paper loop."""
    worst = open_loop(fmu_dir / "ARCControllerC.fmu", stop_time=60.0)
    assert set(worst) == set(OUTPUTS)
    assert max(worst.values()) < 1e-10
    assert worst["stage"] == worst["rho_e"] == worst["z_e"] == 0.0


def test_without_adaptation_every_output_is_bit_identical(fmu_dir):
    """What differs is only the RLS's matrix arithmetic (numpy's BLAS and LAPACK against
    plain loops): without it the C code gives the Python core's bits."""
    worst = open_loop(fmu_dir / "ARCControllerC.fmu", {"adaptation": False}, stop_time=30.0)
    assert max(worst.values()) == 0.0


@pytest.mark.parametrize("case", list(CASES))
def test_closed_loop_positions_agree_within_a_nanometre(paper_ssd, case, record_property):
    row = closed_loop(paper_ssd.parent, case, stop_time=100.0)  # 300 s: docs/native.md
    record_property("max_position_difference_m", row.position)
    record_property("max_thrust_difference", row.thrust)
    assert row.position <= 1e-9
    assert row.thrust <= 1e-6
    if case == "saturated":  # the case is what its name says
        assert row.saturated > 0.1
    if case == "adaptation_off":
        assert row.identical


BAD_PARAMETERS = [
    {"m_u_min": 400.0},
    {"k_rs1": -1.0},
    {"tau_f": -0.2},
    {"kappa": math.nan},
    {"W_hat0": 30.0},
    {"m_u": -215.0},
    {"alpha_u_min": 2.0},
    {"course_authority": 1.5},
    {"crab_filter_share": 1.0},
    {"crab_max": 1.5},
    {"lambda_M": 10.0},
    {"Gamma0_m_u": 2000.0, "lambda_M": 1500.0},
    {"m_u_hat0": 1000.0},  # outside the derived bounds: the message says they were derived
    {"sigma_u_min": 5.0},  # a single bound is a value, not a request to derive
    {"speed_scale": math.inf},
    {"tau_u_max": -1e-05},
    {"k_rho": -1000000.0},
    {"k_z": -0.1},
    {"x_eb_scale": -1e16},
]


@pytest.mark.parametrize("values", BAD_PARAMETERS, ids=lambda v: ",".join(v))
def test_a_bad_parameter_gives_the_same_status_and_message(open_fmu, values):
    python = open_fmu("ARCController", "controller", **values)
    native = open_fmu("ARCControllerC", "controller", **values)
    assert python.initialize() == native.initialize() == 3  # fmi2Error
    assert model_errors(native) == model_errors(python)
    assert model_errors(native)
    assert "initialisation failed: parameter" in model_errors(native)[0]


def test_the_derived_values_and_the_initial_outputs_are_the_python_ones(open_fmu):
    python, native = open_fmu("ARCController", "c"), open_fmu("ARCControllerC", "c")
    vehicle = {"m_u": 31.4, "m_v": 66.0, "m_r": 8.33, "m_w": 66.0, "W": -7.0,
               "tau_u_max": 60.0, "tau_r_max": 20.0}
    python.set(**vehicle)
    native.set(**vehicle)
    assert python.initialize() == native.initialize() == 0
    assert native.get(*OUTPUTS) == python.get(*OUTPUTS)  # initial estimates, derived


@pytest.mark.parametrize(("name", "value"), [("dy_d", math.nan), ("psi", math.inf),
                                             ("x", -math.inf)])
def test_a_bad_input_gives_the_same_status_and_messages(open_fmu, name, value):
    instances = [open_fmu(identifier, "controller") for identifier in PAIRS[0]]
    for instance in instances:
        assert instance.initialize() == 0
        assert instance.step(0.01) == 0
        instance.set(**{name: value})
        assert instance.step(0.01) == 3
        assert instance.step(0.01) == 3  # refused: the instance is in the error state
    python, native = map(model_errors, instances)
    assert native == python and len(native) == 2
    assert f"input {name} = {value} at t = 0.01 s is not finite" in native[0]
    assert "refused: the instance is in the error state" in native[1]


def test_a_sample_that_does_not_advance_is_refused_by_both(open_fmu):
    instances = [open_fmu(identifier, "controller") for identifier in PAIRS[0]]
    for instance in instances:
        assert instance.initialize() == 0
        assert instance.step(0.01) == 0
        instance.time = 0.0  # the same sample again
        assert instance.step(0.01) == 3
    python, native = map(model_errors, instances)
    assert native == python
    assert "the sample at t = 0 s is not after the previous one at t = 0 s" in native[0]


def test_wrong_value_references_and_types_are_errors_not_crashes(open_fmu):
    native = open_fmu("ARCControllerC", "controller")
    slave = native.slave
    for call in (lambda: slave.getReal([10_000]), lambda: slave.setReal([native.vr("tau_u")],
                                                                       [1.0]),
                 lambda: slave.getReal([native.vr("adaptation")]),
                 lambda: slave.getBoolean([native.vr("k_rho")])):
        with pytest.raises(FMICallException):
            call()
    assert any("is an output, not settable" in t for t in native.log.errors())
    assert any("no Boolean variable has value reference" in t for t in native.log.errors())
    assert slave.getBoolean([native.vr("adaptation")]) == [True]
    assert native.initialize() == 0  # still usable


@pytest.mark.parametrize("values", [{}, {"radius": 3.0, "omega": 0.2, "z_rate": -0.05}])
def test_the_c_reference_gives_the_python_outputs_bit_for_bit(open_fmu, values):
    instances = [open_fmu(identifier, "reference", **values) for identifier in PAIRS[1]]
    for instance in instances:
        assert instance.initialize(start_time=2.5) == 0
    python, native = instances
    assert native.get(*OUTPUT_NAMES) == python.get(*OUTPUT_NAMES)
    for _ in range(500):
        assert python.step(0.1) == native.step(0.1) == 0
        assert native.get(*OUTPUT_NAMES) == python.get(*OUTPUT_NAMES)


def test_a_bad_reference_parameter_gives_the_same_message(open_fmu):
    instances = [open_fmu(identifier, "reference", omega=math.inf) for identifier in PAIRS[1]]
    assert [i.initialize() for i in instances] == [3, 3]
    python, native = map(model_errors, instances)
    assert native == python
    assert "initialisation failed: parameter omega = inf is not finite" in native[0]


def test_inputs_are_the_state_then_the_reference_then_the_estimates(fmu_dir):
    description = read_model_description(str(fmu_dir / "ARCControllerC.fmu"))
    inputs = [v.name for v in description.modelVariables if v.causality == "input"]
    assert inputs == [*STATE_INPUTS, *REFERENCE_INPUTS, *ESTIMATE_INPUTS]
    outputs = [v.name for v in description.modelVariables if v.causality == "output"]
    assert outputs == list(OUTPUTS)
    assert np.all([v.initial == "exact" for v in description.modelVariables
                   if v.causality == "output"])


def test_a_sweep_of_the_native_system_equals_the_pythonfmu_one_run_by_run(paper_ssd, tmp_path):
    """The same parameter sets (plant and controller values) on both systems: every
    metric within 1e-6 (positions in m, thrusts in N, estimates in their units)."""
    from auv_fmi.studies.sweep.report import largest_differences, read_runs
    from tests.fmu_tools import auv_fmi

    native = paper_ssd.with_name("paper_native.ssd")
    done = auv_fmi("sweep", "--system", str(paper_ssd), "--system", str(native),
                   "--samples", "2", "--vary", "plant.m_u=-30%:+30%", "--vary",
                   "plant.m_v=-30%:+30%", "--vary", "controller.k_rho=1:2", "--seed", "4",
                   "--stop-time", "80", "--workers", "2", "--out", "both", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    rows = read_runs(tmp_path / "both" / "runs.csv")
    assert [r["status"] for r in rows] == ["ok"] * 4
    gaps = largest_differences(rows, str(paper_ssd), str(native))
    assert len(gaps) > 30 and "horizontal_max" in gaps and "mean_m_u_hat" in gaps
    assert max(gaps.values()) <= 1e-6, max(gaps.items(), key=lambda item: item[1])


def test_the_back_to_back_command_refuses_what_it_cannot_run(tmp_path, monkeypatch, capsys):
    from auv_fmi.studies import back_to_back

    with pytest.raises(SystemExit) as refused:
        back_to_back.main(["nope"])
    assert refused.value.code == 2 and "no case 'nope'" in capsys.readouterr().err
    (tmp_path / "systems").mkdir()
    (tmp_path / "systems" / "paper_cplant.ssd").write_text(
        (back_to_back.ROOT / "systems" / "paper_cplant.ssd").read_text())
    monkeypatch.setattr(back_to_back, "ROOT", tmp_path)  # no fmus/ there
    assert back_to_back.main(["paper", "--stop-time", "1"]) == 1
    assert "HelixReference.fmu does not exist" in capsys.readouterr().err
