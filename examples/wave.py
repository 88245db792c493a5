"""A wave's sway force on the vehicle, for the plant's input ext_v (docs/exporting.md)."""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Wave(Fmi2Slave):
    """ext_v = amplitude sin(omega t): a regular wave's first-order sway force."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.amplitude, self.omega, self.ext_v = 20.0, 0.5, 0.0
        self.register_variable(Real("amplitude", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed))
        self.register_variable(Real("omega", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed))
        self.register_variable(Real("ext_v", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.ext_v = self.amplitude * math.sin(self.omega * (current_time + step_size))
        return True
