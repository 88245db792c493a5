"""Benchmark of the paper's system (make bench): our master (Gauss-Seidel, Jacobi),
libcosim on the same FMUs, and the in-process loops of the pure cores (the paper's and the
realistic one, auv_fmi.running.cores); the same for the native system
(systems/paper_native.ssd: the C plant, controller and reference) and the whole
`auv-fmi run` of both; the paper's system with the FMI 3.0 editions of its pythonfmu FMUs
(systems/paper_fmi3_python.ssd) against the FMI 2.0 ones; both systems with crash
isolation (master.isolation); the realistic loop's C twins and its 400-run Monte Carlo
against LOS + PID (docs/realism.md); ratios, cost against the horizon, peak memory of a
3600 s run, and where the time goes.

Prints figures only; nothing here is a pass/fail test (timings on a shared machine vary).
Usage: python benchmarks/bench.py [--repeats 3] [--horizon 300] [--quick]
libcosim runs in a process of its own (it loads its own copies of the FMUs' libraries;
sharing a process with many other runs ended once in a glibc abort at exit).
"""

from __future__ import annotations

import argparse
import cProfile
import os
import platform
import pstats
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
SYSTEM = ROOT / "systems" / "paper.ssd"
NATIVE = ROOT / "systems" / "paper_native.ssd"
FMI3_PYTHON = ROOT / "systems" / "paper_fmi3_python.ssd"
REALISTIC_NATIVE = ROOT / "systems" / "realistic_native.ssd"
BLUEROV2_NATIVE = ROOT / "systems" / "bluerov2_6dof_native.ssd"
REALISTIC_LOSPID_NATIVE = ROOT / "systems" / "realistic_lospid_native.ssd"
STEP = 0.01
#: the realistic loop's Monte Carlo of docs/realism.md (masses, disturbances, seeds)
MONTE_CARLO = ["--samples", "200", *[a for name in ("m_u", "m_v", "m_r", "m_w")
                                     for a in ("--vary", f"plant.{name}=-30%:+30%")],
               *[a for name in ("delta_u", "delta_v", "delta_w")
                 for a in ("--vary", f"plant.{name}=x0.5:x2")],
               "--vary", "sensors.seed=1:100000", "--vary", "current.seed=1:100000"]


def timed(function) -> float:
    began = time.perf_counter()
    function()
    return time.perf_counter() - began


def master_run(algorithm: str, stop: float, system: Path = SYSTEM, isolate: bool = False):
    from master import simulate

    def run():
        with tempfile.TemporaryDirectory() as folder:
            simulate(system, stop_time=stop, algorithm=algorithm,
                     results_file=Path(folder) / "results.csv", keep=False,
                     isolate=isolate)
    return run


LIBCOSIM_CHILD = """
import sys, time
from auv_fmi.runners.libcosim import run_libcosim
began = time.perf_counter()
run_libcosim(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), ["plant.x", "plant.y",
                                                                     "plant.z"])
print(time.perf_counter() - began)
"""


def libcosim_wall(stop: float, system: Path = SYSTEM) -> float:
    """libcosim's wall time for the run, measured inside a process of its own: libcosim
    loads its own copies of the FMUs' libraries, which this process then need not unload."""
    done = subprocess.run([sys.executable, "-c", LIBCOSIM_CHILD, str(system), repr(stop),
                           repr(STEP)], capture_output=True, text=True, check=True)
    return float(done.stdout.strip().splitlines()[-1])


def cli_run_wall(system: Path, stop: float) -> float:
    """Wall time of the whole ``auv-fmi run`` (start of the process to its exit: imports,
    loading, the run, results.csv, metrics), as a user sees it."""
    with tempfile.TemporaryDirectory() as folder:
        began = time.perf_counter()
        subprocess.run([str(Path(sys.executable).with_name("auv-fmi")), "run", str(system),
                        "--stop-time", repr(stop), "--out", folder], check=True,
                       capture_output=True)
        return time.perf_counter() - began


def in_process_run(stop: float):
    from auv_fmi.studies.closed_loop import Scenario, simulate

    return lambda: simulate(Scenario(stop_time=stop, step=STEP))


def realistic_in_process_run(stop: float):
    from auv_fmi.studies.realistic import RealisticScenario, simulate

    return lambda: simulate(RealisticScenario(stop_time=stop, step=STEP))


def plain_loop(system: Path, stop: float, outputs: list[str]) -> tuple[float, list[float]]:
    """The plain C loop (auv_fmi/runners/loop_host.c, built with -O2) on the system's
    FMUs, order and connections: its us per step (the stepping loop alone) and the final
    values of ``outputs``."""
    from auv_fmi.runners.native import compile_host
    from auv_fmi.runners.platforms import SOURCE, run_loop

    with tempfile.TemporaryDirectory() as folder:
        host = compile_host(Path(folder) / "loop_host", source=SOURCE, flags=("-O2",))
        run = run_loop(system, stop_time=stop, folder=Path(folder), host=host)
    return run.us_per_step, [run.values[name] for name in outputs]


def master_final(system: Path, stop: float, outputs: list[str], record_all: bool
                 ) -> tuple[float, list[float]]:
    """Our master's whole simulate() call on ``system`` (us per step) recording
    ``outputs`` only, or every output, and their final values."""
    from master import simulate

    began = time.perf_counter()
    results = simulate(system, stop_time=stop, record=None if record_all else outputs)
    wall = time.perf_counter() - began
    return 1e6 * wall / round(stop / STEP), [float(results[n][-1]) for n in outputs]


def monte_carlo(seed: int = 1, workers: int = 2) -> tuple[float, str]:
    """The 400 runs of docs/realism.md's comparison (the 200 parameter sets on
    systems/realistic_native.ssd and systems/realistic_lospid_native.ssd): the sweep's
    own wall time and its line on the sets ARC does not lead."""
    command = [str(Path(sys.executable).with_name("auv-fmi")), "sweep",
               str(REALISTIC_NATIVE), "--system", str(REALISTIC_LOSPID_NATIVE), *MONTE_CARLO,
               "--seed", str(seed), "--workers", str(workers), "-q"]
    with tempfile.TemporaryDirectory() as folder:
        done = subprocess.run([*command, "--out", folder], capture_output=True, text=True,
                              check=True)
    wall = float(re.search(r"(\d+) runs in ([\d.]+) s wall", done.stdout).group(2))
    lead = re.search(r"Runs in which .*?: (\d+)", done.stdout).group(1)
    return wall, f"ARC not ahead of LOS + PID on {lead} of 200 sets"


def median_time(make, repeats: int) -> float:
    return statistics.median(timed(make) for _ in range(repeats))


def median_libcosim(stop: float, repeats: int, system: Path = SYSTEM) -> float:
    return statistics.median(libcosim_wall(stop, system) for _ in range(repeats))


def median_cli(system: Path, stop: float, repeats: int) -> float:
    return statistics.median(cli_run_wall(system, stop) for _ in range(repeats))


CATEGORIES = (
    ("plant core", ("plant_fmu/core.py",)),
    ("controller core", ("controller_fmu/core.py", "controller_fmu/adaptation.py",
                         "controller_fmu/filters.py", "controller_fmu/guidance.py",
                         "controller_fmu/parameters.py", "controller_fmu/crab.py",
                         "controller_fmu/design.py")),
    ("reference core", ("reference_fmu/core.py",)),
    ("FMU slave wrappers (pythonfmu, GuardedSlave, slaves)", (
        "pythonfmu/fmi2slave.py", "fmu_common/slave.py", "slave_auvplant.py",
        "slave_arccontroller.py", "slave_helixreference.py", "fmu_common/validate.py")),
    ("fmpy FMI call wrappers", ("fmpy/fmi2.py", "fmpy/fmi1.py")),
    ("master bookkeeping", ("master/",)),
)


def untagged(filename: str) -> str:
    """The source path without the content tag that auv-fmi build gives the packages and
    slave scripts bundled into an FMU (controller_fmu_3f2a9c1e/core.py ->
    controller_fmu/core.py)."""
    return re.sub(r"_[0-9a-f]{8}(?=/|\.py$)", "", filename)


def profile(stop: float) -> list[tuple[str, float, float]]:
    """Seconds of own time per category for a Gauss-Seidel run (cProfile)."""
    profiler = cProfile.Profile()
    run = master_run("gauss-seidel", stop)
    profiler.enable()
    run()
    profiler.disable()
    stats = pstats.Stats(profiler)
    totals = dict.fromkeys([name for name, _ in CATEGORIES] + ["numpy, math and builtins",
                                                               "other"], 0.0)
    for (filename, _, _), (_, _, own, _, _) in stats.stats.items():
        filename = untagged(filename)
        for name, patterns in CATEGORIES:
            if any(p in filename for p in patterns):
                totals[name] += own
                break
        else:
            key = "numpy, math and builtins" if filename == "~" or "numpy" in filename \
                else "other"
            totals[key] += own
    total = sum(totals.values())
    return [(name, seconds, 100 * seconds / total) for name, seconds in totals.items()]


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--horizon", type=float, default=300.0)
    parser.add_argument("--quick", action="store_true", help="skip horizons and memory")
    args = parser.parse_args()
    steps = round(args.horizon / STEP)
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}, {platform.platform()}")
    print(f"paper system, {args.horizon:g} s at {STEP} s = {steps} steps, median of "
          f"{args.repeats} runs\n")
    runs = {
        "(a) our master, Gauss-Seidel": lambda: median_time(
            master_run("gauss-seidel", args.horizon), args.repeats),
        "(b) our master, Jacobi": lambda: median_time(master_run("jacobi", args.horizon),
                                                      args.repeats),
        "(c) libcosim (libcosimpy)": lambda: median_libcosim(args.horizon, args.repeats),
        "(d) in-process, pure cores": lambda: median_time(in_process_run(args.horizon),
                                                          args.repeats),
    }
    walls = {}
    print(f"{'run':34s} {'wall [s]':>9s} {'us/step':>9s}")
    for name, measure_wall in runs.items():
        walls[name[:3]] = wall = measure_wall()
        print(f"{name:34s} {wall:9.2f} {1e6 * wall / steps:9.1f}")
    a, c, d = walls["(a)"], walls["(c)"], walls["(d)"]
    wall = median_time(master_run("gauss-seidel", args.horizon, FMI3_PYTHON), args.repeats)
    print(f"{'(t) paper_fmi3_python.ssd':34s} {wall:9.2f} {1e6 * wall / steps:9.1f}   (a) with "
          f"the FMI 3.0 editions (pythonfmu3): t/a = {wall / a:.2f}")
    wall = median_time(realistic_in_process_run(args.horizon), args.repeats)
    print(f"{'(q) realistic loop, pure cores':34s} {wall:9.2f} {1e6 * wall / steps:9.1f}")
    print(f"\na/d = {a / d:.2f}   (target <= 1.5)")
    print(f"c/a = {c / a:.2f}   (target >= 2, aim 3)")
    native = {
        "(e) native system, our master": lambda: median_time(
            master_run("gauss-seidel", args.horizon, NATIVE), args.repeats),
        "(f) native system, libcosim": lambda: median_libcosim(args.horizon, args.repeats,
                                                               NATIVE),
        "(g) auv-fmi run, paper.ssd": lambda: median_cli(SYSTEM, args.horizon, args.repeats),
        "(h) auv-fmi run, paper_native.ssd": lambda: median_cli(NATIVE, args.horizon,
                                                                args.repeats),
    }
    print(f"\nnative system (C plant, C controller, C reference)\n{'run':34s} "
          f"{'wall [s]':>9s} {'us/step':>9s}")
    for name, measure_wall in native.items():
        walls[name[:3]] = wall = measure_wall()
        print(f"{name:34s} {wall:9.2f} {1e6 * wall / steps:9.1f}")
    e, f, g, h = (walls[k] for k in ("(e)", "(f)", "(g)", "(h)"))
    startup = statistics.median(cli_run_wall(NATIVE, 300.0) for _ in range(5))
    began = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    bare = time.perf_counter() - began
    print(f"{'(s) start-up: whole run, median of 5':34s} {startup:9.2f}   auv-fmi run "
          f"systems/paper_native.ssd, 300 s (target <= 0.40 s; python -c pass: {bare:.2f} s)")
    print(f"\nh/g = {h / g:.2f}   (target <= 0.2: the native system's whole run against the "
          "pythonfmu system's)")
    print(f"e/f = {e / f:.2f}   (target <= 1: our master against libcosim on the native "
          "FMUs)")
    isolated = {
        "(i) paper.ssd, isolated": lambda: median_time(
            master_run("gauss-seidel", args.horizon, isolate=True), args.repeats),
        "(j) paper_native.ssd, isolated": lambda: median_time(
            master_run("gauss-seidel", args.horizon, NATIVE, isolate=True), args.repeats),
    }
    print(f"\ncrash isolation (the FMU calls in a forked child, master.isolation; (g) and (h) "
          f"isolate too)\n{'run':34s} {'wall [s]':>9s} {'us/step':>9s}")
    for name, measure_wall in isolated.items():
        walls[name[:3]] = wall = measure_wall()
        print(f"{name:34s} {wall:9.2f} {1e6 * wall / steps:9.1f}")
    i, j = walls["(i)"], walls["(j)"]
    print(f"\ni/a = {i / a:.3f}   j/e = {j / e:.3f}   (target <= 1.10: isolation's cost)")
    xyz = ["plant.x", "plant.y", "plant.z"]
    print(f"\nthe native system against a plain C loop on the same FMUs (auv_fmi/runners/"
          f"loop_host.c), median of {args.repeats}, side by side:\n{'run':44s} "
          f"{'us/step':>9s}  final plant x, y, z")
    c_loop, master_xyz, master_all = [], [], []
    for _ in range(args.repeats):
        c_loop.append(plain_loop(NATIVE, args.horizon, xyz))
        master_xyz.append(master_final(NATIVE, args.horizon, xyz, False))
        master_all.append(master_final(NATIVE, args.horizon, xyz, True))
    rows = {"(k) plain C loop, no recording": c_loop,
            "(l) our master, x, y, z recorded": master_xyz,
            "(m) our master, every output recorded": master_all}
    per = {}
    for name, measured in rows.items():
        per[name[:3]] = us = statistics.median(m[0] for m in measured)
        final = ", ".join(f"{v:.12f}" for v in measured[0][1])
        print(f"{name:44s} {us:9.2f}  {final}")
    k_, l_, m_ = per["(k)"], per["(l)"], per["(m)"]
    print(f"\nl/k = {l_ / k_:.2f}   (target <= 2)   m/k = {m_ / k_:.2f}   (target <= 3); "
          "(l), (m): the whole simulate() call (reading, loading, set-up, the run)")
    realistic = {
        "(n) realistic_native.ssd, our master": lambda: median_time(
            master_run("gauss-seidel", args.horizon, REALISTIC_NATIVE), args.repeats),
        "(o) realistic_native.ssd, isolated": lambda: median_time(
            master_run("gauss-seidel", args.horizon, REALISTIC_NATIVE, isolate=True),
            args.repeats),
    }
    print(f"\nthe realistic loop's C twins (7 FMUs, results streamed; docs/native.md)\n"
          f"{'run':34s} {'wall [s]':>9s} {'us/step':>9s}")
    for name, measure_wall in realistic.items():
        wall = measure_wall()
        print(f"{name:34s} {wall:9.2f} {1e6 * wall / steps:9.1f}")
    wall = median_time(master_run("gauss-seidel", args.horizon, BLUEROV2_NATIVE),
                       args.repeats)
    print(f"\nthe BlueROV2 Heavy, 6-DOF, through its eight thrusters (6 C FMUs; "
          f"docs/vehicles.md)\n{'(r) bluerov2_6dof_native.ssd':34s} {wall:9.2f} "
          f"{1e6 * wall / steps:9.1f}   (target < 1 s for 300 s)")
    if not args.quick:
        wall, lead = monte_carlo()
        print(f"{'(p) Monte Carlo, ARC and LOS + PID':34s} {wall:9.2f}  400 runs of 300 s on 2 "
              f"workers ({wall / 400:.2f} s per run), seed 1: {lead}")
        print("\ncost against the horizon, (a) Gauss-Seidel:")
        base = None
        for horizon in (100.0, 300.0, 1000.0):
            n = round(horizon / STEP)
            per_step = 1e6 * median_time(master_run("gauss-seidel", horizon), args.repeats) / n
            base = base or per_step
            print(f"  {horizon:6g} s: {per_step:7.1f} us/step ({100 * (per_step / base - 1):+.1f} %"
                  " against 100 s)")
        from memory import measure

        with tempfile.TemporaryDirectory() as folder:
            r = measure(3600.0, Path(folder))
        print(f"\npeak RSS of the 3600 s run: {r['peak_rss_mb']:.1f} MB (target <= 200 MB), "
              f"NaN in results: {'yes' if r['nan'] else 'no'}")
    print(f"\nwhere the time goes in (a), cProfile of a {min(args.horizon, 60.0):g} s run "
          "(profiling inflates Python-heavy parts):")
    for name, seconds, share in profile(min(args.horizon, 60.0)):
        print(f"  {name:54s} {seconds:6.2f} s {share:5.1f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
