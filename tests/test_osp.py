"""The Open Simulation Platform's formats in the master (master.osp, master.ssp): an
OspSystemStructure.xml with initial values of every type, per-simulator steps, variable
and variable-group connections (OspModelDescription.xml), and the functions
LinearTransformation, Sum and VectorSum, run by our master and by libcosim and compared
step by step; OSP's SSD annotations (the fixed-step algorithm's base step, a component's
step size hint)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master import simulate
from master.errors import SystemFileError
from master.ssp import read_system

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")
HEAD = ('<?xml version="1.0" encoding="utf-8"?>\n<OspSystemStructure xmlns='
        '"http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">\n')
#: AllTypes' Real ports as OSP variable groups (the vocabulary's Generic group)
GROUPS = '''<?xml version="1.0" encoding="utf-8"?>
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0"
    version="1.0">
  <UnitDefinitions/>
  <VariableGroups>
    <Generic name="outs"><Variable ref="r_out"/><Variable ref="i_out"/></Generic>
    <Generic name="ins"><Variable ref="r_in"/><Variable ref="i_in"/></Generic>
    <Generic name="reals_out"><Variable ref="r_out"/><Variable ref="r_state"/></Generic>
    <Generic name="one_in"><Variable ref="r_in"/></Generic>
    <Generic name="port_a">
      <Generic name="a_out"><Variable ref="r_out"/></Generic>
      <Generic name="a_in"><Variable ref="r_in"/></Generic>
    </Generic>
    <Generic name="port_b">
      <Generic name="b_in"><Variable ref="r_in"/></Generic>
      <Generic name="b_out"><Variable ref="r_out"/></Generic>
    </Generic>
  </VariableGroups>
</OspModelDescription>
'''


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("osp")
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    (folder / "AllTypes_OspModelDescription.xml").write_text(GROUPS)
    return folder


def osp(lab: Path, name: str, body: str, base: str = "<BaseStepSize>0.01</BaseStepSize>"
        "<Algorithm>fixedStep</Algorithm>") -> Path:
    path = lab / name / "OspSystemStructure.xml"
    path.parent.mkdir(exist_ok=True)
    path.write_text(HEAD + base + body + "</OspSystemStructure>\n")
    return path


def simulators(*names: str, values: str = "", step: str = "") -> str:
    return "<Simulators>" + "".join(
        f'<Simulator name="{n}" source="../AllTypes.fmu"{step if n == "c" else ""}>'
        f'{values if n == "a" else ""}</Simulator>' for n in names) + "</Simulators>"


def variables(a: str, x: str, b: str, y: str, group: bool = False) -> str:
    tag = "VariableGroup" if group else "Variable"
    return (f"<{tag}Connection><{tag} simulator=\"{a}\" name=\"{x}\"/>"
            f"<{tag} simulator=\"{b}\" name=\"{y}\"/></{tag}Connection>")


def signal(function: str, name: str, simulator: str, variable: str,
           group: bool = False) -> str:
    s, v = ("SignalGroup", "VariableGroup") if group else ("Signal", "Variable")
    return (f"<{s}Connection><{s} function=\"{function}\" name=\"{name}\"/>"
            f"<{v} simulator=\"{simulator}\" name=\"{variable}\"/></{s}Connection>")


def initial(variable: str, kind: str, value: str) -> str:
    return f'<InitialValue variable="{variable}"><{kind} value="{value}"/></InitialValue>'


SUM_SYSTEM = simulators("a", "b", "c", "d", values=(
    "<InitialValues>" + initial("r_in", "Real", "2") + initial("r_param", "Real", "3")
    + initial("i_in", "Integer", "4") + initial("b_param", "Boolean", "true")
    + initial("s_param", "String", "osp") + "</InitialValues>")) + (
    '<Functions><LinearTransformation name="scale" factor="0.5" offset="1"/>'
    '<Sum name="total" inputCount="2"/></Functions><Connections>'
    + variables("b", "r_in", "a", "r_state")
    + signal("scale", "in", "a", "r_out") + signal("scale", "out", "d", "r_in")
    + signal("total", "in[0]", "a", "r_out") + signal("total", "in[1]", "b", "r_out")
    + signal("total", "out", "c", "r_in") + "</Connections>")
RECORD = ["a.r_out", "a.r_state", "b.r_out", "c.r_out", "c.r_state", "d.r_out"]


def test_an_osp_configuration_reads_as_libcosim_reads_it(lab):
    system = read_system(osp(lab, "sum", SUM_SYSTEM), lab / "work")
    assert (system.step, system.start_time, system.stop_time) == (0.01, 0.0, None)
    assert system.components["a"].parameters == {"r_in": 2.0, "r_param": 3.0, "i_in": 4,
                                                 "b_param": True, "s_param": "osp"}
    links = {(str(c.start), str(c.end), c.factor, c.offset, c.sum) for c in system.connections}
    assert links == {  # the VariableConnection oriented from the output, as libcosim does
        ("a.r_state", "b.r_in", 1.0, 0.0, None), ("a.r_out", "d.r_in", 0.5, 1.0, None),
        ("a.r_out", "c.r_in", 1.0, 0.0, "total"), ("b.r_out", "c.r_in", 1.0, 0.0, "total")}


def test_functions_run_in_our_master_as_in_libcosim_step_by_step(lab):
    from auv_fmi.runners.libcosim import run_libcosim

    config = osp(lab, "sum", SUM_SYSTEM)
    ours = simulate(config, stop_time=0.5, algorithm="jacobi", record=RECORD)
    theirs = run_libcosim(config, 0.5, 0.01, RECORD)
    assert len(ours["time"]) == len(theirs["time"]) == 51
    for name in RECORD:  # libcosim's first row is not observed (NaN): from the first step
        assert np.max(np.abs(ours[name][1:] - theirs[name][1:])) <= 1e-12, name
    # Jacobi: from the outputs at t, c.r_in = a.r_out + b.r_out, d.r_in = 0.5 a.r_out + 1
    # (r_out = 1.5 r_in, the default r_param, for c and d)
    a, b = ours["a.r_out"][:-1], ours["b.r_out"][:-1]
    assert np.allclose(ours["c.r_out"][1:], 1.5 * (a + b), rtol=1e-14)
    assert np.allclose(ours["d.r_out"][1:], 1.5 * (0.5 * a + 1.0), rtol=1e-14)


GROUP_SYSTEM = simulators("a", "b", "c", "d", "e", values=(
    "<InitialValues>" + initial("r_in", "Real", "2") + "</InitialValues>"),
    step=' stepSize="0.02"') + (
    '<Functions><VectorSum name="vsum" inputCount="2" dimension="1"/></Functions>'
    "<Connections>" + variables("a", "outs", "b", "ins", group=True)
    + variables("c", "port_a", "e", "port_b", group=True)
    + signal("vsum", "in[0]", "a", "reals_out", group=True)
    + signal("vsum", "in[1]", "c", "reals_out", group=True)
    + signal("vsum", "out", "d", "one_in", group=True) + "</Connections>")


def test_variable_groups_vector_sums_and_own_steps_as_in_libcosim(lab):
    from auv_fmi.runners.libcosim import run_libcosim

    config = osp(lab, "groups", GROUP_SYSTEM)
    system = read_system(config, lab / "work")
    assert system.component_steps == {"c": 0.02}
    links = {(str(c.start), str(c.end), c.sum) for c in system.connections}
    assert links == {("a.r_out", "b.r_in", None), ("a.i_out", "b.i_in", None),
                     ("c.r_out", "e.r_in", None),  # nested groups, paired by order and
                     ("e.r_out", "c.r_in", None),  # oriented by causality
                     ("a.r_out", "d.r_in", "vsum[0]"), ("c.r_out", "d.r_in", "vsum[0]")}
    record = ["b.r_out", "c.r_out", "e.r_out", "d.r_out", "d.r_state"]
    ours = simulate(config, stop_time=0.5, algorithm="jacobi", record=[*record, "b.i_out"])
    theirs = run_libcosim(config, 0.5, 0.01, record)  # (Real values only)
    for name in record:
        assert np.max(np.abs(ours[name][1:] - theirs[name][1:])) <= 1e-12, name
    assert ours["d.r_state"][-1] != 0.0
    assert ours["b.i_out"][-1] == 3 + 3  # b.i_param + a.i_out, through the group


@pytest.mark.parametrize("body, message", [
    (simulators("a", "b") + "<Connections>" + variables("a", "reals_out", "b", "one_in", True)
     + "</Connections>", "variable groups a:reals_out and b:one_in have 2 and 1 variables"),
    (simulators("a", "b") + "<Connections>" + variables("a", "nothing", "b", "one_in", True)
     + "</Connections>",
     "AllTypes_OspModelDescription.xml of component a has no variable group 'nothing'"),
    (simulators("a") + '<Functions><Sum name="s" inputCount="2"/></Functions><Connections>'
     + signal("s", "in[0]", "a", "r_out") + "</Connections>",
     "function s: signal 'out' is not connected"),
    (simulators("a") + "<Connections>" + variables("a", "r_out", "z", "r_in")
     + "</Connections>", "no simulator named 'z'"),
])
def test_what_libcosim_refuses_is_refused_with_the_file_and_the_names(lab, body, message):
    with pytest.raises(SystemFileError, match=message.replace("[", r"\[").replace(
            "(", r"\(")):
        simulate(osp(lab, "bad", body), stop_time=0.02)


def test_a_file_without_algorithm_and_step_runs_as_libcosim_runs_it(lab):
    """Files older than the Algorithm element: fixedStep; no BaseStepSize: 0.1 s."""
    results = simulate(osp(lab, "old", simulators("a"), base=""), stop_time=0.5)
    assert results.info["step"] == 0.1 and len(results["time"]) == 6
    assert results.info["algorithm"] == "jacobi"
    forced = simulate(osp(lab, "old", simulators("a"), base=""), stop_time=0.5,
                      algorithm="gauss-seidel")
    assert forced.info["algorithm"] == "gauss-seidel"
    with pytest.raises(SystemFileError, match="Algorithm 'ecco' is not supported"):
        simulate(osp(lab, "ecco", simulators("a"),
                     base="<Algorithm>ecco</Algorithm>"), stop_time=0.5)


SSD = '''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="osp"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="osp">
    <ssd:Elements>
      <ssd:Component name="a" source="AllTypes.fmu"/>
      <ssd:Component name="b" source="AllTypes.fmu">
        <ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">
          <osp:StepSizeHint value="0.1"/></ssc:Annotation></ssd:Annotations>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1.2">
    <ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">
      <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.04"/></osp:Algorithm>
    </ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
'''


def test_osp_annotations_of_an_ssd_give_the_step_and_a_component_s_own(lab):
    path = lab / "SystemStructure.ssd"
    path.write_text(SSD)
    system = read_system(path, lab / "work")
    # libcosim's decimation: max(1, ceil(0.1 / 0.04)) = 3 base steps
    assert system.step == 0.04 and system.component_steps == {"b": pytest.approx(0.12)}
    results = simulate(path, record=["a.r_state"])
    assert results.info["step"] == 0.04 and results["time"][-1] == pytest.approx(1.2)
    assert results.info["algorithm"] == "jacobi"  # OSP's fixed step, as libcosim's


# -- our FMUs by OSP variable groups --------------------------------------------------

def test_every_fmu_gets_its_osp_variable_groups(paper_ssd):
    from lxml import etree

    fmus = paper_ssd.parent.parent / "fmus"
    plant = etree.parse(str(fmus / "AUVPlantC_OspModelDescription.xml")).getroot()
    groups = {g.get("name"): (etree.QName(g).localname, [v.get("ref") for v in g])
              for g in plant[0]}
    assert groups["position"] == ("LinearDisplacement", ["x", "y", "z"])
    assert groups["linear_velocity"] == ("LinearVelocity", ["u", "v", "w"])
    assert groups["thrust"] == ("Generic", ["tau_u", "tau_r", "tau_w"])
    for fmu in fmus.glob("*.fmu"):  # every FMU that auv-fmi build makes has its file
        assert list(fmus.glob(f"{fmu.stem}_OspModelDescription.xml")), fmu.name


def test_libcosim_connects_our_fmus_by_groups_as_our_master_does(paper_ssd):
    """systems/paper_native_osp: the native paper loop connected by OSP variable groups,
    in libcosim and in our master, equal to systems/paper_native.ssd (Jacobi)."""
    from auv_fmi.runners.libcosim import run_libcosim

    config = paper_ssd.with_name("paper_native_osp") / "OspSystemStructure.xml"
    record = ["plant.x", "plant.y", "plant.z", "plant.psi", "controller.tau_u",
              "controller.tau_r", "controller.tau_w"]
    ours = simulate(config.parent, stop_time=20.0, record=record)  # no options
    assert ours.info["algorithm"] == "jacobi"  # libcosim's fixedStep
    ssd = simulate(paper_ssd.with_name("paper_native.ssd"), stop_time=20.0,
                   algorithm="jacobi", record=record)
    theirs = run_libcosim(config, 20.0, 0.01, record)
    for name in record:
        assert np.array_equal(ours[name], ssd[name]), name
        assert np.max(np.abs(ours[name][1:] - theirs[name][1:])) <= 1e-12, name
    assert abs(ours["plant.x"][-1]) > 1.0  # the vehicle moved


def test_pack_takes_the_groups_along(paper_ssd, tmp_path):
    import zipfile

    from auv_fmi.packaging.pack import pack

    archive = pack(paper_ssd.with_name("paper_native.ssd"), tmp_path / "native.ssp")
    names = zipfile.ZipFile(archive).namelist()
    assert "resources/AUVPlantC.fmu" in names
    assert "resources/AUVPlantC_OspModelDescription.xml" in names
    assert "resources/ARCControllerC_OspModelDescription.xml" in names
