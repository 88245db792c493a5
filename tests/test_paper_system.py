"""systems/paper.ssd through the master: equal to the in-process loop under
Gauss-Seidel, and the CLI's run, report and plot."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from auv_fmi.studies.closed_loop import Scenario
from auv_fmi.studies.closed_loop import simulate as in_process
from master import simulate

ROOT = Path(__file__).resolve().parent.parent


def test_gauss_seidel_equals_the_in_process_loop_at_every_step(paper_ssd):
    """100 s: the approach, the soft switch and 40 s of tracking (the 300 s figures:
    tests/test_closed_loop.py, on the C twins)."""
    cosim = simulate(paper_ssd, stop_time=100.0)
    assert cosim.info["order"] == ["controller", "reference", "plant"]
    truth = in_process(Scenario(stop_time=100.0))
    assert len(cosim.time) == len(truth["time"]) == 10001
    for name in ("plant.x", "plant.y", "plant.z"):
        assert np.abs(cosim[name] - truth[name]).max() <= 1e-9, name
    np.testing.assert_array_equal(cosim["controller.tau_u"], truth["controller.tau_u"])


BEFORE = json.loads((ROOT / "tests" / "data" / "paper_before_estimates.json").read_text())


def _last_row(results, names) -> dict[str, str]:
    return {name: repr(float(results[name][-1])) for name in names}


def test_without_the_estimate_inputs_the_controller_is_the_one_before_them(paper_ssd):
    """The paper's loop gives the bits it gave before the controller had the optional
    acceleration and force inputs (tests/data/paper_before_estimates.json, written by
    git 3083e26's code): the Python cores over 100 s in process, the C twins over 300 s
    through the co-simulation; and the in-process loop with those inputs fed (the plant's
    accelerations, arbitrary forces) but not switched on is the same to the bit."""
    python = in_process(Scenario(stop_time=100.0))
    assert _last_row(python, BEFORE["python_100s"]) == BEFORE["python_100s"]
    native = simulate(paper_ssd.with_name("paper_native.ssd"))
    assert _last_row(native, BEFORE["native_300s"]) == BEFORE["native_300s"]


def test_the_estimate_inputs_are_ignored_unless_switched_on():
    from controller_fmu import ARCController
    from reference_fmu.core import Helix

    helix = Helix()
    state = [0.3, -0.2, 0.1, 0.2, 0.6, 0.05, 0.02, 0.01]
    plain, fed = ARCController(), ARCController()
    for k in range(200):
        ref = helix.evaluate(0.01 * k)
        a = plain.step(0.01 * k, 0.01, state, ref)
        b = fed.step(0.01 * k, 0.01, state, ref, [0.3, -0.1, 0.05, 0.2, 40.0, -7.0, 3.0, 9.0])
        assert dict(a) == dict(b)
        state = [s + 0.001 * (i + 1) for i, s in enumerate(state)]


def test_jacobi_runs_with_one_more_sample_of_delay(paper_ssd):
    names = ["plant.x", "plant.tau_u", "controller.tau_u"]
    jacobi = simulate(paper_ssd, stop_time=20.0, algorithm="jacobi", record=names)
    gs = simulate(paper_ssd, stop_time=20.0, record=names)
    # the plant's input over [0, h]: the controller's first thrust under Gauss-Seidel,
    # its initial output (no sample yet: 0) under Jacobi
    assert gs["plant.tau_u"][1] == gs["controller.tau_u"][1] > 0.0
    assert jacobi["plant.tau_u"][1] == 0.0
    # and from then on the thrust computed one step earlier
    np.testing.assert_array_equal(jacobi["plant.tau_u"][2:], jacobi["controller.tau_u"][1:-1])
    assert abs(jacobi["plant.x"][-1] - gs["plant.x"][-1]) > 1e-6


def run_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    command = [str(Path(sys.executable).with_name("auv-fmi")), *args]
    return subprocess.run(command, cwd=cwd, capture_output=True, text=True)


def test_cli_run_report_plot(paper_ssd):
    root = paper_ssd.parent.parent
    done = run_cli("run", "systems/paper.ssd", "--stop-time", "80", "--out", "out", cwd=root)
    assert done.returncode == 0, done.stderr
    assert "gauss-seidel, order controller -> reference -> plant" in done.stdout
    assert "horizontal error over [60, 80] s" in done.stdout
    metrics = json.loads((root / "out" / "metrics.json").read_text())
    assert metrics["horizontal_max"] < 0.01 and metrics["true_sigma_u"] == 10.0
    plotted = run_cli("plot", "out", cwd=root)
    assert plotted.returncode == 0, plotted.stderr
    for name in ("fig2_path3d", "fig3_errors", "fig4_estimates", "thrusts"):
        png = root / "out" / f"{name}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_parameters_file_and_param(paper_ssd):
    root = paper_ssd.parent.parent
    done = run_cli("run", "systems/paper.ssd", "--stop-time", "1", "--parameters",
                   "systems/bluerov2.ssv", "--param", "plant.sigma_u=3", "--out", "blue",
                   cwd=root)
    assert done.returncode == 0, done.stderr
    info = json.loads((root / "blue" / "run.json").read_text())
    assert info["parameters"]["plant.m_u"] == 17.0
    assert info["parameters"]["controller.k_uu"] == 18.18
    assert info["parameters"]["plant.sigma_u"] == 3.0


@pytest.mark.parametrize(("args", "words"), [
    (["run", "systems/missing.ssd"], "system file systems/missing.ssd does not exist"),
    (["run", "systems/paper.ssd", "--param", "plant.nope=1"],
     "parameter plant.nope: component plant has no variable 'nope'"),
    (["run", "systems/paper.ssd", "--step", "0.007"], "does not fit the horizon"),
    (["report", "nowhere"], "nowhere/results.csv does not exist"),
])
def test_cli_errors_are_clear(paper_ssd, args, words):
    done = run_cli(*args, cwd=paper_ssd.parent.parent)
    assert done.returncode != 0
    assert words in done.stderr
    assert "Traceback" not in done.stderr


def test_the_in_process_loop_is_the_system_files(paper_ssd, tmp_path):
    """auv_fmi.studies.closed_loop runs the connections and the order of
    systems/paper.ssd, as auv_fmi.studies.systems describes them."""
    from auv_fmi.studies.systems import PAPER_CONNECTIONS, PAPER_ORDER
    from master.ssp import read_system

    system = read_system(paper_ssd, tmp_path)
    links = {(c.start.component, c.start.variable, c.end.component, c.end.variable)
             for c in system.connections}
    assert links == set(PAPER_CONNECTIONS) and len(links) == len(PAPER_CONNECTIONS)
    assert tuple(simulate(paper_ssd, stop_time=0.1).info["order"]) == PAPER_ORDER
