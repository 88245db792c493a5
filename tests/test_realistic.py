"""systems/realistic.ssd through the co-simulation: the system files are what
auv_fmi.studies.systems writes; the co-simulation equals the in-process loop of the cores bit for
bit; with every realistic component switched off it is the paper's system bit for bit;
it keeps the figures docs/realism.md reports (over 300 s on the C twins of its FMUs,
which tests/test_native_realistic.py holds to the pythonfmu ones); ARCController runs
back to back with ARCControllerC in it; every FMU of it saves and restores its state
exactly."""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np
import pytest
from numpy.lib.recfunctions import structured_to_unstructured

from auv_fmi.running.metrics import tracking_metrics
from auv_fmi.studies import systems
from auv_fmi.studies.realistic import RealisticScenario, simulate
from lospid_fmu.core import LOSPIDParameters
from master import simulate as cosimulate
from master.recorder import Recorder
from master.simulation import Simulation, default_record, load_slaves, make_settings
from master.ssp import read_system
from master.validation import check_system

#: everything the realistic loop adds, switched off, and the controller as in paper.ssd
SWITCHED_OFF = {
    **{f"sensors.{c}_{k}": 0.0 for c in ("position", "depth", "heading", "yaw_rate",
                                         "velocity", "acceleration")
       for k in ("noise", "bias", "bias_walk", "rate", "latency")},
    "navigation.enabled": False,
    **{f"thrusters.{k}_{a}": 0.0 for a in "urw" for k in ("lag", "dead_zone")},
    **{f"thrusters.{k}_{a}_max": 0.0 for a in "urw" for k in ("tau", "rate")},
    "current.speed_mean": 0.0, "current.speed_sigma": 0.0, "current.direction_sigma": 0.0,
    **{f"controller.{k}": 0.0 for k in ("thrust_lag", "position_noise", "depth_noise",
                                        "heading_noise", "yaw_rate_noise",
                                        "velocity_noise", "sigma_u_min", "sigma_u_max",
                                        "sigma_v_min", "sigma_v_max")},
    "controller.acceleration_inputs": False, "controller.force_inputs": False,
}
POSITIONS = ("plant.x", "plant.y", "plant.z")
#: no filter: its outputs are the measurements (the accelerations: the accelerometers'),
#: ARC told the sensors' own figures and not to take the filter's (absent) forces
NO_FILTER = {"navigation.enabled": False}
NO_FILTER_ARC = {"controller.position_noise": 0.05, "controller.depth_noise": 0.02,
                 "controller.heading_noise": math.radians(1.0),
                 "controller.yaw_rate_noise": math.radians(0.007) * 10.0,
                 "controller.velocity_noise": 0.01, "controller.force_inputs": False}


def test_the_system_files_are_what_auv_fmi_systems_writes():
    for path, text in systems.files().items():
        assert path.read_text(encoding="utf-8") == text, \
            f"{path}: python -m auv_fmi.studies.systems"


@pytest.mark.parametrize("name", ["realistic.ssd", "realistic_lospid.ssd"])
def test_the_cosimulation_equals_the_in_process_loop(paper_ssd, name):
    results = cosimulate(paper_ssd.with_name(name), stop_time=20.0)
    scenario = RealisticScenario(stop_time=20.0)
    if "lospid" in name:
        scenario.controller = LOSPIDParameters()
    loop = simulate(scenario)
    for column in loop:
        assert np.array_equal(results[column], loop[column]), column


def test_switched_off_the_realistic_loop_is_the_papers_bit_for_bit(paper_ssd):
    paper = cosimulate(paper_ssd, stop_time=30.0)
    realistic = cosimulate(paper_ssd.with_name("realistic.ssd"), stop_time=30.0,
                           parameters=SWITCHED_OFF, component_steps={"controller": 0.01})
    for column in (*POSITIONS, "plant.psi", "plant.u", "controller.tau_u",
                   "controller.tau_r", "controller.tau_w", "controller.sigma_u_hat"):
        assert np.array_equal(paper[column], realistic[column]), column


def _with_c_twins(ssd: Path, name: str, keep: str | None = None) -> Path:
    """A copy of ``ssd`` beside it named ``name``, every FMU but ``keep`` replaced by its
    C twin (auv_fmi.studies.systems.NATIVE)."""
    text = ssd.read_text()
    for python, native in systems.NATIVE.items():
        if python != keep:
            text = text.replace(f"../fmus/{python}.fmu", f"../fmus/{native}.fmu")
    path = ssd.with_name(name)
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def full_runs(paper_ssd):
    """The two realistic systems, 300 s, as `auv-fmi run` runs them, on the C twins of
    their FMUs (systems/realistic_native.ssd, systems/realistic_lospid_native.ssd): the
    figures of the pythonfmu systems, which the twins reproduce within 1e-9 m
    (tests/test_native_realistic.py, tests/test_native_lospid.py), in a fraction of the
    time. And both without the filter (measurements straight in; ARC told the sensors'
    figures and without the filter's forces)."""
    arc, lospid = (paper_ssd.with_name(f"realistic{s}_native.ssd") for s in ("", "_lospid"))
    return {"realistic": cosimulate(arc), "realistic_lospid": cosimulate(lospid),
            "no_filter": cosimulate(arc, parameters=NO_FILTER | NO_FILTER_ARC),
            "no_filter_lospid": cosimulate(lospid, parameters=NO_FILTER)}


def test_realistic_keeps_the_figures_docs_realism_reports(full_runs):
    """docs/realism.md: ARC over [60, 300] s with the default sensor suite, the filter,
    0.2 s thrusters and the current. Targets met: depth within 0.03 m, the surge and heave
    thrust rates within 100 N/s, RMS at most half LOS + PID's. Not met (docs/realism.md
    says why: the estimate's own error, and what the filter's noisy sway force and
    acceleration leave the yaw loop at 10 Hz behind 0.2 s thrusters): max 0.05 m, RMS
    0.02 m and the yaw thrust rate within 40 N m/s. The bounds on those are the measured
    0.0602 m, 0.0213 m and 43.7 N m/s, rounded up, so that a regression shows."""
    arc = tracking_metrics(full_runs["realistic"])
    los = tracking_metrics(full_runs["realistic_lospid"])
    assert arc["depth_max"] <= 0.03
    assert arc["thrust_rate_u"] <= 100.0 and arc["thrust_rate_w"] <= 100.0
    assert arc["thrust_rate_r"] < 45.0
    assert arc["horizontal_rms"] <= 0.5 * los["horizontal_rms"]
    assert arc["horizontal_max"] < 0.062 and arc["horizontal_rms"] < 0.0215
    assert arc["horizontal_max"] < 0.6 * los["horizontal_max"]


def test_without_the_filter_arc_stays_ahead_of_los_pid(full_runs):
    """Measurements straight into the controllers: ARC's max below LOS + PID's (0.076 m
    against 0.175 m measured), its yaw moment far smoother (278 N m/s against 811); the
    40 N m/s bound is missed (docs/realism.md: the DVL's 0.01 m/s steps at 5 Hz through
    the sideslip fed back)."""
    arc = tracking_metrics(full_runs["no_filter"])
    los = tracking_metrics(full_runs["no_filter_lospid"])
    assert arc["horizontal_max"] < 0.6 * los["horizontal_max"]
    assert arc["thrust_rate_r"] < 0.5 * los["thrust_rate_r"]
    assert arc["horizontal_max"] < 0.08 and arc["thrust_rate_r"] < 300.0


def test_arccontroller_back_to_back_in_the_realistic_loop(paper_ssd, full_runs):
    """The native realistic loop over 300 s with the pythonfmu ARCController in place of
    ARCControllerC: the controller's twins agree in the loop designed for 10 Hz and 0.2 s
    thrusters (conditioning, heading law, estimates) within 1e-9 m and 1e-6 N m."""
    python = _with_c_twins(paper_ssd.with_name("realistic.ssd"), "realistic_arc.ssd",
                           keep="ARCController")
    results = cosimulate(python)
    native = full_runs["realistic"]
    difference = max(np.abs(results[c] - native[c]).max() for c in POSITIONS)
    print(f"\nrealistic loop, ARCController against ARCControllerC: max position difference "
          f"{difference:.2e} m")
    assert difference < 1e-9
    assert np.abs(results["controller.tau_r"] - native["controller.tau_r"]).max() < 1e-6
    assert np.abs(results["plant.x"]).max() > 5.0  # the vehicle did fly the helix


@pytest.mark.parametrize("name", ["realistic.ssd", "realistic_lospid.ssd"])
def test_restored_state_replays_bit_for_bit(paper_ssd, name):
    """As tests/test_fmu_state.py, for every FMU of the realistic loop (multi-rate)."""
    with tempfile.TemporaryDirectory() as folder:
        system = read_system(paper_ssd.with_name(name), Path(folder))
        checked = check_system(system)
        settings = make_settings(system, None, 20.0, None, "gauss-seidel", None)
        endpoints = default_record(checked)
        simulation = Simulation(checked, settings, system.order, endpoints,
                                load_slaves(checked, Path(folder)))
        try:
            _replay(simulation, len(endpoints))
        finally:
            simulation.close()


def _replay(simulation: Simulation, columns: int) -> None:
    simulation.initialize(Recorder([str(i) for i in range(columns)], 1))
    simulation.advance(None, 0, 1000)
    saved = simulation.save_states()
    serialized = {n: simulation.slaves[n].fmu.serializeFMUstate(s)
                  for n, s in saved.items()}

    def to_20() -> np.ndarray:
        recorder = Recorder([str(i) for i in range(columns)], 1001)
        simulation.advance(recorder, 1000, 2000)
        return structured_to_unstructured(recorder.results().table)

    first = to_20()
    simulation.restore_states(saved, 10.0)
    assert np.array_equal(first, to_20())
    simulation.restore_states({n: simulation.slaves[n].fmu.deSerializeFMUstate(d)
                               for n, d in serialized.items()}, 10.0)
    assert np.array_equal(first, to_20())
    assert np.ptp(first[:, 1:], axis=0).max() > 0.0
