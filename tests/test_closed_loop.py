"""The paper's targets over its whole 300 s (Section IV), and on other helices and
disturbances.

The runs are the C twins' (systems/paper_native.ssd: 300 s in about 0.3 s against 20 s
for the Python cores), each scenario set through the system file
(auv_fmi.studies.closed_loop.scenario_parameters); without a C compiler, the Python cores'
in-process loop. What ties the two: the twins are the Python cores within 1e-9 m in
closed loop (tests/test_native_controller.py, six cases), the cores' in-process loop is
the pythonfmu co-simulation's at every step (tests/test_paper_system.py), and here the
in-process loop equals the native system on one of the other scenarios."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from auv_fmi.packaging.build import have_c_toolchain
from auv_fmi.running.metrics import tracking_metrics
from auv_fmi.studies.closed_loop import Scenario, scenario_parameters, simulate, with_parameters
from controller_fmu import THETA_NAMES, ARCParameters
from controller_fmu.parameters import derive
from plant_fmu.core import Disturbance
from reference_fmu.core import Helix

TARGET_MAX, TARGET_RMS, TARGET_DEPTH = 0.01, 0.005, 0.001
OTHER_SCENARIOS = {
    "R5m-0.7mps-14N": Scenario(
        helix=Helix(radius=5.0, omega=0.14, x_center=-3.0, y_center=4.0, z_rate=-0.05),
        disturbance=Disturbance(sigma_u=6.0, sigma_v=-13.0, sigma_w=3.0)),
    "R20m-0.35mps-15N": Scenario(
        helix=Helix(radius=20.0, omega=0.0175, x_center=10.0, y_center=-8.0, z_rate=0.2),
        disturbance=Disturbance(sigma_u=-12.0, sigma_v=9.0, sigma_w=-8.0)),
}


@pytest.fixture(scope="module")
def run(paper_ssd):
    """``run(scenario)``: its results, on the C twins if they were built."""
    native = paper_ssd.with_name("paper_native.ssd")

    def run(scenario: Scenario):
        if not have_c_toolchain():
            return simulate(scenario)
        from master import simulate as cosimulate

        return cosimulate(native, stop_time=scenario.stop_time, step=scenario.step,
                          parameters=scenario_parameters(scenario))
    return run


@pytest.fixture(scope="module")
def paper_run(run):
    results = run(Scenario())
    return results, tracking_metrics(results)


def test_scenario_parameters_give_the_scenario_back():
    for scenario in [*OTHER_SCENARIOS.values(), Scenario(
            controller=ARCParameters(adaptation=False), initial_state=(1.0,) + (0.0,) * 7,
            h_max=0.002)]:
        assert with_parameters(Scenario(), scenario_parameters(scenario)) == scenario
    assert scenario_parameters(Scenario()) == {}


@pytest.mark.skipif(not have_c_toolchain(), reason="no C compiler: the C twins are not built")
def test_a_scenario_on_the_native_system_is_the_in_process_one(run):
    """A scenario's values reach the FMUs: 30 s of the first other scenario (approach,
    switch, tracking) in the Python cores' in-process loop and on the C twins: positions
    within 1e-9 m, thrusts within 1e-6 N (N m), the bounds of the twins' closed loops."""
    scenario = replace(OTHER_SCENARIOS["R5m-0.7mps-14N"], stop_time=30.0)
    ours, native = simulate(scenario), run(scenario)
    for name, bound in (("plant.x", 1e-9), ("plant.y", 1e-9), ("plant.z", 1e-9),
                        ("controller.tau_u", 1e-6), ("controller.tau_r", 1e-6),
                        ("controller.tau_w", 1e-6)):
        np.testing.assert_allclose(native[name], ours[name], rtol=0, atol=bound,
                                   err_msg=name)
    assert np.abs(ours["plant.x"] - simulate(replace(Scenario(), stop_time=30.0))[
        "plant.x"]).max() > 1.0  # not the paper's scenario


def test_paper_scenario_tracking_targets(paper_run, record_property):
    _, m = paper_run
    for key in ("horizontal_max", "horizontal_rms", "depth_max", "settle_time"):
        record_property(key, m[key])
    assert m["horizontal_max"] <= TARGET_MAX
    assert m["horizontal_rms"] <= TARGET_RMS
    assert m["depth_max"] <= TARGET_DEPTH
    assert m["settle_time"] < 60.0


def test_the_realistic_loops_rules_leave_the_paper_scenario_as_it_was(paper_run):
    """The controller's loop rules (controller_fmu.bandwidth) give the paper design back
    for exact measurements at 100 Hz and instant thrust: the figures of before, within
    10 % (they are the same to the digits printed: 0.0078, 0.0040, 0.00020 m)."""
    _, m = paper_run
    assert m["horizontal_max"] == pytest.approx(0.0078, rel=0.1)
    assert m["horizontal_rms"] == pytest.approx(0.0040, rel=0.1)
    assert m["depth_max"] == pytest.approx(0.00020, rel=0.1)
    assert round(m["horizontal_max"], 4) == 0.0078 and round(m["depth_max"], 5) == 0.0002


def test_paper_scenario_estimates(paper_run):
    results, m = paper_run
    disturbance, W = Disturbance(), -5.0
    for name, truth in (("sigma_u", disturbance.sigma_u), ("sigma_v", disturbance.sigma_v)):
        assert abs(m[f"mean_{name}_hat"] - truth) <= 0.05 * abs(truth) + 0.1
    assert abs(m["mean_W_plus_sigma_w_hat"] - (W + disturbance.sigma_w)) <= 0.1
    p = derive(ARCParameters())
    for name in THETA_NAMES:
        estimate = results[f"controller.{name}_hat"]
        assert estimate.min() >= getattr(p, f"{name}_min")
        assert estimate.max() <= getattr(p, f"{name}_max")


def test_actuator_limits_hold(paper_run):
    results, _ = paper_run
    p = ARCParameters()
    for axis in ("u", "r", "w"):
        assert np.abs(results[f"controller.tau_{axis}"]).max() <= getattr(p, f"tau_{axis}_max")


def test_adaptation_reduces_the_error_by_at_least_a_third(paper_run, run):
    _, adaptive = paper_run
    frozen = tracking_metrics(run(Scenario(controller=ARCParameters(adaptation=False))))
    assert frozen["horizontal_max"] >= 1.3 * adaptive["horizontal_max"]
    assert frozen["mean_sigma_u_hat"] == 0.0  # theta_hat really frozen at its start


@pytest.mark.parametrize("name", list(OTHER_SCENARIOS))
def test_other_helices_and_disturbances_stay_within_twice_the_targets(run, name):
    scenario = OTHER_SCENARIOS[name]
    m = tracking_metrics(run(scenario))
    assert m["horizontal_max"] <= 2 * TARGET_MAX
    assert m["horizontal_rms"] <= 2 * TARGET_RMS
    assert m["depth_max"] <= 2 * TARGET_DEPTH
    truth = scenario.disturbance
    assert abs(m["mean_W_plus_sigma_w_hat"] - (-5.0 + truth.sigma_w)) <= 0.2
