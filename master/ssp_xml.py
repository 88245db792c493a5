"""Safe parsing of the XML of system files (SSP's .ssd and .ssv, OSP's
OspSystemStructure.xml): no DTDs, entities or network access; and the check of an SSP
file against the SSP 1.0 schemas that fmpy ships. master.ssp and master.osp both read
through it.
"""

from __future__ import annotations

import functools
from pathlib import Path

from lxml import etree

from master.errors import SystemFileError

NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}

def _parser() -> etree.XMLParser:
    return etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False,
                           dtd_validation=False, huge_tree=False, remove_comments=True)


def parse_xml(path: Path, schema: str | None = None) -> etree._Element:
    """Parse ``path`` safely; reject DTDs; validate against an SSP schema of fmpy."""
    try:
        with open(path, "rb") as f:
            head = f.read(1 << 20)
    except OSError as error:
        raise SystemFileError(f"{path}: cannot read: {error}") from None
    if b"<!DOCTYPE" in head.upper():  # before parsing: no DTD, no entity of any kind
        raise SystemFileError(f"{path}: a DOCTYPE (DTD, entity declarations) is not allowed "
                              "in SSP files")
    try:
        tree = etree.parse(str(path), _parser())
    except OSError as error:
        raise SystemFileError(f"{path}: cannot read: {error}") from None
    except etree.XMLSyntaxError as error:
        raise SystemFileError(f"{path}: not well-formed XML: {error}") from None
    if tree.docinfo.doctype:
        raise SystemFileError(f"{path}: a DOCTYPE (DTD, entity declarations) is not allowed "
                              "in SSP files")
    root = tree.getroot()
    if schema is not None:
        validator = _schema(schema)
        if not validator.validate(root):
            problems = [f"line {e.line}: {_short(e.message)}" for e in validator.error_log]
            raise SystemFileError(f"{path}: does not follow the SSP 1.0 schema ({schema}): "
                                  + "; ".join(problems[:5]))
    return root


@functools.cache
def _schema(name: str) -> etree.XMLSchema:
    """The SSP 1.0 schema ``name`` that fmpy ships, parsed once."""
    import fmpy.ssp

    return etree.XMLSchema(file=str(Path(fmpy.ssp.__file__).parent / "schema" / name))


def _short(message: str) -> str:
    """A schema message with the SSP namespaces written as their usual prefixes."""
    for prefix, uri in NS.items():
        message = message.replace(f"{{{uri}}}", f"{prefix}:")
    return message
