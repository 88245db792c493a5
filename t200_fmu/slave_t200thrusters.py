"""pythonfmu slave ``T200Thrusters``: maps FMI ports onto t200_fmu.core.

Inputs: the eight normalised commands V_1 .. V_8 in [-1, 1] (ArduSub's numbering, T1-T4
horizontal, T5-T8 vertical); outputs: each thruster's delivered thrust and the body
wrench they make, under the 6-DOF plant's input names (tau_u .. tau_r), so that the
thrusters drop in between the allocation and the plant. Timing as the project's other
thrusters: do_step(t, h) takes the commands held over [t, t + h] and outputs the mean
thrust over that interval, which the plant holds over it.
"""

import numpy as np

from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs
from t200_fmu.core import COMMANDS, Motors, T200Parameters, configuration

THRUSTS = tuple(f"thrust_{i}" for i in range(1, 9))
WRENCH = {"tau_u": "body force X, surge [N]", "tau_v": "body force Y, sway [N]",
          "tau_w": "body force Z, heave, down [N]", "tau_p": "body moment K, roll [N m]",
          "tau_q": "body moment M, pitch [N m]", "tau_r": "body moment N, yaw [N m]"}


class T200Thrusters(Fmi2Slave):
    """The BlueROV2 Heavy's eight T200 thrusters: von Benzon et al. (2022)'s thrust curve
    (their eq. (18)) through their third-order motor and propeller dynamics, in the
    published geometry (t200_fmu.core)."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = ("Eight Blue Robotics T200 thrusters of the BlueROV2 Heavy: thrust "
                   "curve, motor dynamics, body wrench")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.add_parameter("h_max", T200Parameters().h_max, "largest internal RK4 step of "
                           "the motor dynamics [s]")
        for i, name in enumerate(COMMANDS, 1):
            self.add_input(name, 0.0, f"normalised command of thruster T{i}, from -1 to 1 "
                           "(beyond: clipped) [1]")
        for i, name in enumerate(THRUSTS, 1):
            self.add_output(name, 0.0, f"thrust of T{i} along its axis, mean over the "
                            "step [N]")
        for name, text in WRENCH.items():
            self.add_output(name, 0.0, f"{text} of the eight thrusts, mean over the step")
        self.B = configuration()
        self.motors = None

    def initialize(self) -> None:
        self.motors = Motors(self.values_of(T200Parameters).h_max)  # at rest: no thrust

    def step(self, t: float, h: float) -> None:
        commands = [getattr(self, name) for name in COMMANDS]
        check_inputs(COMMANDS, commands, t)
        self._publish(self.motors.step(h, commands))

    def _publish(self, thrusts: np.ndarray) -> None:
        for name, value in zip(THRUSTS, thrusts.tolist()):
            setattr(self, name, value)
        for name, value in zip(WRENCH, (self.B @ thrusts).tolist()):
            setattr(self, name, value)

    def save_core(self) -> dict:
        if self.motors is None:
            return {"states": None}
        return {"states": self.motors.states.tolist(), "thrusts": self.motors.thrusts.tolist()}

    def restore_core(self, state: dict) -> None:
        if state["states"] is None:
            return
        self.motors = Motors(self.h_max)
        self.motors.states = np.array(state["states"])
        self.motors.thrusts = np.array(state["thrusts"])
