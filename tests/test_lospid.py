"""The LOS + PID baseline controller: core behaviour and the swap through an SSP file."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from fmu_common.validate import ParameterError
from lospid_fmu.core import LOSPIDController, LOSPIDParameters, wrap
from reference_fmu.core import Helix

ROOT = Path(__file__).resolve().parent.parent


def test_thrust_points_at_a_reference_ahead_and_respects_limits():
    controller = LOSPIDController()
    out = controller.step(0.0, 0.01, (0, 0, 0, 0, 0, 0, 0, 0), (20.0, 0.0, 3.0) + (0.0,) * 9)
    assert out["tau_u"] > 0 and out["tau_w"] > 0  # ahead and below
    assert abs(out["tau_u"]) <= 500 and abs(out["tau_r"]) <= 200 and abs(out["tau_w"]) <= 500


def test_heading_error_is_wrapped():
    controller = LOSPIDController()
    # target straight behind: the heading error must be +-pi, not 2 pi
    out = controller.step(0.0, 0.01, (0, 0, 0, 4 * math.pi, 0, 0, 0, 0),
                          (-20.0, 0.0, 0.0) + (0.0,) * 9)
    assert abs(out["tau_r"]) == 200.0
    assert wrap(3 * math.pi) == pytest.approx(math.pi)


def test_outputs_stay_finite_on_the_reference():
    controller = LOSPIDController()
    ref = Helix().evaluate(0.0)
    out = controller.step(0.0, 0.01, (ref[0], ref[1], ref[2], 0, 0, 0, 0, 0), ref)
    assert all(math.isfinite(v) for v in out.values())


def test_invalid_gain_is_named():
    with pytest.raises(ParameterError, match=r"parameter kd_psi = -1\.0 must be >= 0"):
        LOSPIDParameters(kd_psi=-1.0)


def test_swap_through_the_system_file(paper_ssd):
    root = paper_ssd.parent.parent
    shutil.copy(ROOT / "systems" / "paper_lospid.ssd", root / "systems" / "paper_lospid.ssd")
    done = subprocess.run([str(Path(sys.executable).with_name("auv-fmi")), "run",
                           "systems/paper_lospid.ssd", "--stop-time", "120", "--out", "lospid"],
                          cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    metrics = json.loads((root / "lospid" / "metrics.json").read_text())
    assert "mean_W_hat" not in metrics  # no estimates: not an adaptive controller
    # a working baseline, clearly worse than ARC's 0.008 m
    assert 0.01 < metrics["horizontal_max"] < 0.2
    assert metrics["depth_max"] < 0.01
