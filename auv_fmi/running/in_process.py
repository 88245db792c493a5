"""``auv-fmi run --in-process``: a system file run without FMI.

Every component is the slave class whose code its FMU carries (plant_fmu.slave_auvplant,
...), instantiated in this process from this checkout; the system's bindings, the
``.ssv`` files and the run's values are set on it, and it is connected, initialised,
stepped and recorded exactly as the co-simulation master does (same settings, Jacobi or
Gauss-Seidel order, components with their own steps, recorded variables and output
interval, start values in the FMI state they belong to): the steps are the in-process
engine's (auv_fmi.running.engine), the master's sampling rules. Values pass between the
components as Python floats, which is what the master passes through C doubles, so the
results equal the co-simulation's bit for bit (tests/test_in_process.py). The FMUs'
model descriptions are still read: they are the components' interface that the system
file is checked against.

A component whose FMU has no Python slave here (AUVPlantC, a third-party FMU) cannot run
in-process: that is an :class:`InProcessError`, as is anything else the loop cannot do.
"""

from __future__ import annotations

import importlib
import logging
from collections.abc import Callable, Mapping
from pathlib import Path

from auv_fmi.running.engine import Timing, advance
from master import Runner
from master.errors import MasterError
from master.fmi_logging import LEVELS
from master.recorder import Recorder, Results
from master.simulation import effective_parameters
from master.slaves import failure

#: model identifier -> (module, class) of the slave whose code that FMU carries
SLAVES = {
    "AUVPlant": ("plant_fmu.slave_auvplant", "AUVPlant"),
    "HelixReference": ("reference_fmu.slave_helixreference", "HelixReference"),
    "ARCController": ("controller_fmu.slave_arccontroller", "ARCController"),
    "LOSPIDController": ("lospid_fmu.slave_lospidcontroller", "LOSPIDController"),
    "NavigationSensors": ("sensors_fmu.slave_navigationsensors", "NavigationSensors"),
    "Thrusters": ("thruster_fmu.slave_thrusters", "Thrusters"),
    "OceanCurrent": ("current_fmu.slave_oceancurrent", "OceanCurrent"),
    "NavigationFilter": ("navigation_fmu.slave_navigationfilter", "NavigationFilter"),
}


class InProcessError(MasterError):
    """A system or an option that the in-process loop cannot honour."""


class Component:
    """One slave object, driven the way the FMU's binary drives it."""

    def __init__(self, name: str, identifier: str):
        if identifier not in SLAVES:
            raise InProcessError(
                f"component {name}: its FMU ({identifier}) has no Python slave in this "
                f"project to run in-process (in-process: {', '.join(SLAVES)}); run the "
                "co-simulation instead")
        module, cls = SLAVES[identifier]
        self.name = name
        self.slave = getattr(importlib.import_module(module), cls)(instance_name=name)
        self.variables = {v.name: v for v in self.slave.vars.values()}
        self.logger = logging.getLogger(f"master.fmu.{name}")
        self.messages: list[tuple[int, str]] = []

    def set(self, values: Mapping[str, object]) -> None:
        for name, value in values.items():
            self.variables[name].setter(value)

    def get(self, name: str) -> object:
        return self.variables[name].getter()

    def call(self, what: str, function: Callable, *args, time: float | None = None) -> None:
        """Run a slave method; fail as the master does when the FMU would return
        fmi2Error (the slave's status), quoting the slave's messages."""
        done = function(*args)
        for entry in self.slave.log_queue:
            status = int(entry.status)
            self.messages.append((status, entry.msg))
            self.logger.log(LEVELS.get(status, logging.INFO), "[%s] %s", self.name, entry.msg)
        self.slave.log_queue.clear()
        if int(self.slave._status) >= 3 or done is False:
            status = 3 if int(self.slave._status) >= 3 else 2  # fmi2Error, fmi2Discard
            raise failure(self.name, what, time, status,
                          [m for s, m in self.messages if s >= 1])


def simulate(system: str | Path, stop_time: float | None = None, step: float | None = None,
             algorithm: str | None = None, parameters: Mapping[str, object] | None = None,
             parameter_files: list[str | Path] = (), order: list[str] | None = None,
             record: list[str] | None = None, output_interval: float | None = None,
             results_file: str | Path | None = None, keep: bool = True,
             progress: Callable[[float, float, float], None] | None = None) -> Results:
    """:func:`master.simulate` for a system of this project's FMUs, without FMI."""
    with Runner(system, stop_time, step, None, algorithm, parameter_files, record,
                output_interval, order) as runner:
        bindings = runner.bind(parameters)
        components = {name: Component(name, runner.checked.descriptions[name]
                                      .coSimulation.modelIdentifier)
                      for name in runner.description.components}
        return _run(runner, components, bindings, results_file, keep, progress)


class SlaveBlock:
    """A :class:`Component` as the engine drives it: its inputs written from the outputs
    the others show (a Real through a C double: a Python float, times the connection's
    factor, plus its offset), its outputs shown as read after its step."""

    def __init__(self, component: Component, read: set[str]):
        self.component, self.read = component, sorted(read)
        self.links: list[tuple] = []  # (setter, source block, output, factor, offset, real)
        self.shown: dict[str, object] = {}

    def pull(self) -> None:
        for setter, source, output, factor, offset, real in self.links:
            value = source.shown[output]
            setter(float(value) * factor + offset if real else value)

    def step(self, t: float, h: float) -> None:
        component = self.component
        component.call("fmi2DoStep", component.slave.do_step, t, h, time=t)

    def publish(self) -> None:
        get = self.component.get
        self.shown = {name: get(name) for name in self.read}


def _run(runner: Runner, components: dict[str, Component],
         bindings: dict[str, dict[str, object]], results_file, keep, progress) -> Results:
    s = runner.settings
    checked = runner.checked
    read: dict[str, set[str]] = {name: set() for name in components}
    for c in runner.description.connections:
        read[c.start.component].add(c.start.variable)
    for e in runner.record:
        read[e.component].add(e.variable)
    blocks = {name: SlaveBlock(component, read[name])
              for name, component in components.items()}
    for c in runner.description.connections:
        real = checked.variable(c.end).type == "Real"
        target = components[c.end.component]
        blocks[c.end.component].links.append((
            target.variables[c.end.variable].setter, blocks[c.start.component],
            c.start.variable, c.factor, c.offset, real))
    convert = {"Real": float, "Integer": int, "Enumeration": int, "Boolean": bool,
               "String": str}
    record = [(blocks[e.component], e.variable, convert[checked.variable(e).type])
              for e in runner.record]

    def row() -> list:
        return [kind(block.shown[v]) for block, v, kind in record]

    recorder = Recorder([str(e) for e in runner.record], s.steps // s.output_every + 1,
                        Path(results_file) if results_file else None, keep,
                        [checked.variable(e).type for e in runner.record])
    try:
        for name, component in components.items():  # start values, as the master sets them
            variables = checked.variables[name]
            component.set({k: v for k, v in bindings[name].items()
                           if variables[k].causality != "input"})
            component.slave.setup_experiment(s.start_time, s.stop_time, None)
        for name, component in components.items():
            component.slave.enter_initialization_mode()
            component.set({k: v for k, v in bindings[name].items()
                           if checked.variables[name][k].causality == "input"})
        for phase in ("in", "after"):
            for block in blocks.values():  # each input from its source's output as it is
                for source in {link[1] for link in block.links}:
                    source.publish()
                block.pull()
            if phase == "in":
                for component in components.values():
                    component.call("fmi2ExitInitializationMode",
                                   component.slave.exit_initialization_mode, time=s.start_time)
        for block in blocks.values():
            block.publish()
        recorder.record(s.start_time, row())
        every = {name: n for name, n, _ in s.ratios}
        advance([(blocks[name], every.get(name, 1)) for name in runner.order],
                Timing(s.start_time, s.stop_time, s.step, s.steps, s.output_every),
                s.algorithm == "jacobi", lambda t: recorder.record(t, row()), progress)
        for component in components.values():
            component.slave.terminate()
    finally:
        recorder.close()
    info = {"system": str(runner.description.source), "algorithm": s.algorithm,
            "in_process": True, "start_time": s.start_time, "stop_time": s.stop_time,
            "step": s.step, "output_interval": s.step * s.output_every, "order": runner.order,
            "parameters": effective_parameters(checked, bindings)}
    if s.ratios:
        info["component_steps"] = {name: value for name, _, value in s.ratios}
    return recorder.results(info)
