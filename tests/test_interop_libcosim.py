"""Our FMUs in libcosim: the paper's system from systems/paper.ssd, against our master
in Jacobi mode (libcosim's fixed-step algorithm is Jacobi-like)."""

from __future__ import annotations

import numpy as np
import pytest

from master import simulate

pytest.importorskip("libcosimpy")  # a test dependency: installed by make test

POSITIONS = ["plant.x", "plant.y", "plant.z"]


def test_libcosim_equals_our_jacobi_master_at_every_step(paper_ssd, record_property):
    from auv_fmi.runners.libcosim import run_libcosim

    # 60 s = 6000 steps compared one by one (approach and tracking); a longer horizon
    # would only repeat the same calls
    theirs = run_libcosim(paper_ssd, 60.0, 0.01, [*POSITIONS, "controller.tau_u"])
    ours = simulate(paper_ssd, algorithm="jacobi", stop_time=60.0,
                    record=[*POSITIONS, "controller.tau_u"])
    np.testing.assert_array_equal(theirs["time"], ours.time)
    worst = 0.0
    for name in POSITIONS:  # row 0: libcosim's observer has no value before the first step
        difference = np.abs(theirs[name][1:] - ours[name][1:])
        scale = np.maximum(1.0, np.abs(ours[name][1:]))
        worst = max(worst, float((difference / scale).max()))
    record_property("max_relative_position_difference", worst)
    print(f"\nlibcosim vs our Jacobi master, {len(ours.time) - 1} steps: max |difference| "
          f"{worst:.3e} "
          "(relative to max(1 m, |position|))")
    assert worst <= 1e-9
    assert np.abs(theirs["plant.x"][1:] - ours["plant.x"][1:]).max() <= 1e-9
