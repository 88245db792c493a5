"""Units in the FMUs' modelDescription.xml (post-processing of pythonfmu's output)."""

from __future__ import annotations

import pytest
from fmpy import read_model_description

from auv_fmi.packaging.units import base_units, unit_name

FMUS = ("AUVPlant", "HelixReference", "ARCController")


@pytest.mark.parametrize(("text", "name", "base"), [
    ("N", "N", {"kg": 1, "m": 1, "s": -2}),
    ("N m", "N.m", {"kg": 1, "m": 2, "s": -2}),
    ("N m s2/rad2", "N.m.s2/rad2", {"kg": 1, "m": 2, "rad": -2}),
    ("kg m2", "kg.m2", {"kg": 1, "m": 2}),
    ("W", "W", {"kg": 1, "m": 2, "s": -3}),
    ("1/s", "1/s", {"s": -1}),
    ("1", "1", {}),
])
def test_unit_names_and_base_units(text, name, base):
    assert unit_name(text) == name
    assert base_units(text) == base


def test_unknown_unit_is_refused():
    with pytest.raises(ValueError, match="unknown unit 'furlong'"):
        base_units("furlong/s")


@pytest.mark.parametrize("identifier", FMUS)
def test_every_real_variable_has_a_defined_unit(fmu_dir, identifier):
    description = read_model_description(str(fmu_dir / f"{identifier}.fmu"))
    defined = {unit.name for unit in description.unitDefinitions}
    reals = [v for v in description.modelVariables if v.type == "Real"]
    assert reals and all(v.unit in defined for v in reals), [
        v.name for v in reals if v.unit not in defined]


def test_units_of_the_main_ports(fmu_dir):
    units = {}
    for identifier in FMUS:
        for v in read_model_description(str(fmu_dir / f"{identifier}.fmu")).modelVariables:
            units[(identifier, v.name)] = v.unit
    assert units[("AUVPlant", "tau_r")] == "N.m"
    assert units[("AUVPlant", "psi")] == "rad"
    assert units[("AUVPlant", "rdot")] == "rad/s2"
    assert units[("HelixReference", "dddx_d")] == "m/s3"
    assert units[("ARCController", "m_r_hat")] == "kg.m2"
    assert units[("ARCController", "dx_d")] == "m/s"
    assert units[("ARCController", "k_rr")] == "N.m.s2/rad2"
