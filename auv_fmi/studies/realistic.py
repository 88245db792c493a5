"""The realistic loop in process on the pure cores, no FMI: the reference, the sensors,
the navigation filter, a controller at its own period, the thrusters, the ocean current
and the plant.

The loop is the one ``systems/realistic.ssd`` describes, taken from the same description
(auv_fmi.studies.systems: its connections and its order sensors -> navigation ->
controller -> thrusters -> plant -> current -> reference), and run by the in-process
engine's pure-core mode (auv_fmi.running.cores) with the master's sampling rules: at
each communication point t_k the sensors measure the plant state at t_k, the filter
estimates it, the controller (every ``controller_period``, over [t_k, t_k+n]) samples
the estimate and the reference at t_k, the thrusters turn the held command into the
thrust over [t_k, t_k+1], and the plant integrates that interval in the current of t_k.
tests/test_realistic.py checks it against the co-simulation bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from auv_fmi.running import cores
from auv_fmi.running.cores import (
    ControllerBlock,
    CurrentBlock,
    NavigationBlock,
    PlantBlock,
    ReferenceBlock,
    SensorsBlock,
    ThrustersBlock,
)
from auv_fmi.running.engine import Timing
from auv_fmi.studies.closed_loop import LoopScenario
from auv_fmi.studies.systems import (
    CHANNEL_TIMES,
    ORDER,
    REALISTIC_ARC,
    REALISTIC_NAVIGATION,
    SPECIFIC_FORCE,
    STATE,
    connections,
)
from controller_fmu import ARCController, ARCParameters
from current_fmu.core import OUTPUTS as CURRENT_OUTPUTS
from current_fmu.core import CurrentParameters, OceanCurrent
from lospid_fmu.core import LOSPIDController, LOSPIDParameters
from navigation_fmu.core import NavigationFilter, NavigationParameters
from plant_fmu.core import AUVPlantModel
from sensors_fmu.core import NavigationSensors, SensorParameters
from thruster_fmu.core import ThrusterParameters, Thrusters

__all__ = ["REALISTIC_ARC", "REALISTIC_NAVIGATION", "RealisticScenario", "simulate"]


@dataclass
class RealisticScenario(LoopScenario):
    """One run of the realistic loop, every component's parameters (switched off by
    their own settings, as in the system file: ``NavigationParameters(enabled=False)``
    passes the measurements on, zero lags give instant thrust, a zero speed no
    current)."""

    controller: ARCParameters | LOSPIDParameters = field(
        default_factory=lambda: ARCParameters(**REALISTIC_ARC))
    controller_period: float = 0.1
    sensors: SensorParameters = field(default_factory=SensorParameters)
    navigation: NavigationParameters = field(
        default_factory=lambda: NavigationParameters(**REALISTIC_NAVIGATION))
    thrusters: ThrusterParameters = field(default_factory=ThrusterParameters)
    current: CurrentParameters = field(default_factory=CurrentParameters)


def simulate(sc: RealisticScenario) -> dict[str, np.ndarray]:
    """Run ``sc``; return ``time`` and one array per ``component.variable``."""
    timing = Timing.over(sc.stop_time, sc.step)
    every = round(sc.controller_period / sc.step)
    if every < 1 or abs(every * sc.step - sc.controller_period) > 1e-9:
        raise ValueError(f"controller period {sc.controller_period} is not a multiple of "
                         f"the step {sc.step}")
    lospid = isinstance(sc.controller, LOSPIDParameters)
    controller = LOSPIDController(sc.controller) if lospid else ARCController(sc.controller)
    blocks = {
        "sensors": SensorsBlock(NavigationSensors(sc.sensors)),
        "navigation": NavigationBlock(NavigationFilter(sc.navigation),
                                      (*STATE, *SPECIFIC_FORCE), CHANNEL_TIMES),
        "controller": ControllerBlock(controller, estimates=not lospid),
        "thrusters": ThrustersBlock(Thrusters(sc.thrusters)),
        "plant": PlantBlock(AUVPlantModel(sc.vehicle, sc.disturbance,
                                          tuple(sc.initial_state), sc.h_max),
                            accelerations=True),
        "current": CurrentBlock(OceanCurrent(sc.current)),
        "reference": ReferenceBlock(sc.helix),
    }
    return cores.run(blocks, connections(), ORDER, timing,
                     {"plant": None, "reference": None, "controller": None, "sensors": None,
                      "navigation": None, "thrusters": None, "current": CURRENT_OUTPUTS},
                     every={"controller": every})
