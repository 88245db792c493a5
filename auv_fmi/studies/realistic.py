"""The realistic loop as an in-process loop of the pure cores, no FMI: the reference, the
sensors, the navigation filter, a controller at its own period, the thrusters, the ocean
current and the plant, each optional except the plant, reference and controller.

Same order and sampling as ``systems/realistic.ssd`` under the master (Gauss-Seidel,
order sensors -> navigation -> controller -> thrusters -> plant -> current -> reference,
the controller stepping every ``controller_period`` over [t_k, t_k+n]): at each
communication point t_k the sensors measure the plant state at t_k, the filter estimates
it, the controller (when due) samples the estimate and the reference at t_k, the
thrusters turn the held command into the thrust over [t_k, t_k+1], and the plant
integrates that interval in the current of t_k. Recorded as the master records (outputs
after each component's step). tests/test_realistic.py checks it against the
co-simulation.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from controller_fmu import ARCController, ARCParameters
from controller_fmu.core import ESTIMATE_INPUTS
from current_fmu.core import OUTPUTS as CURRENT_OUTPUTS
from current_fmu.core import CurrentParameters, OceanCurrent
from lospid_fmu.core import LOSPIDController, LOSPIDParameters
from master.simulation import communication_time
from navigation_fmu.core import NavigationFilter, NavigationParameters
from plant_fmu.core import STATE_NAMES, AUVPlantModel, Disturbance, VehicleParameters
from reference_fmu.core import OUTPUT_NAMES, Helix
from sensors_fmu.core import NavigationSensors, SensorParameters
from thruster_fmu.core import AXES, ThrusterParameters, Thrusters

#: What systems/realistic.ssd sets on ARCController (docs/realism.md, "The controller's
#: settings"): the thrusters' lag; as the noise of its inputs, the navigation filter's
#: steady-state standard deviations (its sd_* outputs in the default loop, rounded up);
#: and bounds of +-40 N for the constant world-frame forces, which here carry the
#: current's drag (about 12 N at 0.1 m/s) besides the paper's 10 N.
REALISTIC_ARC = {"thrust_lag": 0.2, "position_noise": 0.01,
                 "depth_noise": 0.005, "heading_noise": 0.0008, "yaw_rate_noise": 0.0005,
                 "velocity_noise": 0.0025, "sigma_u_min": -40.0, "sigma_u_max": 40.0,
                 "sigma_v_min": -40.0, "sigma_v_max": 40.0, "acceleration_inputs": True,
                 "force_inputs": True}
#: the plant's acceleration outputs, recorded as the co-simulation records them
PLANT_RATES = ("udot", "vdot", "rdot", "wdot")
#: What both realistic systems set on the navigation filter: it is given the commanded
#: thrust and lags it as the thrusters do.
REALISTIC_NAVIGATION = {"thrust_lag": 0.2}


@dataclass
class RealisticScenario:
    """One run of the realistic loop; ``None`` leaves a component out (exact state,
    measurements straight into the controller, instant thrust, no current)."""

    vehicle: VehicleParameters = field(default_factory=VehicleParameters)
    disturbance: Disturbance = field(default_factory=Disturbance)
    helix: Helix = field(default_factory=Helix)
    controller: ARCParameters | LOSPIDParameters = field(
        default_factory=lambda: ARCParameters(**REALISTIC_ARC))
    controller_period: float = 0.1
    sensors: SensorParameters | None = field(default_factory=SensorParameters)
    navigation: NavigationParameters | None = field(
        default_factory=lambda: NavigationParameters(**REALISTIC_NAVIGATION))
    thrusters: ThrusterParameters | None = field(default_factory=ThrusterParameters)
    current: CurrentParameters | None = field(default_factory=CurrentParameters)
    initial_state: tuple[float, ...] = (0.0,) * 8
    h_max: float = 0.001
    stop_time: float = 300.0
    step: float = 0.01


def _controller(params):
    return (LOSPIDController(params) if isinstance(params, LOSPIDParameters)
            else ARCController(params))


def simulate(sc: RealisticScenario) -> dict[str, np.ndarray]:
    """Run ``sc``; return ``time`` and one array per ``component.variable``."""
    n = round(sc.stop_time / sc.step)
    every = round(sc.controller_period / sc.step)
    if every < 1 or abs(every * sc.step - sc.controller_period) > 1e-9:
        raise ValueError(f"controller period {sc.controller_period} is not a multiple of "
                         f"the step {sc.step}")
    plant = AUVPlantModel(sc.vehicle, sc.disturbance, tuple(sc.initial_state), sc.h_max)
    controller = _controller(sc.controller)
    sensors = NavigationSensors(sc.sensors) if sc.sensors else None
    navigation = NavigationFilter(sc.navigation) if sc.navigation else None
    thrusters = Thrusters(sc.thrusters) if sc.thrusters else None
    current = OceanCurrent(sc.current) if sc.current else None
    columns: dict[str, list[float]] = {}

    def record(prefix: str, values: dict[str, float]) -> None:
        for name, value in values.items():
            columns.setdefault(f"{prefix}.{name}", []).append(value)

    ref = sc.helix.evaluate(0.0)
    flow = current.outputs if current else {"current_x": 0.0, "current_y": 0.0,
                                            "current_z": 0.0}
    # the plant's accelerations at t0, as the FMU computes them at the end of its
    # initialisation: the thrust inputs at 0, the current's inputs at the start values of
    # OceanCurrent's outputs (the default current; the current FMU initialises after it)
    start_flow = OceanCurrent().outputs
    rates = plant.derivatives(0.0, plant.state, 0.0, 0.0, 0.0, current=(
        start_flow["current_x"], start_flow["current_y"], start_flow["current_z"]))[4:]
    accelerations = (rates[0], rates[1], rates[3])
    truth = dict(zip(STATE_NAMES, plant.state)) | dict(zip(PLANT_RATES, rates))
    # initialisation: every component's initial outputs, as the master propagates them;
    # the sensors report provisionally what they see before the plant's initialisation,
    # its outputs' start values (0)
    measured = (dict(sensors.preview(0.0, (0.0,) * 8, (0.0,) * 3)) if sensors
                else dict(zip(STATE_NAMES, plant.state)))
    estimate = dict(navigation.preview(measured)) if navigation else measured
    command = dict(controller.outputs)
    applied = {f"tau_{a}": 0.0 for a in AXES}
    times = [0.0]

    def record_all() -> None:
        record("plant", truth)
        record("reference", dict(zip(OUTPUT_NAMES, ref)))
        record("controller", command)
        if sensors:
            record("sensors", measured)
        if navigation:
            record("navigation", dict(estimate))
        if thrusters:
            record("thrusters", applied)
        if current:
            record("current", {k: flow[k] for k in CURRENT_OUTPUTS})

    record_all()
    state_names = STATE_NAMES
    for k in range(n):
        t = communication_time(k, 0.0, sc.step)
        t_next = communication_time(k + 1, 0.0, sc.step)
        h = t_next - t
        if sensors:
            measured = sensors.step(t, plant.state, accelerations)
        else:
            measured = dict(zip(state_names, plant.state))
        if navigation:
            estimate = navigation.step(t, measured, (command["tau_u"], command["tau_r"],
                                                     command["tau_w"]))
        else:
            estimate = measured
        if k % every == 0:
            h_c = communication_time(k + every, 0.0, sc.step) - t
            state = [estimate[v] for v in state_names]
            if isinstance(controller, ARCController):  # the filter's accelerations, forces
                command = dict(controller.step(t, h_c, state, ref, [
                    estimate.get(name, 0.0) for name in ESTIMATE_INPUTS]))
            else:
                command = dict(controller.step(t, h_c, state, ref))
        cmd = (command["tau_u"], command["tau_r"], command["tau_w"])
        applied = dict(thrusters.step(t, h, cmd)) if thrusters else dict(
            zip(("tau_u", "tau_r", "tau_w"), cmd))
        held = (flow["current_x"], flow["current_y"], flow["current_z"])
        plant.step(t, h, applied["tau_u"], applied["tau_r"], applied["tau_w"], current=held)
        rates = plant.derivatives(t_next, plant.state, applied["tau_u"], applied["tau_r"],
                                  applied["tau_w"], current=held)[4:]
        accelerations = (rates[0], rates[1], rates[3])
        truth = dict(zip(state_names, plant.state)) | dict(zip(PLANT_RATES, rates))
        if current:
            flow = dict(current.step(t, h))
        ref = sc.helix.evaluate(t_next)
        times.append(t_next)
        record_all()
    results = {"time": np.array(times)}
    results |= {name: np.array(values) for name, values in columns.items()}
    return results
