"""The status bridge and the guarded slave: errors reach the host as fmi2Error with the
FMU's message, and the instance stays alive for terminate/free."""

from __future__ import annotations

import math
import zipfile

import pytest

from auv_fmi.packaging.build import COMMON, FMUS, FmuSpec, build_all
from tests.fmu_tools import Instance

FAULTY_SLAVE = '''
from fmu_common.slave import GuardedSlave as Fmi2Slave


class FaultySlave(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.add_parameter("fail_at", 1e9, "time of the bug")
        self.add_output("y", 0.0, "time")

    def step(self, t, h):
        if t >= self.fail_at:
            1 / 0
        self.y = t + h
'''


@pytest.fixture(scope="module")
def faulty_fmu(tmp_path_factory):
    folder = tmp_path_factory.mktemp("faulty")
    script = folder / "slave_faulty_for_tests.py"
    script.write_text(FAULTY_SLAVE)
    spec = FmuSpec("FaultySlave", script, (COMMON,))
    return build_all(folder / "out", (spec,))[0]


def test_built_fmu_has_bridge_in_front_of_pythonfmu(fmu_dir):
    with zipfile.ZipFile(fmu_dir / "AUVPlant.fmu") as fmu:
        names = set(fmu.namelist())
        bridge = fmu.read("binaries/linux64/AUVPlant.so")
    assert "binaries/linux64/pythonfmu-export.so" in names
    assert b"status bridge" in bridge


def test_unexpected_exception_becomes_error_not_fatal(faulty_fmu):
    instance = Instance(faulty_fmu, "faulty")
    try:
        instance.set(fail_at=0.05)
        assert instance.initialize() == 0
        statuses = [instance.step(0.01) for _ in range(7)]
        assert statuses == [0, 0, 0, 0, 0, 3, 3]
        message = "\n".join(instance.log.errors())
        assert "FaultySlave 'faulty': doStep failed with ZeroDivisionError" in message
        assert "refused" in message  # the step after the error
        assert instance.get("y") == [pytest.approx(0.05)]  # last good output is kept
        assert instance.alive
    finally:
        instance.close()  # terminate and free work on an instance in the error state


def test_without_bridge_an_invalid_parameter_shows_as_discard(tmp_path):
    fmu = build_all(tmp_path, FMUS[:1], status_bridge=False)[0]  # the plant alone
    with zipfile.ZipFile(fmu) as archive:
        assert "binaries/linux64/pythonfmu-export.so" not in archive.namelist()
    plant = Instance(fmu, "plain")
    try:
        plant.set(m_u=math.nan)
        assert plant.initialize() == 0  # pythonfmu alone cannot report it here
        assert plant.step(0.01) == 2
        assert any("parameter m_u = nan is not finite" in t for t in plant.log.errors())
    finally:
        plant.close()
