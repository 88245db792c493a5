"""The interface of a C FMU that mirrors a pythonfmu one: modelDescription.xml and a C
header of its variables, both written from the pythonfmu slave class itself, so that the
C FMU has the same variables (names, value references, causality, variability, initial,
start values, descriptions, units) as the Python one by construction.

The written files are committed (controller_fmu/c, reference_fmu/c), so that the C
sources read on their own; ``python -m auv_fmi.packaging.c_model`` rewrites them and
tests/test_native_controller.py keeps them equal to what this module writes.
"""

from __future__ import annotations

import importlib
import math
import uuid
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

from lxml import etree
from pythonfmu import Boolean, Integer

from auv_fmi.packaging.units import add_units

ROOT = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class CModel:
    """A C FMU mirroring the pythonfmu slave ``slave`` ("module:Class")."""

    identifier: str
    slave: str
    folder: Path  # holds modelDescription.xml and sources/
    header: str  # the variables header in sources/
    sources: tuple[str, ...]  # the C files to compile
    description: str
    parameters: str | None = None  # "module:Class" of the core's parameter dataclass,
    # whose checks the header lists (parameter_checks); the controller's are its own

    def instance(self):
        module, name = self.slave.split(":")
        return getattr(importlib.import_module(module), name)(instance_name="c_model")


MODELS = {
    "ARCControllerC": CModel(
        "ARCControllerC", "controller_fmu.slave_arccontroller:ARCController",
        ROOT / "controller_fmu" / "c", "arccontroller_variables.h", ("arccontroller.c",),
        "ARC + backstepping trajectory tracking for an underactuated 4-DOF AUV, in C "
        "(same controller, ports and parameters as ARCController)"),
    "HelixReferenceC": CModel(
        "HelixReferenceC", "reference_fmu.slave_helixreference:HelixReference",
        ROOT / "reference_fmu" / "c", "helixreference_variables.h", ("helixreference.c",),
        "Helical reference trajectory and its first three derivatives, in C (same as "
        "HelixReference)"),
    # the realistic loop (docs/realism.md)
    "NavigationSensorsC": CModel(
        "NavigationSensorsC", "sensors_fmu.slave_navigationsensors:NavigationSensors",
        ROOT / "sensors_fmu" / "c", "navigationsensors_variables.h",
        ("navigationsensors.c",),
        "Navigation sensors of an AUV: noise, bias, sample and hold, latency, position-fix "
        "dropouts, in C (same as NavigationSensors, the same random numbers)",
        "sensors_fmu.core:SensorParameters"),
    "ThrustersC": CModel(
        "ThrustersC", "thruster_fmu.slave_thrusters:Thrusters", ROOT / "thruster_fmu" / "c",
        "thrusters_variables.h", ("thrusters.c",),
        "Thruster dynamics: first-order lag, amplitude and rate limits, dead zone, in C "
        "(same as Thrusters)", "thruster_fmu.core:ThrusterParameters"),
    "OceanCurrentC": CModel(
        "OceanCurrentC", "current_fmu.slave_oceancurrent:OceanCurrent",
        ROOT / "current_fmu" / "c", "oceancurrent_variables.h", ("oceancurrent.c",),
        "Ocean current as bounded first-order Gauss-Markov processes (Fossen), in C (same "
        "as OceanCurrent, the same random numbers)", "current_fmu.core:CurrentParameters"),
    "LOSPIDControllerC": CModel(
        "LOSPIDControllerC", "lospid_fmu.slave_lospidcontroller:LOSPIDController",
        ROOT / "lospid_fmu" / "c", "lospidcontroller_variables.h", ("lospidcontroller.c",),
        "Line-of-sight guidance with PID autopilots, in C (same as LOSPIDController): the "
        "baseline for ARCController", "lospid_fmu.core:LOSPIDParameters"),
    "NavigationFilterC": CModel(
        "NavigationFilterC", "navigation_fmu.slave_navigationfilter:NavigationFilter",
        ROOT / "navigation_fmu" / "c", "navigationfilter_variables.h",
        ("navigationfilter.c",),
        "Navigation filter: EKF fusing position fix, depth, heading, gyro, DVL and "
        "accelerometers with the vehicle model, in C (same as NavigationFilter)",
        "navigation_fmu.core:NavigationParameters"),
    # real vehicles (docs/vehicles.md)
    "AUVPlant6C": CModel(
        "AUVPlant6C", "plant6_fmu.slave_auvplant6:AUVPlant6", ROOT / "plant6_fmu" / "c",
        "auvplant6_variables.h", ("auvplant6.c",),
        "6-DOF underwater vehicle (Fossen's vectorial model), a body wrench in, in C (same "
        "as AUVPlant6)", "plant6_fmu.core:Vehicle6Parameters"),
    "T200ThrustersC": CModel(
        "T200ThrustersC", "t200_fmu.slave_t200thrusters:T200Thrusters",
        ROOT / "t200_fmu" / "c", "t200thrusters_variables.h", ("t200thrusters.c",),
        "Eight Blue Robotics T200 thrusters of the BlueROV2 Heavy: thrust curve, motor "
        "dynamics, body wrench, in C (same as T200Thrusters)", "t200_fmu.core:T200Parameters"),
    "ThrustAllocationC": CModel(
        "ThrustAllocationC", "allocation_fmu.slave_thrustallocation:ThrustAllocation",
        ROOT / "allocation_fmu" / "c", "thrustallocation_variables.h",
        ("thrustallocation.c",),
        "Thrust allocation with roll and pitch hold for the BlueROV2 Heavy's eight T200 "
        "thrusters, in C (same as ThrustAllocation)",
        "allocation_fmu.core:AllocationParameters"),
}


def model_description(model: CModel) -> bytes:
    """modelDescription.xml of the C FMU: pythonfmu's description of the slave with the
    C FMU's identifier, a GUID that is a hash of its variables, its source files, no
    Python needed, and the units (auv_fmi.packaging.units)."""
    slave = model.instance()
    root = slave.to_xml()
    variables = ElementTree.tostring(root.find("ModelVariables"))
    guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, model.identifier + variables.decode())) + "}"
    root.set("modelName", model.identifier)
    root.set("guid", guid)
    root.set("generationTool",
             "C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)")
    root.set("description", model.description)
    del root.attrib["generationDateAndTime"]
    cosim = root.find("CoSimulation")
    for name in ("needsExecutionTool", "canInterpolateInputs",
                 "canBeInstantiatedOnlyOncePerProcess"):
        cosim.attrib.pop(name, None)
    cosim.set("modelIdentifier", model.identifier)
    cosim.set("canGetAndSetFMUstate", "true")
    cosim.set("canSerializeFMUstate", "true")
    files = ElementTree.SubElement(cosim, "SourceFiles")
    for source in model.sources:
        ElementTree.SubElement(files, "File", name=source)
    xml = ElementTree.tostring(root, encoding="UTF-8", xml_declaration=True)
    pretty = etree.tostring(etree.fromstring(add_units(xml)), pretty_print=True,
                            xml_declaration=True, encoding="UTF-8")
    return pretty


def _c_number(name: str, value: float) -> str:
    """A C double literal that reads back as ``value`` exactly."""
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"start value of {name} = {number}: a C FMU needs a finite one")
    text = repr(number)
    return text if any(ch in text for ch in ".e") else text + ".0"


def variables_header(model: CModel, guid: str) -> str:
    """The C header: value references as an enum (V_<name>), names, start values,
    which are Boolean, the first input and output, the ``guid`` (that of
    :func:`model_description`), and for each parameter the kind of check the Python core
    makes (controller only)."""
    slave = model.instance()
    variables = list(slave.vars.values())
    for index, variable in enumerate(variables):  # the C code indexes by value reference
        if variable.value_reference != index:
            raise ValueError(f"{model.slave}: variable {variable.name} has value reference "
                             f"{variable.value_reference}, not its index {index}")
    causalities = [v.causality.name for v in variables]
    first_input = causalities.index("input") if "input" in causalities else None
    first_output = causalities.index("output")
    starts = [getattr(slave, v.name) for v in variables]
    lines = [
        f"/* Variables of {model.identifier}, value reference = index: written by",
        f" * auv_fmi.packaging.c_model from {model.slave}",
        " * (python -m auv_fmi.packaging.c_model); do not edit. */",
        f"#ifndef {model.identifier.upper()}_VARIABLES_H",
        f"#define {model.identifier.upper()}_VARIABLES_H",
        "",
        f'#define MODEL_NAME "{model.identifier}"',
        f'#define MODEL_GUID "{guid}"',
        "",
        "enum {",
        *(f"    V_{v.name}," for v in variables),
        "    N_VARIABLES",
        "};",
    ]
    if first_input is not None:
        lines.append(f"#define FIRST_INPUT V_{variables[first_input].name}")
    lines += [f"#define FIRST_OUTPUT V_{variables[first_output].name}", ""]
    lines.append("static const char *const NAMES[N_VARIABLES] = {")
    lines += [f'    "{v.name}",' for v in variables]
    lines += ["};", "", "/* start values (Booleans: 1 true, 0 false) */",
              "static const double STARTS[N_VARIABLES] = {"]
    lines += [f"    {_c_number(v.name, s)}, /* {v.name} */" for v, s in zip(variables, starts)]
    lines += ["};", ""]
    lines += _table("IS_BOOLEAN", variables, [int(isinstance(v, Boolean)) for v in variables])
    if any(isinstance(v, Integer) for v in variables):
        lines += ["", "#define MODEL_HAS_INTEGERS"]
        lines += _table("IS_INTEGER", variables,
                        [int(isinstance(v, Integer)) for v in variables])
    checks = parameter_checks(model)
    if checks:
        if model.parameters is not None:
            in_order = [v.name for v in variables if v.name in checks]
            if in_order != list(checks):  # checks.h runs them in value-reference order
                raise ValueError(f"{model.slave}: the parameters' value references are not "
                                 f"in the order {model.parameters} checks them")
            lines += ["", "/* parameter checks of the Python core (fmu_common/validate.py), "
                      "in its order,", " * which is that of the value references: "
                      "CHECK_FINITE, CHECK_NONNEGATIVE (>= 0),", " * CHECK_POSITIVE (> 0), "
                      "CHECK_NONE (Boolean, Integer) */"]
        else:
            lines += ["", "/* parameter checks of the Python core, in its order:",
                      " * CHECK_FINITE any sign, CHECK_NONNEGATIVE >= 0 (0: derived or "
                      "allowed),", " * CHECK_POSITIVE > 0, CHECK_NONE (Booleans) */"]
        lines.append("enum { CHECK_NONE, CHECK_FINITE, CHECK_NONNEGATIVE, CHECK_POSITIVE };")
        lines += _table("CHECK", variables, [checks.get(v.name, "CHECK_NONE")
                                              for v in variables])
        if model.parameters is None:  # the controller's
            derivable = set(derived_names())
            lines += ["", "/* 1: derived from the vehicle when 0 "
                      "(controller_fmu.design.DERIVED) */"]
            lines += _table("DERIVABLE", variables,
                            [int(v.name in derivable) for v in variables])
    lines += ["", "#endif", ""]
    return "\n".join(lines)


def _table(name: str, variables: list, entries: list) -> list[str]:
    """The lines of ``static const unsigned char name[N_VARIABLES]``, one entry per
    variable, each commented with the variable's name."""
    return [f"static const unsigned char {name}[N_VARIABLES] = {{",
            *(f"    {entry}, /* {v.name} */" for v, entry in zip(variables, entries)), "};"]


def parameter_checks(model: CModel) -> dict[str, str]:
    """name -> C check kind of every Real parameter of the controller (its own table) or
    of a model with a ``parameters`` class (:func:`probed_checks`); empty otherwise."""
    if model.parameters is not None:
        return probed_checks(model.parameters)
    if model.identifier != "ARCControllerC":
        return {}
    from dataclasses import fields

    from controller_fmu.parameters import BOOLEAN_NAMES, ARCParameters, value_check
    from fmu_common import validate

    kinds = {validate.finite: "CHECK_FINITE", validate.nonnegative: "CHECK_NONNEGATIVE",
             validate.positive: "CHECK_POSITIVE"}
    return {f.name: kinds[value_check(f.name)] for f in fields(ARCParameters)
            if f.name not in BOOLEAN_NAMES}


def probed_checks(parameters: str) -> dict[str, str]:
    """name -> C check kind of every float field of the dataclass ``parameters``
    ("module:Class"), found by asking the class itself: the strictest of positive (0.0
    refused), nonnegative (-1.0 refused) and finite (nan refused) whose refusal is
    fmu_common.validate's message for that field (the cross checks of several fields,
    "speed_min is above speed_max", are the C FMU's own code). The C FMU runs the checks
    in value-reference order, which the slaves keep equal to the field order; that the
    class checks in field order too is asserted here (with every checked field invalid at
    once, the first is named, then the next ...)."""
    from dataclasses import fields

    from fmu_common.validate import ParameterError

    module, name = parameters.split(":")
    cls = getattr(importlib.import_module(module), name)
    names = [f.name for f in fields(cls) if f.type in (float, "float")]
    invalid = {"CHECK_POSITIVE": 0.0, "CHECK_NONNEGATIVE": -1.0, "CHECK_FINITE": math.nan}
    message = {"CHECK_POSITIVE": "= 0.0 must be > 0", "CHECK_NONNEGATIVE":
               "= -1.0 must be >= 0", "CHECK_FINITE": "= nan is not finite"}

    def refusal(values: dict[str, float]) -> str | None:
        """The message refusing ``values`` (None: accepted)."""
        try:
            cls(**values)
        except ParameterError as error:
            return str(error)
        return None

    def named(values: dict[str, float]) -> str | None:
        text = refusal(values)
        return None if text is None else text.split(" = ")[0].removeprefix("parameter ")

    kinds = {}
    for field in names:
        for kind, value in invalid.items():
            if refusal({field: value}) == f"parameter {field} {message[kind]}":
                kinds[field] = kind
                break
    order = list(kinds)
    while order:
        first = named({n: invalid[kinds[n]] for n in order})
        if first != order[0]:
            raise ValueError(f"{parameters} checks {first} before {order[0]}: not in field "
                             "order, which the C FMU follows")
        order.pop(0)
    return kinds


def derived_names() -> tuple[str, ...]:
    """The controller's parameters that are derived from the vehicle when 0."""
    from controller_fmu.design import DERIVED

    return DERIVED


def files(model: CModel) -> dict[Path, str]:
    """The files written for ``model``: path -> text."""
    description = model_description(model)
    guid = etree.fromstring(description).get("guid")
    return {model.folder / "modelDescription.xml": description.decode(),
            model.folder / "sources" / model.header: variables_header(model, guid)}


def write_all() -> list[Path]:
    """Rewrite the interface files of every C model; return their paths."""
    written = []
    for model in MODELS.values():
        for path, text in files(model).items():
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
            written.append(path)
    return written


if __name__ == "__main__":
    for path in write_all():
        print(path.relative_to(ROOT))
