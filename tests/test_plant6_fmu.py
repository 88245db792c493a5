"""The 6-DOF plant's pythonfmu slave (plant6_fmu/slave_auvplant6.py), built as the project
builds its FMUs: the FMU validates, its units are declared, it steps as its core does to
the bit, names a parameter it cannot run with, and saves and restores its state. (It is
not yet among the FMUs `auv-fmi build` makes: its C twin and systems come first.)"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from auv_fmi.packaging.build import COMMON, ROOT, FmuSpec, build_all
from plant6_fmu.core import BLUEROV2_HEAVY, OUTPUT_NAMES, Plant6Model
from tests.fmu_tools import Instance

TAU = {"tau_u": 20.0, "tau_v": -3.0, "tau_w": 8.0, "tau_p": 0.2, "tau_q": -0.3, "tau_r": 1.0}
CURRENT = {"current_x": 0.1, "current_y": -0.05, "current_z": 0.0}


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    out = tmp_path_factory.mktemp("plant6")
    spec = FmuSpec("AUVPlant6", ROOT / "plant6_fmu" / "slave_auvplant6.py",
                   (ROOT / "plant6_fmu", COMMON))
    return build_all(out, (spec,))[0]


def test_the_fmu_validates_with_the_4dof_ports_and_units(fmu):
    assert validate_fmu(str(fmu)) == []
    variables = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
    for name in ("x", "y", "z", "psi", "u", "v", "r", "w", "udot", "phi", "theta", "p", "q"):
        assert variables[name].causality == "output", name
    for name in ("tau_u", "tau_r", "tau_w", "current_x"):
        assert variables[name].causality == "input", name
    assert variables["X_uu"].unit == "N.s2/m2" and variables["I_z"].unit == "kg.m2"
    assert variables["m"].start == "13.5"


def test_the_fmu_steps_as_its_core_to_the_bit(fmu):
    instance = Instance(fmu, "plant")
    try:
        instance.set(**TAU, **CURRENT)
        assert instance.initialize() == 0
        for _ in range(50):
            assert instance.step(0.01) == 0
        got = instance.get(*OUTPUT_NAMES)
    finally:
        instance.close()
    core = Plant6Model(BLUEROV2_HEAVY)
    for k in range(50):
        core.step(0.01 * k, 0.01, tuple(TAU.values()), tuple(CURRENT.values()))
    assert got == list(core.outputs(tuple(TAU.values()), tuple(CURRENT.values())).values())


def test_a_parameter_it_cannot_run_with_is_named_as_fmi2error(fmu):
    instance = Instance(fmu, "plant")
    try:
        instance.set(X_udot=6.36)
        assert instance.initialize() == 3  # fmi2Error, from the status bridge
        message = "\n".join(instance.log.errors())
        assert "parameter X_udot = 6.36 must be <= 0" in message
    finally:
        instance.close()


def test_the_state_is_saved_and_restored(fmu):
    instance = Instance(fmu, "plant")
    try:
        instance.set(**TAU)
        instance.initialize()
        for _ in range(20):
            instance.step(0.01)
        saved, at = instance.slave.getFMUstate(), instance.time
        first = [instance.step(0.01) or instance.get("x", "phi") for _ in range(20)]
        instance.slave.setFMUstate(saved)
        instance.time = at
        again = [instance.step(0.01) or instance.get("x", "phi") for _ in range(20)]
        assert np.array_equal(first, again)
        instance.slave.freeFMUstate(saved)
    finally:
        instance.close()
