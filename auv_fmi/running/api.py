"""The Python API for the fmpy user: :func:`simulate` takes fmpy's argument names and
returns what ``fmpy.simulate_fmu`` returns, a NumPy structured array with a ``time``
field and one field per variable; :func:`variables` lists what a system or an FMU has.

A system (``.ssd``/``.ssp``) names its variables ``component.variable``; one FMU given
directly names them as fmpy does, without a component (``"h"``, not ``"ball.h"``). The
richer :class:`master.Results` (with ``info``: settings, order, every value the run set)
comes from :func:`master.simulate` and :class:`master.Runner`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from pathlib import Path

import numpy as np

from master import Runner


def _single_fmu(filename: str | Path) -> str | None:
    """The component name the master gives an FMU given alone, or None for a system."""
    path = Path(filename)
    if path.suffix.lower() != ".fmu":
        return None
    from master.ssp import read_fmu

    return next(iter(read_fmu(path).components))


def simulate(filename: str | Path, start_time: float | None = None,
             stop_time: float | None = None, step_size: float | None = None,
             output_interval: float | None = None,
             start_values: Mapping[str, object] | None = None,
             output: Iterable[str] | None = None, input: np.ndarray | None = None,
             step_finished: Callable[[float, object], bool | None] | None = None,
             algorithm: str | None = None, parameter_files: Iterable[str | Path] = (),
             results_file: str | Path | None = None,
             real_time: float | None = None) -> np.ndarray:
    """Simulate a system or one FMU and return the result as a structured array.

    The arguments that fmpy's ``simulate_fmu`` also has mean the same:
    ``start_time``, ``stop_time``, ``step_size`` (the communication step) and
    ``output_interval`` (default: the file's, or the FMU's DefaultExperiment),
    ``start_values`` ({name: value}; parameters, inputs and everything else FMI 2.0 lets
    a master set before initialisation, checked against type and min/max), ``output``
    (names to record; default: every output), ``input`` (a structured array with
    ``time`` and one field per input, a Real interpolated linearly, other types held,
    as fmpy does), ``step_finished(time, runner)`` (called after every step with the
    :class:`master.Runner`, where fmpy passes its recorder; False ends the run there).
    Beyond fmpy: ``algorithm`` ("gauss-seidel" or "jacobi"; default: the system's),
    ``parameter_files`` (``.ssv``), ``results_file`` (a CSV streamed as the run goes),
    ``real_time`` (a real-time factor: each step held to the wall clock, master.pacing;
    default: the system file's).
    Errors are :class:`master.errors.MasterError` with a message naming what is wrong.
    """
    single = _single_fmu(filename)

    def full(name: str) -> str:
        return f"{single}.{name}" if single is not None else name

    values = {full(k): v for k, v in (start_values or {}).items()}
    record = [full(n) for n in output] if output is not None else None
    if input is not None and single is not None:
        names = input.dtype.names or ()
        input = input.copy()
        input.dtype.names = tuple(n if n == "time" else full(n) for n in names)
    progress = None
    with Runner(filename, stop_time, step_size, start_time, algorithm, list(parameter_files),
                record, output_interval) as runner:
        if step_finished is not None:
            def progress(time: float, start: float, stop: float) -> bool | None:
                return step_finished(time, runner)
        results = runner.run(values, results_file, True, progress, input,
                             real_time=real_time)
    table = results.table
    if single is not None:
        table = table.copy()
        table.dtype.names = tuple(n.removeprefix(f"{single}.") for n in table.dtype.names)
    return table


def variables(filename: str | Path, strict: bool = False) -> list[dict[str, object]]:
    """Every variable of every component of a system (or of one FMU): component, name,
    type, causality, variability, initial, unit, start, min, max, description, and
    ``value``, the value a run starts from (the system's bindings, else the start).
    A name the FMU declares twice is listed twice, as declared."""
    return describe(filename, strict)[0]


def problems(filename: str | Path) -> dict[str, list[str]]:
    """Per component, what its FMU's modelDescription.xml breaks of the FMI standard
    (fmpy's validator; an empty list for a valid FMU)."""
    return describe(filename)[1]


def describe(filename: str | Path, strict: bool = False
             ) -> tuple[list[dict[str, object]], dict[str, list[str]]]:
    """:func:`variables` and :func:`problems` of a system, from one reading of it."""
    from master.simulation import start_value

    with Runner(filename, strict=strict) as runner:
        found = {name: list(p) for name, p in runner.checked.problems.items()}
        rows = []
        for component, description in runner.checked.descriptions.items():
            bound = runner.bindings[component]
            for v in description.modelVariables:
                declared = v.declaredType
                unit = v.unit or getattr(declared, "unit", None)
                rows.append({
                    "component": component, "name": v.name, "type": v.type,
                    "causality": v.causality, "variability": v.variability,
                    "initial": v.initial if v.causality != "input" else None,
                    "unit": unit, "start": v.start,
                    "min": v.min if v.min is not None else getattr(declared, "min", None),
                    "max": v.max if v.max is not None else getattr(declared, "max", None),
                    "description": v.description,
                    "value": bound.get(v.name, start_value(v) if v.start is not None
                                       else None),
                })
    return rows, found

