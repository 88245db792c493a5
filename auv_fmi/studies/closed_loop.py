"""The paper scenario in process on the three pure cores, no FMI.

The loop is systems/paper.ssd's (auv_fmi.studies.systems: PAPER_CONNECTIONS, and its
Gauss-Seidel order controller -> reference -> plant), run by the in-process engine's
pure-core mode (auv_fmi.running.cores) with the master's sampling rules: at each
communication point t_k the controller samples the plant state and the reference at t_k
and computes the thrust, which the plant holds over [t_k, t_k + h]. Recorded like the
co-simulation master records: at t_k the plant and reference outputs at t_k and the
controller outputs of its latest step (those computed at t_{k-1}, held over
[t_{k-1}, t_k]; before the first step, its initial outputs).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from auv_fmi.running import cores
from auv_fmi.running.cores import ControllerBlock, PlantBlock, ReferenceBlock
from auv_fmi.running.engine import Timing
from auv_fmi.studies.systems import PAPER_CONNECTIONS, PAPER_ORDER
from controller_fmu import OUTPUTS, ARCController, ARCParameters
from plant_fmu.core import STATE_NAMES, AUVPlantModel, Disturbance, VehicleParameters
from reference_fmu.core import OUTPUT_NAMES, Helix


@dataclass
class LoopScenario:
    """What every in-process loop of the plant needs: the vehicle, its disturbance, the
    reference, the start, the plant's integration step and the run's horizon."""

    vehicle: VehicleParameters = field(default_factory=VehicleParameters)
    disturbance: Disturbance = field(default_factory=Disturbance)
    helix: Helix = field(default_factory=Helix)
    initial_state: tuple[float, ...] = (0.0,) * 8
    h_max: float = 0.001
    stop_time: float = 300.0
    step: float = 0.01


@dataclass
class Scenario(LoopScenario):
    """Everything one run needs; defaults: the paper's scenario, Section IV."""

    controller: ARCParameters = field(default_factory=ARCParameters)


def simulate(scenario: Scenario | None = None) -> dict[str, np.ndarray]:
    """Run ``scenario``; return ``time`` and one array per ``component.variable``, named
    as in the co-simulation's results (plant.x, reference.x_d, controller.tau_u, ...)."""
    sc = scenario or Scenario()
    timing = Timing.over(sc.stop_time, sc.step)
    blocks = {
        "controller": ControllerBlock(ARCController(sc.controller)),
        "reference": ReferenceBlock(sc.helix),
        "plant": PlantBlock(AUVPlantModel(sc.vehicle, sc.disturbance,
                                          tuple(sc.initial_state), sc.h_max)),
    }
    return cores.run(blocks, PAPER_CONNECTIONS, PAPER_ORDER,
                     timing,
                     {"plant": STATE_NAMES, "reference": OUTPUT_NAMES, "controller": OUTPUTS})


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
