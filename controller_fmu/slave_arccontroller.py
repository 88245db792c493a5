"""pythonfmu slave ``ARCController``: maps FMI ports and parameters onto
controller_fmu.core.ARCController.

Sampling: do_step(t, h) uses the inputs present at t (plant state and reference, which
the master must supply at the same instant t), updates filters and estimates, and outputs
the thrust for [t, t + h], held over the step. Before the first step the outputs are those
of a controller that has not sampled yet: zero thrust, the initial estimates.
"""

from dataclasses import fields

from controller_fmu.core import (
    ESTIMATE_INPUTS,
    INPUT_UNITS,
    OUTPUTS,
    REFERENCE_INPUTS,
    STATE_INPUTS,
)
from controller_fmu.core import ARCController as ARCCore
from controller_fmu.parameters import BOOLEAN_NAMES, THETA_UNITS, ARCParameters, description
from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs

INPUT_TEXT = {
    "x": "plant x [m]", "y": "plant y [m]", "z": "plant depth, down [m]",
    "psi": "plant heading [rad]", "u": "plant surge velocity [m/s]",
    "v": "plant sway velocity [m/s]", "r": "plant yaw rate [rad/s]",
    "w": "plant heave velocity [m/s]",
}
OUTPUT_TEXT = {
    "tau_u": "surge thrust, after the limit [N]", "tau_r": "yaw moment, after the limit [N m]",
    "tau_w": "heave thrust, after the limit [N]",
    "stage": "soft-switch weight: 1 approaching, 0 tracking [1]",
    "rho_e": "distance error rho_e, blended eqs (5), (8) [m]",
    "gamma_e": "course error gamma_e, blended eqs (6), (9) [rad]",
    "z_e": "depth error z_e, eq (7) [m]", "e_u": "surge speed error, eq (10) [m/s]",
    "e_r": "yaw-rate error, eq (11) [rad/s]", "e_w": "heave speed error, eq (12) [m/s]",
}
INPUT_TEXT |= {name: f"reference {name} [{INPUT_UNITS[name]}]" for name in REFERENCE_INPUTS}
INPUT_TEXT |= {
    "udot": "surge acceleration, used if acceleration_inputs",
    "vdot": "sway acceleration, used if acceleration_inputs",
    "rdot": "yaw acceleration, used if acceleration_inputs",
    "wdot": "heave acceleration, used if acceleration_inputs",
    "f_u": "unmodelled surge force (a navigation filter's), used if force_inputs",
    "f_v": "unmodelled sway force (a navigation filter's), used if force_inputs",
    "f_r": "unmodelled yaw moment (a navigation filter's), used if force_inputs",
    "f_w": "unmodelled heave force (a navigation filter's), used if force_inputs",
}
INPUT_TEXT |= {name: f"{INPUT_TEXT[name]} [{INPUT_UNITS[name]}]" for name in ESTIMATE_INPUTS}
INPUTS = STATE_INPUTS + REFERENCE_INPUTS + ESTIMATE_INPUTS


class ARCController(Fmi2Slave):
    """Adaptive robust trajectory-tracking controller, paper Section III."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = "ARC + backstepping trajectory tracking for an underactuated 4-DOF AUV"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        default = ARCParameters()
        for f in fields(ARCParameters):
            value = getattr(default, f.name)
            if f.name in BOOLEAN_NAMES:
                self.add_boolean_parameter(f.name, value, description(f.name))
            else:
                self.add_parameter(f.name, value, description(f.name))
        for name in INPUTS:
            self.add_input(name, 0.0, INPUT_TEXT[name])
        self.core = ARCCore(default)
        for name in OUTPUTS:
            theta = name.removesuffix("_hat")
            text = OUTPUT_TEXT.get(name) or f"estimate of {theta} [{THETA_UNITS.get(theta)}]"
            self.add_output(name, self.core.outputs[name], text)

    def initialize(self) -> None:
        self.core = ARCCore(self.values_of(ARCParameters))
        self._publish(self.core.outputs)

    def save_core(self) -> dict:
        return self.core.save()

    def restore_core(self, state: dict) -> None:
        self.core = ARCCore(self.values_of(ARCParameters))
        self.core.restore(state)

    def step(self, t: float, h: float) -> None:
        values = [getattr(self, name) for name in INPUTS]
        check_inputs(INPUTS, values, t)
        self._publish(self.core.step(t, h, values[:8], values[8:20], values[20:]))

    def _publish(self, outputs: dict) -> None:
        for name, value in outputs.items():
            setattr(self, name, value)
