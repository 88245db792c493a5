"""Crash isolation: the FMU calls of a run happen in a child process, the results stay
with the parent.

The parent (the process that called :meth:`master.Runner.run` with ``isolate=True``) has
read and checked the system and unpacked the FMUs; it forks a child that loads the
binaries, instantiates, runs the whole master loop as in process and records every row
into a ring of shared memory (master.crumb), from which the parent takes the rows into
the run's recorder (results.csv and the in-memory table) as they come. Before every FMI
call the child notes the component, the call and the time in the same memory. When the
child dies (a signal: SIGSEGV, SIGABRT, SIGBUS, ...; exit() called in an FMU) or does not
return from a call within ``call_timeout`` seconds (or the run within ``timeout``; then
it is killed), the parent has every row recorded up to there and raises
:class:`FmuCrashError` naming component, call, time and cause. An error the FMUs report
normally (a status) comes back as the same exception as in process.

Why a fork per run, not a server process: the child starts in about a millisecond with
everything the parent has imported and checked, and its FMU instances die with it, so
one run's instance can never be called again in another. The cost is in
docs/errors.md; ``progress`` callbacks run in the child.
"""

from __future__ import annotations

import ctypes
import faulthandler
import importlib
import math
import os
import pickle
import signal
import struct
import threading
import time

import numpy as np

from master import crumb as crumbs
from master.crumb import CONSUMED, HEAP_CONSUMED, HEAP_WRITTEN, RING_OFFSET, WRITTEN, Crumb
from master.errors import ConfigurationError, SimulationError
from master.recorder import FLOAT64
from master.simulation import Ending, Simulation, StopOnInterrupt, load_slaves

#: the ring's struct code for each recorded type, which holds its values exactly; a String
#: or Binary value goes to the heap, the ring holds its length in bytes (-1: none)
RING_CODES = {"Real": "d", "Float64": "d", "Float32": "d", "Integer": "q",
              "Enumeration": "q", "Int8": "q", "UInt8": "q", "Int16": "q", "UInt16": "q",
              "Int32": "q", "UInt32": "q", "Int64": "q", "UInt64": "Q", "Boolean": "?",
              "String": "q", "Binary": "q"}
IN_HEAP = ("String", "Binary")
RING_ROWS = 1 << 14  # rows the child may be ahead of the parent
HEAP_BYTES = 1 << 26  # bytes of String and Binary values it may be ahead (address space)
POLL = (0.001, 0.05)  # s, the parent's shortest and longest wait between looks


class FmuCrashError(SimulationError):
    """The process calling the FMUs died or was killed: ``how`` is the signal's name
    (SIGSEGV ...), ``exit(n)``, or ``time-out``; ``function`` the FMI call it was in.
    ``results``: the rows recorded before (set by master.Runner); ``cause``: the message
    without what the results hold (for a sweep's row)."""

    def __init__(self, message: str, component: str | None, time: float | None, how: str,
                 function: str | None, cause: str = ""):
        super().__init__(message, component, time)
        self.how, self.function = how, function
        self.cause = cause or message  # the message without what was kept
        self.results = None

    def info(self) -> dict:
        """For run.json and a sweep's row: how the run ended."""
        return {"crash": self.how, "component": self.component, "function": self.function,
                "time": self.time}


class Layout:
    """How a row of ``kinds`` lies in the ring: time, one value per column, and when some
    columns are String or Binary, where in the heap the row's bytes start."""

    def __init__(self, kinds: list[str], names: list[str]):
        for name, kind in zip(names, kinds):
            if kind not in RING_CODES:
                raise ConfigurationError(f"cannot isolate the run: it records {name} of "
                                         f"type {kind}, which the shared ring does not hold")
        self.names = names
        #: indexes (in values) of the columns whose bytes are in the heap
        self.in_heap = [i for i, kind in enumerate(kinds) if kind in IN_HEAP]
        codes = "".join(RING_CODES[kind] for kind in kinds)
        self.row = struct.Struct("=d" + codes + ("Q" if self.in_heap else ""))
        #: every column a 64-bit Real: a stretch of rows is a float64 array as it lies
        self.all_real = all(kind in FLOAT64 for kind in kinds)


class RingRecorder:
    """The child's recorder: each row into the shared ring (its String and Binary bytes
    into the heap), waiting while either is full (the parent takes rows out as they
    come)."""

    def __init__(self, crumb: Crumb, layout: Layout):
        self.crumb, self.layout, self.count, self.last_time = crumb, layout, 0, None
        self._row = layout.row
        self._memory = crumb.memory

    def record(self, time_: float, values: list) -> None:
        crumb, k = self.crumb, self.count
        head = crumb.head
        while k - head[CONSUMED] >= crumb.rows:
            time.sleep(0.0005)
        if self.layout.in_heap:
            values = self._into_heap(time_, values)
        self._row.pack_into(self._memory, RING_OFFSET + (k % crumb.rows) * self._row.size,
                            time_, *values)
        self.count = k + 1
        head[WRITTEN] = k + 1
        self.last_time = time_

    def _into_heap(self, time_: float, values: list) -> list:
        """The row with each String and Binary value's bytes written to the heap and
        replaced by their length, and where they start appended."""
        crumb, head = self.crumb, self.crumb.head
        values = list(values)
        pieces = []
        for i in self.layout.in_heap:
            value = values[i]
            if value is None:
                values[i] = -1
                continue
            data = value.encode("utf-8", "surrogateescape") if isinstance(value, str) \
                else bytes(value)
            values[i] = len(data)
            pieces.append(data)
        data = b"".join(pieces)
        if len(data) > crumb.heap:
            raise SimulationError(f"the String and Binary values of the row at t = "
                                  f"{time_:g} s are {len(data)} bytes, more than the "
                                  f"{crumb.heap} an isolated run can hold per row; run it "
                                  f"with --no-isolate (isolate=False)", None, time_)
        start = int(head[HEAP_WRITTEN])
        while start + len(data) - head[HEAP_CONSUMED] > crumb.heap:
            time.sleep(0.0005)
        _heap_write(crumb, start, data)
        head[HEAP_WRITTEN] = start + len(data)
        values.append(start)
        return values


def _heap_write(crumb: Crumb, position: int, data: bytes) -> None:
    at = position % crumb.heap
    first = min(len(data), crumb.heap - at)
    base = crumb.heap_offset
    crumb.memory[base + at: base + at + first] = data[:first]
    if first < len(data):
        crumb.memory[base: base + len(data) - first] = data[first:]


def _heap_read(crumb: Crumb, position: int, n: int) -> bytes:
    at = position % crumb.heap
    first = min(n, crumb.heap - at)
    base = crumb.heap_offset
    data = crumb.memory[base + at: base + at + first]
    return data if first == n else data + crumb.memory[base: base + n - first]


def _portable(error: BaseException) -> tuple:
    """An exception as plain data that pickles (class path, message args, attributes)."""
    attributes = {k: v for k, v in vars(error).items() if k != "results"}
    try:
        pickle.dumps(attributes)
    except Exception:
        attributes = {}
    kind = type(error)
    return kind.__module__, kind.__qualname__, tuple(map(str, error.args)), attributes


def _rebuilt(module: str, name: str, args: tuple, attributes: dict) -> BaseException:
    try:
        kind = getattr(importlib.import_module(module), name)
        error = kind.__new__(kind)
        BaseException.__init__(error, *args)
        vars(error).update(attributes)
        return error
    except Exception:  # not importable here: the message as a SimulationError
        return SimulationError(f"{name}: {args[0] if args else ''}")


#: glibc's on_exit(): exit() calls the function with the status
_ON_EXIT = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_void_p)
_EXIT_AT_ONCE = _ON_EXIT(lambda status, _: os._exit(status))


def _exit_at_once() -> None:
    """Make exit(n) called in an FMU end the child with n at once. Without this, exit()
    runs the exit handlers and destructors of every library the parent had loaded (a
    pythonfmu FMU's interpreter, NumPy's BLAS threads ...), which in a forked child may
    crash and turn exit(3) into a SIGSEGV. Registered last, it runs first."""
    try:
        ctypes.CDLL(None).on_exit(_EXIT_AT_ONCE, None)
    except (OSError, AttributeError):  # not glibc: exit() as it is
        pass


def _child(runner, bindings, series, progress, crumb: Crumb, layout: Layout,
           fd: int, pacer=None) -> None:
    """In the forked child: load, instantiate, run, report on ``fd``; never returns."""
    code = 0
    try:
        os.setpgid(0, 0)  # a terminal's Ctrl-C reaches the parent, which passes it on
        try:  # die with the parent (Linux: PR_SET_PDEATHSIG)
            ctypes.CDLL(None).prctl(1, signal.SIGKILL)
        except (OSError, AttributeError):
            pass
        signal.signal(signal.SIGINT, signal.default_int_handler)
        faulthandler.disable()  # a crash is the parent's to report, once
        _exit_at_once()
        crumbs.CURRENT = crumb
        simulation = None
        try:
            slaves = load_slaves(runner.checked, runner.workdir, runner.unpacked())
            simulation = Simulation(runner.checked, runner.settings, runner.order,
                                    runner.record, slaves)
            simulation.use_inputs(series)
            with StopOnInterrupt(simulation):
                simulation.run(RingRecorder(crumb, layout), progress, bindings, pacer)
            simulation.terminate()
            message = ("ok", (simulation.ending,
                              None if pacer is None else pacer.summary()))
        except BaseException as error:
            message = ("error", _portable(error))
        data = pickle.dumps(message)
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]
        os.close(fd)
        if simulation is not None:
            simulation.close()  # free the instances (the results are with the parent)
    except BaseException:
        code = 70
    finally:
        os._exit(code)


class _Interrupts:
    """While the parent watches (main thread only): each SIGINT is passed on to the child
    (whose master stops after the step, or raises on the second); a third kills it."""

    def __init__(self, pid: int):
        self.pid, self.count, self.previous = pid, 0, None

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGINT, self._handle)
        return self

    def _handle(self, signum, frame) -> None:
        self.count += 1
        try:
            os.kill(self.pid, signal.SIGKILL if self.count >= 3 else signal.SIGINT)
        except ProcessLookupError:
            pass

    def __exit__(self, *exc):
        if self.previous is not None:
            signal.signal(signal.SIGINT, self.previous)
        return False


def _take_rows(crumb: Crumb, recorder, layout: Layout) -> int:
    """Move the rows the child wrote since the last look into ``recorder``; how many."""
    head = crumb.head
    first, last = int(head[CONSUMED]), int(head[WRITTEN])
    moved = last - first
    size, rows, in_heap = layout.row.size, crumb.rows, layout.in_heap
    # all Real: a stretch at once, no Python call per row (the recorder copies the rows)
    block = getattr(recorder, "record_block", None) if layout.all_real else None
    while first < last:  # the rows in one stretch of the ring, then after it wraps
        start = first % rows
        n = min(last - first, rows - start)
        stretch = crumb.memory[RING_OFFSET + start * size: RING_OFFSET + (start + n) * size]
        if block is not None:
            block(np.frombuffer(stretch, np.float64).reshape(n, -1))
        else:
            for row in layout.row.iter_unpack(stretch):
                if in_heap:
                    values = list(row[1:])
                    position = values.pop()
                    for i in in_heap:
                        length = values[i]
                        if length < 0:
                            values[i] = None
                        else:
                            values[i] = _heap_read(crumb, position, length)
                            position += length
                    head[HEAP_CONSUMED] = position
                    recorder.record(row[0], values)
                else:
                    recorder.record(row[0], row[1:])
        first += n
        head[CONSUMED] = first
    return moved


def run_isolated(runner, bindings: dict, recorder, series, progress,
                 timeout: float | None = None, call_timeout: float | None = None,
                 results_name: str | None = None, pacer=None
                 ) -> tuple[Ending | None, dict | None]:
    """One run of ``runner``'s system in a forked child (see the module's docstring);
    rows go to ``recorder``; ``pacer`` (master.pacing) holds the child's steps to the
    wall clock. Returns how it ended early (an FMU ending the simulation, or None) and
    the pacer's summary (None without one); raises the run's error, or
    :class:`FmuCrashError`."""
    for name, value in (("timeout", timeout), ("call timeout", call_timeout)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise ConfigurationError(f"{name} {value} must be a number of seconds > 0")
    layout = Layout([runner.checked.variable(e).type for e in runner.record],
                    [str(e) for e in runner.record])
    crumb = Crumb(layout.row.size, min(RING_ROWS, runner.settings.steps + 2),
                  HEAP_BYTES if layout.in_heap else 0)
    read_fd, write_fd = os.pipe()
    try:
        pid = os.fork()
        if pid == 0:  # the child
            os.close(read_fd)
            _child(runner, bindings, series, progress, crumb, layout, write_fd, pacer)
        os.close(write_fd)
        with _Interrupts(pid) as interrupts:
            status, killed, data = _watch(pid, crumb, read_fd, recorder, layout, timeout,
                                          call_timeout)
        component, function, at = crumb.where()
    finally:
        os.close(read_fd)
        crumb.close()
    if data:
        kind, payload = pickle.loads(data)
        if kind == "ok":
            return payload
        error = _rebuilt(*payload)
        raise error
    if interrupts.count and killed is None:
        raise KeyboardInterrupt
    how = killed or _cause(status)
    cause = _message(component, function, at, how, killed, timeout, call_timeout)
    raise FmuCrashError(f"{cause}; {_kept(recorder, results_name)}", component, at, how,
                     function, cause)


def _watch(pid: int, crumb: Crumb, fd: int, recorder, layout: Layout, timeout,
           call_timeout
           ) -> tuple[int, str | None, bytes]:
    """Take rows and the report until the child ends; kill it on a time-out. Returns its
    wait status, the time-out that killed it (None) and its report (b"" if none)."""
    os.set_blocking(fd, False)
    chunks: list[bytes] = []
    began = time.monotonic()
    seen, since = None, began
    delay = POLL[0]
    killed = None
    while True:
        # rows that came mean the child is not stuck in a call: while the parent was
        # busy with them (a results file slower than the run) the child may have waited
        # for room in the ring, which is no FMU's time
        moved = _take_rows(crumb, recorder, layout)
        while True:
            try:
                chunk = os.read(fd, 1 << 16)
            except BlockingIOError:
                break
            if not chunk:
                break
            chunks.append(chunk)
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        now = time.monotonic()
        mark = crumb.memory[:16]  # the call's code and time, as bytes (NaN != NaN)
        if mark != seen or moved:
            seen, since, delay = mark, now, POLL[0]
        if killed is None:
            if call_timeout is not None and now - since > call_timeout:
                killed = "call time-out"
            elif timeout is not None and now - began > timeout:
                killed = "time-out"
            if killed is not None:
                os.kill(pid, signal.SIGKILL)
        time.sleep(delay)
        delay = min(POLL[1], delay * 1.5)
    _take_rows(crumb, recorder, layout)
    os.set_blocking(fd, True)
    while chunk := os.read(fd, 1 << 16):
        chunks.append(chunk)
    return status, killed, b"".join(chunks)


def _cause(status: int) -> str:
    if os.WIFSIGNALED(status):
        number = os.WTERMSIG(status)
        try:
            return signal.Signals(number).name
        except ValueError:
            return f"signal {number}"
    return f"exit({os.WEXITSTATUS(status)})"


def _message(component, function, at, how, killed, timeout, call_timeout) -> str:
    """What happened, where and when."""
    who = f"component {component}" if component else "the run"
    where = f" in {function}" if function else ""
    when = f" at t = {at:.6g} s" if at is not None else ""
    if killed == "call time-out":
        what = f"{who}: did not return from {function or 'an FMI call'} within " \
               f"{call_timeout:g} s{when}; the process running the FMUs was killed"
    elif killed == "time-out":
        what = f"the run did not finish within {timeout:g} s ({who} was{where}{when}); " \
               f"the process running the FMUs was killed"
    elif how.startswith("exit("):
        what = f"{who}: the FMU ended the process with {how}{where}{when}"
    else:
        what = f"{who}: the FMU crashed ({how}){where}{when}"
    return what


def _kept(recorder, results_name: str | None) -> str:
    """What the parent kept of the run."""
    n, last = recorder.count, recorder.last_time
    if n == 0:
        return "no row was recorded"
    rows = f"the {n} row{'s' if n != 1 else ''} up to t = {last:.6g} s"
    return f"{results_name} holds {rows}" if results_name else \
        f"{rows} are in the error's results"
