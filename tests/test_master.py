"""The master on small FMUs with known answers: two coupled first-order systems."""

from __future__ import annotations

import math
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

from auv_fmi.packaging.build import COMMON, FmuSpec, build_all
from master import simulate
from master.errors import ConfigurationError, SystemFileError
from master.ordering import gauss_seidel_order
from master.results import read_csv
from master.ssp import read_system

DATA = Path(__file__).parent / "data"
H, STOP = 0.01, 2.0
A = {"a": 1.0, "b": 1.0, "x0": 1.0}  # inline in coupled.ssd
B = {"a": 2.0, "b": 3.0, "x0": -0.5}  # from b.ssv


@pytest.fixture(scope="module")
def coupled(tmp_path_factory) -> Path:
    """coupled.ssd, b.ssv and FirstOrder.fmu in one folder."""
    folder = tmp_path_factory.mktemp("coupled")
    spec = FmuSpec("FirstOrder", DATA / "slave_firstorder_for_tests.py", (COMMON,))
    build_all(folder, (spec,))
    for name in ("coupled.ssd", "b.ssv"):
        shutil.copy(DATA / name, folder / name)
    return folder / "coupled.ssd"


def expected(order: str, a=A, b=B, steps: int = round(STOP / H)) -> np.ndarray:
    """y_a, y_b by the exact discrete maps; u_a = -y_b, u_b = y_a, inputs held."""
    pa, pb = math.exp(-a["a"] * H), math.exp(-b["a"] * H)
    ga, gb = (1 - pa) / a["a"] * a["b"], (1 - pb) / b["a"] * b["b"]
    ya, yb = a["x0"], b["x0"]
    rows = [(ya, yb)]
    for _ in range(steps):
        if order == "jacobi":
            ya, yb = pa * ya - ga * yb, pb * yb + gb * ya
        elif order == "a,b":
            ya = pa * ya - ga * yb
            yb = pb * yb + gb * ya
        else:  # b, a
            yb = pb * yb + gb * ya
            ya = pa * ya - ga * yb
        rows.append((ya, yb))
    return np.array(rows)


@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel"])
def test_both_algorithms_match_the_analytic_recursion(coupled, algorithm):
    results = simulate(coupled, step=H, algorithm=algorithm)
    want = expected("jacobi" if algorithm == "jacobi" else "a,b")
    np.testing.assert_allclose(results["a.y"], want[:, 0], rtol=0, atol=1e-13)
    np.testing.assert_allclose(results["b.y"], want[:, 1], rtol=0, atol=1e-13)
    np.testing.assert_allclose(results.time, np.arange(201) * H, atol=1e-12)
    assert results.info["parameters"]["b.b"] == 3.0  # from the .ssv file


def test_gauss_seidel_order_rule_on_a_loop(coupled):
    order, cut = gauss_seidel_order(read_system(coupled, coupled.parent))
    assert order == ["a", "b"] and cut == [("a", "b")]


def test_order_override_changes_the_coupling(coupled):
    results = simulate(coupled, step=H, order=["b", "a"])
    np.testing.assert_allclose(results["a.y"], expected("b,a")[:, 0], rtol=0, atol=1e-13)
    with pytest.raises(ConfigurationError, match="exactly once"):
        simulate(coupled, step=H, order=["b", "b"])


def test_initial_outputs_reach_the_inputs_before_the_first_step(coupled):
    results = simulate(coupled, step=H, record=["a.u", "b.u", "a.y"])
    assert results["b.u"][0] == A["x0"]
    assert results["a.u"][0] == -B["x0"]
    assert results.names == ["a.u", "b.u", "a.y"]  # the chosen subset, in that order


def test_output_interval_coarser_than_the_step(coupled):
    fine = simulate(coupled, step=H)
    coarse = simulate(coupled, step=H, output_interval=0.1)
    assert len(coarse.time) == 21
    np.testing.assert_allclose(coarse.time, np.arange(21) * 0.1, atol=1e-12)
    np.testing.assert_array_equal(coarse["a.y"], fine["a.y"][::10])
    with pytest.raises(ConfigurationError, match="not a multiple of the step"):
        simulate(coupled, step=H, output_interval=0.015)


def test_parameter_overrides_and_files(coupled, tmp_path):
    overridden = simulate(coupled, step=H, parameters={"a.x0": 2.0, "b.a": 4.0})
    want = expected("a,b", a=A | {"x0": 2.0}, b=B | {"a": 4.0})
    np.testing.assert_allclose(overridden["b.y"], want[:, 1], rtol=0, atol=1e-13)
    ssv = tmp_path / "both.ssv"
    ssv.write_text((DATA / "b.ssv").read_text().replace('name="a"', 'name="b.a"')
                   .replace('name="b"', 'name="b.b"').replace('name="x0"', 'name="a.x0"'))
    from_file = simulate(coupled, step=H, parameter_files=[ssv])
    want = expected("a,b", a=A | {"x0": -0.5}, b=B)
    np.testing.assert_allclose(from_file["a.y"], want[:, 0], rtol=0, atol=1e-13)
    with pytest.raises(SystemFileError, match=r"parameter a\.nope: component a has no"):
        simulate(coupled, step=H, parameters={"a.nope": 1.0})


def test_results_file_is_streamed_and_readable_by_fmpy(coupled, tmp_path):
    csv = tmp_path / "out" / "results.csv"
    kept = simulate(coupled, step=H, results_file=csv)
    streamed = simulate(coupled, step=H, results_file=tmp_path / "again.csv", keep=False)
    assert not streamed.kept
    table = read_csv(csv)
    assert list(table) == ["time", "a.y", "b.y"]
    for name in table:
        np.testing.assert_array_equal(table[name], kept[name])
    assert csv.read_bytes() == (tmp_path / "again.csv").read_bytes()


def test_ssp_archive_runs_like_the_ssd(coupled, tmp_path):
    archive = tmp_path / "coupled.ssp"
    with zipfile.ZipFile(archive, "w") as zf:
        zf.write(coupled, "SystemStructure.ssd")
        zf.write(coupled.parent / "b.ssv", "b.ssv")
        zf.write(coupled.parent / "FirstOrder.fmu", "FirstOrder.fmu")
    np.testing.assert_array_equal(simulate(archive, step=H)["b.y"],
                                  simulate(coupled, step=H)["b.y"])
