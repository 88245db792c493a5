"""FMI 3.0 co-simulation instances, through fmpy's FMU3Slave, behind the same interface as
the FMI 2.0 ones (master.slaves), so that a system mixes both.

Every FMI 3.0 scalar type is supported: Float32, Float64, Int8 ... UInt64, Boolean, String,
Binary, Enumeration (read and written as Int64). What the master does not support is
refused when the system is checked (master.validation): clocks, array variables, structural
parameters; instances run without event mode and without early return, and an FMU that
asks for event handling or returns early anyway ends the run with an error.
"""

from __future__ import annotations

import ctypes
from ctypes import byref, c_size_t, c_uint8, cast

from fmpy.fmi3 import (
    FMU3Slave,
    fmi3Binary,
    fmi3Boolean,
    fmi3Float32,
    fmi3Float64,
    fmi3Int8,
    fmi3Int16,
    fmi3Int32,
    fmi3Int64,
    fmi3LogMessageCallback,
    fmi3String,
    fmi3UInt8,
    fmi3UInt16,
    fmi3UInt32,
    fmi3UInt64,
    fmi3ValueReference,
)

from master.errors import SimulationError
from master.slaves import Slave, ValueBuffer, reached_time

C_TYPES = {"Float32": fmi3Float32, "Float64": fmi3Float64, "Int8": fmi3Int8,
           "UInt8": fmi3UInt8, "Int16": fmi3Int16, "UInt16": fmi3UInt16, "Int32": fmi3Int32,
           "UInt32": fmi3UInt32, "Int64": fmi3Int64, "UInt64": fmi3UInt64,
           "Boolean": fmi3Boolean, "String": fmi3String, "Enumeration": fmi3Int64}
#: the fmi3Get/fmi3Set suffix of each type (an Enumeration is an Int64)
ACCESS = {kind: kind for kind in C_TYPES} | {"Enumeration": "Int64", "Binary": "Binary"}


class Slave3(Slave):
    """An FMI 3.0 co-simulation instance."""

    version = "3.0"
    access = ACCESS
    status_prefix = "fmi3"  # fmi3Error, not fmi2Error, in messages

    def _create(self, unzipped) -> FMU3Slave:
        return FMU3Slave(guid=self.description.guid, unzipDirectory=str(unzipped),
                         modelIdentifier=self.description.coSimulation.modelIdentifier,
                         instanceName=self.name)

    def instantiate(self) -> None:
        # FMI 3.0 has no varargs in its logger: one Python callback per instance
        self._log_callback = fmi3LogMessageCallback(
            lambda environment, status, category, message: self.log.receive(
                int(status), message.decode("utf-8", "replace") if message else ""))
        self.mark("fmi3InstantiateCoSimulation")
        try:
            self.fmu.instantiate(visible=False, loggingOn=True, eventModeUsed=False,
                                 earlyReturnAllowed=False, logMessage=self._log_callback)
        except Exception as error:
            messages = " | ".join(self.log.errors()[-3:])
            raise SimulationError(f"component {self.name}: cannot instantiate: {error}"
                                  + (f"; the FMU said: {messages}" if messages else ""),
                                  self.name) from None
        self.instantiated = True
        #: fmi3DoStep's eventHandlingNeeded, terminateSimulation, earlyReturn and
        #: lastSuccessfulTime (master.hotloop passes them to the C loop's calls too)
        self.flags = (fmi3Boolean(), fmi3Boolean(), fmi3Boolean(), fmi3Float64())
        self._refs = [byref(flag) for flag in self.flags]

    def setup_experiment(self, start: float, stop: float) -> None:
        self._experiment = (start, stop)  # FMI 3.0 takes them on entering initialisation

    def enter_initialization(self, time: float) -> None:
        start, stop = self._experiment
        self.call("fmi3EnterInitializationMode", self.fmu.enterInitializationMode, None,
                  start, stop, time=time)

    def exit_initialization(self, time: float) -> None:
        self.call("fmi3ExitInitializationMode", self.fmu.exitInitializationMode, time=time)

    def step(self, t: float, h: float) -> float | None:
        """fmi3DoStep; the time reached if the FMU ended the simulation, else None."""
        self.call("fmi3DoStep", self.fmu.fmi3DoStep, self.fmu.component, t, h, True,
                  *self._refs, time=t)
        return self.step_outcome(t, h)

    def step_outcome(self, t: float, h: float) -> float | None:
        """What the flags of the last fmi3DoStep [t, t + h] say (master.hotloop makes the
        call in C with the same flags): the time reached if the FMU ended the
        simulation, None if it simply stepped; an error if it asked for what the master
        does not support."""
        event, terminate, early, reached = (flag.value for flag in self.flags)
        if terminate:
            return reached_time(reached, t, h)
        if early or event:
            self.failed = True
            what = "returned early" if early else "asked for event handling"
            raise SimulationError(f"component {self.name}: fmi3DoStep at t = {t:.6g} s "
                                  f"{what}, which the master does not support (FMI 3.0 "
                                  "event mode and early return)", self.name, t)
        return None

    def get_state(self):
        return self.call("fmi3GetFMUState", self.fmu.getFMUState)

    def set_state(self, state, time: float) -> None:
        self.call("fmi3SetFMUState", self.fmu.setFMUState, state, time=time)

    def buffer(self, kind: str, refs: list[int]) -> ValueBuffer:
        return ValueBuffer3(self, kind, refs)


class ValueBuffer3(ValueBuffer):
    """Preallocated value references and values of one FMI 3.0 type for one instance."""

    def __init__(self, slave: Slave3, kind: str, refs: list[int]):
        self.slave, self.kind, self.size = slave, kind, len(refs)
        self.refs = (fmi3ValueReference * len(refs))(*refs)
        access = ACCESS[kind]
        self._get = getattr(slave.fmu, f"fmi3Get{access}")
        self._set = getattr(slave.fmu, f"fmi3Set{access}")
        if kind == "Binary":
            self.values = [b""] * len(refs)  # bytes objects, copied when read
            self._pointers = (fmi3Binary * len(refs))()
            self._sizes = (c_size_t * len(refs))()
        else:
            self.values = (C_TYPES[kind] * len(refs))()
            if kind == "String":  # never NULL, also before the first read
                self.values[:] = [b""] * len(refs)

    def read(self, time: float):
        slave = self.slave
        if self.kind == "Binary":
            slave.call("fmi3GetBinary", self._get, slave.fmu.component, self.refs, self.size,
                       self._sizes, self._pointers, self.size, time=time)
            for i in range(self.size):  # valid only until the FMU's next call: copy
                pointer, size = self._pointers[i], self._sizes[i]
                self.values[i] = bytes(cast(pointer, ctypes.POINTER(c_uint8 * size))
                                       .contents) if pointer and size else b""
            return self.values
        slave.call(f"fmi3Get{ACCESS[self.kind]}", self._get, slave.fmu.component, self.refs,
                   self.size, self.values, self.size, time=time)
        if self.kind == "String":
            values = self.values
            for i in range(self.size):
                values[i] = values[i] or b""
        return self.values

    def write(self, time: float) -> None:
        slave = self.slave
        if self.kind == "Binary":
            data = [(c_uint8 * len(v)).from_buffer_copy(v) if v else (c_uint8 * 1)()
                    for v in self.values]
            pointers = (fmi3Binary * self.size)(*[cast(d, fmi3Binary) for d in data])
            sizes = (c_size_t * self.size)(*[len(v) for v in self.values])
            slave.call("fmi3SetBinary", self._set, slave.fmu.component, self.refs, self.size,
                       sizes, pointers, self.size, time=time)
            return
        slave.call(f"fmi3Set{ACCESS[self.kind]}", self._set, slave.fmu.component, self.refs,
                   self.size, self.values, self.size, time=time)
