"""The paper scenario as an in-process closed loop of the three pure cores, no FMI.

Same sampling as the co-simulation with the controller stepping first (Gauss-Seidel order
controller -> plant, reference): at each communication point t_k the controller samples
the plant state and the reference at t_k and computes the thrust, which the plant holds
over [t_k, t_k + h]. Recorded like the co-simulation master records: at t_k the plant and
reference outputs at t_k and the controller outputs of its latest step (those computed at
t_{k-1}, held over [t_{k-1}, t_k]; before the first step, its initial outputs).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from controller_fmu import OUTPUTS, ARCController, ARCParameters
from master.simulation import communication_time
from plant_fmu.core import STATE_NAMES, AUVPlantModel, Disturbance, VehicleParameters
from reference_fmu.core import OUTPUT_NAMES, Helix


@dataclass
class Scenario:
    """Everything one run needs; defaults: the paper's scenario, Section IV."""

    vehicle: VehicleParameters = field(default_factory=VehicleParameters)
    disturbance: Disturbance = field(default_factory=Disturbance)
    helix: Helix = field(default_factory=Helix)
    controller: ARCParameters = field(default_factory=ARCParameters)
    initial_state: tuple[float, ...] = (0.0,) * 8
    h_max: float = 0.001
    stop_time: float = 300.0
    step: float = 0.01


def simulate(scenario: Scenario | None = None) -> dict[str, np.ndarray]:
    """Run ``scenario``; return ``time`` and one array per ``component.variable``, named
    as in the co-simulation's results (plant.x, reference.x_d, controller.tau_u, ...)."""
    sc = scenario or Scenario()
    plant = AUVPlantModel(sc.vehicle, sc.disturbance, tuple(sc.initial_state), sc.h_max)
    controller = ARCController(sc.controller)
    n = round(sc.stop_time / sc.step)
    if abs(n * sc.step - sc.stop_time) > 1e-9 * max(1.0, sc.stop_time):
        raise ValueError(f"stop time {sc.stop_time} is not a multiple of the step {sc.step}")
    states = np.empty((n + 1, 8))
    refs = np.empty((n + 1, 12))
    outs = np.empty((n + 1, len(OUTPUTS)))
    states[0] = plant.state
    refs[0] = sc.helix.evaluate(0.0)
    outs[0] = [controller.outputs[name] for name in OUTPUTS]
    for k in range(n):
        # communication points and steps as the master makes them
        t = communication_time(k, 0.0, sc.step)
        h = communication_time(k + 1, 0.0, sc.step) - t
        out = controller.step(t, h, plant.state, refs[k])
        plant.step(t, h, out["tau_u"], out["tau_r"], out["tau_w"])
        states[k + 1] = plant.state
        refs[k + 1] = sc.helix.evaluate(t + h)  # as the FMU does
        outs[k + 1] = [out[name] for name in OUTPUTS]
    results = {"time": np.array([communication_time(k, 0.0, sc.step) for k in range(n + 1)])}
    results |= {f"plant.{name}": states[:, i] for i, name in enumerate(STATE_NAMES)}
    results |= {f"reference.{name}": refs[:, i] for i, name in enumerate(OUTPUT_NAMES)}
    results |= {f"controller.{name}": outs[:, i] for i, name in enumerate(OUTPUTS)}
    return results


def with_parameters(scenario: Scenario, parameters: dict[str, float | bool]) -> Scenario:
    """``scenario`` with values given as ``component.name`` (components ``plant``,
    ``reference``, ``controller``, as in the co-simulation's system file)."""
    from dataclasses import fields, replace

    groups: dict[str, dict[str, float | bool]] = {}
    for key, value in parameters.items():
        component, _, name = key.partition(".")
        groups.setdefault(component, {})[name] = value
    unknown = set(groups) - {"plant", "reference", "controller"}
    if unknown:
        raise KeyError(f"unknown component(s) {sorted(unknown)}: use plant, reference, "
                       "controller")
    plant = dict(groups.get("plant", {}))
    changes: dict = {}
    for target, spec in (("vehicle", VehicleParameters), ("disturbance", Disturbance)):
        names = {f.name for f in fields(spec)}
        picked = {k: plant.pop(k) for k in list(plant) if k in names}
        if picked:
            changes[target] = replace(getattr(scenario, target), **picked)
    state = list(scenario.initial_state)
    for i, name in enumerate(STATE_NAMES):
        if f"{name}0" in plant:
            state[i] = plant.pop(f"{name}0")
    changes["initial_state"] = tuple(state)
    if "h_max" in plant:
        changes["h_max"] = plant.pop("h_max")
    if plant:
        raise KeyError(f"plant has no parameter(s) {sorted(plant)}")
    for component, target in (("reference", "helix"), ("controller", "controller")):
        if groups.get(component):
            current = getattr(scenario, target)
            names = {f.name for f in fields(current)}
            wrong = set(groups[component]) - names
            if wrong:
                raise KeyError(f"{component} has no parameter(s) {sorted(wrong)}")
            changes[target] = replace(current, **groups[component])
    return replace(scenario, **changes)


def scenario_parameters(scenario: Scenario) -> dict[str, float | bool]:
    """The values of ``scenario`` that differ from the paper's, as ``component.name``
    for the co-simulation's system file (the inverse of :func:`with_parameters`), so that
    a scenario defined here can be run on any system of these components, the C twins'
    (systems/paper_native.ssd) included."""
    from dataclasses import fields

    default, values = Scenario(), {}
    for component, target in (("plant", "vehicle"), ("plant", "disturbance"),
                              ("reference", "helix"), ("controller", "controller")):
        for f in fields(getattr(scenario, target)):
            value = getattr(getattr(scenario, target), f.name)
            if value != getattr(getattr(default, target), f.name):
                values[f"{component}.{f.name}"] = value
    for name, value, was in zip(STATE_NAMES, scenario.initial_state, default.initial_state):
        if value != was:
            values[f"plant.{name}0"] = value
    if scenario.h_max != default.h_max:
        values["plant.h_max"] = scenario.h_max
    return values
