"""runs.csv round trip, the per-system summary tables and the summary plot."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from auv_fmi.studies.sweep.report import (
    binned_table,
    parse_split,
    plot_sweep,
    rank_correlation,
    read_runs,
    split_table,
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
    flagged = [dict(r, **{"controller.force_inputs": "false"}) for r in rows]
    again = read_runs(write_runs(flagged, ["plant.m_u", "controller.force_inputs"],
                                 tmp_path / "flags.csv"))
    assert again[0]["controller.force_inputs"] == "false"  # a fixed Boolean stays text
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


def test_the_split_table_gives_each_bin_its_distribution_shares_and_yaw_rates():
    # m_u = 100 ... 130 over m_v = 200: ratios 0.5, 0.55, 0.6, 0.65; one failed run
    rows = rows_of("s/a.ssd", [0.01, 0.03, 0.09, 0.04], failed=1)
    for i, row in enumerate(rows):
        row["plant.m_v"] = 200.0
        row["thrust_rate_r"] = 10.0 * (i + 1)
    rows[-1]["plant.m_u"] = 110.0  # the failed run lies in the first bin
    numerator, denominator, edges = parse_split("plant.m_u/plant.m_v=0.56,0.62")
    assert (numerator, denominator, edges) == ("plant.m_u", "plant.m_v", [0.56, 0.62])
    text = split_table(rows, numerator, denominator, edges, [0.02, 0.05], rate_bound=25.0)
    lines = text.splitlines()
    assert lines[0] == "#### s/a.ssd"
    assert lines[2] == ("| plant.m_u / plant.m_v | runs | median max [m] | 95th percentile "
                        "[m] | worst [m] | < 0.02 m | < 0.05 m | median yaw thrust rate "
                        "[N m/s] | yaw thrust rate <= 25 N m/s |")
    # bin < 0.56: runs 0, 1 and the failed one (a miss, outside the distribution)
    assert lines[4] == ("| < 0.56 | 3 | 0.020 | 0.029 | 0.030 | 33.3 % | 66.7 % | 15 | "
                        "66.7 % |")
    assert lines[5] == "| 0.56 to 0.62 | 1 | 0.090 | 0.090 | 0.090 | 0.0 % | 0.0 % | 30 | 0.0 % |"
    assert lines[6] == "| >= 0.62 | 1 | 0.040 | 0.040 | 0.040 | 0.0 % | 100.0 % | 40 | 0.0 % |"
    assert lines[7].startswith("| **all** | 5 | 0.035 |")
    assert split_table(rows, "plant.m_u", None, [115.0], [0.05]).splitlines()[4].startswith(
        "| < 115 | 3 |")


@pytest.mark.parametrize(("text", "words"), [
    ("plant.m_u", "give COLUMN=EDGES"), ("plant.m_u=", "one or more edges"),
    ("plant.m_u=2,1", "increasing order"), ("plant.m_u=a,b", "are not numbers")])
def test_a_bad_split_is_named(text, words):
    with pytest.raises(ValueError, match=words):
        parse_split(text)


def test_a_split_by_a_column_no_run_has_is_refused():
    message = "s/a.ssd's runs have no column plant.nothing"
    with pytest.raises(ValueError, match=re.escape(message)):
        split_table(rows_of("s/a.ssd", [0.01]), "plant.nothing", None, [1.0], [0.02])


def test_a_zero_denominator_puts_the_run_in_no_bin_but_in_all():
    rows = rows_of("s/a.ssd", [0.01, 0.03])
    for row, m_v in zip(rows, (0.0, 200.0)):
        row.update({"plant.m_v": m_v, "thrust_rate_r": 10.0})
    lines = split_table(rows, "plant.m_u", "plant.m_v", [0.52], [0.02]).splitlines()
    assert lines[4].startswith("| >= 0.52 | 1 | 0.030 |")  # 110 / 200; no "< 0.52" row
    assert lines[5].startswith("| **all** | 2 |")


def test_worse_runs_compares_the_same_parameter_sets():
    ours = rows_of("ours.ssd", [0.01, 0.09, 0.02], failed=1)
    theirs = rows_of("theirs.ssd", [0.05, 0.08, 0.02, 0.3])
    assert worse_runs(ours + theirs, "ours.ssd", "theirs.ssd") == [1, 2, 3]
    assert worse_runs(ours + theirs, "theirs.ssd", "ours.ssd") == [0, 2]  # a tie is not better
    text = summary_tables(ours + theirs, ["plant.m_u"])
    assert text.rstrip().endswith("Runs in which ours.ssd is not better than theirs.ssd on "
                                  "the same parameter set (max horizontal error): 3 (#1, #2, "
                                  "#3).")
