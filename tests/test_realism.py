"""auv_fmi.studies.realism: each case of docs/realism.md's table is the loop it names, and the
controller is told that loop; the tables are complete and read as documented."""

from __future__ import annotations

import math

from auv_fmi.studies.realism import (
    Case,
    cases,
    estimate_drift,
    filter_table,
    scaled_sensors,
    scenario,
    table,
)
from auv_fmi.studies.realistic import REALISTIC_ARC, RealisticScenario, simulate
from lospid_fmu.core import LOSPIDParameters
from sensors_fmu.core import SensorParameters


def test_the_grid_is_noise_lag_period_and_filter():
    grid = cases()
    assert len(grid) == 36 and len(set(grid)) == 36
    assert {c.noise for c in grid} == {0.0, 1.0, 2.0}
    assert {c.lag for c in grid} == {0.05, 0.2, 1.0} and {c.period for c in grid} == {0.01, 0.1}


def test_a_case_is_the_loop_it_names():
    case = Case(noise=2.0, lag=1.0, period=0.01, filtered=True)
    arc, los = scenario(case, False), scenario(case, True)
    assert arc.sensors.position_noise == 2 * SensorParameters().position_noise
    assert arc.sensors.yaw_rate_bias == 2 * SensorParameters().yaw_rate_bias
    assert arc.sensors.position_rate == SensorParameters().position_rate  # rates kept
    assert arc.thrusters.lag_u == arc.thrusters.lag_r == arc.thrusters.lag_w == 1.0
    assert arc.navigation.thrust_lag == 1.0
    assert arc.navigation.position_noise == 2 * SensorParameters().position_noise
    assert arc.controller_period == los.controller_period == 0.01
    # ARC is told the loop: the lag, the filter's figures scaled with the suite
    assert arc.controller.thrust_lag == 1.0
    assert arc.controller.velocity_noise == 2 * REALISTIC_ARC["velocity_noise"]
    assert isinstance(los.controller, LOSPIDParameters)


def test_without_the_filter_arc_is_told_the_sensors_figures():
    raw = scenario(Case(noise=1.0, lag=0.2, period=0.1, filtered=False), False)
    assert raw.navigation is not None and not raw.navigation.enabled  # passes them on
    assert raw.controller.acceleration_inputs and not raw.controller.force_inputs
    assert raw.controller.position_noise == SensorParameters().position_noise
    assert raw.controller.heading_noise == SensorParameters().heading_noise
    exact = scenario(Case(noise=0.0, lag=0.2, period=0.1, filtered=True), False)
    assert exact.controller.velocity_noise == 0.0 and exact.sensors.velocity_noise == 0.0
    assert exact.navigation.position_noise == SensorParameters().position_noise  # R > 0
    assert scaled_sensors(0.0).acceleration_noise == 0.0


def test_the_table_has_a_row_per_case():
    fake = {"horizontal_max": 0.1, "horizontal_rms": 0.04, "depth_max": 0.01,
            "thrust_rate_u": 5.0, "thrust_rate_r": 6.0, "thrust_rate_w": 7.0}
    text = table({(c, lospid): fake for c in cases() for lospid in (False, True)})
    rows = text.splitlines()
    assert len(rows) == 2 + 36
    assert rows[2].startswith("| x0 | 0.05 | 0.01 | yes | 0.100 / 0.040 |")
    assert rows[2].endswith("| 5 / 6 / 7 | 1.00 |")


def test_the_filter_and_estimates_tables_name_bounds_and_truth():
    sc = RealisticScenario(stop_time=70.0)
    results = simulate(sc)
    rows = filter_table(results).splitlines()
    assert len(rows) == 2 + 8 and rows[2].startswith("| x |")
    assert all(0.2 < float(r.split("|")[4]) < 5.0 for r in rows[2:])  # near 1: consistent
    text = estimate_drift(results, sc)
    rows = text.splitlines()
    assert len(rows) == 2 + 9 + 1
    assert rows[2].startswith("| m_u | [107.5, 322.5] | 215 |")
    assert rows[-1].startswith("| W + sigma_w | - | 0 |")
    share = float(rows[7].split("|")[-2].strip().rstrip(" %"))  # sigma_u's share at a bound
    assert 0.0 <= share <= 100.0 and not math.isnan(share)
