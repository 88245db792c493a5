"""navigation_fmu.core: switched off it passes the measurements on exactly; in the
realistic loop its error covariance matches its actual error, it finds the gyro's bias,
the accelerometers keep its velocity error small, and late measurements do not upset it.
The loop runs with LOS + PID (auv_fmi.studies.realistic), which is faster to simulate."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from auv_fmi.studies.realistic import REALISTIC_NAVIGATION, RealisticScenario, simulate
from fmu_common.validate import ParameterError
from lospid_fmu.core import LOSPIDParameters
from navigation_fmu.core import STATE_NAMES, NavigationFilter, NavigationParameters
from sensors_fmu.core import NavigationSensors, SensorParameters

LOOP = RealisticScenario(controller=LOSPIDParameters(), stop_time=300.0)


def errors(results, name: str, start: float = 60.0) -> tuple[np.ndarray, np.ndarray]:
    """The estimate's error and standard deviation from ``start`` on. The estimate
    recorded at row k + 1 is the one made at t_k (the filter steps before the plant),
    so it is compared with the true state recorded at row k."""
    keep = results["time"][:-1] >= start
    error = results[f"navigation.{name}"][1:] - results[f"plant.{name}"][:-1]
    return error[keep], results[f"navigation.sd_{name}"][1:][keep]


@pytest.fixture(scope="module")
def long_run():
    return simulate(LOOP)


def test_switched_off_it_passes_the_measurements_on_bit_for_bit():
    nav = NavigationFilter(NavigationParameters(enabled=False))
    sensors = NavigationSensors(SensorParameters(seed=2))
    state = [1.0, 2.0, 3.0, 0.5, 0.4, 0.03, 0.02, 0.01]
    for k in range(100):
        measured = sensors.step(0.01 * k, state, (0.0, 0.0, 0.0))
        out = nav.step(0.01 * k, measured, (100.0, 5.0, 10.0))
        assert [out[n] for n in STATE_NAMES] == [measured[n] for n in STATE_NAMES]


def test_its_covariance_matches_its_actual_error_on_a_long_run(long_run):
    """Normalised estimation error squared, mean over [60, 300] s: 1 for a consistent
    filter; here between 0.6 and 1.6 for every state."""
    for name in STATE_NAMES:
        error, sd = errors(long_run, name)
        nees = float(np.mean((error / sd) ** 2))
        assert 0.6 < nees < 1.6, (name, nees)
    x_error, _ = errors(long_run, "x")
    assert np.sqrt(np.mean(x_error**2)) < 0.2 * 0.05  # five times better than one fix


def _true_forces(results) -> dict[str, np.ndarray]:
    """The unmodelled forces as the filter defines them (its nominal model, eqs (3)-(4)),
    from the plant's state and accelerations and the delivered thrust: at row j the
    plant's accelerations at t_j, with the thrust the thrusters delivered over the step
    that ended then (their output at row j)."""
    p = NavigationParameters()
    u, v, r, w = (results[f"plant.{n}"] for n in "uvrw")
    udot, vdot, rdot, wdot = (results[f"plant.{n}dot"] for n in "uvrw")
    tau_u, tau_r, tau_w = (results[f"thrusters.tau_{a}"] for a in "urw")
    return {
        "f_u": p.m_u * udot - p.m_v * v * r + (p.k_u + p.k_uu * abs(u)) * u - tau_u,
        "f_v": p.m_v * vdot + p.m_u * u * r + (p.k_v + p.k_vv * abs(v)) * v,
        "f_r": p.m_r * rdot - (p.m_u - p.m_v) * u * v + (p.k_r + p.k_rr * abs(r)) * r - tau_r,
        "f_w": p.m_w * wdot + (p.k_w + p.k_ww * abs(w)) * w - p.W - tau_w,
    }


def test_its_accelerations_and_forces_match_the_plants_within_their_covariance(long_run):
    """The accelerations udot ... wdot and unmodelled forces f_u ... f_w it publishes
    (what ARC takes instead of differentiating the estimate), against the plant's over
    [60, 300] s: the normalised error squared of each within [0.3, 1.6] (the sd outputs
    are a consistent, slightly cautious bound), and the error well below the signal (the
    plant has no yaw disturbance: f_r's error below 1 % of the yaw moment limit)."""
    keep = long_run["time"][:-1] >= 60.0
    truth = _true_forces(long_run)
    floor = {"f_r": 0.01 * NavigationParameters().tau_r_max}
    for name in ("udot", "vdot", "rdot", "wdot", "f_u", "f_v", "f_r", "f_w"):
        true = (long_run[f"plant.{name}"] if name.endswith("dot") else truth[name])[:-1][keep]
        estimate = long_run[f"navigation.{name}"][1:][keep]
        sd = long_run[f"navigation.sd_{name}"][1:][keep]
        error = estimate - true
        nees = float(np.mean((error / sd) ** 2))
        assert 0.3 < nees < 1.6, (name, nees)
        spread = np.std(true)
        assert np.sqrt(np.mean(error**2)) < max(0.35 * spread, floor.get(name, 0.0)), name


def test_switched_off_its_accelerations_are_the_accelerometers():
    """The specific force plus the measured velocities' Coriolis terms (a_x = udot - v r,
    a_y = vdot + u r, a_z = wdot), bit for bit; r is not measured: rdot 0."""
    nav = NavigationFilter(NavigationParameters(enabled=False))
    sensors = NavigationSensors(SensorParameters(seed=4))
    state = [1.0, 2.0, 3.0, 0.5, 0.4, 0.03, 0.02, 0.01]
    for k in range(50):
        m = sensors.step(0.01 * k, state, (0.02, -0.01, 0.005))
        out = nav.step(0.01 * k, m, (100.0, 5.0, 10.0))
        assert out["udot"] == m["a_x"] + m["v"] * m["r"]
        assert out["vdot"] == m["a_y"] - m["u"] * m["r"]
        assert (out["rdot"], out["wdot"]) == (0.0, m["a_z"])


def test_it_finds_the_gyros_turn_on_bias(long_run):
    sensors = NavigationSensors(LOOP.sensors)
    bias = sensors.channels[list(s.name for s in sensors.channels).index("yaw_rate")].biases[0]
    estimate = long_run["navigation.b_r"][long_run["time"] >= 100.0]
    assert abs(bias) > 0.001  # a turn-on bias worth finding
    assert np.max(np.abs(estimate - bias)) < 0.1 * abs(bias)


def test_the_accelerometers_keep_the_velocity_error_small(long_run):
    blind = simulate(replace(LOOP, stop_time=150.0, navigation=NavigationParameters(
        **REALISTIC_NAVIGATION, acceleration_noise=1e3)))  # accelerometers ignored
    with_imu = np.sqrt(np.mean(errors(long_run, "v", 60.0)[0] ** 2))
    without = np.sqrt(np.mean(errors(blind, "v", 60.0)[0] ** 2))
    assert with_imu < 0.5 * without


def test_late_position_fixes_are_fused_at_their_time():
    late = simulate(replace(LOOP, stop_time=150.0, sensors=replace(
        LOOP.sensors, position_latency=0.5)))
    error, sd = errors(late, "x")
    assert np.sqrt(np.mean(error**2)) < 0.02
    assert float(np.mean((error / sd) ** 2)) < 3.0


def test_save_and_restore_continue_exactly():
    nav = NavigationFilter(NavigationParameters(thrust_lag=0.2))
    sensors = NavigationSensors(SensorParameters(seed=3))
    state = [1.0, 2.0, 3.0, 0.5, 0.4, 0.03, 0.02, 0.01]
    measurements = [dict(sensors.step(0.01 * k, state, (0.0, 0.0, 0.0))) for k in range(200)]
    for k in range(100):
        nav.step(0.01 * k, measurements[k], (100.0, 5.0, 10.0))
    saved = nav.save()
    first = [dict(nav.step(0.01 * k, measurements[k], (50.0, -5.0, 0.0)))
             for k in range(100, 200)]
    nav.restore(saved)
    assert first == [dict(nav.step(0.01 * k, measurements[k], (50.0, -5.0, 0.0)))
                     for k in range(100, 200)]


@pytest.mark.parametrize(("change", "message"), [
    ({"position_noise": 0.0}, "parameter position_noise = 0.0 must be > 0"),
    ({"m_u": -1.0}, "parameter m_u = -1.0 must be > 0"),
    ({"thrust_lag": -0.1}, "parameter thrust_lag = -0.1 must be >= 0"),
    ({"enabled": 1}, "parameter enabled = 1 is not a Boolean"),
])
def test_bad_parameters_are_named(change, message):
    with pytest.raises(ParameterError, match=message):
        NavigationParameters(**change)
