"""The C twins of the realistic loop's FMUs (NavigationSensorsC, ThrustersC, OceanCurrentC,
NavigationFilterC) back to back with the pythonfmu FMUs: the same interface, the same
outputs on the same inputs (bit for bit where no matrix product is involved, the filter
to round-off), the same closed loop within 1e-9 m, the same errors and messages
(auv_fmi.studies.back_to_back.lockstep, docs/native.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import auv_fmi
from auv_fmi.studies.back_to_back import lockstep
from auv_fmi.studies.systems import connections
from tests.fmu_tools import interface, model_errors

PAIRS = [("NavigationSensors", "NavigationSensorsC"), ("Thrusters", "ThrustersC"),
         ("OceanCurrent", "OceanCurrentC"), ("NavigationFilter", "NavigationFilterC")]
COMPONENT = {"NavigationSensors": "sensors", "Thrusters": "thrusters",
             "OceanCurrent": "current", "NavigationFilter": "navigation"}
STEP, HORIZON = 0.01, 30.0
#: every branch of the sensors: latencies (late measurements in the filter), a
#: position fix at every step, dropouts, bias walks, a turn-on bias
HARD_SENSORS = {"position_latency": 0.3, "position_rate": 0.0, "velocity_latency": 0.12,
                "fix_dropout_start": 5.0, "fix_dropout_duration": 2.0,
                "fix_dropout_period": 9.0, "depth_bias": 0.1, "depth_bias_walk": 0.01,
                "heading_latency": 0.05, "acceleration_bias_walk": 0.002, "seed": 77}


@pytest.mark.parametrize(("python", "native"), PAIRS)
def test_the_c_twin_has_the_variables_of_the_python_fmu(fmu_dir, python, native):
    assert interface(fmu_dir / f"{native}.fmu") == interface(fmu_dir / f"{python}.fmu")


@pytest.fixture(scope="module")
def recorded(paper_ssd):
    """30 s of systems/realistic_native.ssd, every output, with the default sensors and
    with HARD_SENSORS: where each FMU's inputs come from."""
    system = paper_ssd.parent / "realistic_native.ssd"
    runs = {}
    for name, values in (("default", {}), ("hard", HARD_SENSORS)):
        runs[name] = auv_fmi.simulate(system, stop_time=HORIZON, start_values={
            f"sensors.{k}": v for k, v in values.items()})
    return runs


def _inputs(run, component: str) -> dict[str, np.ndarray]:
    """The input series of ``component``: its sources' columns in the recorded run."""
    return {i: run[f"{s}.{o}"] for s, o, e, i in connections() if e == component}


CASES = [
    ("NavigationSensors", "default", {}),
    ("NavigationSensors", "hard", HARD_SENSORS),
    ("Thrusters", "default", {}),
    ("Thrusters", "default", {"dead_zone_u": 20.0, "dead_zone_r": 5.0, "lag_w": 0.0,
                              "rate_w_max": 0.0, "tau_r_max": 0.0, "h_max": 0.003}),
    ("Thrusters", "default", {"lag_u": 0.0, "rate_r_max": 30.0, "tau_w_max": 40.0}),
    ("OceanCurrent", "default", {}),
    ("OceanCurrent", "default", {"seed": -12, "speed_mean": 0.3, "speed_sigma": 0.2,
                                 "speed_mu": 0.5, "speed_min": 0.1, "speed_max": 0.35,
                                 "direction_sigma": 1.0, "direction_mu": 0.2,
                                 "vertical": 0.05}),
    ("NavigationFilter", "default", {}),
    ("NavigationFilter", "hard", {"thrust_lag": 0.2}),
    ("NavigationFilter", "default", {"enabled": False}),
]


@pytest.mark.parametrize(("python", "run", "parameters"), CASES,
                         ids=[f"{p}-{r}-{i}" for i, (p, r, _) in enumerate(CASES)])
def test_on_the_same_inputs_every_output_is_the_python_one(fmu_dir, recorded, python, run,
                                                           parameters):
    """Sensors, thrusters and current bit for bit (the same operations on doubles, the
    same random numbers); the filter to round-off (numpy's BLAS sums its matrix products
    in another order than the C loops)."""
    worst = lockstep(fmu_dir / f"{python}.fmu", fmu_dir / f"{python}C.fmu",
                     _inputs(recorded[run], COMPONENT[python]), STEP, parameters,
                     points=int(HORIZON / STEP) + 1)
    assert worst, "no output compared"
    if python == "NavigationFilter":
        assert max(worst.values()) < 1e-9, worst
    else:
        assert max(worst.values()) == 0.0, worst


def test_the_hard_case_reaches_every_branch(recorded):
    """The inputs of the cases above do exercise latency, dropouts and the filter's late
    measurements: the reported position lags the truth's sample times (by the latency
    and the step over which the report is held)."""
    hard = recorded["hard"]
    age = hard["time"] - hard["sensors.position_time"]
    assert age.max() > 2.0  # a dropout holds the last fix
    assert np.isclose(np.median(age[hard["time"] > 1.0]), 0.3 + STEP)  # the latency
    assert (np.diff(hard["sensors.velocity_time"]) > 0).any()


def test_the_native_loop_is_the_pythonfmu_loop_within_a_nanometre(paper_ssd):
    """systems/realistic_native.ssd against systems/realistic.ssd over 40 s (the approach
    at the thrust limits and the start of tracking): positions within 1e-9 m, thrusts
    within 1e-6 N, every other recorded output to round-off."""
    folder = paper_ssd.parent
    python = auv_fmi.simulate(folder / "realistic.ssd", stop_time=40.0)
    native = auv_fmi.simulate(folder / "realistic_native.ssd", stop_time=40.0)
    assert python.dtype.names == native.dtype.names
    for name in ("plant.x", "plant.y", "plant.z"):
        assert np.max(np.abs(python[name] - native[name])) < 1e-9, name
    for name in ("thrusters.tau_u", "thrusters.tau_r", "thrusters.tau_w"):
        assert np.max(np.abs(python[name] - native[name])) < 1e-6, name
    assert np.abs(python["plant.x"]).max() > 1.0  # the vehicle did move
    for name in python.dtype.names:
        scale = max(1.0, float(np.abs(python[name]).max()))
        assert np.max(np.abs(python[name] - native[name])) < 1e-7 * scale, name


BAD_PARAMETERS = [
    ("NavigationSensors", {"position_noise": -0.1}),
    ("NavigationSensors", {"heading_rate": math.nan}),
    ("NavigationSensors", {"fix_dropout_duration": 5.0, "fix_dropout_period": 3.0}),
    ("NavigationSensors", {"depth_latency": math.inf, "velocity_noise": -1.0}),
    ("Thrusters", {"h_max": 0.0}),
    ("Thrusters", {"lag_r": -0.2}),
    ("OceanCurrent", {"speed_min": 0.3, "speed_max": 0.2}),
    ("OceanCurrent", {"direction_sigma": 0.1, "direction_mu": 0.0}),
    ("OceanCurrent", {"vertical": math.nan}),
    ("OceanCurrent", {"speed_mu": -1.0, "speed_min": 0.5}),
    ("NavigationFilter", {"m_v": -265.0}),
    ("NavigationFilter", {"W": math.inf}),
    ("NavigationFilter", {"heading_noise": 0.0}),
    ("NavigationFilter", {"force_share": -0.02, "k_u": -1.0}),
]


@pytest.mark.parametrize(("python", "values"), BAD_PARAMETERS,
                         ids=[f"{p}-{','.join(v)}" for p, v in BAD_PARAMETERS])
def test_a_bad_parameter_gives_the_same_status_and_message(open_fmu, python, values):
    py = open_fmu(python, "x", **values)
    native = open_fmu(f"{python}C", "x", **values)
    assert py.initialize() == native.initialize() == 3  # fmi2Error
    assert model_errors(native) == model_errors(py)
    assert "initialisation failed: parameter" in model_errors(native)[0]


@pytest.mark.parametrize(("python", "name"), [("NavigationSensors", "r_true"),
                                              ("Thrusters", "tau_r_cmd"),
                                              ("NavigationFilter", "velocity_time"),
                                              ("NavigationFilter", "tau_w")])
def test_a_bad_input_gives_the_same_status_and_messages(open_fmu, python, name):
    py, native = open_fmu(python, "x"), open_fmu(f"{python}C", "x")
    for instance in (py, native):
        assert instance.initialize() == 0
        assert instance.step(STEP) == 0
        instance.set(**{name: math.nan})
    assert py.step(STEP) == native.step(STEP) == 3
    assert model_errors(native) == model_errors(py)
    assert f"input {name} = nan at t = 0.01 s is not finite" in model_errors(native)[0]


def test_the_seed_is_an_integer_of_the_c_twins(open_fmu):
    native = open_fmu("OceanCurrentC", "x", seed=5)
    assert native.slave.getInteger([native.vr("seed")]) == [5]
    with pytest.raises(FMICallException):  # a Real access to it is refused, not a crash
        native.slave.getReal([native.vr("seed")])
    assert "no Real variable has value reference" in native.log.errors()[-1]


def test_a_sensor_queue_beyond_the_c_limit_is_an_error_naming_the_channel(open_fmu):
    """The C sensors hold at most 256 samples not yet reported: a latency of 3 s at every
    0.01 s step needs 300, refused with a message (the Python core's queue grows)."""
    native = open_fmu("NavigationSensorsC", "x", depth_rate=0.0, depth_latency=3.0)
    assert native.initialize() == 0
    statuses = [native.step(STEP) for _ in range(258)]
    assert statuses[256] == 0 and statuses[257] == 3  # the first step reports at once
    assert "the depth channel holds 256 samples not yet reported" in native.log.errors()[0]


STATE_INPUTS = {"NavigationSensorsC": {"u_true": 0.5, "r_true": 0.05},
                "ThrustersC": {"tau_u_cmd": 300.0, "tau_r_cmd": -150.0},
                "OceanCurrentC": {}, "NavigationFilterC": {"tau_u": 100.0}}


@pytest.mark.parametrize("native", [n for _, n in PAIRS])
def test_the_fmu_state_of_a_c_twin_replays_its_run(open_fmu, native):
    """fmi2GetFMUstate after 5 s, 5 s more, fmi2SetFMUstate, the same 5 s again: the same
    outputs bit for bit (the random streams, queues and history are in the state)."""
    instance = open_fmu(native, "x", **STATE_INPUTS[native])
    outputs = [v.name for v in instance.description.modelVariables
               if v.causality == "output"]
    assert instance.initialize() == 0
    for _ in range(500):
        instance.step(STEP)
    state = instance.slave.getFMUstate()
    start = instance.time
    first = []
    for _ in range(500):
        instance.step(STEP)
        first.append(instance.get(*outputs))
    instance.slave.setFMUstate(state)
    instance.time = start
    second = []
    for _ in range(500):
        instance.step(STEP)
        second.append(instance.get(*outputs))
    instance.slave.freeFMUstate(state)
    assert first == second
    assert len({tuple(row) for row in first}) > 1  # the outputs do change


def test_an_isolated_native_run_equals_the_in_process_one(paper_ssd, tmp_path):
    """300 s of the native realistic loop in a child (the rows cross the shared ring as
    float64 blocks, wrapping around it) and in process: the same table and results.csv,
    byte for byte."""
    from master import Runner
    from master.isolation import RING_ROWS

    with Runner(paper_ssd.parent / "realistic_native.ssd") as runner:
        inside = runner.run({}, tmp_path / "a.csv")
        apart = runner.run({}, tmp_path / "b.csv", isolate=True)
    assert len(inside.table) > RING_ROWS  # the ring wrapped
    assert inside.table.tobytes() == apart.table.tobytes()
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
