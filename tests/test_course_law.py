"""The controller behind a navigation filter (docs/controller.md, "The controller behind a
filter"): the sideslip rate from the filter's accelerations, the zeros of r -> steered
angle damped for any mass ratio of the Monte Carlo, the look-ahead from the estimated
masses, the bounded approach and the force feed-forward."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_fmi.studies.realistic import REALISTIC_ARC
from controller_fmu import ARCController, ARCParameters, bandwidth
from controller_fmu.crab import (
    course_lookahead,
    sideslip_filter_bandwidth,
    sideslip_weight,
)
from controller_fmu.guidance import path_course, sideslip, sideslip_rate
from controller_fmu.parameters import derive
from fmu_common.validate import ParameterError
from reference_fmu.core import Helix


@pytest.mark.parametrize(("u", "v", "udot", "vdot"), [
    (0.5, 0.1, 0.02, -0.03), (0.04, 0.02, 0.3, 0.1), (1.2, -0.6, -0.1, 0.2),
    (0.5, 0.0, 0.0, 0.05)])
def test_the_sideslip_rate_is_the_derivative_of_the_regularised_sideslip(u, v, udot, vdot):
    """(u vdot - v udot) / (u^2 + v^2) of (14), (20) through the regularisation near rest:
    the central difference along u + udot t, v + vdot t."""
    h = 1e-6
    numeric = (sideslip(u + udot * h, v + vdot * h, 0.05)
               - sideslip(u - udot * h, v - vdot * h, 0.05)) / (2 * h)
    assert sideslip_rate(u, v, udot, vdot, 0.05) == pytest.approx(numeric, rel=1e-6, abs=1e-9)
    assert sideslip_rate(-0.1, v, udot, vdot, 0.05) == 0.0  # astern: no sideslip
    if u > 0.5:
        assert sideslip_rate(u, v, udot, vdot, 0.05) == pytest.approx(
            (u * vdot - v * udot) / (u * u + v * v), rel=0.02)


def _zero_damping(mu: float, weight: float, omega: float, a: float) -> float:
    """The least damping of the zeros (1 - w mu) s^2 + (a + omega (1 - mu)) s + a omega;
    1 for real ones."""
    zeros = np.roots([1.0 - weight * mu, a + omega * (1.0 - mu), a * omega])
    assert (zeros.real < 0.0).all(), (mu, zeros)
    return min(1.0, min(-z.real / abs(z) for z in zeros))


@pytest.mark.parametrize("mu", [0.4, 0.6, 0.81, 0.9, 1.0, 1.04, 1.1, 1.2, 1.3, 1.4, 1.5])
def test_the_zeros_from_r_to_the_steered_angle_are_damped_in_the_default_loop(mu):
    """systems/realistic.ssd's loop (10 Hz, 0.2 s thrusters, the filter's accelerations):
    w from the paper's authority, F's bandwidth from the rule, zeros damped 0.8 or more
    (docs/controller.md has the table). And the heading law (noisy velocities without
    accelerations: w = 0, F up to 2 lambda omega_n): at least the 0.5 of
    crab_zero_damping, where before the rule they fell to 0.12 at m_u = m_v."""
    p = derive(ARCParameters(**REALISTIC_ARC))
    m_v = p.m_v
    m_u, a = mu * m_v, p.k_v / m_v
    design = bandwidth.design(p, 0.1)
    assert not design.heading_law
    w = sideslip_weight(m_u, m_v, p.course_authority)
    omega = sideslip_filter_bandwidth(m_u, m_v, p.k_v, p.crab_filter_share,
                                      design.crab_filter_max, w, p.crab_zero_damping)
    assert _zero_damping(mu, w, omega, a) >= 0.8
    heading = bandwidth.design(derive(ARCParameters(**(REALISTIC_ARC | {
        "acceleration_inputs": False, "force_inputs": False}))), 0.1)
    assert heading.heading_law and heading.crab_filter_max > 6.0
    omega = sideslip_filter_bandwidth(m_u, m_v, p.k_v, p.crab_filter_share,
                                      heading.crab_filter_max, 0.0, p.crab_zero_damping)
    assert _zero_damping(mu, 0.0, omega, a) >= 0.5 - 1e-9
    if mu >= 1.0:  # where the rule binds it gives the largest bandwidth that keeps 0.5
        assert _zero_damping(mu, 0.0, 1.01 * omega, a) < 0.5


def test_the_look_ahead_follows_the_estimated_masses():
    assert course_lookahead(1.0, 160.0, 320.0) == 0.5  # m_u / m_v 0.5
    assert course_lookahead(1.0, 212.0, 265.0) == pytest.approx(0.5)  # 0.8
    assert course_lookahead(2.0, 265.0, 265.0) == pytest.approx(2.0)  # 1.0: as set
    assert course_lookahead(1.0, 300.0, 200.0) == 1.5  # 1.5: at most 1.5 times
    assert course_lookahead(1.0, 243.8, 265.0) == pytest.approx(0.8)


def test_the_approach_bounds_the_munk_moment_and_leaves_the_paper_alone():
    controller = ARCController(ARCParameters(m_u=300.0, m_v=200.0, m_u_hat0=300.0,
                                             m_v_hat0=200.0))
    p = controller.p
    moment = p.munk_share * p.tau_r_max
    # approaching (sigma = 1) with 1 m/s of sway: |m_u - m_v| u |v| = munk_share tau_r_max
    limit = controller.approach_speed_limit(1.0, 1.0)
    assert 100.0 * limit * 1.0 == pytest.approx(moment)
    assert limit < p.alpha_u_max
    # little sway, or on the path (sigma = 0): alpha_u_max exactly, as before the bound
    assert controller.approach_speed_limit(0.01, 1.0) == p.alpha_u_max
    assert controller.approach_speed_limit(1.0, 0.0) == p.alpha_u_max
    assert controller.approach_speed_limit(1.0, 0.5) == pytest.approx(
        0.5 * limit + 0.5 * p.alpha_u_max)
    off = ARCController(ARCParameters(munk_share=0.0))
    assert off.approach_speed_limit(5.0, 1.0) == off.p.alpha_u_max


def _on_the_helix(t: float, sway: float = 0.02) -> list[float]:
    """The state of a vehicle on the helix at t, heading along it, at its speed."""
    ref = Helix().evaluate(t)
    _, turn = path_course(ref[3], ref[4], ref[6], ref[7], 0.05)
    return [ref[0], ref[1], ref[2], math.atan2(ref[4], ref[3]), math.hypot(ref[3], ref[4]),
            sway, turn, ref[5]]


def _tracking(params: ARCParameters, estimates, steps: int = 30, last=None):
    """The controller at 10 Hz on a vehicle flying the helix; its outputs at the last
    sample (``last``: that sample's state instead)."""
    helix, controller = Helix(), ARCController(params)
    out = None
    for k in range(steps):
        state = _on_the_helix(0.1 * k) if last is None or k < steps - 1 else last
        out = dict(controller.step(0.1 * k, 0.1, state, helix.evaluate(0.1 * k), estimates))
    return out


def test_the_forces_beyond_the_adapted_ones_are_fed_forward_in_surge_and_heave():
    p = ARCParameters(**(REALISTIC_ARC | {"adaptation": False}))
    quiet = _tracking(p, [0.0] * 8)
    pushed = _tracking(p, [0.0, 0.0, 0.0, 0.0, 12.0, 0.0, 0.0, -7.0])
    assert abs(quiet["tau_u"]) < 400.0 and abs(quiet["tau_w"]) < 400.0  # within limits
    assert pushed["tau_u"] == pytest.approx(quiet["tau_u"] - 12.0)
    assert pushed["tau_w"] == pytest.approx(quiet["tau_w"] + 7.0)
    ignored = _tracking(ARCParameters(**(REALISTIC_ARC | {"adaptation": False,
                                                        "force_inputs": False})),
                        [0.0, 0.0, 0.0, 0.0, 12.0, 0.0, 0.0, -7.0])
    assert ignored["tau_u"] != pushed["tau_u"]


def test_the_sideslip_rate_comes_from_the_accelerations_not_from_the_estimate_jumps():
    """Behind a filter the sway estimate jumps at each correction; with the acceleration
    inputs a jump of 2 mm/s moves the yaw moment by a few N m, its difference quotient
    (the controller without them) by far more."""
    def yaw_change(params) -> float:
        steady = _tracking(params, [0.0] * 8, steps=31)["tau_r"]
        jumped = _tracking(params, [0.0] * 8, steps=31, last=_on_the_helix(3.0, 0.022))
        assert abs(steady) < 150.0
        return abs(jumped["tau_r"] - steady)

    with_accelerations = yaw_change(ARCParameters(**REALISTIC_ARC))
    quotient = yaw_change(ARCParameters(**(REALISTIC_ARC | {"acceleration_inputs": False,
                                                          "force_inputs": False,
                                                          "velocity_noise": 0.0})))
    assert 0.0 < with_accelerations < 0.25 * quotient


def test_a_sideslip_rate_share_above_one_is_refused():
    with pytest.raises(ParameterError, match=r"parameter sideslip_rate_share = 1\.5 must be "
                                             r"at most 1 \(1: the paper's law\)"):
        ARCParameters(sideslip_rate_share=1.5)
