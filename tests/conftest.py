"""Shared fixtures: the project's FMUs, built once per test session from the current source."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from auv_fmi.packaging.build import COMMON, FmuSpec, build_all
from tests.fmu_tools import Instance

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="session")
def fmu_dir(tmp_path_factory) -> Path:
    """A folder with every FMU that ``auv-fmi build`` makes, from this checkout: its
    ``fmus/`` when a full build made it from the current sources (``make test`` builds
    it first; auv_fmi.packaging.build.is_current), else built once per test session, also when
    pytest-xdist runs it in several processes (the first builds under a lock in the
    session's shared temporary folder, the others wait for it and use the same FMUs).
    No test modifies them."""
    from auv_fmi.packaging.build import is_current

    if is_current(ROOT / "fmus"):
        return ROOT / "fmus"
    if not os.environ.get("PYTEST_XDIST_WORKER"):  # one process (also without xdist)
        out = tmp_path_factory.mktemp("fmus")
        build_all(out)
        return out
    import fcntl

    shared = tmp_path_factory.getbasetemp().parent  # common to the session's workers
    out, done = shared / "fmus", shared / "fmus.built"
    with (shared / "fmus.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            out.mkdir(exist_ok=True)
            build_all(out)
            done.touch()
    return out


@pytest.fixture
def open_fmu(fmu_dir):
    """Factory: ``open_fmu("AUVPlant", "name", m_u=100.0)`` gives an instantiated
    :class:`Instance` with those start values set; every instance is freed afterwards."""
    opened: list[Instance] = []

    def factory(identifier: str, instance_name: str = "instance", **start_values) -> Instance:
        instance = Instance(fmu_dir / f"{identifier}.fmu", instance_name)
        opened.append(instance)
        instance.set(**start_values)
        return instance

    yield factory
    for instance in reversed(opened):
        instance.close()


@pytest.fixture(scope="session")
def paper_ssd(fmu_dir, tmp_path_factory) -> Path:
    """systems/paper.ssd next to a fmus/ folder built from this checkout."""
    folder = tmp_path_factory.mktemp("paper")
    (folder / "systems").mkdir()
    shutil.copytree(fmu_dir, folder / "fmus")
    for name in ("paper.ssd", "paper_cplant.ssd", "paper_native.ssd", "paper_native_fmi3.ssd",
                 "paper_fmi3_python.ssd",
                 "bluerov2.ssv",
                 "remus100.ssv", "realistic.ssd", "realistic_lospid.ssd",
                 "realistic_native.ssd", "realistic_lospid_native.ssd", "paper_lospid.ssd",
                 *(path.name for path in (ROOT / "systems").glob("*_6dof*.ssd"))):
        shutil.copy(ROOT / "systems" / name, folder / "systems" / name)
    shutil.copytree(ROOT / "systems" / "paper_native_osp",
                    folder / "systems" / "paper_native_osp")
    return folder / "systems" / "paper.ssd"


@pytest.fixture(scope="session")
def lab(tmp_path_factory) -> Path:
    """A folder with test FMUs: FirstOrder, Faults (guarded), Fatal (plain pythonfmu), and
    Faults3, the FMI 3.0 edition of Faults (pythonfmu3)."""
    folder = tmp_path_factory.mktemp("lab")
    build_all(folder, (
        FmuSpec("FirstOrder", DATA / "slave_firstorder_for_tests.py", (COMMON,)),
        FmuSpec("Faults", DATA / "slave_faults_for_tests.py", (COMMON,)),
        FmuSpec("Fatal", DATA / "slave_fatal_for_tests.py", (), guarded=False),
        FmuSpec("Faults3", DATA / "slave_faults_for_tests.py", (COMMON,), fmi_version="3"),
    ))
    return folder


_exit_status = {"code": None}


def pytest_sessionfinish(session, exitstatus):
    _exit_status["code"] = int(exitstatus)


def pytest_unconfigure(config):
    """Leave without the interpreter teardown, after pytest has reported everything:
    pythonfmu 0.7 tears down its Python state from a library destructor and a thread of
    its own, which races with the interpreter's finalisation (an intermittent glibc abort
    at exit; see auv_fmi.cli.entry). The exit status is pytest's own."""
    import os
    import sys

    if _exit_status["code"] is not None and not hasattr(config, "workerinput"):
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(_exit_status["code"])
