"""The system description the master runs: components, connections, parameters and the
default experiment. Independent of the file format it was read from."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass(frozen=True)
class Endpoint:
    """``component.variable``."""

    component: str
    variable: str

    def __str__(self) -> str:
        return f"{self.component}.{self.variable}"


@dataclass(frozen=True)
class Connection:
    """start (an output) -> end (an input), optionally end = factor * start + offset.

    Connections to one input that name the same ``sum`` are added: end = the sum of
    their factor * start + offset (the Sum and VectorSum functions of the Open Simulation
    Platform's system structure, master.osp)."""

    start: Endpoint
    end: Endpoint
    factor: float = 1.0
    offset: float = 0.0
    sum: str | None = None
    #: SSP's Boolean-, Integer- or EnumerationMappingTransformation: its kind and its
    #: (source, target) entries as written (values, or enumeration item names)
    mapping_kind: str | None = None
    mapping: tuple[tuple[str, str], ...] = ()
    #: SSP's suppressUnitConversion: no conversion between the connectors' units
    suppress_units: bool = False

    def __str__(self) -> str:
        return f"{self.start} -> {self.end}"


@dataclass(frozen=True)
class Connector:
    """A connector the system file declares for a component: its kind (input, output,
    parameter, ...) and type (Real, Integer, Boolean, String, Enumeration, Binary; None
    if the file gives none)."""

    name: str
    kind: str | None
    type: str | None
    unit: str | None = None  # the unit the system file declares for it


@dataclass
class Component:
    """One FMU instance of the system, with the start values bound to it and the
    connectors the system file declares for it."""

    name: str
    fmu: Path
    parameters: dict[str, object] = field(default_factory=dict)
    connectors: list[Connector] = field(default_factory=list)


@dataclass
class SystemDescription:
    """Components (in file order), connections and default experiment."""

    name: str
    source: Path
    components: dict[str, Component]
    connections: list[Connection]
    start_time: float = 0.0
    stop_time: float | None = None
    step: float | None = None
    order: list[str] | None = None  # Gauss-Seidel order given in the file, if any
    #: components with a communication step of their own (a multiple of ``step``)
    component_steps: dict[str, float] = field(default_factory=dict)
    #: the coupling algorithm the file implies (None: the master's default,
    #: Gauss-Seidel); "jacobi" for the Open Simulation Platform's fixedStep, whose
    #: simulators all step from the values exchanged at t
    algorithm: str | None = None
    #: the units the system file defines: name -> (kg, m, s, A, K, mol, cd, rad exponents,
    #: factor, offset) of its SSP BaseUnit
    units: dict[str, tuple] = field(default_factory=dict)
    #: the real-time factor the file asks for (its master annotation's
    #: ``realTimeFactor``; None: as fast as it can; master.pacing)
    real_time: float | None = None
