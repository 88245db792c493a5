"""Sweep sampling: the three range forms, seeded reproducible draws, clear errors."""

from __future__ import annotations

import re

import numpy as np
import pytest

from auv_fmi.studies.sweep.sampling import parameter_sets, parse_variation

NOMINALS = {"plant.m_u": 215.0, "plant.delta_u": 10.0, "plant.W": -5.0, "plant.delta_r": 0.0,
            "controller.adaptation": True}


@pytest.mark.parametrize(("text", "bounds"), [
    ("plant.m_u=-30%:+30%", (150.5, 279.5)),
    ("plant.m_u=-10%:0%", (193.5, 215.0)),
    ("plant.delta_u=x0.5:x2", (5.0, 20.0)),
    ("plant.W=-30%:+30%", (-6.5, -3.5)),  # of a negative value: still low <= high
    ("plant.delta_r=0:4", (0.0, 4.0)),
    ("plant.m_u = 1e2:2.5e2", (100.0, 250.0)),
])
def test_range_forms(text, bounds):
    variation = parse_variation(text)
    assert variation.bounds(NOMINALS[variation.name]) == pytest.approx(bounds)


def test_uniform_within_the_ranges_and_reproducible():
    variations = [parse_variation("plant.m_u=-30%:+30%"), parse_variation("plant.delta_u=x0.5:x2")]
    sets = parameter_sets(variations, NOMINALS, 2000, seed=7)
    m_u = np.array([s["plant.m_u"] for s in sets])
    delta_u = np.array([s["plant.delta_u"] for s in sets])
    assert 150.5 <= m_u.min() < 152 and 278 < m_u.max() <= 279.5
    assert 5.0 <= delta_u.min() < 5.1 and 19.9 < delta_u.max() <= 20.0
    assert abs(m_u.mean() - 215.0) < 3.0 and abs(np.median(delta_u) - 12.5) < 0.3
    assert sets == parameter_sets(variations, NOMINALS, 2000, seed=7)
    assert sets != parameter_sets(variations, NOMINALS, 2000, seed=8)
    assert parameter_sets(variations, NOMINALS, 5, seed=7) == sets[:5]  # prefix-stable


@pytest.mark.parametrize(("text", "words"), [
    ("m_u=-30%:+30%", "expected component.variable=RANGE"),
    ("plant.m_u=-30%:30", "RANGE must be -30%:+30%, x0.5:x2 or low:high"),
    ("plant.m_u=2:1", "low <= high"),
    ("plant.m_u=x0:x2", "factors must be > 0"),
    ("plant.m_u=nan:1", "RANGE must be"),
])
def test_bad_ranges(text, words):
    with pytest.raises(ValueError, match=re.escape(words)):
        parse_variation(text)


@pytest.mark.parametrize(("text", "words"), [
    ("plant.nope=0:1", "the system has no parameter plant.nope"),
    ("plant.delta_r=x0.5:x2", "plant.delta_r is 0 in the system"),
    ("controller.adaptation=0:1", "controller.adaptation is not a number"),
])
def test_parameters_that_cannot_be_varied(text, words):
    with pytest.raises(ValueError, match=words):
        parameter_sets([parse_variation(text)], NOMINALS, 3, seed=1)


def test_a_parameter_twice_and_no_samples():
    twice = [parse_variation("plant.m_u=0:1"), parse_variation("plant.m_u=1:2")]
    with pytest.raises(ValueError, match="given twice"):
        parameter_sets(twice, NOMINALS, 3, seed=1)
    with pytest.raises(ValueError, match="--samples 0: must be >= 1"):
        parameter_sets(twice[:1], NOMINALS, 0, seed=1)


def test_integer_parameters_take_whole_numbers_of_their_range():
    """A noise seed varied over 1:6 takes each of 1 ... 6, about equally often, as an int
    (an FMI Integer refuses 3.7)."""
    sets = parameter_sets([parse_variation("sensors.seed=1:6")], {"sensors.seed": 1}, 6000, 3)
    values = [s["sensors.seed"] for s in sets]
    assert all(isinstance(v, int) for v in values)
    counts = {v: values.count(v) for v in range(1, 7)}
    assert set(values) == set(range(1, 7)) and min(counts.values()) > 900
    with pytest.raises(ValueError, match="Integer and the range holds no whole number"):
        parameter_sets([parse_variation("sensors.seed=1.2:1.8")], {"sensors.seed": 1}, 2, 3)
