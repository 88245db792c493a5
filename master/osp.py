"""Read the Open Simulation Platform's own system file, ``OspSystemStructure.xml``
(libcosim's configuration format), into the master's system description, as libcosim
reads it (libcosim's src/cosim/osp_config_parser.cpp):

- ``StartTime`` (default 0), ``EndTime`` (the default stop time), ``BaseStepSize`` (the
  step; libcosim's default 0.1 s), ``Algorithm`` (``fixedStep``, also when absent, as in
  files that predate the element; another is refused). libcosim's fixedStep steps every
  simulator from the values exchanged at t: the system's default algorithm is Jacobi;
- ``Simulators``: ``name``, ``source`` (relative to the file, or a ``file:`` URI),
  ``stepSize`` (the component's own step: the base step times max(1, ceil(stepSize /
  base)), libcosim's decimation, in whole nanoseconds), ``InitialValues`` of every type;
- ``VariableConnection`` (the output end found from the FMUs' causalities, as libcosim
  does), ``VariableGroupConnection`` through each FMU's ``<modelName>_OspModelDescription
  .xml`` (beside the FMU, else beside the file; groups matched by name, their nested
  groups and variables by order; groups of different sizes are an error);
- the functions ``LinearTransformation`` (signals ``in``, ``out``), ``Sum`` (``in[i]``,
  ``out``) and ``VectorSum`` (signal groups ``in[i]`` and ``out`` connected to variable
  groups), with ``SignalConnection`` and ``SignalGroupConnection``: each becomes
  connections of the master (a linear transformation, or the terms of a sum).
"""

from __future__ import annotations

import math
from pathlib import Path
from urllib.parse import unquote, urlparse

from lxml import etree

from master.errors import SystemFileError
from master.ssp_xml import parse_xml
from master.system import Component, Connection, Endpoint, SystemDescription
from master.validation import boolean_text

NAMESPACE = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
FILE_NAME = "OspSystemStructure.xml"
DEFAULT_STEP = 0.1  # libcosim's base step when the file gives none


def is_osp_file(path: Path) -> bool:
    """True if ``path`` is an OspSystemStructure.xml (by its root element)."""
    if path.suffix.lower() != ".xml":
        return False
    return etree.QName(parse_xml(path)).localname == "OspSystemStructure"


def _children(element: etree._Element, name: str) -> list[etree._Element]:
    return [e for e in element if isinstance(e.tag, str) and etree.QName(e).localname == name]


def _child(element: etree._Element, name: str) -> etree._Element | None:
    found = _children(element, name)
    return found[0] if found else None


def _number(text: str | None, what: str, kind=float):
    try:
        return kind(text)
    except (TypeError, ValueError):
        raise SystemFileError(f"{what}: {text!r} is not a number") from None


def _nanoseconds(seconds: float) -> int:
    return round(seconds * 1e9)


def _source(base: Path, source: str, where: str) -> Path:
    if "://" in source or source.startswith("file:"):
        uri = urlparse(source)
        if uri.scheme != "file":
            raise SystemFileError(f"{where}: source {source!r}: only files are supported "
                                  f"(not {uri.scheme}://, e.g. proxyfmu)")
        return Path(unquote(uri.path))
    path = Path(source)
    return path if path.is_absolute() else base / path


def _initial_values(simulator: etree._Element, where: str) -> dict[str, object]:
    values: dict[str, object] = {}
    block = _child(simulator, "InitialValues")
    for initial in _children(block, "InitialValue") if block is not None else []:
        name = initial.get("variable")
        typed = [e for e in initial if isinstance(e.tag, str)]
        if not name or len(typed) != 1:
            raise SystemFileError(f"{where}: an InitialValue needs a variable and one value")
        kind, raw = etree.QName(typed[0]).localname, typed[0].get("value")
        label = f"{where}: initial value of {name}"
        if kind == "Real":
            values[name] = _number(raw, label)
        elif kind in ("Integer", "Enumeration"):
            values[name] = _number(raw, label, int)
        elif kind == "Boolean":
            try:
                values[name] = boolean_text(raw)
            except ValueError:
                raise SystemFileError(f"{label}: {raw!r} is not a Boolean") from None
        elif kind == "String":
            values[name] = raw or ""
        else:
            raise SystemFileError(f"{label}: unknown type {kind}")
    return values


class Groups:
    """The variable groups of one FMU's OspModelDescription.xml: name -> (variables,
    nested groups), every nesting level findable by name (as libcosim finds them)."""

    def __init__(self, path: Path | None):
        self.path = path
        self.groups: dict[str, tuple[list[str], list[str]]] = {}
        if path is None:
            return
        root = parse_xml(path)
        top = next((e for e in root.iter() if isinstance(e.tag, str)
                    and etree.QName(e).localname == "VariableGroups"), None)
        for group in [e for e in top if isinstance(e.tag, str)] if top is not None else []:
            self._add(group)

    def _add(self, group: etree._Element) -> str:
        variables, nested = [], []
        for child in group:
            if not isinstance(child.tag, str):
                continue
            if etree.QName(child).localname == "Variable":
                variables.append(child.get("ref"))
            else:
                nested.append(self._add(child))
        self.groups.setdefault(group.get("name"), (variables, nested))
        return group.get("name")

    def variables(self, component: str, group: str, where: str
                  ) -> list[tuple[str, str]]:
        """(group path, variable) of every variable of ``group`` and its nested groups."""
        if self.path is None:
            raise SystemFileError(f"{where}: component {component} has no "
                                  "OspModelDescription.xml (beside its FMU or the file)")
        if group not in self.groups:
            raise SystemFileError(f"{where}: {self.path.name} of component {component} has "
                                  f"no variable group {group!r}")
        own, nested = self.groups[group]
        return [(group, v) for v in own] + [x for n in nested
                                            for x in self.variables(component, n, where)]

    def nested(self, group: str) -> list[str]:
        return self.groups[group][1]


def _pairs(a: tuple[str, str, Groups], b: tuple[str, str, Groups], where: str
           ) -> list[tuple[str, str]]:
    """The variables of two connected groups, paired as libcosim pairs them: nested
    groups by order, then each group's own variables by order; sizes must agree."""
    (ca, ga, da), (cb, gb, db) = a, b
    da.variables(ca, ga, where)  # the groups exist
    db.variables(cb, gb, where)
    na, nb = da.nested(ga), db.nested(gb)
    if len(na) != len(nb):
        raise SystemFileError(f"{where}: variable groups {ca}:{ga} and {cb}:{gb} have "
                              f"{len(na)} and {len(nb)} nested groups")
    pairs = [p for x, y in zip(na, nb) for p in _pairs((ca, x, da), (cb, y, db), where)]
    va, vb = da.groups[ga][0], db.groups[gb][0]
    if len(va) != len(vb):
        raise SystemFileError(f"{where}: variable groups {ca}:{ga} and {cb}:{gb} have "
                              f"{len(va)} and {len(vb)} variables")
    return pairs + list(zip(va, vb))


def model_name(fmu: Path) -> str | None:
    """The modelName of an FMU's modelDescription.xml (None if it cannot be read)."""
    import zipfile

    try:
        with zipfile.ZipFile(fmu) as archive:
            root = etree.fromstring(archive.read("modelDescription.xml"),
                                    etree.XMLParser(resolve_entities=False, no_network=True))
        return root.get("modelName")
    except Exception:
        return None  # the FMU's own check names what is wrong with it


def _causalities(fmu: Path) -> dict[str, str]:
    from master.validation import read_description

    description, _ = read_description(fmu.stem, fmu)
    return {v.name: v.causality for v in description.modelVariables}


def read_osp(path: Path) -> SystemDescription:
    """The system of an OspSystemStructure.xml (or of a folder that holds one)."""
    path = Path(path)
    if path.is_dir():
        path = path / FILE_NAME
    if not path.is_file():
        raise SystemFileError(f"system file {path} does not exist")
    where = str(path)
    root = parse_xml(path)
    if etree.QName(root).localname != "OspSystemStructure":
        raise SystemFileError(f"{where}: not an OspSystemStructure file")
    base = path.parent
    text = {name: (_child(root, name).text or "").strip() if _child(root, name) is not None
            else None for name in ("StartTime", "EndTime", "BaseStepSize", "Algorithm")}
    algorithm = text["Algorithm"] or "fixedStep"
    if algorithm != "fixedStep":
        raise SystemFileError(f"{where}: Algorithm {algorithm!r} is not supported (the "
                              "master runs libcosim's fixedStep)")
    start = _number(text["StartTime"], f"{where}: StartTime") if text["StartTime"] else 0.0
    stop = _number(text["EndTime"], f"{where}: EndTime") if text["EndTime"] else None
    step = (_number(text["BaseStepSize"], f"{where}: BaseStepSize") if text["BaseStepSize"]
            else DEFAULT_STEP)
    if not step > 0.0:
        raise SystemFileError(f"{where}: BaseStepSize must be positive, not {step}")
    components: dict[str, Component] = {}
    steps: dict[str, float] = {}
    groups: dict[str, Groups] = {}
    simulators = _child(root, "Simulators")
    for simulator in _children(simulators, "Simulator") if simulators is not None else []:
        name, source = simulator.get("name"), simulator.get("source")
        label = f"{where}: simulator {name}"
        if not name or not source:
            raise SystemFileError(f"{where}: a Simulator needs name and source")
        if name in components:
            raise SystemFileError(f"{where}: two simulators are named {name!r}")
        fmu = _source(base, source, label)
        components[name] = Component(name, fmu, _initial_values(simulator, label))
        if simulator.get("stepSize") is not None:
            own = _number(simulator.get("stepSize"), f"{label}: stepSize")
            factor = max(1, math.ceil(_nanoseconds(own) / _nanoseconds(step)))
            if factor > 1:
                steps[name] = factor * step
        model = model_name(fmu) if fmu.is_file() else None
        found = [p for p in (fmu.parent / f"{model}_OspModelDescription.xml",
                             base / f"{model}_OspModelDescription.xml") if model and p.is_file()]
        groups[name] = Groups(found[0] if found else None)
    connections = _connections(root, components, groups, where)
    return SystemDescription(path.stem, path, components, connections, start_time=start,
                             stop_time=stop, step=step, component_steps=steps,
                             algorithm="jacobi")


def _endpoint(element: etree._Element, components: dict, where: str) -> tuple[str, str]:
    component, name = element.get("simulator"), element.get("name")
    if component not in components:
        raise SystemFileError(f"{where}: no simulator named {component!r}")
    return component, name


def _oriented(a: Endpoint, b: Endpoint, causality) -> tuple[Endpoint, Endpoint]:
    """(output, input): ``a`` first if it is an output or calculated parameter (as
    libcosim decides)."""
    return (a, b) if causality(a) in ("output", "calculatedParameter") else (b, a)


def _connections(root, components: dict[str, Component], groups: dict[str, Groups],
                 where: str) -> list[Connection]:
    causalities: dict[str, dict[str, str]] = {}

    def causality(endpoint: Endpoint) -> str | None:
        if endpoint.component not in causalities:
            fmu = components[endpoint.component].fmu
            causalities[endpoint.component] = _causalities(fmu) if fmu.is_file() else {}
        return causalities[endpoint.component].get(endpoint.variable)

    block = _child(root, "Connections")
    elements = [e for e in block if isinstance(e.tag, str)] if block is not None else []
    result: list[Connection] = []
    signals: dict[tuple[str, str], tuple[str, str]] = {}  # (function, signal) -> variable
    signal_groups: dict[tuple[str, str], tuple[str, str]] = {}
    for element in elements:
        kind = etree.QName(element).localname
        if kind in ("VariableConnection", "VariableGroupConnection"):
            tag = "Variable" if kind == "VariableConnection" else "VariableGroup"
            ends = [_endpoint(e, components, where) for e in _children(element, tag)]
            if len(ends) != 2:
                raise SystemFileError(f"{where}: a {kind} needs two {tag} elements")
            if kind == "VariableConnection":
                pairs = [(ends[0][1], ends[1][1])]
            else:
                label = f"{where}: VariableGroupConnection {ends[0][0]}:{ends[0][1]} - " \
                        f"{ends[1][0]}:{ends[1][1]}"
                pairs = _pairs((ends[0][0], ends[0][1], groups[ends[0][0]]),
                               (ends[1][0], ends[1][1], groups[ends[1][0]]), label)
            for va, vb in pairs:
                start, end = _oriented(Endpoint(ends[0][0], va), Endpoint(ends[1][0], vb),
                                       causality)
                result.append(Connection(start, end))
        elif kind in ("SignalConnection", "SignalGroupConnection"):
            group = kind == "SignalGroupConnection"
            signal = _child(element, "SignalGroup" if group else "Signal")
            variable = _child(element, "VariableGroup" if group else "Variable")
            if signal is None or variable is None:
                raise SystemFileError(f"{where}: a {kind} needs a signal and a variable")
            key = (signal.get("function"), signal.get("name"))
            (signal_groups if group else signals).setdefault(
                key, _endpoint(variable, components, where))
        else:
            raise SystemFileError(f"{where}: connection element {kind} is not supported")
    result += _functions(root, signals, signal_groups, groups, where)
    return result


def _functions(root, signals: dict, signal_groups: dict, groups: dict[str, Groups],
               where: str) -> list[Connection]:
    """The connections that the functions stand for: a LinearTransformation is one
    connection in -> out with its factor and offset, a Sum the terms in[i] -> out, a
    VectorSum the same per dimension through variable groups."""
    result: list[Connection] = []
    block = _child(root, "Functions")
    for function in [e for e in block if isinstance(e.tag, str)] if block is not None else []:
        kind, name = etree.QName(function).localname, function.get("name")
        label = f"{where}: function {name}"
        if kind == "LinearTransformation":
            source = _signal(signals, name, "in", label)
            target = _signal(signals, name, "out", label)
            result.append(Connection(
                Endpoint(*source), Endpoint(*target),
                _number(function.get("factor", "1"), f"{label}: factor"),
                _number(function.get("offset", "0"), f"{label}: offset")))
        elif kind == "Sum":
            count = _number(function.get("inputCount"), f"{label}: inputCount", int)
            target = Endpoint(*_signal(signals, name, "out", label))
            result += [Connection(Endpoint(*_signal(signals, name, f"in[{i}]", label)),
                                  target, sum=name) for i in range(count)]
        elif kind == "VectorSum":
            count = _number(function.get("inputCount"), f"{label}: inputCount", int)
            dimension = _number(function.get("dimension"), f"{label}: dimension", int)
            targets = _members(signal_groups, groups, name, "out", dimension, label)
            for i in range(count):
                sources = _members(signal_groups, groups, name, f"in[{i}]", dimension, label)
                result += [Connection(s, t, sum=f"{name}[{j}]")
                           for j, (s, t) in enumerate(zip(sources, targets))]
        else:
            raise SystemFileError(f"{label}: unknown function type {kind}")
    return result


def _signal(table: dict, function: str, signal: str, label: str) -> tuple[str, str]:
    """The (simulator, variable or group) that a function's signal is connected to."""
    if (function, signal) not in table:
        raise SystemFileError(f"{label}: signal {signal!r} is not connected")
    return table[(function, signal)]


def _members(signal_groups: dict, groups: dict[str, Groups], function: str, signal: str,
             dimension: int, label: str) -> list[Endpoint]:
    """The first ``dimension`` variables of the group a VectorSum's signal group is
    connected to (libcosim takes them by index)."""
    component, group = _signal(signal_groups, function, signal, label)
    found = [v for _, v in groups[component].variables(component, group, label)]
    if len(found) < dimension:
        raise SystemFileError(f"{label}: group {component}:{group} has {len(found)} "
                              f"variables, fewer than the dimension {dimension}")
    return [Endpoint(component, v) for v in found[:dimension]]
