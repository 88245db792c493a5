"""``auv-fmi run --in-process``: the system file's components as their Python slaves in
this process, no FMI. It honours every option the co-simulation has and gives its results
bit for bit; what it cannot run is refused (exit 2) with a message naming it."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from auv_fmi.packaging.build import ROOT
from auv_fmi.running.in_process import InProcessError
from auv_fmi.running.in_process import simulate as in_process
from master import simulate
from master.errors import SystemFileError
from master.results import read_csv
from tests.fmu_tools import auv_fmi


@pytest.fixture(scope="module")
def systems(paper_ssd):
    folder = paper_ssd.parent
    for name in ("paper_lospid.ssd", "paper_cplant.ssd"):
        shutil.copy(ROOT / "systems" / name, folder / name)
    return folder


def same(a, b) -> None:
    assert a.names == b.names
    for name in ["time", *a.names]:
        assert np.array_equal(a[name], b[name]), name


@pytest.mark.parametrize(("system", "algorithm"), [("paper.ssd", "gauss-seidel"),
                                                   ("paper.ssd", "jacobi"),
                                                   ("paper_lospid.ssd", "gauss-seidel")])
def test_in_process_equals_the_co_simulation_bit_for_bit(systems, system, algorithm):
    ssd = systems / system
    values = {"plant.m_u": 250.0, "plant.delta_u": 8.0}
    same(in_process(ssd, stop_time=20.0, algorithm=algorithm, parameters=values),
         simulate(ssd, stop_time=20.0, algorithm=algorithm, parameters=values))


def test_every_option_is_honoured(systems, tmp_path):
    ssd = systems / "paper.ssd"
    options = dict(stop_time=5.0, step=0.02, parameter_files=[systems / "bluerov2.ssv"],
                   parameters={"controller.k_rho": 0.5}, record=["plant.x", "controller.tau_u"],
                   output_interval=0.1, order=["controller", "plant", "reference"])
    ours = in_process(ssd, **options)
    same(ours, simulate(ssd, **options))
    assert ours.names == ["plant.x", "controller.tau_u"] and ours.time[1] == 0.1
    assert ours.info["parameters"]["plant.m_u"] == 17.0  # from bluerov2.ssv
    assert ours.info["parameters"]["controller.k_rho"] == 0.5
    assert ours.info["in_process"] is True


def test_the_command_line_gives_the_same_files(systems, tmp_path):
    ssd = str(systems / "paper_lospid.ssd")
    common = ["--stop-time", "3", "--param", "plant.m_u=250", "--out"]
    co = auv_fmi("run", ssd, *common, "co", cwd=tmp_path)
    ip = auv_fmi("run", ssd, "--in-process", *common, "ip", cwd=tmp_path)
    assert co.returncode == ip.returncode == 0, ip.stderr
    assert (tmp_path / "co" / "results.csv").read_bytes() == \
        (tmp_path / "ip" / "results.csv").read_bytes()
    info = json.loads((tmp_path / "ip" / "run.json").read_text())
    assert info["parameters"]["plant.m_u"] == 250.0
    assert info["parameters"]["controller.lookahead"] == 1.0  # LOS + PID's own, complete
    assert read_csv(tmp_path / "ip" / "results.csv")["time"][-1] == 3.0


def test_a_component_without_a_python_slave_is_refused(systems, tmp_path):
    with pytest.raises(InProcessError, match="component plant: its FMU \\(AUVPlantC\\) has no "
                                             "Python slave in this project"):
        in_process(systems / "paper_cplant.ssd", stop_time=1.0)
    done = auv_fmi("run", str(systems / "paper_cplant.ssd"), "--in-process", "--out", "out",
                   cwd=tmp_path)
    assert done.returncode == 2
    assert "no Python slave in this project to run in-process" in done.stderr
    assert not (tmp_path / "out").exists()  # a refused run leaves no folder


def test_errors_are_the_co_simulations(systems, tmp_path):
    with pytest.raises(SystemFileError, match=r"plant\.nope"):
        in_process(systems / "paper.ssd", parameters={"plant.nope": 1.0})
    args = [str(systems / "paper.ssd"), "--param", "plant.m_u=-1", "--stop-time", "1"]
    co = auv_fmi("run", *args, "--out", "co", cwd=tmp_path)
    ip = auv_fmi("run", *args, "--in-process", "--out", "ip", cwd=tmp_path)
    assert co.returncode == ip.returncode == 1
    message = ("component plant: fmi2ExitInitializationMode failed at t = 0 s with fmi2Error; "
               "the FMU said: AUVPlant 'plant': initialisation failed: parameter m_u = -1.0 "
               "must be > 0")
    assert message in co.stderr and message in ip.stderr
    assert co.stderr.count("must be > 0") == 1  # said once, not also by the FMU's log line


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_a_multi_rate_system_equals_the_co_simulation_bit_for_bit(paper_ssd, algorithm):
    """systems/realistic.ssd: the controller steps every 0.1 s, the others every 0.01 s
    (auv_fmi.running.engine keeps the master's multi-rate rules)."""
    ssd = paper_ssd.with_name("realistic.ssd")
    ours = in_process(ssd, stop_time=3.0, algorithm=algorithm)
    same(ours, simulate(ssd, stop_time=3.0, algorithm=algorithm))
    assert ours.info["component_steps"] == {"controller": 0.1}
