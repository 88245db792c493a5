"""A slave that refuses a parameter out of its range by raising in do_step."""

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Ranged(Fmi2Slave):
    """y = gain t; gain must be below 10, checked (by raising) at each step."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.gain, self.y = 1.0, 0.0
        self.register_variable(Real("gain", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        if self.gain >= 10.0:
            raise ValueError(f"gain = {self.gain} is out of range: it must be below 10")
        self.y = self.gain * (current_time + step_size)
        return True
