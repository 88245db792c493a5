"""The paper's system in ecos, a native co-simulation engine in a separate process: our
pythonfmu FMUs (controller included) in a host that is not Python, started with a minimal
environment (no LD_PRELOAD, PYTHONHOME or PYTHONPATH)."""

from __future__ import annotations

import importlib.util
import sys

import numpy as np
import pytest

from auv_fmi.packaging.pack import pack
from auv_fmi.running.metrics import tracking_metrics
from master import simulate

if importlib.util.find_spec("ecospy") is None:  # a test dependency: make test installs it
    pytest.skip("ecospy is not installed", allow_module_level=True)
if not sys.platform.startswith("linux"):
    pytest.skip("ecospy's binary and the status bridge are for Linux", allow_module_level=True)


HORIZON = 90.0


def test_ecos_tracks_like_our_master(paper_ssd, tmp_path, record_property):
    from auv_fmi.runners.ecos import host_environment, run_ecos

    assert not {"LD_PRELOAD", "PYTHONHOME", "PYTHONPATH"} & set(host_environment())
    archive = pack(paper_ssd, tmp_path / "paper.ssp")
    # 90 s: the approach and 30 s of tracking; what is checked is that ecos runs our FMUs
    # as our master does (the paper's 300 s are checked in tests/test_paper_system.py).
    # Ours on the C twins, which are the pythonfmu FMUs within 1e-9 m
    # (tests/test_native_controller.py), far below the bounds here
    theirs = run_ecos(archive, HORIZON, 0.01)
    ours = simulate(paper_ssd.with_name("paper_native.ssd"), algorithm="jacobi",
                    stop_time=HORIZON)
    # ecos ends at the last point before the stop time that its summed clock reaches (at
    # 90 s: 89.99 s; at 300 s: 300 s): compare the points both have
    n = len(theirs["time"])
    assert len(ours.time) == 9001 and n >= 9000
    np.testing.assert_allclose(theirs["time"], ours.time[:n], rtol=0, atol=1e-9)
    window = (60.0, HORIZON)
    m_theirs, m_ours = tracking_metrics(theirs, window), tracking_metrics(ours, window)
    for key in ("horizontal_max", "horizontal_rms", "depth_max"):
        record_property(f"ecos_{key}", m_theirs[key])
    print(f"\necos: max {m_theirs['horizontal_max']:.5f} m, RMS "
          f"{m_theirs['horizontal_rms']:.5f} m, depth {m_theirs['depth_max']:.6f} m; ours "
          f"(Jacobi): {m_ours['horizontal_max']:.5f}, {m_ours['horizontal_rms']:.5f}, "
          f"{m_ours['depth_max']:.6f}")
    assert m_theirs["horizontal_max"] <= 0.01 and m_theirs["depth_max"] <= 0.001
    assert abs(m_theirs["horizontal_max"] - m_ours["horizontal_max"]) <= 1e-4
    assert abs(m_theirs["horizontal_rms"] - m_ours["horizontal_rms"]) <= 1e-4
    late = ours.time[:n] >= 60.0
    assert np.abs(theirs["plant.x"][late] - ours["plant.x"][:n][late]).max() <= 1e-3
