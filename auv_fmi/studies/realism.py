"""``auv-fmi realism``: the tables of docs/realism.md. ARC against LOS + PID in the
realistic loop over the sensor noise (x0 / x1 / x2 of the default suite: noise and biases
scaled, rates and latencies kept), the thrusters' lag (0.05 / 0.2 / 1.0 s) and the
controller's period (0.01 / 0.1 s), with the navigation filter and with the measurements
straight into the controller; and how the estimates move within their bounds.

Each case runs auv_fmi.studies.realistic, the loop of the cores, which equals the co-simulation
of systems/realistic.ssd bit for bit (tests/test_realistic.py), in a pool of worker
processes. The controller is told the loop it runs in as systems/realistic.ssd tells it:
the thrusters' lag, and as the noise of its inputs the filter's standard deviations
(scaled with the suite) or, without the filter (disabled: it passes the measurements on,
the accelerometers' for the accelerations), the sensors' own figures and no forces.
"""

from __future__ import annotations

import itertools
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, fields, replace

import numpy as np

from auv_fmi.running.metrics import tracking_metrics
from auv_fmi.studies.realistic import (
    REALISTIC_ARC,
    REALISTIC_NAVIGATION,
    RealisticScenario,
    simulate,
)
from controller_fmu import ARCParameters
from controller_fmu.parameters import THETA_NAMES, derive
from lospid_fmu.core import LOSPIDParameters
from navigation_fmu.core import NavigationParameters
from sensors_fmu.core import SensorParameters
from thruster_fmu.core import ThrusterParameters

NOISE = (0.0, 1.0, 2.0)
LAGS = (0.05, 0.2, 1.0)
PERIODS = (0.01, 0.1)
NOISE_FIGURES = ("position_noise", "depth_noise", "heading_noise", "yaw_rate_noise",
                 "velocity_noise")


@dataclass(frozen=True)
class Case:
    noise: float  # factor on the default suite's noise and biases
    lag: float  # s, the thrusters' time constant
    period: float  # s, the controller's step
    filtered: bool  # the navigation filter between sensors and controller


def scaled_sensors(factor: float) -> SensorParameters:
    """The default suite with every noise and bias figure times ``factor``."""
    suite = SensorParameters()
    return replace(suite, **{f.name: getattr(suite, f.name) * factor for f in fields(suite)
                             if f.name.endswith(("_noise", "_bias", "_bias_walk"))})


def scenario(case: Case, lospid: bool, stop_time: float = 300.0) -> RealisticScenario:
    """The realistic loop of ``case``, with ARC (told the loop) or LOS + PID."""
    sensors = scaled_sensors(case.noise)
    # without the filter, as systems/realistic.ssd with navigation.enabled = false: the
    # measurements pass on, the accelerations are the accelerometers'
    navigation = NavigationParameters(enabled=False)
    if case.filtered:  # the filter is tuned for the noise it gets (at least the suite's)
        figures = {name: getattr(sensors if case.noise >= 1.0 else SensorParameters(), name)
                   for name in ("position_noise", "depth_noise", "heading_noise",
                                "yaw_rate_noise", "velocity_noise", "acceleration_noise",
                                "yaw_rate_bias", "yaw_rate_bias_walk")}
        navigation = NavigationParameters(**(REALISTIC_NAVIGATION | figures
                                             | {"thrust_lag": case.lag}))
    if lospid:
        controller = LOSPIDParameters()
    else:
        # without the filter there are no unmodelled forces to take
        told = dict(REALISTIC_ARC, thrust_lag=case.lag, force_inputs=case.filtered)
        for name in NOISE_FIGURES:
            told[name] = (REALISTIC_ARC[name] if case.filtered else getattr(
                SensorParameters(), name)) * case.noise
        controller = ARCParameters(**told)
    thrusters = ThrusterParameters(lag_u=case.lag, lag_r=case.lag, lag_w=case.lag)
    return RealisticScenario(controller=controller, controller_period=case.period,
                             sensors=sensors, navigation=navigation, thrusters=thrusters,
                             stop_time=stop_time)


def _run(job: tuple[Case, bool, float]) -> tuple[Case, bool, dict[str, float]]:
    case, lospid, stop_time = job
    metrics = tracking_metrics(simulate(scenario(case, lospid, stop_time)))
    return case, lospid, metrics


def cases() -> list[Case]:
    return [Case(*values) for values in itertools.product(NOISE, LAGS, PERIODS, (True, False))]


def run_all(workers: int = 2, stop_time: float = 300.0, quiet: bool = False
            ) -> dict[tuple[Case, bool], dict[str, float]]:
    """Every case with both controllers: (case, lospid) -> metrics; a progress bar on a
    terminal unless ``quiet``."""
    from auv_fmi.running.progress import track

    jobs = [(case, lospid, stop_time) for case in cases() for lospid in (False, True)]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return {(case, lospid): m for case, lospid, m in
                track(pool.map(_run, jobs), len(jobs), "runs", quiet)}


def _rates(m: dict[str, float]) -> str:
    return f"{m['thrust_rate_u']:.0f} / {m['thrust_rate_r']:.0f} / {m['thrust_rate_w']:.0f}"


def table(results: dict[tuple[Case, bool], dict[str, float]]) -> str:
    """The markdown table of docs/realism.md."""
    lines = ["| noise | lag [s] | period [s] | filter | ARC max / RMS [m] | ARC depth [m] | "
             "ARC thrust rates | LOS + PID max / RMS [m] | LOS + PID depth [m] | "
             "LOS + PID thrust rates | RMS ARC / LOS |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for case in cases():
        arc, los = results[(case, False)], results[(case, True)]
        ratio = arc["horizontal_rms"] / los["horizontal_rms"]
        lines.append(
            f"| x{case.noise:g} | {case.lag:g} | {case.period:g} | "
            f"{'yes' if case.filtered else 'no'} | {arc['horizontal_max']:.3f} / "
            f"{arc['horizontal_rms']:.3f} | {arc['depth_max']:.3f} | {_rates(arc)} | "
            f"{los['horizontal_max']:.3f} / {los['horizontal_rms']:.3f} | "
            f"{los['depth_max']:.3f} | {_rates(los)} | {ratio:.2f} |")
    return "\n".join(lines)


def filter_table(results) -> str:
    """Markdown: the navigation filter's error against its standard deviation per state
    over [60, T] s, and how far its estimate moves per 0.1 s (what the controller sees
    change between its samples). The estimate recorded at row k + 1 was made at t_k."""
    from navigation_fmu.core import STATE_NAMES

    keep = results["time"][:-1] >= 60.0 - 1e-9
    lines = ["| state | RMS error | mean sd | normalised error squared | jump per 0.1 s |",
             "|---|---|---|---|---|"]
    for name in STATE_NAMES:
        error = (results[f"navigation.{name}"][1:] - results[f"plant.{name}"][:-1])[keep]
        sd = results[f"navigation.sd_{name}"][1:][keep]
        jump = error[10:] - error[:-10]
        lines.append(f"| {name} | {np.sqrt(np.mean(error**2)):.3g} | {np.mean(sd):.3g} | "
                     f"{np.mean((error / sd) ** 2):.2f} | {np.std(jump):.3g} |")
    return "\n".join(lines)


def estimate_drift(results, sc: RealisticScenario) -> str:
    """Markdown: each estimate of ARC in the loop ``sc`` over [60, T] s, against its
    projection bounds and, where the plant has it, its true value (W and sigma_w only as
    their sum, the identifiable figure)."""
    p = derive(sc.controller)  # the bounds in use
    t = results["time"]
    window = t >= 60.0 - 1e-9
    truth = {"m_u": sc.vehicle.m_u, "m_v": sc.vehicle.m_v, "m_r": sc.vehicle.m_r,
             "m_w": sc.vehicle.m_w, "sigma_u": sc.disturbance.sigma_u,
             "sigma_v": sc.disturbance.sigma_v, "sigma_r": sc.disturbance.sigma_r}
    lines = ["| estimate | bounds | true | at 60 s | min / max over the window | at the end "
             "| share of the window at a bound |", "|---|---|---|---|---|---|---|"]
    for name in THETA_NAMES:
        series = results[f"controller.{name}_hat"][window]
        low, high = getattr(p, f"{name}_min"), getattr(p, f"{name}_max")
        at_bound = np.mean((series <= low + 1e-12) | (series >= high - 1e-12))
        true = truth.get(name)
        lines.append(f"| {name} | [{low:g}, {high:g}] | "
                     f"{'-' if true is None else f'{true:g}'} | {series[0]:.2f} | "
                     f"{series.min():.2f} / {series.max():.2f} | {series[-1]:.2f} | "
                     f"{100 * at_bound:.0f} % |")
    total = (results["controller.W_hat"] + results["controller.sigma_w_hat"])[window]
    lines.append(f"| W + sigma_w | - | {sc.vehicle.W + sc.disturbance.sigma_w:g} | "
                 f"{total[0]:.2f} | {total.min():.2f} / {total.max():.2f} | "
                 f"{total[-1]:.2f} | - |")
    return "\n".join(lines)


def main(out=None, workers: int = 2, stop_time: float = 300.0, quiet: bool = False) -> str:
    """The tables as markdown (written to ``out`` if given); a progress bar on a terminal
    unless ``quiet``."""
    sc = RealisticScenario(stop_time=stop_time)
    results = simulate(sc)
    text = ("## ARC against LOS + PID over noise, lag and period\n\n"
            + table(run_all(workers, stop_time, quiet))
            + "\n\n## The navigation filter in systems/realistic.ssd's loop (ARC)\n\n"
            + filter_table(results)
            + "\n\n## The estimates in systems/realistic.ssd's loop\n\n"
            + estimate_drift(results, sc) + "\n")
    if out is not None:
        from pathlib import Path

        Path(out).write_text(text)
    return text


if __name__ == "__main__":
    print(main())
