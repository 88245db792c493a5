"""Scaling of ``auv-fmi sweep``: the same N runs of the paper's system on a local dask
cluster of 1 worker, then of 2 workers; wall time from the first submitted run to the
last result (the cluster is up before the clock starts; each worker's first run includes
unpacking and loading the FMUs). Also: what reusing the instances saves per run.

Prints figures only; nothing here is a pass/fail test (timings on a shared machine vary).
Usage: python benchmarks/sweep_scaling.py [--runs 8] [--stop-time 300] [--workers 1 2]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SYSTEM = ROOT / "systems" / "paper.ssd"
VARY = ("plant.m_u=-30%:+30%", "plant.m_v=-30%:+30%", "plant.delta_u=x0.5:x2")


def sweep_wall(workers: int, runs: int, stop_time: float) -> tuple[float, list[dict]]:
    from auv_fmi.studies.sweep import RunSettings, cluster, execute, plan
    from auv_fmi.studies.sweep.sampling import parse_variation

    sweep = plan([SYSTEM], [parse_variation(v) for v in VARY], runs, seed=1,
                 settings=RunSettings(stop_time=stop_time))
    with cluster(workers, None) as client:
        client.wait_for_workers(workers)
        began = time.perf_counter()
        rows = list(execute(sweep, client))
        wall = time.perf_counter() - began
    return wall, rows


def reuse_saving(repeats: int = 5) -> tuple[float, float]:
    """Median seconds per run of a 0.01 s horizon: fresh (unpack, load, instantiate)
    against reused (fmi2Reset): the fixed cost a reused instance saves on every run."""
    from master import Runner, simulate

    fresh, reused = [], []
    for _ in range(repeats):
        began = time.perf_counter()
        simulate(SYSTEM, stop_time=0.01)
        fresh.append(time.perf_counter() - began)
    with Runner(SYSTEM, stop_time=0.01) as runner:
        runner.run()
        for _ in range(repeats):
            began = time.perf_counter()
            runner.run()
            reused.append(time.perf_counter() - began)
    return statistics.median(fresh), statistics.median(reused)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=8)
    parser.add_argument("--stop-time", type=float, default=300.0)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} cores; {args.runs} runs of {SYSTEM.name}, "
          f"{args.stop_time:g} s at 0.01 s each, Gauss-Seidel")
    walls = {}
    for workers in args.workers:
        wall, rows = sweep_wall(workers, args.runs, args.stop_time)
        walls[workers] = wall
        per_run = statistics.median(r["wall_time"] for r in rows)
        failed = sum(r["status"] != "ok" for r in rows)
        loads = max(r["fmu_loads"] for r in rows)
        print(f"{workers} worker(s): {wall:6.1f} s wall, median {per_run:.2f} s per run on "
              f"a worker, {failed} failed, FMU loads per worker: {loads}")
    if 1 in walls:
        for workers, wall in walls.items():
            if workers != 1:
                print(f"speed-up {workers} vs 1 worker: {walls[1] / wall:.2f} "
                      f"(target >= 1.7 for 2 workers)")
    fresh, reused = reuse_saving()
    print(f"per-run fixed cost (0.01 s horizon): fresh {1000 * fresh:.0f} ms, reused "
          f"{1000 * reused:.0f} ms")
    sys.stdout.flush()
    os._exit(0)  # pythonfmu's teardown races with the interpreter's (see auv_fmi.cli.entry)


if __name__ == "__main__":
    main()
