"""The FMI 3.0 edition of an FMI 2.0 C FMU of this project (AUVPlantC -> AUVPlantC3, ...):
the same model code compiled with fmu_common/fmi3_cosim.h in place of fmi2_cosim.h, and a
modelDescription.xml in FMI 3.0 written from the FMI 2.0 one, so that the two editions
cannot drift apart: same variables, names, causality, variability, initial, start values,
units and descriptions, each value reference the FMI 2.0 one plus one (0 is time, FMI
3.0's independent variable), Real as Float64, Integer as Int32, Boolean as Boolean.

``auv-fmi build`` writes each edition into a temporary folder and builds it like any C
FMU (auv_fmi.packaging.build.FMI3_EDITIONS); nothing of it is committed.
"""

from __future__ import annotations

import shutil
import uuid
from pathlib import Path

from lxml import etree

#: FMI 2.0 type -> FMI 3.0 element
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
#: attributes of an FMI 2.0 type element that FMI 3.0 keeps on the variable
TYPE_ATTRIBUTES = ("declaredType", "quantity", "unit", "displayUnit", "relativeQuantity",
                   "min", "max", "nominal", "unbounded", "start")
COSIMULATION_FLAGS = {"canHandleVariableCommunicationStepSize":
                      "canHandleVariableCommunicationStepSize",
                      "canGetAndSetFMUstate": "canGetAndSetFMUState",
                      "canSerializeFMUstate": "canSerializeFMUState"}


class EditionError(ValueError):
    """An FMI 2.0 description with something the edition does not translate."""


def token(identifier: str, guid: str) -> str:
    """The edition's instantiation token: a hash of its identifier and the FMI 2.0 GUID
    (which is itself a hash of the variables), so it changes when they do."""
    return "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"{identifier}|{guid}")) + "}"


def model_description(fmi2: bytes, identifier: str) -> bytes:
    """The FMI 3.0 modelDescription.xml of ``identifier`` from the FMI 2.0 one."""
    root2 = etree.fromstring(fmi2)
    if root2.get("fmiVersion") != "2.0" or root2.find("CoSimulation") is None:
        raise EditionError("not an FMI 2.0 co-simulation description")
    if root2.find("TypeDefinitions") is not None:
        raise EditionError("TypeDefinitions are not translated")
    name2 = root2.find("CoSimulation").get("modelIdentifier")
    root = etree.Element("fmiModelDescription", fmiVersion="3.0", modelName=identifier,
                         instantiationToken=token(identifier, root2.get("guid")))
    root.set("description", f"{root2.get('description', name2)}; the FMI 3.0 edition of "
                            f"{name2}, value references {name2}'s plus one")
    for name in ("author", "version", "copyright", "license", "variableNamingConvention"):
        if root2.get(name) is not None:
            root.set(name, root2.get(name))
    root.set("generationTool", f"auv_fmi.packaging.fmi3_edition from {name2}'s FMI 2.0 description")
    cosim = etree.SubElement(root, "CoSimulation", modelIdentifier=identifier)
    for old, new in COSIMULATION_FLAGS.items():
        if root2.find("CoSimulation").get(old) is not None:
            cosim.set(new, root2.find("CoSimulation").get(old))
    for section in ("UnitDefinitions", "LogCategories", "DefaultExperiment"):
        if root2.find(section) is not None:
            root.append(_copy(root2.find(section)))
    variables = etree.SubElement(root, "ModelVariables")
    etree.SubElement(variables, "Float64", name="time", valueReference="0",
                     causality="independent", variability="continuous",
                     description="simulation time")
    references = []  # FMI 2.0 index (from 1) -> FMI 3.0 value reference
    for scalar in root2.find("ModelVariables"):
        if scalar.tag is etree.Comment:
            continue
        typed = next(iter(scalar))
        if typed.tag not in TYPES:
            raise EditionError(f"variable {scalar.get('name')}: type {typed.tag} is not "
                               "translated")
        reference = int(scalar.get("valueReference")) + 1
        references.append(reference)
        variable = etree.SubElement(variables, TYPES[typed.tag], name=scalar.get("name"),
                                    valueReference=str(reference))
        for name in ("causality", "variability", "initial", "description"):
            if scalar.get(name) is not None:
                variable.set(name, scalar.get(name))
        if typed.tag != "Real" and variable.get("variability") in (None, "continuous"):
            variable.set("variability", "discrete")  # FMI 3.0: only floats are continuous
        for name in TYPE_ATTRIBUTES:
            if typed.get(name) is not None:
                variable.set(name, typed.get(name))
    structure = etree.SubElement(root, "ModelStructure")
    for section, element in (("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")):
        for unknown in root2.findall(f"ModelStructure/{section}/Unknown"):
            entry = etree.SubElement(structure, element,
                                     valueReference=str(references[int(unknown.get("index")) - 1]))
            if unknown.get("dependencies") is not None:
                entry.set("dependencies", " ".join(
                    str(references[int(i) - 1]) for i in unknown.get("dependencies").split()))
            if unknown.get("dependenciesKind") is not None:
                entry.set("dependenciesKind", unknown.get("dependenciesKind"))
    etree.indent(root, space="  ")
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def _copy(element):
    copy = etree.fromstring(etree.tostring(element))
    copy.tail = None
    return copy


def build_description(identifier: str, source: str) -> bytes:
    """FMI 3.0's sources/buildDescription.xml: the one C file ``source`` to compile."""
    root = etree.Element("fmiBuildDescription", fmiVersion="3.0")
    configuration = etree.SubElement(root, "BuildConfiguration", modelIdentifier=identifier)
    files = etree.SubElement(configuration, "SourceFileSet", language="C99")
    etree.SubElement(files, "SourceFile", name=source)
    etree.indent(root, space="  ")
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def edition_source(identifier: str, name2: str, main: str, instantiation_token: str) -> str:
    """The edition's C file: the FMI 2.0 FMU's ``main`` C file with FMI3_EDITION defined."""
    return (f"/* {identifier}: {name2} ({main}) as an FMI 3.0 co-simulation FMU, written by\n"
            " * auv_fmi.packaging.fmi3_edition; do not edit. The same model code, with FMI 3.0's\n"
            " * functions (fmi3_cosim.h) in place of FMI 2.0's; value references those of\n"
            f" * {name2} plus one (0 is time). */\n"
            "#define FMI3_EDITION\n"
            f'#define MODEL3_NAME "{identifier}"\n'
            f'#define MODEL3_TOKEN "{instantiation_token}"\n'
            f'#include "{main}"\n')


def write_edition(source: Path, identifier: str, target: Path) -> Path:
    """Write the FMI 3.0 edition ``identifier`` of the FMI 2.0 C FMU in ``source``
    (modelDescription.xml, sources/ with one C file listed) into ``target`` (created):
    its description, sources/ (the FMI 2.0 sources and the edition's C file) and
    sources/buildDescription.xml. Returns ``target``."""
    fmi2 = (source / "modelDescription.xml").read_bytes()
    root2 = etree.fromstring(fmi2)
    listed = root2.findall("CoSimulation/SourceFiles/File")
    if len(listed) != 1:
        raise EditionError(f"{source}: the edition needs exactly one source file listed, "
                           f"found {len(listed)}")
    main = listed[0].get("name")
    description = model_description(fmi2, identifier)
    shutil.copytree(source / "sources", target / "sources")
    edition = f"{Path(main).stem}3.c"
    name2 = root2.find("CoSimulation").get("modelIdentifier")
    (target / "sources" / edition).write_text(
        edition_source(identifier, name2, main, token(identifier, root2.get("guid"))),
        encoding="utf-8")
    (target / "sources" / "buildDescription.xml").write_bytes(
        build_description(identifier, edition))
    (target / "modelDescription.xml").write_bytes(description)
    return target
