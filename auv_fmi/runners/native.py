"""Run an FMU in a native FMI 2.0 host without Python (``auv_fmi/runners/fmi2_host.c``), started
with a minimal environment: what the FMU Compliance Checker, OMSimulator or ecos give it.

``auv-fmi check-native FMU`` uses it to show that an FMU loads, runs and exits cleanly
where it is going to be used, with only the ``AUV_FMI_*`` variables of docs/importing.md
passed through; the test suite runs it for every FMU, also under valgrind. The hosts of
this module and of :mod:`auv_fmi.runners.platforms` are built for the other platforms of
the C FMUs too (:data:`HOST_PLATFORMS`) and started there under :func:`emulator`.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

from fmpy import extract, read_model_description

from auv_fmi.packaging.build import CROSS_TARGETS, LINUX64, CrossTarget

SOURCE = Path(__file__).with_name("fmi2_host.c")

#: Variables a native host passes on to the FMUs (python_host.c reads them).
PASSED_THROUGH = ("AUV_FMI_LIBPYTHON", "AUV_FMI_PYTHONHOME", "AUV_FMI_SITE_PACKAGES")


class NativeHostError(RuntimeError):
    """The native host cannot be built or the FMU cannot be prepared for it."""


@dataclass(frozen=True)
class HostPlatform:
    """A platform the native hosts are built for: its build target (compiler, Debian
    package, the FMUs' binaries folders: auv_fmi.packaging.build's), the libraries to link, what
    starts what it builds here."""

    target: CrossTarget
    libraries: tuple[str, ...]
    emulator: str | None = None  # the program that runs it here, and its Debian package
    emulator_package: str | None = None

    @property
    def native(self) -> bool:
        """This machine's platform (no emulator, this machine's cc)."""
        return self.target is LINUX64


_TARGETS = {target.fmi2: target for target in CROSS_TARGETS}
#: linux64 natively; win64 by mingw-w64 under wine64; ARM Linux by the aarch64 GNU
#: cross-compiler under qemu-user (its loader and libc from the cross-compiler's sysroot)
HOST_PLATFORMS = {
    "linux64": HostPlatform(LINUX64, ("-ldl", "-lm")),
    "win64": HostPlatform(_TARGETS["win64"], ("-static-libgcc", "-lm"), emulator="wine64",
                          emulator_package="wine64"),
    "aarch64-linux": HostPlatform(_TARGETS["aarch64-linux"], ("-ldl", "-lm"),
                                  emulator="qemu-aarch64", emulator_package="qemu-user"),
}
AARCH64_SYSROOT = Path("/usr/aarch64-linux-gnu")


def compile_host(target: Path, platform: str = "linux64", source: Path = SOURCE,
                 flags: tuple[str, ...] = ("-O1", "-g")) -> Path:
    """Compile ``source`` (default: the FMI 2.0 host) against the FMI headers that fmpy
    ships into ``target``, for ``platform`` (:data:`HOST_PLATFORMS`; ``target`` gets no
    suffix added); what it builds for another platform runs under :func:`emulator`."""
    import fmpy

    host = HOST_PLATFORMS[platform]
    compiler = shutil.which(host.target.compiler) or (shutil.which("gcc") if host.native
                                                      else None)
    if compiler is None:
        raise NativeHostError(
            "no C compiler (cc or gcc) on PATH to build the native host" if host.native else
            f"no {host.target.compiler} (Debian package {host.target.package}) to build "
            f"the {platform} host")
    include = Path(fmpy.__file__).parent / "c-code"
    done = subprocess.run([compiler, *flags, "-Wall", "-Werror", f"-I{include}",
                           f"-I{source.parent}", "-o", str(target), str(source),
                           *host.libraries],
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise NativeHostError(f"cannot compile {source} for {platform}:\n{done.stderr}")
    return target


def emulator(platform: str) -> list[str] | None:
    """How to start a program built for ``platform`` here: nothing for linux64, wine64
    for win64 (Debian's wine64 keeps it in /usr/lib/wine when it is not on the PATH),
    qemu-aarch64 with the cross-compiler's sysroot for aarch64-linux; None if that is
    not installed."""
    if platform == "linux64":
        return []
    if platform == "win64":
        for candidate in (shutil.which("wine64"), "/usr/lib/wine/wine64", shutil.which("wine")):
            if candidate and Path(candidate).is_file():
                return [candidate]
        return None
    qemu = shutil.which("qemu-aarch64")
    if qemu is None or not AARCH64_SYSROOT.is_dir():
        return None
    return [qemu, "-L", str(AARCH64_SYSROOT)]


def missing_tools(platform: str) -> str | None:
    """What is missing here to build and run the host for ``platform``, as one line
    naming the Debian packages; None if nothing is."""
    host = HOST_PLATFORMS[platform]
    missing = [f"{host.target.compiler} (Debian package {host.target.package})"] \
        if not host.native and shutil.which(host.target.compiler) is None else []
    if emulator(platform) is None:
        missing.append(f"{host.emulator} (Debian package {host.emulator_package})")
    return " and ".join(missing) + f" missing for {platform}" if missing else None


def host_path(platform: str, path: Path) -> str:
    """``path`` as the host for ``platform`` sees it (under wine, drive Z: is the root)."""
    return "Z:" + str(path.resolve()) if platform == "win64" else str(path)


def fmu_args(folder: Path, inputs: dict[str, float] | None = None) -> list[str]:
    """``--fmu DIR IDENTIFIER GUID --in VR=VALUE,... --out VR,...`` for the unzipped FMU
    in ``folder``: each Real input at ``inputs[name]`` (default: its start value, else 0)
    and every Real output read back."""
    description = read_model_description(str(folder))
    if description.coSimulation is None:
        raise NativeHostError(f"{folder}: the FMU has no co-simulation interface")
    real = [v for v in description.modelVariables if v.type == "Real"]
    values = {v.name: float(v.start) if v.start is not None else 0.0 for v in real}
    values.update(inputs or {})
    ins = [f"{v.valueReference}={values[v.name]!r}" for v in real if v.causality == "input"]
    outs = [str(v.valueReference) for v in real if v.causality == "output"]
    args = ["--fmu", str(folder), description.coSimulation.modelIdentifier,
            description.guid]
    return [*args, *(["--in", ",".join(ins)] if ins else []),
            *(["--out", ",".join(outs)] if outs else [])]


def minimal_environment(home: Path, **extra: str) -> dict[str, str]:
    """What ``env -i PATH=/usr/bin:/bin HOME=...`` gives, plus ``extra``."""
    return {"PATH": "/usr/bin:/bin", "HOME": str(home), **extra}


def plain_pythonfmu(fmu: Path) -> bool:
    """True if ``fmu`` is a pythonfmu FMU without this project's launcher (its
    resources have pythonfmu's slavemodule.txt but no python_host.cfg): its binary needs
    a Python the host has loaded already (``auv-fmi export`` packages it with one)."""
    try:
        with zipfile.ZipFile(fmu) as archive:
            names = set(archive.namelist())
    except (OSError, zipfile.BadZipFile):
        return False
    return "resources/slavemodule.txt" in names and \
        "resources/python_host.cfg" not in names


def _fmi_version(fmu: Path) -> str | None:
    """The fmiVersion of ``fmu``'s description, None if it cannot be read."""
    try:
        return read_model_description(str(fmu), validate=False).fmiVersion
    except Exception:
        return None


def _check_native3(fmu: Path, steps: int, step: float, timeout: float
                   ) -> subprocess.CompletedProcess:
    """check_native for an FMI 3.0 FMU: the plain C loop of auv_fmi/runners/loop_host.c
    (an FMI 2.0 and 3.0 host: instantiate, initialise, ``steps`` steps at the FMU's
    DefaultExperiment step, inputs at their starts, terminate, free, exit), one instance,
    the same minimal environment."""
    from auv_fmi.runners.platforms import SOURCE, loop_arguments

    with tempfile.TemporaryDirectory(prefix="auv_fmi_native_") as folder:
        work = Path(folder)
        host = compile_host(work / "loop_host", source=SOURCE)
        arguments, _ = loop_arguments(fmu, "linux64", steps * step, work)
        extra = {name: os.environ[name] for name in PASSED_THROUGH if name in os.environ}
        return subprocess.run([str(host), *arguments], env=minimal_environment(work, **extra),
                              capture_output=True, text=True, timeout=timeout)


def check_native(fmu: Path, steps: int = 1000, step: float = 0.01, instances: int = 2,
                 timeout: float = 600) -> subprocess.CompletedProcess:
    """Unzip ``fmu``, then instantiate, initialise, step, terminate and free it in the
    native host with a minimal environment (the AUV_FMI_* variables of this process
    passed through); the host's exit code, output and the FMU's log. An FMI 3.0 FMU runs
    in the plain C loop instead (:func:`_check_native3`: one instance)."""
    if not fmu.is_file():
        raise NativeHostError(f"{fmu}: no such FMU")
    if _fmi_version(fmu) == "3.0":
        return _check_native3(fmu, steps, step, timeout)
    with tempfile.TemporaryDirectory(prefix="auv_fmi_native_") as folder:
        work = Path(folder)
        host = compile_host(work / "fmi2_host")
        try:
            unzipped = Path(extract(str(fmu), str(work / "fmu")))
            args = fmu_args(unzipped)
        except NativeHostError:
            raise
        except Exception as error:
            raise NativeHostError(f"{fmu}: not a readable FMU ({error})") from None
        extra = {name: os.environ[name] for name in PASSED_THROUGH if name in os.environ}
        return subprocess.run(
            [str(host), "--steps", str(steps), "--step", repr(step), "--instances",
             str(instances), *args], env=minimal_environment(work, **extra),
            capture_output=True, text=True, timeout=timeout)
