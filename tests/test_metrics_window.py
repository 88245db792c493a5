"""Tracking metrics over a window the user sets; the default fits the run's length and no
figure is a silent NaN: each says its window, and a window that cannot be used is an
error that says why."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from auv_fmi.running.metrics import default_window, parse_window, tracking_metrics
from auv_fmi.running.report import summary
from tests.fmu_tools import auv_fmi


def fake_run(stop: float, step: float = 0.01) -> dict[str, np.ndarray]:
    t = np.arange(round(stop / step) + 1) * step
    error = np.exp(-t / 5.0)  # a horizontal error that decays
    zero = np.zeros_like(t)
    return {"time": t, "plant.x": error, "plant.y": zero, "plant.z": zero,
            "reference.x_d": zero, "reference.y_d": zero, "reference.z_d": zero,
            "controller.tau_u": 1.0 + t, "controller.tau_r": zero, "controller.tau_w": zero}


@pytest.mark.parametrize(("stop", "window"), [(300.0, (60.0, 300.0)), (61.0, (60.0, 61.0)),
                                              (60.0, (30.0, 60.0)), (30.0, (15.0, 30.0))])
def test_the_default_window_fits_the_run(stop, window):
    assert default_window(0.0, stop) == window
    m = tracking_metrics(fake_run(stop))
    assert (m["window_start"], m["window_end"]) == window
    assert m["horizontal_max"] == pytest.approx(math.exp(-window[0] / 5.0))
    assert all(not math.isnan(v) for k, v in m.items() if k != "settle_time")


def test_a_window_is_honoured_and_named():
    m = tracking_metrics(fake_run(30.0), window=(5.0, 10.0))
    assert m["horizontal_max"] == pytest.approx(math.exp(-1.0))
    assert m["peak_tau_u_after"] == pytest.approx(11.0)  # within the window
    text = summary(m)
    assert "horizontal error over [5, 10] s: max 0.3679 m" in text
    assert "(after 5 s:" in text
    assert tracking_metrics(fake_run(30.0), window=(10.0, None))["window_end"] == 30.0


def test_thrust_activity_is_the_mean_absolute_rate_over_the_window():
    """tau_u = 1 + t rises at 1 N/s; tau_r, a command held for 0.1 s at a time that
    alternates between +-2 N m, moves 4 N m every 0.1 s: 40 N m/s, whatever the rows."""
    run = fake_run(30.0)
    run["controller.tau_r"] = np.where(np.floor(run["time"] / 0.1 + 1e-9) % 2 == 0, 2.0, -2.0)
    m = tracking_metrics(run, window=(10.0, 20.0))
    assert m["thrust_rate_u"] == pytest.approx(1.0)
    assert m["thrust_rate_r"] == pytest.approx(40.0, rel=0.02)
    assert m["thrust_rate_w"] == 0.0
    assert "mean absolute thrust rate over [10, 20] s: tau_u 1.0 N/s, tau_r 40" in summary(m)


@pytest.mark.parametrize(("window", "words"), [
    ((40.0, 50.0), "metric window [40, 50] s lies outside the run [0, 30] s"),
    ((20.0, 10.0), "metric window [20, 10] s is empty"),
])
def test_an_unusable_window_says_why(window, words):
    with pytest.raises(ValueError, match=words.replace("[", r"\[").replace("]", r"\]")):
        tracking_metrics(fake_run(30.0), window=window)


def test_parse_window():
    assert parse_window("60:300") == (60.0, 300.0)
    assert parse_window("60:") == (60.0, None)
    with pytest.raises(ValueError, match="expected START:END"):
        parse_window("sixty")


def test_a_short_run_reports_over_its_second_half(paper_ssd, tmp_path):
    done = auv_fmi("run", str(paper_ssd), "--stop-time", "30", "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "horizontal error over [15, 30] s: max" in done.stdout
    assert "mean estimates over [15, 30] s" in done.stdout
    assert "nan" not in done.stdout
    metrics = json.loads((tmp_path / "o" / "metrics.json").read_text())
    assert metrics["window_start"] == 15.0 and metrics["horizontal_max"] is not None
    again = auv_fmi("report", str(tmp_path / "o"), "--window", "40:50", cwd=tmp_path)
    assert again.returncode == 2
    assert "metric window [40, 50] s lies outside the run [0, 30] s" in again.stderr


def test_a_short_sweep_names_its_window(paper_ssd, tmp_path):
    paper_ssd = paper_ssd.with_name("paper_native.ssd")  # the window, not the FMUs
    done = auv_fmi("sweep", str(paper_ssd), "--samples", "2", "--vary",
                   "plant.m_u=-10%:+10%", "--stop-time", "30", "--workers", "1",
                   "--out", "s", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    summary_md = (tmp_path / "s" / "summary.md").read_text()
    assert "Errors over [15, 30] s." in summary_md
    assert "| 2 | 0 |" in summary_md and " - |" not in summary_md
    outside = auv_fmi("sweep", str(paper_ssd), "--samples", "2", "--vary",
                      "plant.m_u=-10%:+10%", "--stop-time", "30", "--window", "100:200",
                      "--workers", "1", "--out", "s2", cwd=tmp_path)
    assert outside.returncode == 2
    assert "metric window [100, 200] s lies outside the run [0, 30] s" in outside.stderr
