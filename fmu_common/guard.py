"""The status guard of a pythonfmu slave: no Python exception reaches pythonfmu.

pythonfmu 0.7 turns a Python exception raised in any FMI callback into fmi2Fatal and drops
the Python object; calling that instance again (even fmi2Terminate) can crash the host.
:class:`StatusGuard`, put in front of a slave class, catches every exception of the FMI
callbacks:

* the error is logged through the FMU logger with status fmi2Error, naming what failed;
* the instance enters an error state: ``do_step`` returns False from then on, which
  pythonfmu reports as fmi2Discard, and the instance stays alive for terminate/free;
* the native status bridge (``status_bridge.c``), which ``auv-fmi build`` and
  ``auv-fmi export`` install as the FMU's binary in front of pythonfmu's, reads that state
  through a hidden value reference (:data:`STATUS_VR`) after fmi2ExitInitializationMode,
  fmi2SetFMUstate and fmi2DeSerializeFMUstate, and after a discarded fmi2DoStep, and
  returns fmi2Error to the host.

The project's slaves derive from fmu_common.slave.GuardedSlave, which builds on it;
:func:`guarded` puts it in front of any other slave class (``auv-fmi export``). The FMI 3.0
editions (pythonfmu3) have the same guard under FMI 3.0's callback names
(fmu_common.guard3.StatusGuard3): everything but the names is :class:`Guard`, here.
"""

from __future__ import annotations

import traceback
from enum import IntEnum

from fmu_common.validate import InputError, ParameterError

#: Value reference, outside every model's range, through which the status bridge reads the
#: slave's status (an fmi2Status / fmi3Status as Integer / Int32). It is not listed in
#: modelDescription.xml.
STATUS_VR = 2**31 - 1


class Status(IntEnum):
    """fmi2Status and fmi3Status: the same names and values in both versions (FMI 2.0
    section 2.1.3, FMI 3.0 section 2.2.3), so one guard serves both; pythonfmu's and
    pythonfmu3's loggers take it as their own enum (they read its name and value)."""

    ok = 0
    warning = 1
    discard = 2
    error = 3
    fatal = 4


class Guard:
    """What the status guard of both FMI versions does: the error state, its log
    messages, and the state it adds to the slave's FMU state."""

    _status = Status.ok

    def _get_fmu_state(self):
        """The slave's state and the error status, for fmi2GetFMUstate / fmi3GetFMUState
        and (as JSON) their serialisation."""
        try:
            return {"slave": super()._get_fmu_state(), "status": int(self._status)}
        except Exception as error:
            self.fail(f"{self.modelName} '{self.instance_name}': saving the state failed "
                      f"with {type(error).__name__}: {error}")
            return {"slave": None, "status": int(self._status)}

    def _set_fmu_state(self, state):
        try:
            if state["slave"] is None:
                raise ValueError("the state was saved from an instance in the error state")
            super()._set_fmu_state(state["slave"])
            self._status = Status(state["status"])
        except Exception as error:
            self.fail(f"{self.modelName} '{self.instance_name}': restoring the state failed "
                      f"with {type(error).__name__}: {error}")

    def _access(self, what: str, function, fallback, *args):
        try:
            return function(*args)
        except Exception as error:
            self.fail(f"{self.modelName} '{self.instance_name}': {what} failed with "
                      f"{type(error).__name__}: {error}")
            return fallback

    def fail(self, message: str) -> None:
        """Log ``message`` with status error and put the instance in the error state."""
        self._status = Status.error
        self.log(message, Status.error)

    def _step_result(self, done: bool):
        """What do_step returns for ``done`` (FMI 2.0: ``done`` itself; pythonfmu turns
        False into fmi2Discard, which the status bridge makes fmi2Error in the error
        state)."""
        return done

    def _guarded_step(self, function, current_time: float, step_size: float) -> bool:
        """``function(current_time, step_size)`` under the guard; refused (False) once the
        instance is in the error state."""
        if self._status >= Status.error:
            self.log(f"doStep at t = {current_time:.6g} s refused: the instance is in the "
                     "error state after an earlier error", Status.error)
            return False
        return self._guard("doStep", function, current_time, step_size)

    def _guard(self, what: str, function, *args) -> bool:
        """Run ``function``: True, or False if it returned False (a discarded step) or
        raised (then logged as an error and the instance in the error state)."""
        try:
            if function(*args) is False:
                return False
        except (ParameterError, InputError) as error:
            self.fail(f"{self.modelName} '{self.instance_name}': {what} failed: {error}")
        except Exception as error:  # any other exception would become fmi2Fatal
            detail = "".join(traceback.format_exception(type(error), error, error.__traceback__))
            self.fail(f"{self.modelName} '{self.instance_name}': {what} failed with "
                      f"{type(error).__name__}: {error}\n{detail}")
        else:
            return True
        return False


class StatusGuard(Guard):
    """Mixin in front of a pythonfmu slave class (``class X(StatusGuard, Slave)``): the FMI
    2.0 callbacks, each run under the guard."""

    # -- the FMI callbacks of a slave, each run under the guard --
    def setup_experiment(self, start_time, stop_time, tolerance):
        self._guard("setupExperiment", super().setup_experiment, start_time, stop_time,
                    tolerance)

    def enter_initialization_mode(self):
        self._guard("enterInitializationMode", super().enter_initialization_mode)

    def exit_initialization_mode(self):
        self._guard("initialisation", super().exit_initialization_mode)

    def do_step(self, current_time: float, step_size: float) -> bool:
        return self._guarded_step(super().do_step, current_time, step_size)

    def terminate(self):
        self._guard("terminate", super().terminate)

    # -- variable access: a wrong value reference or type from the host must not become
    # fmi2Fatal either. The call is answered (NaN / 0 / False / "" for a read), the error
    # is logged and the instance enters the error state, so the next fmi2DoStep reports
    # fmi2Error with that message.
    def get_integer(self, vrs):
        if len(vrs) == 1 and vrs[0] == STATUS_VR:
            return [int(self._status)]
        return self._access("fmi2GetInteger", super().get_integer, [0] * len(vrs), vrs)

    def get_real(self, vrs):
        return self._access("fmi2GetReal", super().get_real, [float("nan")] * len(vrs), vrs)

    def get_boolean(self, vrs):
        return self._access("fmi2GetBoolean", super().get_boolean, [False] * len(vrs), vrs)

    def get_string(self, vrs):
        return self._access("fmi2GetString", super().get_string, [""] * len(vrs), vrs)

    def set_integer(self, vrs, values):
        self._access("fmi2SetInteger", super().set_integer, None, vrs, values)

    def set_real(self, vrs, values):
        self._access("fmi2SetReal", super().set_real, None, vrs, values)

    def set_boolean(self, vrs, values):
        self._access("fmi2SetBoolean", super().set_boolean, None, vrs, values)

    def set_string(self, vrs, values):
        self._access("fmi2SetString", super().set_string, None, vrs, values)


def guarded(cls: type) -> type:
    """``cls`` (a pythonfmu slave class) with :class:`StatusGuard` in front, as the class
    ``Guarded<name>``; ``cls`` itself if it is guarded already. (A name of its own:
    pythonfmu's loader finds the slave class by the name in its repr, which must then
    be the FMU's class alone.)"""
    if issubclass(cls, StatusGuard):
        return cls
    return type(f"Guarded{cls.__name__}", (StatusGuard, cls), {"__doc__": cls.__doc__})
