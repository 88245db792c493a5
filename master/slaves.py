"""One FMU instance, driven through fmpy's low-level FMU2Slave API.

Every FMI call that fails becomes a SimulationError naming the instance, the call, the
time and the FMU's own log messages. An instance that returned fmi2Fatal is never called
again (calling a dead pythonfmu instance can crash the process).
"""

from __future__ import annotations

import ctypes
from pathlib import Path

from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2Boolean,
    fmi2Integer,
    fmi2LastSuccessfulTime,
    fmi2Real,
    fmi2String,
    fmi2Terminated,
    fmi2ValueReference,
)
from fmpy.model_description import ModelDescription

from master import crumb as crumbs
from master.errors import SimulationError
from master.fmi_logging import STATUS_NAMES, FmuLog

C_TYPES = {"Real": fmi2Real, "Integer": fmi2Integer, "Enumeration": fmi2Integer,
           "Boolean": fmi2Boolean, "String": fmi2String}
#: The fmi2Get/fmi2Set function suffix of each type (an Enumeration is an Integer).
ACCESS = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer",
          "Boolean": "Boolean", "String": "String"}


def _gist(message: str) -> str:
    """First line of an FMU message, plus its last line if it has several (the exception
    at the end of a traceback, or the repr that pythonfmu puts after a fatal error)."""
    lines = [line.strip() for line in message.strip().splitlines() if line.strip()]
    if len(lines) == 1 or lines[-1] in lines[0]:
        return lines[0]
    return f"{lines[0]}: {lines[-1]}"


def failure(component: str, what: str, time: float | None, status: int,
            messages: list[str], prefix: str = "fmi2") -> SimulationError:
    """The error of a failed call: component, call, time, status and the last of the
    FMU's own messages (status warning or worse)."""
    at = f" at t = {time:.6g} s" if time is not None else ""
    said = [_gist(m) for m in messages if m.strip()]
    detail = ("; the FMU said: " + " | ".join(said[-3:])) if said else ""
    label = STATUS_NAMES[status] if 0 <= status < len(STATUS_NAMES) else status
    return SimulationError(f"component {component}: {what} failed{at} with "
                           f"{prefix}{str(label).capitalize()}{detail}", component, time, status)


def reached_time(reached: float, t: float, h: float) -> float:
    """The time an FMU that ended the simulation reached in the step [t, t + h]; t when
    it gives none or one outside the step (what is known)."""
    return reached if t <= reached <= t + h else t


class Slave:
    """An FMI 2.0 instance with its log, its liveness and typed get/set by name. The
    FMI 3.0 one (master.fmi3.Slave3) has the same interface."""

    version = "2.0"
    access = ACCESS  # the fmi2Get/fmi2Set suffix of each type
    status_prefix = "fmi2"  # of the status names in messages
    reusable = True  # fmi2Reset makes it ready for another run
    outputs_in_initialization = True  # outputs may be read in initialisation mode

    def _create(self, unzipped: Path) -> FMU2Slave:
        return FMU2Slave(guid=self.description.guid, unzipDirectory=str(unzipped),
                         modelIdentifier=self.description.coSimulation.modelIdentifier,
                         instanceName=self.name)

    def __init__(self, name: str, description: ModelDescription, unzipped: Path):
        self.name = name
        self.description = description
        self.variables = {v.name: v for v in description.modelVariables}
        self.log = FmuLog(name)
        #: where this process is, for a parent that watches it (master.isolation)
        self.crumb = crumbs.CURRENT
        self._codes: dict[str, int] = {}  # call -> its code in the crumb
        self.fmu = self._create(unzipped)
        self.instantiated = False
        self.alive = True  # False after fmi2Fatal: never call the instance again
        self.failed = False  # after fmi2Error or fmi2Fatal: only reset/free remain
        self.terminated = False

    def call(self, what: str, function, *args, time: float | None = None):
        """Run an FMI call; on failure raise SimulationError with the FMU's messages."""
        crumb = self.crumb
        if crumb is not None:  # inline, not Crumb.mark: 0.3-0.4 us a call
            code = self._codes.get(what)
            if code is None:
                code = self.code(what)
            head = crumb.head
            head[0] = code
            if time is not None:
                head[1] = time
        try:
            return function(*args)
        except FMICallException as error:
            raise self.failed_call(what, error.status, time) from None

    def failed_call(self, what: str, status: int, time: float | None) -> SimulationError:
        """After ``what`` returned ``status`` (worse than a warning): mark the instance
        failed (dead after a fatal status) and give the error to raise."""
        self.failed = True
        if status >= 4:
            self.alive = False
        return failure(self.name, what, time, status, self.log.errors(), self.status_prefix)

    def code(self, what: str) -> int:
        """The crumb's code of call ``what`` on this instance (registered on first use)."""
        code = self._codes.get(what)
        if code is None:
            code = self._codes[what] = self.crumb.code(self.name, what)
        return code

    @property
    def pythonfmu(self) -> bool:
        """Made with pythonfmu: its calls run Python code of its own."""
        return (self.description.generationTool or "").startswith("PythonFMU")

    def mark(self, what: str, time: float | None = None) -> None:
        """Tell a watching parent the call this process makes next (master.crumb)."""
        if self.crumb is not None:
            self.crumb.mark(self.name, what, time)

    def instantiate(self) -> None:
        self.mark("fmi2Instantiate")
        try:
            self.fmu.instantiate(callbacks=self.log.callbacks, loggingOn=True)
        except Exception as error:
            messages = " | ".join(self.log.errors()[-3:])
            raise SimulationError(f"component {self.name}: cannot instantiate: {error}"
                                  + (f"; the FMU said: {messages}" if messages else ""),
                                  self.name) from None
        self.instantiated = True

    # -- the calls of a run, the same for FMI 2.0 and FMI 3.0 ---------------------------
    def setup_experiment(self, start: float, stop: float) -> None:
        self.call("fmi2SetupExperiment", self.fmu.setupExperiment, None, start, stop,
                  time=start)

    def enter_initialization(self, time: float) -> None:
        self.call("fmi2EnterInitializationMode", self.fmu.enterInitializationMode, time=time)

    def exit_initialization(self, time: float) -> None:
        self.call("fmi2ExitInitializationMode", self.fmu.exitInitializationMode, time=time)

    def step(self, t: float, h: float) -> float | None:
        """fmi2DoStep; the time reached if the FMU ended the simulation, else None."""
        try:
            self.call("fmi2DoStep", self.fmu.fmi2DoStep, self.fmu.component, t, h, 1, time=t)
        except SimulationError as error:
            return self.after_failed_step(error, t, h)
        return None

    def after_failed_step(self, error: SimulationError, t: float, h: float) -> float:
        """The time reached when the failed step [t, t + h] was the FMU ending the
        simulation (a discard with fmi2Terminated); otherwise ``error`` is raised."""
        reached = self.ended_itself() if error.status == 2 else None
        if reached is None:
            raise error
        return reached_time(reached, t, h)

    def get_state(self):
        return self.call("fmi2GetFMUstate", self.fmu.getFMUstate)

    def set_state(self, state, time: float) -> None:
        self.call("fmi2SetFMUstate", self.fmu.setFMUstate, state, time=time)

    def buffer(self, kind: str, refs: list[int]) -> ValueBuffer:
        """A value buffer of this instance for variables of one type."""
        return ValueBuffer(self, kind, refs)

    def reset(self) -> None:
        """fmi2Reset: back to the state right after fmi2Instantiate, for another run with
        the same instance (FMI 2.0 allows it after fmi2Terminate and after fmi2Error)."""
        self.log.messages.clear()
        self.call("fmi2Reset", self.fmu.reset)
        self.failed = self.terminated = False

    def terminate(self) -> None:
        """fmi2Terminate after a run that ended without an error; the instance stays."""
        if self.instantiated and not self.failed and not self.terminated:
            self.call("fmi2Terminate", self.fmu.terminate)
            self.terminated = True

    def set_values(self, values: dict[str, object], what: str = "setting start values",
                   time: float | None = None) -> None:
        """Set variables by name, grouped by type (values already checked and converted:
        float, int, bool or str; fmpy encodes the strings)."""
        groups: dict[str, tuple[list[int], list]] = {}
        for name, value in values.items():
            variable = self.variables[name]
            refs, vals = groups.setdefault(self.access[variable.type], ([], []))
            refs.append(variable.valueReference)
            vals.append(value)
        for kind, (refs, vals) in groups.items():  # fmpy's setReal, setFloat64, ...
            self.call(f"{what} ({kind})", getattr(self.fmu, f"set{kind}"), refs, vals,
                      time=time)

    def ended_itself(self) -> float | None:
        """After fmi2DoStep returned fmi2Discard: the time the FMU reached if it asks to
        terminate the simulation (fmi2GetBooleanStatus(fmi2Terminated); the time from
        fmi2GetRealStatus(fmi2LastSuccessfulTime)), else None. An FMU that logged an
        error in this run did not end normally, whatever it says (pythonfmu reports
        fmi2Terminated after every discarded step, and a pythonfmu FMU without a status
        bridge reports its errors as fmi2Discard)."""
        if any(status >= 3 for status, _ in self.log.messages):
            return None
        try:
            if not self.fmu.getBooleanStatus(fmi2Terminated):
                return None
        except Exception:  # the FMU does not tell: an ordinary discarded step
            return None
        try:
            reached = float(self.fmu.getRealStatus(fmi2LastSuccessfulTime))
        except Exception:
            reached = float("nan")
        self.failed = False  # FMI 2.0: fmi2Terminate is still allowed
        return reached

    def terminate_and_free(self) -> None:
        """Terminate (if initialised and not dead) and free (if not dead)."""
        if not self.instantiated or not self.alive:
            return
        if not self.terminated:
            try:
                self.fmu.terminate()
            except Exception:
                pass
        try:
            self.fmu.freeInstance()
        except Exception:
            pass
        self.instantiated = False
        self.log.close()


class ValueBuffer:
    """Preallocated value references and values of one type for one instance, so that a
    whole group is read or written with a single FMI call and no allocation."""

    def __init__(self, slave: Slave, kind: str, refs: list[int]):
        self.slave, self.kind, self.size = slave, kind, len(refs)
        self.refs = (fmi2ValueReference * len(refs))(*refs)
        self.values = (C_TYPES[kind] * len(refs))()
        if kind == "String":  # never NULL, also before the first read
            self.values[:] = [b""] * len(refs)
        getter = f"fmi2Get{ACCESS[kind]}"
        setter = f"fmi2Set{ACCESS[kind]}"
        self._get = getattr(slave.fmu, getter)
        self._set = getattr(slave.fmu, setter)

    def read(self, time: float) -> ctypes.Array:
        self.slave.call(f"fmi2Get{self.kind}", self._get, self.slave.fmu.component, self.refs,
                        self.size, self.values, time=time)
        if self.kind == "String":
            # FMI 2.0: a string from fmi2GetString is valid only until the FMU's next
            # call; keep copies (the array then points to bytes objects it holds)
            values = self.values
            for i in range(self.size):
                values[i] = values[i] or b""
        return self.values

    def write(self, time: float) -> None:
        self.slave.call(f"fmi2Set{self.kind}", self._set, self.slave.fmu.component, self.refs,
                        self.size, self.values, time=time)
