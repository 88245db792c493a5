"""FMI 3.0 co-simulation FMUs in the master, alone and beside FMI 2.0 ones: every scalar
type through a connection and as a parameter, the FMI 2.0 <-> 3.0 type correspondences,
an FMU's own termination, what the master refuses, FMU state, and the paper's system with
the plant as an FMI 3.0 FMU (systems/paper_fmi3.ssd)."""

from __future__ import annotations

import shutil
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import pytest

from auv_fmi.packaging.build import ROOT, build_c_fmu, have_c_toolchain
from auv_fmi.running.metrics import tracking_metrics
from master import simulate
from master.errors import MasterError, SystemFileError
from master.results import read_csv
from master.simulation import Simulation, default_record, load_slaves, make_settings
from master.ssp import read_system
from master.validation import check_system
from tests.fmu_tools import auv_fmi, component, write_system

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")

#: (type, parameter of src, input of src, default parameter of dst, src's output, dst's)
CASES = [
    ("float32", "0.25", "0.5", 1, 0.75, 1.75),
    ("float64", "-2.5", "1.25", 2, -1.25, 0.75),
    ("int8", "-100", "7", 3, -93, -90),
    ("uint8", "200", "50", 4, 250, 254),
    ("int16", "-30000", "5", 5, -29995, -29990),
    ("uint16", "60000", "100", 6, 60100, 60106),
    ("int32", "-2000000000", "1", 7, -1999999999, -1999999992),
    ("uint32", "4000000000", "1", 8, 4000000001, 4000000009),
    ("int64", str(-(2**62)), "1", 9, -(2**62) + 1, -(2**62) + 10),
    ("uint64", str(2**64 - 100), "50", 10, 2**64 - 50, 2**64 - 40),
]


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("fmi3")
    build_c_fmu("AllTypes3", DATA / "alltypes3_c", folder)
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    return folder


def chain(lab: Path, prefix: str, name: str) -> Path:
    return write_system(lab, name, component("src", "AllTypes3.fmu") +
                        component("dst", "AllTypes3.fmu"),
                        [("src", f"{prefix}_out", "dst", f"{prefix}_in")], stop=0.03)


@pytest.mark.parametrize(("prefix", "param", "value_in", "dst_param", "src_out", "dst_out"),
                         CASES)
def test_every_numeric_type_through_a_connection_and_as_a_parameter(
        lab, tmp_path, prefix, param, value_in, dst_param, src_out, dst_out):
    ssd = chain(lab, prefix, f"chain_{prefix}")
    done = auv_fmi("run", str(ssd), "--param", f"src.{prefix}_param={param}", "--param",
                   f"src.{prefix}_in={value_in}", "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    number = int if "int" in prefix else float  # the Python API takes typed values
    results = simulate(ssd, parameters={f"src.{prefix}_param": number(param),
                                        f"src.{prefix}_in": number(value_in)},
                       record=[f"src.{prefix}_out", f"dst.{prefix}_in", f"dst.{prefix}_out"])
    assert results[f"src.{prefix}_out"][-1] == src_out
    assert results[f"dst.{prefix}_in"][-1] == src_out  # through the connection
    assert results[f"dst.{prefix}_out"][-1] == dst_out
    assert results.table.dtype[f"dst.{prefix}_out"] == np.dtype(
        "float32" if prefix == "float32" else prefix)
    csv = read_csv(tmp_path / "o" / "results.csv")
    assert float(csv[f"dst.{prefix}_out"][-1]) == pytest.approx(float(dst_out), rel=1e-15)


@pytest.mark.parametrize(("prefix", "param", "value_in", "src_out", "dst_out"), [
    ("b", "true", "false", True, True),  # dst: false xor true
    ("s", "hello, world", "x", "hello, world:x", "p:hello, world:x"),
    ("bin", "0102", "ff", b"\x01\x02\xff", b"\xab\x01\x02\xff"),
    ("e", "Off", "Fast", 3, 3),
])
def test_boolean_string_binary_enumeration_through_a_connection(lab, prefix, param, value_in,
                                                                src_out, dst_out):
    from master.validation import Text

    ssd = chain(lab, prefix, f"chain_{prefix}")
    results = simulate(ssd, parameters={f"src.{prefix}_param": Text(param),
                                        f"src.{prefix}_in": Text(value_in)},
                       record=[f"src.{prefix}_out", f"dst.{prefix}_out"])
    assert results[f"src.{prefix}_out"][-1] == src_out
    assert results[f"dst.{prefix}_out"][-1] == dst_out


def test_parameters_from_the_system_file_and_an_ssv(lab, tmp_path):
    values = {"float64_param": ("Real", "-3"), "int16_param": ("Integer", "-7"),
              "b_param": ("Boolean", "true"), "s_param": ("String", "from ssd"),
              "bin_param": ("Binary", "c0ffee"), "e_in": ("Enumeration", "Slow")}
    ssd = write_system(lab, "bindings3", component("a", "AllTypes3.fmu", values))
    results = simulate(ssd)
    assert results["a.float64_out"][-1] == -3.0 and results["a.int16_out"][-1] == -7
    assert bool(results["a.b_out"][-1]) and results["a.s_out"][-1] == "from ssd:"
    assert results["a.bin_out"][-1] == b"\xc0\xff\xee" and results["a.e_out"][-1] == 2
    csv = (tmp_path / "r.csv")
    simulate(ssd, results_file=csv)
    assert '"c0ffee"' in csv.read_text()  # Binary as quoted hexadecimal


@pytest.mark.parametrize(("value", "words"), [
    ("a.int8_param=-101", "a.int8_param: value -101 is below the variable's minimum -100"),
    ("a.uint8_param=256", "a.uint8_param: value 256 is outside the range [0, 255] of an UInt8"),
    ("a.uint64_param=-1", "a.uint64_param: value -1 is outside the range"),
    ("a.float64_param=11", "a.float64_param: value 11.0 is above the variable's maximum 10"),
    ("a.bin_param=xyz", "a.bin_param: value 'xyz' is not hexadecimal bytes"),
    ("a.e_param=Medium", "a.e_param: value 'Medium' is not an item name or number"),
    ("a.float32_out=1", "a.float32_out: cannot be set: it is output with initial=\"calculated\""),
])
def test_fmi3_values_are_checked(lab, tmp_path, value, words):
    ssd = write_system(lab, "checked3", component("a", "AllTypes3.fmu"))
    done = auv_fmi("run", str(ssd), "--param", value, "--out", "o", cwd=tmp_path)
    assert done.returncode == 1 and words in done.stderr, done.stderr


def test_a_mixed_fmi2_and_fmi3_system(lab):
    ssd = write_system(lab, "mixed23", component("a2", "AllTypes.fmu", {"r_in": ("Real", "2")})
                       + component("a3", "AllTypes3.fmu"),
                       [("a2", "r_out", "a3", "float64_in"), ("a2", "i_out", "a3", "int32_in"),
                        ("a2", "b_out", "a3", "b_in"), ("a2", "s_out", "a3", "s_in"),
                        ("a2", "e_out", "a3", "e_in"), ("a3", "float64_out", "a2", "r_in")][:5])
    results = simulate(ssd)
    last = {name: results[name][-1] for name in results.names}
    assert last["a3.float64_out"] == 2.0 + 1.5 * 2.0  # Real -> Float64
    assert last["a3.int32_out"] == 7 + 3  # Integer -> Int32
    assert last["a3.s_out"] == "p:p:" and last["a3.e_out"] == 1
    back = write_system(lab, "back32", component("a3", "AllTypes3.fmu") +
                        component("a2", "AllTypes.fmu"),
                        [("a3", "float64_out", "a2", "r_in"), ("a3", "int32_out", "a2", "i_in"),
                         ("a3", "s_out", "a2", "s_in"), ("a3", "b_out", "a2", "b_in")])
    other = simulate(back)
    assert other["a2.r_out"][-1] == 1.5 * 2.0 and other["a2.i_out"][-1] == 3 + 7


@pytest.mark.parametrize(("start", "end", "words"), [
    ("float32_out", "r_in", "types differ (Float32 -> Real)"),
    ("int64_out", "i_in", "types differ (Int64 -> Integer)"),
    ("bin_out", "s_in", "types differ (Binary -> String)"),
])
def test_types_that_do_not_correspond_are_refused(lab, start, end, words):
    ssd = write_system(lab, "wrong32", component("a3", "AllTypes3.fmu") +
                       component("a2", "AllTypes.fmu"), [("a3", start, "a2", end)])
    with pytest.raises(SystemFileError, match=words.replace("(", r"\(").replace(")", r"\)")):
        simulate(ssd)


def test_an_fmi3_fmu_that_ends_the_simulation_ends_the_run(lab, tmp_path):
    ssd = write_system(lab, "stop3", component("a", "AllTypes3.fmu",
                                               {"stop_at": ("Real", "0.055")}), stop=1.0)
    results = simulate(ssd)
    assert results.time[-2] == 0.05 and results.time[-1] == 0.055
    assert results.info["ended_by"] == {"component": "a", "time": 0.055}
    done = auv_fmi("run", str(ssd), "--out", "o", cwd=tmp_path)
    assert done.returncode == 0
    assert "component a ended the simulation itself at t = 0.055 s" in done.stdout


def _variant(lab: Path, name: str, replace: tuple[str, str]) -> str:
    """AllTypes3 with its model description changed (checked before anything loads)."""
    target = lab / f"{name}.fmu"
    with zipfile.ZipFile(lab / "AllTypes3.fmu") as source, zipfile.ZipFile(target, "w") as out:
        for info in source.infolist():
            data = source.read(info)
            if info.filename == "modelDescription.xml":
                assert replace[0].encode() in data
                data = data.replace(replace[0].encode(), replace[1].encode(), 1)
            out.writestr(info, data)
    return target.name


def test_an_array_output_is_left_out_of_the_record_and_refused_when_named(lab, caplog):
    fmu = _variant(lab, "Array3", ('name="float64_out" valueReference="13" causality="output" '
                                   'initial="calculated" description="float64_param + '
                                   'float64_in"/>', 'name="float64_out" valueReference="13" '
                                   'causality="output" initial="calculated"><Dimension '
                                   'start="2"/></Float64>'))
    ssd = write_system(lab, "array3", component("a", fmu))
    results = simulate(ssd)
    assert "a.float64_out" not in results.names and "a.int8_out" in results.names
    assert "array output float64_out is not recorded" in caplog.text
    with pytest.raises(MasterError, match="float64_out is an array variable"):
        simulate(ssd, record=["a.float64_out"])


@pytest.mark.parametrize(("replace", "binding", "words"), [
    (('  </ModelVariables>', '    <Clock name="tick" valueReference="150" causality="input" '
      'variability="discrete" intervalVariability="constant" intervalDecimal="0.1"/>\n'
      '  </ModelVariables>'), None, "has clocks (tick); the master does not support FMI 3.0 "
                                    "clocks"),
    (('name="float64_in" valueReference="12" causality="input" start="0"/>',
      'name="float64_in" valueReference="12" causality="input" start="0 0 0">'
      '<Dimension start="3"/></Float64>'), ("float64_in", ("Real", "1")),
     "float64_in is an array variable; the master supports scalar variables only"),
    (('name="int8_param" valueReference="21" causality="parameter" variability="fixed"',
      'name="int8_param" valueReference="21" causality="structuralParameter" '
      'variability="fixed"'), ("int8_param", ("Integer", "1")),
     "it is a structural parameter, which needs FMI 3.0 configuration mode"),
])
def test_what_the_master_does_not_support_is_refused(lab, replace, binding, words):
    fmu = _variant(lab, "Variant3", replace)
    values = dict([binding]) if binding else None
    ssd = write_system(lab, "unsupported3", component("a", fmu, values))
    with pytest.raises(SystemFileError) as error:
        simulate(ssd)
    assert words in str(error.value)


# -- our plant as an FMI 3.0 FMU ---------------------------------------------------------

@pytest.fixture(scope="module")
def paper_fmi3(paper_ssd):
    shutil.copy(ROOT / "systems" / "paper_fmi3.ssd", paper_ssd.parent / "paper_fmi3.ssd")
    return paper_ssd.parent / "paper_fmi3.ssd"


def test_the_paper_system_with_the_fmi3_plant_equals_the_fmi2_one(paper_ssd, paper_fmi3,
                                                                   capsys):
    """The same model code in both, step by step, bit for bit (docs/master.md): 100 s
    (approach and 40 s of tracking) with the C controller and reference (the FMI 3.0 plant
    against the FMI 2.0 C plant, in the C loop), and 20 s of paper_fmi3.ssd itself
    against paper.ssd (the pythonfmu plant, the pythonfmu controller and reference)."""
    native = paper_ssd.with_name("paper_native.ssd")
    native3 = paper_ssd.with_name("paper_native_fmi3_plant.ssd")
    native3.write_text(native.read_text().replace("AUVPlantC.fmu", "AUVPlantC3.fmu"))
    ours, reference = simulate(native3, stop_time=100.0), simulate(native, stop_time=100.0)
    difference = max(np.abs(ours[f"plant.{n}"] - reference[f"plant.{n}"]).max()
                     for n in ("x", "y", "z"))
    window = (60.0, 100.0)
    m3, m2 = tracking_metrics(ours, window), tracking_metrics(reference, window)
    with capsys.disabled():
        print(f"\nthe FMI 3.0 plant: max {m3['horizontal_max']:.6f} m, RMS "
              f"{m3['horizontal_rms']:.6f} m, depth {m3['depth_max']:.6f} m; the FMI 2.0 "
              f"one: max {m2['horizontal_max']:.6f} m, RMS {m2['horizontal_rms']:.6f} m, "
              f"depth {m2['depth_max']:.6f} m; max position difference {difference:.3e} m")
    assert len(ours.time) == 10001 and difference == 0.0
    assert ours.table.tobytes() == reference.table.tobytes()
    short3, short2 = simulate(paper_fmi3, stop_time=20.0), simulate(paper_ssd, stop_time=20.0)
    assert len(short3.time) == 2001
    assert short3.table.tobytes() == short2.table.tobytes()


def test_fmi3_state_is_saved_and_restored(paper_fmi3):
    with tempfile.TemporaryDirectory() as folder:
        system = read_system(paper_fmi3, Path(folder))
        checked = check_system(system)
        assert checked.descriptions["plant"].coSimulation.canGetAndSetFMUstate
        settings = make_settings(system, None, 4.0, None, "gauss-seidel", None)
        simulation = Simulation(checked, settings, ["controller", "reference", "plant"],
                                default_record(checked), load_slaves(checked, Path(folder)))
        try:
            from master.recorder import Recorder

            names = [str(e) for e in default_record(checked)]
            simulation.initialize(Recorder(names, 1))
            simulation.advance(None, 0, 200)
            saved = simulation.save_states()
            first = Recorder(names, 201)
            simulation.advance(first, 200, 400)
            simulation.restore_states(saved, 2.0)
            second = Recorder(names, 201)
            simulation.advance(second, 200, 400)
            a, b = first.results().table, second.results().table
            assert all(np.array_equal(a[n], b[n]) for n in names)
        finally:
            simulation.close()


@pytest.mark.parametrize(("name", "value", "words"), [
    ("plant.m_u", -1.0, "AUVPlantC3 'plant': initialisation failed: parameter m_u = -1.0 "
                        "must be > 0"),
    ("plant.h_max", 0.0, "parameter h_max = 0.0 must be > 0"),
])
def test_the_fmi3_plant_words_a_bad_parameter_as_the_python_plant(paper_fmi3, name, value,
                                                                   words):
    with pytest.raises(MasterError, match=words.replace("(", r"\(").replace(".", r"\.")):
        simulate(paper_fmi3, stop_time=1.0, parameters={name: value})


def test_an_isolated_run_records_every_type_as_in_process(lab, tmp_path):
    """Int64, UInt64 beyond 2**53, Strings and Binary values come out of the child's
    ring and heap exactly as the in-process recorder has them."""
    values = {"int64_param": ("Integer", str(-(2**62))), "uint64_param":
              ("Integer", str(2**64 - 100)), "s_param": ("String", 'é "q", ' + "x" * 300),
              "bin_param": ("Binary", "00c0ffee" * 15), "b_param": ("Boolean", "true")}
    ssd = write_system(lab, "isolated3", component("a", "AllTypes3.fmu", values))
    direct = simulate(ssd, results_file=tmp_path / "direct.csv")
    isolated = simulate(ssd, results_file=tmp_path / "isolated.csv", isolate=True)
    assert isolated.table.dtype == direct.table.dtype
    for name in direct.table.dtype.names:
        assert list(isolated[name]) == list(direct[name]), name
    assert isolated["a.uint64_out"][-1] == 2**64 - 100 and \
        isolated["a.bin_out"][-1] == bytes.fromhex("00c0ffee" * 15)
    assert (tmp_path / "isolated.csv").read_bytes() == (tmp_path / "direct.csv").read_bytes()
