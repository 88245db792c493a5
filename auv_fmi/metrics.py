"""Tracking metrics of a run, as the paper reports them (Section IV) and the issues ask."""

from __future__ import annotations

import numpy as np

THRESHOLD = 0.01  # m


def settle_time(time: np.ndarray, error: np.ndarray, threshold: float = THRESHOLD) -> float:
    """First time after which ``error`` stays below ``threshold``; nan if it never does."""
    above = np.nonzero(error >= threshold)[0]
    if above.size == 0:
        return float(time[0])
    if above[-1] == error.size - 1:
        return float("nan")
    return float(time[above[-1] + 1])


def tracking_metrics(results: dict[str, np.ndarray], start: float = 60.0,
                     estimates_from: float | None = None, after: float = 60.0
                     ) -> dict[str, float]:
    """Horizontal and depth errors over [start, T], settle time, peak thrusts over the run
    and after ``after`` s, and the mean estimates over the last 100 s (W + sigma_w as one
    figure: only the sum is identifiable)."""
    t = results["time"]
    e_h = np.hypot(results["plant.x"] - results["reference.x_d"],
                   results["plant.y"] - results["reference.y_d"])
    e_z = np.abs(results["plant.z"] - results["reference.z_d"])
    window = t >= start - 1e-9
    late = t >= after - 1e-9
    last = t >= (estimates_from if estimates_from is not None else t[-1] - 100.0) - 1e-9
    nan = float("nan")
    m = {  # nan where the run ends before ``start``
        "horizontal_max": float(e_h[window].max()) if window.any() else nan,
        "horizontal_rms": float(np.sqrt(np.mean(e_h[window] ** 2))) if window.any() else nan,
        "depth_max": float(e_z[window].max()) if window.any() else nan,
        "settle_time": settle_time(t, e_h),
    }
    for axis in ("u", "r", "w"):
        tau = np.abs(results[f"controller.tau_{axis}"])
        m[f"peak_tau_{axis}"] = float(tau.max())
        m[f"peak_tau_{axis}_after"] = float(tau[late].max()) if late.any() else nan
    names = ("m_u", "m_v", "m_r", "m_w", "W", "sigma_u", "sigma_v", "sigma_r", "sigma_w")
    if all(f"controller.{name}_hat" in results for name in names):  # an adaptive controller
        for name in names:
            m[f"mean_{name}_hat"] = float(results[f"controller.{name}_hat"][last].mean())
        m["mean_W_plus_sigma_w_hat"] = m["mean_W_hat"] + m["mean_sigma_w_hat"]
    return m
