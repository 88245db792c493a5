"""Run an SSP system with libcosim (the Open Simulation Platform's engine, PyPI
``libcosimpy``): a co-simulation master that nobody here wrote, for comparison.

libcosim counts time in integer nanoseconds; its fixed-step algorithm is Jacobi-like (all
components step from the values exchanged at t). It passes the step to the FMUs as the
difference t_{k+1} - t_k of double times, as our master does.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def write_osp_config(ssd: Path, target: Path, step: float,
                     component_steps: dict[str, float] | None = None) -> Path:
    """The system of ``ssd`` as libcosim's own OspSystemStructure.xml (which, unlike its
    SSP reader, takes a step size per simulator): components with their FMUs and
    ``component_steps``, connections, Real/Integer/Boolean/String bindings."""
    from lxml import etree

    from master.ssp import read_system

    system = read_system(Path(ssd), target.parent)
    ns = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
    root = etree.Element(f"{{{ns}}}OspSystemStructure", nsmap={None: ns}, version="0.1")
    etree.SubElement(root, f"{{{ns}}}BaseStepSize").text = repr(step)
    etree.SubElement(root, f"{{{ns}}}Algorithm").text = "fixedStep"
    simulators = etree.SubElement(root, f"{{{ns}}}Simulators")
    for name, component in system.components.items():
        simulator = etree.SubElement(simulators, f"{{{ns}}}Simulator", name=name,
                                     source=str(Path(component.fmu).resolve()))
        if name in (component_steps or {}):
            simulator.set("stepSize", repr(component_steps[name]))
        if component.parameters:
            values = etree.SubElement(simulator, f"{{{ns}}}InitialValues")
            for variable, value in component.parameters.items():
                kind = {bool: "Boolean", int: "Integer", float: "Real"}.get(type(value),
                                                                            "String")
                initial = etree.SubElement(values, f"{{{ns}}}InitialValue", variable=variable)
                etree.SubElement(initial, f"{{{ns}}}{kind}",
                                 value=str(value).lower() if kind == "Boolean" else str(value))
    connections = etree.SubElement(root, f"{{{ns}}}Connections")
    for c in system.connections:
        link = etree.SubElement(connections, f"{{{ns}}}VariableConnection")
        for end in (c.start, c.end):
            etree.SubElement(link, f"{{{ns}}}Variable", simulator=end.component,
                             name=end.variable)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8",
                                      pretty_print=True))
    return target


def run_libcosim(system: Path, stop_time: float, step: float, record: list[str]
                 ) -> dict[str, np.ndarray]:
    """``time`` and the ``component.variable`` columns of ``record`` at every step;
    ``system`` is an SSP file or an OspSystemStructure.xml (:func:`write_osp_config`)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    step_ns = round(step * 1e9)
    if Path(system).suffix == ".xml":
        execution = CosimExecution.from_osp_config_file(str(system))
    else:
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
