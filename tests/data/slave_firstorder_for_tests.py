"""Test FMU: dx/dt = -a x + b u, y = x, exact for an input held over the step."""

import math

from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import check_inputs, positive


class FirstOrder(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.add_parameter("a", 1.0, "rate [1/s]")
        self.add_parameter("b", 1.0, "input gain [1]")
        self.add_parameter("x0", 0.0, "initial state")
        self.add_input("u", 0.0, "input")
        self.add_output("y", 0.0, "state")

    def initialize(self):
        positive("a", self.a)
        self.y = self.x0

    def step(self, t, h):
        check_inputs(["u"], [self.u], t)
        phi = math.exp(-self.a * h)
        self.y = phi * self.y + (1.0 - phi) / self.a * self.b * self.u
