"""Run one system many times: load each FMU once, reuse its instances across runs.

A :class:`Runner` reads and checks the system file once. Its first run unpacks the FMUs,
loads their binaries and instantiates them; every later run calls fmi2Reset (FMI 2.0: back
to the state right after fmi2Instantiate) instead of unpacking, loading and instantiating
again. An instance that died (fmi2Fatal) or that cannot be reset is never called again:
the next run unpacks a fresh copy of the FMUs. :func:`simulate` is a Runner used once.
"""

from __future__ import annotations

import itertools
import shutil
import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path

from master.errors import ConfigurationError, SimulationError, SystemFileError
from master.inputs import InputSeries
from master.isolation import FmuCrashError, run_isolated
from master.ordering import check_order, gauss_seidel_order
from master.pacing import Pacer
from master.recorder import Recorder, Results
from master.simulation import (
    Simulation,
    StopOnInterrupt,
    default_record,
    effective_parameters,
    load_slaves,
    make_settings,
    parse_record,
    unpack,
)
from master.ssp import read_ssv, read_system
from master.system import Endpoint
from master.validation import check_parameter, check_system

Progress = Callable[[float, float, float], None]


class Runner:
    """A checked system and its settings, ready to be run with different parameter values.

    ``parameter_files`` (``.ssv``) override the system's bindings for every run; the
    ``parameters`` of :meth:`run` ({"component.variable": value}) override both for that
    run. Use as a context manager, or call :meth:`close`, to free the instances.
    """

    def __init__(self, system: str | Path, stop_time: float | None = None,
                 step: float | None = None, start_time: float | None = None,
                 algorithm: str | None = None, parameter_files: list[str | Path] = (),
                 record: list[str] | None = None, output_interval: float | None = None,
                 order: list[str] | None = None,
                 component_steps: dict[str, float] | None = None, strict: bool = False):
        self.workdir = Path(tempfile.mkdtemp(prefix="auv_fmi_master_"))
        try:
            self.description = read_system(Path(system), self.workdir / "system")
            self.settings = make_settings(self.description, start_time, stop_time, step,
                                          algorithm, output_interval, component_steps)
            self.checked = check_system(self.description, strict)
            self.bindings = {name: dict(c.parameters)
                             for name, c in self.description.components.items()}
            overrides: dict[str, object] = {}
            for path in parameter_files:
                overrides |= read_ssv(Path(path))
            self.bindings = self.bind(overrides)
            if order is not None and self.settings.algorithm == "jacobi":
                raise ConfigurationError("an order applies to Gauss-Seidel only: Jacobi "
                                         "steps every component from the same outputs")
            if order is None:
                order = self.description.order
            self.order = check_order(self.description, list(order)) if order else \
                gauss_seidel_order(self.description)[0]
            self.record = parse_record(self.checked, record) if record is not None else \
                default_record(self.checked)
        except BaseException:
            shutil.rmtree(self.workdir, ignore_errors=True)
            raise
        self.simulation: Simulation | None = None
        self.loads = 0  # how many times the FMUs were unpacked and loaded
        self.runs = 0
        self._copies = itertools.count()
        self._unpacked: dict[str, Path] | None = None

    def unpacked(self) -> dict[str, Path]:
        """The FMUs unpacked once for isolated runs (each loads them in its own child)."""
        if self._unpacked is None:
            self._unpacked = unpack(self.checked, self.workdir / "isolated")
        return self._unpacked

    def bind(self, parameters: Mapping[str, object] | None) -> dict[str, dict[str, object]]:
        """The per-component bindings of a run: the runner's, overridden by
        ``parameters`` (checked against the model descriptions)."""
        bindings = {name: dict(values) for name, values in self.bindings.items()}
        for key, value in (parameters or {}).items():
            component, _, variable = key.partition(".")
            if component not in bindings or not variable:
                raise SystemFileError(f"parameter {key!r}: no component {component!r} in "
                                      f"{self.description.source} (use component.variable)")
            bindings[component][variable] = check_parameter(
                self.checked, Endpoint(component, variable), value, "run parameters")
        return bindings

    def _ready(self) -> Simulation:
        """Instances for the next run: the previous run's, reset, if they can be."""
        simulation = self.simulation
        if simulation is not None:
            try:
                if all(s.alive and s.reusable for s in simulation.slaves.values()):
                    for slave in simulation.slaves.values():
                        slave.reset()
                    return simulation
            except SimulationError:
                pass
            simulation.close()  # frees the instances that are not dead
            self.simulation = None
        slaves = load_slaves(self.checked, self.workdir / f"fmus{next(self._copies)}")
        self.simulation = Simulation(self.checked, self.settings, self.order, self.record,
                                     slaves)
        self.loads += 1
        return self.simulation

    def run(self, parameters: Mapping[str, object] | None = None,
            results_file: str | Path | None = None, keep: bool = True,
            progress: Progress | None = None, inputs=None, isolate: bool = False,
            timeout: float | None = None, call_timeout: float | None = None,
            real_time: float | None = None) -> Results:
        """One co-simulation with ``parameters`` ({"component.variable": value}).

        ``real_time``: hold the run to the wall clock at this real-time factor (1: real
        time; master.pacing); None: the system file's (its master annotation's
        ``realTimeFactor``; none: as fast as it can), 0: as fast as it can.
        ``Results.info["real_time"]`` then gives the factor achieved and the late steps.

        ``isolate``: make the FMU calls in a child process (master.isolation), so that an
        FMU that crashes, calls exit() or hangs ends the run with
        :class:`master.isolation.FmuCrashError` (its ``results`` the rows recorded before)
        instead of killing this process; ``timeout`` (the whole run) and
        ``call_timeout`` (one FMI call), in seconds, apply to isolated runs only.

        With ``results_file`` the rows are streamed to that CSV as the run goes; with
        ``keep=False`` no rows are kept in memory. ``progress(time, start, stop)`` is
        called after every step; returning False ends the run there (normally).
        ``inputs``: a structured array of time series for inputs (master.inputs).
        ``Results.info`` tells how the run was made (settings, order, every parameter's
        value, and ``ended_by`` if it ended early)."""
        if not isolate and (timeout is not None or call_timeout is not None):
            raise ConfigurationError("a timeout applies to isolated runs only (isolate=True)")
        bindings = self.bind(parameters)
        factor = self.description.real_time if real_time is None else real_time
        pacer = Pacer(factor) if factor else None
        pacing = None
        series = None
        if inputs is not None:
            connected = {c.end for c in self.description.connections}
            series = InputSeries(inputs, self.checked, connected)
        s = self.settings
        recorder = Recorder([str(e) for e in self.record], s.steps // s.output_every + 1,
                            Path(results_file) if results_file else None, keep,
                            [self.checked.variable(e).type for e in self.record],
                            stream=not isolate)
        crashed: FmuCrashError | None = None
        try:
            if isolate:  # the child loads the FMUs (unpacked once) for this run
                self.runs += 1
                self.loads += 1
                try:
                    ending, pacing = run_isolated(
                        self, bindings, recorder, series, progress, timeout, call_timeout,
                        str(results_file) if results_file else None, pacer)
                except FmuCrashError as error:
                    crashed = error
                    raise
            else:
                simulation = self._ready()
                simulation.use_inputs(series)
                self.runs += 1
                with StopOnInterrupt(simulation):
                    simulation.run(recorder, progress, bindings, pacer)
                simulation.terminate()
                ending = simulation.ending
                pacing = None if pacer is None else pacer.summary()
        finally:
            recorder.close()
            if crashed is not None:
                crashed.results = recorder.results(self._info(bindings)
                                                   | {"ended_by": crashed.info()})
        info = self._info(bindings)
        if ending is not None:
            info["ended_by"] = ending.info()
        if pacing is not None:
            info["real_time"] = pacing
        return recorder.results(info)

    def _info(self, bindings: dict[str, dict[str, object]]) -> dict:
        """How a run with ``bindings`` is made (Results.info)."""
        s = self.settings
        return {
            "system": str(self.description.source), "algorithm": s.algorithm,
            "start_time": s.start_time, "stop_time": s.stop_time, "step": s.step,
            "output_interval": s.step * s.output_every, "order": self.order,
            "component_steps": {name: value for name, _, value in s.ratios},
            "parameters": effective_parameters(self.checked, bindings),
        }

    def close(self) -> None:
        """Free every instance that is not dead and delete the unpacked FMUs."""
        if self.simulation is not None:
            self.simulation.close()
            self.simulation = None
        shutil.rmtree(self.workdir, ignore_errors=True)

    def __enter__(self) -> Runner:
        return self

    def __exit__(self, *exc) -> bool:
        self.close()
        return False


def simulate(system: str | Path, stop_time: float | None = None, step: float | None = None,
             start_time: float | None = None, algorithm: str | None = None,
             parameters: dict[str, object] | None = None,
             parameter_files: list[str | Path] = (), record: list[str] | None = None,
             output_interval: float | None = None, order: list[str] | None = None,
             results_file: str | Path | None = None, keep: bool = True,
             progress: Progress | None = None, inputs=None,
             component_steps: dict[str, float] | None = None,
             strict: bool = False, isolate: bool = False, timeout: float | None = None,
             call_timeout: float | None = None, real_time: float | None = None) -> Results:
    """Run the SSP system in ``system`` (``.ssd``, ``.ssp``, or one ``.fmu``) once and
    return its results.

    ``parameters`` ({"component.variable": value}) override the ``.ssv`` files of
    ``parameter_files``, which override the system's own bindings. ``record`` lists the
    ``component.variable`` to record (default: every output). ``order`` overrides the
    Gauss-Seidel order. ``component_steps`` ({component: step}) gives components their own
    communication step, a whole multiple of ``step`` (docs/master.md, multi-rate).
    With ``results_file`` the rows are streamed to that CSV as the run
    goes; with ``keep=False`` no rows are kept in memory (``Results.kept`` is False).
    ``Results.info`` tells how the run was made (settings, order, parameter values).
    ``strict``: refuse an FMU whose modelDescription.xml breaks a rule of the standard
    (default: run it, with a warning, where that is unambiguous). ``isolate``,
    ``timeout``, ``call_timeout``, ``real_time``: see :meth:`Runner.run`.
    """
    with Runner(system, stop_time, step, start_time, algorithm, parameter_files, record,
                output_interval, order, component_steps, strict) as runner:
        return runner.run(parameters, results_file, keep, progress, inputs, isolate,
                          timeout, call_timeout, real_time)
