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
import importlib
import math
import os
import pickle
import signal
import struct
import threading
import time
from collections.abc import Callable

from master import crumb as crumbs
from master.crumb import CONSUMED, RING_OFFSET, WRITTEN, Crumb
from master.errors import ConfigurationError, SimulationError
from master.simulation import Ending, Simulation, StopOnInterrupt, load_slaves

#: recorded types whose values a float64 holds exactly (the ring's values)
EXACT_IN_FLOAT64 = {"Real": float, "Float64": float, "Float32": float, "Integer": int,
                    "Enumeration": int, "Int8": int, "UInt8": int, "Int16": int,
                    "UInt16": int, "Int32": int, "UInt32": int, "Boolean": bool}
RING_ROWS = 1 << 14  # rows the child may be ahead of the parent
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


def unsupported(kinds: list[str], names: list[str]) -> str | None:
    """Why a run recording columns of ``kinds`` cannot be isolated, or None."""
    for name, kind in zip(names, kinds):
        if kind not in EXACT_IN_FLOAT64:
            return f"it records {name} of type {kind}, which the shared ring does not hold"
    return None


class RingRecorder:
    """The child's recorder: each row into the shared ring, waiting while the ring is
    full (the parent takes rows out as they come)."""

    def __init__(self, crumb: Crumb):
        self.crumb, self.count, self.last_time = crumb, 0, None
        self._row = struct.Struct(f"{crumb.width}d")
        self._memory = crumb.memory

    def record(self, time_: float, values: list) -> None:
        crumb, k = self.crumb, self.count
        head = crumb.head
        while k - head[CONSUMED] >= crumb.rows:
            time.sleep(0.0005)
        self._row.pack_into(self._memory, RING_OFFSET + (k % crumb.rows) * self._row.size,
                            time_, *values)
        self.count = k + 1
        head[WRITTEN] = k + 1
        self.last_time = time_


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


def _child(runner, bindings, series, progress, crumb: Crumb, fd: int) -> None:
    """In the forked child: load, instantiate, run, report on ``fd``; never returns."""
    code = 0
    try:
        os.setpgid(0, 0)  # a terminal's Ctrl-C reaches the parent, which passes it on
        try:  # die with the parent (Linux: PR_SET_PDEATHSIG)
            ctypes.CDLL(None).prctl(1, signal.SIGKILL)
        except (OSError, AttributeError):
            pass
        signal.signal(signal.SIGINT, signal.default_int_handler)
        crumbs.CURRENT = crumb
        simulation = None
        try:
            slaves = load_slaves(runner.checked, runner.workdir, runner.unpacked())
            simulation = Simulation(runner.checked, runner.settings, runner.order,
                                    runner.record, slaves)
            simulation.use_inputs(series)
            with StopOnInterrupt(simulation):
                simulation.run(RingRecorder(crumb), progress, bindings)
            simulation.terminate()
            message = ("ok", simulation.ending)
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


def _take_rows(crumb: Crumb, recorder, convert: list[Callable] | None) -> None:
    """Move the rows the child wrote since the last look into ``recorder``."""
    head = crumb.head
    first, last = int(head[CONSUMED]), int(head[WRITTEN])
    width, ring = crumb.width, crumb.ring
    for k in range(first, last):
        start = (k % crumb.rows) * width
        row = ring[start: start + width].tolist()
        values = row[1:] if convert is None else [f(v) for f, v in zip(convert, row[1:])]
        recorder.record(row[0], values)
    head[CONSUMED] = last


def run_isolated(runner, bindings: dict, recorder, series, progress,
                 timeout: float | None = None, call_timeout: float | None = None,
                 results_name: str | None = None) -> Ending | None:
    """One run of ``runner``'s system in a forked child (see the module's docstring);
    rows go to ``recorder``. Returns how it ended early (an FMU ending the simulation),
    or None; raises the run's error, or :class:`FmuCrashError`."""
    for name, value in (("timeout", timeout), ("call timeout", call_timeout)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise ConfigurationError(f"{name} {value} must be a number of seconds > 0")
    kinds = [runner.checked.variable(e).type for e in runner.record]
    names = [str(e) for e in runner.record]
    why = unsupported(kinds, names)
    if why:
        raise ConfigurationError(f"cannot isolate the run: {why}")
    convert = None if all(EXACT_IN_FLOAT64[k] is float for k in kinds) else \
        [EXACT_IN_FLOAT64[k] for k in kinds]
    crumb = Crumb(len(names) + 1, min(RING_ROWS, runner.settings.steps + 2))
    read_fd, write_fd = os.pipe()
    try:
        pid = os.fork()
        if pid == 0:  # the child
            os.close(read_fd)
            _child(runner, bindings, series, progress, crumb, write_fd)
        os.close(write_fd)
        with _Interrupts(pid) as interrupts:
            status, killed, data = _watch(pid, crumb, read_fd, recorder, convert, timeout,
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


def _watch(pid: int, crumb: Crumb, fd: int, recorder, convert, timeout, call_timeout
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
        _take_rows(crumb, recorder, convert)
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
        if mark != seen:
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
    _take_rows(crumb, recorder, convert)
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
