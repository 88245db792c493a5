"""The C FMUs' binaries for the other platforms (auv_fmi.build.CROSS_TARGETS): each C FMU
carries a win64 (FMI 3.0: x86_64-windows) DLL built from its own sources, exporting the
FMI functions its linux64 binary exports and needing only Windows' own DLLs; without the
cross-compiler the build says so once and makes the linux64 binary alone."""

from __future__ import annotations

import logging
import re
import shutil
import subprocess
import zipfile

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
