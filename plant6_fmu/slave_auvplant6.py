"""pythonfmu slave ``AUVPlant6``: maps FMI ports and parameters onto plant6_fmu.core.

Its ports are the 4-DOF plant's under the same names (so that the controller, the
sensors and ``auv-fmi report`` connect unchanged), plus the sway force and the roll and
pitch moments of the body wrench, and roll, pitch and their rates. The file name is
unique among the project's FMUs (pythonfmu FMUs in one process share one interpreter).
"""

from dataclasses import fields

import numpy as np

from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs
from plant6_fmu.core import (
    BLUEROV2_HEAVY,
    INPUT_NAMES,
    OUTPUT_NAMES,
    STATE_NAMES,
    Plant6Model,
    Vehicle6Parameters,
)

INPUTS = {
    "tau_u": "body force X, surge [N]", "tau_v": "body force Y, sway [N]",
    "tau_w": "body force Z, heave, down [N]", "tau_p": "body moment K, roll [N m]",
    "tau_q": "body moment M, pitch [N m]", "tau_r": "body moment N, yaw [N m]",
    "current_x": "ocean current velocity, NED x [m/s]; the damping and the added mass act "
                 "on the velocity relative to the water",
    "current_y": "ocean current velocity, NED y [m/s]",
    "current_z": "ocean current velocity, NED z, down [m/s]",
}
STATE_TEXT = {
    "x": "NED x position [m]", "y": "NED y position [m]", "z": "depth, positive down [m]",
    "phi": "roll [rad]", "theta": "pitch [rad]", "psi": "heading [rad], not wrapped",
    "u": "surge velocity [m/s]", "v": "sway velocity [m/s]", "w": "heave velocity [m/s]",
    "p": "roll rate [rad/s]", "q": "pitch rate [rad/s]", "r": "yaw rate [rad/s]",
}
RATE_TEXT = {"udot": "du/dt [m/s2]", "vdot": "dv/dt [m/s2]", "rdot": "dr/dt [rad/s2]",
             "wdot": "dw/dt [m/s2]"}
#: the unit of each parameter (Fossen's notation), for its description
UNITS = {"m": "kg", "volume": "m3", "rho": "kg/m3", "g": "m/s2", "I": "kg m2",
         "udot": "kg", "vdot": "kg", "wdot": "kg", "pdot": "kg m2", "qdot": "kg m2",
         "rdot": "kg m2", "linear": "N s/m", "linear_rotation": "N m s",
         "quadratic": "N s2/m2", "quadratic_rotation": "N m s2", "position": "m"}


def _unit(name: str) -> str:
    if name in ("m", "volume", "rho", "g"):
        return UNITS[name]
    if name.startswith("I_"):
        return UNITS["I"]
    if name[1:2] == "_" and name[:1] in "xyz":
        return UNITS["position"]
    suffix = name.split("_")[1]
    if suffix.endswith("dot"):
        return UNITS[suffix]
    rotation = name[0] in "KMN"
    kind = "quadratic" if len(suffix) == 2 else "linear"
    return UNITS[f"{kind}_rotation" if rotation else kind]


class AUVPlant6(Fmi2Slave):
    """6-DOF underwater vehicle, Fossen's vectorial model; RK4 with internal step <=
    h_max. Default vehicle: the BlueROV2 Heavy (von Benzon et al. 2022)."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = "6-DOF underwater vehicle (Fossen's vectorial model), a body wrench in"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for f in fields(Vehicle6Parameters):
            self.add_parameter(f.name, getattr(BLUEROV2_HEAVY, f.name),
                               f"{f.name} [{_unit(f.name)}] (Fossen's notation)")
        for name in STATE_NAMES:
            self.add_parameter(f"{name}0", 0.0, f"initial {STATE_TEXT[name]}")
        self.add_parameter("h_max", 0.001, "largest internal RK4 step [s]")
        for name in INPUT_NAMES:
            self.add_input(name, 0.0, INPUTS[name])
        for name in OUTPUT_NAMES:
            self.add_output(name, 0.0, STATE_TEXT.get(name) or
                            f"{RATE_TEXT[name]} at the end of the step")
        self.model = None

    def initialize(self) -> None:
        self.model = Plant6Model(self.values_of(Vehicle6Parameters),
                                 tuple(getattr(self, f"{n}0") for n in STATE_NAMES),
                                 self.h_max)
        self._publish()

    def _inputs(self) -> tuple[tuple[float, ...], tuple[float, float, float]]:
        values = tuple(getattr(self, name) for name in INPUT_NAMES)
        return values[:6], values[6:]

    def step(self, t: float, h: float) -> None:
        tau, current = self._inputs()
        check_inputs(INPUTS, tau + current, t)
        self.model.step(t, h, tau, current)
        self._publish()

    def _publish(self) -> None:
        tau, current = self._inputs()
        for name, value in self.model.outputs(tau, current).items():
            setattr(self, name, value)

    def save_core(self) -> dict:
        return {"state": self.model.state.tolist() if self.model else None}

    def restore_core(self, state: dict) -> None:
        if state["state"] is not None:
            if self.model is None:
                self.initialize()
            self.model.state = np.array(state["state"])
