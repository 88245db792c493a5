"""The C FMUs' binaries for the other platforms (auv_fmi.build.CROSS_TARGETS): each C FMU
carries a win64 (FMI 3.0: x86_64-windows) DLL built from its own sources, exporting the
FMI functions its linux64 binary exports and needing only Windows' own DLLs; each FMI 2.0
one, stepped under wine64 by the win64 build of the native host, gives the outputs of its
linux64 binary; without the cross-compiler the build says so once and makes the linux64
binary alone."""

from __future__ import annotations

import logging
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from auv_fmi import build
from auv_fmi.build import C_FMUS, CROSS_TARGETS, build_c_fmu, fmi_version, have_c_toolchain

pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="no C compiler (gcc, cmake)")
WINDOWS = CROSS_TARGETS[0]
OBJDUMP = "x86_64-w64-mingw32-objdump"
#: what a DLL built by mingw-w64 with -static-libgcc may import: Windows itself
SYSTEM_DLLS = {"KERNEL32.dll", "msvcrt.dll"}


def needs_mingw() -> None:
    if shutil.which(WINDOWS.compiler) is None or shutil.which(OBJDUMP) is None:
        pytest.skip(f"{WINDOWS.compiler} is missing (Debian package {WINDOWS.package})")


def exports(text: str) -> set[str]:
    return set(re.findall(r"\b(fmi[23][A-Za-z]+)\b", text))


@pytest.mark.parametrize("identifier", list(C_FMUS))
def test_each_c_fmu_has_a_windows_dll_with_the_linux_binarys_functions(fmu_dir, tmp_path,
                                                                         identifier):
    needs_mingw()
    fmi3 = fmi_version(C_FMUS[identifier]).startswith("3")
    linux, windows = ("x86_64-linux", WINDOWS.fmi3) if fmi3 else ("linux64", WINDOWS.fmi2)
    with zipfile.ZipFile(fmu_dir / f"{identifier}.fmu") as archive:
        names = archive.namelist()
        so = tmp_path / f"{identifier}.so"
        so.write_bytes(archive.read(f"binaries/{linux}/{identifier}.so"))
        dll = tmp_path / f"{identifier}.dll"
        dll.write_bytes(archive.read(f"binaries/{windows}/{identifier}.dll"))
    assert any(n.startswith("sources/") and n.endswith(".c") for n in names)  # still there
    assert dll.read_bytes()[:2] == b"MZ"
    described = subprocess.run([OBJDUMP, "-p", str(dll)], capture_output=True, text=True,
                               check=True).stdout
    assert "file format pei-x86-64" in subprocess.run(
        [OBJDUMP, "-f", str(dll)], capture_output=True, text=True, check=True).stdout
    table = described[described.index("[Ordinal/Name Pointer] Table"):]
    ours = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True,
                          text=True, check=True).stdout
    assert exports(table) == exports(ours) and len(exports(ours)) > 20, identifier
    assert set(re.findall(r"DLL Name: (\S+)", described)) <= SYSTEM_DLLS


def test_without_the_cross_compiler_the_build_says_so_once(tmp_path, monkeypatch, caplog):
    which = shutil.which
    monkeypatch.setattr(shutil, "which",
                        lambda name: None if name == WINDOWS.compiler else which(name))
    monkeypatch.setattr(build, "_said_missing", set())
    with caplog.at_level(logging.WARNING, logger="auv_fmi.build"):
        for identifier in ("HelixReferenceC", "AUVPlantC3"):
            fmu = build_c_fmu(identifier, C_FMUS[identifier], tmp_path)
            names = zipfile.ZipFile(fmu).namelist()
            assert not any("windows" in n or "win64" in n for n in names), names
    said = [r.getMessage() for r in caplog.records]
    assert said.count(f"no {WINDOWS.compiler} (Debian package {WINDOWS.package}): the C "
                      "FMUs get no win64 binaries") == 1, said


def printed_outputs(stdout: str) -> dict[str, dict[int, float]]:
    """``fmi2_host --print``'s outputs: {identifier: {value reference: value}}."""
    return {m.group(1): {int(vr): float(v) for vr, v in re.findall(r"(\d+)=(\S+)", m.group(2))}
            for m in re.finditer(r"^fmi2_host: (\S+) outputs:(.*)$", stdout, re.MULTILINE)}


@pytest.fixture(scope="module")
def hosts(tmp_path_factory) -> tuple[Path, Path, dict[str, str]]:
    """The native host for linux64 and for win64, and the environment of wine."""
    from auv_fmi.runners.native import compile_host

    needs_mingw()
    if wine_command() is None:
        pytest.skip("wine64 is missing (Debian package wine64)")
    folder = tmp_path_factory.mktemp("hosts")
    env = {**os.environ, "WINEPREFIX": str(folder / "wineprefix"), "WINEDEBUG": "-all"}
    return (compile_host(folder / "fmi2_host"),
            compile_host(folder / "fmi2_host.exe", win64=True), env)


def wine_command():
    from auv_fmi.runners.native import wine_command as command

    return command()


FMI2_C_FMUS = [name for name, source in C_FMUS.items() if fmi_version(source) == "2.0"]


@pytest.mark.parametrize("identifier", FMI2_C_FMUS)
def test_the_win64_binary_under_wine_gives_the_outputs_of_the_linux64_one(
        fmu_dir, hosts, tmp_path, identifier, capsys):
    """The paper's ports at rest (tests/test_native_host.py's inputs), two instances,
    1000 steps of 0.01 s in each host; every output of the first instance after the last
    step within 1e-9 (positions in m, thrusts in N: the bounds are 1e-9 m and 1e-6 N)."""
    from fmpy import extract

    from auv_fmi.runners.native import fmu_args, minimal_environment, wine_path
    from tests.test_native_host import PAPER_INPUTS

    linux_host, win64_host, env = hosts
    folder = Path(extract(str(fmu_dir / f"{identifier}.fmu"), str(tmp_path / identifier)))
    args = ["--steps", "1000", "--print", *fmu_args(folder, PAPER_INPUTS)]
    linux = subprocess.run([str(linux_host), *args], capture_output=True, text=True,
                           env=minimal_environment(tmp_path), timeout=300)
    windows = subprocess.run([*wine_command(), str(win64_host),
                              *[wine_path(folder) if a == str(folder) else a for a in args]],
                             capture_output=True, text=True, env=env, timeout=300)
    assert linux.returncode == 0, linux.stderr[-2000:]
    assert windows.returncode == 0 and ": ok" in windows.stdout, windows.stderr[-2000:]
    ours, theirs = printed_outputs(linux.stdout)[identifier], \
        printed_outputs(windows.stdout)[identifier]
    assert set(ours) == set(theirs) and ours
    worst = max(abs(ours[vr] - theirs[vr]) for vr in ours)
    with capsys.disabled():
        print(f"\n{identifier} win64 under wine64 against linux64: {len(ours)} outputs, "
              f"{sum(ours[vr] == theirs[vr] for vr in ours)} bit for bit, largest "
              f"difference {worst:.3g}")
    assert worst <= 1e-9
