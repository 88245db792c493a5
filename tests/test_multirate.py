"""Components with their own communication step (multi-rate): a component steps only at
its own communication points, its outputs hold in between, its inputs are read at its
communication points; Jacobi and Gauss-Seidel as docs/master.md says; an FMU that cannot
handle variable steps gets a constant one; and libcosim's decimated fixed-step algorithm
gives the same results."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master import simulate
from master.errors import ConfigurationError
from tests.fmu_tools import auv_fmi, component, write_system

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("multirate")
    build_c_fmu("StepProbe", DATA / "stepprobe_c", folder)
    build_c_fmu("Stopper", DATA / "stopper_c", folder)
    return folder


def clocked(lab: Path, name: str, probe_step: float | None = None) -> Path:
    """src (Stopper: output t, the time it reached) drives probe.u."""
    ssd = write_system(lab, name, component("src", "Stopper.fmu", {"stop_at": ("Real", "99")})
                       + component("probe", "StepProbe.fmu"), [("src", "t", "probe", "u")],
                       stop=0.3)
    if probe_step is not None:  # the system file's own way to say it
        text = ssd.read_text().replace(
            'stepSize="0.01"/>', f'stepSize="0.01"><master:Component name="probe" '
                                  f'stepSize="{probe_step}"/></master:CoSimulation>')
        ssd.write_text(text)
    return ssd


def test_a_component_steps_only_at_its_own_points_jacobi(lab):
    results = simulate(clocked(lab, "jacobi"), algorithm="jacobi",
                       component_steps={"probe": 0.03})
    t, steps, seen, end = (results[n] for n in ("time", "probe.steps", "probe.u_seen",
                                                "probe.t_end"))
    assert steps[-1] == 10 and results["src.steps"][-1] == 30  # 0.3 s: 10 and 30 steps
    # inputs read at its communication points t_k, k = 0, 3, 6, ... (u_seen: the input
    # of its last step); its outputs hold until the end of its step, when they become
    # visible (Jacobi): the step from 0 shows at 0.03, the one from 0.03 at 0.06
    assert list(seen[1:7]) == [0.0, 0.0, 0.0, 0.0, 0.0, 0.03]
    assert list(end[1:7]) == [0.0, 0.0, 0.03, 0.03, 0.03, 0.06]
    np.testing.assert_allclose(end[3::3], t[3::3], rtol=0, atol=1e-15)  # t + 0.03, exactly H
    assert results.info["component_steps"] == {"probe": 0.03}


def test_gauss_seidel_shows_a_components_outputs_right_after_its_step(lab):
    ssd = clocked(lab, "gs", probe_step=0.03)  # from the system file this time
    results = simulate(ssd, algorithm="gauss-seidel")
    assert results.info["order"] == ["probe", "src"]  # the consumer first
    assert list(results["probe.u_seen"][1:7]) == [0.0, 0.0, 0.0, 0.03, 0.03, 0.03]
    assert list(results["probe.t_end"][1:7]) == [0.03, 0.03, 0.03, 0.06, 0.06, 0.06]
    assert results["probe.steps"][-1] == 10


def test_an_fmu_that_cannot_vary_its_step_gets_a_constant_one(lab):
    for steps in ({"probe": 0.03}, {}):
        results = simulate(clocked(lab, "constant"), component_steps=steps)
        h = steps.get("probe", 0.01)
        assert results["probe.h_min"][-1] == results["probe.h_max"][-1] == h  # exactly


def test_a_component_that_can_vary_its_step_gets_the_exact_grid(lab):
    results = simulate(clocked(lab, "grid"), algorithm="jacobi",
                       component_steps={"src": 0.03})
    # src ends each step exactly on the nanosecond grid (t_{k+3} - t_k)
    np.testing.assert_array_equal(results["src.t"][3::3], results.time[3::3])


@pytest.mark.parametrize(("step", "words"), [
    ("probe=0.015", "component probe: step 0.015 is not a whole multiple of the base step 0.01"),
    ("probe=0.07", "component probe: its step 0.07 does not fit the horizon [0.0, 0.3] a whole "
                   "number of times"),
    ("nobody=0.02", "has no component 'nobody'"),
    ("probe=-0.02", "component probe: step -0.02 is not a whole multiple"),
])
def test_bad_component_steps_are_refused(lab, tmp_path, step, words):
    done = auv_fmi("run", str(clocked(lab, "bad")), "--component-step", step, "--out", "o",
                   cwd=tmp_path)
    assert done.returncode == 1 and words in done.stderr, done.stderr
    with pytest.raises(ConfigurationError):
        name, value = step.split("=")
        simulate(clocked(lab, "bad"), component_steps={name: float(value)})


def test_the_command_line_sets_a_component_step(lab, tmp_path):
    done = auv_fmi("run", str(clocked(lab, "cli")), "--component-step", "probe=0.05",
                   "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    from master.results import read_csv

    assert read_csv(tmp_path / "o" / "results.csv")["probe.steps"][-1] == 6.0


@pytest.mark.skipif(importlib.util.find_spec("libcosimpy") is None,
                    reason="libcosimpy is not installed")
def test_libcosim_gives_the_same_multi_rate_jacobi_run(paper_ssd, tmp_path):
    from auv_fmi.runners.libcosim import run_libcosim, write_osp_config

    steps = {"controller": 0.02}
    osp = write_osp_config(paper_ssd, tmp_path / "OspSystemStructure.xml", 0.01, steps)
    record = ["plant.x", "plant.y", "plant.z", "controller.tau_u", "controller.tau_r"]
    theirs = run_libcosim(osp, 20.0, 0.01, record)
    ours = simulate(paper_ssd, stop_time=20.0, algorithm="jacobi", component_steps=steps,
                    record=record)
    single = simulate(paper_ssd, stop_time=20.0, algorithm="jacobi", record=record)
    for name in record:  # libcosim's first row is not observed
        assert np.array_equal(theirs[name][1:], ours[name][1:]), name
    assert np.abs(single["plant.x"] - ours["plant.x"]).max() > 1e-3  # the rates do differ
