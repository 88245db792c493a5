"""Test FMU whose step goes wrong at ``fail_at`` in the way ``mode`` says:
1 an output becomes NaN, 2 a Python exception (guarded: fmi2Error), 3 a discarded step,
4 the one step from ``fail_at`` takes 0.2 s of wall time (a slow step)."""

import time

from fmu_common.guard import Status
from fmu_common.slave import GuardedSlave as Fmi2Slave  # pythonfmu finds "(Fmi2Slave):"
from fmu_common.validate import ParameterError


class Faults(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.add_parameter("mode", 0.0, "0 fine, 1 NaN output, 2 exception, 3 discard, "
                           "4 one slow step")
        self.add_parameter("fail_at", 1e9, "time of the fault [s]")
        self.add_input("u", 0.0, "ignored input")
        self.add_output("y", 0.0, "time at the end of the step [s]")

    def initialize(self):
        if self.mode not in (0, 1, 2, 3, 4):
            raise ParameterError(f"parameter mode = {self.mode:g} is not one of 0, 1, 2, 3, 4")

    def step(self, t, h):
        if self.mode == 4 and abs(t - self.fail_at) < 1e-9:
            time.sleep(0.2)
        elif t >= self.fail_at - 1e-12:
            if self.mode == 1:
                self.y = float("nan")
                return None
            if self.mode == 2:
                raise ZeroDivisionError("the model divided by zero")
            if self.mode == 3:
                self.log(f"step at t = {t:.6g} s discarded: the model cannot go on",
                         Status.discard)
                return False
        self.y = t + h
        return None
