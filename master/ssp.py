"""Read SSP 1.0 system files: a ``.ssd`` file or a ``.ssp`` archive, with inline
``ssv:ParameterValues`` and external ``.ssv`` parameter files.

fmpy's ``fmpy.ssp.ssd.read_ssd`` reads only ``.ssp`` archives and its ``simulate_ssp``
ignores parameter bindings, so the structure is read here; the files are still checked
against the SSP schemas that fmpy ships. XML is parsed without DTDs, entities or network
access, and archives are unpacked only inside the run's own folder.
"""

from __future__ import annotations

import math
import zipfile
from pathlib import Path, PurePosixPath

from lxml import etree

from master.errors import SystemFileError
from master.osp import FILE_NAME, is_osp_file, read_osp
from master.ssp_xml import NS, parse_xml
from master.system import Component, Connection, Connector, Endpoint, SystemDescription
from master.validation import Text, boolean_text

#: ``ssc:Annotation`` type of the master's settings in a system file. Its one child element
#: (any name) may carry ``stepSize`` (the communication step; SSP 1.0 has no place for it)
#: and ``order`` (the Gauss-Seidel order, component names separated by spaces or commas).
ANNOTATION_TYPE = "org.auv-fmi.master"
CONNECTOR_TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration", "Binary")
MAX_ARCHIVE_BYTES = 4 << 30  # refuse archives that unpack to more than 4 GiB


def extract_archive(archive: Path, folder: Path) -> Path:
    """Unpack the ``.ssp`` ``archive`` into ``folder`` (entries must stay inside it);
    return the path of its SystemStructure.ssd."""
    try:
        zf = zipfile.ZipFile(archive)
    except (OSError, zipfile.BadZipFile) as error:
        raise SystemFileError(f"{archive}: not a readable SSP (zip) archive: {error}") from None
    with zf:
        total = 0
        root = folder.resolve()
        for info in zf.infolist():
            name = PurePosixPath(info.filename.replace("\\", "/"))
            target = (root / name).resolve()
            if name.is_absolute() or ".." in name.parts or ":" in info.filename or \
                    not target.is_relative_to(root):
                raise SystemFileError(f"{archive}: entry {info.filename!r} would be written "
                                      "outside the extraction folder; refusing the archive")
            if (info.external_attr >> 16) & 0o170000 == 0o120000:
                raise SystemFileError(f"{archive}: entry {info.filename!r} is a symbolic link;"
                                      " refusing the archive")
            total += info.file_size
            if total > MAX_ARCHIVE_BYTES:
                raise SystemFileError(f"{archive}: unpacks to more than "
                                      f"{MAX_ARCHIVE_BYTES >> 30} GiB; refusing the archive")
        zf.extractall(root)
    ssd = root / "SystemStructure.ssd"
    if not ssd.is_file():
        raise SystemFileError(f"{archive}: has no SystemStructure.ssd at its root")
    return ssd


class EnumerationItem(Text):
    """An ``ssv:Enumeration`` value: an item name, or its number as text."""


def _value(parameter: etree._Element, where: str):
    name = parameter.get("name")
    for kind, convert in (("Real", float), ("Integer", int), ("Boolean", boolean_text),
                          ("String", str), ("Enumeration", EnumerationItem),
                          ("Binary", bytes.fromhex)):
        element = parameter.find(f"ssv:{kind}", NS)
        if element is not None:
            raw = element.get("value")
            try:
                return name, convert(raw)
            except (TypeError, ValueError):
                raise SystemFileError(f"{where}: parameter {name}: {raw!r} is not a valid "
                                      f"{kind}") from None
    raise SystemFileError(f"{where}: parameter {name}: only Real, Integer, Boolean, String, "
                          "Enumeration and Binary values are supported")


def parameter_set(element: etree._Element, where: str) -> dict[str, object]:
    """The parameters of an ``ssv:ParameterSet`` element, by name."""
    return dict(_value(p, where) for p in element.findall("ssv:Parameters/ssv:Parameter", NS))


def read_ssv(path: Path) -> dict[str, object]:
    """The parameters of a ``.ssv`` file, by name."""
    root = parse_xml(path, "SystemStructureParameterValues.xsd")
    return parameter_set(root, str(path))


def _bindings(element: etree._Element, base: Path, where: str) -> dict[str, object]:
    values: dict[str, object] = {}
    for binding in element.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
        if binding.find("ssd:ParameterMapping", NS) is not None:
            raise SystemFileError(f"{where}: parameter mappings (.ssm) are not supported")
        prefix = binding.get("prefix", "")
        found: dict[str, object] = {}
        source = binding.get("source")
        if source is not None:
            found |= read_ssv(_resolve(base, source, where))
        for inline in binding.findall("ssd:ParameterValues/ssv:ParameterSet", NS):
            found |= parameter_set(inline, where)
        values |= {prefix + name: value for name, value in found.items()}
    return values


def _resolve(base: Path, source: str, where: str) -> Path:
    if source.startswith("file:"):
        source = source[5:].lstrip("/") if not source.startswith("file:///") else source[7:]
    path = Path(source)
    path = path if path.is_absolute() else base / path
    if not path.exists():
        raise SystemFileError(f"{where}: file {path} does not exist")
    return path


def _connectors(element: etree._Element) -> list[Connector]:
    """The connectors a component element declares, with their kind and type."""
    connectors = []
    for connector in element.findall("ssd:Connectors/ssd:Connector", NS):
        kind = unit = None
        for child in connector:
            if isinstance(child.tag, str) and etree.QName(child).namespace == NS["ssc"] \
                    and etree.QName(child).localname in CONNECTOR_TYPES:
                kind, unit = etree.QName(child).localname, child.get("unit")
                break
        connectors.append(Connector(connector.get("name"), connector.get("kind"), kind,
                                    unit))
    return connectors


def _master_settings(system: etree._Element, where: str
                     ) -> tuple[float | None, list | None, dict[str, float], float | None]:
    """The master's annotation: stepSize, order, the step of each component that has
    its own (``<Component name="NAME" stepSize="H"/>`` children), and realTimeFactor
    (master.pacing)."""
    for annotation in system.findall("ssd:Annotations/ssc:Annotation", NS):
        if annotation.get("type") != ANNOTATION_TYPE or len(annotation) == 0:
            continue
        settings = annotation[0]
        step, order = settings.get("stepSize"), settings.get("order")
        label = f"{where}: annotation {ANNOTATION_TYPE}"
        steps = {}
        for child in settings:
            if not isinstance(child.tag, str) or etree.QName(child).localname != "Component":
                continue
            name, value = child.get("name"), child.get("stepSize")
            if not name or value is None:
                raise SystemFileError(f"{label}: a Component element needs name and stepSize")
            if name in steps:
                raise SystemFileError(f"{label}: component {name!r} has two step sizes")
            steps[name] = _float(value, f"{label}: component {name}: stepSize")
        step = _float(step, f"{label}: stepSize") if step is not None else None
        factor = settings.get("realTimeFactor")
        if factor is not None:
            factor = _float(factor, f"{label}: realTimeFactor")
            if not (math.isfinite(factor) and factor > 0.0):
                raise SystemFileError(f"{label}: realTimeFactor {factor} must be a finite "
                                      "number > 0")
        return step, order.replace(",", " ").split() if order else None, steps, factor
    return None, None, {}, None


MAPPINGS = ("BooleanMappingTransformation", "IntegerMappingTransformation",
            "EnumerationMappingTransformation")
BASE_UNIT = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def _mapping(connection: etree._Element) -> tuple[str | None, tuple[tuple[str, str], ...]]:
    """A connection's mapping transformation: its kind and (source, target) entries."""
    for kind in MAPPINGS:
        element = connection.find(f"ssc:{kind}", NS)
        if element is not None:
            return kind, tuple((e.get("source"), e.get("target"))
                               for e in element.findall("ssc:MapEntry", NS))
    return None, ()


def _units(root: etree._Element) -> dict[str, tuple]:
    """The system file's unit definitions (``ssd:Units``): name -> SSP BaseUnit."""
    units = {}
    for unit in root.findall("ssd:Units/ssc:Unit", NS):
        base = unit.find("ssc:BaseUnit", NS)
        if base is None:
            continue
        units[unit.get("name")] = (*(int(base.get(k, 0)) for k in BASE_UNIT),
                                   float(base.get("factor", 1.0)),
                                   float(base.get("offset", 0.0)))
    return units


#: ``ssc:Annotation`` type of the Open Simulation Platform's annotations
OSP_ANNOTATION_TYPE = "com.opensimulationplatform"


def _osp_annotations(element: etree._Element) -> list[etree._Element]:
    return [a for a in element.findall("ssd:Annotations/ssc:Annotation", NS)
            if a.get("type") == OSP_ANNOTATION_TYPE]


def _local(element: etree._Element, name: str) -> list[etree._Element]:
    return [e for e in element.iter() if isinstance(e.tag, str)
            and etree.QName(e).localname == name]


def _osp_base_step(experiment: etree._Element, where: str) -> float | None:
    """The ``baseStepSize`` of OSP's ``osp:Algorithm/osp:FixedStepAlgorithm`` annotation of
    the default experiment (libcosim's step for an SSD); another algorithm is refused."""
    for annotation in _osp_annotations(experiment):
        for algorithm in _local(annotation, "Algorithm"):
            for child in (c for c in algorithm if isinstance(c.tag, str)):
                kind = etree.QName(child).localname
                if kind != "FixedStepAlgorithm":
                    raise SystemFileError(f"{where}: OSP algorithm {kind} is not supported "
                                          "(the master runs fixed steps)")
                return _float(child.get("baseStepSize"), f"{where}: OSP baseStepSize")
    return None


def _osp_step_hint(component: etree._Element, where: str) -> float | None:
    """OSP's ``osp:StepSizeHint value`` of a component, if it has one."""
    for annotation in _osp_annotations(component):
        for hint in _local(annotation, "StepSizeHint"):
            return _float(hint.get("value"), f"{where}: OSP StepSizeHint")
    return None


def _float(text: str, what: str) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        raise SystemFileError(f"{what} {text!r} is not a number") from None


def read_fmu(path: Path) -> SystemDescription:
    """An FMU given alone: a system of one component, named by the FMU's model
    identifier, with the FMU's default experiment (as fmpy: stop time 1 s if it has
    none, and a step of 10^(round(log10(horizon)) - 3) s)."""
    from master.validation import load_description

    path = Path(path)
    description = load_description(path.stem, path)
    name = description.coSimulation.modelIdentifier
    experiment = description.defaultExperiment
    start = float(experiment.startTime) if experiment and experiment.startTime else 0.0
    stop = float(experiment.stopTime) if experiment and experiment.stopTime else start + 1.0
    if experiment and experiment.stepSize:
        step = float(experiment.stepSize)
    elif stop > start:
        step = 10.0 ** (round(math.log10(stop - start)) - 3)
    else:
        step = None
    return SystemDescription(name, path, {name: Component(name, path)}, [], start_time=start,
                             stop_time=stop, step=step)


def read_system(path: Path, workdir: Path) -> SystemDescription:
    """Read the system in ``path``: an ``.ssd`` or ``.ssp`` (an archive is unpacked into
    ``workdir``; FMU and ``.ssv`` sources are relative to the ``.ssd`` file), an FMU
    alone (:func:`read_fmu`), or the Open Simulation Platform's OspSystemStructure.xml
    (or a folder with one; master.osp)."""
    path = Path(path)
    if path.is_dir() and (path / FILE_NAME).is_file():  # as libcosim: the folder of one
        return read_osp(path)
    if not path.is_file():
        raise SystemFileError(f"system file {path} does not exist")
    if path.suffix.lower() == ".fmu":
        return read_fmu(path)
    if is_osp_file(path):
        return read_osp(path)
    ssd = extract_archive(path, workdir) if path.suffix.lower() == ".ssp" else path
    where = str(path)
    root = parse_xml(ssd, "SystemStructureDescription.xsd")
    system = root.find("ssd:System", NS)
    if system is None:
        raise SystemFileError(f"{where}: no ssd:System element")
    base = ssd.parent
    if system.find("ssd:Elements/ssd:System", NS) is not None:
        raise SystemFileError(f"{where}: nested systems are not supported")
    components: dict[str, Component] = {}
    hints: dict[str, float] = {}  # OSP's per-component step size hints
    for element in system.findall("ssd:Elements/ssd:Component", NS):
        name, source = element.get("name"), element.get("source")
        if name in components:
            raise SystemFileError(f"{where}: two components are named {name!r}")
        kind = element.get("type", "application/x-fmu-sharedlibrary")
        if kind != "application/x-fmu-sharedlibrary":
            raise SystemFileError(f"{where}: component {name}: type {kind!r} is not an FMU")
        fmu = Path(source[5:] if source.startswith("file:") else source)
        components[name] = Component(name, fmu if fmu.is_absolute() else base / fmu,
                                     _bindings(element, base, f"{where}, component {name}"),
                                     _connectors(element))
        hint = _osp_step_hint(element, f"{where}: component {name}")
        if hint is not None:
            hints[name] = hint
    for name, value in _bindings(system, base, where).items():
        component, _, variable = name.partition(".")
        if component not in components or not variable:
            raise SystemFileError(f"{where}: system parameter {name!r} does not name "
                                  "component.variable of a component of the system")
        components[component].parameters[variable] = value
    connections = []
    for c in system.findall("ssd:Connections/ssd:Connection", NS):
        start = Endpoint(c.get("startElement"), c.get("startConnector"))
        end = Endpoint(c.get("endElement"), c.get("endConnector"))
        if start.component is None or end.component is None:
            raise SystemFileError(f"{where}: connection {start} -> {end} to the system's own "
                                  "connectors is not supported")
        transformation = c.find("ssc:LinearTransformation", NS)
        if transformation is None:
            transformation = c.find("ssd:LinearTransformation", NS)
        factor = float(transformation.get("factor", 1.0)) if transformation is not None else 1.0
        offset = float(transformation.get("offset", 0.0)) if transformation is not None else 0.0
        kind, entries = _mapping(c)
        connections.append(Connection(start, end, factor, offset, mapping_kind=kind,
                                      mapping=entries, suppress_units=boolean_text(
                                          c.get("suppressUnitConversion", "false"))))
    step, order, component_steps, real_time = _master_settings(system, where)
    experiment = root.find("ssd:DefaultExperiment", NS)
    osp_step = _osp_base_step(experiment, where) if experiment is not None else None
    if step is None:  # the OSP annotation, as libcosim reads it
        step = osp_step
    for name, hint in hints.items():
        if name not in component_steps and step is not None:
            factor = max(1, math.ceil(round(hint * 1e9) / round(step * 1e9)))
            if factor > 1:
                component_steps[name] = factor * step
    description = SystemDescription(system.get("name", path.stem), path, components,
                                    connections, step=step, order=order,
                                    component_steps=component_steps, units=_units(root),
                                    algorithm="jacobi" if osp_step is not None else None,
                                    real_time=real_time)
    if experiment is not None:
        description.start_time = float(experiment.get("startTime", 0.0))
        stop = experiment.get("stopTime")
        description.stop_time = float(stop) if stop is not None else None
    return description
