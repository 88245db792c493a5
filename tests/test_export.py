"""``auv-fmi export``: slaves of a user's own (tests/data/export/) packaged as the
project's FMUs are. Each exported FMU passes fmpy validate, runs twenty times clean in the
native host in a minimal environment and under valgrind, and runs in our master, in
libcosim and in fmpy with the same results; FMU state is saved and restored where the
slave supports it; a slave that raises gives fmi2Error with its message and can still be
terminated and freed; a script that cannot be exported is refused with a message that
names the problem; check-native tells a plain pythonfmu FMU's user what fixes it; and the
wave example moves the plant's sway as the wave says, through the co-simulation."""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from auv_fmi.packaging import export as export_module
from auv_fmi.packaging.export import ExportError, compile_bridge, export
from auv_fmi.runners.native import compile_host, minimal_environment
from auv_fmi.runners.native import fmu_args as host_args
from master import simulate
from master.errors import SimulationError
from tests.fmu_tools import VALGRIND, Instance, auv_fmi, invalid_accesses, run_host, system

if not sys.platform.startswith("linux") or shutil.which("cc") is None:
    pytest.skip("auv-fmi export's status bridge and launcher need Linux and a C compiler "
                "(cc)", allow_module_level=True)

DATA = Path(__file__).parent / "data" / "export"
EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
#: FMU -> (script, project files): a plain slave (docs/exporting.md's example); one with
#: numpy, a helper module and its own state; one that raises in do_step; one with every
#: pythonfmu variable type
SLAVES = {"Wave": (EXAMPLES / "wave.py", ()),
          "Smoothed": (DATA / "smoothed.py", (DATA / "lowpass_gain.py",)),
          "Ranged": (DATA / "ranged.py", ()), "EveryType": (DATA / "every_type.py", ())}


@pytest.fixture(scope="module")
def exported(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("exported")
    return {name: export(script, out, files, osp=name == "Wave")
            for name, (script, files) in SLAVES.items()}


def test_each_exported_fmu_is_packaged_as_the_projects_are(exported):
    for name, fmu in exported.items():
        assert validate_fmu(str(fmu)) == [], name
        with zipfile.ZipFile(fmu) as archive:
            files = set(archive.namelist())
        assert {f"binaries/linux64/{name}.so", "binaries/linux64/pythonfmu-export.so",
                "resources/python_host.cfg"} <= files, name  # bridge and launcher
        bundled = [f for f in files if f.startswith("resources/") and f.endswith(".py")]
        assert any(f.startswith(f"resources/{SLAVES[name][0].stem}_") for f in bundled)
    config = zipfile.ZipFile(exported["Smoothed"]).read("resources/python_host.cfg").decode()
    assert "requires=numpy" in config  # the launcher imports what the slave needs
    assert (exported["Wave"].parent / "Wave_OspModelDescription.xml").is_file()  # --osp


@pytest.fixture(scope="module")
def host_and_args(exported, tmp_path_factory):
    """The native host and its arguments for every exported FMU in one process."""
    folder = tmp_path_factory.mktemp("native")
    host = compile_host(folder / "fmi2_host")
    args = []
    for name, fmu in exported.items():
        args += host_args(Path(fmpy.extract(str(fmu), str(folder / name))))
    return host, args, folder


def test_twenty_clean_runs_in_the_native_host_in_a_minimal_environment(host_and_args):
    host, args, folder = host_and_args
    runs = [run_host(host, ["--steps", "100", *args], minimal_environment(folder),
                     timeout=900)
            for _ in range(20)]
    failed = [(r.returncode, r.stderr[-2000:]) for r in runs
              if r.returncode != 0 or f"{len(SLAVES)} FMU(s)" not in r.stdout
              or ": ok" not in r.stdout]
    assert failed == []


@pytest.mark.skipif(VALGRIND is None, reason="valgrind is not installed")
def test_valgrind_finds_no_invalid_access(host_and_args):
    host, args, folder = host_and_args
    done = run_host(host, ["--steps", "20", *args], minimal_environment(folder),
                    valgrind=True, timeout=900)
    assert done.returncode == 0 and f"{len(SLAVES)} FMU(s)" in done.stdout \
        and ": ok" in done.stdout, done.stderr[-4000:]
    assert invalid_accesses(done.stderr) == [], done.stderr[-6000:]


#: what each FMU gives at t = 1 s with its default values (its own equations)
AT_ONE_SECOND = {"Wave": {"ext_v": 20.0 * math.sin(0.5)},
                 "Smoothed": {"y": 1.0 - math.exp(-1.0 / 0.5)},
                 "Ranged": {"y": 1.0}, "EveryType": {"r_out": 2.5, "i_out": 5}}


@pytest.mark.parametrize("name", list(SLAVES))
def test_each_runs_in_our_master_libcosim_and_fmpy_alike(exported, name, tmp_path):
    import auv_fmi
    from auv_fmi.runners.libcosim import run_libcosim

    fmu = exported[name]
    ours = auv_fmi.simulate(str(fmu), stop_time=1.0, step_size=0.01)  # our master
    theirs = fmpy.simulate_fmu(str(fmu), stop_time=1.0, step_size=0.01, output_interval=0.01)
    shutil.copy(fmu, tmp_path / fmu.name)
    ssd = system(tmp_path, "alone", {"c": fmu.name})
    reals = [n for n, value in AT_ONE_SECOND[name].items() if isinstance(value, float)]
    cosim = run_libcosim(ssd, 1.0, 0.01, [f"c.{n}" for n in reals])
    for variable, value in AT_ONE_SECOND[name].items():
        assert ours[variable][-1] == pytest.approx(value, rel=1e-12), variable
        # fmpy adds up its steps, we take them from the nanosecond grid: round-off apart
        assert theirs[variable][-1] == pytest.approx(ours[variable][-1], rel=1e-12), variable
        if variable in reals:
            assert cosim[f"c.{variable}"][-1] == ours[variable][-1], variable
    if name == "EveryType":
        assert bool(ours["b_out"][-1]) is True and ours["s_out"][-1] == "wave-a"


def test_a_slave_that_raises_gives_fmi2error_with_its_message(exported):
    instance = Instance(exported["Ranged"], "ranged")
    try:
        instance.set(gain=12.0)
        assert instance.initialize() == 0
        assert instance.step(0.01) == 3  # fmi2Error, not fmi2Fatal
        message = "\n".join(instance.log.errors())
        assert "Ranged 'ranged': doStep failed with ValueError: gain = 12.0 is out of " \
               "range: it must be below 10" in message
        assert instance.alive
    finally:
        instance.close()  # fmi2Terminate and fmi2FreeInstance on the failed instance
    import auv_fmi

    with pytest.raises(SimulationError, match=re.escape("gain = 12.0 is out of range")):
        auv_fmi.simulate(str(exported["Ranged"]), stop_time=0.1, start_values={"gain": 12.0})


def test_state_is_saved_and_restored_where_the_slave_keeps_it(exported, tmp_path):
    description = read_model_description(str(exported["Smoothed"]))
    assert description.coSimulation.canGetAndSetFMUstate  # it has its own state
    assert not read_model_description(str(exported["Wave"])).coSimulation \
        .canGetAndSetFMUstate  # its registered variables might not be all of it
    declared = export(EXAMPLES / "wave.py", tmp_path, state=True)
    assert read_model_description(str(declared)).coSimulation.canGetAndSetFMUstate
    instance = Instance(exported["Smoothed"], "smoothed")
    try:
        instance.initialize()
        for _ in range(30):
            instance.step(0.01)
        saved, at = instance.slave.getFMUstate(), instance.time
        serialized = instance.slave.serializeFMUstate(saved)
        first = [instance.step(0.01) or instance.get("y")[0] for _ in range(30)]
        for restore in (lambda: instance.slave.setFMUstate(saved), lambda: instance.slave
                        .setFMUstate(instance.slave.deSerializeFMUstate(serialized))):
            restore()
            instance.time = at
            assert [instance.step(0.01) or instance.get("y")[0] for _ in range(30)] == first
        instance.slave.freeFMUstate(saved)
    finally:
        instance.close()


def _script(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


HEAD = "from pythonfmu import Fmi2Causality, Fmi2Slave, Real\n\n"
SLAVE = '''
class {name}(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.y = 0.0
        self.register_variable(Real("{variable}", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        return True
'''


def test_a_script_that_cannot_be_exported_is_refused_naming_why(tmp_path):
    cases = {
        "nothing.py": ("import math\n", "no slave class in it"),
        "broken.py": (HEAD + "import no_such_helper\n",
                      "does not import: ModuleNotFoundError: No module named "
                      "'no_such_helper'"),
        "two.py": (HEAD + SLAVE.format(name="A", variable="y")
                   + SLAVE.format(name="B", variable="y"),
                   r"has several slave classes \(A, B\): choose one with --class NAME"),
        "unreadable.py": (HEAD + SLAVE.format(name="C", variable="z"),
                          "C's variable z cannot be read: AttributeError: 'C' object has "
                          "no attribute 'z'"),
        "nested.py": (HEAD + SLAVE.format(name="N", variable="body.z"),
                      "N registers a variable pythonfmu cannot read: AttributeError"),
    }
    for name, (text, message) in cases.items():
        with pytest.raises(ExportError, match=message):
            export(_script(tmp_path, name, text), tmp_path / "out")
    two = tmp_path / "two.py"
    assert export(two, tmp_path / "out", class_name="B").name == "B.fmu"
    with pytest.raises(ExportError, match=r"no slave class D \(it has A, B\)"):
        export(two, tmp_path / "out", class_name="D")
    with pytest.raises(ExportError, match=r"--fmi-version 3 needs a slave written on "
                                          r"fmu_common\.slave\.GuardedSlave.*export it as "
                                          r"FMI 2\.0"):
        export(EXAMPLES / "wave.py", tmp_path / "out", fmi_version="3")


def test_a_guarded_slave_exports_as_fmi3_too(tmp_path):
    """The FMI 3.0 edition of a slave on GuardedSlave: pythonfmu3, the bridge, a
    validating description, the same results as the FMI 2.0 export."""
    from fmpy.fmi3 import FMU3Slave

    script = DATA.parent / "slave_firstorder_for_tests.py"
    three = export(script, tmp_path / "out", fmi_version="3")
    two = export(script, tmp_path / "out")
    assert (three.name, two.name) == ("FirstOrder3.fmu", "FirstOrder.fmu")
    assert validate_fmu(str(three)) == []
    description = read_model_description(str(three))
    assert description.fmiVersion == "3.0"
    with zipfile.ZipFile(three) as archive:
        assert "binaries/x86_64-linux/pythonfmu-export.so" in archive.namelist()
    inputs = np.array([(0.0, 1.0)], dtype=[("time", float), ("u", float)])
    results = [fmpy.simulate_fmu(str(fmu), stop_time=2.0, output_interval=0.1,
                                 start_values={"a": 2.0}, input=inputs, output=["y"])
               for fmu in (three, two)]
    assert results[0]["y"][-1] == results[1]["y"][-1] == pytest.approx(0.5 * (1 - math.exp(-4)))
    folder = fmpy.extract(str(three), str(tmp_path / "first3"))
    slave = FMU3Slave(guid=description.guid, unzipDirectory=folder,
                      modelIdentifier="FirstOrder3", instanceName="bad")
    slave.instantiate()
    slave.setFloat64([v.valueReference for v in description.modelVariables
                      if v.name == "a"], [-1.0])
    slave.enterInitializationMode()
    with pytest.raises(Exception, match="fmi3ExitInitializationMode failed with status 3"):
        slave.exitInitializationMode()
    slave.freeInstance()


def test_the_command_line_exports_and_refuses(tmp_path):
    done = auv_fmi("export", str(DATA / "smoothed.py"), "--project-files",
                   str(DATA / "lowpass_gain.py"), "--out", str(tmp_path), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"exported {tmp_path / 'Smoothed.fmu'}"
    done = auv_fmi("export", str(tmp_path / "missing.py"), cwd=tmp_path)
    assert done.returncode == 1
    assert done.stderr.strip() == f"auv-fmi export: {tmp_path / 'missing.py'}: no such file"


@pytest.mark.parametrize("version, later", [
    ("2", "as fmi2Discard at the first step instead of fmi2Error"),
    ("3", "as fmi3Error at the first step instead of at initialisation")])
def test_without_a_compiler_the_warning_says_how_errors_show(version, later, tmp_path,
                                                             monkeypatch, caplog):
    monkeypatch.setattr(export_module.shutil, "which", lambda name: None)
    assert compile_bridge(tmp_path, version) is None
    assert f"FMI {version}.0 FMUs are built without the status bridge; their errors show " \
        f"{later}" in caplog.text


def test_relative_paths_are_the_callers_not_the_projects(tmp_path):
    """A user exports from their own folder with relative paths: the FMU lands there
    (pythonfmu runs in the project's folder, where a relative path used to point)."""
    shutil.copy(DATA / "smoothed.py", tmp_path)
    shutil.copy(DATA / "lowpass_gain.py", tmp_path)
    done = auv_fmi("export", "smoothed.py", "--project-files", "lowpass_gain.py",
                   "--out", "built", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"exported {Path('built') / 'Smoothed.fmu'}"
    assert (tmp_path / "built" / "Smoothed.fmu").is_file()
    assert not (Path(__file__).resolve().parent.parent / "built").exists()


def test_check_native_says_what_fixes_a_plain_pythonfmu_fmu(exported, tmp_path):
    plain = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f",
                            str(EXAMPLES / "wave.py"), "-d", str(tmp_path)],
                           capture_output=True, text=True, cwd=tmp_path)
    assert plain.returncode == 0, plain.stderr
    done = auv_fmi("check-native", str(tmp_path / "Wave.fmu"), cwd=tmp_path)
    assert done.returncode == 1
    assert "_Py_NoneStruct" in done.stderr or "libpython" in done.stderr
    assert "auv-fmi export" in done.stderr and "docs/exporting.md" in done.stderr
    done = auv_fmi("check-native", str(exported["Wave"]), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "loads, runs and exits cleanly" in done.stdout


def test_the_wave_moves_the_plants_sway_as_it_says(exported, paper_ssd):
    """examples/paper_native_wave.ssd (systems/paper_native.ssd with the Wave on the
    plant's ext_v): with the wave's amplitude at 0 the loop is the paper's to the bit;
    with 10 N and 20 N the sway velocity departs from it at the wave's 0.5 rad/s, more
    with the larger wave (not twice as much: the plant's quadratic damping and the
    controller's adaptation are not linear)."""
    fmus = paper_ssd.parent.parent / "fmus"  # the session's: with its OSP file, as
    shutil.copy(exported["Wave"], fmus / "Wave.fmu")  # every FMU there has (test_osp)
    shutil.copy(exported["Wave"].parent / "Wave_OspModelDescription.xml", fmus)
    waves = shutil.copy(EXAMPLES / "paper_native_wave.ssd", paper_ssd.parent)
    calm = simulate(paper_ssd.with_name("paper_native.ssd"), stop_time=160.0)
    window = calm.time >= 100.0
    departures = {}
    for amplitude in (0.0, 10.0, 20.0):
        waved = simulate(waves, stop_time=160.0, parameters={"wave.amplitude": amplitude})
        assert waved["wave.ext_v"][-1] == pytest.approx(amplitude * math.sin(0.5 * 160.0))
        departures[amplitude] = (waved["plant.v"] - calm["plant.v"])[window]
    assert np.array_equal(departures[0.0], np.zeros(window.sum()))
    for amplitude in (10.0, 20.0):
        departure = departures[amplitude]
        spectrum = np.abs(np.fft.rfft(departure - departure.mean()))
        frequencies = 2 * np.pi * np.fft.rfftfreq(departure.size, 0.01)
        assert frequencies[spectrum.argmax()] == pytest.approx(0.5, abs=0.07)  # rad/s
        assert np.ptp(departure) > 1e-3  # m/s: a sway the wave makes, not round-off
    assert 1.5 < np.ptp(departures[20.0]) / np.ptp(departures[10.0]) < 2.2


def test_the_scripts_own_folder_as_a_project_file_is_taken_as_pythonfmu_takes_it(tmp_path):
    """``--project-files .`` beside the script (pythonfmu's habit): the helper module in
    that folder is bundled beside the script, and the FMU runs."""
    import auv_fmi

    folder = tmp_path / "mine"
    folder.mkdir()
    for name in ("smoothed.py", "lowpass_gain.py"):
        shutil.copy(DATA / name, folder / name)
    fmu = export(folder / "smoothed.py", tmp_path / "out", (folder,))
    result = auv_fmi.simulate(str(fmu), stop_time=1.0, step_size=0.01)
    assert result["y"][-1] == pytest.approx(1.0 - math.exp(-1.0 / 0.5), rel=1e-12)
