"""FMI 1.0 co-simulation instances, through fmpy's FMU1Slave, behind the same interface as
the FMI 2.0 and 3.0 ones (master.slaves, master.fmi3), so that a system mixes them.

What differs from FMI 2.0, and how the master handles it:

- Initialisation: fmiInstantiateSlave, the start values (parameters, inputs, variables with
  a start value), then fmiInitializeSlave(tStart, stopTimeDefined, tStop). There is no
  initialisation mode: outputs are read only once fmiInitializeSlave has returned.
- Booleans are one byte (fmiBoolean is char); the buffers show them as integers 0/1, as
  FMI 2.0's, so that connections between versions copy them unchanged.
- A discarded step (fmiDiscard): FMI 1.0 has no fmiTerminated status kind, so the FMU
  ended the simulation, at fmiGetRealStatus(fmiLastSuccessfulTime) when it gives one
  (the step's start otherwise), as an FMI 2.0 FMU that asks to terminate.
- fmiPending (an asynchronous step, canRunAsynchronuously) is refused with an error.
- There is no FMU state: saving and restoring it is refused, and a new run gets fresh
  instances instead of reset ones (many tools' fmiResetSlave does not reset everything).

fmpy 0.3.32 declares fmiDoStep, fmiInitializeSlave and the fmiGet*Status functions as
returning a string: a status other than fmiOK is then read as a pointer (a crash here, in
fmpy.simulate_fmu too). They are re-declared as returning fmiStatus.
"""

from __future__ import annotations

import ctypes
from ctypes import c_char_p, c_int
from pathlib import Path

from fmpy.fmi1 import (
    FMU1Slave,
    fmi1Boolean,
    fmi1CallbackFunctions,
    fmi1Integer,
    fmi1LastSuccessfulTime,
    fmi1Real,
    fmi1String,
    fmi1ValueReference,
)

from master import fmi_logging
from master.errors import SimulationError
from master.slaves import Slave, ValueBuffer, reached_time

C_TYPES = {"Real": fmi1Real, "Integer": fmi1Integer, "Enumeration": fmi1Integer,
           "Boolean": fmi1Boolean, "String": fmi1String}
#: the fmiGet/fmiSet suffix of each type (an Enumeration is an Integer)
ACCESS = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer",
          "Boolean": "Boolean", "String": "String"}
#: fmpy functions that return a string (the rest it declares so return a status)
STRINGS = ("fmi1GetVersion", "fmi1GetTypesPlatform")
PENDING = 5  # fmiPending


class Slave1(Slave):
    """An FMI 1.0 co-simulation instance."""

    version = "1.0"
    access = ACCESS
    status_prefix = "fmi"
    reusable = False  # no fmiReset for the next run: fresh instances
    outputs_in_initialization = False  # no outputs before fmiInitializeSlave

    def _create(self, unzipped: Path) -> FMU1Slave:
        fmu = FMU1Slave(guid=self.description.guid, unzipDirectory=str(unzipped),
                        modelIdentifier=self.description.coSimulation.modelIdentifier,
                        instanceName=self.name)
        for name, function in fmu._functions.items():
            if function.restype is c_char_p and name not in STRINGS:
                function.restype = c_int
        return fmu

    def instantiate(self) -> None:
        callbacks = fmi1CallbackFunctions()
        callbacks.logger = fmi_logging.CALLBACK
        callbacks.allocateMemory = fmi_logging.ALLOCATE
        callbacks.freeMemory = fmi_logging.FREE
        callbacks.stepFinished = None
        fmi_logging.addLoggerProxy(ctypes.byref(callbacks))
        self._callbacks = callbacks  # the FMU may keep the functions: keep them alive
        self.log.listen_by_name()  # its messages come with the instance, not an id
        self.mark("fmiInstantiateSlave")
        try:
            self.fmu.instantiate(functions=callbacks, loggingOn=True)
        except Exception as error:
            messages = " | ".join(self.log.errors()[-3:])
            raise SimulationError(f"component {self.name}: cannot instantiate: {error}"
                                  + (f"; the FMU said: {messages}" if messages else ""),
                                  self.name) from None
        if not self.fmu.component:
            messages = " | ".join(self.log.errors()[-3:])
            raise SimulationError(f"component {self.name}: fmiInstantiateSlave returned "
                                  "NULL" + (f"; the FMU said: {messages}" if messages
                                            else ""), self.name)
        self.log.listen_to(self.fmu.component)
        self.instantiated = True

    def setup_experiment(self, start: float, stop: float) -> None:
        self._experiment = (start, stop)  # FMI 1.0 takes them in fmiInitializeSlave

    def enter_initialization(self, time: float) -> None:
        """FMI 1.0 has no initialisation mode: start values of inputs are set before
        fmiInitializeSlave, which :meth:`exit_initialization` calls."""

    def exit_initialization(self, time: float) -> None:
        start, stop = self._experiment
        self.call("fmiInitializeSlave", self.fmu.fmi1InitializeSlave, self.fmu.component,
                  start, b"\x01", stop, time=time)

    def step(self, t: float, h: float) -> float | None:
        """fmiDoStep; the time reached if the FMU ended the simulation (fmiDiscard), else
        None."""
        try:
            self.call("fmiDoStep", self.fmu.fmi1DoStep, self.fmu.component, t, h, b"\x01",
                      time=t)
        except SimulationError as error:
            if error.status == PENDING:
                raise SimulationError(
                    f"component {self.name}: fmiDoStep at t = {t:.6g} s returned "
                    "fmiPending (an asynchronous step), which the master does not support",
                    self.name, t, PENDING) from None
            if error.status != 2 or any(s >= 3 for s, _ in self.log.messages):
                raise
            return reached_time(self.ended_itself(t), t, h)
        return None

    def ended_itself(self, t: float = float("nan")) -> float:
        """After fmiDiscard: fmiGetRealStatus(fmiLastSuccessfulTime), or ``t``."""
        value = fmi1Real(t)
        try:
            self.call("fmiGetRealStatus", self.fmu.fmi1GetRealStatus, self.fmu.component,
                      fmi1LastSuccessfulTime, ctypes.byref(value))
        except SimulationError:
            value = fmi1Real(t)
        self.failed = False  # fmiTerminateSlave is still allowed
        return float(value.value)

    def _no_state(self, what: str):
        raise SimulationError(f"component {self.name}: {what}: an FMI 1.0 FMU has no FMU "
                              "state (fmi2GetFMUstate is FMI 2.0)", self.name)

    def get_state(self):
        self._no_state("cannot save its state")

    def set_state(self, state, time: float) -> None:
        self._no_state("cannot restore a state")

    def reset(self) -> None:
        raise SimulationError(f"component {self.name}: an FMI 1.0 instance is not reused "
                              "across runs", self.name)

    def terminate(self) -> None:
        if self.instantiated and not self.failed and not self.terminated:
            self.call("fmiTerminateSlave", self.fmu.fmi1TerminateSlave, self.fmu.component)
            self.terminated = True

    def buffer(self, kind: str, refs: list[int]) -> ValueBuffer:
        return ValueBuffer1(self, kind, refs)

    def set_values(self, values: dict[str, object], what: str = "setting start values",
                   time: float | None = None) -> None:
        groups: dict[str, tuple[list[int], list]] = {}
        for name, value in values.items():
            variable = self.variables[name]
            refs, vals = groups.setdefault(ACCESS[variable.type], ([], []))
            refs.append(variable.valueReference)
            vals.append(value)
        for kind, (refs, vals) in groups.items():
            buffer = ValueBuffer1(self, kind, refs)
            for i, value in enumerate(vals):
                buffer.values[i] = value.encode("utf-8") if isinstance(value, str) else value
            buffer.write(time, f"{what} ({kind})")


class ValueBuffer1(ValueBuffer):
    """Preallocated value references and values of one FMI 1.0 type for one instance;
    Booleans are kept as integers (0/1) and converted to fmiBoolean bytes in the call."""

    def __init__(self, slave: Slave1, kind: str, refs: list[int]):
        self.slave, self.kind, self.size = slave, kind, len(refs)
        self.refs = (fmi1ValueReference * len(refs))(*refs)
        self._get = getattr(slave.fmu, f"fmi1Get{ACCESS[kind]}")
        self._set = getattr(slave.fmu, f"fmi1Set{ACCESS[kind]}")
        if kind == "Boolean":
            self.values = (c_int * len(refs))()
            self._bytes = (fmi1Boolean * len(refs))()
        else:
            self.values = (C_TYPES[kind] * len(refs))()
            if kind == "String":  # never NULL, also before the first read
                self.values[:] = [b""] * len(refs)

    def read(self, time: float) -> ctypes.Array:
        slave = self.slave
        if self.kind == "Boolean":
            slave.call("fmiGetBoolean", self._get, slave.fmu.component, self.refs,
                       self.size, self._bytes, time=time)
            for i in range(self.size):
                self.values[i] = self._bytes[i] != b"\x00"
            return self.values
        slave.call(f"fmiGet{ACCESS[self.kind]}", self._get, slave.fmu.component, self.refs,
                   self.size, self.values, time=time)
        if self.kind == "String":  # valid until the FMU's next call: keep copies
            values = self.values
            for i in range(self.size):
                values[i] = values[i] or b""
        return self.values

    def write(self, time: float | None, what: str | None = None) -> None:
        slave = self.slave
        values = self.values
        if self.kind == "Boolean":
            for i in range(self.size):
                self._bytes[i] = b"\x01" if values[i] else b"\x00"
            values = self._bytes
        slave.call(what or f"fmiSet{ACCESS[self.kind]}", self._set, slave.fmu.component,
                   self.refs, self.size, values, time=time)
