"""The C twins of the real vehicles' FMUs (AUVPlant6C, T200ThrustersC, ThrustAllocationC)
back to back with their pythonfmu FMUs: the same interface, the same outputs on the same
inputs to round-off, the same checks and messages, FMU state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_fmi.studies.back_to_back import lockstep
from tests.fmu_tools import interface, model_errors

STEP = 0.01


PAIRS = [("AUVPlant6", "AUVPlant6C"), ("T200Thrusters", "T200ThrustersC"),
         ("ThrustAllocation", "ThrustAllocationC")]


@pytest.mark.parametrize(("python", "native"), PAIRS)
def test_the_c_twin_has_the_variables_of_the_python_fmu(fmu_dir, python, native):
    assert interface(fmu_dir / f"{native}.fmu") == interface(fmu_dir / f"{python}.fmu")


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
def test_on_the_same_inputs_the_plant_is_the_python_one(fmu_dir, parameters):
    """To round-off: numpy sums the matrix products in another order than the C loops."""
    worst = lockstep(fmu_dir / "AUVPlant6.fmu", fmu_dir / "AUVPlant6C.fmu", _inputs(5.0),
                     STEP, parameters)
    assert set(worst) >= {"x", "phi", "theta", "udot", "q"}
    assert max(worst.values()) < 1e-10, worst


def test_on_the_same_commands_the_thrusters_are_the_python_ones(fmu_dir):
    """Commands that reverse, saturate (beyond +-1: clipped) and rest: thrusts and wrench
    to round-off."""
    t = np.arange(0.0, 3.0 + STEP / 2, STEP)
    commands = {f"V_{i}": 1.2 * np.sin((0.5 + 0.3 * i) * t + i) for i in range(1, 9)}
    commands["V_3"][100:150] = 0.0
    worst = lockstep(fmu_dir / "T200Thrusters.fmu", fmu_dir / "T200ThrustersC.fmu", commands,
                     STEP, {"h_max": 0.002})
    assert set(worst) >= {"thrust_1", "thrust_8", "tau_u", "tau_q"}
    assert max(worst.values()) < 1e-9, worst


def test_on_the_same_demands_the_allocation_is_the_python_one(fmu_dir):
    """Within the thrusters' reach and beyond it (share < 1), with unequal weights: the
    moments and the share to round-off, the commands within 1e-7: a saturated thrust is
    F_MAX to round-off, and at the flat top of eq. (18) (F'(V_PEAK) = 0) a thrust
    1e-14 N apart is a command sqrt(2e-14 / |F''|) ~ 1e-8 apart."""
    t = np.arange(0.0, 4.0 + STEP / 2, STEP)
    demands = {"tau_u": 120.0 * np.sin(t), "tau_r": 20.0 * np.cos(1.7 * t),
               "tau_w": 60.0 * np.sin(0.6 * t), "phi": 0.1 * np.sin(3.0 * t),
               "theta": -0.05 * np.cos(2.0 * t), "p": 0.3 * np.cos(3.0 * t), "q": 0.1 + 0 * t}
    weights = {"weight_2": 2.0, "weight_7": 0.5, "omega": 6.0, "zeta": 0.8}
    worst = lockstep(fmu_dir / "ThrustAllocation.fmu", fmu_dir / "ThrustAllocationC.fmu",
                     demands, STEP, weights)
    assert set(worst) >= {"V_1", "V_8", "tau_p", "share"}
    assert max(v for n, v in worst.items() if n.startswith("V_")) < 1e-7, worst
    assert max(v for n, v in worst.items() if not n.startswith("V_")) < 1e-9, worst


def test_the_allocation_does_saturate_in_that_case(open_fmu):
    native = open_fmu("ThrustAllocationC", "allocation", tau_u=120.0, tau_w=60.0)
    assert native.initialize() == 0
    share, = native.get("share")
    assert 0.3 < share < 1.0


BAD_PARAMETERS = [
    ("AUVPlant6", {"m": 0.0}), ("AUVPlant6", {"I_y": math.nan}), ("AUVPlant6", {"X_u": 13.7}),
    ("AUVPlant6", {"N_rr": 1.0, "m": -1.0}), ("AUVPlant6", {"h_max": 0.0}),
    ("AUVPlant6", {"theta0": math.inf}), ("T200Thrusters", {"h_max": -0.001}),
    ("ThrustAllocation", {"omega": 0.0}), ("ThrustAllocation", {"zeta": -1.0}),
    ("ThrustAllocation", {"K_pdot": 0.2}), ("ThrustAllocation", {"weight_5": 0.0}),
    ("ThrustAllocation", {"M_qdot": math.nan, "weight_1": -1.0}),
]


@pytest.mark.parametrize(("python", "values"), BAD_PARAMETERS,
                         ids=[f"{p}-{','.join(v)}" for p, v in BAD_PARAMETERS])
def test_a_bad_parameter_gives_the_same_status_and_message(open_fmu, python, values):
    py = open_fmu(python, "x", **values)
    native = open_fmu(f"{python}C", "x", **values)
    assert py.initialize() == native.initialize() == 3  # fmi2Error
    assert model_errors(native) == model_errors(py)
    assert "initialisation failed: parameter" in model_errors(native)[0]


@pytest.mark.parametrize(("python", "name"), [("AUVPlant6", "current_y"),
                                              ("T200Thrusters", "V_6"),
                                              ("ThrustAllocation", "theta")])
def test_a_bad_input_gives_the_same_status_and_message(open_fmu, python, name):
    py, native = open_fmu(python, "x"), open_fmu(f"{python}C", "x")
    for instance in (py, native):
        assert instance.initialize() == 0
        assert instance.step(STEP) == 0
        instance.set(**{name: math.nan})
    assert py.step(STEP) == native.step(STEP) == 3
    assert model_errors(native) == model_errors(py)
    assert f"input {name} = nan at t = 0.01 s is not finite" in model_errors(native)[0]


STATE_INPUTS = {"AUVPlant6": {"tau_u": 20.0, "tau_p": 0.5, "current_x": 0.1},
                "T200Thrusters": {"V_1": 0.4, "V_6": -0.8}}


@pytest.mark.parametrize("identifier", ["AUVPlant6", "AUVPlant6C", "AUVPlant6C3",
                                        "T200Thrusters", "T200ThrustersC", "T200ThrustersC3"])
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
    inputs = STATE_INPUTS[identifier.rstrip("C3")]
    set_real([vr[name] for name in inputs], list(inputs.values()))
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
    assert runs[0][0] != runs[0][-1]  # the outputs do change


def _unzipped(fmu) -> str:
    from fmpy import extract

    return extract(str(fmu))
