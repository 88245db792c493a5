"""master.hotloop: the macro steps in C give the same bits as the Python loop (the
reference) on every system that qualifies, both algorithms, multi-rate and an FMU that
cannot vary its step, connections with a linear transformation, sums, Integer,
Enumeration and Boolean connections, an FMU that ends the simulation, FMI 3.0 FMUs
(alone and beside FMI 2.0 ones); a failed step, a NaN output and Ctrl-C end the run with
the messages of the Python loop; and what does not qualify falls back to the Python
loop."""

from __future__ import annotations

from pathlib import Path

import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master import Runner, hotloop
from master.errors import Interrupted, SimulationError
from master.recorder import Recorder
from master.slaves import Slave
from tests.fmu_tools import component, write_system
from tests.test_multirate import clocked
from tests.test_osp import RECORD, SUM_SYSTEM, osp

pytestmark = pytest.mark.skipif(not have_c_toolchain() or hotloop.library() is None,
                                reason="no C compiler (gcc, cmake)")
DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("hotloop")
    for name, source in (("Crasher", "crasher_c"), ("Integrator", "integrator_c"),
                         ("Stopper", "stopper_c"), ("AllTypes", "alltypes_c"),
                         ("StepProbe", "stepprobe_c"), ("AllTypes3", "alltypes3_c")):
        build_c_fmu(name, DATA / source, folder)
    return folder


def both(ssd: Path, monkeypatch, csv: Path | None = None, **options):
    """(C loop, Python loop) results of the same run (``options`` for master.Runner);
    each asserts which loop ran; an error is returned instead of raised."""
    out = []
    for on in (True, False):
        monkeypatch.setattr(hotloop, "ENABLED", on)
        with Runner(ssd, **options) as runner:
            try:
                results = runner.run(None, csv.with_suffix(f".{on}.csv") if csv else None)
            except (SimulationError, Interrupted) as error:
                results = error
            assert runner.simulation.hot_loop is on, ssd
        out.append(results)
    return out


def _transformed(lab: Path) -> Path:
    """crasher.level -> a.drive through level * 2 + 0.5, a.level -> b.drive."""
    parts = (component("crasher", "Crasher.fmu", {"gain": ("Real", "1.2")}) +
             component("a", "Integrator.fmu", {"gain": ("Real", "0.7")}) +
             component("b", "Integrator.fmu", {"gain": ("Real", "-1.3")}))
    ssd = write_system(lab, "transformed", parts, [("a", "level", "b", "drive")], stop=3.0)
    text = ssd.read_text().replace(
        "</ssd:Connections>",
        '<ssd:Connection startElement="crasher" startConnector="level" endElement="a" '
        'endConnector="drive"><ssc:LinearTransformation factor="2" offset="0.5"/>'
        "</ssd:Connection></ssd:Connections>")
    ssd.write_text(text)
    return ssd


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_the_native_paper_system_gives_the_same_bits(paper_ssd, monkeypatch, tmp_path,
                                                     algorithm):
    native = paper_ssd.with_name("paper_native.ssd")
    fast, slow = both(native, monkeypatch, tmp_path / "r.csv", algorithm=algorithm,
                      stop_time=60.0)
    assert len(fast.table) == 6001
    assert fast.table.tobytes() == slow.table.tobytes()
    assert (tmp_path / "r.True.csv").read_bytes() == (tmp_path / "r.False.csv").read_bytes()


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_transformations_and_sums_give_the_same_bits(lab, monkeypatch, tmp_path, algorithm):
    fast, slow = both(_transformed(lab), monkeypatch, tmp_path / "t.csv",
                      algorithm=algorithm, record=["crasher.level", "a.drive", "a.level",
                                                   "b.level", "b.drive"])
    assert fast.table.tobytes() == slow.table.tobytes()
    assert (tmp_path / "t.True.csv").read_bytes() == (tmp_path / "t.False.csv").read_bytes()
    # OSP's LinearTransformation and Sum (tests/test_osp.py's system, Real ports only)
    fast, slow = both(osp(lab, "sum", SUM_SYSTEM), monkeypatch, algorithm=algorithm,
                      stop_time=0.5, record=[*RECORD, "c.r_in", "d.r_in"])
    assert fast.table.tobytes() == slow.table.tobytes()
    assert len(set(fast["c.r_in"])) > 10  # the sum moves with its terms


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_multi_rate_and_a_fixed_step_fmu_give_the_same_bits(lab, monkeypatch, algorithm):
    """tests/test_multirate.py's system (StepProbe cannot vary its step) with the probe
    at 0.03 s and at the base step, and the transformed chain with a and b at their own
    steps."""
    for steps in ({"probe": 0.03}, {}):
        fast, slow = both(clocked(lab, "clocked"), monkeypatch, algorithm=algorithm,
                          component_steps=steps)
        assert fast.table.tobytes() == slow.table.tobytes(), steps
        assert fast["probe.h_min"][-1] == fast["probe.h_max"][-1] == \
            steps.get("probe", 0.01)
    fast, slow = both(_transformed(lab), monkeypatch, algorithm=algorithm,
                      component_steps={"a": 0.03, "b": 0.05})
    assert fast.table.tobytes() == slow.table.tobytes()


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_the_native_system_with_the_fmi3_plant_gives_the_same_bits(paper_ssd, monkeypatch,
                                                                   tmp_path, algorithm):
    """systems/paper_native.ssd with AUVPlantC3 (FMI 3.0) for AUVPlantC: fmi3DoStep and
    fmi3Get/SetFloat64 from C, beside the FMI 2.0 controller and reference; the plant's
    positions are the FMI 2.0 plant's."""
    native = paper_ssd.with_name("paper_native.ssd")
    ssd = paper_ssd.with_name("paper_native_c3.ssd")
    ssd.write_text(native.read_text().replace("AUVPlantC.fmu", "AUVPlantC3.fmu"))
    fast, slow = both(ssd, monkeypatch, tmp_path / "r.csv", algorithm=algorithm,
                      stop_time=30.0)
    assert len(fast.table) == 3001
    assert fast.table.tobytes() == slow.table.tobytes()
    assert (tmp_path / "r.True.csv").read_bytes() == (tmp_path / "r.False.csv").read_bytes()
    with Runner(native, algorithm=algorithm, stop_time=30.0) as runner:
        fmi2 = runner.run()
    for name in ("plant.x", "plant.y", "plant.z"):
        assert abs(fast[name] - fmi2[name]).max() <= 1e-9, name


def _fmi3_chain(lab: Path, name: str, **at: float) -> Path:
    """AllTypes (FMI 2.0) -> AllTypes3 (FMI 3.0) -> AllTypes3: Real to Float64, Float64
    and Int32 between the FMI 3.0 ones; ``at``: the last one's stop_at, fail_at,
    event_at, nan_at (tests/data/alltypes3_c)."""
    last = {key: ("Real", repr(value)) for key, value in at.items()}
    return write_system(lab, name, component("a", "AllTypes.fmu", {"r_in": ("Real", "3")}) +
                        component("b", "AllTypes3.fmu") + component("c", "AllTypes3.fmu", last),
                        [("a", "r_out", "b", "float64_in"), ("b", "float64_out", "c",
                                                              "float64_in"),
                         ("b", "int32_out", "c", "int32_in")], stop=0.9)


FMI3_RECORD = ["a.r_out", "b.float64_out", "b.int32_out", "c.float64_in", "c.float64_out",
               "c.int32_out"]


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_fmi3_fmus_beside_fmi2_ones_multi_rate_and_ending(lab, monkeypatch, algorithm):
    for steps in ({}, {"b": 0.03, "c": 0.05}):
        fast, slow = both(_fmi3_chain(lab, "chain3"), monkeypatch, algorithm=algorithm,
                          component_steps=steps, record=FMI3_RECORD)
        assert fast.table.tobytes() == slow.table.tobytes(), steps
        assert fast["c.int32_out"][-1] == 7 + 7 and fast["c.float64_out"][-1] == 2.0 + 2.0 + \
            fast["a.r_out"][-1]
    fast, slow = both(_fmi3_chain(lab, "ends3", stop_at=0.255), monkeypatch,
                      algorithm=algorithm, record=FMI3_RECORD)
    assert fast.table.tobytes() == slow.table.tobytes()
    assert fast.info["ended_by"] == slow.info["ended_by"] == {"component": "c",
                                                              "time": 0.255}
    assert fast.time[-1] == 0.255


@pytest.mark.parametrize(("at", "words"), [
    ({"fail_at": 0.25}, "component c: fmi3DoStep failed at t = 0.24 s with fmi3Error"),
    ({"event_at": 0.25}, "component c: fmi3DoStep at t = 0.24 s asked for event handling"),
    ({"nan_at": 0.25}, "component c: output float64_out = nan at t = 0.25 s is not finite"),
])
def test_an_fmi3_failure_gives_the_python_loop_s_error(lab, monkeypatch, at, words):
    fast, slow = both(_fmi3_chain(lab, f"fails3_{next(iter(at))}", **at), monkeypatch,
                      record=FMI3_RECORD)
    assert isinstance(fast, SimulationError) and str(fast) == str(slow), (fast, slow)
    assert words in str(fast)


def test_an_fmi3_type_the_c_loop_does_not_pass_runs_in_python(lab, monkeypatch):
    ssd = write_system(lab, "float32", component("a", "AllTypes3.fmu") +
                       component("b", "AllTypes3.fmu"), [("a", "float32_out", "b",
                                                          "float32_in")], stop=0.05)
    monkeypatch.setattr(hotloop, "ENABLED", True)
    with Runner(ssd, record=["b.float32_out"]) as runner:
        runner.run()
        assert not runner.simulation.hot_loop
        from master.fmi3 import Slave3

        assert hotloop.why_not(runner.simulation, None, (Slave, Slave3)) == \
            "component a has outputs of a type the C loop does not pass"


def test_integer_enumeration_and_boolean_connections(lab, monkeypatch, tmp_path):
    values = {"r_in": ("Real", "4"), "i_in": ("Integer", "5"), "i_param": ("Integer", "7"),
              "e_in": ("Enumeration", "Fast"), "b_param": ("Boolean", "true")}
    ssd = write_system(lab, "ints", component("a", "AllTypes.fmu", values) +
                       component("b", "AllTypes.fmu"),
                       [("a", out, "b", inp) for out, inp in
                        (("r_out", "r_in"), ("i_out", "i_in"), ("e_out", "e_in"),
                         ("b_out", "b_in"))])
    fast, slow = both(ssd, monkeypatch, tmp_path / "i.csv",
                      record=["a.i_out", "b.i_out", "b.e_out", "b.b_out", "b.r_out"])
    assert fast.table.tobytes() == slow.table.tobytes()
    assert fast["b.i_out"][-1] == 3 + 12 and fast["b.e_out"][-1] == 3
    assert (tmp_path / "i.True.csv").read_bytes() == (tmp_path / "i.False.csv").read_bytes()


def test_an_fmu_that_ends_the_simulation(lab, monkeypatch):
    ssd = write_system(lab, "stops", component("s", "Stopper.fmu"), stop=10.0)
    fast, slow = both(ssd, monkeypatch)
    assert fast.table.tobytes() == slow.table.tobytes()
    assert fast.info["ended_by"] == slow.info["ended_by"]
    assert fast.info["ended_by"]["component"] == "s"


@pytest.mark.parametrize(("mode", "words"), [
    (6, "component crasher: fmi2DoStep failed at t = 0.25 s with fmi2Error"),
    (7, "component crasher: output level = nan at t = 0.26 s is not finite"),
])
def test_a_failed_step_and_a_nan_give_the_python_loop_s_error(lab, monkeypatch, tmp_path,
                                                              mode, words):
    ssd = write_system(lab, f"fails{mode}", component(
        "crasher", "Crasher.fmu", {"mode": ("Integer", str(mode)), "gain": ("Real", "2")}),
        stop=1.0)
    fast, slow = both(ssd, monkeypatch, tmp_path / "f.csv")
    assert isinstance(fast, SimulationError) and str(fast) == str(slow)
    assert str(fast).startswith(words)
    assert (fast.component, fast.time, fast.status) == (slow.component, slow.time,
                                                        slow.status)
    assert (tmp_path / "f.True.csv").read_bytes() == (tmp_path / "f.False.csv").read_bytes()
    assert len((tmp_path / "f.True.csv").read_text().splitlines()) > 20


def test_ctrl_c_stops_the_c_loop_after_its_chunk(lab, monkeypatch):
    monkeypatch.setattr(hotloop, "ENABLED", True)
    ssd = write_system(lab, "long", component("crasher", "Crasher.fmu"), stop=50.0)
    with Runner(ssd) as runner:
        simulation = runner._ready()
        recorder = Recorder([str(e) for e in runner.record], runner.settings.steps + 1,
                            kinds=simulation.record_kinds)
        simulation.initialize(recorder, runner.bindings)
        simulation.stop_requested = True  # as the SIGINT handler sets it
        with pytest.raises(Interrupted, match=f"interrupted at t = 10.24 s, after "
                                              f"{hotloop.CHUNK} of 5000 steps"):
            simulation.advance(recorder, 0, runner.settings.steps)
        assert simulation.hot_loop and recorder.count == hotloop.CHUNK + 1


def test_a_progress_callback_or_a_python_fmu_runs_in_python(lab, paper_ssd, monkeypatch):
    monkeypatch.setattr(hotloop, "ENABLED", True)
    with Runner(_transformed(lab), stop_time=0.05) as runner:
        runner.run(progress=lambda t, a, b: None)
        assert not runner.simulation.hot_loop
        assert hotloop.why_not(runner.simulation, print, (Slave,)) == \
            "a progress callback needs every step"
    with Runner(paper_ssd, stop_time=0.05) as runner:
        runner.run()
        assert not runner.simulation.hot_loop
        assert hotloop.why_not(runner.simulation, None, (Slave,)) == \
            "component reference is a Python FMU"


def test_every_system_in_systems_runs_in_c_or_says_why_not(paper_ssd, monkeypatch):
    """Each system of systems/ either runs in C with the Python loop's bits, or falls
    back to the Python loop; a new system is checked either way."""
    folder = paper_ssd.parent
    for name in ("paper_fmi3.ssd", "paper_lospid.ssd"):
        (folder / name).write_bytes((ROOT / "systems" / name).read_bytes())
    in_c, in_python = set(), set()
    monkeypatch.setattr(hotloop, "ENABLED", True)
    for ssd in sorted((ROOT / "systems").glob("*.ssd")):
        with Runner(folder / ssd.name, stop_time=0.5) as runner:
            runner.run()
            qualifies = runner.simulation.hot_loop
        if qualifies:
            fast, slow = both(folder / ssd.name, monkeypatch, stop_time=0.5)
            assert fast.table.tobytes() == slow.table.tobytes(), ssd.name
            monkeypatch.setattr(hotloop, "ENABLED", True)
        (in_c if qualifies else in_python).add(ssd.name)
    six_dof = {"bluerov2_6dof", "bluerov2_6dof_lospid", "bluerov2_6dof_wrench",
               "remus100_6dof"}
    assert in_c == {"paper_native.ssd", "paper_native_fmi3.ssd", "realistic_native.ssd",
                    "realistic_lospid_native.ssd", *(f"{n}_native.ssd" for n in six_dof)}
    assert in_python == {"paper.ssd", "paper_cplant.ssd", "paper_lospid.ssd",
                         "paper_fmi3.ssd", "paper_fmi3_python.ssd", "realistic.ssd",
                         "realistic_lospid.ssd",
                         *(f"{n}.ssd" for n in six_dof)}


def test_master_hot_loop_0_in_the_environment_turns_it_off():
    import os
    import subprocess
    import sys

    code = "from master import hotloop; print(hotloop.ENABLED)"
    for value, printed in (("0", "False"), ("1", "True")):
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env=os.environ | {"MASTER_HOT_LOOP": value}, cwd=ROOT,
                              check=True)
        assert done.stdout.strip() == printed
