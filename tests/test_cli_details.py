"""The smaller points a new user met (issue: the fmpy user's API, point 4), one test
each: what the command prints or writes now."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

from auv_fmi.cli import parser
from auv_fmi.packaging.build import C_FMUS, FMUS, ROOT, have_c_toolchain
from master.results import read_csv
from tests.fmu_tools import AUV_FMI, auv_fmi

NAMES = [spec.identifier for spec in FMUS] + (list(C_FMUS) if have_c_toolchain() else [])


@pytest.fixture(scope="module")
def short_run(paper_ssd, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("short") / "run"
    done = auv_fmi("run", str(paper_ssd), "--stop-time", "70", "--out", str(out),
                   cwd=paper_ssd.parent)
    assert done.returncode == 0, done.stderr
    return out


def test_report_reads_ecos_csv(short_run, tmp_path):
    """ecos writes ``component::variable[REAL]`` headers, spaces and 6 decimals."""
    ours = read_csv(short_run / "results.csv")
    names = [n for n in ours if n != "time"]
    lines = ["iterations, time, " + ", ".join(
        f"{n.split('.')[0]}::{n.split('.')[1]}[REAL]" for n in names)]
    for i in range(len(ours["time"])):
        lines.append(f"{i}, " + ", ".join(f"{ours[n][i]:.6f}" for n in ["time", *names]))
    folder = tmp_path / "ecos"
    folder.mkdir()
    (folder / "results.csv").write_text("\n".join(lines) + "\n")
    done = auv_fmi("report", str(folder), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    theirs = json.loads((folder / "metrics.json").read_text())
    mine = json.loads((short_run / "metrics.json").read_text())
    assert abs(theirs["horizontal_max"] - mine["horizontal_max"]) < 1e-5


def test_a_bad_value_in_an_ssv_names_the_ssv_and_its_schema(paper_ssd, tmp_path):
    ssv = tmp_path / "bad.ssv"
    ssv.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet xmlns:ssv='
                   '"http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0"'
                   ' name="v"><ssv:Parameters><ssv:Parameter name="plant.m_u"><ssv:Real '
                   'value="abc"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>\n')
    done = auv_fmi("run", str(paper_ssd), "--parameters", str(ssv), "--out", "o", cwd=tmp_path)
    assert done.returncode == 1
    assert (f"{ssv}: does not follow the SSP 1.0 schema (SystemStructureParameterValues.xsd):"
            " line 2: Element 'ssv:Real', attribute 'value': 'abc' is not a valid value of "
            "the atomic type 'xs:double'.") in done.stderr
    assert "SystemStructure.ssd" not in done.stderr


def test_an_fmu_runs_on_its_own(fmu_dir, tmp_path):
    done = auv_fmi("run", str(fmu_dir / "AUVPlant.fmu"), "--stop-time", "1", "--param",
                   "AUVPlant.m_u=250", "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert read_csv(tmp_path / "o" / "results.csv")["time"][-1] == 1.0
    assert "AUVPlant.x" in (tmp_path / "o" / "results.csv").read_text().splitlines()[0]


@pytest.mark.parametrize("identifier", NAMES)
def test_every_fmu_has_the_papers_default_experiment(fmu_dir, identifier):
    experiment = read_model_description(str(fmu_dir / f"{identifier}.fmu")).defaultExperiment
    assert (float(experiment.startTime), float(experiment.stopTime),
            float(experiment.stepSize)) == (0.0, 300.0, 0.01)


def test_a_failed_run_leaves_no_empty_folder(paper_ssd, tmp_path):
    done = auv_fmi("run", str(paper_ssd), "--param", "plant.nope=1", "--out", "never",
                   cwd=tmp_path)
    assert done.returncode == 1 and not (tmp_path / "never").exists()
    done = auv_fmi("run", str(paper_ssd), "--param", "plant.m_u=-1", "--out", "failed",
                   cwd=tmp_path)
    assert done.returncode == 1 and not (tmp_path / "failed").exists()


def test_an_order_with_jacobi_is_refused(paper_ssd, tmp_path):
    done = auv_fmi("run", str(paper_ssd), "--algorithm", "jacobi", "--order",
                   "plant,controller,reference", "--out", "o", cwd=tmp_path)
    assert done.returncode == 1
    assert "an order applies to Gauss-Seidel only" in done.stderr


def test_verbosity_after_the_subcommand():
    assert parser().parse_args(["run", "x.ssd", "-v"]).verbose == 1
    assert parser().parse_args(["-v", "run", "x.ssd"]).verbose == 1
    assert parser().parse_args(["run", "x.ssd", "-q", "-q"]).quiet == 2


def test_pack_into_a_folder(paper_ssd, tmp_path):
    folder = tmp_path / "archives"
    folder.mkdir()
    for out in (f"{folder}/", str(folder)):
        done = auv_fmi("pack", str(paper_ssd), "--out", out, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        assert zipfile.is_zipfile(folder / "paper.ssp")
    assert not (tmp_path / "archives" / "paper.ssp").is_dir()


def test_version_and_defaults_in_help(tmp_path):
    version = auv_fmi("--version", cwd=tmp_path)
    assert version.returncode == 0 and re.fullmatch(r"auv-fmi \d+\.\d+\.\d+\n", version.stdout)
    help_text = auv_fmi("run", "--help", cwd=tmp_path).stdout
    assert "(default: results/run)" in help_text
    assert "(default: the system's: Jacobi for the Open Simulation Platform's fixed" \
        in " ".join(help_text.split())


def test_the_libcosim_recipe_is_quiet(paper_ssd, tmp_path):
    pytest.importorskip("libcosimpy")
    page = (ROOT / "docs" / "importing.md").read_text()
    recipe = re.search(r"## Worked example: libcosim.*?```python\n(.*?)```", page,
                       re.DOTALL).group(1)
    assert "range(30000)" in recipe
    script = tmp_path / "recipe.py"
    script.write_text(recipe.replace("range(30000)", "range(100)") + "\nprint('done', x)\n")
    done = subprocess.run([sys.executable, str(script)], cwd=paper_ssd.parent.parent,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert len((done.stdout + done.stderr).splitlines()) <= 2, done.stdout + done.stderr


def test_importing_md_counts_the_controllers_variables(fmu_dir):
    from auv_fmi.running.api import variables

    rows = variables(fmu_dir / "ARCController.fmu")
    page = (ROOT / "docs" / "importing.md").read_text()
    count = {c: sum(r["causality"] == c for r in rows) for c in ("parameter", "input", "output")}
    said = (f"lists all {len(rows)} variables: {count['parameter']}\nparameters" in page or
            f"lists all {len(rows)} variables: {count['parameter']} parameters" in page)
    assert said, count
    assert f"{count['input']} inputs and {count['output']} outputs" in page


def test_links_in_the_docs_stay_in_the_repository():
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    for page in pages:
        for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", page.read_text()):
            if re.match(r"[a-z]+://", target):
                continue
            path = (page.parent / target).resolve()
            assert path.is_relative_to(ROOT), f"{page.name}: {target} is outside the repository"
            assert path.exists(), f"{page.name}: {target} does not exist"
    assert "../shared" not in (ROOT / "README.md").read_text()


def test_readme_says_what_the_bluerov2_example_gives(paper_ssd, tmp_path):
    shutil.copy(ROOT / "systems" / "bluerov2.ssv", paper_ssd.parent / "bluerov2.ssv")
    done = auv_fmi("run", str(paper_ssd.with_name("paper_native.ssd")), "--parameters",
                   str(paper_ssd.parent / "bluerov2.ssv"), "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    printed = re.search(r"max (\d+\.\d+) m, RMS (\d+\.\d+) m", done.stdout).group(0)
    readme = " ".join((ROOT / "README.md").read_text().split())
    assert "`auv-fmi run systems/paper_native.ssd --parameters systems/bluerov2.ssv` (the " \
        "plant" in readme
    assert f"it printed `{printed}`" in readme


def test_info_lists_variables_and_names_a_missing_file(fmu_dir, tmp_path):
    fmu = str(fmu_dir / "ARCController.fmu")
    done = auv_fmi("info", fmu, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("ARCController: 109 parameter, 28 input, 19 output\n")
    row = next(line.split() for line in done.stdout.splitlines()
               if line.split()[:1] == ["tau_u_max"])
    assert row[1:6] == ["Real", "parameter", "fixed", "N", "500.0"]
    only = auv_fmi("info", fmu, "--causality", "input", cwd=tmp_path)
    assert only.stdout.startswith("ARCController: 28 input\n")
    missing = auv_fmi("info", str(tmp_path / "none.fmu"), cwd=tmp_path)
    assert missing.returncode == 1
    assert f"{tmp_path / 'none.fmu'} does not exist" in missing.stderr
    # a reader that goes away (| head, here one that reads nothing) is not an error
    piped = subprocess.run(["bash", "-c", f"'{AUV_FMI}' info '{fmu}' | true; "
                            "echo ${PIPESTATUS[0]}"], capture_output=True, text=True,
                           cwd=tmp_path)
    assert piped.stdout.strip() == "0" and "Traceback" not in piped.stderr, piped.stderr
