"""auv-fmi sweep on dask.distributed: the same numbers as auv-fmi run, one FMU load per
worker, failed runs recorded without stopping the sweep, an interrupted sweep keeps its
rows, and bad input is refused before any worker starts."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import time
from pathlib import Path

import pytest

from auv_fmi.studies.sweep import RunSettings, cluster, execute, ordered, plan
from auv_fmi.studies.sweep.report import read_runs
from auv_fmi.studies.sweep.sampling import parse_variation
from master import simulate
from tests.fmu_tools import AUV_FMI, auv_fmi, final_values, system

VARY = ["--vary", "plant.m_u=-30%:+30%", "--vary", "plant.delta_u=x0.5:x2",
        "--vary", "controller.k_rho=1:2"]


def same(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or a == b


def test_a_sweep_gives_what_auv_fmi_run_gives_one_by_one(paper_ssd, tmp_path):
    """On the native system (the sweep's plumbing is what is checked, at a tenth of the
    pythonfmu system's cost; pythonfmu systems are swept by
    test_systems_are_compared_on_the_same_parameter_sets, LOS + PID, and
    test_an_interrupted_sweep_keeps_the_runs_it_finished, the paper's)."""
    paper_ssd = paper_ssd.with_name("paper_native.ssd")
    done = auv_fmi("sweep", str(paper_ssd), "--samples", "3", *VARY, "--seed", "11",
                   "--stop-time", "70", "--workers", "2", "--out", "sweep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    rows = read_runs(tmp_path / "sweep" / "runs.csv")
    assert [r["run"] for r in rows] == [0, 1, 2] and {r["status"] for r in rows} == {"ok"}
    for worker in {r["worker"] for r in rows}:  # isolated: each run loads its own copy
        assert sorted(r["fmu_loads"] for r in rows if r["worker"] == worker) == list(
            range(1, 1 + sum(r["worker"] == worker for r in rows)))
    assert len({r["worker"] for r in rows}) <= 2
    for row in rows:
        values = [f"{name}={row[name]!r}" for name in
                  ("plant.m_u", "plant.delta_u", "controller.k_rho")]
        single = auv_fmi("run", str(paper_ssd), "--stop-time", "70", "--out", f"r{row['run']}",
                         *[a for v in values for a in ("--param", v)], cwd=tmp_path)
        assert single.returncode == 0, single.stderr
        metrics = json.loads((tmp_path / f"r{row['run']}" / "metrics.json").read_text())
        assert len(metrics) > 30
        for name, value in metrics.items():
            assert same(row[name], math.nan if value is None else value), name
    assert rows[0]["plant.m_u"] != rows[1]["plant.m_u"]
    info = json.loads((tmp_path / "sweep" / "sweep.json").read_text())
    assert info["seed"] == 11 and info["runs"] == 3
    assert "| 3 | 0 |" in (tmp_path / "sweep" / "summary.md").read_text()
    assert (tmp_path / "sweep" / "sweep.png").stat().st_size > 10_000


def test_systems_are_compared_on_the_same_parameter_sets(paper_ssd, tmp_path):
    """The native ARC system (what is checked is the comparison) against LOS + PID, a
    pythonfmu system (no C twin)."""
    paper_ssd = paper_ssd.with_name("paper_native.ssd")
    lospid = paper_ssd.with_name("paper_lospid.ssd")
    lospid.write_text((Path(__file__).parents[1] / "systems" / "paper_lospid.ssd").read_text())
    done = auv_fmi("sweep", "--system", str(paper_ssd), "--system", str(lospid),
                   "--samples", "2", "--vary", "plant.m_u=-30%:+30%", "--stop-time", "61",
                   "--out", "compare", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    rows = read_runs(tmp_path / "compare" / "runs.csv")
    assert [(Path(r["system"]).name, r["run"]) for r in rows] == [
        ("paper_native.ssd", 0), ("paper_native.ssd", 1), ("paper_lospid.ssd", 0),
        ("paper_lospid.ssd", 1)]
    assert [r["plant.m_u"] for r in rows[:2]] == [r["plant.m_u"] for r in rows[2:]]
    assert "error_sigma_u" in rows[0] and "error_sigma_u" not in rows[2]  # LOS+PID: none
    tables = (tmp_path / "compare" / "summary.md").read_text()
    assert f"### {paper_ssd}" in tables and f"### {lospid}" in tables
    assert done.stdout.count("| runs | failed |") == 2
    # the summary again from runs.csv, with the runs split by the drawn m_u
    split = ["--by", "plant.m_u=215", "--threshold", "0.05", "--threshold", "0.2",
             "--yaw-rate-bound", "40"]
    again = auv_fmi("report", "compare", *split, cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert again.stdout.count("| plant.m_u | runs | median max [m]") == 2
    assert "| < 0.05 m | < 0.2 m | median yaw thrust rate [N m/s] | yaw thrust rate <= 40 " \
        "N m/s |" in again.stdout
    assert again.stdout.count("| **all** | 2 |") == 2
    assert (tmp_path / "compare" / "summary.md").read_text() in again.stdout
    single = auv_fmi("run", str(paper_ssd), "--stop-time", "1", "--out", "one", cwd=tmp_path)
    assert single.returncode == 0, single.stderr
    refused = auv_fmi("report", "one", *split, cwd=tmp_path)
    assert refused.returncode == 2
    assert "one holds no runs.csv: --threshold, --by and --yaw-rate-bound are for a " \
        "sweep's folder" in refused.stderr


def test_failed_runs_are_rows_and_the_sweep_goes_on(lab):
    """fail_at < 1 s: the plain pythonfmu FMU dies (fmi2Fatal) in that run; the worker
    loads a fresh copy for its next run. m_v <= 0 style errors: see the CLI test below."""
    ssd = system(lab, "sweep_fatal", {"a": "FirstOrder.fmu", "x": "Fatal.fmu"})
    sweep = plan([ssd], [parse_variation("x.fail_at=0.2:1.8")], 8, seed=3,
                 settings=RunSettings(isolate=False))  # the instances' reuse, in process
    with cluster(1, None) as client:
        rows = ordered(sweep, list(execute(sweep, client, final_values)))
    fresh = simulate(ssd)
    assert [r["run"] for r in rows] == list(range(8))
    fatal = [r for r in rows if r["x.fail_at"] < 1.0 - 1e-9]
    fine = [r for r in rows if r["x.fail_at"] >= 1.0]
    assert fatal and fine
    for r in fatal:
        assert r["status"] == "failed" and "with fmi2Fatal" in r["error"]
        assert "unguarded bug in the model" in r["error"]
    for r in fine:
        assert r["status"] == "ok" and r["final_x.y"] == fresh["x.y"][-1]
        assert r["final_a.y"] == fresh["a.y"][-1]
    assert max(r["fmu_loads"] for r in rows) == 1 + sum(
        1 for r in rows[:-1] if r in fatal)  # one fresh load after each dead instance


def test_invalid_sampled_values_fail_their_runs_only(paper_ssd, tmp_path):
    """On the native system (the C plant words the error as the Python one)."""
    native = paper_ssd.with_name("paper_native.ssd")
    done = auv_fmi("sweep", str(native), "--samples", "4", "--seed", "2",
                   "--vary", "plant.m_v=-200:400", "--stop-time", "61", "--out", "bad",
                   cwd=tmp_path)
    rows = read_runs(tmp_path / "bad" / "runs.csv")
    assert len(rows) == 4
    negative = [r for r in rows if r["plant.m_v"] <= 0]
    assert negative and len(negative) < 4
    for r in rows:
        if r["plant.m_v"] <= 0:
            assert r["status"] == "failed"
            assert f"parameter m_v = {r['plant.m_v']!r} must be > 0" in r["error"]
        else:
            assert r["status"] == "ok" and r["horizontal_max"] > 0
    assert done.returncode == 0 and f"{len(negative)} failed" in done.stdout


@pytest.mark.parametrize(("args", "words"), [
    (["--vary", "plant.nope=0:1"], "the system has no parameter plant.nope"),
    (["--vary", "plant.m_u=30%"], "RANGE must be -30%:+30%, x0.5:x2 or low:high"),
    (["--vary", "plant.delta_r=x0.5:x2"], "plant.delta_r is 0 in the system"),
    (["--vary", "plant.x=0:1"], "the system has no parameter plant.x"),
    (["--vary", "plant.m_u=0:1", "--param", "plant.nope=1"], "component plant has no "
                                                               "variable 'nope'"),
    (["--vary", "plant.m_u=0:1", "--workers", "0"], "--workers 0: must be >= 1"),
    (["--vary", "plant.m_u=0:1", "--by", "plant.m_u=3,2"], "--by plant.m_u=3,2: give one "
                                                           "or more edges in increasing"),
])
def test_bad_input_is_refused_before_any_run(paper_ssd, tmp_path, args, words):
    done = auv_fmi("sweep", str(paper_ssd), "--samples", "2", *args, "--out", "x",
                   cwd=tmp_path)
    assert done.returncode == 2 and words in done.stderr, done.stderr
    assert not (tmp_path / "x" / "runs.csv").exists()


def test_a_system_that_is_not_an_auv_is_refused(lab, tmp_path):
    ssd = system(lab, "sweep_plain", {"a": "FirstOrder.fmu"})
    done = auv_fmi("sweep", str(ssd), "--samples", "2", "--vary", "a.a=1:2", cwd=tmp_path)
    assert done.returncode == 2
    assert f"{ssd} is not an AUV system: it has no output plant.x" in done.stderr


def test_an_interrupted_sweep_keeps_the_runs_it_finished(paper_ssd, tmp_path):
    sweep = subprocess.Popen([AUV_FMI, "sweep", str(paper_ssd), "--samples", "6",
                              "--vary", "plant.m_u=-30%:+30%", "--out", "stopped"],
                             cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    time.sleep(15)
    sweep.send_signal(signal.SIGINT)
    _, stderr = sweep.communicate(timeout=120)
    assert sweep.returncode == 130, stderr
    rows = read_runs(tmp_path / "stopped" / "runs.csv")
    assert f"interrupted after {len(rows)} of 6 runs" in stderr
    assert len(rows) < 6 and all(r["status"] == "ok" for r in rows)


def test_two_local_clusters_at_once_do_not_compete_for_a_port():
    """Two sweeps at once (or beside a user's own dask cluster): neither asks for 8787."""
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with cluster(1, None) as first, cluster(1, None) as second:
            assert [first.submit(abs, -2).result(), second.submit(abs, -3).result()] == [2, 3]
    assert not [w for w in caught if "already in use" in str(w.message)]


def test_an_existing_cluster_is_used_through_its_scheduler_address(paper_ssd, tmp_path):
    """The FMUs travel inside the broadcast .ssp archive: the workers (started here, with
    their own working folder) need no access to the system's files."""
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None,
                      local_directory=str(tmp_path / "workers")) as existing:
        done = auv_fmi("sweep", str(paper_ssd.with_name("paper_native.ssd")), "--samples",
                       "2", "--vary", "plant.m_u=-30%:+30%", "--stop-time", "61",
                       "--no-isolate", "--scheduler",
                       existing.scheduler_address, "--out", "remote", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert f"on {existing.scheduler_address}" in done.stdout
    rows = read_runs(tmp_path / "remote" / "runs.csv")
    assert [r["status"] for r in rows] == ["ok", "ok"] and rows[1]["fmu_loads"] == 1


def test_a_scheduler_that_does_not_answer(paper_ssd, tmp_path, monkeypatch):
    monkeypatch.setenv("DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT", "2s")
    done = auv_fmi("sweep", str(paper_ssd), "--samples", "2", "--vary", "plant.m_u=0:1",
                   "--scheduler", "tcp://127.0.0.1:1", "--out", "nowhere", cwd=tmp_path)
    assert done.returncode == 1
    assert ("auv-fmi sweep: cannot use the cluster (tcp://127.0.0.1:1): Timed out trying "
            "to connect to tcp://127.0.0.1:1 after 2 s") in done.stderr


def test_two_sweeps_at_once_on_one_cluster_keep_their_own_results(lab):
    """Same system, same settings, same run indices, different values: the task keys
    must not collide, or one sweep would get the other's results."""
    import threading

    from distributed import Client, LocalCluster

    ssd = system(lab, "sweep_shared", {"a": "FirstOrder.fmu"})
    sweeps = [plan([ssd], [parse_variation(f"a.x0={lo}:{lo + 1}")], 4, seed=5)
              for lo in (0.0, 10.0)]
    rows: dict[int, list[dict]] = {}
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as shared:

        def sweep_on_its_client(k: int) -> None:
            with Client(shared.scheduler_address) as client:
                rows[k] = list(execute(sweeps[k], client, final_values))

        threads = [threading.Thread(target=sweep_on_its_client, args=(k,)) for k in (0, 1)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join(timeout=300)
    for k, lo in ((0, 0.0), (1, 10.0)):
        assert len(rows[k]) == 4
        for row in rows[k]:
            assert lo <= row["a.x0"] <= lo + 1 and row["status"] == "ok"
            assert row["final_a.y"] == pytest.approx(row["a.x0"] * math.exp(-1.0), rel=1e-12)
