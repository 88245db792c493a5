"""pythonfmu slave ``LOSPIDController``: the same ports as ARCController (the inputs it
does not use are accepted and ignored), so that an SSP file swaps one for the other."""

from dataclasses import fields

from controller_fmu.core import ESTIMATE_INPUTS, INPUT_UNITS, REFERENCE_INPUTS, STATE_INPUTS
from fmu_common.slave import PAPER_EXPERIMENT
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs
from lospid_fmu.core import LOSPIDController as LOSPIDCore
from lospid_fmu.core import LOSPIDParameters

UNITS = {"switch_distance": "m", "lookahead": "m", "k_at": "1/s", "u_max": "m/s",
         "kp_u": "N s/m", "ki_u": "N/m", "kp_psi": "N m/rad", "ki_psi": "N m/rad s",
         "kd_psi": "N m s/rad", "kp_z": "N/m", "ki_z": "N/m s", "kd_z": "N s/m",
         "integral_limit_u": "N", "integral_limit_psi": "N m", "integral_limit_z": "N",
         "tau_u_max": "N", "tau_r_max": "N m", "tau_w_max": "N"}
INPUTS = STATE_INPUTS + REFERENCE_INPUTS + ESTIMATE_INPUTS


class LOSPIDController(Fmi2Slave):
    """LOS guidance + PID autopilots (surge speed, heading, depth)."""

    default_experiment = PAPER_EXPERIMENT

    author = "auv-fmi"
    description = "Line-of-sight guidance with PID autopilots: a baseline for ARCController"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        default = LOSPIDParameters()
        for f in fields(LOSPIDParameters):
            self.add_parameter(f.name, getattr(default, f.name), f"{f.name} [{UNITS[f.name]}]")
        for name in STATE_INPUTS:
            self.add_input(name, 0.0, f"plant {name} [{INPUT_UNITS[name]}]")
        for name in REFERENCE_INPUTS:
            self.add_input(name, 0.0, f"reference {name} [{INPUT_UNITS[name]}]")
        for name in ESTIMATE_INPUTS:  # ARCController's optional inputs: accepted, unused
            self.add_input(name, 0.0, f"{name}, not used [{INPUT_UNITS[name]}]")
        for name, unit in (("tau_u", "N"), ("tau_r", "N m"), ("tau_w", "N")):
            self.add_output(name, 0.0, f"{name} after the limit [{unit}]")
        self.core = LOSPIDCore(default)

    def initialize(self) -> None:
        self.core = LOSPIDCore(self.values_of(LOSPIDParameters))

    def save_core(self) -> dict:
        return {"integral": list(self.core.integral), "outputs": dict(self.core.outputs)}

    def restore_core(self, state: dict) -> None:
        self.initialize()
        self.core.integral = list(state["integral"])
        self.core.outputs = dict(state["outputs"])

    def step(self, t: float, h: float) -> None:
        values = [getattr(self, name) for name in INPUTS]
        check_inputs(INPUTS, values, t)
        for name, value in self.core.step(t, h, values[:8], values[8:20]).items():
            setattr(self, name, value)
