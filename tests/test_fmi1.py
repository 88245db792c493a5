"""FMI 1.0 co-simulation FMUs in the master (master.fmi1): every FMI 1.0 type end to end,
mixed with FMI 2.0 in one system, the same numbers as fmpy.simulate_fmu runs the FMU
alone, and the statuses FMI 1.0 has (fmiDiscard ends the run where the FMU stopped,
fmiError and fmiPending end it with an error). The FMU is the project's own C test FMU
tests/data/alltypes1_c."""

from __future__ import annotations

import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest

from auv_fmi.packaging.build import build_c_fmu, build_fmi1_fmu, have_c_toolchain
from master import Runner, simulate
from master.errors import SimulationError, SystemFileError
from tests.fmu_tools import component, write_system

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")

CHAIN = [("r_out", "r_in"), ("i_out", "i_in"), ("e_out", "e_in"), ("b_out", "b_in"),
         ("s_out", "s_in")]


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("fmi1")
    build_fmi1_fmu("AllTypes1", DATA / "alltypes1_c", folder)
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    return folder


def test_the_test_fmu_is_fmi_1_0_co_simulation(lab):
    description = fmpy.read_model_description(str(lab / "AllTypes1.fmu"), validate=True)
    assert description.fmiVersion == "1.0"
    assert description.coSimulation.modelIdentifier == "AllTypes1"


def test_every_type_through_bindings_and_connections_mixed_with_fmi_2_0(lab):
    """FMI 1.0 -> FMI 2.0 -> FMI 1.0: Real, Integer, Enumeration, Boolean (one byte in
    FMI 1.0, an int in FMI 2.0) and String, as bindings and through connections."""
    values = {"r_param": ("Real", "2.5"), "r_in": ("Real", "4"), "i_param": ("Integer", "7"),
              "i_in": ("Integer", "5"), "e_in": ("Enumeration", "Fast"),
              "b_param": ("Boolean", "true"), "s_param": ("String", "hi"),
              "s_in": ("String", "é")}
    ssd = write_system(lab, "chain", component("a", "AllTypes1.fmu", values)
                       + component("b", "AllTypes.fmu", {"s_param": ("String", "b")})
                       + component("c", "AllTypes1.fmu"),
                       [("a", o, "b", i) for o, i in CHAIN]
                       + [("b", o, "c", i) for o, i in CHAIN])
    names = ["a.r_out", "a.r_state", "a.i_out", "a.e_out", "a.b_out", "a.s_out", "b.r_out",
             "b.b_out", "b.s_out", "c.r_out", "c.i_out", "c.e_out", "c.b_out", "c.s_out"]
    results = simulate(ssd, record=names)
    last = {k: results[k][-1] for k in names}
    assert last["a.r_out"] == 10.0 and last["a.r_state"] == pytest.approx(0.2, abs=1e-15)
    assert last["a.i_out"] == 12 and last["a.e_out"] == 3 and bool(last["a.b_out"])
    assert last["a.s_out"] == "hi:é"
    assert last["b.r_out"] == 15.0 and bool(last["b.b_out"]) and last["b.s_out"] == "b:hi:é"
    assert last["c.r_out"] == 1.5 * 15.0 and last["c.i_out"] == 3 + 15
    assert last["c.e_out"] == 3 and bool(last["c.b_out"]) and last["c.s_out"] == "p:b:hi:é"
    assert results["time"][-1] == pytest.approx(0.05)


def test_equal_to_fmpy_simulating_the_fmu_alone(lab):
    values = {"r_param": 2.5, "r_in": 3.0, "r_state": 1.25, "i_in": 4}
    ssd = write_system(lab, "alone", component("a", "AllTypes1.fmu", {
        k: ("Integer" if k == "i_in" else "Real", repr(v)) for k, v in values.items()}),
        stop=0.5)
    ours = simulate(ssd, record=["a.r_out", "a.r_state", "a.i_out", "a.time_reached"])
    theirs = fmpy.simulate_fmu(str(lab / "AllTypes1.fmu"), start_values=values,
                               stop_time=0.5, step_size=0.01, output_interval=0.01,
                               output=["r_out", "r_state", "i_out", "time_reached"])
    assert len(ours["time"]) == len(theirs) and ours["time"][-1] == theirs["time"][-1]
    for name in ("r_out", "r_state", "i_out", "time_reached"):
        assert np.max(np.abs(ours[f"a.{name}"] - theirs[name])) <= 1e-12, name


def test_a_discarded_step_ends_the_run_where_the_fmu_stopped(lab):
    ssd = write_system(lab, "discard", component("a", "AllTypes1.fmu", {
        "r_in": ("Real", "2"), "discard_at": ("Real", "0.03")}))
    results = simulate(ssd, record=["a.r_state", "a.time_reached"])
    assert results.info["ended_by"] == {"component": "a", "time": pytest.approx(0.03)}
    assert results["time"][-1] == pytest.approx(0.03)
    assert results["a.r_state"][-1] == pytest.approx(0.06)


def test_an_error_names_the_component_the_call_the_time_and_the_fmu_s_message(lab):
    ssd = write_system(lab, "error", component("a", "AllTypes1.fmu", {
        "error_at": ("Real", "0.03")}))
    with pytest.raises(SimulationError) as caught:
        simulate(ssd)
    message = str(caught.value)
    assert "component a: fmiDoStep failed at t = 0.03 s with fmiError" in message
    assert "a simulated failure at t = 0.03 s" in message


def test_fmi_pending_is_refused(lab):
    ssd = write_system(lab, "pending", component("a", "AllTypes1.fmu", {
        "pending": ("Boolean", "true")}))
    with pytest.raises(SimulationError, match=r"returned fmiPending .* does not support"):
        simulate(ssd)


def test_runs_after_the_first_get_fresh_instances_and_the_same_results(lab):
    ssd = write_system(lab, "again", component("a", "AllTypes1.fmu", {"r_in": ("Real", "1")}))
    with Runner(ssd, record=["a.r_state"]) as runner:
        first = runner.run({"a.r_in": 2.0})
        second = runner.run({"a.r_in": 2.0})
        assert runner.loads == 2  # no fmiResetSlave: a new instance per run
    assert np.array_equal(first["a.r_state"], second["a.r_state"])
    assert second["a.r_state"][-1] == pytest.approx(0.1)


def test_saving_the_state_of_an_fmi_1_0_fmu_is_refused_clearly(lab):
    ssd = write_system(lab, "state", component("a", "AllTypes1.fmu"))
    with Runner(ssd) as runner:
        runner.run()
        with pytest.raises(SimulationError, match=r"component a: cannot save its state: an "
                                                  r"FMI 1\.0 FMU has no FMU state"):
            runner.simulation.save_states()


def test_start_values_follow_fmi_1_0_s_rule(lab):
    """FMI 1.0 lets a master set, before fmiInitializeSlave, every variable with a start
    value (here the output r_state), not one without (the output r_out)."""
    ssd = write_system(lab, "starts", component("a", "AllTypes1.fmu"))
    results = simulate(ssd, parameters={"a.r_state": 5.0}, record=["a.r_state"])
    assert results["a.r_state"][0] == 5.0
    with pytest.raises(SystemFileError, match=r"a\.r_out: cannot be set"):
        simulate(ssd, parameters={"a.r_out": 1.0})


# -- lenient reading: an FMU as tools export them ---------------------------------------

def tool_export(lab: Path) -> Path:
    """AllTypes1 as tools export FMUs: ``r_state`` declared twice (an alias exported as a
    second variable, as 20-sim's DPController.fmu declares ``iepsi``)."""
    folder = lab / "tool_source"
    if not folder.exists():
        text = (DATA / "alltypes1_c" / "modelDescription.xml").read_text()
        twice = ('<ScalarVariable name="r_state" valueReference="3" causality="internal" '
                 'description="an alias, exported twice"><Real/></ScalarVariable>\n    ')
        text = text.replace('<ScalarVariable name="time_reached"',
                            twice + '<ScalarVariable name="time_reached"')
        (folder / "sources").mkdir(parents=True)
        (folder / "modelDescription.xml").write_text(text)
        for source in (DATA / "alltypes1_c" / "sources").iterdir():
            (folder / "sources" / source.name).write_bytes(source.read_bytes())
        build_fmi1_fmu("AllTypes1", folder, lab, name="ToolExport")
    return lab / "ToolExport.fmu"


def undeclared_unit(lab: Path) -> Path:
    """The FMI 2.0 AllTypes with a unit on r_in that it does not declare (its
    modelDescription.xml changed in the built FMU: fmpy's build refuses to build it)."""
    fmu = lab / "unit" / "AllTypes.fmu"
    if not fmu.exists():
        fmu.parent.mkdir()
        with zipfile.ZipFile(lab / "AllTypes.fmu") as source, \
                zipfile.ZipFile(fmu, "w") as target:
            for item in source.infolist():
                data = source.read(item)
                if item.filename == "modelDescription.xml":
                    old = (b'name="r_in" valueReference="1" causality="input" '
                           b'variability="continuous"><Real')
                    assert old in data
                    data = data.replace(old, old + b' unit="m"')
                target.writestr(item, data)
    return fmu


def test_a_tools_fmu_runs_with_one_warning_quoting_the_validator(lab, caplog):
    fmu = tool_export(lab)
    undeclared_unit(lab)
    with pytest.raises(Exception, match="not unique"):
        fmpy.read_model_description(str(fmu), validate=True)
    ssd = write_system(lab, "tool", component("a", "ToolExport.fmu", {"r_in": ("Real", "2")})
                       + component("b", "ToolExport.fmu")
                       + component("c", "unit/AllTypes.fmu"), [("a", "r_out", "c", "r_in")])
    with caplog.at_level("WARNING", logger="master"):
        results = simulate(ssd, record=["a.r_out", "c.r_out", "a.time_reached"])
    warnings = [r.getMessage() for r in caplog.records if "breaks the FMI standard" in
                r.getMessage()]
    assert len(warnings) == 2  # two FMUs (one of them in two components): two warnings
    assert 'The variable name "r_state"' in warnings[0] and "not unique" in warnings[0]
    assert 'The unit "m" of variable "r_in"' in warnings[1] and "not defined" in warnings[1]
    assert results["a.r_out"][-1] == 3.0 and results["c.r_out"][-1] == 4.5
    # the default record leaves the twice-declared output out, with a warning
    caplog.clear()
    with caplog.at_level("WARNING", logger="master"):
        results = simulate(ssd)
    assert "a.r_state" not in results.names and "a.r_out" in results.names
    assert any("output r_state is not recorded" in r.getMessage() for r in caplog.records)


@pytest.mark.parametrize("use", ["binding", "connection", "record"])
def test_a_twice_declared_name_that_the_system_uses_is_refused(lab, use):
    tool_export(lab)
    values = {"r_state": ("Real", "1")} if use == "binding" else {}
    links = [("a", "r_state", "c", "r_in")] if use == "connection" else []
    ssd = write_system(lab, f"uses_{use}", component("a", "ToolExport.fmu", values)
                       + component("c", "AllTypes.fmu"), links)
    with pytest.raises(SystemFileError, match=r"component a declares 'r_state' 2 times "
                                              r"\(modelDescription.xml lines \d+, \d+\), "
                                              "against FMI's rule that variable names are "
                                              "unique"):
        simulate(ssd, record=["a.r_state"] if use == "record" else None)


def test_strict_refuses_a_tools_fmu_as_the_validator_does(lab):
    tool_export(lab)
    ssd = write_system(lab, "strict", component("a", "ToolExport.fmu"))
    with pytest.raises(SystemFileError, match=r"invalid modelDescription\.xml: .*not unique"):
        simulate(ssd, strict=True)
    with Runner(ssd) as runner:  # not strict: read, with what it breaks
        assert any("not unique" in p for p in runner.checked.problems["a"])


def test_info_lists_what_an_fmu_breaks_and_every_declared_variable(lab, capsys):
    from auv_fmi.cli import main

    fmu = tool_export(lab)
    assert main(["info", str(fmu)]) == 0
    out = capsys.readouterr().out
    assert "warning: breaks the FMI standard: The variable name \"r_state\"" in out
    assert out.count("  r_state ") == 2
    assert main(["info", "--strict", str(fmu)]) == 1


def test_fmi_1_0_fmus_in_an_osp_configuration_as_libcosim_runs_them(lab):
    """FMI 1.0 and FMI 2.0 FMUs in one OspSystemStructure.xml: our master and libcosim,
    step by step."""
    pytest.importorskip("libcosimpy")
    from auv_fmi.runners.libcosim import run_libcosim

    folder = lab / "osp"
    folder.mkdir(exist_ok=True)
    links = [("a", "r_state", "b", "r_in"), ("b", "r_out", "c", "r_in"),
             ("c", "r_state", "a", "r_in")]
    config = folder / "OspSystemStructure.xml"
    config.write_text(
        '<?xml version="1.0" encoding="utf-8"?>\n<OspSystemStructure xmlns='
        '"http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
        "<BaseStepSize>0.01</BaseStepSize><Algorithm>fixedStep</Algorithm><Simulators>"
        '<Simulator name="a" source="../AllTypes1.fmu"><InitialValues>'
        '<InitialValue variable="r_state"><Real value="1"/></InitialValue>'
        '<InitialValue variable="r_param"><Real value="-0.5"/></InitialValue>'
        "</InitialValues></Simulator>"
        '<Simulator name="b" source="../AllTypes.fmu"/>'
        '<Simulator name="c" source="../AllTypes1.fmu"/></Simulators><Connections>'
        + "".join(f'<VariableConnection><Variable simulator="{a}" name="{x}"/>'
                  f'<Variable simulator="{b}" name="{y}"/></VariableConnection>'
                  for a, x, b, y in links) + "</Connections></OspSystemStructure>")
    record = ["a.r_out", "a.r_state", "b.r_out", "c.r_state"]
    ours = simulate(config, stop_time=1.0, algorithm="jacobi", record=record)
    theirs = run_libcosim(config, 1.0, 0.01, record)
    for name in record:
        assert np.max(np.abs(ours[name][1:] - theirs[name][1:])) <= 1e-12, name
    assert ours["c.r_state"][-1] != 0.0
