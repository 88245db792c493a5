"""LOSPIDControllerC, the C twin of the LOS + PID baseline, back to back with the pythonfmu
LOSPIDController: the same interface, the same outputs on the same inputs, the same
closed loops (the paper's and the realistic one) within 1e-9 m, the same errors and
messages, and a replayable FMU state (docs/native.md)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import auv_fmi
from auv_fmi.studies.back_to_back import lockstep
from auv_fmi.studies.systems import connections
from tests.fmu_tools import interface, model_errors

STEP = 0.01


def test_the_c_twin_has_the_variables_of_the_python_fmu(fmu_dir):
    expected = interface(fmu_dir / "LOSPIDController.fmu")
    assert interface(fmu_dir / "LOSPIDControllerC.fmu") == expected
    assert len(expected[0]) == 18 + 28 + 3  # parameters, inputs (ARC's ports), thrusts


def test_on_the_inputs_of_the_realistic_loop_every_output_is_the_python_one(paper_ssd,
                                                                            fmu_dir):
    """60 s of the controller's inputs in systems/realistic_lospid_native.ssd (the
    approach at the thrust limits, the soft switch, tracking), fed to both at every
    0.1 s sample: every thrust within 1e-9 N."""
    run = auv_fmi.simulate(paper_ssd.parent / "realistic_lospid_native.ssd", stop_time=60.0)
    every = 10
    inputs = {i: run[f"{s}.{o}"][::every] for s, o, e, i in connections() if e == "controller"}
    worst = lockstep(fmu_dir / "LOSPIDController.fmu", fmu_dir / "LOSPIDControllerC.fmu",
                     inputs, every * STEP)
    assert set(worst) == {"tau_u", "tau_r", "tau_w"}
    assert max(worst.values()) < 1e-9, worst
    assert np.abs(run["controller.tau_r"]).max() == 200.0  # the limits were reached


def _with_native_controller(ssd, name: str):
    """``ssd`` with LOSPIDControllerC as the controller, written beside it as ``name``."""
    text = ssd.read_text(encoding="utf-8")
    native, count = re.subn(r'source="\.\./fmus/LOSPIDController\.fmu"',
                            'source="../fmus/LOSPIDControllerC.fmu"', text)
    assert count == 1
    path = ssd.with_name(name)
    path.write_text(native, encoding="utf-8")
    return path


@pytest.mark.parametrize(("system", "stop_time"), [("paper_lospid.ssd", 100.0),
                                                   ("realistic_lospid.ssd", 40.0)])
def test_the_closed_loop_is_the_pythonfmu_one_within_a_nanometre(paper_ssd, system,
                                                                stop_time):
    """The paper's loop (100 s) and the realistic loop (40 s), each once with
    LOSPIDController and once with LOSPIDControllerC: positions within 1e-9 m, thrusts
    within 1e-6 N."""
    source = paper_ssd.with_name(system)
    python = auv_fmi.simulate(source, stop_time=stop_time)
    native = auv_fmi.simulate(_with_native_controller(source, f"c_{system}"),
                              stop_time=stop_time)
    for name in ("plant.x", "plant.y", "plant.z"):
        assert np.max(np.abs(python[name] - native[name])) < 1e-9, name
    for name in ("controller.tau_u", "controller.tau_r", "controller.tau_w"):
        assert np.max(np.abs(python[name] - native[name])) < 1e-6, name
    assert np.abs(python["plant.x"]).max() > 1.0  # the vehicle did move


@pytest.mark.parametrize("values", [{"kp_psi": 0.0}, {"ki_u": -1.0}, {"u_max": math.nan},
                                    {"lookahead": 0.0, "kd_z": -2.0}],
                         ids=["kp-zero", "negative-gain", "nan", "two-bad"])
def test_a_bad_parameter_gives_the_same_status_and_message(open_fmu, values):
    py = open_fmu("LOSPIDController", "x", **values)
    native = open_fmu("LOSPIDControllerC", "x", **values)
    assert py.initialize() == native.initialize() == 3  # fmi2Error
    assert model_errors(native) == model_errors(py)
    assert "initialisation failed: parameter" in model_errors(native)[0]


def test_a_bad_input_gives_the_same_status_and_messages(open_fmu):
    py, native = open_fmu("LOSPIDController", "x"), open_fmu("LOSPIDControllerC", "x")
    for instance in (py, native):
        assert instance.initialize() == 0
        assert instance.step(STEP) == 0
        instance.set(dy_d=math.inf)
    assert py.step(STEP) == native.step(STEP) == 3
    assert model_errors(native) == model_errors(py)
    assert "input dy_d = inf at t = 0.01 s is not finite" in model_errors(native)[0]


def test_the_fmu_state_replays_its_run(open_fmu):
    """fmi2GetFMUstate after 5 s, 5 s more, fmi2SetFMUstate, the same 5 s again: the same
    thrusts bit for bit (the integrators are in the state)."""
    instance = open_fmu("LOSPIDControllerC", "x", x_d=0.3, y_d=0.1, z_d=0.05, u=0.3)
    assert instance.initialize() == 0
    for _ in range(500):
        instance.step(STEP)
    state = instance.slave.getFMUstate()
    start = instance.time
    first = [instance.step(STEP) or instance.get("tau_u", "tau_r", "tau_w")
             for _ in range(500)]
    instance.slave.setFMUstate(state)
    instance.time = start
    second = [instance.step(STEP) or instance.get("tau_u", "tau_r", "tau_w")
              for _ in range(500)]
    instance.slave.freeFMUstate(state)
    assert first == second
    assert len({tuple(row) for row in first}) > 1  # the integrators do move
