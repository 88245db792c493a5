"""Build the project's FMUs with pythonfmu, then post-process them: units in
modelDescription.xml (auv_fmi.packaging.units), the status bridge in front of pythonfmu's binary,
and resources/python_host.cfg, the Python this build ran in, which the bridge starts in a
native host (fmu_common/python_host.c).

Each FMU is built by pythonfmu's own command line in a child process, so that the slave
modules imported while building do not stay in this interpreter.

Every FMU runs the code it carries. All pythonfmu FMUs in a process share one
interpreter, so a bundled package named like one the host (or another FMU) already
imported would be taken from ``sys.modules`` instead of the FMU's resources. The build
therefore bundles each package and the slave script under a name tagged with a hash of
their content (``controller_fmu`` becomes e.g. ``controller_fmu_3f2a9c1e``), with the
imports rewritten (:func:`bundle`): FMUs built from the same sources share the names
(same code), any change gives new ones.
"""

from __future__ import annotations

import hashlib
import logging
import re
import shutil
import site
import subprocess
import sys
import sysconfig
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

import fmpy
from fmpy import read_model_description

from auv_fmi.packaging import osp_groups
from auv_fmi.packaging.fmi3_edition import write_edition
from auv_fmi.packaging.units import add_units

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[2]
COMMON = ROOT / "fmu_common"
BRIDGE_SOURCES = (COMMON / "status_bridge.c", COMMON / "python_host.c")
BRIDGE_INNER = "pythonfmu-export.so"  # must match INNER_NAME in status_bridge.c
PYTHON_HOST_CONFIG = "python_host.cfg"  # must match PYTHON_HOST_CONFIG in python_host.h


@dataclass(frozen=True)
class FmuSpec:
    """One FMU of the project: its model identifier, slave script and packages it needs.

    ``guarded``: the slave derives from fmu_common.slave.GuardedSlave, which answers the
    status bridge's query; only then is the bridge installed (a plain pythonfmu slave
    would raise on the hidden value reference, which pythonfmu turns into fmi2Fatal).
    """

    identifier: str
    script: Path
    packages: tuple[Path, ...]
    guarded: bool = True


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
)


#: Every FMU saves, restores and serialises its complete state (GuardedSlave).
STATE_OPTIONS = ("--handle-state", "--serialize-state")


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
          "NavigationFilterC": ROOT / "navigation_fmu" / "c"}
#: the FMI 3.0 edition of each (auv_fmi.packaging.fmi3_edition): identifier -> the FMI 2.0 one,
#: whose folder C_FMUS gives for both
FMI3_EDITIONS = {f"{name}3": name for name in C_FMUS}
C_FMUS |= {edition: C_FMUS[name] for edition, name in FMI3_EDITIONS.items()}

#: Headers shared by several C FMUs, copied into sources/ before building (and shipped
#: there, as the sources of the FMU).
C_SHARED = (ROOT / "plant_fmu" / "c" / "sources" / "auvplant_model.h",
            ROOT / "thruster_fmu" / "c" / "sources" / "thrusters_model.h",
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


def c_fmu_version(identifier: str) -> str:
    """The fmiVersion of the C FMU ``identifier`` of :data:`C_FMUS`."""
    return "3.0" if identifier in FMI3_EDITIONS else fmi_version(C_FMUS[identifier])


class BuildError(RuntimeError):
    """An FMU could not be built."""


def _sources(spec: FmuSpec) -> list[tuple[str, Path]]:
    """(name inside the FMU, file) of the script and every file of its packages."""
    files = [(spec.script.name, spec.script)]
    for package in spec.packages:
        files += [(path.relative_to(package.parent).as_posix(), path)
                  for path in sorted(package.rglob("*"))
                  if path.is_file() and "__pycache__" not in path.parts]
    return files


def bundle(spec: FmuSpec, folder: Path) -> FmuSpec:
    """A copy of ``spec``'s script and packages in ``folder``, each named with a tag that
    is a hash of all their content, the imports of those packages rewritten to match."""
    digest = hashlib.sha256()
    for name, path in _sources(spec):
        digest.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    tag = digest.hexdigest()[:8]
    renamed = {package.name: f"{package.name}_{tag}" for package in spec.packages}
    pattern = re.compile(r"^(\s*(?:from|import)\s+)(" + "|".join(map(re.escape, renamed)) +
                         r")\b", re.MULTILINE) if renamed else None

    def copy(source: Path, target: Path) -> None:
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.suffix == ".py" and pattern is not None:
            text = source.read_text(encoding="utf-8")
            target.write_text(pattern.sub(lambda m: m.group(1) + renamed[m.group(2)], text),
                              encoding="utf-8")
        else:
            shutil.copy2(source, target)

    packages = []
    for package in spec.packages:
        target = folder / renamed[package.name]
        for path in package.rglob("*"):
            if path.is_file() and "__pycache__" not in path.parts:
                copy(path, target / path.relative_to(package))
        packages.append(target)
    script = folder / f"{spec.script.stem}_{tag}.py"
    copy(spec.script, script)
    return FmuSpec(spec.identifier, script, tuple(packages), spec.guarded)


def build_pythonfmu(spec: FmuSpec, out: Path, options: tuple[str, ...] = ()) -> Path:
    """Run ``pythonfmu build`` for ``spec`` into ``out``; return the FMU path."""
    out.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "pythonfmu", "build", "-f", str(spec.script),
               "-d", str(out), *options, *map(str, spec.packages)]
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)
    fmu = out / f"{spec.identifier}.fmu"
    if done.returncode != 0 or not fmu.exists():
        raise BuildError(f"pythonfmu could not build {fmu}:\n{done.stdout}{done.stderr}")
    return fmu


def compile_bridge(workdir: Path) -> Path | None:
    """Compile the status bridge for this platform and this Python's headers; None if
    that is not possible here."""
    compiler = shutil.which("cc") or shutil.which("gcc")
    if not sys.platform.startswith("linux") or compiler is None:
        log.warning("no C compiler (or not Linux): FMUs are built without the status bridge; "
                    "their errors show as fmi2Discard instead of fmi2Error, and a native "
                    "host must provide Python itself (docs/importing.md)")
        return None
    target = workdir / "status_bridge.so"
    include = Path(fmpy.__file__).parent / "c-code"
    python_include = sysconfig.get_paths()["include"]
    # -z defs: no symbol may stay undefined; libpython is looked up at run time, not linked.
    command = [compiler, "-O2", "-Wall", "-shared", "-fPIC", f"-I{include}",
               f"-I{python_include}", "-o", str(target), *map(str, BRIDGE_SOURCES),
               "-Wl,-z,defs", "-ldl", "-lpthread"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise BuildError(f"cannot compile {', '.join(map(str, BRIDGE_SOURCES))}:\n"
                         f"{done.stderr}")
    return target


def third_party_imports(spec: FmuSpec) -> list[str]:
    """The top-level modules outside the standard library, pythonfmu and the FMU's own
    packages that the slave script imports (numpy for the controllers), found by
    importing it in a child process."""
    own = {package.name for package in spec.packages} | {"pythonfmu"}
    probe = (
        "import sys, runpy\n"
        f"sys.path[:0] = {[str(p.parent) for p in spec.packages]!r}\n"
        "before = set(sys.modules)\n"
        f"runpy.run_path({str(spec.script)!r})\n"
        "top = {m.split('.')[0] for m in set(sys.modules) - before}\n"
        f"print(','.join(sorted(m for m in top if m not in sys.stdlib_module_names "
        f"and not m.startswith('_') and m not in {sorted(own)!r})))\n")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          cwd=ROOT)
    if done.returncode != 0:
        raise BuildError(f"cannot import {spec.script}:\n{done.stderr}")
    return [m for m in done.stdout.strip().split(",") if m]


def python_host_config(requires: list[str]) -> str:
    """resources/python_host.cfg: the Python of this build, for a native host
    (fmu_common/python_host.c reads it; the AUV_FMI_* variables override it)."""
    libpython = Path(sysconfig.get_config_var("LIBDIR") or "") / (
        sysconfig.get_config_var("INSTSONAME") or "")
    if not sysconfig.get_config_var("Py_ENABLE_SHARED"):
        log.warning("this Python has no shared libpython: a native host of the FMUs needs "
                    "AUV_FMI_LIBPYTHON set to one (docs/importing.md)")
        libpython = Path("")
    values = {
        "version": f"{sys.version_info.major}.{sys.version_info.minor}",
        "libpython": str(libpython) if libpython.name else "",
        "home": sys.base_prefix,
        "sitepackages": ":".join(site.getsitepackages()),
        "requires": ",".join(requires),
        "executable": sys.executable,
    }
    lines = ["# The Python this FMU was built with, which its Linux binary starts in a host",
             "# without Python. Overridden by AUV_FMI_LIBPYTHON, AUV_FMI_PYTHONHOME,",
             "# AUV_FMI_SITE_PACKAGES (docs/importing.md). Written by auv-fmi build."]
    return "\n".join(lines + [f"{key}={value}" for key, value in values.items()]) + "\n"


def postprocess(fmu: Path, identifier: str, bridge: Path | None,
                host_config: str | None = None) -> None:
    """Rewrite pythonfmu's ``fmu`` once: units in modelDescription.xml (auv_fmi.packaging.units);
    if ``bridge`` is given, the status bridge in front of pythonfmu's linux64 binary
    (which moves to ``binaries/linux64/pythonfmu-export.so``) and ``host_config`` as
    resources/python_host.cfg."""
    binary = f"binaries/linux64/{identifier}.so"
    inner = f"binaries/linux64/{BRIDGE_INNER}"
    with zipfile.ZipFile(fmu) as source:
        entries = [(info, source.read(info)) for info in source.infolist()]
    names = {info.filename for info, _ in entries}
    if bridge is not None and (binary not in names or inner in names):
        raise BuildError(f"{fmu}: unexpected layout for the status bridge ({binary})")
    temporary = fmu.with_suffix(".tmp")
    with zipfile.ZipFile(temporary, "w", zipfile.ZIP_DEFLATED) as target:
        for info, data in entries:
            if info.filename == "modelDescription.xml":
                target.writestr(info, add_units(data))
            elif bridge is not None and info.filename == binary:
                target.writestr(inner, data)
                target.write(bridge, binary)
            else:
                target.writestr(info, data)
        if bridge is not None and host_config is not None:
            target.writestr(f"resources/{PYTHON_HOST_CONFIG}", host_config)
    temporary.replace(fmu)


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
SOURCE_PACKAGES = ("auv_fmi", "controller_fmu", "current_fmu", "fmu_common", "lospid_fmu",
                   "master", "navigation_fmu", "plant_fmu", "reference_fmu", "sensors_fmu",
                   "thruster_fmu")
#: the file in which a full build records the digest of its inputs (:func:`source_digest`)
DIGEST = ".build-digest"


def source_digest(root: Path = ROOT, status_bridge: bool = True) -> str:
    """A hash of what a full build of the project's FMUs depends on: the name and bytes
    of every file of :data:`SOURCE_PACKAGES` under ``root``, the Python and pythonfmu
    versions, whether a C toolchain and each cross-compiler are present, and the status
    bridge setting."""
    import pythonfmu

    digest = hashlib.sha256()
    for package in SOURCE_PACKAGES:
        for path in sorted((root / package).rglob("*")):
            if path.is_file() and "__pycache__" not in path.parts:
                digest.update(f"{path.relative_to(root)}\0".encode())
                digest.update(path.read_bytes())
    cross = [bool(shutil.which(target.compiler)) for target in CROSS_TARGETS]
    digest.update(f"{sys.version}|{pythonfmu.__version__}|{bool(have_c_toolchain())}|"
                  f"{cross}|{status_bridge}".encode())
    return digest.hexdigest()


def is_current(out: Path) -> bool:
    """True if ``out`` holds a full build (:func:`build_all` with its defaults) of the
    current sources: its recorded digest is :func:`source_digest`, and every FMU is
    there."""
    recorded = out / DIGEST
    if not recorded.is_file() or recorded.read_text().strip() != source_digest():
        return False
    names = [spec.identifier for spec in FMUS] + (list(C_FMUS) if have_c_toolchain() else [])
    return all((out / f"{name}.fmu").is_file() for name in names)


def build_all(out: Path, specs: tuple[FmuSpec, ...] = FMUS, status_bridge: bool = True,
              c_fmus: dict[str, Path] | None = None) -> list[Path]:
    """Build every FMU in ``specs`` into ``out``, with the status bridge where it can be
    compiled (unless ``status_bridge`` is False), and the C FMUs (default: all of
    C_FMUS when ``specs`` is the project's own list) where a C toolchain is present;
    return their paths. Each FMU gets its ``<modelName>_OspModelDescription.xml``
    beside it (auv_fmi.packaging.osp_groups). A full build (the defaults) records the digest of
    its inputs in ``out/.build-digest`` (:func:`is_current`)."""
    built = []
    full = specs is FMUS and c_fmus is None
    digest = source_digest(status_bridge=status_bridge) if full else None
    (out / DIGEST).unlink(missing_ok=True)
    if c_fmus is None:
        c_fmus = C_FMUS if specs is FMUS else {}
    with tempfile.TemporaryDirectory(prefix="auv_fmi_build_") as workdir:
        bridge = compile_bridge(Path(workdir)) if status_bridge else None
        for spec in specs:
            spec = bundle(spec, Path(workdir) / spec.identifier)
            fmu = build_pythonfmu(spec, out, STATE_OPTIONS)
            if bridge is not None and spec.guarded:
                config = python_host_config(third_party_imports(spec))
                postprocess(fmu, spec.identifier, bridge, config)
            else:
                postprocess(fmu, spec.identifier, None)
            built.append(fmu)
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
