"""Build the project's FMUs: the pythonfmu ones through auv_fmi.packaging.export's
:func:`~auv_fmi.packaging.export.export_slave` (pythonfmu, then units in
modelDescription.xml, the status bridge in front of pythonfmu's binary, and
resources/python_host.cfg, the Python this build ran in, which the bridge starts in a
native host: the same function ``auv-fmi export`` builds a user's slave with), and the C
FMUs and their FMI 3.0 editions.

Every FMU runs the code it carries: the packages and the slave script are bundled under
names tagged with a hash of their content (``controller_fmu`` becomes e.g.
``controller_fmu_3f2a9c1e``, auv_fmi.packaging.export.bundle), because all pythonfmu
FMUs in a process share one interpreter.
"""

from __future__ import annotations

import hashlib
import logging
import shutil
import subprocess
import sys
import tempfile
import zipfile
from dataclasses import dataclass, replace
from pathlib import Path

import fmpy
from fmpy import read_model_description

from auv_fmi.packaging import osp_groups
from auv_fmi.packaging.export import (  # the pythonfmu side, also auv-fmi export's
    BRIDGE_INNER,
    COMMON,
    PYTHON_HOST_CONFIG,
    ROOT,
    STATE_OPTIONS,
    BuildError,
    FmuSpec,
    bundle,
    compile_bridge,
    export_slave,
)
from auv_fmi.packaging.fmi3_edition import write_edition

log = logging.getLogger(__name__)

__all__ = [
    "BRIDGE_INNER",
    "COMMON",
    "C_FMUS",
    "FMUS",
    "FMUS3",
    "PYTHON_FMUS",
    "PYTHON_HOST_CONFIG",
    "ROOT",
    "STATE_OPTIONS",
    "BuildError",
    "FmuSpec",
    "build_all",
    "build_c_fmu",
    "build_edition",
    "bundle",
    "with_python_fmi3_editions",
]
FMUS = (
    FmuSpec("AUVPlant", ROOT / "plant_fmu" / "slave_auvplant.py", (ROOT / "plant_fmu", COMMON)),
    FmuSpec("HelixReference", ROOT / "reference_fmu" / "slave_helixreference.py",
            (ROOT / "reference_fmu", COMMON)),
    FmuSpec("ARCController", ROOT / "controller_fmu" / "slave_arccontroller.py",
            (ROOT / "controller_fmu", COMMON)),
    FmuSpec("LOSPIDController", ROOT / "lospid_fmu" / "slave_lospidcontroller.py",
            (ROOT / "lospid_fmu", ROOT / "controller_fmu", COMMON)),
    # the realistic loop (docs/realism.md)
    FmuSpec("NavigationSensors", ROOT / "sensors_fmu" / "slave_navigationsensors.py",
            (ROOT / "sensors_fmu", COMMON)),
    FmuSpec("Thrusters", ROOT / "thruster_fmu" / "slave_thrusters.py",
            (ROOT / "thruster_fmu", COMMON)),
    FmuSpec("OceanCurrent", ROOT / "current_fmu" / "slave_oceancurrent.py",
            (ROOT / "current_fmu", COMMON)),
    FmuSpec("NavigationFilter", ROOT / "navigation_fmu" / "slave_navigationfilter.py",
            (ROOT / "navigation_fmu", ROOT / "plant_fmu", ROOT / "thruster_fmu", COMMON)),
    # real vehicles (docs/vehicles.md)
    FmuSpec("AUVPlant6", ROOT / "plant6_fmu" / "slave_auvplant6.py",
            (ROOT / "plant6_fmu", COMMON)),
    FmuSpec("T200Thrusters", ROOT / "t200_fmu" / "slave_t200thrusters.py",
            (ROOT / "t200_fmu", COMMON)),
    FmuSpec("ThrustAllocation", ROOT / "allocation_fmu" / "slave_thrustallocation.py",
            (ROOT / "allocation_fmu", ROOT / "t200_fmu", ROOT / "plant6_fmu", COMMON)),
)

#: the FMI 3.0 edition of each (pythonfmu3): the same script and packages
#: (auv_fmi.packaging.export.fmi3_script), identifier the FMI 2.0 one with "3" appended
FMUS3 = tuple(replace(spec, identifier=f"{spec.identifier}3", fmi_version="3")
              for spec in FMUS)
#: the pythonfmu FMUs of a full build, FMI 2.0 and 3.0
PYTHON_FMUS = FMUS + FMUS3


#: FMUs written in C against the FMI headers that fmpy ships: folder with
#: modelDescription.xml and sources/ (FMI 3.0: with sources/buildDescription.xml),
#: compiled with fmpy.build.build_platform_binary when a compiler is present.
C_FMUS = {"AUVPlantC": ROOT / "plant_fmu" / "c",
          "ARCControllerC": ROOT / "controller_fmu" / "c",
          "HelixReferenceC": ROOT / "reference_fmu" / "c",
          "LOSPIDControllerC": ROOT / "lospid_fmu" / "c",
          # the realistic loop's C twins (docs/realism.md, docs/native.md)
          "NavigationSensorsC": ROOT / "sensors_fmu" / "c",
          "ThrustersC": ROOT / "thruster_fmu" / "c",
          "OceanCurrentC": ROOT / "current_fmu" / "c",
          "NavigationFilterC": ROOT / "navigation_fmu" / "c",
          # real vehicles (docs/vehicles.md)
          "AUVPlant6C": ROOT / "plant6_fmu" / "c",
          "T200ThrustersC": ROOT / "t200_fmu" / "c",
          "ThrustAllocationC": ROOT / "allocation_fmu" / "c"}
#: the FMI 3.0 edition of each (auv_fmi.packaging.fmi3_edition): identifier -> the FMI 2.0 one,
#: whose folder C_FMUS gives for both
FMI3_EDITIONS = {f"{name}3": name for name in C_FMUS}
C_FMUS |= {edition: C_FMUS[name] for edition, name in FMI3_EDITIONS.items()}

#: Headers shared by several C FMUs, copied into sources/ before building (and shipped
#: there, as the sources of the FMU).
C_SHARED = (ROOT / "plant_fmu" / "c" / "sources" / "auvplant_model.h",
            ROOT / "thruster_fmu" / "c" / "sources" / "thrusters_model.h",
            ROOT / "t200_fmu" / "c" / "sources" / "t200_model.h", COMMON / "linalg.h",
            COMMON / "fmi2_unsupported.h", COMMON / "fmi3_unsupported.h",
            COMMON / "fmi2_cosim.h", COMMON / "fmi3_cosim.h", COMMON / "pyrepr.h",
            COMMON / "noise.h",
            COMMON / "checks.h")


def fmi_version(source: Path) -> str:
    """The fmiVersion of the C FMU in ``source`` (its modelDescription.xml)."""
    from lxml import etree

    return etree.parse(str(source / "modelDescription.xml")).getroot().get("fmiVersion")


def with_fmi3_editions(ssd: str) -> str:
    """The text ``ssd`` of a system file with each FMI 2.0 C FMU it takes from ../fmus/
    replaced by its FMI 3.0 edition (:data:`FMI3_EDITIONS`)."""
    for edition, name in FMI3_EDITIONS.items():
        ssd = ssd.replace(f'"../fmus/{name}.fmu"', f'"../fmus/{edition}.fmu"')
    return ssd


def with_python_fmi3_editions(ssd: str) -> str:
    """The text ``ssd`` of a system file with each pythonfmu FMU it takes from ../fmus/
    replaced by its FMI 3.0 edition (:data:`FMUS3`)."""
    for two, three in zip(FMUS, FMUS3):
        ssd = ssd.replace(f'"../fmus/{two.identifier}.fmu"', f'"../fmus/{three.identifier}.fmu"')
    return ssd


def c_fmu_version(identifier: str) -> str:
    """The fmiVersion of the C FMU ``identifier`` of :data:`C_FMUS`."""
    return "3.0" if identifier in FMI3_EDITIONS else fmi_version(C_FMUS[identifier])


def have_c_toolchain() -> bool:
    """True if a C compiler and cmake are on the PATH."""
    return shutil.which("cmake") is not None and (shutil.which("cc") or shutil.which("gcc"))


def _shared_headers(sources: Path) -> list[Path]:
    """The headers of C_SHARED that the files in ``sources`` include, directly or through
    one another, and that are not there already."""
    wanted: list[Path] = []
    texts = [p.read_text(encoding="utf-8") for p in sources.iterdir() if p.is_file()]
    while True:
        found = [h for h in C_SHARED if h not in wanted and not (sources / h.name).exists()
                 and any(f'"{h.name}"' in text for text in texts)]
        if not found:
            return wanted
        wanted += found
        texts += [h.read_text(encoding="utf-8") for h in found]


def zip_fmu(unzipped: Path, fmu: Path) -> Path:
    """Pack the FMU folder ``unzipped`` into ``fmu`` (its files in sorted order)."""
    fmu.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
        for path in sorted(unzipped.rglob("*")):
            if path.is_file():
                archive.write(path, path.relative_to(unzipped).as_posix())
    return fmu


@dataclass(frozen=True)
class CrossTarget:
    """A platform the C FMUs are also built for, with a cross-compiler."""

    fmi2: str  # the FMI 2.0 platform folder
    fmi3: str  # the FMI 3.0 platform tuple
    compiler: str
    package: str  # the Debian package that has the compiler
    suffix: str
    flags: tuple[str, ...] = ()
    fmi3_defines: tuple[str, ...] = ()  # for FMI 3.0's fmi3Functions.h


#: the other platforms of the C FMUs (docs/importing.md): Windows, for the FMI tools that
#: run there and do not compile sources themselves; ARM Linux, for a vehicle's computer.
#: FMI 2.0 names x86 platforms only; for any other it says to use FMI 3.0's platform
#: tuples (FMI 2.0.4, section 2.3), hence binaries/aarch64-linux in both editions.
CROSS_TARGETS = (
    CrossTarget("win64", "x86_64-windows", "x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64",
                ".dll", ("-static-libgcc",),
                # FMI 3.0's header exports with a prefix unless told otherwise (as fmpy's
                # CMake project tells it on Windows)
                ("-DFMI3_Export=__declspec(dllexport)", "-DFMI3_FUNCTION_PREFIX=")),
    CrossTarget("aarch64-linux", "aarch64-linux", "aarch64-linux-gnu-gcc",
                "gcc-aarch64-linux-gnu", ".so", ("-fPIC",)),
)
#: this machine's platform, which fmpy's CMake project builds for (its folders; the hosts
#: of auv_fmi.runners are compiled with cc)
LINUX64 = CrossTarget("linux64", "x86_64-linux", "cc", "gcc", ".so")
_said_missing: set[str] = set()  # compilers whose absence was logged


def cross_compile(unzipped: Path, identifier: str) -> list[str]:
    """Binaries of the C FMU unzipped in ``unzipped`` (the sources it lists) for each of
    :data:`CROSS_TARGETS` whose compiler is on the PATH, in its platform folder; a
    missing compiler is logged once, with its package. Returns the folders written."""
    version = fmi_version(unzipped)
    include = Path(fmpy.__file__).parent / "c-code"
    # the files the FMU lists (buildDescription.xml, SourceFiles), as fmpy's CMake
    # project compiles them
    listed = read_model_description(str(unzipped), validate=False).buildConfigurations[0]
    sources = [unzipped / "sources" / name for name in listed.sourceFileSets[0].sourceFiles]
    written = []
    for target in CROSS_TARGETS:
        compiler = shutil.which(target.compiler)
        if compiler is None:
            if target.compiler not in _said_missing:
                _said_missing.add(target.compiler)
                log.warning("no %s (Debian package %s): the C FMUs get no %s binaries",
                            target.compiler, target.package, target.fmi2)
            continue
        folder = target.fmi3 if version.startswith("3") else target.fmi2
        binaries = unzipped / "binaries" / folder
        binaries.mkdir(parents=True, exist_ok=True)
        defines = target.fmi3_defines if version.startswith("3") else ()
        command = [compiler, "-O2", "-shared", f"-I{include}",
                   f"-I{unzipped / 'sources'}", *defines, *target.flags, "-o",
                   str(binaries / f"{identifier}{target.suffix}"),
                   *map(str, sources), "-lm"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise BuildError(f"cannot compile {identifier} for {folder}:\n{done.stderr}")
        written.append(folder)
    return written


def build_c_fmu(identifier: str, source: Path, out: Path) -> Path:
    """Compile the C FMU in ``source`` (modelDescription.xml, sources/; for an identifier
    of :data:`FMI3_EDITIONS`, the FMI 2.0 FMU it is written from) into
    ``out/<identifier>.fmu`` with fmpy's CMake project, linking libm, and, if it is one
    of :data:`C_FMUS`, for the platforms of :data:`CROSS_TARGETS` whose compiler is there
    (:func:`cross_compile`)."""
    from fmpy.build import build_platform_binary

    with tempfile.TemporaryDirectory(prefix=f"auv_fmi_{identifier}_") as workdir:
        unzipped = Path(workdir) / "fmu"
        if identifier in FMI3_EDITIONS:
            write_edition(source, identifier, unzipped)
        else:
            shutil.copytree(source, unzipped)
        for header in _shared_headers(unzipped / "sources"):
            shutil.copy(header, unzipped / "sources" / header.name)
        build = Path(workdir) / "build"
        build.mkdir()
        try:
            build_platform_binary(unzipped, build_dir=build, cmake_options={
                "CMAKE_C_STANDARD_LIBRARIES:STRING": "-lm"})
        except Exception as error:
            raise BuildError(f"cannot compile {source}: {error}") from None
        if identifier in C_FMUS:  # the project's own (test FMUs may be Linux only)
            cross_compile(unzipped, identifier)
        return zip_fmu(unzipped, out / f"{identifier}.fmu")


def build_fmi1_fmu(identifier: str, source: Path, out: Path,
                   description: str = "modelDescription.xml", name: str | None = None) -> Path:
    """Compile the FMI 1.0 co-simulation FMU in ``source`` (``description``, sources/*.c;
    every function prefixed with ``identifier``, FMI 1.0's rule) into
    ``out/<name or identifier>.fmu`` with the C compiler and fmpy's fmi1Functions.h
    (fmpy's CMake project builds FMI 2.0 and 3.0 only)."""
    compiler = shutil.which("cc") or shutil.which("gcc")
    if compiler is None:
        raise BuildError(f"cannot compile {source}: no C compiler (cc or gcc)")
    with tempfile.TemporaryDirectory(prefix=f"auv_fmi_{identifier}_") as workdir:
        unzipped = Path(workdir) / "fmu"
        binaries = unzipped / "binaries" / fmpy.platform
        binaries.mkdir(parents=True)
        shutil.copy(source / description, unzipped / "modelDescription.xml")
        shutil.copytree(source / "sources", unzipped / "sources")
        include = Path(fmpy.__file__).parent / "c-code"
        command = [compiler, "-O2", "-Wall", "-shared", "-fPIC", f"-I{include}",
                   f"-DMODEL_IDENTIFIER={identifier}", "-o",
                   str(binaries / f"{identifier}{fmpy.sharedLibraryExtension}"),
                   *map(str, sorted((unzipped / "sources").glob("*.c"))), "-lm"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise BuildError(f"cannot compile {source}:\n{done.stderr}")
        return zip_fmu(unzipped, out / f"{name or identifier}.fmu")


#: the project's packages: every file of them is an input of the full build (more than
#: the FMUs need, so that no input can be missed)
SOURCE_PACKAGES = ("allocation_fmu", "auv_fmi", "controller_fmu", "current_fmu", "fmu_common",
                   "lospid_fmu", "master", "navigation_fmu", "plant6_fmu", "plant_fmu",
                   "reference_fmu", "sensors_fmu", "t200_fmu", "thruster_fmu")
#: the file in which a full build records the digest of its inputs (:func:`source_digest`)
DIGEST = ".build-digest"


def source_digest(root: Path = ROOT, status_bridge: bool = True) -> str:
    """A hash of what a full build of the project's FMUs depends on: the name and bytes
    of every file of :data:`SOURCE_PACKAGES` under ``root``, the Python, pythonfmu and
    pythonfmu3 versions, whether a C toolchain and each cross-compiler are present, and the status
    bridge setting."""
    import pythonfmu
    import pythonfmu3

    digest = hashlib.sha256()
    for package in SOURCE_PACKAGES:
        for path in sorted((root / package).rglob("*")):
            if path.is_file() and "__pycache__" not in path.parts:
                digest.update(f"{path.relative_to(root)}\0".encode())
                digest.update(path.read_bytes())
    cross = [bool(shutil.which(target.compiler)) for target in CROSS_TARGETS]
    digest.update(f"{sys.version}|{pythonfmu.__version__}|{pythonfmu3.__version__}|"
                  f"{bool(have_c_toolchain())}|"
                  f"{cross}|{status_bridge}".encode())
    return digest.hexdigest()


def is_current(out: Path) -> bool:
    """True if ``out`` holds a full build (:func:`build_all` with its defaults) of the
    current sources: its recorded digest is :func:`source_digest`, and every FMU is
    there."""
    recorded = out / DIGEST
    if not recorded.is_file() or recorded.read_text().strip() != source_digest():
        return False
    names = [spec.identifier for spec in PYTHON_FMUS] + (list(C_FMUS) if have_c_toolchain()
                                                         else [])
    return all((out / f"{name}.fmu").is_file() for name in names)


def build_all(out: Path, specs: tuple[FmuSpec, ...] = PYTHON_FMUS, status_bridge: bool = True,
              c_fmus: dict[str, Path] | None = None) -> list[Path]:
    """Build every FMU in ``specs`` (FMI 2.0 and 3.0 pythonfmu slaves) into ``out``, with
    the status bridge of its FMI version where it can be compiled (unless
    ``status_bridge`` is False), and the C FMUs (default: all of C_FMUS when ``specs``
    is the project's own list) where a C toolchain is present; return their paths. Each
    FMU gets its ``<modelName>_OspModelDescription.xml`` beside it
    (auv_fmi.packaging.osp_groups). A full build (the defaults) records the digest of
    its inputs in ``out/.build-digest`` (:func:`is_current`)."""
    built = []
    full = specs is PYTHON_FMUS and c_fmus is None
    digest = source_digest(status_bridge=status_bridge) if full else None
    (out / DIGEST).unlink(missing_ok=True)
    if c_fmus is None:
        c_fmus = C_FMUS if specs is PYTHON_FMUS else {}
    with tempfile.TemporaryDirectory(prefix="auv_fmi_build_") as workdir:
        bridges: dict[str, Path | None] = {}
        for spec in specs:  # as auv-fmi export builds a user's slave
            if status_bridge and spec.fmi_version not in bridges:
                bridges[spec.fmi_version] = compile_bridge(Path(workdir), spec.fmi_version)
            built.append(export_slave(spec, out, bridges.get(spec.fmi_version),
                                      Path(workdir)))
    if c_fmus and not have_c_toolchain():
        log.warning("no C compiler or cmake: %s not built", ", ".join(c_fmus))
    else:
        for identifier, source in c_fmus.items():
            built.append(build_c_fmu(identifier, source, out))
    for fmu in built:  # the variable groups, for the Open Simulation Platform
        osp_groups.describe(fmu)
    if digest is not None:
        (out / DIGEST).write_text(digest + "\n")
    return built


def build_edition(out: Path, fmi_version: str, status_bridge: bool = True) -> list[Path]:
    """``auv-fmi build --fmi-version``: only the FMUs of FMI ``fmi_version`` ("2": the
    pythonfmu FMUs and the FMI 2.0 C FMUs; "3": their FMI 3.0 editions, pythonfmu3 and
    C) into ``out``; not a full build, so no digest is recorded."""
    specs = FMUS if fmi_version == "2" else FMUS3
    c_fmus = {name: source for name, source in C_FMUS.items()
              if (name in FMI3_EDITIONS) == (fmi_version == "3")}
    return build_all(out, specs, status_bridge, c_fmus)
