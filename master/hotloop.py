"""The macro steps in C for systems of native FMI 2.0 and 3.0 FMUs (master/hotloop.c).

:meth:`master.simulation.Simulation.advance` hands its steps to :class:`HotLoop` when
every component is a native FMI 2.0 or 3.0 FMU (no pythonfmu slave, no FMI 1.0; one
communication step or several, multi-rate), no input series or progress callback is
given, and every connected and recorded variable is, in FMI 2.0, Real, Integer,
Enumeration or Boolean, in FMI 3.0 Float64 or Int32, without a value map. The C routine
runs chunks of :data:`CHUNK` steps calling the FMUs' own functions on the Python
buffers' arrays; Python records each chunk's rows and turns a failure into the error its
own loop raises (master.simulation keeps that loop as the reference and for every other
system). Results are bit-identical (tests/test_hotloop.py).

Ctrl-C is honoured between chunks (about 1000 steps). The library is compiled once from
hotloop.c (master.compiled); without a C compiler the Python loop runs, with one log
line saying so. ``MASTER_HOT_LOOP=0`` in the environment (or ``master.hotloop.ENABLED =
False``) turns it off.
"""

from __future__ import annotations

import ctypes
import os
from ctypes import POINTER, Structure, c_double, c_int, c_long, c_size_t, c_void_p

import numpy as np

from master.compiled import compiled
from master.errors import Interrupted
from master.timing import communication_times

CHUNK = 1024
ENABLED = os.environ.get("MASTER_HOT_LOOP", "1") != "0"
#: the ValueBuffer kinds the C routine reads and writes (int arrays: FMI 2.0's fmi2Integer
#: and fmi2Boolean are both int; FMI 3.0's fmi3Int32 too, its Boolean is one byte)
REAL, INT = ("Real", "Float64"), ("Integer", "Enumeration", "Boolean")
INT3 = ("Int32",)
WHAT_STEP, WHAT_READ, WHAT_WRITE, WHAT_NONFINITE, WHAT_FLAGS = range(5)


class Buffer(Structure):
    _fields_ = [("function", c_void_p), ("instance", c_void_p), ("refs", c_void_p),
                ("n", c_size_t), ("values", c_void_p), ("real", c_int), ("code", c_int),
                ("fmi3", c_int)]


class Term(Structure):
    _fields_ = [("j", c_int), ("add", c_int), ("source", c_void_p), ("source_real", c_int),
                ("index", c_int), ("factor", c_double), ("offset", c_double)]


class Write(Structure):
    _fields_ = [("write", c_int), ("first", c_int), ("n", c_int)]


class Component(Structure):
    _fields_ = [("do_step", c_void_p), ("instance", c_void_p), ("step_code", c_int),
                ("first_write", c_int), ("n_writes", c_int), ("first_read", c_int),
                ("n_reads", c_int), ("every", c_int), ("fixed", c_double),
                ("fmi3", c_int), ("event", c_void_p), ("terminate", c_void_p),
                ("early", c_void_p), ("last_successful", c_void_p)]


class Recorded(Structure):
    _fields_ = [("value", c_void_p), ("real", c_int)]


class Plan(Structure):
    _fields_ = [("n_components", c_int), ("components", POINTER(Component)),
                ("writes", POINTER(Write)), ("terms", POINTER(Term)),
                ("buffers", POINTER(Buffer)), ("jacobi", c_int), ("output_every", c_int),
                ("n_recorded", c_int), ("recorded", POINTER(Recorded)),
                ("crumb", c_void_p), ("ring", c_void_p), ("ring_rows", c_long)]


class Failure(Structure):
    _fields_ = [("step", c_long), ("component", c_int), ("what", c_int), ("buffer", c_int),
                ("status", c_int), ("time", c_double), ("h", c_double)]


_library: ctypes.CDLL | bool | None = False  # False: not looked for yet


def library() -> ctypes.CDLL | None:
    """The compiled hot loop (master.compiled), or None without a C compiler."""
    global _library
    if _library is not False:
        return _library
    path = compiled("hotloop")
    _library = None if path is None else ctypes.CDLL(str(path))
    if _library is not None:
        _library.hot_advance.argtypes = [POINTER(Plan), c_long, c_long, c_void_p, c_void_p,
                                         POINTER(c_long), POINTER(c_double),
                                         POINTER(Failure)]
        _library.hot_advance.restype = c_int
    return _library


def _address(function) -> int:
    return ctypes.cast(function, c_void_p).value


def _instance(slave) -> int:
    """The fmi2Component of ``slave`` as an address (fmpy keeps an int or a c_void_p)."""
    component = slave.fmu.component
    return component.value if isinstance(component, c_void_p) else component


def _kinds(slave) -> tuple[str, ...]:
    """The ValueBuffer kinds the C routine passes for ``slave``'s FMI version."""
    return REAL + (INT3 if slave.version == "3.0" else INT)


def why_not(simulation, progress, plain: tuple[type, ...]) -> str | None:
    """Why ``simulation`` cannot use the hot loop (None: it can). ``plain``: the FMI 2.0
    and 3.0 Slave classes (any other, a subclass included, is not a native FMU the C
    routine can call)."""
    if not ENABLED:
        return "turned off"
    if progress is not None:
        return "a progress callback needs every step"
    if simulation.inputs is not None:
        return "input series"
    s = simulation.settings
    for name, slave in simulation.slaves.items():
        if type(slave) not in plain:
            return f"component {name} is not an FMI 2.0 or 3.0 FMU"
        if slave.pythonfmu:
            return f"component {name} is a Python FMU"
    for name, buffers in simulation.reads.items():
        kinds = _kinds(simulation.slaves[name])
        if any(b.kind not in kinds for b in buffers):
            return f"component {name} has outputs of a type the C loop does not pass"
    for name, writes in simulation.writes.items():
        kinds = _kinds(simulation.slaves[name])
        for buffer, _, adds, maps in writes:
            if maps or (adds and buffer.kind not in REAL) or buffer.kind not in kinds:
                return f"component {name}: a mapped, summed or String input"
    if s.output_every > 2**31 - 1:
        return "output interval"
    return None if library() is not None else "no compiled hot loop"


class HotLoop:
    """The C plan of one :class:`~master.simulation.Simulation` (its buffers, in its
    order), and the chunked run."""

    def __init__(self, simulation):
        self.simulation = simulation
        s = simulation.settings
        self.order = simulation.order
        crumb = next(iter(simulation.slaves.values())).crumb if simulation.slaves else None
        self._crumb_view = None
        buffers, self.buffer_objects, terms, writes, components = [], [], [], [], []

        def add_buffer(slave, buffer, setter: bool) -> int:
            kind, fmi3 = buffer.kind, slave.version == "3.0"
            call = f"{'fmi3' if fmi3 else 'fmi2'}{'Set' if setter else 'Get'}"
            function = getattr(slave.fmu.dll, f"{call}{slave.access[kind]}")
            what = f"{call}{slave.access[kind] if fmi3 else kind}"  # as the slave names it
            code = slave.code(what) if crumb is not None else 0
            buffers.append(Buffer(_address(function), _instance(slave),
                                  ctypes.addressof(buffer.refs), buffer.size,
                                  ctypes.addressof(buffer.values), kind in REAL, code,
                                  fmi3))
            self.buffer_objects.append((buffer, what))
            return len(buffers) - 1

        ratio = {name: (n, value) for name, n, value in s.ratios}
        self.longest = max([n for n, _ in ratio.values()], default=1)
        for name in self.order:
            slave = simulation.slaves[name]
            first_write = len(writes)
            for buffer, links, adds, _ in simulation.writes[name]:
                index = add_buffer(slave, buffer, True)
                first = len(terms)
                for add, group in ((0, links), (1, adds)):
                    for j, source, at, factor, offset, _ in group:
                        terms.append(Term(j, add, ctypes.addressof(source),
                                          isinstance(source, ctypes.Array) and
                                          source._type_ is c_double, at, factor, offset))
                writes.append(Write(index, first, len(terms) - first))
            first_read = len(buffers)
            for buffer in simulation.reads[name]:
                add_buffer(slave, buffer, False)
            every, value = ratio.get(name, (1, s.step))
            variable = slave.description.coSimulation.canHandleVariableCommunicationStepSize
            fmi3 = slave.version == "3.0"
            flags = [ctypes.addressof(flag) for flag in slave.flags] if fmi3 else [None] * 4
            step = "fmi3DoStep" if fmi3 else "fmi2DoStep"
            components.append(Component(
                _address(getattr(slave.fmu.dll, step)), _instance(slave),
                slave.code(step) if crumb is not None else 0,
                first_write, len(writes) - first_write, first_read,
                len(buffers) - first_read, every, 0.0 if variable else value, fmi3, *flags))
        recorded = []
        for buffer, index in simulation.record_from:
            size = ctypes.sizeof(buffer.values._type_)
            recorded.append(Recorded(ctypes.addressof(buffer.values) + index * size,
                                     buffer.kind in REAL))
        self.width = len(recorded) + 1
        self.kinds = simulation.record_kinds
        self._keep = [(Component * len(components))(*components),
                      (Write * max(1, len(writes)))(*writes),
                      (Term * max(1, len(terms)))(*terms),
                      (Buffer * max(1, len(buffers)))(*buffers),
                      (Recorded * max(1, len(recorded)))(*recorded)]
        if crumb is not None:
            self._crumb_view = c_double.from_buffer(crumb.memory)
        self.plan = Plan(len(components), *self._keep[:4], s.algorithm == "jacobi",
                         s.output_every, len(recorded), self._keep[4],
                         ctypes.addressof(self._crumb_view) if crumb is not None else None)
        self.rows = np.empty((CHUNK, self.width))
        self.failure = Failure()
        self.n_rows, self.last_time = c_long(), c_double()
        self.ring = None  # the RingRecorder whose ring C writes to (master.isolation)

    def release(self) -> None:
        """Drop the pointers into the crumb's memory (so that it can be closed)."""
        self.plan.crumb = self.plan.ring = None
        self._crumb_view = self.ring = None

    def _into_ring(self, recorder) -> None:
        """Rows straight into an isolated run's shared ring, each as it is made, when
        the ring's rows are the C rows (every column Real)."""
        crumb = getattr(recorder, "crumb", None)
        if crumb is None or self._crumb_view is None or \
                not all(kind in REAL for kind in self.kinds):
            return
        from master.crumb import RING_OFFSET, WRITTEN

        assert recorder.layout.row.size == 8 * self.width and int(crumb.head[WRITTEN]) == \
            recorder.count
        self.ring = recorder
        self.plan.ring = ctypes.addressof(self._crumb_view) + RING_OFFSET
        self.plan.ring_rows = crumb.rows

    def advance(self, recorder, first: int, last: int) -> None:
        """Macro steps ``first`` .. ``last - 1``, as Simulation.advance."""
        simulation, s = self.simulation, self.simulation.settings
        run = library().hot_advance
        self._into_ring(recorder)
        pacer = simulation.pacer
        chunk = CHUNK if pacer is None else 1  # paced: back in Python after every step
        for begin in range(first, last, chunk):
            end = min(last, begin + chunk)
            times = communication_times(begin, end + self.longest, s.start_time, s.step)
            failed = run(ctypes.byref(self.plan), begin, end, times.ctypes.data,
                         self.rows.ctypes.data, ctypes.byref(self.n_rows),
                         ctypes.byref(self.last_time), ctypes.byref(self.failure))
            if self.ring is not None and self.n_rows.value:
                self.ring.count += self.n_rows.value
                self.ring.last_time = self.last_time.value
            elif recorder is not None and self.n_rows.value:
                _record(recorder, self.rows[: self.n_rows.value], self.kinds)
            if failed:
                self._raise(recorder)
            if pacer is not None:
                pacer.pace(float(times[end - begin]))
            if simulation.stop_requested:
                reached = float(times[end - begin])
                raise Interrupted(f"interrupted at t = {reached:.6g} s, after {end} of "
                                  f"{s.steps} steps", reached)

    def _raise(self, recorder) -> None:
        """What the Python loop does where the C routine stopped."""
        f, simulation = self.failure, self.simulation
        name = self.order[f.component]
        slave = simulation.slaves[name]
        if f.what == WHAT_FLAGS:  # FMI 3.0: the flags of a step that went well
            reached = slave.step_outcome(f.time, f.h)  # raises for an event, early return
            simulation.ended(name, reached, recorder)
        if f.what == WHAT_STEP:
            if slave.version == "3.0":
                raise slave.failed_call("fmi3DoStep", f.status, f.time)
            error = slave.failed_call("fmi2DoStep", f.status, f.time)
            simulation.ended(name, slave.after_failed_step(error, f.time, f.h), recorder)
        buffer, what = self.buffer_objects[f.buffer]
        if f.what == WHAT_NONFINITE:
            simulation.refuse_nonfinite(name, buffer, f.time)
        raise slave.failed_call(what, f.status, f.time)


def _record(recorder, rows: np.ndarray, kinds: list[str]) -> None:
    block = getattr(recorder, "record_block", None)
    if block is not None and all(kind in REAL for kind in kinds):
        block(rows)
        return
    convert = [float if kind in REAL else bool if kind == "Boolean" else int
               for kind in kinds]
    for row in rows.tolist():
        recorder.record(row[0], [f(v) for f, v in zip(convert, row[1:])])


__all__ = ["HotLoop", "library", "why_not"]
