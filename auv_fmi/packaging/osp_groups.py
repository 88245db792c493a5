"""Variable groups of this project's FMUs for the Open Simulation Platform: each FMU gets
a ``<modelName>_OspModelDescription.xml`` beside it, so that OSP users connect plant,
controller, reference, sensors, filter, thrusters and current by group
(``VariableGroupConnection`` in an OspSystemStructure.xml) instead of variable by
variable.

The group types are those of the OSP Interface Specification (OSP-IS) vocabulary:
LinearDisplacement, AngularDisplacement, LinearVelocity, AngularVelocity, and Generic
where a group mixes quantities (a force and a torque, a reference and its derivatives).
A group is written for an FMU when the FMU has all of its variables, so one table serves
the Python and the C editions of each FMU.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from lxml import etree

NAMESPACE = "https://open-simulation-platform.com/OspModelDescription/1.0.0"

#: (OSP-IS type, group name, variables), for the plant's names; the sensors' inputs
#: (``_true``) and the filter's (``_m``) get the same groups as ``<name>_true`` and
#: ``<name>_measured``
STATE_GROUPS = (
    ("LinearDisplacement", "position", ("x", "y", "z")),
    ("AngularDisplacement", "heading", ("psi",)),
    ("LinearVelocity", "linear_velocity", ("u", "v", "w")),
    ("AngularVelocity", "yaw_rate", ("r",)),
)
GROUPS = (
    *STATE_GROUPS,
    *((kind, f"{name}_true", tuple(f"{v}_true" for v in names))
      for kind, name, names in STATE_GROUPS),
    *((kind, f"{name}_measured", tuple(f"{v}_m" for v in names))
      for kind, name, names in STATE_GROUPS),
    ("Generic", "acceleration", ("udot", "vdot", "wdot")),
    ("Generic", "acceleration_true", ("udot_true", "vdot_true", "wdot_true")),
    ("Generic", "specific_force", ("a_x", "a_y", "a_z")),
    ("Generic", "specific_force_measured", ("a_x_m", "a_y_m", "a_z_m")),
    ("Generic", "thrust", ("tau_u", "tau_r", "tau_w")),
    ("Generic", "thrust_command", ("tau_u_cmd", "tau_r_cmd", "tau_w_cmd")),
    ("LinearVelocity", "current", ("current_x", "current_y", "current_z")),
    ("Generic", "reference", ("x_d", "y_d", "z_d", "dx_d", "dy_d", "dz_d", "ddx_d",
                              "ddy_d", "ddz_d", "dddx_d", "dddy_d", "dddz_d")),
)


def file_name(model_name: str) -> str:
    """Where libcosim looks for an FMU's groups: beside it, under its model name."""
    return f"{model_name}_OspModelDescription.xml"


def describe(fmu: Path) -> Path:
    """Write ``<modelName>_OspModelDescription.xml`` beside ``fmu`` with every group of
    :data:`GROUPS` whose variables the FMU has; return its path."""
    with zipfile.ZipFile(fmu) as archive:
        root = etree.fromstring(archive.read("modelDescription.xml"),
                                etree.XMLParser(resolve_entities=False, no_network=True))
    names = {v.get("name") for v in root.iter("ScalarVariable")}
    names |= {v.get("name") for v in root.iter() if isinstance(v.tag, str)
              and v.get("valueReference") is not None}  # FMI 3.0 variables
    document = etree.Element(f"{{{NAMESPACE}}}OspModelDescription", nsmap={None: NAMESPACE},
                             version="1.0")
    groups = etree.SubElement(document, f"{{{NAMESPACE}}}VariableGroups")
    for kind, name, variables in GROUPS:
        if all(v in names for v in variables):
            group = etree.SubElement(groups, f"{{{NAMESPACE}}}{kind}", name=name)
            for variable in variables:
                etree.SubElement(group, f"{{{NAMESPACE}}}Variable", ref=variable)
    target = fmu.parent / file_name(root.get("modelName"))
    target.write_bytes(etree.tostring(document, xml_declaration=True, encoding="utf-8",
                                      pretty_print=True))
    return target
