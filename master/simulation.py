"""One co-simulation run of loaded instances: instantiate (unless reset for this run),
initialise, step with Jacobi or Gauss-Seidel, record, terminate; ``close`` frees them.
Knows nothing about the models it runs. :mod:`master.runner` loads and reuses them."""

from __future__ import annotations

import math
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from fmpy import extract

from master.errors import ConfigurationError, Interrupted, SimulationError
from master.inputs import InputSeries
from master.recorder import Recorder
from master.slaves import Slave, ValueBuffer
from master.system import Endpoint, SystemDescription
from master.validation import CheckedSystem

ALGORITHMS = ("gauss-seidel", "jacobi")
MAX_STEPS = 1e12  # communication points of one run; t_k stays exact far beyond
RECORDABLE = ("Real", "Integer", "Enumeration", "Boolean", "String")


@dataclass(frozen=True)
class Ending:
    """The run ended before its stop time, at ``time``: the FMU ``component`` ended the
    simulation itself (fmi2Discard with fmi2Terminated true; ``time`` is the last time it
    reached), or, with ``component`` None, the caller's progress callback returned False."""

    component: str | None
    time: float

    def info(self) -> dict:
        if self.component is None:
            return {"callback": "returned False", "time": self.time}
        return {"component": self.component, "time": self.time}


class _Ended(Exception):  # noqa: N818 - control flow inside Simulation, not an error
    def __init__(self, ending: Ending):
        super().__init__(ending)
        self.ending = ending


@dataclass(frozen=True)
class Settings:
    """Checked run settings."""

    start_time: float
    stop_time: float
    step: float
    steps: int
    algorithm: str
    output_every: int  # record every n-th communication point

    def time(self, k: int) -> float:
        """Communication point k, see :func:`communication_time`."""
        return communication_time(k, self.start_time, self.step)


def communication_time(k: int, start: float, step: float) -> float:
    """t_k = start + k step, computed on an integer nanosecond grid when start and step are
    whole nanoseconds (as libcosim does): t_k is then the double nearest to the exact
    decimal time (22.65, not 22.650000000000002), with no accumulated round-off, and the
    same instants as other masters that count in nanoseconds."""
    start_ns, step_ns = round(start * 1e9), round(step * 1e9)
    if start_ns / 1e9 == start and step_ns / 1e9 == step and abs(start_ns) < 2**53:
        return (start_ns + k * step_ns) / 1e9
    return start + k * step


def make_settings(system: SystemDescription, start_time: float | None, stop_time: float | None,
                  step: float | None, algorithm: str, output_interval: float | None
                  ) -> Settings:
    """Resolve and check the run settings (before anything is loaded)."""
    start = system.start_time if start_time is None else float(start_time)
    stop = system.stop_time if stop_time is None else float(stop_time)
    h = system.step if step is None else float(step)
    if stop is None:
        raise ConfigurationError(f"{system.source} has no default stop time: give one")
    if h is None:
        raise ConfigurationError(f"{system.source} has no default step: give one")
    for name, value in (("start time", start), ("stop time", stop), ("step", h)):
        if not math.isfinite(value):
            raise ConfigurationError(f"{name} {value} is not finite")
    if h <= 0.0:
        raise ConfigurationError(f"step {h} must be > 0")
    if stop <= start:
        raise ConfigurationError(f"stop time {stop} must be after the start time {start}")
    ratio = (stop - start) / h
    if not math.isfinite(ratio) or ratio > MAX_STEPS:
        raise ConfigurationError(f"the horizon [{start}, {stop}] at step {h} is {ratio:.3g} "
                                 f"steps: more than the master runs ({MAX_STEPS:.0e})")
    steps = round(ratio)
    if steps < 1 or abs(steps * h - (stop - start)) > 1e-9 * max(1.0, abs(stop)):
        raise ConfigurationError(f"step {h} does not fit the horizon [{start}, {stop}] a "
                                 "whole number of times")
    every = 1
    if output_interval is not None:
        every = round(float(output_interval) / h)
        if every < 1 or abs(every * h - float(output_interval)) > 1e-9 * max(1.0, h * every):
            raise ConfigurationError(f"output interval {output_interval} is not a multiple "
                                     f"of the step {h}")
    if algorithm not in ALGORITHMS:
        raise ConfigurationError(f"algorithm {algorithm!r} is not one of {ALGORITHMS}")
    return Settings(start, stop, h, steps, algorithm, every)


class StopOnInterrupt:
    """While active (main thread only), SIGINT asks ``simulation`` to stop after the
    current macro step instead of raising KeyboardInterrupt wherever Python happens to be,
    which may be inside a pythonfmu slave, where it would kill the instance. A second
    SIGINT raises KeyboardInterrupt as usual."""

    def __init__(self, simulation: Simulation):
        self.simulation = simulation
        self.previous = None

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGINT, self._handle)
        return self

    def _handle(self, signum, frame):
        if self.simulation.stop_requested:
            raise KeyboardInterrupt
        self.simulation.stop_requested = True

    def __exit__(self, *exc):
        if self.previous is not None:
            signal.signal(signal.SIGINT, self.previous)
        return False


def load_slaves(checked: CheckedSystem, workdir: Path) -> dict[str, Slave]:
    """Unpack every component's FMU under ``workdir`` and load its binary (one Slave per
    component, not yet instantiated)."""
    slaves = {}
    for name, component in checked.system.components.items():
        unzipped = extract(str(component.fmu), unzipdir=str(workdir / name))
        slaves[name] = Slave(name, checked.descriptions[name], Path(unzipped))
    return slaves


class Simulation:
    """Runs of a checked system with the instances in ``slaves``.

    Recorded values are read after each component's step: outputs at the end of the step,
    inputs as the component held them over the step.
    """

    def __init__(self, checked: CheckedSystem, settings: Settings, order: list[str],
                 record: list[Endpoint], slaves: dict[str, Slave]):
        self.checked, self.settings, self.order = checked, settings, order
        self.system = checked.system
        self.stop_requested = False  # set by SIGINT; checked between macro steps
        self.slaves = slaves
        #: set when an FMU ended the last run itself (see :class:`Ending`)
        self.ending: Ending | None = None
        self._plan(record)
        self.inputs: InputSeries | None = None
        self._input_buffers: dict[str, list[tuple[ValueBuffer, list[Endpoint]]]] = {}
        self._input_values: tuple[float, dict] | None = None

    def use_inputs(self, inputs: InputSeries | None) -> None:
        """Input time series for the next runs (None: none)."""
        self.inputs = inputs
        self._input_buffers = {}
        if inputs is None:
            return
        groups: dict[tuple[str, str], list[Endpoint]] = {}
        for endpoint in inputs.columns:
            kind = self.checked.variable(endpoint).type
            groups.setdefault((endpoint.component, kind), []).append(endpoint)
        for (name, kind), endpoints in groups.items():
            slave = self.slaves[name]
            refs = [slave.variables[e.variable].valueReference for e in endpoints]
            self._input_buffers.setdefault(name, []).append(
                (ValueBuffer(slave, kind, refs), endpoints))
        self._input_values: tuple[float, dict] | None = None

    def _apply_inputs(self, name: str, time: float) -> None:
        """Set the component's inputs from the time series at ``time``."""
        groups = self._input_buffers.get(name)
        if not groups:
            return
        if self._input_values is None or self._input_values[0] != time:
            self._input_values = (time, self.inputs.values_at(time))
        values = self._input_values[1]
        for buffer, endpoints in groups:
            for j, endpoint in enumerate(endpoints):
                value = values[endpoint]
                buffer.values[j] = value.encode("utf-8") if isinstance(value, str) else value
            buffer.write(time)

    # -- the data paths, computed once --------------------------------------------------
    def _plan(self, record: list[Endpoint]) -> None:
        """Per instance and type: one buffer of everything to read after a step
        (connected outputs and recorded variables) and one of its connected inputs, and
        index maps between them."""
        reads: dict[tuple[str, str], list[str]] = {}
        for c in self.system.connections:
            kind = self.checked.variable(c.start).type
            names = reads.setdefault((c.start.component, kind), [])
            if c.start.variable not in names:
                names.append(c.start.variable)
        for endpoint in record:
            kind = self.checked.variable(endpoint).type
            names = reads.setdefault((endpoint.component, kind), [])
            if endpoint.variable not in names:
                names.append(endpoint.variable)
        self.reads: dict[str, list[ValueBuffer]] = {name: [] for name in self.slaves}
        position: dict[tuple[str, str], tuple[ValueBuffer, int]] = {}
        for (component, kind), names in reads.items():
            slave = self.slaves[component]
            buffer = ValueBuffer(slave, kind, [slave.variables[n].valueReference for n in names])
            buffer.names = names
            self.reads[component].append(buffer)
            for i, n in enumerate(names):
                position[(component, n)] = (buffer, i)
        self.record_from = [position[(e.component, e.variable)] for e in record]
        self.record_names = [str(e) for e in record]
        self.record_kinds = [self.checked.variable(e).type for e in record]
        self.writes: dict[str, list[tuple[ValueBuffer, list]]] = {n: [] for n in self.slaves}
        by_target: dict[tuple[str, str], list] = {}
        for c in self.system.connections:
            kind = self.checked.variable(c.end).type
            source, index = position[(c.start.component, c.start.variable)]
            by_target.setdefault((c.end.component, kind), []).append(
                (c.end.variable, source, index, c.factor, c.offset))
        for (component, kind), items in by_target.items():
            slave = self.slaves[component]
            buffer = ValueBuffer(slave, kind, [slave.variables[i[0]].valueReference
                                               for i in items])
            links = [(j, source.values, index, factor, offset, kind == "Real")
                     for j, (_, source, index, factor, offset) in enumerate(items)]
            self.writes[component].append((buffer, links))

    # -- building blocks ----------------------------------------------------------------
    def _read(self, name: str, time: float) -> None:
        for buffer in self.reads[name]:
            values = buffer.read(time)
            if buffer.kind == "Real" and not math.isfinite(sum(values)):
                bad = [n for n, v in zip(buffer.names, values) if not math.isfinite(v)]
                raise SimulationError(f"component {name}: output {bad[0]} = "
                                      f"{values[buffer.names.index(bad[0])]} at t = "
                                      f"{time:.6g} s is not finite", name, time)

    def _write(self, name: str, time: float) -> None:
        for buffer, links in self.writes[name]:
            target = buffer.values
            for j, source, index, factor, offset, real in links:
                target[j] = source[index] * factor + offset if real else source[index]
            buffer.write(time)

    def _row(self) -> list:
        return [buffer.values[index] for buffer, index in self.record_from]

    # -- the run --------------------------------------------------------------------------
    def initialize(self, recorder: Recorder,
                   parameters: dict[str, dict[str, object]] | None = None) -> None:
        """Instantiate (unless the instances were reset for this run), set the start
        values (per component; default: the system's bindings), initialise, record t0.

        FMI 2.0's state machine decides when each start value is set: variables with
        initial exact or approx right after instantiation, inputs in initialisation mode
        (validation.start_value_phase)."""
        s = self.settings
        self.stop_requested = False
        self.ending = None
        inputs: dict[str, dict[str, object]] = {}
        for name, slave in self.slaves.items():
            if not slave.instantiated:
                slave.instantiate()
            values = (self.system.components[name].parameters if parameters is None
                      else parameters[name])
            variables = self.checked.variables[name]
            inputs[name] = {k: v for k, v in values.items()
                            if variables[k].causality == "input"}
            early = {k: v for k, v in values.items() if k not in inputs[name]}
            if early:
                slave.set_values(early)
            slave.call("fmi2SetupExperiment", slave.fmu.setupExperiment, None, s.start_time,
                       s.stop_time, time=s.start_time)
        for name, slave in self.slaves.items():
            slave.call("fmi2EnterInitializationMode", slave.fmu.enterInitializationMode,
                       time=s.start_time)
            if inputs[name]:
                slave.set_values(inputs[name], "setting start values of inputs",
                                 s.start_time)
            self._apply_inputs(name, s.start_time)
        # initial outputs -> inputs, once in initialisation mode (for FMUs that compute
        # outputs there) and once after it (for those that compute them on exit)
        for phase in ("in", "after"):
            for name in self.slaves:
                self._read(name, s.start_time)
            for name in self.slaves:
                self._write(name, s.start_time)
            if phase == "in":
                for slave in self.slaves.values():
                    slave.call("fmi2ExitInitializationMode",
                               slave.fmu.exitInitializationMode, time=s.start_time)
        for name in self.slaves:  # recorded inputs: the values just propagated
            self._read(name, s.start_time)
        recorder.record(s.start_time, self._row())

    def run(self, recorder: Recorder,
            progress: Callable[[float, float, float], None] | None = None,
            parameters: dict[str, dict[str, object]] | None = None) -> None:
        """Initialise and advance to the stop time, or until an FMU ends the simulation
        itself (then :attr:`ending` says which and when)."""
        self.initialize(recorder, parameters)
        try:
            self.advance(recorder, 0, self.settings.steps, progress)
        except _Ended as ended:
            self.ending = ended.ending

    def _do_step(self, name: str, slave: Slave, do_step, t: float, h: float,
                 recorder: Recorder | None) -> None:
        """fmi2DoStep of one component. A discarded step whose FMU asks to terminate ends
        the run: its outputs are read at the time it reached, and a last row is
        recorded there (the other components as they are), as fmpy does."""
        try:
            slave.call("fmi2DoStep", do_step, slave.fmu.component, t, h, 1, time=t)
        except SimulationError as error:
            reached = slave.ended_itself() if error.status == 2 else None
            if reached is None:
                raise
            if not t <= reached <= t + h:  # no or an impossible time: what is known
                reached = t
            self._read(name, reached)
            last = recorder.last_time if recorder is not None else None
            if recorder is not None and (last is None or reached > last):
                recorder.record(reached, self._row())
            raise _Ended(Ending(name, reached)) from None

    def advance(self, recorder: Recorder | None, first: int, last: int,
                progress: Callable[[float, float, float], None] | None = None) -> None:
        """Macro steps ``first`` .. ``last - 1`` (from t_first to t_last); ``progress`` is
        called after each with (time, start time, stop time)."""
        s = self.settings
        order = self.order
        steps = [(self.slaves[n], self.slaves[n].fmu.fmi2DoStep) for n in order]
        jacobi = s.algorithm == "jacobi"
        every = s.output_every
        for k in range(first, last):
            # the step passed is t_{k+1} - t_k, exact in floating point, so that t + h is
            # exactly the next communication point (libcosim does the same)
            t, t_next = s.time(k), s.time(k + 1)
            h = t_next - t
            if jacobi:
                for name in order:
                    self._write(name, t)
                    self._apply_inputs(name, t)
            for (slave, do_step), name in zip(steps, order):
                if not jacobi:
                    self._write(name, t)
                    self._apply_inputs(name, t)
                self._do_step(name, slave, do_step, t, h, recorder)
                if not jacobi:
                    self._read(name, t_next)
            if jacobi:
                for name in order:
                    self._read(name, t_next)
            if recorder is not None and (k + 1) % every == 0:
                recorder.record(t_next, self._row())
            if progress is not None and progress(t_next, s.start_time, s.stop_time) is False:
                raise _Ended(Ending(None, t_next))
            if self.stop_requested:
                raise Interrupted(f"interrupted at t = {t_next:.6g} s, after {k + 1} of "
                                  f"{s.steps} steps", t_next)

    def save_states(self) -> dict:
        """fmi2GetFMUstate of every instance (the master's own state is the outputs it
        read, which :meth:`restore_states` reads again)."""
        return {name: slave.call("fmi2GetFMUstate", slave.fmu.getFMUstate)
                for name, slave in self.slaves.items()}

    def restore_states(self, states: dict, time: float) -> None:
        """fmi2SetFMUstate of every instance, then re-read their outputs."""
        for name, slave in self.slaves.items():
            slave.call("fmi2SetFMUstate", slave.fmu.setFMUstate, states[name], time=time)
        for name in self.slaves:
            self._read(name, time)

    def terminate(self) -> None:
        """fmi2Terminate every instance that ended the run without an error."""
        for slave in self.slaves.values():
            slave.terminate()

    def close(self) -> None:
        """Terminate and free every instance that is not dead."""
        for slave in self.slaves.values():
            slave.terminate_and_free()


def default_record(checked: CheckedSystem) -> list[Endpoint]:
    """Every output of every component, in file and model-description order."""
    return [Endpoint(name, v.name) for name, variables in checked.variables.items()
            for v in variables.values() if v.causality == "output" and v.type in RECORDABLE]


def start_value(variable) -> object:
    """The start value in a model description as a Python value of its type."""
    raw = variable.start
    if raw is None or variable.type == "String":
        return raw
    if variable.type == "Real":
        return float(raw)
    if variable.type == "Boolean":
        return raw in ("true", "1")
    return int(raw)


def effective_parameters(checked: CheckedSystem, bindings: dict[str, dict[str, object]]
                         ) -> dict[str, object]:
    """Every value a run with these per-component ``bindings`` starts from: each
    parameter's (its binding, else its start value) and every other value the run set
    (inputs, outputs with initial exact, ...)."""
    values: dict[str, object] = {}
    for name, variables in checked.variables.items():
        bound = bindings[name]
        for v in variables.values():
            if v.name in bound:
                values[f"{name}.{v.name}"] = bound[v.name]
            elif v.causality == "parameter":
                values[f"{name}.{v.name}"] = start_value(v)
    return values


def parse_record(checked: CheckedSystem, names: list[str]) -> list[Endpoint]:
    """``component.variable`` names to record, checked."""
    endpoints = []
    for text in names:
        component, _, variable = text.partition(".")
        found = checked.variables.get(component, {}).get(variable)
        if found is None:
            raise ConfigurationError(f"cannot record {text!r}: no such component.variable "
                                     f"in {checked.system.source}")
        if found.type not in RECORDABLE:
            raise ConfigurationError(f"cannot record {text!r}: type {found.type}")
        endpoints.append(Endpoint(component, variable))
    return endpoints
