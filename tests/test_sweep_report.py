"""runs.csv round trip, the per-system summary tables and the summary plot."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_fmi.sweep.report import (
    binned_table,
    plot_sweep,
    rank_correlation,
    read_runs,
    summary_tables,
    worse_runs,
    write_runs,
)


def rows_of(system: str, errors: list[float], failed: int = 0, crashed: int = 0
            ) -> list[dict]:
    rows = [{"system": system, "run": i, "status": "ok", "error": "", "worker": "0",
             "fmu_loads": 1, "wall_time": 1.0, "plant.m_u": 100.0 + 10 * i,
             "window_start": 60.0, "window_end": 300.0,
             "horizontal_max": e, "horizontal_rms": e / 2, "depth_max": 1e-4,
             "settle_time": math.nan, "error_sigma_u": 0.1 * i, "true_sigma_u": 10.0,
             "error_m_u": -2.0, "true_m_u": 100.0 + 10 * i}
            for i, e in enumerate(errors)]
    rows += [{"system": system, "run": len(errors) + k, "status": "failed",
              "error": "component plant: boom", "worker": "1", "fmu_loads": 1,
              "wall_time": 0.1, "plant.m_u": -1.0} for k in range(failed)]
    rows += [{"system": system, "run": len(rows) + k, "status": "crashed",
              "error": "component crasher: the FMU crashed (SIGSEGV) in fmi2DoStep at "
                       "t = 0.28 s", "worker": "1", "fmu_loads": 1, "wall_time": 0.1,
              "plant.m_u": -2.0} for k in range(crashed)]
    return rows


def test_runs_csv_round_trip_is_exact(tmp_path):
    rows = rows_of("a.ssd", [0.1 / 3, 0.002, 0.05], failed=1)
    path = write_runs(rows, ["plant.m_u"], tmp_path / "runs.csv")
    back = read_runs(path)
    assert back[0]["horizontal_max"] == 0.1 / 3  # repr: every bit of the double
    assert math.isnan(back[0]["settle_time"])
    assert back[3]["status"] == "failed" and "horizontal_max" not in back[3]
    assert back[3]["error"] == "component plant: boom"
    assert path.read_text().splitlines()[0].startswith(
        "system,run,status,error,worker,fmu_loads,wall_time,plant.m_u,window_start,window_end,"
        "horizontal_max")


def test_summary_counts_failed_runs_as_not_tracking_and_names_the_worst():
    rows = rows_of("a.ssd", [0.005, 0.01, 0.015, 0.03], failed=1, crashed=2) + \
        rows_of("b.ssd", [0.5])
    text = summary_tables(rows, ["plant.m_u"], threshold=0.02)
    a, b = text.split("### b.ssd")
    assert "Errors over [60, 300] s" in a
    assert "| 7 | 1 | 2 | 3 of 7 (42.9 %) | 0.0125 |" in a
    assert "Worst run: #3 (plant.m_u = 130): max 0.0300 m" in a
    assert "Failed run #4: component plant: boom" in a
    assert "Crashed run #5: component crasher: the FMU crashed (SIGSEGV)" in a
    assert "| 1 | 0 | 0 | 0 of 1 (0.0 %) |" in b
    assert "| Spearman | +1.00 |" in a  # the error grows with m_u in these rows


def test_rank_correlation():
    x = np.arange(10.0)
    assert rank_correlation(x, x**3) == pytest.approx(1.0)
    assert rank_correlation(x, -np.exp(x)) == pytest.approx(-1.0)
    assert abs(rank_correlation(x, np.array([3, 9, 0, 5, 1, 8, 2, 7, 4, 6.0]))) < 0.3
    assert math.isnan(rank_correlation(x[:2], x[:2]))


def test_plot_is_written(tmp_path):
    rows = rows_of("a.ssd", [0.01, 0.03, 0.005]) + rows_of("b.ssd", [0.5, 0.2])
    path = plot_sweep(rows, tmp_path / "sweep.png")
    assert path.stat().st_size > 20_000


def test_binned_table_splits_runs_by_a_value_of_the_row():
    # m_u = 100, 110, 120, 130 (runs 0-3), and one failed run with m_u = -1
    rows = rows_of("s/a.ssd", [0.01, 0.03, 0.005, 0.04], failed=1)
    rows += rows_of("s/b.ssd", [0.05, 0.06, 0.07, 0.08])
    text = binned_table(rows, lambda r: r["plant.m_u"], [105.0, 125.0], "m_u")
    lines = text.splitlines()
    assert lines[0] == ("| m_u | runs | a below 0.02 m | a median [m] | a worst [m] | "
                        "b below 0.02 m | b median [m] | b worst [m] |")
    assert lines[2] == "| < 105 | 1 | 1 of 2 | 0.0100 | 0.0100 | 0 of 1 | 0.0500 | 0.0500 |"
    assert lines[3] == ("| 105 to 125 | 2 | 1 of 2 | 0.0175 | 0.0300 | 0 of 2 | 0.0650 | "
                        "0.0700 |")
    assert lines[4] == "| >= 125 | 1 | 0 of 1 | 0.0400 | 0.0400 | 0 of 1 | 0.0800 | 0.0800 |"


def test_worse_runs_compares_the_same_parameter_sets():
    ours = rows_of("ours.ssd", [0.01, 0.09, 0.02], failed=1)
    theirs = rows_of("theirs.ssd", [0.05, 0.08, 0.02, 0.3])
    assert worse_runs(ours + theirs, "ours.ssd", "theirs.ssd") == [1, 2, 3]
    assert worse_runs(ours + theirs, "theirs.ssd", "ours.ssd") == [0, 2]  # a tie is not better
    text = summary_tables(ours + theirs, ["plant.m_u"])
    assert text.rstrip().endswith("Runs in which ours.ssd is not better than theirs.ssd on "
                                  "the same parameter set (max horizontal error): 3 (#1, #2, "
                                  "#3).")
