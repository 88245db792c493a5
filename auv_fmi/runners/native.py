"""Run an FMU in a native FMI 2.0 host without Python (``auv_fmi/runners/fmi2_host.c``), started
with a minimal environment: what the FMU Compliance Checker, OMSimulator or ecos give it.

``auv-fmi check-native FMU`` uses it to show that an FMU loads, runs and exits cleanly
where it is going to be used, with only the ``AUV_FMI_*`` variables of docs/importing.md
passed through; the test suite runs it for every FMU, also under valgrind.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from fmpy import extract, read_model_description

SOURCE = Path(__file__).with_name("fmi2_host.c")

#: Variables a native host passes on to the FMUs (python_host.c reads them).
PASSED_THROUGH = ("AUV_FMI_LIBPYTHON", "AUV_FMI_PYTHONHOME", "AUV_FMI_SITE_PACKAGES")


class NativeHostError(RuntimeError):
    """The native host cannot be built or the FMU cannot be prepared for it."""


#: the win64 host's cross-compiler and its Debian package
WIN64_COMPILER, WIN64_PACKAGE = "x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64"


def compile_host(target: Path, win64: bool = False) -> Path:
    """Compile the host against the FMI 2.0 headers that fmpy ships: for this machine,
    or with ``win64`` for Windows x86_64 (mingw-w64; ``target`` gets no suffix added),
    to run under wine64 (:func:`wine_command`)."""
    import fmpy

    if win64:
        compiler = shutil.which(WIN64_COMPILER)
        if compiler is None:
            raise NativeHostError(f"no {WIN64_COMPILER} (Debian package {WIN64_PACKAGE}) "
                                  "to build the win64 host")
        libraries = ["-static-libgcc", "-lm"]
    else:
        compiler = shutil.which("cc") or shutil.which("gcc")
        if compiler is None:
            raise NativeHostError("no C compiler (cc or gcc) on PATH to build the native host")
        libraries = ["-ldl", "-lm"]
    include = Path(fmpy.__file__).parent / "c-code"
    done = subprocess.run([compiler, "-O1", "-g", "-Wall", "-Werror", f"-I{include}", "-o",
                           str(target), str(SOURCE), *libraries],
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise NativeHostError(f"cannot compile {SOURCE}:\n{done.stderr}")
    return target


def wine_command() -> list[str] | None:
    """How to start a win64 program here: wine64 (Debian package wine64; its binary is
    /usr/lib/wine/wine64 when not on the PATH), else None."""
    for candidate in (shutil.which("wine64"), "/usr/lib/wine/wine64", shutil.which("wine")):
        if candidate and Path(candidate).is_file():
            return [candidate]
    return None


def wine_path(path: Path) -> str:
    """``path`` as a win64 program under wine sees it (drive Z: is the root)."""
    return "Z:" + str(path.resolve())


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


def check_native(fmu: Path, steps: int = 1000, step: float = 0.01, instances: int = 2,
                 timeout: float = 600) -> subprocess.CompletedProcess:
    """Unzip ``fmu``, then instantiate, initialise, step, terminate and free it in the
    native host with a minimal environment (the AUV_FMI_* variables of this process
    passed through); the host's exit code, output and the FMU's log."""
    if not fmu.is_file():
        raise NativeHostError(f"{fmu}: no such FMU")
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
