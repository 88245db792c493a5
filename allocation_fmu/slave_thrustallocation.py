"""pythonfmu slave ``ThrustAllocation``: maps FMI ports and parameters onto
allocation_fmu.core.

Inputs: the 4-DOF controller's tau_u, tau_r, tau_w and the plant's roll, pitch and their
rates; outputs: the eight T200 commands V_1 .. V_8 and the wrench they are allocated for
(the roll and pitch moments of the attitude hold, and the share of the demand delivered
after saturation). do_step(t, h) allocates the inputs at t and holds the commands over
[t, t + h]: it steps after the controller and before the thrusters.
"""

from dataclasses import fields

from allocation_fmu.core import Allocation, AllocationParameters, commands_for
from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs
from t200_fmu.core import COMMANDS

INPUTS = {"tau_u": "surge force demanded by the controller [N]",
          "tau_r": "yaw moment demanded by the controller [N m]",
          "tau_w": "heave force demanded by the controller, down [N]",
          "phi": "roll [rad]", "theta": "pitch [rad]", "p": "roll rate [rad/s]",
          "q": "pitch rate [rad/s]"}
PARAMETERS = {
    "omega": "natural frequency of the roll and pitch hold [rad/s]",
    "zeta": "damping ratio of the roll and pitch hold [1]",
    # the vehicle's inertias the hold is designed from (the 6-DOF plant's names)
    "I_x": "roll inertia [kg m2]", "I_y": "pitch inertia [kg m2]",
    "K_pdot": "roll added inertia (Fossen's sign, <= 0) [kg m2]",
    "M_qdot": "pitch added inertia (Fossen's sign, <= 0) [kg m2]"}


class ThrustAllocation(Fmi2Slave):
    """Weighted pseudo-inverse allocation of the 4-DOF controller's forces and a roll and
    pitch hold onto the BlueROV2 Heavy's eight T200 thrusters (allocation_fmu.core)."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = ("Thrust allocation with roll and pitch hold for the BlueROV2 Heavy's "
                   "eight T200 thrusters")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        default = AllocationParameters()
        for f in fields(AllocationParameters):
            self.add_parameter(f.name, getattr(default, f.name), PARAMETERS.get(f.name) or
                               f"allocation weight of T{f.name[-1]}: larger, less used [1]")
        for name, text in INPUTS.items():
            self.add_input(name, 0.0, text)
        for i, name in enumerate(COMMANDS, 1):
            self.add_output(name, 0.0, f"normalised command of T{i} [1]")
        self.add_output("tau_p", 0.0, "roll moment demanded by the attitude hold [N m]")
        self.add_output("tau_q", 0.0, "pitch moment demanded by the attitude hold [N m]")
        self.add_output("share", 1.0, "share of the demanded wrench delivered, 1 unless a "
                        "thrust saturates [1]")
        self.allocation = None

    def initialize(self) -> None:
        self.allocation = Allocation(self.values_of(AllocationParameters))
        self._publish()

    def step(self, t: float, h: float) -> None:
        check_inputs(INPUTS, [getattr(self, name) for name in INPUTS], t)
        self._publish()

    def _publish(self) -> None:
        demand = self.allocation.wrench(*(getattr(self, name) for name in INPUTS))
        thrusts, self.share = self.allocation.allocate(demand)
        for name, value in zip(COMMANDS, commands_for(thrusts)):
            setattr(self, name, value)
        self.tau_p, self.tau_q = float(demand[3]), float(demand[4])

    def restore_core(self, state: dict) -> None:
        if self.allocation is None:  # no hidden state: the allocation is memoryless
            self.initialize()
