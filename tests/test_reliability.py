"""Every fault ends the way a user expects: a clear message naming file, component,
variable and time, a non-zero exit (never a crash: 134, 139), and no lost results.
The numbers follow the reliability issue's cases."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import time
import zipfile
from pathlib import Path

import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from tests.fmu_tools import AUV_FMI, auv_fmi, system

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parent.parent
def run(*args: str, cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess:
    done = auv_fmi("run", *args, cwd=cwd, timeout=timeout)  # never a crash
    # no traceback of our own code (an FMU's log may carry the model's traceback)
    assert f'File "{ROOT}' not in done.stderr, done.stderr
    assert "Traceback" not in (done.stderr.splitlines() or [""])[-1]
    print(f"\n[exit {done.returncode}] {done.stderr.strip()}")
    return done


def rows(path: Path) -> list[list[str]]:
    with path.open() as f:
        return list(csv.reader(f))[1:]


# 1 -------------------------------------------------------------------------------------
def test_01_missing_fmu(lab):
    ssd = system(lab, "missing", {"a": "FirstOrder.fmu", "b": "Nowhere.fmu"})
    done = run(str(ssd), "--out", "out01", cwd=lab)
    assert done.returncode == 1
    assert f"component b: FMU {lab / 'Nowhere.fmu'} does not exist" in done.stderr


# 2 -------------------------------------------------------------------------------------
@pytest.mark.parametrize("kind", ["not a zip", "no modelDescription", "model exchange"])
def test_02_broken_fmu(lab, kind):
    broken = lab / f"broken_{kind.replace(' ', '_')}.fmu"
    if kind == "not a zip":
        broken.write_bytes(b"this is not an FMU")
        words = "is not an FMU (not a zip archive)"
    elif kind == "no modelDescription":
        with zipfile.ZipFile(broken, "w") as zf:
            zf.writestr("resources/readme.txt", "empty")
        words = "has no modelDescription.xml"
    else:
        with zipfile.ZipFile(lab / "FirstOrder.fmu") as source:
            xml = source.read("modelDescription.xml").decode()
        start, end = xml.index("<CoSimulation"), xml.index("/>", xml.index("<CoSimulation"))
        xml = xml[:start] + '<ModelExchange modelIdentifier="FirstOrder"' + xml[end:]
        with zipfile.ZipFile(broken, "w") as zf:
            zf.writestr("modelDescription.xml", xml)
        words = ("has no co-simulation interface (Model Exchange or Scheduled Execution "
                 "only); the master runs co-simulation FMUs")
    ssd = system(lab, "broken", {"a": broken.name})
    done = run(str(ssd), "--out", "out02", cwd=lab)
    assert done.returncode == 1
    assert f"component a: FMU {broken}" in done.stderr and words in done.stderr


# 3 -------------------------------------------------------------------------------------
@pytest.mark.parametrize(("link", "words"), [
    (("a", "y", "b", "nope"), "component b has no variable 'nope'"),
    (("a", "y", "b", "y"), "b.y is output, not input"),
    (("a", "y", "f", "mode"), "f.mode is parameter, not input"),
])
def test_03_bad_connection(lab, link, words):
    ssd = system(lab, "badlink", {"a": "FirstOrder.fmu", "b": "FirstOrder.fmu",
                                  "f": "Faults.fmu"}, [link])
    done = run(str(ssd), "--out", "out03", cwd=lab)
    assert done.returncode == 1
    assert f"{ssd}: connection {link[0]}.{link[1]} -> {link[2]}.{link[3]}" in done.stderr
    assert words in done.stderr


@pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")
def test_03_type_mismatch(lab, tmp_path):
    fmu = build_c_fmu("Integrator", DATA / "integrator_c", tmp_path)
    with zipfile.ZipFile(fmu) as source:
        entries = {i.filename: source.read(i) for i in source.infolist()}
    entries["modelDescription.xml"] = entries["modelDescription.xml"].replace(
        b'causality="input" variability="continuous"><Real start="0"/>',
        b'causality="input" variability="discrete"><Integer start="0"/>')
    with zipfile.ZipFile(lab / "IntegerInput.fmu", "w") as target:
        for name, data in entries.items():
            target.writestr(name, data)
    ssd = system(lab, "types", {"a": "FirstOrder.fmu", "i": "IntegerInput.fmu"},
                 [("a", "y", "i", "drive")])
    done = run(str(ssd), "--out", "out03t", cwd=lab)
    assert done.returncode == 1
    assert "connection a.y -> i.drive: types differ (Real -> Integer)" in done.stderr


# 4 -------------------------------------------------------------------------------------
@pytest.mark.parametrize(("param", "code", "words"), [
    ("a.nope=1", 1, "parameter a.nope: component a has no variable 'nope'"),
    ("a.a=fast", 1, "a.a: value 'fast' is not a number (the variable is Real)"),
    ("zz.a=1", 1, "parameter 'zz.a': no component 'zz'"),
])
def test_04_bad_param(lab, param, code, words):
    ssd = system(lab, "params", {"a": "FirstOrder.fmu"})
    done = run(str(ssd), "--param", param, "--out", "out04", cwd=lab)
    assert done.returncode == code
    assert words in done.stderr


# 5 -------------------------------------------------------------------------------------
@pytest.mark.parametrize(("param", "words"), [
    ("plant.m_u=-1", "AUVPlant 'plant': initialisation failed: parameter m_u = -1.0 must be > 0"),
    ("controller.m_u_min=400", "ARCController 'controller': initialisation failed: parameter "
                               "m_u_min = 400.0 is above m_u_max = 322.5"),
])
def test_05_physically_invalid_parameter(paper_ssd, param, words):
    done = run(str(paper_ssd), "--param", param, "--out", "out05", cwd=paper_ssd.parent)
    assert done.returncode == 1
    assert "fmi2ExitInitializationMode failed at t = 0 s with fmi2Error" in done.stderr
    assert words in done.stderr


# 6, 7, 8, 11 ---------------------------------------------------------------------------
@pytest.mark.parametrize(("mode", "words"), [
    (1, "component f: output y = nan at t = 0.06 s is not finite"),  # after the 0.05 step
    (2, "component f: fmi2DoStep failed at t = 0.05 s with fmi2Error; the FMU said: Faults "
        "'f': doStep failed with ZeroDivisionError: the model divided by zero"),
])
def test_06_08_faults_during_the_run_keep_the_results(lab, mode, words):
    ssd = system(lab, f"faults{mode}", {"a": "FirstOrder.fmu", "f": "Faults.fmu"},
                 [("a", "y", "f", "u")])
    out = lab / f"out06_{mode}"
    done = run(str(ssd), "--param", f"f.mode={mode}", "--param", "f.fail_at=0.05",
               "--out", out.name, cwd=lab)
    assert done.returncode == 1
    assert words in done.stderr
    recorded = rows(out / "results.csv")  # every step completed before the fault
    assert [float(r[0]) for r in recorded] == [k / 100 for k in range(6)]
    assert f"6 rows recorded before the error are in {out.name}/results.csv" in done.stderr


def test_06_a_discarded_step_that_asks_to_terminate_ends_the_run(lab):
    """pythonfmu answers fmi2Terminated = true after a step its slave discarded: the FMU
    ends the simulation, which is not an error (FMI 2.0, fmi2GetBooleanStatus)."""
    ssd = system(lab, "faults3", {"a": "FirstOrder.fmu", "f": "Faults.fmu"},
                 [("a", "y", "f", "u")])
    out = lab / "out06_3"
    done = run(str(ssd), "--param", "f.mode=3", "--param", "f.fail_at=0.05",
               "--out", out.name, cwd=lab)
    assert done.returncode == 0, done.stderr
    assert "component f ended the simulation itself at t = 0.05 s" in done.stdout
    assert "step at t = 0.05 s discarded: the model cannot go on" in done.stderr  # its warning
    assert [float(r[0]) for r in rows(out / "results.csv")] == [k / 100 for k in range(6)]
    info = json.loads((out / "run.json").read_text())
    assert info["ended_by"] == {"component": "f", "time": 0.05}


def test_07_fatal_instance_is_never_called_again(lab):
    ssd = system(lab, "fatal", {"a": "FirstOrder.fmu", "x": "Fatal.fmu"})
    out = lab / "out07"
    done = run(str(ssd), "--param", "x.fail_at=0.05", "--out", out.name, cwd=lab)
    assert done.returncode == 1
    assert "component x: fmi2DoStep failed at t = 0.05 s with fmi2Fatal" in done.stderr
    assert "unguarded bug in the model" in done.stderr
    assert len(rows(out / "results.csv")) == 6  # t = 0 .. 0.04 s, then the fault at 0.05


# 9 -------------------------------------------------------------------------------------
@pytest.mark.parametrize(("args", "words"), [
    (["--step", "0"], "step 0.0 must be > 0"),
    (["--step", "-0.01"], "step -0.01 must be > 0"),
    (["--stop-time", "-1"], "stop time -1.0 must be after the start time 0.0"),
    (["--output-interval", "0.015"], "output interval 0.015 is not a multiple of the step"),
    (["--step", "0.3"], "step 0.3 does not fit the horizon [0.0, 1.0]"),
])
def test_09_bad_settings_are_rejected_before_loading(lab, args, words):
    ssd = system(lab, "settings", {"a": "FirstOrder.fmu", "b": "Nowhere.fmu"})
    out = lab / "out09"
    done = run(str(ssd), *args, "--out", out.name, cwd=lab)
    assert done.returncode == 1
    assert words in done.stderr
    assert "Nowhere.fmu" not in done.stderr  # rejected before the FMUs were even checked
    assert not (out / "results.csv").exists()


# 10 ------------------------------------------------------------------------------------
def test_10_ctrl_c_writes_the_results_and_exits_130(paper_ssd):
    out = paper_ssd.parent / "out10"
    process = subprocess.Popen([AUV_FMI, "run", str(paper_ssd), "--stop-time", "3600",
                                "--out", str(out)], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:  # wait until the run is really stepping
        csv_file = out / "results.csv"
        if csv_file.exists() and csv_file.stat().st_size > 100_000:
            break
        time.sleep(0.2)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    print(f"\n[exit {process.returncode}] {stderr.strip()}")
    assert process.returncode == 130
    assert "auv-fmi run: interrupted at t = " in stderr and "Traceback" not in stderr
    recorded = rows(out / "results.csv")
    last = float(recorded[-1][0])
    assert f"interrupted at t = {last:.6g} s" in stderr  # every completed step is there
    assert len(recorded) == round(last / 0.01) + 1


# 12 ------------------------------------------------------------------------------------
def test_12_identical_runs_give_byte_identical_results(paper_ssd):
    for name in ("out12a", "out12b"):
        assert run(str(paper_ssd), "--stop-time", "20", "--out", name,
                   cwd=paper_ssd.parent).returncode == 0
    first = (paper_ssd.parent / "out12a" / "results.csv").read_bytes()
    assert first == (paper_ssd.parent / "out12b" / "results.csv").read_bytes()
    assert first.count(b"\n") == 2002 and b"nan" not in first.lower()


# 13 ------------------------------------------------------------------------------------
@pytest.mark.parametrize("entry", ["../escaped.txt", "/tmp/auv_fmi_absolute_escape.txt",
                                   "resources/../../escaped.txt"])
def test_13_archive_entries_escaping_the_folder_are_refused(lab, tmp_path, entry):
    archive = tmp_path / "hostile.ssp"
    with zipfile.ZipFile(archive, "w") as zf:
        zf.write(system(lab, "plain", {"a": "FirstOrder.fmu"}), "SystemStructure.ssd")
        zf.writestr(entry, "escaped")
    done = run(str(archive), "--out", "out13", cwd=tmp_path)
    assert done.returncode == 1
    assert f"{archive}: entry {entry!r} would be written outside the extraction folder" \
        in done.stderr
    assert not (tmp_path.parent / "escaped.txt").exists()
    assert not Path("/tmp/auv_fmi_absolute_escape.txt").exists()


BOMB = '''<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol1 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
<!ENTITY lol2 "&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;">
<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
<!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
<!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
<!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
<!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
<!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
<!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">]>
<ssd:SystemStructureDescription version="1.0" name="&lol9;"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="bomb"/>
</ssd:SystemStructureDescription>
'''
EXTERNAL = '''<?xml version="1.0"?>
<!DOCTYPE ssd [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
<ssd:SystemStructureDescription version="1.0" name="&secret;"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="external"/>
</ssd:SystemStructureDescription>
'''


@pytest.mark.parametrize(("text", "kind"), [(BOMB, "bomb"), (EXTERNAL, "external")])
def test_13_entity_bomb_and_external_entities_are_refused(tmp_path, text, kind):
    ssd = tmp_path / f"{kind}.ssd"
    ssd.write_text(text)
    began = time.monotonic()
    done = run(str(ssd), "--out", "out13x", cwd=tmp_path, timeout=60)
    assert time.monotonic() - began < 30  # no hang
    assert done.returncode == 1
    assert f"{ssd}: a DOCTYPE (DTD, entity declarations) is not allowed" in done.stderr
    assert "root:" not in done.stderr


def test_fmu_log_messages_reach_python_logging(lab):
    ssd = system(lab, "logged", {"a": "FirstOrder.fmu", "f": "Faults.fmu"})
    done = auv_fmi("-v", "run", str(ssd), "--param", "f.mode=3", "--param", "f.fail_at=0.5",
                   "--out", "outlog", cwd=lab)
    assert "WARNING master.fmu.f: [f] step at t = 0.5 s discarded" in done.stderr
    quiet = auv_fmi("-q", "run", str(ssd), "--param", "f.mode=3", "--param", "f.fail_at=0.5",
                    "--out", "outlog", cwd=lab)
    assert "master.fmu.f" not in quiet.stderr and quiet.returncode == 0  # it ended itself
