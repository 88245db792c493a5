"""A first-order low-pass of its input that keeps its own state (numpy, and a helper
module shipped with --project-files)."""

import numpy as np
from lowpass_gain import gain
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Smoothed(Fmi2Slave):
    """y' = (u - y) / time_constant, exact over each step; the filter's state is an array
    of its own, saved and restored with the FMU state."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time_constant, self.u, self.y = 0.5, 1.0, 0.0
        self.state = np.zeros(1)
        self.register_variable(Real("time_constant", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed))
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.state += gain(step_size, self.time_constant) * (self.u - self.state)
        self.y = float(self.state[0])
        return True

    def _get_fmu_state(self):
        return {"variables": super()._get_fmu_state(), "state": self.state.tolist()}

    def _set_fmu_state(self, state):
        super()._set_fmu_state(state["variables"])
        self.state = np.array(state["state"])
