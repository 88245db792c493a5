"""Runner: one system, many runs, each FMU loaded once and its instances reset between
runs. A reused instance must give exactly what a fresh one gives, also after a failed run."""

from __future__ import annotations

import re

import numpy as np
import pytest

from master import Runner, simulate
from master.errors import SimulationError, SystemFileError
from tests.fmu_tools import system

A = {"plant.m_u": 250.0, "plant.delta_u": 15.0, "controller.k_rho": 1.2}
B = {"plant.m_u": 180.0, "plant.delta_v": 5.0}


def test_reused_instances_give_the_results_of_fresh_ones(paper_ssd):
    fresh_a = simulate(paper_ssd, stop_time=10.0, parameters=A)
    fresh_b = simulate(paper_ssd, stop_time=10.0, parameters=B)
    assert not np.array_equal(fresh_a.table, fresh_b.table)  # the sets do differ
    with Runner(paper_ssd, stop_time=10.0) as runner:
        runs = [runner.run(A), runner.run(B), runner.run(A), runner.run()]
        assert (runner.loads, runner.runs) == (1, 4)  # unpacked and loaded once
    assert np.array_equal(runs[0].table, fresh_a.table)  # bit for bit, every output
    assert np.array_equal(runs[1].table, fresh_b.table)  # after a run with other values
    assert np.array_equal(runs[2].table, fresh_a.table)
    assert np.array_equal(runs[3].table, simulate(paper_ssd, stop_time=10.0).table)
    assert runs[1].info["parameters"]["plant.m_u"] == 180.0
    assert runs[1].info["parameters"]["controller.k_rho"] == 1.5  # A's value did not stay


def test_an_instance_that_failed_with_an_error_is_reset_and_reused(lab):
    ssd = system(lab, "runner_error", {"a": "FirstOrder.fmu", "f": "Faults.fmu"},
                 [("a", "y", "f", "u")])
    with Runner(ssd) as runner:
        with pytest.raises(SimulationError, match=re.escape(
                "component f: fmi2DoStep failed at t = 0.05 s with fmi2Error")):
            runner.run({"f.mode": 2, "f.fail_at": 0.05})
        after = runner.run()
        assert runner.loads == 1
    assert np.array_equal(after.table, simulate(ssd).table)
    assert after["f.y"][-1] == pytest.approx(1.0)


def test_a_dead_instance_is_never_called_again_the_next_run_loads_afresh(lab):
    ssd = system(lab, "runner_fatal", {"a": "FirstOrder.fmu", "x": "Fatal.fmu"})
    with Runner(ssd) as runner:
        with pytest.raises(SimulationError, match="with fmi2Fatal"):
            runner.run({"x.fail_at": 0.05})
        dead = runner.simulation.slaves["x"]
        assert not dead.alive
        after = runner.run()
        assert runner.loads == 2 and runner.simulation.slaves["x"] is not dead
    assert np.array_equal(after.table, simulate(ssd).table)


def test_a_wrong_parameter_name_fails_that_run_only(lab):
    ssd = system(lab, "runner_names", {"a": "FirstOrder.fmu"})
    with Runner(ssd) as runner:
        with pytest.raises(SystemFileError, match=re.escape(
                "parameter a.nope: component a has no variable 'nope'")):
            runner.run({"a.nope": 1.0})
        assert runner.run()["a.y"].size == 101
