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


#: The paper's transient: by default the errors are taken from 60 s on (Section IV).
TRANSIENT = 60.0
#: The estimates are averaged over the last this many seconds of the window.
ESTIMATE_SPAN = 100.0


def default_window(start: float, end: float) -> tuple[float, float]:
    """[start + 60, end] when the run is longer than the paper's 60 s transient, else its
    second half [(start + end) / 2, end]."""
    if end - start > TRANSIENT:
        return start + TRANSIENT, end
    return (start + end) / 2.0, end


def check_window(window: tuple[float, float | None] | None, start: float, end: float
                 ) -> tuple[float, float]:
    """``window`` ((a, b); b None: the end of the run; None: :func:`default_window`),
    checked against the run [start, end]; ValueError says why it cannot be used."""
    if window is None:
        return default_window(start, end)
    a, b = float(window[0]), end if window[1] is None else float(window[1])
    if not (a < b):
        raise ValueError(f"metric window [{a:g}, {b:g}] s is empty: its start must be before "
                         "its end")
    if b < start or a > end:
        raise ValueError(f"metric window [{a:g}, {b:g}] s lies outside the run "
                         f"[{start:g}, {end:g}] s")
    return max(a, start), min(b, end)


def parse_window(text: str) -> tuple[float, float | None]:
    """``START:END`` (END may be empty: the end of the run) -> (START, END)."""
    first, sep, second = text.partition(":")
    try:
        a = float(first)
        b = float(second) if second.strip() else None
    except ValueError:
        a = b = None
    if not sep or a is None:
        raise ValueError(f"expected START:END in seconds (END may be empty), got {text!r}")
    return a, b


def thrust_rate(time: np.ndarray, tau: np.ndarray) -> float:
    """The mean absolute rate of a thrust over its rows: its total variation over the
    time it spans (so the same for a held command whatever the recording interval)."""
    span = float(time[-1] - time[0])
    return float(np.sum(np.abs(np.diff(tau))) / span) if span > 0.0 else 0.0


def tracking_metrics(results, window: tuple[float, float | None] | None = None
                     ) -> dict[str, float]:
    """Horizontal and depth errors over ``window`` (default: :func:`default_window`),
    settle time, peak thrusts over the run and after the window's start, the thrust
    activity (the mean absolute rate of each commanded thrust over the window), and the
    mean estimates over the last 100 s of the window (W + sigma_w as one figure: only the
    sum is identifiable). ``results``: any mapping or structured array with ``time``,
    ``plant.x`` ... ``controller.tau_w`` (and the ``controller.*_hat`` estimates of an
    adaptive controller). The window is part of the result (``window_start``,
    ``window_end``, ``estimates_start``)."""
    t = np.asarray(results["time"], float)
    a, b = check_window(window, float(t[0]), float(t[-1]))
    e_h = np.hypot(results["plant.x"] - results["reference.x_d"],
                   results["plant.y"] - results["reference.y_d"])
    e_z = np.abs(results["plant.z"] - results["reference.z_d"])
    inside = (t >= a - 1e-9) & (t <= b + 1e-9)
    if not inside.any():
        raise ValueError(f"metric window [{a:g}, {b:g}] s holds no recorded row (rows every "
                         f"{t[1] - t[0]:g} s)" if t.size > 1 else "the run has one row")
    since = max(a, b - ESTIMATE_SPAN)
    last = inside & (t >= since - 1e-9)
    m = {
        "window_start": a, "window_end": b, "estimates_start": since,
        "horizontal_max": float(e_h[inside].max()),
        "horizontal_rms": float(np.sqrt(np.mean(e_h[inside] ** 2))),
        "depth_max": float(e_z[inside].max()),
        "settle_time": settle_time(t, e_h),
    }
    for axis in ("u", "r", "w"):
        tau = np.abs(results[f"controller.tau_{axis}"])
        m[f"peak_tau_{axis}"] = float(tau.max())
        m[f"peak_tau_{axis}_after"] = float(tau[inside].max())
        m[f"thrust_rate_{axis}"] = thrust_rate(t[inside], results[f"controller.tau_{axis}"]
                                               [inside])
    names = ("m_u", "m_v", "m_r", "m_w", "W", "sigma_u", "sigma_v", "sigma_r", "sigma_w")
    fields = results.dtype.names if hasattr(results, "dtype") else results
    if all(f"controller.{name}_hat" in fields for name in names):  # an adaptive controller
        for name in names:
            m[f"mean_{name}_hat"] = float(np.mean(results[f"controller.{name}_hat"][last]))
        m["mean_W_plus_sigma_w_hat"] = m["mean_W_hat"] + m["mean_sigma_w_hat"]
    return m
