"""Check a system against its FMUs before anything is instantiated."""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path

from fmpy import read_model_description
from fmpy.model_description import ModelDescription, ScalarVariable

from master.errors import SystemFileError
from master.system import Endpoint, SystemDescription

SETTABLE_CAUSALITIES = ("parameter", "input")


@dataclass
class CheckedSystem:
    """A system whose FMUs, connections and parameters have been checked."""

    system: SystemDescription
    descriptions: dict[str, ModelDescription]
    variables: dict[str, dict[str, ScalarVariable]]

    def variable(self, endpoint: Endpoint) -> ScalarVariable:
        return self.variables[endpoint.component][endpoint.variable]


def load_description(component: str, fmu: Path) -> ModelDescription:
    """The model description of ``fmu``; errors name the component and the file."""
    where = f"component {component}: FMU {fmu}"
    if not fmu.is_file():
        raise SystemFileError(f"{where} does not exist")
    if not zipfile.is_zipfile(fmu):
        raise SystemFileError(f"{where} is not an FMU (not a zip archive)")
    with zipfile.ZipFile(fmu) as archive:
        if "modelDescription.xml" not in archive.namelist():
            raise SystemFileError(f"{where} has no modelDescription.xml")
    try:
        description = read_model_description(str(fmu), validate=True)
    except Exception as error:
        raise SystemFileError(f"{where}: invalid modelDescription.xml: {error}") from None
    if description.fmiVersion != "2.0":
        raise SystemFileError(f"{where} is FMI {description.fmiVersion}; the master runs "
                              "FMI 2.0 co-simulation FMUs")
    if description.coSimulation is None:
        raise SystemFileError(f"{where} is a Model Exchange FMU; the master runs "
                              "co-simulation FMUs only")
    return description


def check_value(where: str, variable: ScalarVariable, value: object) -> object:
    """``value`` converted to the variable's type, or SystemFileError."""
    kind = variable.type
    if kind == "Real" and isinstance(value, int | float) and not isinstance(value, bool):
        return float(value)
    if kind in ("Integer", "Enumeration") and isinstance(value, int) and not isinstance(
            value, bool):
        return value
    if kind in ("Integer", "Enumeration") and isinstance(value, float) and value.is_integer():
        return int(value)
    if kind == "Boolean" and isinstance(value, bool):
        return value
    if kind == "String" and isinstance(value, str):
        return value
    raise SystemFileError(f"{where}: value {value!r} does not fit the variable's type {kind}")


def check_system(system: SystemDescription) -> CheckedSystem:
    """Load every FMU's description and check connections and parameter bindings."""
    descriptions, variables = {}, {}
    for name, component in system.components.items():
        descriptions[name] = load_description(name, component.fmu)
        variables[name] = {v.name: v for v in descriptions[name].modelVariables}
    checked = CheckedSystem(system, descriptions, variables)
    where = str(system.source)
    driven: dict[Endpoint, Endpoint] = {}
    for connection in system.connections:
        ends = []
        for endpoint, causality in ((connection.start, "output"), (connection.end, "input")):
            if endpoint.component not in variables:
                raise SystemFileError(f"{where}: connection {connection}: no component named "
                                      f"{endpoint.component!r}")
            variable = variables[endpoint.component].get(endpoint.variable)
            if variable is None:
                raise SystemFileError(f"{where}: connection {connection}: component "
                                      f"{endpoint.component} has no variable "
                                      f"{endpoint.variable!r}")
            if variable.causality != causality:
                raise SystemFileError(f"{where}: connection {connection}: {endpoint} is "
                                      f"{variable.causality}, not {causality}")
            ends.append(variable)
        if ends[0].type != ends[1].type:
            raise SystemFileError(f"{where}: connection {connection}: types differ "
                                  f"({ends[0].type} -> {ends[1].type})")
        if (connection.factor, connection.offset) != (1.0, 0.0) and ends[0].type != "Real":
            raise SystemFileError(f"{where}: connection {connection}: a linear transformation "
                                  "needs Real variables")
        if connection.end in driven:
            raise SystemFileError(f"{where}: input {connection.end} is connected twice "
                                  f"(from {driven[connection.end]} and {connection.start})")
        driven[connection.end] = connection.start
    for name, component in system.components.items():
        for variable_name, value in component.parameters.items():
            component.parameters[variable_name] = check_parameter(
                checked, Endpoint(name, variable_name), value, where)
    return checked


def check_parameter(checked: CheckedSystem, endpoint: Endpoint, value: object,
                    where: str) -> object:
    """``value`` for ``endpoint`` if it can be set before initialisation."""
    variable = checked.variables[endpoint.component].get(endpoint.variable)
    if variable is None:
        raise SystemFileError(f"{where}: parameter {endpoint}: component {endpoint.component} "
                              f"has no variable {endpoint.variable!r}")
    if variable.causality not in SETTABLE_CAUSALITIES or variable.variability == "constant":
        raise SystemFileError(f"{where}: parameter {endpoint}: the variable is "
                              f"{variable.causality} and {variable.variability}; only "
                              "parameters and inputs can be set")
    return check_value(f"{where}: parameter {endpoint}", variable, value)
