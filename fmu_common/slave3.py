"""fmu_common.slave for FMI 3.0: :class:`GuardedSlave3`, the project's slave base on
pythonfmu3 (Float64, Int32, Boolean), behind fmu_common.guard3.StatusGuard3.

A failed step is reported by pythonfmu3 itself as fmi3Error (the guard returns a step
result with that status); a failed initialisation or state restore by the FMI 3.0 status
bridge (fmu_common/status_bridge3.c), which reads the guard's status. The class statement
must read ``class Name(Fmi3Slave):`` for pythonfmu3's loader to find it.
"""

from __future__ import annotations

from pythonfmu3 import (
    Boolean,
    DefaultExperiment,
    Float64,
    Fmi3Causality,
    Fmi3Initial,
    Fmi3Slave,
    Fmi3Variability,
    Int32,
)

from fmu_common.guard import STATUS_VR
from fmu_common.guard3 import StatusGuard3
from fmu_common.slave_base import SlaveBase

__all__ = ["PAPER_EXPERIMENT", "STATUS_VR", "GuardedSlave3"]

#: fmu_common.slave.PAPER_EXPERIMENT, as pythonfmu3's class
PAPER_EXPERIMENT = DefaultExperiment(start_time=0.0, stop_time=300.0, step_size=0.01)


class GuardedSlave3(SlaveBase, StatusGuard3, Fmi3Slave):
    """A pythonfmu3 slave whose initialisation and steps fail with a status, never a crash
    (fmu_common.slave_base.SlaveBase, on FMI 3.0's variable classes).

    Its first variable is ``time``, FMI 3.0's independent variable (value reference 0,
    the time at the end of the last step), so every other one has the value reference
    of the FMI 2.0 edition plus one, as in the C FMUs' FMI 3.0 editions."""

    _FLOAT, _INTEGER, _BOOLEAN = Float64, Int32, Boolean
    _CAUSALITY, _VARIABILITY, _INITIAL = Fmi3Causality, Fmi3Variability, Fmi3Initial

    #: what pythonfmu3's constructor sets to None on the instance and a slave declares on
    #: its class (pythonfmu's FMI 2.0 to_xml reads the class's first, pythonfmu3's only the
    #: instance's)
    _DECLARED = ("author", "license", "version", "copyright", "description",
                 "default_experiment")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for name in self._DECLARED:
            if getattr(type(self), name, None) is not None:
                setattr(self, name, getattr(type(self), name))
        self.time = 0.0
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous,
                                       description="simulation time [s]"))

    def setup_experiment(self, start_time):
        self.time = float(start_time)
        super().setup_experiment(start_time)

    def do_step(self, current_time: float, step_size: float):
        done = super().do_step(current_time, step_size)
        if done is True:
            self.time = current_time + step_size
        return done
