"""controller_fmu.bandwidth and controller_fmu.conditioning: the paper's loop keeps every
setting of the paper's design; a slower, lagged, noisy loop gets the documented ones."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controller_fmu import ARCParameters
from controller_fmu.bandwidth import (
    crossover,
    design,
    natural_frequency,
    phase_bandwidth,
    scaled,
)
from controller_fmu.conditioning import Conditioning, steady_gain
from controller_fmu.parameters import derive


def test_the_papers_loop_is_the_papers_design():
    p = derive(ARCParameters())
    d = design(p, 0.01)
    assert d.lam == (1.0, 1.0, 1.0)
    assert d.filter_omega == 60.0 and d.course_authority == 0.15
    assert not d.heading_law and d.crab_filter_max == 0.5
    assert scaled(p, d) is p
    assert Conditioning(p, 0.01).active is False


def test_ten_hertz_and_a_lagged_thruster():
    p = derive(ARCParameters(thrust_lag=0.2))
    d = design(p, 0.1)
    assert d.omega_max == pytest.approx(1.4255, abs=1e-4)
    assert d.lam == pytest.approx((0.680, 0.746, 0.176), abs=1e-3)
    assert d.filter_omega == pytest.approx(0.6 * math.pi / 0.1)
    assert d.course_authority == pytest.approx(2.0 * (100.0 / 265.0) / d.omega_max)
    q = scaled(p, d)
    assert q.k_us1 == pytest.approx(d.lam[0] * p.k_us1)
    assert q.k_wb == pytest.approx(d.lam[2] ** 2 * p.k_wb)
    assert q.k_gamma == pytest.approx(d.lam[1] * p.k_gamma)


def test_phase_bandwidth_solves_its_equation():
    for period, delay, lag in ((0.1, 0.0, 0.2), (0.01, 0.05, 1.0), (0.02, 0.0, 0.0)):
        omega = phase_bandwidth(period, delay, lag, 0.349)
        phase = omega * (0.5 * period + delay) + math.atan(omega * lag)
        assert phase == pytest.approx(0.349, abs=1e-9)


def test_crossover_is_where_the_open_loop_gain_is_one():
    for k_pos, k_s1, k_b, m in ((1.5, 632.0, 1265.0, 215.0), (2.0, 571.0, 286.0, 80.0),
                                (5.0, 508.0, 20340.0, 265.0)):
        wn = natural_frequency(k_pos, k_s1, k_b, m)
        two_zeta_wn = k_pos + k_s1 / m
        wc = crossover(k_pos, k_s1, k_b, m)
        gain = wn * wn / abs(1j * wc * (1j * wc + two_zeta_wn))
        assert gain == pytest.approx(1.0, rel=1e-12)


def test_noisy_velocities_switch_to_the_heading_law():
    d = design(derive(ARCParameters(thrust_lag=0.2, velocity_noise=0.002)), 0.1)
    assert d.heading_law
    assert d.crab_filter_max == pytest.approx(2.0 * d.lam[1] * d.omega_n[1])


def test_steady_gain_is_the_kalman_gain_of_the_random_walk():
    for q, r in ((0.001, 0.05), (0.01, 0.01), (1.0, 0.1)):
        P = 1.0
        for _ in range(10000):  # the Riccati iteration
            predicted = P + q * q
            K = predicted / (predicted + r * r)
            P = (1.0 - K) * predicted
        assert steady_gain(q, r) == pytest.approx(K, rel=1e-9)
    assert steady_gain(0.1, 0.0) == 1.0


def test_conditioning_passes_exact_inputs_and_smooths_noisy_ones():
    exact = Conditioning(derive(ARCParameters()), 0.1)
    state = (1.0, 2.0, 3.0, 0.4, 0.5, 0.06, 0.07, 0.08)
    assert exact.update(state, 0.1) == state
    noisy = Conditioning(derive(ARCParameters(position_noise=0.05, velocity_noise=0.01)), 0.1)
    rng = np.random.default_rng(1)
    errors = []
    for k in range(2000):  # a vehicle at 0.5 m/s along x, measured with noise
        t = 0.1 * k
        true = (0.5 * t, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0)
        measured = list(true)
        measured[0] += 0.05 * rng.standard_normal()
        measured[4] += 0.01 * rng.standard_normal()
        out = noisy.update(measured, 0.1 if k else 0.0)
        if k > 200:
            errors.append(out[0] - true[0])
    assert np.std(errors) < 0.2 * 0.05  # five times less than the measurement's noise
    assert abs(np.mean(errors)) < 0.01  # and no lag behind the moving vehicle
