"""Objectives, regularised singular points, angle handling, filters."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from controller_fmu import ARCController, ARCParameters
from controller_fmu.filters import CommandFilter, RegressionFilter
from controller_fmu.guidance import (
    blend_angles,
    safe_inverse,
    sideslip,
    soft_switch,
    wrap,
)
from reference_fmu.core import Helix

angles = st.floats(-1e4, 1e4, allow_nan=False)


@given(angles)
def test_wrap_is_in_range_and_keeps_the_direction(angle):
    wrapped = wrap(angle)
    assert -math.pi < wrapped <= math.pi
    assert math.cos(wrapped) == pytest.approx(math.cos(angle), abs=1e-9)
    assert math.sin(wrapped) == pytest.approx(math.sin(angle), abs=1e-9)


def test_wrap_edges():
    assert wrap(math.pi) == pytest.approx(math.pi)
    assert wrap(-math.pi) == pytest.approx(math.pi)
    assert wrap(3 * math.pi / 2) == pytest.approx(-math.pi / 2)


@given(angles, angles, st.floats(0, 1))
def test_blend_of_angles_lies_between_them_on_the_short_arc(a, b, weight):
    blended = blend_angles(weight, a, b)
    gap = abs(wrap(a - b))
    if gap < math.pi - 1e-6:
        assert abs(wrap(blended - b)) <= gap + 1e-9
        assert abs(wrap(blended - a)) <= gap + 1e-9


def test_blend_does_not_jump_across_pi():
    near_pi = [blend_angles(0.5, math.pi - 0.1, -math.pi + 0.1 + e) for e in (0.0, 1e-3)]
    assert abs(wrap(near_pi[0] - near_pi[1])) < 1e-3
    assert abs(abs(near_pi[0]) - math.pi) < 1e-6


def test_sideslip_regularised_at_rest_and_backwards():
    assert sideslip(0.0, 0.0, 0.05) == 0.0
    assert sideslip(0.0, 0.3, 0.05) == 0.0  # pure sway: no forward motion, course = heading
    assert sideslip(-0.5, 0.01, 0.05) == 0.0  # backwards: never beta ~ pi
    assert sideslip(1.0, 0.5, 0.05) == pytest.approx(math.atan2(0.5, 1.0), abs=2e-3)
    small = [sideslip(u, 0.001, 0.05) for u in (1e-6, 1e-4, 1e-2)]
    assert all(abs(b) < 0.1 for b in small)  # continuous as u -> 0+


def test_soft_switch_limits_and_scale():
    assert soft_switch(0.0, 2.0) == 0.0
    assert soft_switch(2.0, 2.0) == pytest.approx(math.tanh(1.0))
    assert soft_switch(20.0, 2.0) == pytest.approx(1.0)
    values = [soft_switch(d, 2.0) for d in np.linspace(0, 10, 50)]
    assert all(b >= a for a, b in itertools.pairwise(values))


def test_safe_inverse():
    assert safe_inverse(0.0, 0.5) == 0.0
    assert safe_inverse(10.0, 0.5) == pytest.approx(0.1, rel=3e-3)


@pytest.mark.parametrize(("name", "state", "ref"), [
    ("at rest on the reference", (5, 15, 2, 0, 0, 0, 0, 0), Helix().evaluate(0.0)),
    ("reference abeam, x_eb = 0", (5, 10, 2, 0, 0.5, 0, 0, 0), Helix().evaluate(0.0)),
    ("at rest, reference far", (0, 0, 0, 0, 0, 0, 0, 0), Helix().evaluate(0.0)),
    ("reference not moving", (1, 2, 3, 0.3, 0.0, 0.0, 0.0, 0.0), (1, 2, 3) + (0.0,) * 9),
    ("reversing onto the reference", (5, 15, 2, 3.1, -0.4, 0, 0, 0), Helix().evaluate(0.0)),
    ("heading far from wrapped", (0, 0, 0, 40 * math.pi, 0.3, 0, 0, 0), Helix().evaluate(0.0)),
])
def test_singular_points_give_finite_bounded_outputs(name, state, ref):
    p = ARCParameters()
    controller = ARCController(p)
    for k in range(3):
        out = controller.step(k * 0.01, 0.01, state, ref)
        assert all(math.isfinite(v) for v in out.values()), name
    assert abs(out["tau_u"]) <= p.tau_u_max and abs(out["tau_r"]) <= p.tau_r_max
    assert -math.pi < out["gamma_e"] <= math.pi


def test_command_filter_tracks_a_ramp_and_its_slope():
    f = CommandFilter(60.0, 1.0)
    for k in range(200):
        value, rate = f.update(0.3 * k * 0.01, 0.01)
    # a critically damped second-order filter lags a ramp by 2 zeta / omega
    assert rate == pytest.approx(0.3, rel=1e-6)
    assert value == pytest.approx(0.3 * (199 * 0.01 - 2.0 / 60.0), rel=1e-6)


def test_regression_filter_gives_the_filtered_derivative():
    """H_f s x = (x - x_f) / tau_f for a sampled sine, against H_f applied to xdot."""
    tau_f, h = 0.2, 0.01
    x = RegressionFilter(tau_f, 1, 1)
    t = np.arange(0, 10, h)
    signal, slope = np.sin(t), np.cos(t)
    x.initialize(signal[:1], np.array([slope[0]]))
    xdot_f = RegressionFilter(tau_f, 1, 1)
    xdot_f.initialize(slope[:1], np.zeros(1))
    for k in range(1, t.size):
        x.update(signal[k - 1:k], signal[k:k + 1], np.zeros(1), h)
        xdot_f.update(slope[k - 1:k], slope[k:k + 1], np.zeros(1), h)
    assert (signal[-1] - x.linear[0]) / tau_f == pytest.approx(xdot_f.linear[0], abs=1e-4)
