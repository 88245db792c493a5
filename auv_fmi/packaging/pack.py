"""Pack a ``.ssd`` system and the files it references into one ``.ssp`` archive.

Component FMUs (and ``.ssv`` parameter files) are stored under ``resources/`` and the
sources in ``SystemStructure.ssd`` are rewritten to point there, which is where SSP tools
(libcosim, ecos, OMSimulator) look for them; an FMU's OSP variable groups
(``<modelName>_OspModelDescription.xml`` beside it) go with it.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from lxml import etree

from auv_fmi.packaging import osp_groups
from master.osp import model_name
from master.ssp_xml import NS, parse_xml


def pack(ssd: Path, archive: Path | str) -> Path:
    """Write ``archive`` (.ssp) with ``ssd`` and everything it references; an existing
    folder, or a path ending in a separator, gets ``<system name>.ssp`` inside it."""
    ssd = Path(ssd)
    if str(archive).endswith(("/", "\\")) or Path(archive).is_dir():
        archive = Path(archive) / f"{ssd.stem}.ssp"
    archive = Path(archive)
    root = parse_xml(ssd, "SystemStructureDescription.xsd")
    files: dict[str, Path] = {}
    for element in root.iter(f"{{{NS['ssd']}}}Component", f"{{{NS['ssd']}}}ParameterBinding"):
        source = element.get("source")
        if not source:
            continue
        path = (ssd.parent / source).resolve()
        if not path.is_file():
            raise FileNotFoundError(f"{ssd}: {source} does not exist ({path})")
        name = f"resources/{path.name}"
        if name in files and files[name] != path:
            raise ValueError(f"{ssd}: two different files are named {path.name}")
        files[name] = path
        element.set("source", name)
        if path.suffix.lower() == ".fmu":
            for groups in path.parent.glob(osp_groups.file_name(model_name(path) or path.stem)):
                files[f"resources/{groups.name}"] = groups
    archive.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("SystemStructure.ssd", etree.tostring(root, xml_declaration=True,
                                                          encoding="UTF-8"))
        for name, path in files.items():
            zf.write(path, name)
    return archive
