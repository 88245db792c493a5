"""ARC on other vehicles (issue 16): gains derived from the vehicle, the crab-compensated
course law, and co-simulations of two non-default vehicles with only their values set."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
import pytest

from auv_fmi.running.metrics import tracking_metrics
from auv_fmi.studies.ablation import vehicle_scenario
from auv_fmi.studies.closed_loop import simulate
from auv_fmi.studies.vehicles import (
    DO_JIANG,
    MODEL,
    VEHICLES,
    controller_for,
    parameter_set,
    scaled_disturbance,
    write_parameter_set,
)
from controller_fmu import ARCController, ARCParameters
from controller_fmu.crab import (
    crab_angle,
    sideslip_filter_bandwidth,
    sideslip_weight,
    steady_sway,
    sway_force,
)
from controller_fmu.design import DERIVED, PER_MASS, pending
from controller_fmu.parameters import derive, description
from fmu_common.validate import ParameterError
from tests.fmu_tools import auv_fmi

ROOT = Path(__file__).resolve().parent.parent

#: issue 16's targets for every vehicle, errors over [60, 300] s
TARGET_MAX, TARGET_RMS, TARGET_DEPTH = 0.02, 0.01, 0.002
#: the gains tuned by hand for the default vehicle (docs/controller.md, before issue 16)
TUNED = {"k_us1": 632.0, "k_rs1": 571.0, "k_ws1": 508.0, "k_ub": 1265.0, "k_rb": 286.0,
         "k_wb": 20340.0, "eps_u": 12.6, "eps_r": 1429.0, "eps_w": 1.02,
         "delta_bound_u": 10.0, "delta_bound_r": 0.5, "delta_bound_w": 5.0,
         "m_u_hat0": 150.5, "m_u_min": 107.5, "m_u_max": 322.5, "m_r_hat0": 56.0,
         "sigma_u_min": -20.0, "sigma_u_max": 20.0, "sigma_r_max": 5.0, "sigma_w_max": 10.0,
         "Gamma0_m_u": 50.0, "Gamma0_m_r": 0.5, "Gamma0_sigma_r": 5.0}


# ------------------------------------------------------------------ gains from the vehicle
def test_the_default_vehicle_derives_the_tuned_gains():
    p = derive(ARCParameters())
    for name, value in TUNED.items():
        assert getattr(p, name) == pytest.approx(value, rel=1e-12), name
    assert not pending(p)
    assert (p.W_hat0, p.W_min, p.W_max) == (-5.0, -15.0, 5.0)  # the nominal W, +-2 % tau_w


def test_gains_scale_with_the_loop_mass_and_bounds_with_the_thrust_limits():
    base, heavy = derive(ARCParameters()), derive(ARCParameters(
        m_u=430.0, m_r=160.0, m_w=530.0, tau_u_max=250.0, tau_w_max=1000.0))
    for gain, ratio in (("k_us1", 2.0), ("k_ub", 2.0), ("eps_u", 2.0), ("k_rs1", 2.0),
                        ("k_ws1", 2.0), ("k_wb", 2.0), ("delta_bound_u", 0.5),
                        ("sigma_u_max", 0.5), ("sigma_w_max", 2.0), ("delta_bound_w", 2.0)):
        assert getattr(heavy, gain) == pytest.approx(ratio * getattr(base, gain)), gain
    assert heavy.Gamma0_m_r == pytest.approx(base.Gamma0_m_r * (160 / 430) / (80 / 215))


def test_a_current_widens_only_the_world_frame_force_bounds_by_its_drag():
    """current_max = c adds k c + 3 k_q c^2 of sway (the larger here: 100 x 0.2 + 3 x 200
    x 0.04 = 44 N) to sigma_u and sigma_v; nothing else moves, and c = 0 is today's."""
    base, held = derive(ARCParameters()), derive(ARCParameters(current_max=0.2))
    assert base == derive(ARCParameters(current_max=0.0))
    assert held.sigma_u_max == pytest.approx(base.sigma_u_max + 44.0)
    assert held.sigma_v_min == pytest.approx(base.sigma_v_min - 44.0)
    changed = {k for k, v in asdict(held).items() if v != asdict(base)[k]}
    assert changed == {"current_max", "sigma_u_min", "sigma_u_max", "sigma_v_min",
                       "sigma_v_max"}
    surge_heavy = derive(ARCParameters(current_max=0.2, k_uu=1000.0))  # surge the larger
    assert surge_heavy.sigma_u_max == pytest.approx(base.sigma_u_max + 70 * 0.2 + 120.0)
    explicit = derive(ARCParameters(current_max=0.2, sigma_u_min=-5.0, sigma_u_max=5.0))
    assert (explicit.sigma_u_min, explicit.sigma_u_max) == (-5.0, 5.0)  # a value wins


def test_an_explicit_value_wins_and_the_rest_is_still_derived():
    p = derive(ARCParameters(k_rs1=100.0, m_u_min=200.0, m_u_max=400.0, m_u_hat0=250.0,
                             sigma_v_min=-3.0, sigma_v_max=0.0))
    assert (p.k_rs1, p.m_u_min, p.m_u_max, p.m_u_hat0) == (100.0, 200.0, 400.0, 250.0)
    assert (p.sigma_v_min, p.sigma_v_max) == (-3.0, 0.0)  # one bound at 0 is a value
    assert p.k_us1 == pytest.approx(632.0)
    assert derive(p) is p  # nothing left to derive


@pytest.mark.parametrize(("values", "words"), [
    ({"m_u_min": 200.0, "m_u_max": 400.0}, "m_u_hat0 = 150.5 is outside [m_u_min, m_u_max]"
                                            " = [200.0, 400.0] (parameters left at 0 are "
                                            "derived from the vehicle model"),
    ({"m_r": -1.0}, "parameter m_r = -1.0 must be > 0"),
    ({"k_us1": -5.0}, "parameter k_us1 = -5.0"),
    ({"course_authority": math.nan}, "course_authority"),
    ({"course_authority": 1.5}, "course_authority = 1.5 must be at most 1"),
    ({"crab_max": 2.0}, "crab_max = 2.0 must be below 1.5 rad"),
    ({"crab_filter_share": 1.0}, "crab_filter_share = 1.0 must be below 1"),
])
def test_impossible_vehicle_values_name_the_parameter(values, words):
    with pytest.raises(ParameterError) as error:
        ARCController(ARCParameters(**values))
    assert words in str(error.value)


def test_every_derivable_parameter_says_so_in_its_description():
    for name in DERIVED:
        assert description(name).endswith("0: derived from the vehicle"), name
    assert "derived" not in description("k_rho")
    assert set(PER_MASS) <= set(DERIVED)


# ------------------------------------------------------------------ the course law
def test_steady_sway_solves_the_damping_quadratic():
    for force in (-30.0, -0.1, 0.0, 4.0, 50.0):
        v = steady_sway(force, 100.0, 200.0, 10.0)
        assert (100.0 + 200.0 * abs(v)) * v == pytest.approx(force, abs=1e-12)
    assert steady_sway(5.0, 10.0, 0.0, 10.0) == 0.5  # linear damping only
    assert steady_sway(-5.0, 0.0, 0.0, 0.3) == -0.3  # no damping: the bound
    assert steady_sway(1e6, 1.0, 1.0, 0.2) == 0.2


def test_the_crab_angle_points_into_the_sway_force_and_the_turn():
    # a force to starboard (+y body) makes the vehicle slip to starboard: beta > 0
    assert crab_angle(0.5, 0.0, 215.0, 10.0, 100.0, 200.0, 1.0) > 0.0
    # turning to port (r > 0) the centripetal term -m_u u r pushes the sway negative
    assert crab_angle(0.5, 0.05, 215.0, 0.0, 100.0, 200.0, 1.0) < 0.0
    assert crab_angle(0.0, 0.05, 215.0, 10.0, 100.0, 200.0, 1.0) == 0.0
    assert abs(crab_angle(0.5, 0.0, 215.0, 1e6, 1.0, 0.0, 0.7)) == pytest.approx(0.7)


def test_the_sway_observer_sees_the_force_and_not_the_turn():
    m_u, m_v, u, r, v, d_v = 300.0, 230.0, 0.5, 0.2, 0.05, 110.0
    # steady signals: the filtered values equal the signals, vdot = 0
    assert sway_force(m_u, m_v, v, v, u * r, d_v * v, 0.2) == pytest.approx(
        m_u * u * r + d_v * v)
    # v above its filtered value by 0.01 m/s over tau_f = 0.2 s: m_v vdot = 230 * 0.05
    assert sway_force(m_u, m_v, v + 0.01, v, 0.0, 0.0, 0.2) == pytest.approx(11.5)


@pytest.mark.parametrize("ratio", [0.5, 0.81, 1.0, 1.3, 2.0, 4.0])
def test_the_steered_angle_keeps_its_authority(ratio):
    kappa = 0.15
    w = sideslip_weight(ratio, 1.0, kappa)
    assert 0.0 < w <= 1.0
    assert 1.0 - w * ratio >= kappa - 1e-12  # direct gain of r on psi + w beta
    if ratio <= 1.0 - kappa:
        assert w == 1.0  # the paper's course psi + beta: nothing changes for such vehicles


@pytest.mark.parametrize("ratio", [0.9, 1.0, 1.1, 1.3, 1.5, 2.5])
def test_the_sideslip_low_pass_keeps_the_zeros_stable(ratio):
    """The zeros of r -> psi + w beta + (1 - w)(beta_ff + F (beta - beta_ff)), linearised:
    roots of s^2 (1 - w rho) + s (a + omega_c (1 - rho)) + a omega_c (docs/controller.md)."""
    m_v, k_v = 230.0, 100.0
    m_u, a = ratio * m_v, k_v / m_v
    w = sideslip_weight(m_u, m_v, 0.15)
    omega = sideslip_filter_bandwidth(m_u, m_v, k_v, 0.3, 0.5, w, 0.5)
    if ratio <= 1.0:
        assert omega == 0.5  # no zero to respect: the limit
    else:
        assert omega == pytest.approx(min(0.5, 0.3 * a / (ratio - 1.0)))
    zeros = np.roots([1.0 - w * ratio, a + omega * (1.0 - ratio), a * omega])
    assert (zeros.real < 0.0).all(), zeros
    # at the zero's own frequency the filter would put a zero on the imaginary axis
    if ratio > 1.0:
        z = a / (ratio - 1.0)
        edge = np.roots([1.0 - w * ratio, a + 1.01 * z * (1.0 - ratio), a * 1.01 * z])
        assert (edge.real > 0.0).any()


def test_the_paper_course_law_fails_where_the_crab_compensation_works():
    """m_u 300 / m_v 230 kg, the controller knowing the vehicle: the paper's law loses the
    course (metres); crab-compensated heading steering keeps centimetres. 100 s (errors
    over [60, 100] s): the paper's law has lost a metre by then (1.08 m; 1.54 m over 300
    s), ours holds 0.026 m (0.028 m over 300 s)."""
    paper = tracking_metrics(simulate(replace(
        vehicle_scenario("heavy_surge", crab_compensation=False), stop_time=100.0)))
    ours = tracking_metrics(simulate(replace(vehicle_scenario("heavy_surge"),
                                             stop_time=100.0)))
    assert paper["horizontal_max"] > 1.0
    assert ours["horizontal_max"] < 0.05
    assert ours["horizontal_max"] < paper["horizontal_max"] / 20


def test_the_crab_state_is_saved_and_restored():
    scenario = vehicle_scenario("equal_masses")
    a, b = ARCController(scenario.controller), ARCController(scenario.controller)
    state = (1.0, 2.0, 0.5, 0.3, 0.45, 0.04, 0.02, 0.01)
    ref = (1.2, 2.1, 0.6, 0.4, 0.2, 0.1, -0.02, 0.01, 0.0, 0.0, 0.0, 0.0)
    for k in range(50):
        a.step(k * 0.01, 0.01, state, ref)
    b.restore(json.loads(json.dumps(a.save())))
    assert b.weight == a.weight < 1.0
    for k in range(50, 60):
        assert b.step(k * 0.01, 0.01, state, ref) == a.step(k * 0.01, 0.01, state, ref)


# ------------------------------------------------------------------ vehicles
def test_controller_for_sets_only_the_vehicle_and_its_limits():
    vehicle, limits = VEHICLES["remus100"]
    p = controller_for(vehicle, limits)
    changed = {k for k, v in asdict(p).items() if v != getattr(ARCParameters(), k)}
    assert changed <= set(MODEL) | set(asdict(limits))
    assert "m_v" in changed and "tau_u_max" in changed


def test_the_disturbance_scales_with_the_mean_translational_mass():
    vehicle = replace(DO_JIANG, m_u=107.5, m_v=132.5, m_w=132.5)  # half the default
    d = scaled_disturbance(vehicle)
    assert (d.sigma_u, d.delta_v, d.delta_w, d.delta_omega) == (5.0, 5.0, 2.5, 0.5)


@pytest.mark.parametrize("name", ["bluerov2", "remus100"])
def test_the_parameter_files_are_what_the_vehicles_module_writes(name, tmp_path):
    written = tmp_path / f"{name}.ssv"
    shipped = ROOT / "systems" / f"{name}.ssv"
    comment = shipped.read_text().split("<!-- ", 1)[1].split("\n     Written by")[0]
    write_parameter_set(name, written, comment)
    assert written.read_text() == shipped.read_text()
    assert not any(key.startswith("controller.") and key.split(".")[1] not in (
        *MODEL, "tau_u_max", "tau_r_max", "tau_w_max") for key in parameter_set(name))


@pytest.mark.parametrize("name", ["remus100", "bluerov2"])
def test_a_vehicle_with_only_its_values_set_tracks_in_co_simulation(name, paper_ssd,
                                                                     tmp_path):
    """systems/paper_native.ssd (the C twins of paper.ssd's FMUs, back to back with them
    in tests/test_native_controller.py; Gauss-Seidel, 300 s at 0.01 s) with the vehicle's
    .ssv: plant, scaled disturbance, and on the controller only model and limits. The
    README's BlueROV2 example is the same command (tests/test_cli_details.py checks the
    figures it says it printed)."""
    ssv = paper_ssd.parent / f"{name}.ssv"
    done = auv_fmi("run", str(paper_ssd.with_name("paper_native.ssd")), "--parameters",
                   str(ssv), "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    m = json.loads((tmp_path / "o" / "metrics.json").read_text())
    assert m["horizontal_max"] <= TARGET_MAX, m
    assert m["horizontal_rms"] <= TARGET_RMS, m
    assert m["depth_max"] <= TARGET_DEPTH, m
    info = json.loads((tmp_path / "o" / "run.json").read_text())
    vehicle, _ = VEHICLES[name]
    assert info["parameters"]["controller.m_v"] == vehicle.m_v
    assert info["parameters"]["controller.k_us1"] == 0.0  # left at 0: derived
