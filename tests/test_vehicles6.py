"""The real vehicles' systems (issue 34, docs/vehicles.md): the files are what
auv_fmi.studies.six_dof writes, ARC is told only what follows from the 6-DOF parameters
and the thrusters, the loops meet their targets through the co-simulation, the Python
FMUs' loop is the native one, and the allocation's limits can be demanded together."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

import auv_fmi
from allocation_fmu.core import SURGE_SHARE, Allocation
from auv_fmi.studies import six_dof
from auv_fmi.studies.six_dof import measure
from plant6_fmu.core import BLUEROV2_HEAVY, REMUS100, four_dof
from t200_fmu.core import F_MAX


@pytest.mark.parametrize("path", list(six_dof.files()), ids=lambda p: p.name)
def test_the_system_files_are_what_the_module_writes(path):
    assert path.read_text(encoding="utf-8") == six_dof.files()[path]


def test_arc_is_told_the_four_dof_values_and_the_allocation_limits():
    bindings = six_dof.arc_bindings(BLUEROV2_HEAVY, Allocation().limits())
    assert bindings["controller.m_u"] == pytest.approx(13.5 + 6.36)
    assert bindings["controller.m_r"] == pytest.approx(0.37 + 0.222)
    assert bindings["controller.W"] == pytest.approx(13.5 * 9.82 - 1000 * 9.82 * 0.0134)
    assert bindings["controller.tau_u_max"] == pytest.approx(SURGE_SHARE * 86.605, rel=1e-4)
    assert set(bindings) == {f"controller.{k}" for k in (*four_dof(BLUEROV2_HEAVY),
                                                         "tau_u_max", "tau_r_max",
                                                         "tau_w_max")}


def test_the_remus_is_prestero_s_with_its_damping_rule():
    values = four_dof(REMUS100)
    assert values["m_u"] == pytest.approx(31.41, abs=0.01)  # the 4-DOF REMUS's
    assert values["m_v"] == pytest.approx(65.98, abs=0.01)
    assert values["W"] == pytest.approx(-7.0)
    J = REMUS100.I_x - REMUS100.K_pdot  # roll: damping ratio 0.3 at its natural frequency
    omega = math.sqrt(REMUS100.z_g * REMUS100.W / J)
    assert -REMUS100.K_p / (2 * omega * J) == pytest.approx(0.3)


def test_every_corner_of_the_limits_box_is_within_the_thrusters():
    """Surge, yaw and heave at their limits together, any signs, with the hold's moments
    at 5 deg: no thrust beyond F_MAX, so the allocation never scales the demand."""
    allocation = Allocation()
    limits = allocation.limits()
    worst = 0.0
    for su, sr, sw, sp, sq in itertools.product((-1.0, 1.0), repeat=5):
        demand = allocation.wrench(su * limits["tau_u_max"], sr * limits["tau_r_max"],
                                   sw * limits["tau_w_max"], sp * 0.0873, sq * 0.0873,
                                   0.0, 0.0)
        thrusts, share = allocation.allocate(demand)
        worst = max(worst, float(np.abs(thrusts).max()))
        assert share == pytest.approx(1.0, abs=1e-12)  # at most round-off beyond F_MAX
    assert worst == pytest.approx(F_MAX, rel=1e-9)  # the box touches the thrusters' reach
    alone = allocation.axis_limits()
    demand = allocation.wrench(alone["tau_u_max"], alone["tau_r_max"], 0.0, 0.0, 0.0, 0.0,
                               0.0)
    assert allocation.allocate(demand)[1] < 0.6  # the per-axis limits together do not fit
    with pytest.raises(ValueError, match="surge_share"):
        allocation.limits(surge_share=1.0)


@pytest.fixture(scope="module")
def table(paper_ssd):
    """docs/vehicles.md's runs: both vehicles, still water and 0.2 m/s at 0, 90, 180 deg."""
    runs = {}
    for system in ("bluerov2_6dof_native", "bluerov2_6dof_lospid_native",
                   "bluerov2_6dof_wrench_native", "remus100_6dof_native"):
        for speed, direction in six_dof.CURRENTS:
            runs[system, speed, direction] = measure(system, speed, direction,
                                                     folder=paper_ssd.parent)
    return runs


def test_the_bluerov2_through_its_thrusters_meets_the_still_water_targets(table):
    row = table["bluerov2_6dof_native", 0.0, 0.0]
    assert row.max <= 0.02 and row.depth <= 0.005 and row.attitude <= 2.0, row


def test_the_ideal_wrench_and_the_remus_meet_their_still_water_targets(table):
    assert table["bluerov2_6dof_wrench_native", 0.0, 0.0].max <= 0.01
    assert table["remus100_6dof_native", 0.0, 0.0].max <= 0.01


@pytest.mark.parametrize(("speed", "direction"), six_dof.CURRENTS)
def test_arc_is_ahead_of_los_pid_in_the_same_loop(table, speed, direction):
    arc = table["bluerov2_6dof_native", speed, direction]
    lospid = table["bluerov2_6dof_lospid_native", speed, direction]
    assert arc.max < lospid.max and arc.rms < lospid.rms


def test_in_a_current_the_errors_stay_where_docs_vehicles_says(table):
    """The misses of issue 34's current targets, as measured (docs/vehicles.md gives the
    physical reasons): a regression beyond them fails here."""
    for speed, direction in six_dof.CURRENTS[1:]:
        assert table["bluerov2_6dof_native", speed, direction].max <= 0.06
        assert table["bluerov2_6dof_wrench_native", speed, direction].max <= 0.035
        assert table["remus100_6dof_native", speed, direction].max <= 0.035


def test_current_max_helps_in_the_current(table, paper_ssd):
    """ARC told the current holds it better than ARC not told: the widened bounds."""
    told = table["bluerov2_6dof_wrench_native", 0.2, 90.0]
    path = paper_ssd.parent / "bluerov2_6dof_wrench_native.ssd"
    result = auv_fmi.simulate(path, start_values={"current.speed_mean": 0.2,
                                                  "current.direction_mean": math.pi / 2})
    untold = auv_fmi.tracking_metrics(result, (60.0, None))["horizontal_max"]
    assert told.max < 0.6 * untold


def test_the_python_fmus_loop_is_the_native_one(paper_ssd):
    """systems/bluerov2_6dof.ssd (every FMU pythonfmu) against its native twin over 8 s,
    the approach at the thrust limits: positions within 1e-6 m."""
    folder = paper_ssd.parent
    python = auv_fmi.simulate(folder / "bluerov2_6dof.ssd", stop_time=8.0)
    native = auv_fmi.simulate(folder / "bluerov2_6dof_native.ssd", stop_time=8.0)
    assert python.dtype.names == native.dtype.names
    assert np.abs(native["plant.x"]).max() > 1.0  # the vehicle did move
    for name in ("plant.x", "plant.y", "plant.z", "plant.phi", "plant.theta"):
        assert np.max(np.abs(python[name] - native[name])) < 1e-6, name
