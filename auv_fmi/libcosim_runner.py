"""Run an SSP system with libcosim (the Open Simulation Platform's engine, PyPI
``libcosimpy``): a co-simulation master that nobody here wrote, for comparison.

libcosim counts time in integer nanoseconds; its fixed-step algorithm is Jacobi-like (all
components step from the values exchanged at t). It passes the step to the FMUs as the
difference t_{k+1} - t_k of double times, as our master does.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def run_libcosim(system: Path, stop_time: float, step: float, record: list[str]
                 ) -> dict[str, np.ndarray]:
    """``time`` and the ``component.variable`` columns of ``record`` at every step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    step_ns = round(step * 1e9)
    execution = CosimExecution.from_ssp_file(str(system), step_size=step_ns)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    plan: dict[int, tuple[list[int], list[int]]] = {}
    for column, name in enumerate(record):
        component, _, variable = name.partition(".")
        refs = {v.name.decode(): v.reference for v in execution.slave_variables(index[component])}
        slave = plan.setdefault(index[component], ([], []))
        slave[0].append(refs[variable])
        slave[1].append(column)
    steps = round(stop_time / step)
    table = np.full((steps + 1, len(record)), np.nan)
    for k in range(1, steps + 1):
        execution.step()
        for slave, (refs, columns) in plan.items():
            table[k, columns] = observer.last_real_values(slave, refs)
    results = {"time": np.arange(steps + 1) * step_ns / 1e9}
    results |= {name: table[:, i] for i, name in enumerate(record)}
    return results
