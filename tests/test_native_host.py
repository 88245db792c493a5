"""Every FMU in a native FMI host without Python (auv_fmi/runners/fmi2_host.c), started with a
minimal environment: no LD_PRELOAD, PYTHONHOME or PYTHONPATH. The pythonfmu FMUs start the
Python they were built with (fmu_common/python_host.c) and exit cleanly, also under
valgrind; what is missing on another machine is reported at instantiation, naming the
variable to set."""

from __future__ import annotations

import shutil
import site
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
from fmpy import extract

from auv_fmi.packaging.build import (
    C_FMUS,
    FMUS,
    PYTHON_HOST_CONFIG,
    c_fmu_version,
    have_c_toolchain,
)
from auv_fmi.runners.native import compile_host, minimal_environment
from auv_fmi.runners.native import fmu_args as host_args
from tests.fmu_tools import (
    VALGRIND,
    auv_fmi,
    invalid_accesses,
    once_per_session,
    run_host,
    summary_line,
)

if not sys.platform.startswith("linux"):
    pytest.skip("the status bridge and this host are for Linux", allow_module_level=True)
if shutil.which("cc") is None and shutil.which("gcc") is None:
    pytest.skip("no C compiler: the FMUs have no status bridge", allow_module_level=True)

#: every FMI 2.0 FMU that auv-fmi build makes (the host is an FMI 2.0 host)
NAMES = [spec.identifier for spec in FMUS] + ([name for name in C_FMUS
                                               if c_fmu_version(name) == "2.0"]
                                              if have_c_toolchain() else [])
PYTHON_FMUS = [spec.identifier for spec in FMUS]
#: steps per instance where Python runs each step (under valgrind, about 50 times
#: slower): with the host's constant inputs, 100 steps (1 s) take the same paths as 1000
#: (the first sample and the steady steps after it); the C FMUs run 1000
PYTHON_STEPS = ["--steps", "100"]

#: The paper's ports: a vehicle at rest at the origin, the helix reference at t = 0, and
#: a constant thrust for the plants.
PAPER_INPUTS = {
    "tau_u": 100.0, "tau_r": 5.0, "tau_w": 20.0, "ext_u": 0.0, "ext_v": 0.0, "ext_r": 0.0,
    "ext_w": 0.0, "x": 0.0, "y": 0.0, "z": 0.0, "psi": 0.0, "u": 0.0, "v": 0.0, "r": 0.0,
    "w": 0.0, "x_d": 15.0, "y_d": 5.0, "z_d": 2.0, "dx_d": 0.0, "dy_d": 0.5, "dz_d": 0.1,
    "ddx_d": -0.025, "ddy_d": 0.0, "ddz_d": 0.0, "dddx_d": 0.0, "dddy_d": -0.00125,
    "dddz_d": 0.0,
}


@pytest.fixture(scope="module")
def host(tmp_path_factory) -> Path:
    return compile_host(tmp_path_factory.mktemp("host") / "fmi2_host")


@pytest.fixture(scope="module")
def unzipped(fmu_dir, tmp_path_factory) -> dict[str, Path]:
    """Every built FMU, unzipped once."""
    folder = tmp_path_factory.mktemp("unzipped")
    return {name: Path(extract(str(fmu_dir / f"{name}.fmu"), str(folder / name)))
            for name in NAMES}


def fmu_args(folder: Path) -> list[str]:
    return host_args(folder, PAPER_INPUTS)


def twenty_runs(host: Path, args: list[str], folder: Path) -> list[dict]:
    """Start, step and exit twenty times: the exit path (the interpreter's, the FMU's
    threads) is what can fail now and then, not the steps (100 per instance)."""
    codes = [run_host(host, ["--steps", "100", *args], minimal_environment(folder))
             for _ in range(20)]
    return [{"returncode": d.returncode, "stdout": d.stdout, "stderr": d.stderr[-2000:]}
            for d in codes]


def assert_clean(runs: list[dict], what: str, capsys) -> None:
    clean = [run for run in runs if run["returncode"] == 0 and ": ok" in run["stdout"]]
    with capsys.disabled():
        print(f"\n{what}: {len(clean)} of 20 clean exits, 2 instances x 100 steps each")
    assert len(clean) == 20, [(run["returncode"], run["stderr"]) for run in runs
                              if run not in clean]


@pytest.mark.parametrize("identifier", [name for name in NAMES if name not in PYTHON_FMUS]
                         + ["ARCController"])
def test_twenty_clean_runs_in_a_minimal_environment(host, unzipped, identifier, tmp_path,
                                                    capsys):
    """Each C FMU alone, and ARCController (the FMU other tools import) alone."""
    assert_clean(twenty_runs(host, fmu_args(unzipped[identifier]), tmp_path), identifier,
                 capsys)


@pytest.fixture(scope="module")
def twenty_runs_of_every_pythonfmu_fmu(host, unzipped, tmp_path_factory) -> list[dict]:
    """Twenty runs of one host with every pythonfmu FMU (one Python for all), once per
    session."""
    args = [arg for name in PYTHON_FMUS for arg in fmu_args(unzipped[name])]
    return once_per_session(tmp_path_factory, "twenty_pythonfmu_runs", lambda: twenty_runs(
        host, args, tmp_path_factory.mktemp("twenty")))


@pytest.mark.parametrize("identifier", PYTHON_FMUS)
def test_twenty_clean_runs_of_a_pythonfmu_fmu_beside_the_others(
        twenty_runs_of_every_pythonfmu_fmu, identifier, capsys):
    runs = twenty_runs_of_every_pythonfmu_fmu
    assert [line for run in runs for line in run["stderr"].splitlines()
            if line.startswith("fmi2_host:") and identifier in line] == []
    assert_clean(runs, f"{identifier} with the other pythonfmu FMUs", capsys)


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
@pytest.mark.parametrize("identifier", [name for name in NAMES if name not in PYTHON_FMUS])
def test_valgrind_finds_no_invalid_access(host, unzipped, identifier, tmp_path, capsys):
    done = run_host(host, fmu_args(unzipped[identifier]), minimal_environment(tmp_path),
                    valgrind=True)
    with capsys.disabled():
        print(f"\n{identifier} under valgrind: {summary_line(done.stderr)}; "
              f"{len(invalid_accesses(done.stderr))} invalid read/write/free")
    assert done.returncode == 0 and ": ok" in done.stdout, done.stderr[-4000:]
    assert invalid_accesses(done.stderr) == [], done.stderr[-6000:]


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
def test_valgrind_finds_no_invalid_access_in_any_pythonfmu_fmu(host, unzipped, tmp_path,
                                                               capsys):
    """Every pythonfmu FMU in one host under valgrind (Python under valgrind is about 50
    times slower; it starts once here, not once per FMU), with a second copy of
    ARCController (two libraries of one FMU), in two cycles of load, 100 steps and
    unload, the instances of the last cycle left alive at exit. Valgrind cannot tell one
    FMU's Python from another's; the host names an FMU whose call fails."""
    copy = tmp_path / "copy"
    shutil.copytree(unzipped["ARCController"], copy)
    args = ["--cycles", "2", "--no-free", *PYTHON_STEPS, *fmu_args(copy),
            *(arg for name in PYTHON_FMUS for arg in fmu_args(unzipped[name]))]
    done = run_host(host, args, minimal_environment(tmp_path), valgrind=True)
    with capsys.disabled():
        print(f"\n{', '.join(PYTHON_FMUS)} and a copy of ARCController, two cycles, left "
              f"alive, under valgrind: {summary_line(done.stderr)}; "
              f"{len(invalid_accesses(done.stderr))} invalid read/write/free")
    assert done.returncode == 0, done.stderr[-4000:]
    assert f"{len(PYTHON_FMUS) + 1} FMU(s), 2 instance(s) each, 100 steps, 2 cycle(s), " \
        "exit without freeing: ok" in done.stdout, done.stdout
    assert invalid_accesses(done.stderr) == [], done.stderr[-6000:]


def paper_fmus(unzipped) -> list[str]:
    return [*fmu_args(unzipped["ARCController"]), *fmu_args(unzipped["AUVPlant"]),
            *fmu_args(unzipped["HelixReference"])]


@pytest.mark.parametrize("case", ["exit without freeing", "three FMUs", "same FMU twice",
                                  "two copies of one FMU", "unload and load again"])
def test_exit_is_clean_in_every_way_a_host_leaves(host, unzipped, case, tmp_path):
    """Five times each, 100 steps per instance (the exit is what is checked)."""
    controller = fmu_args(unzipped["ARCController"])
    if case == "exit without freeing":
        args = ["--no-free", *paper_fmus(unzipped)]
    elif case == "three FMUs":
        args = paper_fmus(unzipped)
    elif case == "same FMU twice":  # one library, loaded twice: dlopen gives the same one
        args = [*controller, *controller]
    elif case == "two copies of one FMU":  # two unzipped copies: two libraries
        copy = tmp_path / "copy"
        shutil.copytree(unzipped["ARCController"], copy)
        args = [*controller, *fmu_args(copy)]
    else:
        args = ["--cycles", "3", *paper_fmus(unzipped)]
    for _ in range(5):
        done = run_host(host, [*PYTHON_STEPS, *args], minimal_environment(tmp_path))
        assert done.returncode == 0 and ": ok" in done.stdout, done.stderr[-4000:]


# -- another machine: what is missing is named, with the variable to set --

def moved(unzipped, identifier: str, folder: Path) -> Path:
    """A copy of the FMU whose recorded Python is somewhere that does not exist."""
    copy = folder / identifier
    shutil.copytree(unzipped[identifier], copy)
    (copy / "resources" / PYTHON_HOST_CONFIG).write_text(
        "version=3.11\nlibpython=/gone/lib/libpython.so\nhome=/gone\n"
        "sitepackages=/gone/site-packages\nrequires=numpy\n")
    return copy


def this_python() -> dict[str, str]:
    """The AUV_FMI_* values that point at this environment's Python."""
    return {"AUV_FMI_LIBPYTHON": str(Path(sysconfig.get_config_var("LIBDIR")) /
                                     sysconfig.get_config_var("INSTSONAME")),
            "AUV_FMI_PYTHONHOME": sys.base_prefix,
            "AUV_FMI_SITE_PACKAGES": ":".join(site.getsitepackages())}


def test_a_missing_libpython_is_named_with_its_variable(host, unzipped, tmp_path):
    env = minimal_environment(tmp_path, AUV_FMI_LIBPYTHON="/nowhere/libpython3.11.so.1.0")
    done = run_host(host, fmu_args(unzipped["AUVPlant"]), env)
    assert done.returncode == 1
    assert "cannot load libpython" in done.stderr
    assert "/nowhere/libpython3.11.so.1.0 (AUV_FMI_LIBPYTHON)" in done.stderr
    assert "Set AUV_FMI_LIBPYTHON" in done.stderr
    assert "fmi2Instantiate of AUVPlant_0 returned NULL" in done.stderr


def test_a_missing_standard_library_is_named_with_its_variable(host, unzipped, tmp_path):
    done = run_host(host, fmu_args(moved(unzipped, "AUVPlant", tmp_path)),
                    minimal_environment(tmp_path,
                                        AUV_FMI_LIBPYTHON=this_python()["AUV_FMI_LIBPYTHON"]))
    assert done.returncode == 1
    version = f"{sys.version_info.major}.{sys.version_info.minor}"
    assert f"looked for /gone/lib/python{version}/os.py" in done.stderr
    assert "recorded at build time" in done.stderr
    assert "Set AUV_FMI_PYTHONHOME" in done.stderr


def test_a_missing_numpy_is_named_with_its_variable(host, unzipped, tmp_path):
    env = minimal_environment(tmp_path, AUV_FMI_SITE_PACKAGES=str(tmp_path / "empty"))
    done = run_host(host, fmu_args(unzipped["ARCController"]), env)
    assert done.returncode == 1
    assert "this FMU needs the Python module numpy" in done.stderr
    assert "No module named 'numpy'" in done.stderr
    assert f"{tmp_path / 'empty'} (missing)" in done.stderr
    assert "Set AUV_FMI_SITE_PACKAGES" in done.stderr


@pytest.mark.parametrize("identifier", PYTHON_FMUS)
def test_on_another_machine_the_variables_are_enough(host, unzipped, identifier, tmp_path):
    args = fmu_args(moved(unzipped, identifier, tmp_path))
    assert run_host(host, args, minimal_environment(tmp_path)).returncode == 1
    done = run_host(host, args, minimal_environment(tmp_path, **this_python()))
    assert done.returncode == 0 and ": ok" in done.stdout, done.stderr[-4000:]


def test_a_host_that_preloads_libpython_still_works(host, unzipped, tmp_path):
    env = minimal_environment(tmp_path, LD_PRELOAD=this_python()["AUV_FMI_LIBPYTHON"])
    done = run_host(host, [*fmu_args(unzipped["ARCController"]),
                           *fmu_args(unzipped["AUVPlant"])], env)
    assert done.returncode == 0 and ": ok" in done.stdout, done.stderr[-4000:]


def test_check_native_command(fmu_dir, tmp_path):
    good = auv_fmi("check-native", str(fmu_dir / "ARCController.fmu"), "--steps", "100",
                   cwd=tmp_path)
    assert good.returncode == 0, good.stderr
    assert "loads, runs and exits cleanly in a native host" in good.stdout
    missing = auv_fmi("check-native", str(tmp_path / "none.fmu"), cwd=tmp_path)
    assert missing.returncode == 1
    assert f"{tmp_path / 'none.fmu'}: no such FMU" in missing.stderr


@pytest.mark.parametrize("identifier", ["ARCController3", "ARCControllerC3"])
def test_check_native_runs_an_fmi3_fmu_in_the_plain_c_loop(fmu_dir, tmp_path, identifier):
    """FMI 3.0 FMUs (the pythonfmu3 editions and the C ones) in the loop host, which
    hosts FMI 3.0, instead of failing in the FMI 2.0 host."""
    if identifier.endswith("C3") and not have_c_toolchain():
        pytest.skip("no C compiler and cmake: no C FMUs")
    done = auv_fmi("check-native", str(fmu_dir / f"{identifier}.fmu"), "--steps", "100",
                   cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "loads, runs and exits cleanly in a native host" in done.stdout
    assert "us_per_step" in done.stdout  # the loop host's report


def test_an_fmi3_edition_names_a_missing_libpython_with_its_variable(fmu_dir, tmp_path):
    """The FMI 3.0 bridge reports what python_host.c found through the host's FMI 3.0
    logger, and fmi3InstantiateCoSimulation returns NULL."""
    from auv_fmi.runners.platforms import SOURCE, loop_arguments

    loop = compile_host(tmp_path / "loop_host", source=SOURCE)
    arguments, _ = loop_arguments(fmu_dir / "AUVPlant3.fmu", "linux64", 0.1, tmp_path)
    env = minimal_environment(tmp_path, AUV_FMI_LIBPYTHON="/nowhere/libpython3.11.so.1.0")
    done = subprocess.run([str(loop), *arguments], capture_output=True, text=True,
                          timeout=300, env=env)
    assert done.returncode == 1
    assert "cannot load libpython" in done.stderr
    assert "/nowhere/libpython3.11.so.1.0 (AUV_FMI_LIBPYTHON)" in done.stderr
    assert "did not instantiate" in done.stderr
