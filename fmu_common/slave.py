"""Error-safe base class for the project's pythonfmu slaves (FMI 2.0).

:class:`GuardedSlave` is a pythonfmu slave behind fmu_common.guard.StatusGuard (no Python
exception reaches pythonfmu: an error is logged with status fmi2Error, the instance enters
the error state, and the status bridge returns fmi2Error to the host), with helpers that
register every variable with an explicit causality and variability and hooks for the
model (fmu_common.slave_base.SlaveBase: ``initialize``, ``step``). Without the bridge
(no C compiler at build time) a failure shows up as fmi2Discard at the first step, with
the same log message.

FMU state (fmi2GetFMUstate/SetFMUstate, serialised as JSON) covers every registered
variable plus what ``save_core`` returns.

The class statement of a slave must read ``class Name(Fmi2Slave):`` for pythonfmu's loader to
find it, so the slave scripts import this class under that name. fmu_common.slave3 is the
same for FMI 3.0.
"""

from __future__ import annotations

from pythonfmu import (
    Boolean,
    DefaultExperiment,
    Fmi2Causality,
    Fmi2Initial,
    Fmi2Slave,
    Fmi2Variability,
    Integer,
    Real,
)

from fmu_common.guard import STATUS_VR, StatusGuard
from fmu_common.slave_base import SlaveBase

__all__ = ["PAPER_EXPERIMENT", "STATUS_VR", "GuardedSlave"]

#: The paper's scenario (Section IV): 300 s at a communication step of 0.01 s, for the
#: DefaultExperiment of the project's FMUs (so that `fmpy simulate` runs it as it is).
PAPER_EXPERIMENT = DefaultExperiment(start_time=0.0, stop_time=300.0, step_size=0.01)


class GuardedSlave(SlaveBase, StatusGuard, Fmi2Slave):
    """A pythonfmu slave whose initialisation and steps fail with a status, never a crash
    (fmu_common.slave_base.SlaveBase, on FMI 2.0's variable classes)."""

    _FLOAT, _INTEGER, _BOOLEAN = Real, Integer, Boolean
    _CAUSALITY, _VARIABILITY, _INITIAL = Fmi2Causality, Fmi2Variability, Fmi2Initial
