"""The BlueROV2 Heavy's T200 thrusters and their allocation (t200_fmu.core,
allocation_fmu.core): the thrust curve is eq. (18) of von Benzon et al. 2022 and its
inverse; the motor dynamics are K(s) (against scipy.signal); the geometry gives the
vectored layout's arms; the allocation reproduces a demanded wrench within the thrusters'
limits and keeps its direction beyond them; the attitude hold's gains follow from the
inertias; and the limits the controller is told follow from geometry and curve."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from allocation_fmu.core import Allocation, AllocationParameters
from plant6_fmu.core import BLUEROV2_HEAVY
from t200_fmu.core import (
    F_MAX,
    MOTOR_DENOMINATOR,
    MOTOR_NUMERATOR,
    V_PEAK,
    Motors,
    command_for,
    configuration,
    geometry,
    thrust,
)


def test_the_thrust_curve_is_eq_18_and_peaks_near_30_newtons():
    """The fit's own figures (VEHICLES.md): about 30 N at its peak near |V| = 0.97, odd,
    rising up to the peak and slightly falling beyond it."""
    for V in (0.1, 0.37, 0.8, 1.0):
        expected = -140.3 * V**9 + 389.9 * V**7 - 404.1 * V**5 + 176.0 * V**3 + 8.9 * V
        assert thrust(V) == pytest.approx(expected, rel=1e-14)
        assert thrust(-V) == -thrust(V)
    assert V_PEAK == pytest.approx(0.9717, abs=1e-4) and F_MAX == pytest.approx(30.62, abs=0.01)
    grid = np.linspace(-V_PEAK, V_PEAK, 2001)
    assert np.all(np.diff([thrust(V) for V in grid]) > 0.0)
    assert thrust(1.0) < F_MAX and thrust(2.0) == thrust(1.0)  # clipped to [-1, 1]


def test_the_command_for_a_thrust_is_the_curve_inverted():
    for force in (-30.0, -12.5, -0.01, 0.0, 0.3, 7.0, 29.9):
        assert thrust(command_for(force)) == pytest.approx(force, abs=1e-12)
    assert command_for(45.0) == V_PEAK and command_for(-45.0) == -V_PEAK


def test_the_motor_dynamics_are_k_of_s_with_unity_gain():
    """Against scipy.signal's simulation of K(s) for a step of the command (the mean
    thrust over each 0.01 s step, which is what the plant holds)."""
    motors = Motors(h_max=0.0005)
    means = np.array([motors.step(0.01, [0.6] * 8)[0] for _ in range(100)])
    t = np.linspace(0.0, 1.0, 20001)
    _, y, _ = signal.lsim((MOTOR_NUMERATOR, MOTOR_DENOMINATOR), np.full_like(t, thrust(0.6)),
                          t)
    reference = np.array([y[200 * k:200 * (k + 1) + 1].mean() for k in range(100)])
    assert np.abs(means - reference).max() < 2e-3 * thrust(0.6)
    assert motors.thrusts[0] == pytest.approx(thrust(0.6), rel=1e-3)  # unity gain
    assert np.allclose(motors.thrusts, motors.thrusts[0])


def test_the_geometry_is_the_vectored_layout():
    positions, directions = geometry()
    assert np.allclose(np.linalg.norm(directions, axis=1), 1.0)
    assert np.allclose(np.abs(positions[:4, :2]), [0.156, 0.111], atol=2e-3)
    assert np.allclose(np.abs(positions[4:, :2]), [0.12, 0.218], atol=2e-3)
    B = configuration()
    assert np.linalg.matrix_rank(B) == 6  # every degree of freedom is actuated
    arm = 0.156 * math.sqrt(0.5) + 0.111 * math.sqrt(0.5)  # the yaw arm of T1 ... T4
    assert np.allclose(np.abs(B[5, :4]), arm, atol=1e-3)
    assert np.allclose(B[2, 4:], -1.0)  # the vertical thrusters push up


def test_the_allocation_gives_the_wrench_within_the_limits_and_its_direction_beyond():
    allocation = Allocation()
    B = configuration()
    within = allocation.wrench(40.0, 6.0, 30.0, 0.05, -0.03, 0.1, -0.2)
    f = allocation.thrusts(within)
    assert np.abs(f).max() < F_MAX
    assert np.allclose(B @ f, within, atol=1e-12)
    beyond = allocation.wrench(300.0, 40.0, 200.0, 0.0, 0.0, 0.0, 0.0)
    f = allocation.thrusts(beyond)
    assert np.abs(f).max() == pytest.approx(F_MAX, rel=1e-12)
    delivered = B @ f
    cosine = delivered @ beyond / np.linalg.norm(delivered) / np.linalg.norm(beyond)
    assert cosine == pytest.approx(1.0, abs=1e-12)
    commands = allocation.commands(within)
    assert np.allclose([thrust(V) for V in commands], allocation.thrusts(within), atol=1e-9)


def test_the_attitude_hold_and_the_limits_follow_from_the_vehicle():
    k_phi, d_phi, k_theta, d_theta = AllocationParameters.of(BLUEROV2_HEAVY, omega=8.0,
                                                                   zeta=1.0).gains()
    assert k_phi == pytest.approx((0.26 + 0.189) * 64.0)
    assert d_phi == pytest.approx(2.0 * 8.0 * (0.26 + 0.189))
    assert k_theta == pytest.approx((0.23 + 0.135) * 64.0)
    assert d_theta == pytest.approx(2.0 * 8.0 * (0.23 + 0.135))
    hold = Allocation().wrench(0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0)
    assert hold[3] == pytest.approx(-0.1 * k_phi)  # a restoring roll moment
    limits = Allocation().axis_limits()
    assert limits["tau_u_max"] == pytest.approx(4 * math.sqrt(0.5) * F_MAX, rel=1e-3)
    assert limits["tau_w_max"] == pytest.approx(4 * F_MAX, rel=1e-3)
    assert limits["tau_r_max"] == pytest.approx(4 * (0.156 + 0.111) * math.sqrt(0.5) * F_MAX,
                                                rel=5e-3)
