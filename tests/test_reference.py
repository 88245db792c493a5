"""The helical reference: closed-form derivatives, and the FMU's output timing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fmu_common.validate import ParameterError
from reference_fmu.core import OUTPUT_NAMES, Helix

HELICES = [Helix(), Helix(radius=5.0, omega=0.1, x_center=-3.0, y_center=2.0, z_start=-1.0,
                          z_rate=-0.05)]


@pytest.mark.parametrize("helix", HELICES)
@pytest.mark.parametrize("t", [0.0, 7.3, 123.4])
def test_derivatives_match_central_differences(helix, t):
    h = 1e-3
    before, here, after = (np.array(helix.evaluate(t + dt)) for dt in (-h, 0.0, h))
    for order in range(3):  # position -> first, first -> second, second -> third
        numeric = (after[3 * order:3 * order + 3] - before[3 * order:3 * order + 3]) / (2 * h)
        exact = here[3 * order + 3:3 * order + 6]
        np.testing.assert_allclose(numeric, exact, rtol=0, atol=1e-6 * max(1.0, helix.radius))


def test_paper_reference_at_start():
    x_d, y_d, z_d, dx_d, dy_d, dz_d = Helix().evaluate(0.0)[:6]
    assert (x_d, y_d, z_d) == (5.0, 15.0, 2.0)
    assert (dx_d, dy_d, dz_d) == pytest.approx((0.5, 0.0, 0.1))


def test_invalid_parameter_is_named():
    with pytest.raises(ParameterError, match="parameter radius = nan is not finite"):
        Helix(radius=math.nan)


def test_fmu_outputs_the_value_at_the_end_of_each_step(open_fmu):
    reference = open_fmu("HelixReference", "ref", radius=8.0, omega=0.1, z_rate=0.2)
    helix = Helix(radius=8.0, omega=0.1, z_rate=0.2)
    assert reference.initialize() == 0
    assert reference.get(*OUTPUT_NAMES) == list(helix.evaluate(0.0))
    for k in range(1, 51):
        assert reference.step(0.1) == 0
        np.testing.assert_allclose(reference.get(*OUTPUT_NAMES), helix.evaluate(k * 0.1),
                                   rtol=0, atol=1e-12)


def test_fmu_rejects_a_non_finite_parameter(open_fmu):
    reference = open_fmu("HelixReference", "ref", omega=math.inf)
    assert reference.initialize() == 3
    assert any("parameter omega = inf is not finite" in t for t in reference.log.errors())
