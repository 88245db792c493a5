"""The C FMUs' binaries for the other platforms (auv_fmi.packaging.build.CROSS_TARGETS),
checked where they run. Each C FMU, in both FMI editions, carries a win64 (FMI 3.0:
x86_64-windows) DLL and an aarch64-linux shared library built from its own sources,
exporting the FMI functions its linux64 binary exports and needing nothing but the platform's own
libraries. Each is stepped on its platform, under wine64 and qemu-user: every FMI 2.0 C
FMU alone in the native host (fmi2_host.c) built for that platform, and the paper's and
the realistic loop's native systems, FMI 2.0 and 3.0, in the plain C loop (loop_host.c)
built for it, against the linux64 binaries: positions within 1e-9 m, thrusts within
1e-6 N. Without a cross-compiler the build says so once and makes the others.

Where a tool is missing, the tests skip with one line naming its Debian package; with
AUV_FMI_REQUIRE_PLATFORMS=1 (.ci/run sets it) they fail instead, so that CI cannot skip
them.
"""

from __future__ import annotations

import logging
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from auv_fmi.packaging import build
from auv_fmi.packaging.build import (
    C_FMUS,
    CROSS_TARGETS,
    build_c_fmu,
    c_fmu_version,
    have_c_toolchain,
    with_fmi3_editions,
)
from auv_fmi.runners.native import NativeHostError, missing_tools
from auv_fmi.runners.platforms import POSITIONS, THRUSTS, compare, run_alone, run_loop
from tests.fmu_tools import auv_fmi

pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="no C compiler (gcc, cmake)")
ROOT = Path(__file__).resolve().parent.parent
OTHERS = ("win64", "aarch64-linux")
TARGET = {t.fmi2: t for t in CROSS_TARGETS}
#: the binutils of each platform, from its cross-compiler's packages
OBJDUMP = {"win64": "x86_64-w64-mingw32-objdump", "aarch64-linux": "aarch64-linux-gnu-objdump"}
NM = {"aarch64-linux": "aarch64-linux-gnu-nm"}
#: what a DLL built by mingw-w64 with -static-libgcc may import: Windows itself
SYSTEM_DLLS = {"KERNEL32.dll", "msvcrt.dll"}
#: and an aarch64 shared library: glibc's libm and libc
SYSTEM_SOS = {"libm.so.6", "libc.so.6"}


def require(platform: str, run: bool = True) -> None:
    """Skip (fail under AUV_FMI_REQUIRE_PLATFORMS=1) when the cross-compiler of
    ``platform``, or with ``run`` its emulator, is missing here."""
    target = TARGET[platform]
    missing = missing_tools(platform) if run else (
        f"{target.compiler} (Debian package {target.package}) missing for {platform}"
        if shutil.which(target.compiler) is None else None)
    if missing is None and shutil.which(OBJDUMP[platform]) is None:
        missing = f"{OBJDUMP[platform]} (Debian package {target.package}) missing"
    if missing:
        if os.environ.get("AUV_FMI_REQUIRE_PLATFORMS") == "1":
            pytest.fail(f"{missing}, and AUV_FMI_REQUIRE_PLATFORMS=1")
        pytest.skip(missing)


def exports(text: str) -> set[str]:
    return set(re.findall(r"\b(fmi[23][A-Za-z]+)\b", text))


def linux_exports(so: Path, nm: str = "nm") -> set[str]:
    return exports(subprocess.run([nm, "-D", "--defined-only", str(so)], capture_output=True,
                                  text=True, check=True).stdout)


@pytest.mark.parametrize("platform", OTHERS)
@pytest.mark.parametrize("identifier", list(C_FMUS))
def test_each_c_fmu_has_a_binary_with_the_linux64_ones_functions(fmu_dir, tmp_path,
                                                                 identifier, platform):
    require(platform, run=False)
    target = TARGET[platform]
    fmi3 = c_fmu_version(identifier) == "3.0"
    linux, other = ("x86_64-linux", target.fmi3) if fmi3 else ("linux64", target.fmi2)
    with zipfile.ZipFile(fmu_dir / f"{identifier}.fmu") as archive:
        names = archive.namelist()
        so = tmp_path / f"{identifier}.so"
        so.write_bytes(archive.read(f"binaries/{linux}/{identifier}.so"))
        binary = tmp_path / other / f"{identifier}{target.suffix}"
        binary.parent.mkdir()
        binary.write_bytes(archive.read(f"binaries/{other}/{identifier}{target.suffix}"))
    assert any(n.startswith("sources/") and n.endswith(".c") for n in names)  # still there
    ours = linux_exports(so)
    assert len(ours) > 20, identifier
    described = subprocess.run([OBJDUMP[platform], "-p", str(binary)], capture_output=True,
                               text=True, check=True).stdout
    header = subprocess.run([OBJDUMP[platform], "-f", str(binary)], capture_output=True,
                            text=True, check=True).stdout
    if platform == "win64":
        assert binary.read_bytes()[:2] == b"MZ" and "file format pei-x86-64" in header
        table = described[described.index("[Ordinal/Name Pointer] Table"):]
        assert exports(table) == ours
        assert set(re.findall(r"DLL Name: (\S+)", described)) <= SYSTEM_DLLS
    else:
        assert "file format elf64-littleaarch64" in header and "architecture: aarch64" in header
        assert linux_exports(binary, NM[platform]) == ours
        assert set(re.findall(r"NEEDED\s+(\S+)", described)) <= SYSTEM_SOS


@pytest.mark.parametrize("target", CROSS_TARGETS, ids=lambda t: t.fmi2)
def test_without_a_cross_compiler_the_build_says_so_once(tmp_path, monkeypatch, caplog,
                                                         target):
    which = shutil.which
    monkeypatch.setattr(shutil, "which",
                        lambda name: None if name == target.compiler else which(name))
    monkeypatch.setattr(build, "_said_missing", set())
    with caplog.at_level(logging.WARNING, logger="auv_fmi.packaging.build"):
        for identifier in ("HelixReferenceC", "HelixReferenceC3"):
            names = zipfile.ZipFile(build_c_fmu(identifier, C_FMUS[identifier],
                                                tmp_path)).namelist()
            assert not any(f"/{target.fmi2}/" in n or f"/{target.fmi3}/" in n
                           for n in names), names
            assert any(n.startswith("binaries/") for n in names)  # the others are built
    said = [r.getMessage() for r in caplog.records]
    assert said.count(f"no {target.compiler} (Debian package {target.package}): the C "
                      f"FMUs get no {target.fmi2} binaries") == 1, said


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    """One folder for the hosts."""
    return tmp_path_factory.mktemp("platforms")


@pytest.fixture(scope="module", autouse=True)
def wine_prefix(tmp_path_factory):
    """One wine prefix for the tests of this process (the CLI's children too), made by
    the first wine run, instead of the user's ~/.wine."""
    before = os.environ.get("WINEPREFIX")
    os.environ["WINEPREFIX"] = str(tmp_path_factory.mktemp("wine") / "prefix")
    yield
    if before is None:
        del os.environ["WINEPREFIX"]
    else:
        os.environ["WINEPREFIX"] = before


FMI2_C_FMUS = [name for name in C_FMUS if c_fmu_version(name) == "2.0"]


@pytest.mark.parametrize("platform", OTHERS)
@pytest.mark.parametrize("identifier", FMI2_C_FMUS)
def test_alone_in_the_native_host_each_binary_gives_the_outputs_of_the_linux64_one(
        fmu_dir, work, tmp_path, identifier, platform, capsys):
    """The paper's ports at rest (tests/test_native_host.py's inputs), two instances,
    1000 steps of 0.01 s in each host; every output of the first instance after the last
    step within 1e-9 (positions in m, thrusts in N)."""
    from fmpy import extract

    from tests.test_native_host import PAPER_INPUTS

    require(platform)
    folder = Path(extract(str(fmu_dir / f"{identifier}.fmu"), str(tmp_path / identifier)))
    ours = run_alone(folder, "linux64", work, PAPER_INPUTS)
    theirs = run_alone(folder, platform, work, PAPER_INPUTS)
    assert set(ours) == set(theirs) and ours
    worst = max(abs(ours[vr] - theirs[vr]) for vr in ours)
    with capsys.disabled():
        print(f"\n{identifier} {platform} alone against linux64: {len(ours)} outputs, "
              f"{sum(ours[vr] == theirs[vr] for vr in ours)} bit for bit, largest "
              f"difference {worst:.3g}")
    assert worst <= 1e-9


def realistic_fmi3(systems: Path) -> Path:
    """systems/realistic_native.ssd with the FMI 3.0 editions of its seven C FMUs."""
    text = with_fmi3_editions((systems / "realistic_native.ssd").read_text())
    assert text.count('3.fmu"') == 7
    path = systems / "realistic_native_fmi3.ssd"
    path.write_text(text)
    return path


#: system -> horizon [s]: the paper's scenario in full; the realistic one in full in
#: FMI 2.0, 100 s in FMI 3.0 (the same code, checked equal in tests/test_fmi3_editions.py)
SYSTEMS = {"paper_native.ssd": 300.0, "paper_native_fmi3.ssd": 300.0,
           "realistic_native.ssd": 300.0, "realistic_native_fmi3.ssd": 100.0}


@pytest.fixture(scope="module")
def references(work, paper_ssd) -> dict:
    """Each system (beside the FMUs of this checkout) and its linux64 run in the loop
    host, made once."""
    cache: dict = {}

    def reference(system: str):
        if system not in cache:
            path = realistic_fmi3(paper_ssd.parent) if system == "realistic_native_fmi3.ssd" \
                else paper_ssd.parent / system
            cache[system] = path, run_loop(path, "linux64", SYSTEMS[system], work)
        return cache[system]
    return reference


@pytest.mark.parametrize("platform", OTHERS)
@pytest.mark.parametrize("system", list(SYSTEMS))
def test_in_the_closed_loop_each_platform_gives_the_linux64_results(
        fmu_dir, work, references, system, platform, capsys):
    """Every Real output of every component at the end of the run: positions within
    1e-9 m, thrusts within 1e-6 N, every other output within 1e-6 (the estimates sum
    round-off of other libm and FMA contraction, about 1e-10 measured)."""
    require(platform)
    path, reference = references(system)
    comparison = compare(reference, run_loop(path, platform, SYSTEMS[system], work))
    with capsys.disabled():
        print(f"\n{system}, {SYSTEMS[system]:g} s, {comparison.line()}")
    assert comparison.outputs == len(reference.values) > 40
    assert any(n.rpartition(".")[2] in POSITIONS for n in reference.values)
    assert any(n.rpartition(".")[2] in THRUSTS for n in reference.values)
    assert comparison.largest_position <= 1e-9
    assert comparison.largest_thrust <= 1e-6
    assert comparison.largest <= 1e-6


@pytest.mark.parametrize("system", ["paper_native.ssd", "realistic_native.ssd"])
def test_the_loop_host_runs_the_masters_loop(references, system):
    """On linux64 the plain C loop (multi-rate in the realistic system) and our master
    give the same final state, to the bit."""
    from master import simulate

    path, reference = references(system)
    results = simulate(path, stop_time=SYSTEMS[system],
                       record=["plant.x", "plant.y", "plant.z", "plant.psi"])
    for name in ("plant.x", "plant.y", "plant.z", "plant.psi"):
        assert reference.values[name] == float(results[name][-1]), name


def test_check_native_compares_every_platform_and_says_what_is_missing(paper_ssd,
                                                                       monkeypatch):
    require("win64")
    require("aarch64-linux")
    here = paper_ssd.parent.parent
    done = auv_fmi("check-native", "systems/paper_native.ssd", "--platform", "all",
                   "--steps", "2000", cwd=here)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("systems/paper_native.ssd: linux64 loop host, 43 outputs")
    assert [line.split(":")[0] for line in lines[1:]] == ["win64", "aarch64-linux"]
    assert all("positions" in line and "thrusts" in line for line in lines[1:])
    done = auv_fmi("check-native", "fmus/ThrustersC3.fmu", "--platform", "win64", cwd=here)
    assert done.returncode == 0, done.stderr
    assert "win64: 3 outputs, 3 bit for bit" in done.stdout
    done = auv_fmi("check-native", "fmus/AUVPlant.fmu", "--platform", "aarch64-linux",
                   cwd=here)
    assert done.returncode == 1
    assert "AUVPlant.fmu: the FMU has no aarch64-linux binary" in done.stderr
    done = auv_fmi("check-native", "no_such.ssd", "--platform", "win64", cwd=here)
    assert done.returncode == 1 and "no_such.ssd does not exist" in done.stderr
    monkeypatch.setattr(shutil, "which", lambda name: None)
    monkeypatch.setattr("auv_fmi.runners.native.emulator", lambda platform: None)
    said = ("x86_64-w64-mingw32-gcc (Debian package gcc-mingw-w64-x86-64) and wine64 "
            "(Debian package wine64) missing for win64")
    assert missing_tools("win64") == said
    with pytest.raises(NativeHostError, match=re.escape(said)):
        run_loop(paper_ssd.parent / "paper_native.ssd", "win64", 1.0)
