"""Real-time runs (master.pacing): the pacing logic on a fake clock, independent of the
machine's speed; the master's runs with it (the Python loop and the C hot loop), the
system file's annotation, a slow step counted and named in run.json, and the errors."""

from __future__ import annotations

import json
import math

import pytest

from master import Runner
from master.errors import ConfigurationError, SystemFileError
from master.pacing import Pacer, check_factor, line
from tests.fmu_tools import auv_fmi, component, system, write_system


class FakeClock:
    """A wall clock that moves only when the code under test sleeps or a step works."""

    def __init__(self) -> None:
        self.now = 100.0
        self.slept: list[float] = []

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.slept.append(seconds)
        self.now += seconds


def paced_run(factor: float, work: list[float], h: float = 0.01) -> tuple[Pacer, FakeClock]:
    """Steps of ``h`` simulated seconds, step k taking ``work[k]`` wall seconds."""
    clock = FakeClock()
    pacer = Pacer(factor, clock, clock.sleep)
    pacer.start(0.0)
    for k, seconds in enumerate(work):
        clock.now += seconds
        pacer.pace((k + 1) * h)
    return pacer, clock


def test_fast_steps_are_held_to_the_wall_clock():
    pacer, clock = paced_run(1.0, [0.002] * 100)
    assert clock.now - 100.0 == pytest.approx(1.0, abs=1e-12)  # 100 steps of 0.01 s
    assert pacer.late == 0 and pacer.steps == 100
    assert all(s == pytest.approx(0.008) for s in clock.slept)
    summary = pacer.summary()
    assert summary["achieved"] == pytest.approx(1.0) and summary["late_steps"] == 0


def test_a_factor_of_ten_runs_ten_times_faster_than_the_wall_clock():
    pacer, clock = paced_run(10.0, [0.0001] * 300)
    assert clock.now - 100.0 == pytest.approx(0.3, abs=1e-12)  # 3 s simulated
    assert pacer.summary()["achieved"] == pytest.approx(10.0)


def test_a_slow_step_is_counted_not_slept_after_and_the_rest_keep_their_times():
    """Step 5 takes 0.05 s: it ends 0.04 s late; the next steps (0.002 s each) are due at
    their own times and catch up 0.008 s each, late four more times, then on time."""
    work = [0.002] * 20
    work[5] = 0.05
    pacer, clock = paced_run(1.0, work)
    assert pacer.late == 5
    assert pacer.largest == pytest.approx(0.04 + 0.002 - 0.002, abs=1e-12)
    assert [t for t, _ in pacer.named] == pytest.approx([0.06, 0.07, 0.08, 0.09, 0.10])
    assert [late for _, late in pacer.named] == pytest.approx([0.04, 0.032, 0.024, 0.016,
                                                               0.008])
    assert clock.now - 100.0 == pytest.approx(0.2, abs=1e-12)  # caught up: on time at the end
    assert "5 of 20 steps late, the largest by 40 ms, the first at t = 0.06 s" in line(
        pacer.summary())


def test_a_sleep_that_returns_early_is_slept_again():
    clock = FakeClock()
    naps = []

    def short_sleep(seconds: float) -> None:  # half of what was asked, as a signal would
        naps.append(seconds)
        clock.now += seconds / 2

    pacer = Pacer(1.0, clock, short_sleep)
    pacer.start(0.0)
    pacer.pace(0.01)
    assert clock.now >= 100.01 - 1e-6 and 1 < len(naps) < 30


@pytest.mark.parametrize("factor", [0.0, -1.0, math.inf, math.nan, "fast"])
def test_a_bad_factor_is_refused_with_its_value(factor):
    with pytest.raises(ConfigurationError, match="real-time factor"):
        check_factor(factor)


def test_a_real_time_run_of_the_native_loop_reports_its_pacing(paper_ssd):
    """In the C hot loop (paced after every step) and in the Python loop: every step paced,
    the summary in Results.info. (How fast is measured by make bench, not here.)"""
    native = paper_ssd.parent / "paper_native.ssd"
    with Runner(native, stop_time=0.3) as runner:
        paced = runner.run(real_time=10.0)
        assert runner.simulation.hot_loop
        fast = runner.run()
    info = paced.info["real_time"]
    assert info["factor"] == 10.0 and info["steps"] == 30
    assert set(info) >= {"achieved", "late_steps", "largest_lateness", "late", "wall_time"}
    assert "real_time" not in fast.info
    assert paced.table.tobytes() == fast.table.tobytes()  # pacing changes no result
    with Runner(native, stop_time=0.3) as runner:
        isolated = runner.run(real_time=10.0, isolate=True)
    assert isolated.info["real_time"]["steps"] == 30
    assert isolated.table.tobytes() == fast.table.tobytes()


def test_a_slow_step_is_counted_and_named_in_run_json(lab):
    """Faults mode 4 sleeps 0.2 s in its step from t = 0.05 s: at real time with 0.01 s
    steps that step ends at least 0.19 s late, whatever the machine."""
    faulty = component("f", "Faults.fmu", {"mode": ("Real", "4"), "fail_at": ("Real", "0.05")})
    ssd = write_system(lab, "slow_step", faulty, stop=0.1)
    done = auv_fmi("run", str(ssd), "--real-time", "--out", "slow_out", cwd=lab)
    assert done.returncode == 0, done.stderr
    info = json.loads((lab / "slow_out" / "run.json").read_text())["real_time"]
    assert info["late_steps"] >= 1 and info["largest_lateness"] >= 0.19
    assert info["late"][0]["time"] == pytest.approx(0.06)
    assert "steps late" in done.stdout and "the first at t = 0.06 s" in done.stdout


def test_the_system_file_can_ask_for_real_time(lab):
    ssd = system(lab, "asks", {"a": "FirstOrder.fmu"})
    text = ssd.read_text()
    assert 'stepSize="0.01"' in text
    ssd.write_text(text.replace('stepSize="0.01"', 'stepSize="0.01" realTimeFactor="20"'))
    with Runner(ssd, stop_time=0.2) as runner:
        asked = runner.run()
        off = runner.run(real_time=0)
    assert asked.info["real_time"]["factor"] == 20.0
    assert "real_time" not in off.info
    ssd.write_text(text.replace('stepSize="0.01"', 'stepSize="0.01" realTimeFactor="-2"'))
    with pytest.raises(SystemFileError, match=r"realTimeFactor -2\.0 must be a finite"):
        Runner(ssd)


def test_real_time_is_refused_in_process_and_for_a_bad_factor(lab):
    ssd = system(lab, "refused", {"a": "FirstOrder.fmu"})
    done = auv_fmi("run", str(ssd), "--real-time", "-1", "--out", "r1", cwd=lab)
    assert done.returncode == 2 and "must be a finite number >= 0" in done.stderr
    done = auv_fmi("run", "--in-process", "--real-time", "--out", "r2", cwd=lab)
    assert done.returncode == 2 and "drop --in-process" in done.stderr


def test_the_python_api_passes_real_time_on_to_the_pacer(paper_ssd, monkeypatch):
    """auv_fmi.simulate(real_time=...): the factor reaches the run's pacer, which paces
    every step (on a fake clock here, so the test does not depend on the machine)."""
    import auv_fmi
    import master.runner

    made: list[tuple[Pacer, FakeClock]] = []

    def fake_pacer(factor: float) -> Pacer:
        clock = FakeClock()
        made.append((Pacer(factor, clock, clock.sleep), clock))
        return made[-1][0]

    monkeypatch.setattr(master.runner, "Pacer", fake_pacer)
    table = auv_fmi.simulate(paper_ssd.with_name("paper_native.ssd"), stop_time=0.5,
                             real_time=25.0)
    assert len(table) == 51
    ((pacer, clock),) = made
    assert pacer.factor == 25.0 and pacer.steps == 50
    assert clock.now - 100.0 == pytest.approx(0.5 / 25.0, abs=1e-9)  # slept to 0.02 s
    made.clear()
    auv_fmi.simulate(paper_ssd.with_name("paper_native.ssd"), stop_time=0.1)
    assert made == []  # no pacing asked, none in the file
