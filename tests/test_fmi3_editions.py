"""The FMI 3.0 editions of the C FMUs (auv_fmi.packaging.fmi3_edition: AUVPlantC3, ARCControllerC3,
...): descriptions that say what the FMI 2.0 ones say, value references plus one; the
same results as the FMI 2.0 editions in the paper's and the realistic loop's systems; the
same messages; FMU state, Int32 and Boolean variables, the time variable; clean under
valgrind in the plain C loop."""

from __future__ import annotations

import re

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave, fmi3FMUState
from fmpy.validation import validate_fmu

from auv_fmi.packaging.build import (
    C_FMUS,
    FMI3_EDITIONS,
    ROOT,
    have_c_toolchain,
    with_fmi3_editions,
)
from auv_fmi.packaging.fmi3_edition import EditionError, model_description
from master import simulate
from master.errors import MasterError
from tests.fmu_tools import VALGRIND, memcheck

pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


@pytest.mark.parametrize("edition", list(FMI3_EDITIONS))
def test_the_edition_describes_the_fmi2_variables_with_references_plus_one(fmu_dir, edition):
    assert validate_fmu(str(fmu_dir / f"{edition}.fmu")) == []
    three = read_model_description(str(fmu_dir / f"{edition}.fmu"), validate=True)
    two = read_model_description(str(fmu_dir / f"{FMI3_EDITIONS[edition]}.fmu"))
    assert three.fmiVersion == "3.0" and three.coSimulation.modelIdentifier == edition
    assert three.guid != two.guid
    time, *variables = three.modelVariables
    assert (time.name, time.valueReference, time.causality) == ("time", 0, "independent")
    assert len(variables) == len(two.modelVariables)
    for v3, v2 in zip(variables, two.modelVariables):
        assert (v3.name, v3.valueReference, v3.type) == (v2.name, v2.valueReference + 1,
                                                         TYPES[v2.type])
        assert (v3.causality, v3.initial, v3.description, v3.unit) == \
            (v2.causality, v2.initial, v2.description, v2.unit)
        assert str(v3.start).lower() == str(v2.start).lower(), v3.name
        assert v3.variability == v2.variability or (v2.type != "Real" and
                                                    v3.variability == "discrete")
    assert [u.variable.valueReference for u in three.outputs] == \
        [u.variable.valueReference + 1 for u in two.outputs]
    assert three.defaultExperiment.stepSize == two.defaultExperiment.stepSize
    assert three.coSimulation.canGetAndSetFMUstate and three.coSimulation.canSerializeFMUstate


def test_a_description_the_edition_cannot_translate_is_refused():
    with pytest.raises(EditionError, match=r"not an FMI 2\.0 co-simulation description"):
        model_description(b'<fmiModelDescription fmiVersion="3.0"/>', "X3")
    text = (C_FMUS["HelixReferenceC"] / "modelDescription.xml").read_bytes().replace(
        b"<ModelVariables>", b"<TypeDefinitions/><ModelVariables>")
    with pytest.raises(EditionError, match="TypeDefinitions"):
        model_description(text, "HelixReferenceC3")


def test_paper_native_fmi3_is_paper_native_with_the_editions():
    """systems/paper_native_fmi3.ssd is systems/paper_native.ssd with the FMI 3.0
    editions (auv_fmi.packaging.build.with_fmi3_editions), its name and first comment aside."""
    def body(text: str) -> str:
        return re.sub(r"<!--.*?-->", "", text, count=1, flags=re.DOTALL)

    systems = ROOT / "systems"
    native = with_fmi3_editions((systems / "paper_native.ssd").read_text())
    ours = (systems / "paper_native_fmi3.ssd").read_text()
    assert native.count('C3.fmu"') == 3
    assert body(ours) == body(native).replace('name="paper_native"', 'name="paper_native_fmi3"')


def test_paper_native_fmi3_equals_paper_native(paper_ssd, capsys):
    """systems/paper_native_fmi3.ssd, 300 s: the same results as paper_native.ssd, every
    recorded value bit for bit (the issue's bound is 1e-9 m)."""
    systems = paper_ssd.parent
    ours = simulate(systems / "paper_native_fmi3.ssd", stop_time=300.0)
    reference = simulate(systems / "paper_native.ssd", stop_time=300.0)
    difference = max(np.abs(ours[f"plant.{n}"] - reference[f"plant.{n}"]).max()
                     for n in ("x", "y", "z"))
    with capsys.disabled():
        print(f"\npaper_native_fmi3.ssd against paper_native.ssd, 300 s: largest position "
              f"difference {difference:.3g} m")
    assert len(ours.time) == 30001 and difference <= 1e-9
    assert ours.table.tobytes() == reference.table.tobytes()


def test_the_realistic_loop_in_fmi3_equals_the_fmi2_one(paper_ssd):
    """realistic_native.ssd with its seven C FMUs' FMI 3.0 editions, 60 s, multi-rate,
    Int32 seeds and Boolean switches set from the system: bit for bit."""
    systems = paper_ssd.parent
    text = with_fmi3_editions((systems / "realistic_native.ssd").read_text())
    (systems / "realistic_native_fmi3_60s.ssd").write_text(text)
    ours = simulate(systems / "realistic_native_fmi3_60s.ssd", stop_time=60.0)
    reference = simulate(systems / "realistic_native.ssd", stop_time=60.0)
    assert len(ours.time) == 6001
    assert ours.table.tobytes() == reference.table.tobytes()


@pytest.mark.parametrize(("edition", "parameter", "value"), [
    ("ARCControllerC3", "controller.m_u", -1.0),
    ("AUVPlantC3", "plant.h_max", 0.0),
])
def test_the_edition_words_a_bad_parameter_as_the_fmi2_one(paper_ssd, edition, parameter,
                                                             value):
    systems = paper_ssd.parent
    messages = []
    for system in ("paper_native.ssd", "paper_native_fmi3.ssd"):
        with pytest.raises(MasterError) as raised:
            simulate(systems / system, stop_time=1.0, parameters={parameter: value})
        messages.append(str(raised.value))
    two, three = messages
    name2 = FMI3_EDITIONS[edition]
    assert f"{edition} '{parameter.split('.')[0]}': initialisation failed: parameter " in three
    assert re.sub(r"\b" + name2 + r"\b", edition, two.replace("fmi2", "fmi3")) == three


@pytest.fixture
def plant3(fmu_dir, tmp_path):
    folder = extract(str(fmu_dir / "AUVPlantC3.fmu"), str(tmp_path / "plant3"))
    description = read_model_description(folder)
    slave = FMU3Slave(guid=description.guid, unzipDirectory=folder,
                      modelIdentifier="AUVPlantC3", instanceName="plant")
    slave.instantiate()
    yield slave, {v.name: v.valueReference for v in description.modelVariables}
    slave.terminate()
    slave.freeInstance()


def test_the_edition_keeps_time_and_state_and_refuses_what_it_lacks(plant3):
    slave, vr = plant3
    slave.enterInitializationMode(startTime=0.0)
    slave.exitInitializationMode()
    slave.setFloat64([vr["tau_u"], vr["tau_r"]], [100.0, 5.0])
    for k in range(100):
        slave.doStep(k * 0.01, 0.01)
    assert slave.getFloat64([vr["time"]])[0] == pytest.approx(1.0)
    state = slave.getFMUState()
    serialized = slave.serializeFMUState(state)
    assert len(serialized) > 8 * len(vr) - 8  # the model's Data: every variable, and more
    for k in range(100, 200):
        slave.doStep(k * 0.01, 0.01)
    first = slave.getFloat64([vr["x"], vr["y"], vr["psi"]])
    restored = fmi3FMUState()
    slave.deserializeFMUState(serialized, restored)
    slave.setFMUState(restored)
    for k in range(100, 200):
        slave.doStep(k * 0.01, 0.01)
    assert slave.getFloat64([vr["x"], vr["y"], vr["psi"]]) == first and first[0] > 0.1
    slave.freeFMUState(state)
    slave.freeFMUState(restored)
    with pytest.raises(Exception, match="fmi3DeserializeFMUState"):
        slave.deserializeFMUState(serialized[:-1], fmi3FMUState())
    with pytest.raises(Exception, match="fmi3SetFloat64"):
        slave.setFloat64([vr["x"]], [1.0])  # an output
    with pytest.raises(Exception, match="fmi3GetInt32"):
        slave.getInt32([vr["m_u"]])  # a Float64


def test_int32_and_boolean_variables_and_a_wrong_token(fmu_dir, tmp_path):
    folder = extract(str(fmu_dir / "NavigationSensorsC3.fmu"), str(tmp_path / "sensors3"))
    description = read_model_description(folder)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    slave = FMU3Slave(guid=description.guid, unzipDirectory=folder,
                      modelIdentifier="NavigationSensorsC3", instanceName="sensors")
    slave.instantiate()
    slave.setInt32([vr["seed"]], [7])
    assert slave.getInt32([vr["seed"]]) == [7]
    slave.freeInstance()
    controller = extract(str(fmu_dir / "ARCControllerC3.fmu"), str(tmp_path / "arc3"))
    description = read_model_description(controller)
    switches = [v for v in description.modelVariables if v.type == "Boolean"]
    assert switches
    slave = FMU3Slave(guid=description.guid, unzipDirectory=controller,
                      modelIdentifier="ARCControllerC3", instanceName="controller")
    slave.instantiate()
    slave.setBoolean([switches[0].valueReference], [False])
    assert slave.getBoolean([switches[0].valueReference]) == [False]
    slave.freeInstance()
    wrong = FMU3Slave(guid="{00000000-0000-0000-0000-000000000000}",
                      unzipDirectory=controller, modelIdentifier="ARCControllerC3",
                      instanceName="controller")
    with pytest.raises(Exception, match="instantiate"):
        wrong.instantiate()


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
def test_valgrind_finds_nothing_in_the_editions_in_the_c_loop(paper_ssd, tmp_path, capsys):
    """All seven editions under valgrind in the plain C loop, started with a minimal
    environment: paper_native_fmi3.ssd for 5 s and the realistic loop's editions for 2 s
    no error, no definite leak."""
    from auv_fmi.runners.native import compile_host, minimal_environment
    from auv_fmi.runners.platforms import SOURCE, loop_arguments

    systems = paper_ssd.parent
    text = with_fmi3_editions((systems / "realistic_native.ssd").read_text())
    (systems / "realistic_native_fmi3_valgrind.ssd").write_text(text)
    host = compile_host(tmp_path / "loop_host", source=SOURCE)
    for system, stop in (("paper_native_fmi3.ssd", 5.0),
                         ("realistic_native_fmi3_valgrind.ssd", 2.0)):
        arguments, _ = loop_arguments(systems / system, "linux64", stop, tmp_path / system)
        assert sum(a == "--fmu3" for a in arguments) == (3 if "paper" in system else 7)
        done, summary = memcheck(host, arguments, minimal_environment(tmp_path),
                                 suppressed=False)
        with capsys.disabled():
            print(f"\n{system} ({stop:g} s) under valgrind: {summary}")
        assert done.returncode == 0, done.stderr[-3000:]
        assert summary.startswith("ERROR SUMMARY: 0 errors")
