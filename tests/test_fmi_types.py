"""The master with FMUs from other tools: every FMI 2.0 type end to end (bindings,
--param, connections, results), the start values FMI 2.0 lets a master set, min/max,
declared connector types, and an FMU that ends the simulation itself. The FMUs are the
project's own C test FMUs (tests/data/alltypes_c, tests/data/stopper_c)."""

from __future__ import annotations

import json
from pathlib import Path

import fmpy
import numpy as np
import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master import simulate
from master.errors import SimulationError, SystemFileError
from master.results import read_csv
from tests.fmu_tools import auv_fmi, component, write_system

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")

#: the AllTypes output that drives each input of the next instance
CHAIN = [("r_out", "r_in"), ("i_out", "i_in"), ("e_out", "e_in"), ("b_out", "b_in"),
         ("s_out", "s_in")]


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("types")
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    build_c_fmu("Stopper", DATA / "stopper_c", folder)
    return folder


# -- every type: bindings, connections, recorded results ---------------------------------

def test_every_type_through_bindings_and_connections(lab, tmp_path):
    values = {"r_param": ("Real", "2.5"), "r_in": ("Real", "4"), "i_param": ("Integer", "7"),
              "i_in": ("Integer", "5"), "e_in": ("Enumeration", "Fast"),
              "b_param": ("Boolean", "true"), "s_param": ("String", 'say "hi", then go'),
              "s_in": ("String", "é")}
    ssd = write_system(lab, "chain", component("a", "AllTypes.fmu", values) +
                       component("b", "AllTypes.fmu", {"s_param": ("String", "b")}),
                       [("a", out, "b", inp) for out, inp in CHAIN])
    results = simulate(ssd, results_file=tmp_path / "results.csv",
                       record=["a.r_out", "a.i_out", "a.e_out", "a.b_out", "a.s_out",
                               "b.r_out", "b.i_out", "b.e_out", "b.b_out", "b.s_out",
                               "b.s_in"])
    first, last = {k: results[k][0] for k in results}, {k: results[k][-1] for k in results}
    assert last["a.r_out"] == 10.0 and last["b.r_out"] == 1.5 * 10.0
    assert last["a.i_out"] == 12 and last["b.i_out"] == 3 + 12
    assert last["a.e_out"] == 3 and last["b.e_out"] == 3  # Fast, through the connection
    assert bool(last["a.b_out"]) is True and bool(last["b.b_out"]) is True
    assert last["a.s_out"] == 'say "hi", then go:é'
    assert last["b.s_out"] == 'b:say "hi", then go:é'
    # at t0 both FMUs computed their outputs when they left initialisation, b before it
    # had a's (which a computes only then): b's input holds it from the first step on
    assert first["b.s_in"] == last["b.s_in"] == 'say "hi", then go:é'
    assert first["b.s_out"] == "b:" and results["b.s_out"][1] == last["b.s_out"]
    assert results.table.dtype["a.i_out"] == np.int32
    assert results.table.dtype["a.b_out"] == np.bool_
    assert results.table.dtype["a.s_out"].kind == "O"
    # results.csv: Strings quoted (quotes doubled), read back as str
    text = (tmp_path / "results.csv").read_text(encoding="utf-8")
    assert '"b:say ""hi"", then go:é"' in text
    back = read_csv(tmp_path / "results.csv")
    assert list(back["b.s_out"]) == list(results["b.s_out"])
    np.testing.assert_array_equal(back["a.r_out"], results["a.r_out"])
    np.testing.assert_array_equal(back["a.i_out"], results["a.i_out"])
    assert results.info["parameters"]["a.s_in"] == "é"  # an input the run set


def test_every_type_from_the_command_line(lab, tmp_path):
    ssd = write_system(lab, "cli", component("a", "AllTypes.fmu"))
    done = auv_fmi("run", str(ssd), "--param", "a.s_param=hello, world", "--param",
                   "a.s_in=42", "--param", "a.i_in=2", "--param", "a.e_param=Off",
                   "--param", "a.b_in=true", "--param", "a.r_in=0.5", "--out", "out",
                   cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    back = read_csv(tmp_path / "out" / "results.csv")
    assert back["a.s_out"][-1] == "hello, world:42"  # "42" stays a String
    assert back["a.i_out"][-1] == 5.0 and back["a.b_out"][-1] == 1.0
    assert back["a.r_out"][-1] == 0.75
    info = json.loads((tmp_path / "out" / "run.json").read_text())
    assert info["parameters"]["a.s_in"] == "42"  # inputs set with --param are listed
    assert info["parameters"]["a.r_in"] == 0.5 and info["parameters"]["a.b_in"] is True
    assert info["parameters"]["a.e_param"] == 1 and info["parameters"]["a.i_param"] == 3


def test_every_type_from_an_ssv_file(lab, tmp_path):
    ssv = tmp_path / "values.ssv"
    ssv.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
        ' version="1.0" name="v"><ssv:Parameters>'
        '<ssv:Parameter name="a.r_param"><ssv:Real value="-2"/></ssv:Parameter>'
        '<ssv:Parameter name="a.i_param"><ssv:Integer value="40"/></ssv:Parameter>'
        '<ssv:Parameter name="a.e_in"><ssv:Enumeration value="Slow"/></ssv:Parameter>'
        '<ssv:Parameter name="a.b_in"><ssv:Boolean value="true"/></ssv:Parameter>'
        '<ssv:Parameter name="a.s_param"><ssv:String value="from ssv"/></ssv:Parameter>'
        '<ssv:Parameter name="a.r_in"><ssv:Real value="1"/></ssv:Parameter>'
        '</ssv:Parameters></ssv:ParameterSet>\n')
    ssd = write_system(lab, "ssv", component("a", "AllTypes.fmu"))
    results = simulate(ssd, parameter_files=[ssv])
    assert results["a.r_out"][-1] == -2.0 and results["a.i_out"][-1] == 40
    assert results["a.e_out"][-1] == 2 and bool(results["a.b_out"][-1])
    assert results["a.s_out"][-1] == "from ssv:"


# -- start values: what FMI 2.0 lets a master set before initialisation -------------------

def test_an_output_with_initial_exact_can_be_set(lab):
    ssd = write_system(lab, "exact", component("a", "AllTypes.fmu"), stop=0.1)
    results = simulate(ssd, parameters={"a.r_state": 10.0, "a.r_in": 2.0})
    np.testing.assert_allclose(results["a.r_state"], 10.0 + 2.0 * results.time, atol=1e-12)


@pytest.mark.parametrize(("name", "reason"), [
    ("r_out", 'it is output with initial="calculated": the FMU computes it during '
              "initialisation"),
    ("r_calc", 'it is calculatedParameter with initial="calculated"'),
    ("r_const", "it is constant: its value is fixed by the FMU"),
])
def test_what_cannot_be_set_is_refused_with_the_reason(lab, name, reason):
    ssd = write_system(lab, "refused", component("a", "AllTypes.fmu"))
    with pytest.raises(SystemFileError) as error:
        simulate(ssd, parameters={f"a.{name}": 1.0})
    assert f"a.{name}: cannot be set: {reason}" in str(error.value)
    assert 'FMI 2.0 lets a master set, before initialisation, only inputs' in str(error.value)


@pytest.mark.parametrize(("value", "words"), [
    ("a.r_param=20", "a.r_param: value 20.0 is above the variable's maximum 10"),
    ("a.r_param=-10.5", "a.r_param: value -10.5 is below the variable's minimum -10"),
    ("a.i_param=-1", "a.i_param: value -1 is below the variable's minimum 0"),
    ("a.i_param=2.5", "a.i_param: value '2.5' is not an integer (the variable is Integer)"),
    ("a.i_param=3000000000", "a.i_param: value 3000000000 is outside the range "
                             "[-2147483648, 2147483647] of an Integer"),
    ("a.e_param=7", "a.e_param: value 7 is not an item of Mode (Off=1, Slow=2, Fast=3)"),
    ("a.e_param=Medium", "a.e_param: value 'Medium' is not an item name or number"),
    ("a.b_param=yes", "a.b_param: value 'yes' is not true, false, 1 or 0"),
    ("a.r_param=nan", "a.r_param: value nan is not a number"),
])
def test_values_are_checked_against_type_and_bounds(lab, tmp_path, value, words):
    ssd = write_system(lab, "bounds", component("a", "AllTypes.fmu"))
    done = auv_fmi("run", str(ssd), "--param", value, "--out", "out", cwd=tmp_path)
    assert done.returncode == 1
    assert words in done.stderr
    assert "Traceback" not in done.stderr


def test_a_binding_in_the_system_file_is_checked_against_bounds(lab):
    ssd = write_system(lab, "bound_ssd", component("a", "AllTypes.fmu",
                                                   {"r_param": ("Real", "0.3e2")}))
    with pytest.raises(SystemFileError, match=r"bound_ssd.ssd: a.r_param: value 30.0 is above "
                                              r"the variable's maximum 10"):
        simulate(ssd)


# -- declared connector types ---------------------------------------------------------------

@pytest.mark.parametrize(("connector", "words"), [
    ('<ssd:Connector name="i_in" kind="input"><ssc:Real/></ssd:Connector>',
     "connector 'i_in' is declared Real in the system file, but the FMU's variable is "
     "Integer"),
    ('<ssd:Connector name="r_out" kind="input"><ssc:Real/></ssd:Connector>',
     "connector 'r_out' is declared kind='input' in the system file, but the FMU's "
     "variable is output"),
    ('<ssd:Connector name="nothing" kind="input"><ssc:Real/></ssd:Connector>',
     "connector 'nothing': the FMU has no variable of that name"),
])
def test_declared_connectors_are_checked(lab, connector, words):
    ssd = write_system(lab, "connectors", component("a", "AllTypes.fmu", connectors=connector))
    with pytest.raises(SystemFileError) as error:
        simulate(ssd)
    assert f"component a: {words}" in str(error.value)


def test_correct_connectors_of_every_type_are_accepted(lab):
    connectors = "".join(f'<ssd:Connector name="{p}_{d}" kind="{k}"><ssc:{t}/></ssd:Connector>'
                         for p, t in (("r", "Real"), ("i", "Integer"),
                                      ("e", 'Enumeration name="Mode"'), ("b", "Boolean"),
                                      ("s", "String"))
                         for d, k in (("in", "input"), ("out", "output"), ("param", "parameter")))
    ssd = write_system(lab, "good_connectors",
                       component("a", "AllTypes.fmu", connectors=connectors))
    assert simulate(ssd)["a.r_out"][-1] == 0.0


# -- an FMU that ends the simulation itself -------------------------------------------------

def test_an_fmu_that_ends_the_simulation_ends_the_run_like_fmpy(lab, tmp_path):
    fmu = str(lab / "Stopper.fmu")
    theirs = fmpy.simulate_fmu(fmu, stop_time=1.0, step_size=0.01, output_interval=0.01,
                               start_values={"stop_at": 0.5})
    ssd = write_system(lab, "stopper", component("s", "Stopper.fmu"), stop=1.0)
    ours = simulate(ssd, parameters={"s.stop_at": 0.5})
    assert ours.time[-1] == theirs["time"][-1] == 0.5  # the last row is kept
    # fmpy accumulates t += h (0.35000000000000003); the master counts in nanoseconds
    np.testing.assert_allclose(ours.time, theirs["time"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(ours["s.t"], theirs["t"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(ours["s.steps"], theirs["steps"])
    assert ours.info["ended_by"] == {"component": "s", "time": 0.5}
    done = auv_fmi("run", str(ssd), "--param", "s.stop_at=0.5", "--out", "out", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert ("component s ended the simulation itself at t = 0.5 s (fmi2Terminated); the "
            "results stop there") in done.stdout
    assert json.loads((tmp_path / "out" / "run.json").read_text())["ended_by"]["time"] == 0.5
    assert read_csv(tmp_path / "out" / "results.csv")["time"][-1] == 0.5


def test_an_fmu_that_ends_inside_a_step_gives_a_last_row_at_its_time(lab):
    ssd = write_system(lab, "stopper_inside", component("s", "Stopper.fmu"), stop=1.0)
    results = simulate(ssd, parameters={"s.stop_at": 0.255})
    assert results.time[-2] == 0.25 and results.time[-1] == 0.255
    assert results["s.t"][-1] == 0.255


def test_a_discard_without_termination_stays_an_error(lab):
    ssd = write_system(lab, "discard", component("s", "Stopper.fmu"), stop=1.0)
    with pytest.raises(SimulationError, match=r"component s: fmi2DoStep failed at t = 0.49 s "
                                              r"with fmi2Discard"):
        simulate(ssd, parameters={"s.stop_at": 0.5, "s.discard_only": True})
