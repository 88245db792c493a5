"""The status guard of fmu_common.guard under FMI 3.0's callback names, for the FMI 3.0
editions of the slaves (pythonfmu3).

pythonfmu3 0.3.4 reports like pythonfmu 0.7 where a Python exception is raised (fmi3Fatal,
the Python object dropped), but its ``do_step`` may return a result with a status: a step
that failed under the guard returns ``status = error`` and pythonfmu3 gives the host
fmi3Error itself, with the guard's message logged first. Its ExitInitializationMode,
SetFMUState and DeserializeFMUState have no such way; for them the FMI 3.0 status bridge
(fmu_common/status_bridge3.c) reads :data:`~fmu_common.guard.STATUS_VR` through
fmi3GetInt32, as the FMI 2.0 one does through fmi2GetInteger.
"""

from __future__ import annotations

from pythonfmu3 import Fmi3StepResult

from fmu_common.guard import STATUS_VR, Guard, Status

#: what do_step returns after an error (pythonfmu3 reads ``status``)
FAILED_STEP = Fmi3StepResult(status=Status.error)


class StatusGuard3(Guard):
    """Mixin in front of a pythonfmu3 slave class (``class X(StatusGuard3, Slave)``): the
    FMI 3.0 callbacks, each run under the guard."""

    def setup_experiment(self, start_time):
        self._guard("setupExperiment", super().setup_experiment, start_time)

    def enter_initialization_mode(self):
        self._guard("enterInitializationMode", super().enter_initialization_mode)

    def exit_initialization_mode(self):
        self._guard("initialisation", super().exit_initialization_mode)

    def do_step(self, current_time: float, step_size: float):
        return self._step_result(self._guarded_step(super().do_step, current_time, step_size))

    def terminate(self):
        self._guard("terminate", super().terminate)

    def _step_result(self, done: bool):
        """True (fmi3OK), False (fmi3Discard: the slave discarded the step) or, in the
        error state, the result that pythonfmu3 reports as fmi3Error."""
        return FAILED_STEP if self._status >= Status.error else done

    # -- variable access, as in fmu_common.guard.StatusGuard: answered, logged, and the
    # next fmi3DoStep reports fmi3Error with the message
    def get_int32(self, vrs):
        if len(vrs) == 1 and vrs[0] == STATUS_VR:
            return [int(self._status)]
        return self._access("fmi3GetInt32", super().get_int32, [0] * len(vrs), vrs)

    def get_float64(self, vrs):
        return self._access("fmi3GetFloat64", super().get_float64, [float("nan")] * len(vrs),
                            vrs)

    def get_boolean(self, vrs):
        return self._access("fmi3GetBoolean", super().get_boolean, [False] * len(vrs), vrs)

    def get_string(self, vrs):
        return self._access("fmi3GetString", super().get_string, [""] * len(vrs), vrs)

    def set_int32(self, vrs, values):
        self._access("fmi3SetInt32", super().set_int32, None, vrs, values)

    def set_float64(self, vrs, values):
        self._access("fmi3SetFloat64", super().set_float64, None, vrs, values)

    def set_boolean(self, vrs, values):
        self._access("fmi3SetBoolean", super().set_boolean, None, vrs, values)

    def set_string(self, vrs, values):
        self._access("fmi3SetString", super().set_string, None, vrs, values)
