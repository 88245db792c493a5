"""The ARCController FMU: validation, parameter and input errors, the sampling
convention, and a hand-driven FMU loop equal to the in-process loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_fmi.studies.closed_loop import Scenario, simulate
from controller_fmu import OUTPUTS, REFERENCE_INPUTS, STATE_INPUTS
from plant_fmu.core import STATE_NAMES
from reference_fmu.core import OUTPUT_NAMES


def test_ports_are_the_documented_ones(open_fmu):
    controller = open_fmu("ARCController")
    causality = {name: v.causality for name, v in controller.variables.items()}
    assert all(causality[name] == "input" for name in STATE_INPUTS + REFERENCE_INPUTS)
    assert all(causality[name] == "output" for name in OUTPUTS)
    assert all(controller.variables[name].initial == "exact" for name in OUTPUTS)
    assert controller.variables["cross_track"].type == "Boolean"


@pytest.mark.parametrize(("values", "words"), [
    ({"m_u_min": 400.0}, "parameter m_u_min = 400.0 is above m_u_max = 322.5"),
    ({"k_rs1": -1.0}, "parameter k_rs1 = -1.0 must be"),
    ({"tau_f": -0.2}, "parameter tau_f = -0.2 must be > 0"),
    ({"kappa": math.nan}, "parameter kappa = nan is not finite"),
    ({"W_hat0": 30.0}, "parameter W_hat0 = 30.0 is outside [W_min, W_max]"),
])
def test_invalid_parameter_fails_initialisation_with_error(open_fmu, values, words):
    controller = open_fmu("ARCController", "bad_controller", **values)
    assert controller.initialize() == 3
    assert any(words in text and "bad_controller" in text for text in controller.log.errors())


def test_non_finite_input_fails_the_step_naming_input_and_time(open_fmu):
    controller = open_fmu("ARCController", "ctl")
    assert controller.initialize() == 0
    assert controller.step(0.01) == 0
    controller.set(dy_d=math.nan)
    assert controller.step(0.01) == 3
    assert any("input dy_d = nan at t = 0.01 s is not finite" in t
               for t in controller.log.errors())


def test_outputs_before_the_first_step_and_held_after_it(open_fmu):
    controller = open_fmu("ARCController", "ctl")
    assert controller.initialize() == 0
    tau = controller.get("tau_u", "tau_r", "tau_w")
    assert tau == [0.0, 0.0, 0.0]  # no sample taken yet
    assert controller.get("m_u_hat") == [pytest.approx(0.7 * 215.0)]
    controller.set(x_d=5.0, y_d=15.0, z_d=2.0, dx_d=0.5, dz_d=0.1)
    assert controller.step(0.01) == 0
    first = controller.get("tau_u", "tau_r", "tau_w")
    assert first[0] > 0.0 and first[2] > 0.0  # ahead and below: forward and down


def test_fmu_loop_equals_the_in_process_loop(open_fmu):
    """Gauss-Seidel by hand, controller first: the controller sees the plant and the
    reference at the same instant, as in the in-process loop."""
    step, stop = 0.01, 30.0
    plant, reference = open_fmu("AUVPlant", "plant"), open_fmu("HelixReference", "reference")
    controller = open_fmu("ARCController", "controller")
    for instance in (plant, reference, controller):
        assert instance.initialize() == 0
    expected = simulate(Scenario(stop_time=stop, step=step))
    worst = 0.0
    for k in range(round(stop / step)):
        controller.set(**dict(zip(STATE_NAMES, plant.get(*STATE_NAMES))))
        controller.set(**dict(zip(OUTPUT_NAMES, reference.get(*OUTPUT_NAMES))))
        assert controller.step(step) == 0
        plant.set(**dict(zip(("tau_u", "tau_r", "tau_w"),
                             controller.get("tau_u", "tau_r", "tau_w"))))
        assert plant.step(step) == 0 and reference.step(step) == 0
        position = np.array(plant.get("x", "y", "z"))
        wanted = np.array([expected[f"plant.{n}"][k + 1] for n in ("x", "y", "z")])
        worst = max(worst, float(np.abs(position - wanted).max()))
    assert worst <= 1e-9
