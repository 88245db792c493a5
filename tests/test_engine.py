"""auv_fmi.running.engine, the in-process engine's sampling rules, on blocks that log what
they see: Gauss-Seidel shows a step's outputs at once, Jacobi at the end of the step; a
component with its own step steps at its multiples over exactly [t_k, t_{k+n}]; rows
after every output interval; a progress callback returning False ends the run."""

from __future__ import annotations

import re

import pytest

from auv_fmi.running.engine import Timing, advance
from master.timing import communication_time


class Counter:
    """Outputs its step count; reads its source's shown count."""

    def __init__(self, name: str, log: list, source: Counter | None = None):
        self.name, self.log, self.source = name, log, source
        self.count = self.shown = 0
        self.seen = None

    def pull(self) -> None:
        self.seen = self.source.shown if self.source else None

    def step(self, t: float, h: float) -> None:
        self.count += 1
        self.log.append((self.name, t, h, self.seen))

    def publish(self) -> None:
        self.shown = self.count


def run(algorithm: str, every: int = 1, steps: int = 4, output_every: int = 1):
    log: list = []
    a = Counter("a", log)
    b = Counter("b", log, source=a)
    rows: list[float] = []
    advance([(a, every), (b, 1)], Timing(0.0, steps * 0.1, 0.1, steps, output_every),
            algorithm == "jacobi", rows.append)
    return log, rows


def test_gauss_seidel_shows_a_step_at_once_and_jacobi_at_the_step_end():
    gauss, _ = run("gauss-seidel")
    assert [seen for name, _, _, seen in gauss if name == "b"] == [1, 2, 3, 4]
    jacobi, _ = run("jacobi")
    assert [seen for name, _, _, seen in jacobi if name == "b"] == [0, 1, 2, 3]


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_a_component_with_its_own_step_steps_at_its_multiples(algorithm):
    log, _ = run(algorithm, every=3, steps=7)
    slow = [(t, h) for name, t, h, _ in log if name == "a"]
    times = [communication_time(k, 0.0, 0.1) for k in range(10)]
    assert slow == [(times[k], times[k + 3] - times[k]) for k in (0, 3, 6)]
    seen = [s for name, _, _, s in log if name == "b"]
    # Gauss-Seidel: a's new count right after its step; Jacobi: once t reaches its end
    expected = [1, 1, 1, 2, 2, 2, 3] if algorithm == "gauss-seidel" else [0, 0, 0, 1, 1, 1, 2]
    assert seen == expected


def test_every_step_ends_on_the_next_communication_point():
    log, rows = run("gauss-seidel", steps=30)
    for _, t, h, _ in log:
        assert t + h in rows
    assert rows == [communication_time(k, 0.0, 0.1) for k in range(1, 31)]


def test_rows_follow_the_output_interval_and_progress_can_end_the_run():
    _, rows = run("gauss-seidel", steps=6, output_every=2)
    assert rows == [communication_time(k, 0.0, 0.1) for k in (2, 4, 6)]
    log: list = []
    block = Counter("a", log)
    advance([(block, 1)], Timing(0.0, 1.0, 0.1, 10), False, lambda t: None,
            lambda t, start, stop: t < 0.35)
    assert block.count == 4


def test_a_wrong_connection_of_cores_names_the_component_and_the_variable():
    from auv_fmi.running.cores import ControllerBlock, PlantBlock, ReferenceBlock, run
    from auv_fmi.studies.systems import PAPER_ORDER
    from controller_fmu import ARCController
    from plant_fmu.core import AUVPlantModel
    from reference_fmu.core import Helix

    def blocks():
        return {"controller": ControllerBlock(ARCController()),
                "reference": ReferenceBlock(Helix()), "plant": PlantBlock(AUVPlantModel())}

    timing = Timing(0.0, 0.1, 0.01, 10)
    with pytest.raises(KeyError, match=re.escape("plant.x -> controller.x_true: controller "
                                                 "has no input x_true")):
        run(blocks(), [("plant", "x", "controller", "x_true")], PAPER_ORDER, timing, {})
    with pytest.raises(KeyError, match="plant has no output xx"):
        run(blocks(), [("plant", "xx", "controller", "x")], PAPER_ORDER, timing, {})
    with pytest.raises(KeyError, match="no component sensors"):
        run(blocks(), [("sensors", "x", "controller", "x")], PAPER_ORDER, timing, {})


def test_a_stop_time_off_the_step_grid_is_refused():
    assert Timing.over(300.0, 0.01).steps == 30000
    with pytest.raises(ValueError, match=re.escape("stop time 1.005 is not start time 0.0 "
                                                   "plus a whole number of steps 0.01")):
        Timing.over(1.005, 0.01)
