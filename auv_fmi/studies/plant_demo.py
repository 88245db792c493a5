"""Simulate the AUVPlant FMU alone with fmpy for a fixed thrust and print its final state.

A smoke test of the built FMU that needs nothing but fmpy: surge thrust 200 N, yaw moment
10 N m, heave thrust 20 N, the default vehicle and disturbance, 60 s at a 0.01 s step.
"""

from __future__ import annotations

from pathlib import Path

import fmpy

STATE = ("x", "y", "z", "psi", "u", "v", "r", "w")
INPUTS = {"tau_u": 200.0, "tau_r": 10.0, "tau_w": 20.0}


def run(fmu: Path, stop_time: float = 60.0, step: float = 0.01) -> dict[str, float]:
    """Simulate ``fmu`` with constant INPUTS; return the final values of STATE."""
    result = fmpy.simulate_fmu(str(fmu), stop_time=stop_time, output_interval=step,
                               start_values=INPUTS, output=list(STATE), fmi_type="CoSimulation")
    return {name: float(result[name][-1]) for name in STATE}


def main(fmu: Path, stop_time: float = 60.0) -> int:
    final = run(fmu, stop_time)
    inputs = ", ".join(f"{k} = {v:g}" for k, v in INPUTS.items())
    print(f"{fmu.name} driven by fmpy for {stop_time:g} s with {inputs}:")
    print("  " + "  ".join(f"{name} = {value:.6f}" for name, value in final.items()))
    return 0
