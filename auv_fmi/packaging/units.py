"""Units in modelDescription.xml: a post-processing step after pythonfmu's build.

pythonfmu writes no units. Every variable description of our FMUs ends its quantity with
a unit in brackets ("surge thrust [N]", "yaw damping [N m s/rad]"); this step turns each
into an FMI unit name ("N", "N.m.s/rad"), adds the ``unit`` attribute to the
variable's ``<Real>`` element (FMI 2.0; FMI 3.0: to its ``<Float64>`` element, pythonfmu3's
FMUs) and one ``<Unit>`` with its SI ``<BaseUnit>`` exponents to ``<UnitDefinitions>``.
"""

from __future__ import annotations

import re

from lxml import etree

# SI base exponents (kg, m, s, rad) of the symbols used in the descriptions
SYMBOLS = {
    "kg": {"kg": 1}, "m": {"m": 1}, "s": {"s": 1}, "rad": {"rad": 1},
    "N": {"kg": 1, "m": 1, "s": -2}, "W": {"kg": 1, "m": 2, "s": -3}, "Hz": {"s": -1},
    "1": {},
}
BRACKET = re.compile(r"\[([^\]]+)\]")
TOKEN = re.compile(r"^([A-Za-z]+|1)(-?\d+)?$")


def unit_name(text: str) -> str:
    """"N m s2/rad2" -> "N.m.s2/rad2" (FMI writes products with '.')."""
    return "/".join(".".join(part.split()) for part in text.split("/"))


def base_units(text: str) -> dict[str, int]:
    """SI base exponents of a unit written as in the descriptions."""
    exponents: dict[str, int] = {}
    for sign, part in zip((1, -1), text.split("/")):
        for token in part.split():
            match = TOKEN.match(token)
            if match is None or match.group(1) not in SYMBOLS:
                raise ValueError(f"unknown unit {token!r} in {text!r}")
            power = int(match.group(2) or 1) * sign
            for base, e in SYMBOLS[match.group(1)].items():
                exponents[base] = exponents.get(base, 0) + e * power
    return {k: v for k, v in exponents.items() if v}


def unit_of(description: str | None) -> str | None:
    """The unit in brackets in a variable description, if any."""
    match = BRACKET.search(description or "")
    return match.group(1).strip() if match else None


def _reals(root) -> list[tuple[etree._Element, etree._Element]]:
    """(the element with the description, the element that takes the unit) of every
    real variable: FMI 2.0's ScalarVariable and its Real, FMI 3.0's Float64 twice."""
    if root.get("fmiVersion", "").startswith("3"):
        return [(v, v) for v in root.iterfind("ModelVariables/Float64")]
    return [(v, v.find("Real")) for v in root.iter("ScalarVariable")]


def add_units(xml: bytes) -> bytes:
    """modelDescription.xml (FMI 2.0 or 3.0) with units on every real variable whose
    description names one."""
    root = etree.fromstring(xml, etree.XMLParser(remove_blank_text=True,
                                                 resolve_entities=False))
    units: dict[str, dict[str, int]] = {}
    for variable, real in _reals(root):
        text = unit_of(variable.get("description"))
        if real is None or text is None:
            continue
        name = unit_name(text)
        units[name] = base_units(text)
        real.set("unit", name)
    for old in root.findall("UnitDefinitions"):
        root.remove(old)
    if units:
        definitions = etree.Element("UnitDefinitions")
        for name in sorted(units):
            unit = etree.SubElement(definitions, "Unit", name=name)
            etree.SubElement(unit, "BaseUnit", {k: str(v) for k, v in sorted(units[name].items())})
        anchor = root.find("CoSimulation")
        anchor.addnext(definitions)
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")

