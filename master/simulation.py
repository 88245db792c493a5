"""One co-simulation run of loaded instances: instantiate (unless reset for this run),
initialise, step with Jacobi or Gauss-Seidel, record, terminate; ``close`` frees them.
Knows nothing about the models it runs. :mod:`master.runner` loads and reuses them."""

from __future__ import annotations

import logging
import math
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from master import hotloop
from master.errors import ConfigurationError, Interrupted, SimulationError, SystemFileError
from master.inputs import InputSeries
from master.pacing import Pacer
from master.recorder import Recorder
from master.slaves import Slave, ValueBuffer
from master.system import Endpoint, SystemDescription
from master.timing import communication_time
from master.validation import FLOATS, CheckedSystem, check_scalar

ALGORITHMS = ("gauss-seidel", "jacobi")
MAX_STEPS = 1e12  # communication points of one run; t_k stays exact far beyond
RECORDABLE = ("Real", "Integer", "Enumeration", "Boolean", "String", "Float32", "Float64",
              "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
              "Binary")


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
    #: components with their own communication step: (name, base steps per step, step)
    ratios: tuple[tuple[str, int, float], ...] = ()

    def time(self, k: int) -> float:
        """Communication point k, see :func:`communication_time`."""
        return communication_time(k, self.start_time, self.step)


def make_settings(system: SystemDescription, start_time: float | None, stop_time: float | None,
                  step: float | None, algorithm: str | None,
                  output_interval: float | None,
                  component_steps: dict[str, float] | None = None) -> Settings:
    """Resolve and check the run settings (before anything is loaded).
    ``component_steps`` override the system file's per-component steps."""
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
    algorithm = algorithm or system.algorithm or "gauss-seidel"
    if algorithm not in ALGORITHMS:
        raise ConfigurationError(f"algorithm {algorithm!r} is not one of {ALGORITHMS}")
    ratios = []
    for name, value in (system.component_steps | (component_steps or {})).items():
        if name not in system.components:
            raise ConfigurationError(f"component step {name}={value}: {system.source} has no "
                                     f"component {name!r}")
        value = float(value)
        n = round(value / h) if math.isfinite(value) and value > 0 else 0
        if n < 1 or abs(n * h - value) > 1e-9 * max(1.0, value):
            raise ConfigurationError(f"component {name}: step {value} is not a whole multiple "
                                     f"of the base step {h}")
        if steps % n:
            raise ConfigurationError(f"component {name}: its step {value} does not fit the "
                                     f"horizon [{start}, {stop}] a whole number of times")
        if n > 1:
            ratios.append((name, n, value))
    return Settings(start, stop, h, steps, algorithm, every, tuple(ratios))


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


def unpack_fmu(fmu: Path, folder: Path) -> Path:
    """Unpack of ``fmu`` into ``folder`` what a co-simulation of it uses: its
    modelDescription.xml, resources/ (the only files an FMU may read at run time, FMI 2.0
    section 2.1.4 and FMI 3.0 section 2.2.6) and the binaries of this platform, in FMI
    2.0's and 3.0's names; not the sources, the documentation or other platforms'
    binaries (a C FMU's sources and its Windows and ARM libraries took most of the time
    of unpacking it). ``folder``, or a SystemFileError naming the FMU."""
    import zipfile

    wanted = ("resources/", f"binaries/{fmpy_platform()}/", f"binaries/{_platform_tuple()}/")
    try:
        with zipfile.ZipFile(fmu) as archive:
            archive.extractall(folder, [n for n in archive.namelist()
                                        if n == "modelDescription.xml" or n.startswith(wanted)])
    except (OSError, zipfile.BadZipFile) as error:
        raise SystemFileError(f"FMU {fmu}: cannot be unpacked: {error}") from None
    return folder


def unpack(checked: CheckedSystem, workdir: Path) -> dict[str, Path]:
    """Unpack every component's FMU under ``workdir`` (:func:`unpack_fmu`); the folder of
    each."""
    return {name: unpack_fmu(component.fmu, workdir / name)
            for name, component in checked.system.components.items()}


def load_slaves(checked: CheckedSystem, workdir: Path,
                unpacked: dict[str, Path] | None = None) -> dict[str, Slave]:
    """Unpack every component's FMU under ``workdir`` (unless ``unpacked`` gives the
    folders) and load its binary (one Slave per component, not yet instantiated)."""
    from master import crumb
    from master.fmi1 import Slave1
    from master.fmi3 import Slave3

    unpacked = unpacked or unpack(checked, workdir)
    slaves = {}
    for name, component in checked.system.components.items():
        unzipped = unpacked[name]
        if crumb.CURRENT is not None:
            crumb.CURRENT.mark(name, "loading its binary")
        description = checked.descriptions[name]
        kind = {"1.0": Slave1, "2.0": Slave}.get(description.fmiVersion, Slave3)
        try:
            slaves[name] = kind(name, description, unzipped)
        except Exception as error:
            for slave in slaves.values():
                slave.terminate_and_free()
            raise SystemFileError(f"component {name}: FMU {component.fmu}: cannot load its "
                                  f"binary for {fmpy_platform()}: {error} (its binaries: "
                                  f"{', '.join(platforms(component.fmu)) or 'none'})"
                                  ) from None
    return slaves


def platforms(fmu: Path) -> list[str]:
    """The platforms ``fmu`` has binaries for (its binaries/ folders that hold a file)."""
    import zipfile

    with zipfile.ZipFile(fmu) as archive:
        return sorted({n.split("/")[1] for n in archive.namelist()
                       if n.startswith("binaries/") and n.count("/") >= 2 and
                       not n.endswith("/")})


def fmpy_platform() -> str:
    """This machine's platform in fmpy's (FMI 2.0) naming, e.g. linux64."""
    import fmpy

    return fmpy.platform


def _platform_tuple() -> str:
    """This machine's platform in FMI 3.0's naming, e.g. x86_64-linux."""
    import fmpy

    return fmpy.platform_tuple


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
        #: whether the last :meth:`advance` ran in C (master.hotloop)
        self.hot_loop = False
        #: holds the steps to the wall clock in a real-time run (master.pacing)
        self.pacer: Pacer | None = None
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
                (slave.buffer(kind, refs), endpoints))
        self._input_values = None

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
            buffer = slave.buffer(kind, [slave.variables[n].valueReference for n in names])
            buffer.names = names
            self.reads[component].append(buffer)
            for i, n in enumerate(names):
                position[(component, n)] = (buffer, i)
        self.record_from = [position[(e.component, e.variable)] for e in record]
        self.record_names = [str(e) for e in record]
        self.record_kinds = [self.checked.variable(e).type for e in record]
        self.writes: dict[str, list[tuple[ValueBuffer, list, list, list]]] = {
            n: [] for n in self.slaves}
        by_target: dict[tuple[str, str], dict[str, list]] = {}
        for c in self.system.connections:
            kind = self.checked.variable(c.end).type
            source, index = position[(c.start.component, c.start.variable)]
            factor, offset = self.checked.transforms.get(c, (c.factor, c.offset))
            by_target.setdefault((c.end.component, kind), {}).setdefault(
                c.end.variable, []).append((source, index, factor, offset,
                                            self.checked.maps.get(c)))
        for (component, kind), targets in by_target.items():
            slave = self.slaves[component]
            buffer = slave.buffer(kind, [slave.variables[n].valueReference for n in targets])
            # an input's first term is assigned, a sum's others added; mapped values last
            links, adds, maps = [], [], []
            for j, terms in enumerate(targets.values()):
                for k, (source, index, factor, offset, values) in enumerate(terms):
                    if values is not None:
                        maps.append((j, source.values, index, values))
                    else:
                        (adds if k else links).append((j, source.values, index, factor,
                                                       offset, kind in FLOATS))
            self.writes[component].append((buffer, links, adds, maps))

    # -- building blocks ----------------------------------------------------------------
    def _read(self, name: str, time: float) -> None:
        for buffer in self.reads[name]:
            values = buffer.read(time)
            if buffer.kind in FLOATS and not math.isfinite(sum(values)) and \
                    not all(map(math.isfinite, values)):  # (finite values may sum to inf)
                self.refuse_nonfinite(name, buffer, time)

    @staticmethod
    def refuse_nonfinite(name: str, buffer: ValueBuffer, time: float) -> None:
        """Raise the error of a NaN or infinite output in ``buffer``, just read."""
        values = buffer.values
        bad = [n for n, v in zip(buffer.names, values) if not math.isfinite(v)]
        raise SimulationError(f"component {name}: output {bad[0]} = "
                              f"{values[buffer.names.index(bad[0])]} at t = "
                              f"{time:.6g} s is not finite", name, time)

    def _write(self, name: str, time: float) -> None:
        for buffer, links, adds, maps in self.writes[name]:
            target = buffer.values
            for j, source, index, factor, offset, real in links:
                target[j] = source[index] * factor + offset if real else source[index]
            for j, source, index, factor, offset, _ in adds:
                target[j] += source[index] * factor + offset
            for j, source, index, values in maps:
                target[j] = values.get(source[index], source[index])
            buffer.write(time)

    def _propagate(self, names: list[str], time: float) -> None:
        """Read the outputs of ``names``, then write every component's inputs."""
        for name in names:
            self._read(name, time)
        for name in self.slaves:
            self._write(name, time)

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
            slave.setup_experiment(s.start_time, s.stop_time)
        for name, slave in self.slaves.items():
            slave.enter_initialization(s.start_time)
            if inputs[name]:
                slave.set_values(inputs[name], "setting start values of inputs",
                                 s.start_time)
            self._apply_inputs(name, s.start_time)
        # initial outputs -> inputs: once in initialisation mode (for FMUs that compute
        # outputs there); FMI 1.0 FMUs, which have none before fmiInitializeSlave, are
        # initialised with those inputs and pass their outputs on while the others are
        # still in initialisation mode; once more after it (for FMUs that compute outputs
        # on leaving it)
        early = [n for n, slave in self.slaves.items() if slave.outputs_in_initialization]
        late = [n for n in self.slaves if n not in early]
        self._propagate(early, s.start_time)
        if late:
            for name in late:
                self.slaves[name].exit_initialization(s.start_time)
            self._propagate(late, s.start_time)
        for name in early:
            self.slaves[name].exit_initialization(s.start_time)
        self._propagate(list(self.slaves), s.start_time)
        for name in self.slaves:  # recorded inputs: the values just propagated
            self._read(name, s.start_time)
        recorder.record(s.start_time, self._row())

    def run(self, recorder: Recorder,
            progress: Callable[[float, float, float], None] | None = None,
            parameters: dict[str, dict[str, object]] | None = None,
            pacer: Pacer | None = None) -> None:
        """Initialise and advance to the stop time, or until an FMU ends the simulation
        itself (then :attr:`ending` says which and when); with ``pacer``, every step held
        to the wall clock from the end of the initialisation on."""
        self.initialize(recorder, parameters)
        self.pacer = pacer
        try:
            self.advance(recorder, 0, self.settings.steps, progress)
        except _Ended as ended:
            self.ending = ended.ending
        finally:
            self.pacer = None

    def _do_step(self, name: str, slave: Slave, t: float, h: float,
                 recorder: Recorder | None) -> None:
        """The step of one component. An FMU that ends the simulation (FMI 2.0: a
        discarded step with fmi2Terminated; FMI 3.0: terminateSimulation) ends the run:
        its outputs are read at the time it reached, and a last row is recorded there
        (the other components as they are), as fmpy does."""
        reached = slave.step(t, h)
        if reached is not None:
            self.ended(name, reached, recorder)

    def ended(self, name: str, reached: float, recorder: Recorder | None) -> None:
        """Component ``name`` ended the simulation at ``reached``: read its outputs, record
        the last row, end the run (raises)."""
        self._read(name, reached)
        last = recorder.last_time if recorder is not None else None
        if recorder is not None and (last is None or reached > last):
            recorder.record(reached, self._row())
        raise _Ended(Ending(name, reached))

    def _multi_rate(self, recorder: Recorder | None, first: int, last: int,
                    progress) -> None:
        """:meth:`advance` when components have their own steps (Settings.ratios). A
        component with a step of n base steps steps at t_k for k a multiple of n, over
        [t_k, t_{k+n}]; its inputs are written just before (from the outputs visible
        then) and its outputs stay as they were in between. Gauss-Seidel reads a
        component's outputs right after its step (a later component in the order sees
        them at once); Jacobi reads them when the run reaches the end of its step, so
        that no component sees a value of a time still to come. A component whose FMU
        cannot handle variable communication steps gets exactly its step every time."""
        s = self.settings
        ratio = {name: (n, value) for name, n, value in s.ratios}
        plan = []
        for name in self.order:
            slave = self.slaves[name]
            n, value = ratio.get(name, (1, s.step))
            fixed = not slave.description.coSimulation.canHandleVariableCommunicationStepSize
            plan.append((name, slave, n, value if fixed else None))
        jacobi = s.algorithm == "jacobi"
        for k in range(first, last):
            t, t_next = s.time(k), s.time(k + 1)
            due = [(name, slave, n, fixed) for name, slave, n, fixed in plan if k % n == 0]
            if jacobi:
                for name, _, _, _ in due:
                    self._write(name, t)
                    self._apply_inputs(name, t)
            for name, slave, n, fixed in due:
                if not jacobi:
                    self._write(name, t)
                    self._apply_inputs(name, t)
                self._do_step(name, slave, t, fixed if fixed else s.time(k + n) - t, recorder)
                if not jacobi:
                    self._read(name, s.time(k + n))
            if jacobi:
                for name, _, n, _ in plan:
                    if (k + 1) % n == 0:
                        self._read(name, t_next)
            self._step_done(k, t_next, recorder, progress)

    def _step_done(self, k: int, t_next: float, recorder: Recorder | None, progress) -> None:
        """After macro step k: record the row, report progress (False ends the run),
        honour a SIGINT."""
        s = self.settings
        if recorder is not None and (k + 1) % s.output_every == 0:
            recorder.record(t_next, self._row())
        if progress is not None and progress(t_next, s.start_time, s.stop_time) is False:
            raise _Ended(Ending(None, t_next))
        if self.pacer is not None:
            self.pacer.pace(t_next)
        if self.stop_requested:
            raise Interrupted(f"interrupted at t = {t_next:.6g} s, after {k + 1} of "
                              f"{s.steps} steps", t_next)

    def _start_pacing(self, t: float) -> None:
        """A real-time run's clock starts with its first step (the set-up before it, the
        C loop's plan, is not a step's time)."""
        if self.pacer is not None and self.pacer.t0 is None:
            self.pacer.start(t)

    def advance(self, recorder: Recorder | None, first: int, last: int,
                progress: Callable[[float, float, float], None] | None = None) -> None:
        """Macro steps ``first`` .. ``last - 1`` (from t_first to t_last); ``progress`` is
        called after each with (time, start time, stop time)."""
        s = self.settings
        fixed = [n for n, slave in self.slaves.items()
                 if not slave.description.coSimulation.canHandleVariableCommunicationStepSize]
        native: tuple[type, ...] = (Slave,)
        if any(slave.version == "3.0" for slave in self.slaves.values()):
            from master.fmi3 import Slave3  # imported already: a slave is one

            native += (Slave3,)
        self.hot_loop = hotloop.why_not(self, progress, native) is None
        if self.hot_loop:  # native FMI 2.0/3.0 FMUs: the same steps in C (master.hotloop)
            hot = hotloop.HotLoop(self)
            self._start_pacing(s.time(first))
            try:
                return hot.advance(recorder, first, last)
            finally:
                hot.release()
        self._start_pacing(s.time(first))
        if s.ratios or fixed:
            return self._multi_rate(recorder, first, last, progress)
        order = self.order
        steps = [self.slaves[n] for n in order]
        jacobi = s.algorithm == "jacobi"
        for k in range(first, last):
            # the step passed is t_{k+1} - t_k, exact in floating point, so that t + h is
            # exactly the next communication point (libcosim does the same)
            t, t_next = s.time(k), s.time(k + 1)
            h = t_next - t
            if jacobi:
                for name in order:
                    self._write(name, t)
                    self._apply_inputs(name, t)
            for slave, name in zip(steps, order):
                if not jacobi:
                    self._write(name, t)
                    self._apply_inputs(name, t)
                self._do_step(name, slave, t, h, recorder)
                if not jacobi:
                    self._read(name, t_next)
            if jacobi:
                for name in order:
                    self._read(name, t_next)
            self._step_done(k, t_next, recorder, progress)

    def save_states(self) -> dict:
        """fmi2GetFMUstate of every instance (the master's own state is the outputs it
        read, which :meth:`restore_states` reads again)."""
        return {name: slave.get_state() for name, slave in self.slaves.items()}

    def restore_states(self, states: dict, time: float) -> None:
        """fmi2SetFMUstate of every instance, then re-read their outputs."""
        for name, slave in self.slaves.items():
            slave.set_state(states[name], time)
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
    """Every scalar output of every component, in file and model-description order (an
    FMI 3.0 array output, and a name the FMU declares twice, are left out, with a
    warning)."""
    record = []
    for name, description in checked.descriptions.items():
        for v in description.modelVariables:
            if v.causality != "output" or v.type not in RECORDABLE:
                continue
            if v.name in checked.ambiguous.get(name, {}):
                logging.getLogger(__name__).warning(
                    "component %s: output %s is not recorded (its FMU declares the name "
                    "more than once)", name, v.name)
                continue
            if getattr(v, "dimensions", None):
                logging.getLogger(__name__).warning(
                    "component %s: array output %s is not recorded (the master supports "
                    "scalar variables only)", name, v.name)
                continue
            record.append(Endpoint(name, v.name))
    return record


def start_value(variable) -> object:
    """The start value in a model description as a Python value of its type."""
    raw = variable.start
    if raw is None or variable.type in ("String", "Binary"):  # Binary: as hexadecimal
        return raw
    if variable.type in FLOATS:
        return float(raw)
    if variable.type == "Boolean":
        return raw in ("true", "1")
    try:
        return int(raw)
    except ValueError:  # an Enumeration start given by item name
        return raw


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
        checked.unambiguous(Endpoint(component, variable), f"cannot record {text!r}")
        check_scalar(f"cannot record {text!r}", found)
        endpoints.append(Endpoint(component, variable))
    return endpoints
