"""The controller's ablations on the paper scenario, and the vehicles table, in-process."""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

from auv_fmi.running.metrics import tracking_metrics
from auv_fmi.studies.closed_loop import Scenario, simulate
from auv_fmi.studies.vehicles import VEHICLES, controller_for, scaled_disturbance
from controller_fmu import ARCParameters


def vehicle_scenario(name: str, **controller) -> Scenario:
    """The paper scenario with vehicle ``name`` of auv_fmi.studies.vehicles.VEHICLES, its thrust
    limits, the paper's disturbance scaled to its mass, and on the controller only the
    vehicle's values and limits (plus ``controller`` overrides)."""
    vehicle, limits = VEHICLES[name]
    return Scenario(vehicle=vehicle, disturbance=scaled_disturbance(vehicle),
                    controller=replace(controller_for(vehicle, limits), **controller))


PAPER_COURSE = {"crab_compensation": False}

CASES: dict[str, Scenario] = {
    "ARC, defaults": Scenario(),
    "adaptation off": Scenario(controller=ARCParameters(adaptation=False)),
    "robust term off": Scenario(controller=ARCParameters(robust=False)),
    "cross-track term off (the paper as printed)":
        Scenario(controller=ARCParameters(cross_track=False)),
    "no actuator limits": Scenario(controller=ARCParameters(
        tau_u_max=1e9, tau_r_max=1e9, tau_w_max=1e9)),
    "m_u 300 / m_v 230": vehicle_scenario("heavy_surge"),
    "m_u 300 / m_v 230, paper's course law": vehicle_scenario("heavy_surge", **PAPER_COURSE),
    "m_u = m_v = 265": vehicle_scenario("equal_masses"),
    "m_u = m_v = 265, paper's course law": vehicle_scenario("equal_masses", **PAPER_COURSE),
    "BlueROV2": vehicle_scenario("bluerov2"),
    "BlueROV2, paper's course law": vehicle_scenario("bluerov2", **PAPER_COURSE),
}

#: The vehicles table of the README: every vehicle with only its values and limits set.
VEHICLE_CASES: dict[str, Scenario] = {name: vehicle_scenario(name) for name in VEHICLES}

TABLES = {"cases": CASES, "vehicles": VEHICLE_CASES}


def _run(case: tuple[str, str]) -> tuple[str, dict[str, float]]:
    table, name = case
    return name, tracking_metrics(simulate(TABLES[table][name]))


def run_all(workers: int = 2, table: str = "cases",
            quiet: bool = False) -> dict[str, dict[str, float]]:
    """Metrics of every case of ``table`` (a key of TABLES: "cases" or "vehicles"), in
    its order; a progress bar on a terminal unless ``quiet``."""
    from auv_fmi.running.progress import track

    cases = [(table, name) for name in TABLES[table]]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return dict(track(pool.map(_run, cases), len(cases), "runs", quiet))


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
