"""``metrics.json`` and the one-line summaries that ``auv-fmi`` prints."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from auv_fmi.running.metrics import tracking_metrics

TRUTH = ("W", "sigma_u", "sigma_v", "sigma_r", "sigma_w")  # plant parameters estimated
MASSES = ("m_u", "m_v", "m_r", "m_w")


def true_values(parameters: Mapping[str, object]) -> dict[str, float]:
    """The plant's masses and the W, sigma_* that the controller estimates, from a run's
    parameter values ({"plant.m_u": ...}), where present."""
    return {name: float(parameters[f"plant.{name}"]) for name in (*MASSES, *TRUTH)
            if f"plant.{name}" in parameters}


def run_metrics(results: Mapping[str, np.ndarray], parameters: Mapping[str, object],
                window: tuple[float, float | None] | None = None) -> dict[str, float]:
    """The metrics of ``auv-fmi report``: :func:`tracking_metrics`, the plant's true values
    of what the controller estimates (``true_<name>``, from the run's parameter values;
    W + sigma_w as one figure, the only identifiable one) and, for an adaptive controller,
    the estimate errors ``error_<name>`` = mean estimate over the last 100 s of the window
    - true value. ``window``: as for :func:`tracking_metrics`."""
    metrics = tracking_metrics(results, window)
    truth = true_values(parameters)
    if "W" in truth and "sigma_w" in truth:
        truth["W_plus_sigma_w"] = truth["W"] + truth["sigma_w"]
    metrics |= {f"true_{name}": value for name, value in truth.items()}
    for name in (*MASSES, "sigma_u", "sigma_v", "sigma_r", "W_plus_sigma_w"):
        if name in truth and f"mean_{name}_hat" in metrics:
            metrics[f"error_{name}"] = metrics[f"mean_{name}_hat"] - truth[name]
    return metrics


def write_metrics(path: Path, metrics: dict[str, float]) -> Path:
    """Write ``metrics`` as JSON (NaN as null)."""
    clean = {k: (None if isinstance(v, float) and math.isnan(v) else v)
             for k, v in metrics.items()}
    path.write_text(json.dumps(clean, indent=2) + "\n")
    return path


def summary(m: dict[str, float]) -> str:
    """Human-readable tracking summary, several lines; each figure says its window."""
    a, b = m["window_start"], m["window_end"]
    settle = "never" if math.isnan(m["settle_time"]) else f"{m['settle_time']:.1f} s"
    lines = [
        f"horizontal error over [{a:g}, {b:g}] s: max {m['horizontal_max']:.4f} m, "
        f"RMS {m['horizontal_rms']:.4f} m; |z error| max {m['depth_max']:.5f} m",
        f"horizontal error below 0.01 m from: {settle}",
        f"peak thrust tau_u / tau_r / tau_w: {m['peak_tau_u']:.0f} N / {m['peak_tau_r']:.0f} "
        f"N m / {m['peak_tau_w']:.0f} N (after {a:g} s: {m['peak_tau_u_after']:.1f} / "
        f"{m['peak_tau_r_after']:.1f} / {m['peak_tau_w_after']:.1f})",
        f"mean absolute thrust rate over [{a:g}, {b:g}] s: tau_u {m['thrust_rate_u']:.1f} "
        f"N/s, tau_r {m['thrust_rate_r']:.1f} N m/s, tau_w {m['thrust_rate_w']:.1f} N/s",
    ]
    if "mean_W_plus_sigma_w_hat" in m:
        lines.append(
        f"mean estimates over [{m['estimates_start']:g}, {b:g}] s: "
        f"sigma_u {m['mean_sigma_u_hat']:.3f} N, sigma_v {m['mean_sigma_v_hat']:.3f} N, "
        f"sigma_r {m['mean_sigma_r_hat']:.3f} N m, W + sigma_w "
        f"{m['mean_W_plus_sigma_w_hat']:.3f} N; masses m_u {m['mean_m_u_hat']:.1f}, "
        f"m_v {m['mean_m_v_hat']:.1f}, m_r {m['mean_m_r_hat']:.1f}, m_w {m['mean_m_w_hat']:.1f}")
    return "\n".join(lines)
