"""The AUVPlant FMU: accuracy against scipy, validation, errors, separate instances."""

from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from plant_fmu.core import STATE_NAMES, Disturbance, VehicleParameters
from tests.paper_model import paper_rhs

STEP, STOP = 0.01, 60.0
#: against solve_ivp: 0.05 s steps (50 of the plant's RK4 substeps of h_max = 1 ms), the
#: input held over each: 1200 solve_ivp calls, each a few milliseconds of scipy
IVP_STEP = 0.05


def inputs_at(t: float) -> tuple[float, float, float]:
    """The non-trivial test input, sampled at the start of each communication step."""
    return (200.0 + 80.0 * math.sin(t), 40.0 * math.sin(0.3 * t), -20.0)


def test_plant_fmu_matches_solve_ivp(open_fmu, record_property):
    plant = open_fmu("AUVPlant", "plant")
    assert plant.initialize() == 0
    vehicle, disturbance = asdict(VehicleParameters()), asdict(Disturbance())
    state = np.zeros(8)
    worst = 0.0
    steps = round(STOP / IVP_STEP)
    for k in range(steps):
        t = k * IVP_STEP
        tau = inputs_at(t)
        plant.set(tau_u=tau[0], tau_r=tau[1], tau_w=tau[2])
        assert plant.step(IVP_STEP) == 0
        exact = solve_ivp(paper_rhs, (t, t + IVP_STEP), state, method="DOP853", rtol=1e-10,
                          atol=1e-12, args=(tau, vehicle, disturbance))
        state = exact.y[:, -1]
        fmu = np.array(plant.get(*STATE_NAMES))
        worst = max(worst, float(np.abs(fmu[:3] - state[:3]).max()))
    record_property("max_position_difference_m", worst)
    print(f"\nmax |position FMU - solve_ivp| over {STOP:g} s: {worst:.3e} m")
    assert np.hypot(state[0], state[1]) > 10.0  # the vehicle really moved
    assert worst < 1e-6


def test_outputs_after_initialisation_are_the_initial_state(open_fmu):
    plant = open_fmu("AUVPlant", x0=1.5, y0=-2.0, z0=3.0, psi0=0.4, u0=0.7, w0=0.1)
    assert plant.initialize() == 0
    assert plant.get(*STATE_NAMES) == [1.5, -2.0, 3.0, 0.4, 0.7, 0.0, 0.0, 0.1]
    udot, wdot = plant.get("udot", "wdot")
    assert udot != 0.0 and wdot != 0.0  # damping and disturbance act at t = 0


@pytest.mark.parametrize(("name", "value", "words"), [
    ("m_u", -1.0, "parameter m_u = -1.0 must be > 0"),
    ("m_w", 0.0, "parameter m_w = 0.0 must be > 0"),
    ("k_rr", -3.0, "parameter k_rr = -3.0 must be >= 0"),
    ("sigma_v", math.inf, "parameter sigma_v = inf is not finite"),
    ("h_max", 0.0, "parameter h_max = 0.0 must be > 0"),
    ("x0", math.nan, "parameter x0 = nan is not finite"),
])
def test_invalid_parameter_fails_initialisation_with_error(open_fmu, name, value, words):
    plant = open_fmu("AUVPlant", "bad_plant", **{name: value})
    assert plant.initialize() == 3  # fmi2Error, not fmi2Fatal: the instance stays usable
    assert any(words in text and "bad_plant" in text for text in plant.log.errors())
    assert plant.step(STEP) == 3  # a step after a failed initialisation is refused


@pytest.mark.parametrize("name", ["tau_u", "tau_r", "tau_w", "ext_v"])
@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_non_finite_input_fails_the_step_naming_input_and_time(open_fmu, name, value):
    plant = open_fmu("AUVPlant", "plant")
    assert plant.initialize() == 0
    for _ in range(3):
        assert plant.step(STEP) == 0
    plant.set(**{name: value})
    assert plant.step(STEP) == 3
    assert any(f"input {name} = {value} at t = 0.03 s is not finite" in text
               for text in plant.log.errors())
    assert all(math.isfinite(v) for v in plant.get(*STATE_NAMES))


def test_two_instances_keep_separate_state(open_fmu):
    light = open_fmu("AUVPlant", "light", m_u=100.0, sigma_u=0.0)
    heavy = open_fmu("AUVPlant", "heavy", m_u=400.0, sigma_u=0.0, x0=50.0)
    assert light.initialize() == 0 and heavy.initialize() == 0
    for _ in range(100):
        light.set(tau_u=300.0)
        heavy.set(tau_u=-100.0)
        assert light.step(STEP) == 0 and heavy.step(STEP) == 0
    u_light, x_light = light.get("u", "x")
    u_heavy, x_heavy = heavy.get("u", "x")
    assert u_light > 0.5 and x_light < 5.0
    assert u_heavy < 0.0 and x_heavy < 50.0 and x_heavy > 45.0
    assert light.get("m_u") == [100.0] and heavy.get("m_u") == [400.0]
