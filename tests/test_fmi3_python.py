"""The FMI 3.0 editions of the pythonfmu FMUs (pythonfmu3: AUVPlant3, ARCController3, ...;
auv_fmi.packaging.export.fmi3_script): the same variables as the FMI 2.0 editions with
value references plus one after FMI 3.0's time, the paper's system bit for bit, the same
messages through the FMI 3.0 status bridge, a failed step reported by pythonfmu3 itself
as fmi3Error, and the plain C loop (no Python in the host) running them. Their FMU state
is in tests/test_fmu_state.py, their validation by fmutool in tests/test_validate_all.py."""

from __future__ import annotations

import re
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from auv_fmi.packaging.build import (
    COMMON,
    FMUS,
    FMUS3,
    ROOT,
    FmuSpec,
    build_all,
    with_python_fmi3_editions,
)
from auv_fmi.packaging.export import BuildError, fmi3_script
from master import simulate
from master.errors import MasterError
from tests.conftest import DATA
from tests.fmu_tools import VALGRIND, memcheck

TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
EDITIONS = {spec.identifier: two.identifier for spec, two in zip(FMUS3, FMUS)}


@pytest.mark.parametrize("edition", list(EDITIONS))
def test_the_edition_describes_the_fmi2_variables_with_references_plus_one(fmu_dir, edition):
    assert validate_fmu(str(fmu_dir / f"{edition}.fmu")) == []
    three = read_model_description(str(fmu_dir / f"{edition}.fmu"), validate=True)
    two = read_model_description(str(fmu_dir / f"{EDITIONS[edition]}.fmu"))
    assert three.fmiVersion == "3.0" and three.coSimulation.modelIdentifier == edition
    time, *variables = three.modelVariables
    assert (time.name, time.valueReference, time.causality, time.unit) == \
        ("time", 0, "independent", "s")
    assert len(variables) == len(two.modelVariables)
    for v3, v2 in zip(variables, two.modelVariables):
        assert (v3.name, v3.valueReference, v3.type) == (v2.name, v2.valueReference + 1,
                                                         TYPES[v2.type])
        assert (v3.causality, v3.variability, v3.initial, v3.description, v3.unit) == \
            (v2.causality, v2.variability, v2.initial, v2.description, v2.unit), v3.name
        assert str(v3.start).lower() == str(v2.start).lower(), v3.name
    assert [u.variable.valueReference for u in three.outputs] == \
        [u.variable.valueReference + 1 for u in two.outputs]
    assert three.defaultExperiment.stepSize == two.defaultExperiment.stepSize
    assert three.coSimulation.canGetAndSetFMUstate and three.coSimulation.canSerializeFMUstate
    config = {}
    for fmu in (edition, EDITIONS[edition]):  # the Python a native host starts for it
        with zipfile.ZipFile(fmu_dir / f"{fmu}.fmu") as archive:
            text = archive.read("resources/python_host.cfg").decode()
        config[fmu] = [line for line in text.splitlines() if line.startswith("requires=")]
    assert config[edition] == config[EDITIONS[edition]]


def test_the_edition_is_the_slave_script_with_its_fmi_version_renamed():
    text = (ROOT / "plant_fmu" / "slave_auvplant.py").read_text()
    three = fmi3_script(text, "AUVPlant3")
    assert "from fmu_common.slave3 import GuardedSlave3 as Fmi3Slave" in three
    assert "\nclass AUVPlant3(Fmi3Slave):" in three and "Fmi2Slave" not in three
    changed = [(a, b) for a, b in zip(text.splitlines(), three.splitlines()) if a != b]
    assert len(changed) == 3  # PAPER_EXPERIMENT's import, the base's, the class statement
    with pytest.raises(BuildError, match="one 'class AUVPlant\\(Fmi2Slave\\):'"):
        fmi3_script(text, "AUVPlant6")  # the wrong class


def test_paper_fmi3_python_is_paper_with_the_editions():
    def body(text: str) -> str:
        return re.sub(r"<!--.*?-->", "", text, count=1, flags=re.DOTALL)

    paper = with_python_fmi3_editions((ROOT / "systems" / "paper.ssd").read_text())
    ours = (ROOT / "systems" / "paper_fmi3_python.ssd").read_text()
    assert ours.count('3.fmu"') == 3
    assert body(ours) == body(paper).replace('name="paper"', 'name="paper_fmi3_python"')


def test_paper_fmi3_python_equals_paper_bit_for_bit(paper_ssd):
    """The issue's check: 300 s, every recorded value of every step."""
    ours = simulate(paper_ssd.with_name("paper_fmi3_python.ssd"), stop_time=300.0)
    reference = simulate(paper_ssd, stop_time=300.0)
    assert len(ours.time) == 30001 and ours.names == reference.names
    assert ours.table.tobytes() == reference.table.tobytes()


def test_the_realistic_loop_with_the_editions_equals_the_fmi2_one(paper_ssd):
    """systems/realistic.ssd with its seven pythonfmu FMUs' FMI 3.0 editions, 20 s:
    multi-rate, Int32 seeds and Boolean switches set from the system, bit for bit."""
    systems = paper_ssd.parent
    text = with_python_fmi3_editions((systems / "realistic.ssd").read_text())
    assert text.count('3.fmu"') == 7
    (systems / "realistic_fmi3_python_20s.ssd").write_text(text)
    ours = simulate(systems / "realistic_fmi3_python_20s.ssd", stop_time=20.0)
    reference = simulate(systems / "realistic.ssd", stop_time=20.0)
    assert len(ours.time) == 2001 and ours.names == reference.names
    assert ours.table.tobytes() == reference.table.tobytes()


@pytest.mark.parametrize(("parameter", "value"), [("controller.m_u", -1.0),
                                                  ("plant.h_max", 0.0)])
def test_a_bad_parameter_is_worded_as_in_the_fmi2_edition(paper_ssd, parameter, value):
    """Found in fmi3ExitInitializationMode, which pythonfmu3 cannot fail with a status:
    the FMI 3.0 status bridge reads the guard's and returns fmi3Error."""
    messages = []
    for system in ("paper.ssd", "paper_fmi3_python.ssd"):
        with pytest.raises(MasterError) as raised:
            simulate(paper_ssd.with_name(system), stop_time=1.0,
                     parameters={parameter: value})
        messages.append(str(raised.value))
    two, three = messages
    component = parameter.split(".")[0]
    assert f"3 '{component}': initialisation failed: parameter " in three
    assert "fmi3ExitInitializationMode" in three
    renamed = two.replace("fmi2", "fmi3")
    for edition, name in EDITIONS.items():
        renamed = re.sub(rf"\b{name}\b", edition, renamed)
    assert renamed == three


def faults3(lab: Path, tmp_path: Path, **start) -> tuple[FMU3Slave, dict[str, int], list]:
    folder = extract(str(lab / "Faults3.fmu"), str(tmp_path / "faults3"))
    description = read_model_description(folder)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    slave = FMU3Slave(guid=description.guid, unzipDirectory=folder,
                      modelIdentifier="Faults3", instanceName="faults")
    messages: list[tuple[int, str]] = []
    slave.instantiate(logMessage=lambda env, status, category, message:
                      messages.append((status, message.decode())))
    slave.setFloat64([vr[name] for name in start], list(start.values()))
    return slave, vr, messages


@pytest.mark.parametrize(("mode", "status", "words"), [
    (2, 3, "doStep failed with ZeroDivisionError: the model divided by zero"),
    (3, 2, "step at t = 0.02 s discarded: the model cannot go on"),
])
def test_a_failed_step_is_reported_by_pythonfmu3_itself(lab, tmp_path, mode, status, words):
    """Measured: the guard's step result gives fmi3Error (an exception) and fmi3Discard
    (a discarded step) from pythonfmu3's own fmi3DoStep, the message logged first; the
    instance then terminates and is freed."""
    slave, vr, messages = faults3(lab, tmp_path, mode=float(mode), fail_at=0.02)
    slave.enterInitializationMode(startTime=0.0)
    slave.exitInitializationMode()
    slave.doStep(0.0, 0.01)
    slave.doStep(0.01, 0.01)
    assert slave.getFloat64([vr["time"], vr["y"]]) == [0.02, 0.02]
    with pytest.raises(Exception, match=rf"fmi3DoStep failed with status {status}"):
        slave.doStep(0.02, 0.01)
    assert any(s == status and words in m for s, m in messages), messages
    slave.terminate()
    slave.freeInstance()


def test_a_bad_parameter_fails_exit_initialization_mode(lab, tmp_path):
    slave, _, messages = faults3(lab, tmp_path, mode=7.0)
    slave.enterInitializationMode(startTime=0.0)
    with pytest.raises(Exception, match="fmi3ExitInitializationMode failed with status 3"):
        slave.exitInitializationMode()
    assert (3, "Faults3 'faults': initialisation failed: parameter mode = 7 is not one of "
               "0, 1, 2, 3, 4") in messages
    slave.terminate()
    slave.freeInstance()


def test_without_the_bridge_a_bad_parameter_shows_at_the_first_step(tmp_path):
    """Measured, what the FMI 3.0 bridge is for: pythonfmu3 alone returns fmi3OK from
    fmi3ExitInitializationMode after the guard caught the error; the first fmi3DoStep
    is then refused with fmi3Error."""
    build_all(tmp_path, (FmuSpec("Faults3", DATA / "slave_faults_for_tests.py", (COMMON,),
                                 fmi_version="3"),), status_bridge=False)
    slave, _, messages = faults3(tmp_path, tmp_path, mode=7.0)
    slave.enterInitializationMode(startTime=0.0)
    slave.exitInitializationMode()  # no error
    with pytest.raises(Exception, match="fmi3DoStep failed with status 3"):
        slave.doStep(0.0, 0.01)
    assert any("initialisation failed: parameter mode = 7" in m for _, m in messages)
    slave.freeInstance()


def test_the_plain_c_loop_runs_them_without_python_in_the_host(paper_ssd, tmp_path):
    """The loop host (a C program, auv_fmi/runners/loop_host.c), started with a minimal
    environment: the FMI 3.0 status bridge starts the Python the FMUs were built with;
    2 s of the paper's loop give the master's paper.ssd outputs to the bit."""
    from auv_fmi.runners.native import compile_host, minimal_environment
    from auv_fmi.runners.platforms import SOURCE, loop_arguments

    host = compile_host(tmp_path / "loop_host", source=SOURCE)
    arguments, names = loop_arguments(paper_ssd.with_name("paper_fmi3_python.ssd"),
                                      "linux64", 2.0, tmp_path / "unpacked")
    assert sum(a == "--fmu3" for a in arguments) == 3
    done = subprocess.run([str(host), *arguments], capture_output=True, text=True,
                          timeout=600, env=minimal_environment(tmp_path))
    assert done.returncode == 0, done.stderr[-3000:]
    values = [float(line.split()[3]) for line in done.stdout.splitlines()
              if line.startswith("out ")]
    reference = simulate(paper_ssd, stop_time=2.0)
    assert len(values) == len(names) > 40
    assert values == [float(reference[name][-1]) for name in names]


def test_the_bridge_sets_the_step_outputs_pythonfmu3_leaves(lab, tmp_path):
    """fmi3DoStep's outputs are the FMU's to set; pythonfmu3 sets only
    terminateSimulation, and only from a step result: the bridge sets all four."""
    from ctypes import byref

    from fmpy.fmi3 import fmi3Boolean, fmi3Float64, fmi3True

    slave, _, _ = faults3(lab, tmp_path)
    slave.enterInitializationMode(startTime=0.0)
    slave.exitInitializationMode()
    flags = [fmi3Boolean(True) for _ in range(3)]  # what a host's memory may hold
    reached = fmi3Float64(-1.0)
    slave.fmi3DoStep(slave.component, 0.0, 0.01, fmi3True, *map(byref, flags), byref(reached))
    assert [flag.value for flag in flags] == [False, False, False]
    assert reached.value == 0.01
    slave.terminate()
    slave.freeInstance()


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
def test_valgrind_finds_nothing_in_the_plain_c_loop(paper_ssd, tmp_path, capsys):
    """The three editions, Python started by the FMI 3.0 bridge, 0.2 s of the paper's
    loop under valgrind memcheck: no error (the known loader false positive suppressed),
    no definite leak, a clean exit."""
    from auv_fmi.runners.native import compile_host, minimal_environment
    from auv_fmi.runners.platforms import SOURCE, loop_arguments

    host = compile_host(tmp_path / "loop_host", source=SOURCE)
    arguments, _ = loop_arguments(paper_ssd.with_name("paper_fmi3_python.ssd"), "linux64",
                                  0.2, tmp_path / "unpacked")
    done, summary = memcheck(host, arguments, minimal_environment(tmp_path))
    with capsys.disabled():
        print(f"\npaper_fmi3_python.ssd (0.2 s) under valgrind: {summary}")
    assert done.returncode == 0, done.stderr[-3000:]
    assert summary.startswith("ERROR SUMMARY: 0 errors")
