"""AUVPlant6C, the 6-DOF plant's C twin, back to back with AUVPlant6 (the pythonfmu FMU
of plant6_fmu/core.py): the same interface, the same outputs on the same inputs to
round-off, the same checks and messages, FMU state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_fmi.studies.back_to_back import lockstep
from tests.fmu_tools import interface, model_errors

STEP = 0.01


def test_the_c_twin_has_the_variables_of_the_python_fmu(fmu_dir):
    assert interface(fmu_dir / "AUVPlant6C.fmu") == interface(fmu_dir / "AUVPlant6.fmu")


def _inputs(seconds: float) -> dict[str, np.ndarray]:
    """A wrench that turns, rolls and pitches the vehicle, in a current that changes:
    every term of the model (Coriolis, quadratic damping on the relative velocity,
    restoring moments) is exercised."""
    t = np.arange(0.0, seconds + STEP / 2, STEP)
    return {"tau_u": 30.0 * np.sin(0.7 * t), "tau_v": 5.0 * np.cos(1.3 * t),
            "tau_w": -8.0 + 4.0 * np.sin(0.4 * t), "tau_p": 0.8 * np.sin(2.0 * t),
            "tau_q": -0.6 * np.cos(1.1 * t), "tau_r": 3.0 * np.sin(0.5 * t),
            "current_x": 0.2 * np.cos(0.1 * t), "current_y": 0.1 + 0.0 * t,
            "current_z": 0.02 * np.sin(0.3 * t)}


@pytest.mark.parametrize("parameters", [
    {"h_max": 0.005},
    # an offset centre of gravity and buoyancy (every term of C_RB and g(eta))
    {"h_max": 0.01, "x_g": 0.02, "y_g": -0.01, "z_g": 0.03, "x_b": -0.01, "y_b": 0.005,
     "phi0": 0.2, "theta0": -0.1, "psi0": 1.0, "u0": 0.3, "r0": 0.1},
], ids=["default", "offset"])
def test_on_the_same_inputs_every_output_is_the_python_one(fmu_dir, parameters):
    """To round-off: numpy sums the matrix products in another order than the C loops."""
    worst = lockstep(fmu_dir / "AUVPlant6.fmu", fmu_dir / "AUVPlant6C.fmu", _inputs(5.0),
                     STEP, parameters)
    assert set(worst) >= {"x", "phi", "theta", "udot", "q"}
    assert max(worst.values()) < 1e-10, worst


BAD_PARAMETERS = [{"m": 0.0}, {"I_y": math.nan}, {"X_u": 13.7}, {"N_rr": 1.0, "m": -1.0},
                  {"h_max": 0.0}, {"theta0": math.inf}]


@pytest.mark.parametrize("values", BAD_PARAMETERS, ids=[",".join(v) for v in BAD_PARAMETERS])
def test_a_bad_parameter_gives_the_same_status_and_message(open_fmu, values):
    py = open_fmu("AUVPlant6", "plant", **values)
    native = open_fmu("AUVPlant6C", "plant", **values)
    assert py.initialize() == native.initialize() == 3  # fmi2Error
    assert model_errors(native) == model_errors(py)
    assert "initialisation failed: parameter" in model_errors(native)[0]


def test_a_bad_input_gives_the_same_status_and_message(open_fmu):
    py, native = open_fmu("AUVPlant6", "plant"), open_fmu("AUVPlant6C", "plant")
    for instance in (py, native):
        assert instance.initialize() == 0
        assert instance.step(STEP) == 0
        instance.set(current_y=math.nan)
    assert py.step(STEP) == native.step(STEP) == 3
    assert model_errors(native) == model_errors(py)
    assert "input current_y = nan at t = 0.01 s is not finite" in model_errors(native)[0]


@pytest.mark.parametrize("identifier", ["AUVPlant6C", "AUVPlant6C3"])
def test_the_fmu_state_replays_the_run(fmu_dir, identifier):
    """Get the state after 2 s, run 2 s, set it, run the same 2 s again: the same bits."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    path = fmu_dir / f"{identifier}.fmu"
    description = read_model_description(path)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    outputs = [vr[v.name] for v in description.modelVariables if v.causality == "output"]
    fmi3 = description.fmiVersion.startswith("3")
    cls = FMU3Slave if fmi3 else FMU2Slave
    slave = cls(guid=description.guid, unzipDirectory=_unzipped(path),
                modelIdentifier=description.coSimulation.modelIdentifier,
                instanceName="plant")
    slave.instantiate()
    set_real = slave.setFloat64 if fmi3 else slave.setReal
    get_real = slave.getFloat64 if fmi3 else slave.getReal
    set_real([vr["tau_u"], vr["tau_p"], vr["current_x"]], [20.0, 0.5, 0.1])
    if fmi3:
        slave.enterInitializationMode(startTime=0.0)
    else:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
    slave.exitInitializationMode()
    t = 0.0
    for _ in range(200):
        slave.doStep(t, STEP)
        t += STEP
    get, put, free = (("getFMUState", "setFMUState", "freeFMUState") if fmi3 else
                      ("getFMUstate", "setFMUstate", "freeFMUstate"))
    state = getattr(slave, get)()
    runs = []
    for _ in range(2):
        getattr(slave, put)(state)
        rows, time = [], t
        for _ in range(200):
            slave.doStep(time, STEP)
            time += STEP
            rows.append(get_real(outputs))
        runs.append(rows)
    getattr(slave, free)(state)
    slave.terminate()
    slave.freeInstance()
    assert runs[0] == runs[1]
    assert runs[0][0] != runs[0][-1]  # the vehicle does move


def _unzipped(fmu) -> str:
    from fmpy import extract

    return extract(str(fmu))
