"""The FMI-free plant core: equations against the paper's matrix form, integration,
steady states, parameter checks."""

from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fmu_common.validate import ParameterError
from plant_fmu.core import AUVPlantModel, Disturbance, VehicleParameters
from tests.paper_model import paper_rhs

finite_floats = st.floats(-3.0, 3.0, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(state=st.lists(finite_floats, min_size=8, max_size=8),
       tau=st.lists(st.floats(-500, 500), min_size=3, max_size=3),
       ext=st.lists(st.floats(-50, 50), min_size=4, max_size=4),
       t=st.floats(0, 1000))
def test_derivatives_match_paper_matrix_form(state, tau, ext, t):
    model = AUVPlantModel()
    ours = model.derivatives(t, tuple(state), *tau, tuple(ext))
    paper = paper_rhs(t, state, tau, asdict(model.vehicle), asdict(model.disturbance), ext)
    np.testing.assert_allclose(ours, paper, rtol=1e-12, atol=1e-12)


def test_at_rest_without_forces_nothing_moves():
    model = AUVPlantModel(vehicle=VehicleParameters(W=0.0), disturbance=Disturbance(
        **{name: 0.0 for name in asdict(Disturbance())}))
    assert model.step(0.0, 1.0, 0.0, 0.0, 0.0) == (0.0,) * 8


def test_constant_thrust_reaches_the_damping_balance():
    """With no disturbance, surge speed settles where k_u u + k_uu u^2 = tau_u, and heave
    speed where k_w w + k_ww w^2 = tau_w + W."""
    calm = Disturbance(**{name: 0.0 for name in asdict(Disturbance())})
    model = AUVPlantModel(disturbance=calm, h_max=0.01)
    for k in range(6000):
        model.step(k * 0.01, 0.01, 200.0, 0.0, 20.0)
    p = model.vehicle
    u_ss = (-p.k_u + math.sqrt(p.k_u**2 + 4 * p.k_uu * 200.0)) / (2 * p.k_uu)
    w_ss = (-p.k_w + math.sqrt(p.k_w**2 + 4 * p.k_ww * (20.0 + p.W))) / (2 * p.k_ww)
    _, y, _, psi, u, v, r, w = model.state
    assert u == pytest.approx(u_ss, rel=1e-9)
    assert w == pytest.approx(w_ss, rel=1e-9)
    assert (y, psi, v, r) == (0.0, 0.0, 0.0, 0.0)


def test_rk4_is_fourth_order():
    """Halving h_max divides the error of one 1 s step by about 16."""
    def end_state(h_max):
        model = AUVPlantModel(state=(0, 0, 0, 0.3, 1.0, 0.2, 0.1, 0.1), h_max=h_max)
        return np.array(model.step(0.0, 1.0, 300.0, 50.0, -40.0))

    exact = end_state(1e-4)
    e1 = np.abs(end_state(0.1) - exact).max()
    e2 = np.abs(end_state(0.05) - exact).max()
    assert 12 < e1 / e2 < 20


def test_substeps_follow_h_max():
    """One 0.01 s step with h_max 0.001 equals ten 0.001 s steps."""
    one, ten = AUVPlantModel(h_max=0.001), AUVPlantModel(h_max=0.001)
    one.step(0.0, 0.01, 100.0, 5.0, 1.0)
    for k in range(10):
        ten.step(k * 0.001, 0.001, 100.0, 5.0, 1.0)
    np.testing.assert_allclose(one.state, ten.state, rtol=0, atol=1e-15)


@pytest.mark.parametrize(("spec", "name", "value", "words"), [
    (VehicleParameters, "m_u", 0.0, "must be > 0"),
    (VehicleParameters, "m_r", -1.0, "must be > 0"),
    (VehicleParameters, "k_vv", -0.5, "must be >= 0"),
    (VehicleParameters, "W", math.nan, "is not finite"),
    (Disturbance, "sigma_u", math.inf, "is not finite"),
    (Disturbance, "delta_omega", math.nan, "is not finite"),
])
def test_invalid_parameters_are_named(spec, name, value, words):
    with pytest.raises(ParameterError, match=rf"parameter {name} = \S+ {words}"):
        spec(**{name: value})


def test_invalid_step_limit_and_state_are_named():
    with pytest.raises(ParameterError, match=r"h_max = 0\.0 must be > 0"):
        AUVPlantModel(h_max=0.0)
    with pytest.raises(ParameterError, match="psi0 = nan"):
        AUVPlantModel(state=(0, 0, 0, math.nan, 0, 0, 0, 0))
