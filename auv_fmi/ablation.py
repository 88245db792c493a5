"""The controller's ablations on the paper scenario, in-process, same gains throughout."""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor

from auv_fmi.closed_loop import Scenario, simulate
from auv_fmi.metrics import tracking_metrics
from auv_fmi.vehicles import BLUEROV2, controller_for
from controller_fmu import ARCParameters

CASES: dict[str, Scenario] = {
    "ARC, defaults": Scenario(),
    "adaptation off": Scenario(controller=ARCParameters(adaptation=False)),
    "robust term off": Scenario(controller=ARCParameters(robust=False)),
    "cross-track term off (the paper as printed)":
        Scenario(controller=ARCParameters(cross_track=False)),
    "no actuator limits": Scenario(controller=ARCParameters(
        tau_u_max=1e9, tau_r_max=1e9, tau_w_max=1e9)),
    "BlueROV2, same gains": Scenario(vehicle=BLUEROV2, controller=controller_for(BLUEROV2)),
    "BlueROV2, gains scaled by mass": Scenario(
        vehicle=BLUEROV2, controller=controller_for(BLUEROV2, scale_gains=True)),
}


def _run(name: str) -> tuple[str, dict[str, float]]:
    return name, tracking_metrics(simulate(CASES[name]))


def run_all(workers: int = 2) -> dict[str, dict[str, float]]:
    """Metrics of every case, in CASES order."""
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return dict(pool.map(_run, CASES))


def table(results: dict[str, dict[str, float]]) -> str:
    """Markdown table of the ablations."""
    lines = ["| case | max horiz. [m] | RMS horiz. [m] | max depth [m] | below 0.01 m from "
             "[s] | peak tau_u/r/w, whole run | peak tau_u/r/w, after 60 s |",
             "|---|---|---|---|---|---|---|"]
    for name, m in results.items():
        settle = "never" if math.isnan(m["settle_time"]) else f"{m['settle_time']:.1f}"
        lines.append(
            f"| {name} | {m['horizontal_max']:.4f} | {m['horizontal_rms']:.4f} | "
            f"{m['depth_max']:.5f} | {settle} | {m['peak_tau_u']:.0f} / {m['peak_tau_r']:.0f}"
            f" / {m['peak_tau_w']:.0f} | {m['peak_tau_u_after']:.0f} / "
            f"{m['peak_tau_r_after']:.0f} / {m['peak_tau_w_after']:.0f} |")
    return "\n".join(lines)
