"""The in-process engine's pure-core mode: each FMU of the project as a block around its
FMI-free core, with the ports of its FMU, for studies that run thousands of loops.

A block holds its core, its ``inputs`` (start values until connected ones are read) and
the ``outputs`` it shows. It initialises as its FMU does at the end of its
initialisation, from the inputs it reads then (the components before it in the step
order initialised, those after it at their outputs' start values, as the master
propagates them), and steps by calling its core with the values its slave would pass.
:func:`run` connects blocks by name ("component.variable", as a system file does) and
drives them with auv_fmi.running.engine, so the studies' loops keep the co-simulation's
sampling rules by construction; tests/test_closed_loop.py, tests/test_paper_system.py
and tests/test_realistic.py hold them to the co-simulation.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from operator import itemgetter

import numpy as np

from auv_fmi.running.engine import Timing, advance
from controller_fmu.core import ESTIMATE_INPUTS, REFERENCE_INPUTS, STATE_INPUTS
from current_fmu.core import OceanCurrent
from plant_fmu.core import STATE_NAMES, AUVPlantModel
from reference_fmu.core import OUTPUT_NAMES, Helix
from sensors_fmu.core import NavigationSensors
from thruster_fmu.core import AXES, Thrusters

THRUST = tuple(f"tau_{axis}" for axis in AXES)
#: the plant's acceleration outputs
RATES = ("udot", "vdot", "rdot", "wdot")
CURRENT = ("current_x", "current_y", "current_z")


class CoreBlock:
    """A core with its FMU's ports; subclasses say how it initialises and steps."""

    def __init__(self, outputs: Mapping[str, float], inputs: Iterable[str] = ()):
        self.outputs: dict[str, float] = dict(outputs)  # at their start values
        self.inputs: dict[str, float] = dict.fromkeys(inputs, 0.0)
        self.shown: dict[str, float] = self.outputs
        self.links: list[tuple[str, CoreBlock, str]] = []  # input, source, its output
        self.connected: set[str] = set()
        self._reads: list[tuple[CoreBlock, Callable, tuple[str, ...]]] = []

    def connect(self) -> None:
        """Group the links by source (one read of each source's outputs per pull);
        subclasses also settle here what depends on which inputs are connected."""
        sources: dict[int, tuple[CoreBlock, list[str], list[str]]] = {}
        for name, source, output in self.links:
            entry = sources.setdefault(id(source), (source, [], []))
            entry[1].append(output)
            entry[2].append(name)
        self._reads = [(source, values_of(outputs), tuple(names))
                       for source, outputs, names in sources.values()]
        self.reads = bool(self._reads)
        self.connected = {name for name, _, _ in self.links}

    def pull(self) -> None:
        update = self.inputs.update
        for source, values, names in self._reads:
            update(zip(names, values(source.shown)))

    def publish(self) -> None:
        self.shown = self.outputs

    def initialize(self, t: float) -> None:
        """The outputs at the end of the FMU's initialisation, from the inputs read."""

    def step(self, t: float, h: float) -> None:
        raise NotImplementedError


class PlantBlock(CoreBlock):
    """AUVPlant: the thrust in, the state out (and with ``accelerations`` the rates
    udot ... wdot at the end of each step, the FMU's acceleration outputs)."""

    def __init__(self, model: AUVPlantModel, accelerations: bool = False):
        names = STATE_NAMES + (RATES if accelerations else ())
        super().__init__(dict.fromkeys(names, 0.0), THRUST + CURRENT)
        self.model, self.accelerations = model, accelerations
        self.tau, self.flow = itemgetter(*THRUST), None

    def connect(self) -> None:
        super().connect()
        self.flow = itemgetter(*CURRENT) if self.connected & set(CURRENT) else None

    def _current(self) -> dict:
        return {} if self.flow is None else {"current": self.flow(self.inputs)}

    def _show(self, t: float, tau: tuple[float, float, float], current: dict) -> None:
        out = self.outputs
        out.update(zip(STATE_NAMES, self.model.state))
        if self.accelerations:
            rates = self.model.derivatives(t, self.model.state, *tau, **current)[4:]
            out.update(zip(RATES, rates))

    def initialize(self, t: float) -> None:
        self._show(t, self.tau(self.inputs), self._current())

    def step(self, t: float, h: float) -> None:
        tau, current = self.tau(self.inputs), self._current()
        self.model.step(t, h, *tau, **current)
        self._show(t + h, tau, current)


class ReferenceBlock(CoreBlock):
    """HelixReference: the reference at the end of each step."""

    def __init__(self, helix: Helix):
        super().__init__(dict.fromkeys(OUTPUT_NAMES, 0.0))
        self.helix = helix

    def initialize(self, t: float) -> None:
        self.outputs.update(zip(OUTPUT_NAMES, self.helix.evaluate(t)))

    def step(self, t: float, h: float) -> None:
        self.outputs.update(zip(OUTPUT_NAMES, self.helix.evaluate(t + h)))


class ControllerBlock(CoreBlock):
    """ARCController or LOSPIDController: the state and the reference at t in, the
    thrust for [t, t + h] out; ARC also takes the estimates (udot ... f_w) when they are
    connected (LOS + PID has the same inputs and ignores them: ``estimates`` False)."""

    def __init__(self, core, estimates: bool = True):
        super().__init__(core.outputs, STATE_INPUTS + REFERENCE_INPUTS + ESTIMATE_INPUTS)
        self.core, self.estimates = core, estimates
        self.state, self.ref = itemgetter(*STATE_INPUTS), itemgetter(*REFERENCE_INPUTS)
        self.taken = None  # the estimates, when connected and taken

    def connect(self) -> None:
        super().connect()
        if self.estimates and self.connected & set(ESTIMATE_INPUTS):
            self.taken = itemgetter(*ESTIMATE_INPUTS)

    def step(self, t: float, h: float) -> None:
        inputs = self.inputs
        if self.taken is not None:
            out = self.core.step(t, h, self.state(inputs), self.ref(inputs),
                                 list(self.taken(inputs)))
        else:
            out = self.core.step(t, h, self.state(inputs), self.ref(inputs))
        self.outputs = out


class SensorsBlock(CoreBlock):
    """NavigationSensors: the plant's state and accelerations in (``<name>_true``), the
    reports out."""

    TRUE = tuple(f"{n}_true" for n in (*STATE_NAMES, "udot", "vdot", "wdot"))

    def __init__(self, core: NavigationSensors):
        super().__init__(core.outputs, self.TRUE)
        self.core = core

    def _truth(self) -> tuple[tuple[float, ...], tuple[float, float, float]]:
        values = itemgetter(*self.TRUE)(self.inputs)
        return values[:8], values[8:]

    def initialize(self, t: float) -> None:
        self.outputs = self.core.preview(t, *self._truth())

    def step(self, t: float, h: float) -> None:
        self.outputs = self.core.step(t, *self._truth())


class NavigationBlock(CoreBlock):
    """NavigationFilter: the sensors' reports in (``<name>_m``, ``<channel>_time``) and
    the commanded thrust, the estimate out."""

    def __init__(self, core, measured: Sequence[str], times: Sequence[str]):
        self.measured = {f"{n}_m": n for n in measured} | {n: n for n in times}
        super().__init__(core.outputs, (*self.measured, *THRUST))
        self.core = core

    def _measured(self) -> dict[str, float]:
        return {name: self.inputs[port] for port, name in self.measured.items()}

    def initialize(self, t: float) -> None:
        self.outputs = self.core.preview(self._measured())

    def step(self, t: float, h: float) -> None:
        self.outputs = self.core.step(t, self._measured(), itemgetter(*THRUST)(self.inputs))


class ThrustersBlock(CoreBlock):
    """Thrusters: the command in (``tau_<axis>_cmd``), the mean delivered thrust over
    the step out."""

    COMMAND = tuple(f"{n}_cmd" for n in THRUST)

    def __init__(self, core: Thrusters):
        super().__init__(core.outputs, self.COMMAND)
        self.core = core

    def step(self, t: float, h: float) -> None:
        self.outputs = self.core.step(t, h, itemgetter(*self.COMMAND)(self.inputs))


class CurrentBlock(CoreBlock):
    """OceanCurrent: no inputs, the current at the end of each step out. Before its
    initialisation it shows the default current (its FMU's start values)."""

    def __init__(self, core: OceanCurrent):
        super().__init__(OceanCurrent().outputs)
        self.core = core

    def initialize(self, t: float) -> None:
        self.outputs = self.core.outputs

    def step(self, t: float, h: float) -> None:
        self.outputs = self.core.step(t, h)


def run(blocks: Mapping[str, CoreBlock], connections: Iterable[tuple[str, str, str, str]],
        order: Sequence[str], timing: Timing, record: Mapping[str, Sequence[str] | None],
        every: Mapping[str, int] | None = None) -> dict[str, np.ndarray]:
    """Connect ``blocks`` by ``connections`` (start component, output, end component,
    input), initialise them in ``order``, run them Gauss-Seidel in that order (each
    component with its step in base steps from ``every``, 1 unless given), and return
    ``time`` and one array per ``component.variable`` of ``record`` (component -> names,
    None: all its outputs)."""
    for start, output, end, name in connections:
        for component in (start, end):
            if component not in blocks:
                raise KeyError(f"connection {start}.{output} -> {end}.{name}: no component "
                               f"{component} (components: {', '.join(blocks)})")
        source, target = blocks[start], blocks[end]
        if output not in source.outputs:
            raise KeyError(f"connection {start}.{output} -> {end}.{name}: {start} has no "
                           f"output {output}")
        if name not in target.inputs:
            raise KeyError(f"connection {start}.{output} -> {end}.{name}: {end} has no "
                           f"input {name}")
        target.links.append((name, source, output))
    for block in blocks.values():
        block.connect()
    for name in order:  # initialisation: each reads what the others show by then
        block = blocks[name]
        block.pull()
        block.initialize(timing.start)
        block.publish()
    names = {component: tuple(record[component] or blocks[component].outputs)
             for component in record}
    rows = {component: [] for component in names}  # one tuple of values per row
    readers = [(rows[c].append, blocks[c], values_of(ns)) for c, ns in names.items()]
    times: list[float] = []

    def row(t: float) -> None:
        times.append(t)
        for append, block, values in readers:
            append(values(block.shown))

    row(timing.start)
    every = every or {}
    advance([(blocks[name], every.get(name, 1)) for name in order], timing, False, row)
    results = {"time": np.array(times)}
    for component, columns in names.items():
        table = np.array(rows[component], dtype=float).reshape(len(times), len(columns))
        results |= {f"{component}.{name}": table[:, i].copy()
                    for i, name in enumerate(columns)}
    return results


def values_of(names: Sequence[str]) -> Callable[[Mapping[str, float]], tuple]:
    """A function of a mapping that returns the values of ``names``, always as a tuple."""
    if len(names) == 1:
        name = names[0]
        return lambda mapping: (mapping[name],)
    return itemgetter(*names)

