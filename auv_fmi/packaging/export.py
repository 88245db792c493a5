"""``auv-fmi export``: a pythonfmu slave packaged as the project's own FMUs are, so that it
runs in every FMI host (docs/exporting.md).

pythonfmu alone gives an FMU whose binary needs a Python already loaded in the host
(``undefined symbol: _Py_NoneStruct`` in the FMU Compliance Checker, "cannot open
shared object file libpython3.x" elsewhere) and whose Python exceptions end the instance
with fmi2Fatal. An exported FMU instead has:

* the status bridge (fmu_common/status_bridge.c) as its binary, in front of pythonfmu's,
  with the Python launcher (fmu_common/python_host.c) that starts the Python of the
  export when the host has none (no LD_PRELOAD, PYTHONHOME or PYTHONPATH), and
  ``resources/python_host.cfg`` naming it (on another machine the ``AUV_FMI_*``
  variables point it at another, docs/importing.md);
* the slave class behind fmu_common.guard.StatusGuard, so that an exception in any
  callback becomes fmi2Error with the slave's message, the instance still able to
  terminate and be freed;
* the slave's script and its project files bundled under names tagged with a hash of
  their content (``helper`` becomes ``helper_3f2a9c1e``, the imports rewritten): all
  pythonfmu FMUs in a process share one interpreter, so a module named like one the host
  (or another FMU) already imported would be taken from ``sys.modules`` instead; FMUs
  built from the same sources share the names (same code), any change gives new ones;
* FMU state (get/set, serialise) where the slave supports it: a slave that defines its
  own ``_get_fmu_state`` and ``_set_fmu_state``, or one declared complete in its
  registered variables (``--state``);
* with ``--osp``, the OSP model description beside the FMU (auv_fmi.packaging.osp_groups).

The project's slaves are also built as FMI 3.0 FMUs with pythonfmu3 (:func:`export_slave`
with a spec of ``fmi_version="3"``): the same script, its slave import and class
statement rewritten for pythonfmu3 (:func:`fmi3_script`), behind the FMI 3.0 status
bridge (fmu_common/status_bridge3.c).

The project's own FMUs are built through the same function (:func:`export_slave`,
``auv-fmi build``). Each pythonfmu build runs in a child process, so that the slave
modules imported while building do not stay in this interpreter.
"""

from __future__ import annotations

import hashlib
import json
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

from auv_fmi.packaging import osp_groups
from auv_fmi.packaging.units import add_units

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[2]
COMMON = ROOT / "fmu_common"
#: the status bridge's sources for each FMI version
BRIDGE_SOURCES = {"2": (COMMON / "status_bridge.c", COMMON / "python_host.c"),
                  "3": (COMMON / "status_bridge3.c", COMMON / "python_host.c")}
BRIDGE_INNER = "pythonfmu-export.so"  # must match INNER_NAME in status_bridge.c and ...3.c
#: the folder of this platform's binary in each FMI version, and the pythonfmu module
PLATFORM_FOLDER = {"2": "linux64", "3": "x86_64-linux"}
PYTHONFMU = {"2": "pythonfmu", "3": "pythonfmu3"}
PYTHON_HOST_CONFIG = "python_host.cfg"  # must match PYTHON_HOST_CONFIG in python_host.h
#: pythonfmu's options for an FMU that saves, restores and serialises its state
STATE_OPTIONS = ("--handle-state", "--serialize-state")


class BuildError(RuntimeError):
    """An FMU could not be built."""


class ExportError(BuildError):
    """A slave script that cannot be exported as it is; the message says why."""


@dataclass(frozen=True)
class FmuSpec:
    """One pythonfmu FMU: its model identifier, slave script, and the packages (folders)
    and files it needs besides.

    ``guarded``: the slave class has fmu_common.guard.StatusGuard in front (the project's
    slaves through fmu_common.slave.GuardedSlave, exported ones through the script
    :func:`export` writes), which answers the status bridge's query; only then is the
    bridge installed (a plain pythonfmu slave would raise on the hidden value reference,
    which pythonfmu turns into fmi2Fatal).

    ``fmi_version``: "2" (pythonfmu) or "3": the FMI 3.0 edition (pythonfmu3), whose
    ``identifier`` is the FMI 2.0 class name with "3" appended (:func:`fmi3_script`).
    """

    identifier: str
    script: Path
    packages: tuple[Path, ...]
    guarded: bool = True
    fmi_version: str = "2"


def _module_name(path: Path) -> str | None:
    """The name a package folder or a .py file is imported under (None: a data file)."""
    if path.is_dir():
        return path.name
    return path.stem if path.suffix == ".py" else None


def _sources(spec: FmuSpec) -> list[tuple[str, Path]]:
    """(name inside the FMU, file) of the script and every file it bundles."""
    files = [(spec.script.name, spec.script)]
    for package in spec.packages:
        if package.is_file():
            files.append((package.name, package))
            continue
        files += [(path.relative_to(package.parent).as_posix(), path)
                  for path in sorted(package.rglob("*"))
                  if path.is_file() and "__pycache__" not in path.parts]
    return files


#: the lines of a project slave script that name its FMI version (fmu_common.slave), and
#: what the FMI 3.0 edition reads in their place (fmu_common.slave3)
_SLAVE_IMPORT = re.compile(r"^(\s*from\s+fmu_common)\.slave(\s+import\b)", re.MULTILINE)
_SLAVE_BASE = re.compile(r"\bGuardedSlave as Fmi2Slave\b")
_SLAVE_CLASS = re.compile(r"^class (\w+)\(Fmi2Slave\):", re.MULTILINE)


def fmi3_script(text: str, identifier: str) -> str:
    """The FMI 3.0 edition of the slave script ``text``: fmu_common.slave's imports taken
    from fmu_common.slave3 (GuardedSlave3 as Fmi3Slave, for pythonfmu3's loader) and the
    class statement ``class X(Fmi2Slave):`` read as ``class X3(Fmi3Slave):``, whose name
    ``identifier`` must be; nothing else changes. A :class:`BuildError` if the script does
    not have those lines."""
    classes = _SLAVE_CLASS.findall(text)
    if len(classes) != 1 or f"{classes[0]}3" != identifier or not _SLAVE_BASE.search(text):
        raise BuildError(f"an FMI 3.0 edition {identifier} needs a script with 'from "
                         "fmu_common.slave import GuardedSlave as Fmi2Slave' and one "
                         f"'class {identifier[:-1]}(Fmi2Slave):'")
    text = _SLAVE_IMPORT.sub(r"\1.slave3\2", text)
    text = _SLAVE_BASE.sub("GuardedSlave3 as Fmi3Slave", text)
    text = text.replace('pythonfmu finds "(Fmi2Slave):"', 'pythonfmu3 finds "(Fmi3Slave):"')
    return _SLAVE_CLASS.sub(lambda m: f"class {m.group(1)}3(Fmi3Slave):", text)


def bundle(spec: FmuSpec, folder: Path) -> FmuSpec:
    """A copy of ``spec``'s script, packages and files in ``folder``, each package and
    module named with a tag that is a hash of all their content, the imports of them
    rewritten to match (data files keep their names). An FMI 3.0 spec's script is
    :func:`fmi3_script` of it, and the FMI version is part of the tag: the two editions
    of an FMU in one interpreter each import their own modules (a module of the other
    edition's, from a folder its host may have deleted since, would not do)."""
    digest = hashlib.sha256()
    if spec.fmi_version != "2":
        digest.update(f"fmi{spec.fmi_version}\0".encode())
    for name, path in _sources(spec):
        digest.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    tag = digest.hexdigest()[:8]
    renamed = {name: f"{name}_{tag}" for name in map(_module_name, spec.packages) if name}
    pattern = re.compile(r"^(\s*(?:from|import)\s+)(" + "|".join(map(re.escape, renamed)) +
                         r")\b", re.MULTILINE) if renamed else None

    def imports(text: str) -> str:
        """``text`` with its imports of the bundled packages and modules renamed."""
        return pattern.sub(lambda m: m.group(1) + renamed[m.group(2)], text) \
            if pattern is not None else text

    def copy(source: Path, target: Path) -> None:
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.suffix == ".py" and pattern is not None:
            target.write_text(imports(source.read_text(encoding="utf-8")), encoding="utf-8")
        else:
            shutil.copy2(source, target)

    packages = []
    for package in spec.packages:
        name = _module_name(package)
        if package.is_file():
            target = folder / (f"{renamed[name]}.py" if name else package.name)
            copy(package, target)
        else:
            target = folder / renamed[package.name]
            for path in package.rglob("*"):
                if path.is_file() and "__pycache__" not in path.parts:
                    copy(path, target / path.relative_to(package))
        packages.append(target)
    script = folder / f"{spec.script.stem}_{tag}.py"
    if spec.fmi_version == "3":
        text = fmi3_script(spec.script.read_text(encoding="utf-8"), spec.identifier)
        script.write_text(imports(text), encoding="utf-8")
    else:
        copy(spec.script, script)
    return FmuSpec(spec.identifier, script, tuple(packages), spec.guarded, spec.fmi_version)


def build_pythonfmu(spec: FmuSpec, out: Path, options: tuple[str, ...] = ()) -> Path:
    """Run ``pythonfmu build`` (``pythonfmu3 build`` for FMI 3.0) for ``spec`` into
    ``out``; return the FMU path. pythonfmu runs in the project's folder (its packages
    importable there), so every path it is given is absolute: a relative ``out`` or script
    is the caller's."""
    out.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", PYTHONFMU[spec.fmi_version], "build", "-f",
               str(spec.script.resolve()), "-d", str(out.resolve()), *options,
               *(str(p.resolve()) for p in spec.packages)]
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)
    fmu = out / f"{spec.identifier}.fmu"
    if done.returncode != 0 or not fmu.exists():
        raise BuildError(f"{PYTHONFMU[spec.fmi_version]} could not build {fmu}:\n"
                         f"{done.stdout}{done.stderr}")
    return fmu


def compile_bridge(workdir: Path, fmi_version: str = "2") -> Path | None:
    """Compile the status bridge of FMI ``fmi_version`` for this platform and this
    Python's headers; None if that is not possible here."""
    compiler = shutil.which("cc") or shutil.which("gcc")
    if not sys.platform.startswith("linux") or compiler is None:
        later = ("as fmi2Discard at the first step instead of fmi2Error" if fmi_version == "2"
                 else "as fmi3Error at the first step instead of at initialisation")
        log.warning("no C compiler (or not Linux): FMI %s.0 FMUs are built without the status "
                    "bridge; their errors show %s, and a native host must provide Python "
                    "itself (docs/importing.md)", fmi_version, later)
        return None
    target = workdir / f"status_bridge{'3' if fmi_version == '3' else ''}.so"
    sources = BRIDGE_SOURCES[fmi_version]
    include = Path(fmpy.__file__).parent / "c-code"
    python_include = sysconfig.get_paths()["include"]
    # -z defs: no symbol may stay undefined; libpython is looked up at run time, not linked.
    command = [compiler, "-O2", "-Wall", "-shared", "-fPIC", f"-I{include}",
               f"-I{python_include}", "-o", str(target), *map(str, sources),
               "-Wl,-z,defs", "-ldl", "-lpthread"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise BuildError(f"cannot compile {', '.join(map(str, sources))}:\n"
                         f"{done.stderr}")
    return target


def third_party_imports(spec: FmuSpec) -> list[str]:
    """The top-level modules outside the standard library, pythonfmu, pythonfmu3 (each
    FMU carries its own) and the FMU's own packages and modules that the slave script
    imports (numpy for the controllers), found by importing it in a child process."""
    own = {_module_name(package) for package in spec.packages} - {None} | \
        set(PYTHONFMU.values())
    folders = sorted({str(p.resolve().parent) for p in spec.packages}
                     | {str(spec.script.resolve().parent)})
    probe = (
        "import sys, runpy\n"
        f"sys.path[:0] = {folders!r}\n"
        "before = set(sys.modules)\n"
        f"runpy.run_path({str(spec.script.resolve())!r})\n"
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


def complete_initial_unknowns(xml: bytes) -> bytes:
    """modelDescription.xml with every output and calculated parameter whose ``initial``
    is not ``exact`` listed in ModelStructure/InitialUnknowns, as FMI 2.0 requires
    (section 2.2.8; pythonfmu lists none, so an output registered without
    ``initial=exact`` fails fmpy's validation); ``xml`` itself when nothing is missing."""
    from lxml import etree

    root = etree.fromstring(xml, etree.XMLParser(remove_blank_text=True,
                                                 resolve_entities=False))
    wanted = [str(index) for index, variable in
              enumerate(root.iter("ScalarVariable"), start=1)
              if variable.get("causality") in ("output", "calculatedParameter")
              and variable.get("initial", "calculated") != "exact"]
    structure = root.find("ModelStructure")
    initial = structure.find("InitialUnknowns")
    listed = [u.get("index") for u in initial] if initial is not None else []
    if set(wanted) <= set(listed):
        return xml
    if initial is None:
        initial = etree.SubElement(structure, "InitialUnknowns")
    for index in sorted(set(wanted) - set(listed), key=int):
        etree.SubElement(initial, "Unknown", index=index)
    initial[:] = sorted(initial, key=lambda unknown: int(unknown.get("index")))
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def postprocess(fmu: Path, identifier: str, bridge: Path | None,
                host_config: str | None = None, units: bool = True,
                fmi_version: str = "2") -> None:
    """Rewrite pythonfmu's (or pythonfmu3's, ``fmi_version`` "3") ``fmu`` once: in
    modelDescription.xml the units (with ``units``: the project's descriptions end in a
    unit in brackets, auv_fmi.packaging.units) and, in FMI 2.0, the initial unknowns
    pythonfmu leaves out; if ``bridge`` is given, the status bridge in front of
    pythonfmu's binary for this platform (which moves to ``pythonfmu-export.so`` in the
    same folder) and ``host_config`` as resources/python_host.cfg."""
    folder = f"binaries/{PLATFORM_FOLDER[fmi_version]}"
    binary, inner = f"{folder}/{identifier}.so", f"{folder}/{BRIDGE_INNER}"
    with zipfile.ZipFile(fmu) as source:
        entries = [(info, source.read(info)) for info in source.infolist()]
    names = {info.filename for info, _ in entries}
    if bridge is not None and (binary not in names or inner in names):
        raise BuildError(f"{fmu}: unexpected layout for the status bridge ({binary})")
    temporary = fmu.with_suffix(".tmp")
    with zipfile.ZipFile(temporary, "w", zipfile.ZIP_DEFLATED) as target:
        for info, data in entries:
            if info.filename == "modelDescription.xml":
                data = add_units(data) if units else data
                target.writestr(info, complete_initial_unknowns(data)
                                if fmi_version == "2" else data)
            elif bridge is not None and info.filename == binary:
                target.writestr(inner, data)
                target.write(bridge, binary)
            else:
                target.writestr(info, data)
        if bridge is not None and host_config is not None:
            target.writestr(f"resources/{PYTHON_HOST_CONFIG}", host_config)
    temporary.replace(fmu)


def export_slave(spec: FmuSpec, out: Path, bridge: Path | None, workdir: Path,
                 state: bool = True, osp: bool = False, units: bool = True) -> Path:
    """Build ``spec`` into ``out`` as every FMU of the project is built: bundled under
    tagged names, by pythonfmu or pythonfmu3 (``spec.fmi_version``; with FMU state if
    ``state``), the model description completed (:func:`postprocess`; units from the
    descriptions if ``units``), the status bridge ``bridge`` (of the spec's FMI version)
    and the Python launcher's configuration installed when the slave is guarded, the
    OSP model description beside it if ``osp``; return the FMU's path."""
    spec = bundle(spec, workdir / spec.identifier)
    fmu = build_pythonfmu(spec, out, STATE_OPTIONS if state else ())
    if bridge is not None and spec.guarded:
        postprocess(fmu, spec.identifier, bridge, python_host_config(third_party_imports(spec)),
                    units=units, fmi_version=spec.fmi_version)
    else:
        postprocess(fmu, spec.identifier, None, units=units, fmi_version=spec.fmi_version)
    if osp:
        osp_groups.describe(fmu)
    return fmu


@dataclass(frozen=True)
class SlaveClass:
    """What :func:`inspect_slave` found in a script: the slave class, the model name its
    instances give (the FMU's identifier), whether it is guarded already, whether it
    saves and restores its own state, and its variables' names."""

    name: str
    model_name: str
    guarded: bool
    own_state: bool
    variables: tuple[str, ...]


#: run in a child process: import the script, find its slave classes, instantiate one
_PROBE = r'''
import importlib.util, inspect, json, sys, traceback

script, folders, wanted = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3]
sys.path[:0] = folders


def answer(**values):
    print("\n" + json.dumps(values))
    sys.exit(0)


def last_line(error):
    lines = traceback.format_exception(type(error), error, error.__traceback__)
    return "".join(lines).strip().splitlines()[-1]


from pythonfmu import Fmi2Slave

spec = importlib.util.spec_from_file_location("auv_fmi_export_probe", script)
module = importlib.util.module_from_spec(spec)
sys.modules[spec.name] = module
try:
    spec.loader.exec_module(module)
except BaseException as error:
    answer(error="import", detail=last_line(error))
classes = sorted(name for name, c in vars(module).items() if inspect.isclass(c)
                 and c.__module__ == spec.name and issubclass(c, Fmi2Slave)
                 and not inspect.isabstract(c))
if not classes:
    answer(error="none", detail="")
if wanted and wanted not in classes:
    answer(error="missing", detail=", ".join(classes))
if not wanted and len(classes) > 1:
    answer(error="several", detail=", ".join(classes))
cls = getattr(module, wanted or classes[0])
try:
    instance = cls(instance_name="export")
except BaseException as error:
    where = "register_variable" in "".join(traceback.format_tb(error.__traceback__))
    answer(error="register" if where else "instantiate", detail=last_line(error),
           name=cls.__name__)
names = [v.name for v in instance.vars.values()]
for variable in instance.vars.values():
    try:
        variable.getter()
    except BaseException as error:
        answer(error="unreadable", detail=last_line(error), name=cls.__name__,
               variable=variable.name)
own = any("_get_fmu_state" in vars(k) for k in cls.__mro__ if k is not Fmi2Slave) and \
    any("_set_fmu_state" in vars(k) for k in cls.__mro__ if k is not Fmi2Slave)
guard = any(k.__name__ == "StatusGuard" for k in cls.__mro__)
answer(name=cls.__name__, model_name=instance.modelName, guarded=guard, own_state=own,
       variables=names)
'''

#: instantiations of an exported FMU in one process that the script's module survives
#: (:func:`guard_script`), 0.8 MB of references
KEEP_ALIVE = 100_000
#: what FMI 2.0 allows in a variable name (section 2.2.7, flat or structured): any
#: characters but control characters, not empty, no surrounding spaces
_BAD_NAME = re.compile(r"[\x00-\x1f\x7f]")


def inspect_slave(script: Path, project_files: tuple[Path, ...] = (),
                  class_name: str | None = None) -> SlaveClass:
    """The slave class of ``script`` (``class_name`` if there are several), imported and
    instantiated in a child process with ``project_files`` importable; an
    :class:`ExportError` that names the problem when there is none, there are several,
    the script does not import, the class cannot be instantiated or a variable name is
    one no FMU may have."""
    if not script.is_file():
        raise ExportError(f"{script}: no such file")
    if script.suffix != ".py":
        raise ExportError(f"{script}: not a Python script (.py)")
    for path in project_files:
        if not path.exists():
            raise ExportError(f"{path}: no such file or folder (--project-files)")
    folders = [str(script.resolve().parent)] + [str(p.resolve().parent) for p in project_files]
    done = subprocess.run([sys.executable, "-c", _PROBE, str(script.resolve()),
                           json.dumps(folders), class_name or ""],
                          capture_output=True, text=True, cwd=script.resolve().parent)
    try:
        found = json.loads(done.stdout.strip().splitlines()[-1])
    except (IndexError, json.JSONDecodeError):
        raise ExportError(f"{script}: cannot be inspected: {done.stderr.strip()}") from None
    problem, detail = found.get("error"), found.get("detail", "")
    if problem == "import":
        raise ExportError(f"{script} does not import: {detail}")
    if problem == "none":
        raise ExportError(f"{script}: no slave class in it (a class derived from "
                          "pythonfmu.Fmi2Slave, defined in the script)")
    if problem == "several":
        raise ExportError(f"{script} has several slave classes ({detail}): choose one with "
                          "--class NAME")
    if problem == "missing":
        raise ExportError(f"{script}: no slave class {class_name} (it has {detail})")
    if problem == "register":
        raise ExportError(f"{script}: {found['name']} registers a variable pythonfmu cannot "
                          f"read: {detail} (each variable is read from the attribute of "
                          "its name)")
    if problem == "unreadable":
        raise ExportError(f"{script}: {found['name']}'s variable {found['variable']} cannot "
                          f"be read: {detail} (pythonfmu reads each variable from the "
                          "attribute of its name)")
    if problem == "instantiate":
        raise ExportError(f"{script}: {found['name']}(instance_name=...) fails: {detail}")
    names = found["variables"]
    for name in names:
        if not name or name != name.strip() or _BAD_NAME.search(name):
            raise ExportError(f"{script}: {found['name']} has a variable named {name!r}, "
                              "which no FMU may have (empty, surrounding spaces or control "
                              "characters)")
    twice = sorted({name for name in names if names.count(name) > 1})
    if twice:
        raise ExportError(f"{script}: {found['name']} registers {', '.join(twice)} more "
                          "than once; each variable of an FMU has its own name")
    return SlaveClass(found["name"], found["model_name"], found["guarded"],
                      found["own_state"], tuple(names))


def guard_script(slave: SlaveClass, module: str, folder: Path) -> Path:
    """The pythonfmu script of an exported slave: the class of ``module`` behind
    fmu_common.guard.StatusGuard, under the slave's name (the class statement reads
    ``class Name(Fmi2Slave):``, as pythonfmu's loader looks for it)."""
    script = folder / f"{module}_fmu.py"
    script.write_text(
        f'"""{slave.name}, exported by auv-fmi export: the slave class of {module} with '
        'the status\nguard in front (fmu_common.guard). Written by auv-fmi export; do not '
        'edit."""\n\n'
        "from fmu_common.guard import guarded\n"
        f"import {module} as _exported\n\n"
        "# the base under the name pythonfmu's loader looks for; the slave's own class stays\n"
        "# in its module, so that only the class below is named after it here\n"
        f"Fmi2Slave = guarded(_exported.{slave.name})\n\n\n"
        f"class {slave.name}(Fmi2Slave):\n"
        f"    __doc__ = _exported.{slave.name}.__doc__\n\n\n"
        "# pythonfmu 0.7's loader drops a reference to this module's dict at each\n"
        "# fmi2Instantiate (findClass: Py_DECREF of PyModule_GetDict's borrowed one); a module\n"
        "# without functions of its own would lose its dict at the second instance. These\n"
        f"# references keep it for {KEEP_ALIVE} instantiations in one process.\n"
        f"_keep_alive = [globals()] * {KEEP_ALIVE}\n", encoding="utf-8")
    return script


def _flattened(script: Path, project_files: tuple[Path, ...]) -> tuple[Path, ...]:
    """``project_files`` with the script's own folder, if given (as pythonfmu's
    ``pythonfmu build -f script.py .`` takes it), replaced by what it holds: its modules
    and data are then imported and read as beside the script."""
    here = script.resolve().parent
    flat: list[Path] = []
    for path in project_files:
        if path.is_dir() and path.resolve() == here:
            flat += [p for p in sorted(path.iterdir()) if p.name != script.name
                     and p.name != "__pycache__" and not p.name.startswith(".")]
        else:
            flat.append(path)
    return tuple(flat)


def export(script: Path, out: Path, project_files: tuple[Path, ...] = (),
           fmi_version: str = "2", osp: bool = False, class_name: str | None = None,
           state: bool = False) -> Path:
    """``auv-fmi export``: the slave class of ``script`` as an FMU in ``out``, with
    ``project_files`` (folders or files) bundled, packaged as the project's own FMUs are
    (:func:`export_slave`); FMU state if the slave saves its own or ``state`` says its
    registered variables are all of it. ``fmi_version`` "3": the FMI 3.0 edition
    (pythonfmu3, named after the class with "3" appended) of a slave written on
    fmu_common.slave.GuardedSlave. Return the FMU's path."""
    fmi_version = str(fmi_version)
    if fmi_version not in ("2", "3"):
        raise ExportError(f"--fmi-version {fmi_version}: 2 or 3")
    script = Path(script)
    project_files = _flattened(script, tuple(Path(p) for p in project_files))
    slave = inspect_slave(script, project_files, class_name)
    if fmi_version == "3" and not slave.guarded:
        raise ExportError(f"{script}: --fmi-version 3 needs a slave written on "
                          "fmu_common.slave.GuardedSlave (its helpers register the variables "
                          f"in either FMI version); {slave.name} registers pythonfmu's own "
                          "FMI 2.0 variables: export it as FMI 2.0 (docs/exporting.md)")
    with tempfile.TemporaryDirectory(prefix="auv_fmi_export_") as folder:
        work = Path(folder)
        if slave.guarded:  # a GuardedSlave: built as the project's own FMUs are
            common = () if COMMON.resolve() in {p.resolve() for p in project_files} \
                else (COMMON,)
            spec = FmuSpec(slave.model_name + ("3" if fmi_version == "3" else ""), script,
                           (*project_files, *common), fmi_version=fmi_version)
        else:
            source = work / "source"
            source.mkdir()
            module = shutil.copy2(script, source / f"{script.stem}.py")
            wrapper = guard_script(slave, script.stem, source)
            spec = FmuSpec(slave.model_name, wrapper, (Path(module), *project_files, COMMON))
        bridge = compile_bridge(work, fmi_version)
        # a user's descriptions need not end in the project's units in brackets
        return export_slave(spec, Path(out), bridge, work / "build",
                            state=slave.own_state or state, osp=osp, units=slave.guarded)
