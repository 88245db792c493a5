"""master.isolation: an FMU that crashes (SIGSEGV, abort(), exit(3), a stack overflow) or
hangs (in fmi2DoStep, in fmi2Instantiate) ends only its run: ``auv-fmi run`` exits 1 with
a message naming component, call, time and cause, results.csv keeps every row recorded
before; a sweep completes the other runs and names the crash in the affected rows.
tests/data/crasher_c fails once gain > 1.5 and level (= gain t) > 0.49."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from auv_fmi.studies.sweep import RunSettings, cluster, execute, ordered, plan
from auv_fmi.studies.sweep.sampling import parse_variation
from master import Runner, simulate
from master.errors import ConfigurationError
from master.isolation import FmuCrashError
from tests.fmu_tools import auv_fmi, component, final_values, write_system

pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="no C compiler (gcc, cmake)")
DATA = Path(__file__).parent / "data"
MODES = {1: "SIGSEGV", 2: "SIGABRT", 3: "exit(3)", 5: "SIGSEGV"}


@pytest.fixture(scope="module")
def crasher(tmp_path_factory):
    folder = tmp_path_factory.mktemp("crasher")
    build_c_fmu("Crasher", DATA / "crasher_c", folder)
    build_c_fmu("Integrator", DATA / "integrator_c", folder)
    return folder


def _system(folder, name: str, mode: int = 1, stop: float = 0.5):
    parts = component("crasher", "Crasher.fmu", {"mode": ("Integer", str(mode))}) + \
        component("integrator", "Integrator.fmu", {"gain": ("Real", "1.0")})
    return write_system(folder, name, parts, [("crasher", "level", "integrator", "drive")],
                        stop=stop)


@pytest.mark.parametrize("mode", sorted(MODES))
def test_a_crash_ends_the_run_with_the_rows_before_it(crasher, mode):
    ssd = _system(crasher, f"crash{mode}", mode)
    with pytest.raises(FmuCrashError) as caught:
        simulate(ssd, parameters={"crasher.gain": 2.0}, isolate=True)
    error = caught.value
    assert (error.component, error.function, error.how) == ("crasher", "fmi2DoStep",
                                                             MODES[mode])
    assert error.time == pytest.approx(0.25)
    assert "component crasher: " in str(error) and "fmi2DoStep at t = 0.25 s" in str(error)
    rows = error.results.table
    assert len(rows) == 26 and rows["time"][-1] == pytest.approx(0.25)
    assert error.results.info["ended_by"]["crash"] == MODES[mode]
    fine = simulate(ssd, parameters={"crasher.gain": 2.0}, stop_time=0.25)  # in process
    assert rows.tobytes() == fine.table.tobytes()


#: a process whose libraries' exit handlers crash, as a forked child's may (the CI run
#: that saw exit(3) reported as SIGSEGV): exit(3) must still be reported as exit(3)
EXIT_HANDLER_CRASHES = """
import ctypes, os, signal, sys
from master import simulate
from master.isolation import FmuCrashError
crash = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_void_p)(
    lambda status, _: os.kill(os.getpid(), signal.SIGSEGV))
ctypes.CDLL(None).on_exit(crash, None)
try:
    simulate(sys.argv[1], parameters={"crasher.gain": 2.0}, isolate=True)
except FmuCrashError as error:
    print(error.how, flush=True)
os._exit(0)  # not through the crashing handler
"""


def test_exit_in_an_fmu_is_reported_as_exit_despite_crashing_exit_handlers(crasher):
    ssd = _system(crasher, "exit_handlers", mode=3)
    done = subprocess.run([sys.executable, "-c", EXIT_HANDLER_CRASHES, str(ssd)],
                          capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout.strip()) == (0, "exit(3)"), done.stderr


def test_isolated_results_equal_in_process_ones_bit_for_bit(crasher, tmp_path):
    ssd = _system(crasher, "fine")
    with Runner(ssd) as runner:
        inside = runner.run({"crasher.gain": 1.2}, tmp_path / "a.csv")
        apart = runner.run({"crasher.gain": 1.2}, tmp_path / "b.csv", isolate=True)
        again = runner.run({"crasher.gain": 1.3}, isolate=True)
    assert inside.table.tobytes() == apart.table.tobytes()
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    assert again["crasher.level"][-1] == pytest.approx(1.3 * 0.5)


def test_a_call_time_out_kills_a_hung_fmu(crasher):
    ssd = _system(crasher, "hang", 4)
    with pytest.raises(FmuCrashError) as caught:
        simulate(ssd, parameters={"crasher.gain": 2.0}, isolate=True, call_timeout=1.0)
    assert "did not return from fmi2DoStep within 1 s at t = 0.25 s" in str(caught.value)
    assert len(caught.value.results.table) == 26


def test_a_hang_in_instantiate_and_the_run_time_out(crasher, tmp_path, monkeypatch):
    counter = tmp_path / "count"
    counter.write_text("1")  # odd: this instantiation hangs
    monkeypatch.setenv("CRASHER_HANG_FILE", str(counter))
    with pytest.raises(FmuCrashError) as caught:
        simulate(_system(crasher, "hang_instantiate"), isolate=True, timeout=1.5)
    assert str(caught.value) == ("the run did not finish within 1.5 s (component crasher "
                                 "was in fmi2Instantiate); the process running the FMUs was "
                                 "killed; no row was recorded")


def test_a_timeout_without_isolation_is_refused(crasher):
    with pytest.raises(ConfigurationError, match="isolated runs only"):
        simulate(_system(crasher, "refused"), timeout=1.0)


@pytest.mark.parametrize("mode", [1, 3])
def test_auv_fmi_run_exits_1_and_keeps_the_rows(crasher, mode):
    ssd = _system(crasher, f"cli{mode}", mode)
    done = auv_fmi("run", str(ssd), "--param", "crasher.gain=2.0", "--out", "out",
                   *(["--isolate"] if mode == 3 else []), cwd=crasher)  # the default, said
    assert done.returncode == 1
    csv = crasher / "out" / "results.csv"
    assert done.stderr.strip() == (
        "auv-fmi run: component crasher: "
        + ("the FMU crashed (SIGSEGV)" if mode == 1 else "the FMU ended the process with "
           "exit(3)") + f" in fmi2DoStep at t = 0.25 s; {csv.relative_to(crasher)} holds the "
        "26 rows up to t = 0.25 s")
    assert len(csv.read_text().splitlines()) == 27
    ended = json.loads((crasher / "out" / "run.json").read_text())["ended_by"]
    assert ended == {"crash": MODES[mode], "component": "crasher", "function": "fmi2DoStep",
                     "time": 0.25}


def test_auv_fmi_run_hang_with_call_timeout(crasher):
    done = auv_fmi("run", str(_system(crasher, "cli_hang", 4)), "--param", "crasher.gain=2.0",
                   "--call-timeout", "1", "--out", "hung", cwd=crasher)
    assert done.returncode == 1
    assert "did not return from fmi2DoStep within 1 s at t = 0.25 s" in done.stderr
    done = auv_fmi("run", str(_system(crasher, "cli_hang", 4)), "--no-isolate",
                   "--timeout", "1", cwd=crasher)
    assert done.returncode == 2 and "--timeout and --call-timeout need" in done.stderr
    done = auv_fmi("sweep", str(_system(crasher, "cli_hang", 4)), "--samples", "2",
                   "--no-isolate", "--call-timeout", "1", cwd=crasher)
    assert done.returncode == 2 and "--timeout and --call-timeout need" in done.stderr


@pytest.mark.parametrize("mode", [1, 2, 3, 4, 5])
def test_a_sweep_keeps_every_run_that_does_not_crash(crasher, mode):
    """6 runs, gain in [1, 2] with seed 5: 3 of them above 1.5 crash or hang. The call
    time-out is 3 s: with 1 s, a run at gain 1.38 was once reported crashed in a full
    suite from a fresh clone, the machine's two cores shared with a valgrind test and the
    two dask workers (its error is shown below now, should it happen again)."""
    ssd = _system(crasher, f"sweep{mode}", mode)
    sweep = plan([ssd], [parse_variation("crasher.gain=1:2")], 6, seed=5,
                 settings=RunSettings(call_timeout=3.0))
    with cluster(2, None) as client:
        rows = ordered(sweep, list(execute(sweep, client, final_values)))
    crashed = [r for r in rows if r["crasher.gain"] > 1.5]
    assert len(crashed) == 3 and len(rows) == 6
    for r in rows:
        if r in crashed:
            assert r["status"] == "crashed", r
            assert r["error"].startswith("component crasher: ")
            # level = gain t passes 0.49 in the step after t = 0.49 / gain
            at = float(r["error"].split("at t = ")[1].split(" s")[0])
            assert 0.49 / r["crasher.gain"] <= at <= 0.49 / r["crasher.gain"] + 0.01 + 1e-9
            assert "fmi2DoStep" in r["error"] and "dask" not in r["error"]
        else:
            assert r["status"] == "ok", r.get("error")
            assert r["final_crasher.level"] == pytest.approx(r["crasher.gain"] * 0.5)


def test_a_sweep_with_hangs_in_instantiate(crasher, tmp_path, monkeypatch):
    counter = tmp_path / "count"
    counter.write_text("0")  # every second instantiation hangs: 3 of 6 runs
    monkeypatch.setenv("CRASHER_HANG_FILE", str(counter))
    sweep = plan([_system(crasher, "sweep_instantiate")], [parse_variation(
        "crasher.gain=1:1.4")], 6, seed=5, settings=RunSettings(call_timeout=1.0))
    with cluster(2, None) as client:
        rows = ordered(sweep, list(execute(sweep, client, final_values)))
    assert sorted(r["status"] for r in rows) == ["crashed"] * 3 + ["ok"] * 3
    for r in rows:
        if r["status"] == "crashed":
            assert r["error"] == ("component crasher: did not return from fmi2Instantiate "
                                  "within 1 s; the process running the FMUs was killed")
