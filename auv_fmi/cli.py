"""Command line: ``auv-fmi build | run | sweep | report | plot | pack | info |
check-native | ablation | realism | plant-demo``."""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import sys
import time
from pathlib import Path

AUV_COLUMNS = ("plant.x", "plant.y", "plant.z", "reference.x_d", "reference.y_d",
               "reference.z_d", "controller.tau_u", "controller.tau_r", "controller.tau_w")


def parse_assignment(text: str) -> tuple[str, str]:
    """``component.name=value`` -> (``component.name``, the value as untyped text), which
    the master converts to the variable's type (Real, Integer, Boolean as true/false/1/0,
    Enumeration as item name or number, String as it is) and checks against its
    bounds."""
    from master.validation import Text

    key, sep, raw = text.partition("=")
    if not sep or "." not in key:
        raise argparse.ArgumentTypeError(f"expected component.name=value, got {text!r}")
    return key.strip(), Text(raw)


def _fail(command: str, error: Exception, code: int = 1) -> int:
    print(f"auv-fmi {command}: {error.args[0] if error.args else error}", file=sys.stderr)
    return code


# ---------------------------------------------------------------------------- build
def _build(args: argparse.Namespace) -> int:
    from auv_fmi.packaging.build import BuildError, build_all, build_edition

    try:
        built = (build_all(Path(args.out), status_bridge=args.status_bridge)
                 if args.fmi_version is None else
                 build_edition(Path(args.out), args.fmi_version, args.status_bridge))
        for fmu in built:
            print(f"built {fmu}")
    except BuildError as error:
        return _fail("build", error)
    return 0


# ---------------------------------------------------------------------------- export
def _export(args: argparse.Namespace) -> int:
    from auv_fmi.packaging.export import BuildError, export
    from auv_fmi.packaging.osp_groups import file_name

    try:
        fmu = export(Path(args.script), Path(args.out),
                     tuple(Path(p) for p in args.project_files), args.fmi_version, args.osp,
                     args.class_name, args.state)
    except BuildError as error:
        return _fail("export", error)
    print(f"exported {fmu}")
    if args.osp:
        print(f"wrote {fmu.with_name(file_name(fmu.stem))}")
    return 0


# ---------------------------------------------------------------------------- run
def _write_info(path: Path, info: dict) -> None:
    """``run.json`` or ``sweep.json``: how the results were made."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(info, indent=2, default=str) + "\n")


def _rows(csv: Path) -> int:
    """Rows in a results file below its header (0 if there is no file)."""
    if not csv.is_file():
        return 0
    with csv.open() as f:
        return max(0, sum(1 for _ in f) - 1)


def _remove_if_empty(out: Path, existed: bool) -> None:
    """After a run that recorded nothing: no header-only results.csv, and no empty folder
    that the run created."""
    (out / "results.csv").unlink(missing_ok=True)
    if not existed and out.is_dir() and not any(out.iterdir()):
        out.rmdir()


#: s, how long one FMI call may take in a sweep before its run is ended (a hung FMU)
SWEEP_CALL_TIMEOUT = 300.0


def _seconds(text: str) -> float:
    value = float(text)
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text}: must be a number of seconds > 0")
    return value


def _factor(text: str) -> float:
    """A real-time factor: a finite number >= 0 (0: as fast as it can)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: not a number") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError(f"{text}: must be a finite number >= 0")
    return value


def isolation(parser: argparse.ArgumentParser, call_default: float | None) -> None:
    """--isolate / --no-isolate, --timeout, --call-timeout (master.isolation)."""
    parser.add_argument("--isolate", action=argparse.BooleanOptionalAction, default=True,
                        help="call the FMUs in a child process, so that an FMU that crashes "
                             "or hangs ends only its run (the default); --no-isolate: in "
                             "this process")
    parser.add_argument("--timeout", type=_seconds, metavar="SECONDS",
                        help="end a run that takes longer (default: none)")
    parser.add_argument("--call-timeout", type=_seconds, default=call_default,
                        metavar="SECONDS",
                        help="end a run whose FMU does not return from one call within this "
                             f"(default: {'none' if call_default is None else call_default})")
    parser.set_defaults(call_default=call_default)


def _timeouts_refused(command: str, args: argparse.Namespace, in_process: bool = False
                      ) -> int | None:
    """Exit 2 if --timeout or --call-timeout is given without isolation, else None."""
    given = args.timeout is not None or args.call_timeout != args.call_default
    if given and (in_process or not args.isolate):
        return _fail(command, ValueError("--timeout and --call-timeout need the FMUs in a "
                                         "child process: drop --no-isolate / --in-process"), 2)
    return None


STRICT_HELP = ("refuse an FMU whose modelDescription.xml breaks a rule of the FMI standard "
               "(default: run it, with a warning, where that is unambiguous)")


def _run(args: argparse.Namespace) -> int:
    from auv_fmi.running.progress import ProgressBar
    from master import simulate
    from master.csv_stream import CsvStreamError
    from master.errors import Interrupted, MasterError, SimulationError
    from master.isolation import FmuCrashError
    from master.pacing import line as pacing_line

    out = Path(args.out)
    if args.system is None and args.in_process:
        args.system = "systems/paper.ssd"
    if args.system is None:
        return _fail("run", ValueError("give a system file (.ssd, .ssp or .fmu)"), 2)
    refused: tuple = ()  # errors that mean "cannot be run this way": exit 2
    if args.in_process:
        from auv_fmi.running.in_process import InProcessError, simulate

        refused = (InProcessError,)
    refused_timeouts = _timeouts_refused("run", args, args.in_process)
    if refused_timeouts is not None:
        return refused_timeouts
    if args.real_time is not None and args.in_process:
        return _fail("run", ValueError("--real-time paces the co-simulation master: drop "
                                       "--in-process"), 2)
    order = args.order.replace(",", " ").split() if args.order else None
    bar = ProgressBar(quiet=args.quiet > 0)
    began = time.monotonic()
    existed = out.exists()
    try:
        results = simulate(args.system, stop_time=args.stop_time, step=args.step,
                           algorithm=args.algorithm, parameters=dict(args.param),
                           parameter_files=args.parameters, order=order,
                           record=args.record.split(",") if args.record else None,
                           output_interval=args.output_interval,
                           **({"component_steps": dict(args.component_step)}
                              if args.component_step else {}),
                           **({"strict": True} if args.strict else {}),
                           **({"isolate": True, "timeout": args.timeout,
                               "call_timeout": args.call_timeout}
                              if args.isolate and not args.in_process else {}),
                           **({"real_time": args.real_time}
                              if args.real_time is not None else {}),
                           results_file=out / "results.csv", keep=True,
                           progress=bar if bar.enabled else None)
    except Interrupted as error:
        bar.close()
        print(f"auv-fmi run: {error}; the results up to there are in {out / 'results.csv'}",
              file=sys.stderr)
        return 130
    except refused as error:
        bar.close()
        if _rows(out / "results.csv") == 0:
            _remove_if_empty(out, existed)
        return _fail("run", error, 2)
    except CsvStreamError as error:  # the child writing results.csv failed
        bar.close()
        return _fail("run", error)
    except FmuCrashError as error:  # its message says what the results file holds
        bar.close()
        if _rows(out / "results.csv") == 0:
            _remove_if_empty(out, existed)
        elif error.results is not None:  # how the run ended, beside the rows it kept
            _write_info(out / "run.json", error.results.info)
        return _fail("run", MasterError(error.args[0]))
    except MasterError as error:
        bar.close()
        kept = ""
        csv = out / "results.csv"
        rows = _rows(csv)
        if isinstance(error, SimulationError) and rows > 0:
            kept = f" ({rows} rows recorded before the error are in {csv})"
        elif rows == 0:
            _remove_if_empty(out, existed)
        return _fail("run", MasterError(f"{error.args[0]}{kept}"))
    bar.close()
    info = results.info
    out.mkdir(parents=True, exist_ok=True)
    _write_info(out / "run.json", info)
    wall = time.monotonic() - began
    how = info["algorithm"]
    if how == "gauss-seidel":
        how += f", order {' -> '.join(info['order'])}"
    print(f"{info['system']}: {how}, "
          f"{info['stop_time'] - info['start_time']:g} s at {info['step']:g} s in "
          f"{wall:.1f} s wall; wrote {out / 'results.csv'}")
    if "real_time" in info:
        print(pacing_line(info["real_time"]))
    if "component" in info.get("ended_by", {}):
        ended = info["ended_by"]
        print(f"component {ended['component']} ended the simulation itself at t = "
              f"{ended['time']:g} s (fmi2Terminated); the results stop there")
    if all(name in ["time", *results.names] for name in AUV_COLUMNS):
        # the rows in memory are the file's (written with repr): no need to read it back
        return _report(out, args.window, (results, info.get("parameters", {})))
    return 0


# ---------------------------------------------------------------------------- report, plot
def _load(out: Path):
    """results.csv and the parameter values in run.json of a run folder."""
    from master.results import read_csv

    csv = out / "results.csv"
    if not csv.is_file():
        raise FileNotFoundError(f"{csv} does not exist (run 'auv-fmi run ... --out {out}')")
    results = read_csv(csv)
    missing = [n for n in AUV_COLUMNS if n not in results]
    if missing:
        raise KeyError(f"{csv} is not an AUV run: no column {missing[0]}")
    info_file = out / "run.json"
    info = json.loads(info_file.read_text()) if info_file.is_file() else {}
    return results, info.get("parameters", {})


def _report(out: Path, window: tuple[float, float | None] | None = None,
            run: tuple | None = None) -> int:
    """Metrics of the run in ``out``, from ``run`` = (results, parameter values) when
    given, else from its results.csv and run.json."""
    from auv_fmi.running.report import run_metrics, summary, write_metrics

    try:
        results, parameters = run if run is not None else _load(out)
        metrics = run_metrics(results, parameters, window)
    except (FileNotFoundError, KeyError, ValueError) as error:
        return _fail("report", error, 2)
    write_metrics(out / "metrics.json", metrics)
    print(summary(metrics))
    if "true_W_plus_sigma_w" in metrics and "mean_W_plus_sigma_w_hat" in metrics:
        print(f"true values: sigma_u {metrics['true_sigma_u']:g} N, sigma_v "
              f"{metrics['true_sigma_v']:g} N, W + sigma_w {metrics['true_W_plus_sigma_w']:g} N")
    print(f"wrote {out / 'metrics.json'}")
    return 0


def _plot(args: argparse.Namespace) -> int:
    from auv_fmi.running.plots import plot_all
    from auv_fmi.running.report import true_values

    out = Path(args.dir)
    try:
        results, parameters = _load(out)
    except (FileNotFoundError, KeyError, ValueError) as error:
        return _fail("plot", error, 2)
    for path in plot_all(results, true_values(parameters), out):
        print(f"wrote {path}")
    return 0


def _pack(args: argparse.Namespace) -> int:
    from auv_fmi.packaging.pack import pack
    from master.errors import MasterError

    try:
        print(f"wrote {pack(Path(args.system), args.out)}")
    except (MasterError, FileNotFoundError, ValueError) as error:
        return _fail("pack", error)
    return 0


def _check_native(args: argparse.Namespace) -> int:
    from auv_fmi.runners.native import NativeHostError, check_native, plain_pythonfmu

    if args.platform or args.fmu.endswith(".ssd"):
        return _check_platforms(args)
    try:
        done = check_native(Path(args.fmu), steps=args.steps or 1000, step=args.step)
    except NativeHostError as error:
        return _fail("check-native", error)
    sys.stderr.write(done.stderr)
    sys.stdout.write(done.stdout)
    if done.returncode != 0:
        hint = ""
        if plain_pythonfmu(Path(args.fmu)):
            hint = ("\nIt is a plain pythonfmu FMU: its binary needs a Python the host has "
                    "loaded already. `auv-fmi export SCRIPT.py` packages the same slave with "
                    "a launcher that starts its own Python and reports the slave's errors "
                    "as fmi2Error (docs/exporting.md).")
        return _fail("check-native", RuntimeError(
            f"{args.fmu} failed in the native host (exit code {done.returncode}); the "
            f"FMU's messages are above{hint}"))
    print(f"{args.fmu}: loads, runs and exits cleanly in a native host without Python "
          "settings")
    return 0


#: the bounds of a platform's run against the Linux x86_64 one (docs/importing.md)
POSITION_BOUND, THRUST_BOUND = 1e-9, 1e-6


def _check_platforms(args: argparse.Namespace) -> int:
    """check-native on other platforms: the loop host there, against Linux x86_64."""
    from auv_fmi.runners.native import NativeHostError
    from auv_fmi.runners.platforms import PLATFORMS, check_platforms
    from master.errors import MasterError

    platforms = [p for p in PLATFORMS if p != "linux64"] if "all" in (args.platform or []) \
        else list(dict.fromkeys(args.platform or ["linux64"]))
    stop = args.steps * args.step if args.steps is not None else None
    try:
        reference, comparisons = check_platforms(Path(args.fmu), platforms, stop)
    except (NativeHostError, MasterError, OSError) as error:
        return _fail("check-native", error)
    print(f"{args.fmu}: linux64 loop host, {len(reference.values)} outputs, "
          f"{reference.us_per_step:.2f} us per step")
    failed = []
    for comparison in comparisons:
        print(comparison.line())
        if not (comparison.largest_position <= POSITION_BOUND
                and comparison.largest_thrust <= THRUST_BOUND):
            failed.append(comparison.platform)
    if failed:
        return _fail("check-native", RuntimeError(
            f"{', '.join(failed)}: beyond {POSITION_BOUND:g} m or {THRUST_BOUND:g} N of "
            "the linux64 binaries"))
    return 0


def _info(args: argparse.Namespace) -> int:
    from auv_fmi.running.api import describe
    from master.errors import MasterError

    try:
        rows, problems = describe(args.system, args.strict)
    except MasterError as error:
        return _fail("info", error)
    if args.causality:
        rows = [r for r in rows if r["causality"] == args.causality]
    columns = ("name", "type", "causality", "variability", "unit", "value", "min", "max")
    for component in dict.fromkeys(r["component"] for r in rows):
        group = [r for r in rows if r["component"] == component]
        counts = {}
        for r in group:
            counts[r["causality"]] = counts.get(r["causality"], 0) + 1
        print(f"{component}: " + ", ".join(f"{n} {c}" for c, n in counts.items()))
        for problem in problems.get(component, []):
            print(f"  warning: breaks the FMI standard: {problem}")
        cells = [[("" if r[c] is None else str(r[c])) for c in columns] for r in group]
        widths = [max(len(c), *(len(row[i]) for row in cells)) for i, c in enumerate(columns)]
        print("  " + "  ".join(c.ljust(w) for c, w in zip(columns, widths)).rstrip())
        for row in cells:
            print("  " + "  ".join(v.ljust(w) for v, w in zip(row, widths)).rstrip())
    return 0


def _component_step(text: str) -> tuple[str, float]:
    name, _, value = text.partition("=")
    try:
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected NAME=H (H in seconds), got {text!r}"
                                         ) from None


def _window(text: str) -> tuple[float, float | None]:
    from auv_fmi.running.metrics import parse_window

    try:
        return parse_window(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def _variation(text: str):
    from auv_fmi.studies.sweep.sampling import parse_variation

    try:
        return parse_variation(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def sweep_tables(parser: argparse.ArgumentParser) -> None:
    """The options of a sweep's summary tables (sweep, and report of a sweep's folder)."""
    parser.add_argument("--threshold", type=float, action="append",
                        help="max horizontal error counted as tracking [m] (default 0.02; "
                             "repeatable: the first is the summary's, every one a column "
                             "of the --by tables)")
    parser.add_argument("--by", action="append", default=[], metavar="COLUMN[/COLUMN]=EDGES",
                        help="also a table of the runs split by a varied parameter or a "
                             "ratio of two, at these edges, e.g. "
                             "plant.m_u/plant.m_v=0.7,0.85,1,1.2 (repeatable)")
    parser.add_argument("--yaw-rate-bound", type=float, metavar="N_M_PER_S",
                        help="in the --by tables, the share of runs whose mean absolute "
                             "yaw-moment rate is within this")


def _sweep_summary(rows: list[dict], names: list[str], args: argparse.Namespace) -> str:
    """The summary tables of a sweep's rows, with the --by tables."""
    from auv_fmi.studies.sweep.report import parse_split, split_table, summary_tables

    thresholds = args.threshold or [0.02]
    text = summary_tables(rows, names, thresholds[0])
    for spec in args.by:
        numerator, denominator, edges = parse_split(spec)
        text += "\n" + split_table(rows, numerator, denominator, edges, thresholds,
                                   args.yaw_rate_bound)
    return text


def _report_command(args: argparse.Namespace) -> int:
    """report: a run's metrics, or a sweep folder's tables from its runs.csv."""
    out = Path(args.dir)
    if not (out / "runs.csv").is_file():
        if args.by or args.yaw_rate_bound is not None or args.threshold:
            return _fail("report", ValueError(
                f"{out} holds no runs.csv: --threshold, --by and --yaw-rate-bound are for "
                "a sweep's folder"), 2)
        return _report(out, args.window)
    from auv_fmi.studies.sweep.report import read_runs

    try:
        rows = read_runs(out / "runs.csv")
        info = json.loads((out / "sweep.json").read_text()) if (out / "sweep.json").is_file() \
            else {}
        names = [v.split("=")[0] for v in info.get("vary", [])] + list(info.get("fixed", {}))
        tables = _sweep_summary(rows, names, args)
    except (KeyError, ValueError, OSError) as error:
        return _fail("report", error, 2)
    (out / "summary.md").write_text(tables)
    print(tables, end="")
    print(f"wrote {out / 'summary.md'}")
    return 0


def _sweep(args: argparse.Namespace) -> int:
    from auv_fmi.running.progress import ProgressBar
    from auv_fmi.studies import sweep as sweeping
    from auv_fmi.studies.sweep.report import parse_split, plot_sweep, write_runs
    from master.errors import MasterError

    # dask sets its loggers to info when it is imported: follow -v/-q instead
    logging.getLogger("distributed").setLevel(logging.getLogger().level)
    systems = [*args.systems, *args.system]
    if args.workers < 1:
        return _fail("sweep", ValueError(f"--workers {args.workers}: must be >= 1"), 2)
    refused_timeouts = _timeouts_refused("sweep", args)
    if refused_timeouts is not None:
        return refused_timeouts
    settings = sweeping.RunSettings(args.stop_time, args.step, args.algorithm, args.strict,
                                    args.isolate, args.timeout,
                                    args.call_timeout if args.isolate else None)
    try:
        for spec in args.by:  # refused before any run, not after them
            parse_split(spec)
        plan = sweeping.plan(systems, args.vary, args.samples, args.seed, dict(args.param),
                             settings, args.window)
    except (MasterError, ValueError, FileNotFoundError) as error:
        return _fail("sweep", error, 2)
    for system, names in plan.recorded.items():
        missing = [n for n in AUV_COLUMNS if n not in names]
        if missing:
            return _fail("sweep", ValueError(
                f"{system} is not an AUV system: it has no output {missing[0]} (the sweep "
                "reports tracking metrics)"), 2)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    names = list(dict.fromkeys([*(v.name for v in plan.variations), *plan.fixed]))
    total = len(systems) * args.samples
    failed = 0
    bar = ProgressBar(delay=0.0, describe=lambda done, _, runs: (
        f"{done:.0f}/{runs:.0f} runs, {failed} failed"), quiet=args.quiet > 0)
    rows: list[dict] = []
    began = time.monotonic()
    where = args.scheduler or f"a local cluster of {args.workers} worker processes"
    print(f"sweep: {total} runs ({args.samples} parameter sets x {len(systems)} systems, "
          f"seed {args.seed}) on {where}", flush=True)
    interrupted = False
    try:
        with sweeping.cluster(args.workers, args.scheduler) as client:
            for row in sweeping.execute(plan, client):
                rows.append(row)
                failed += row["status"] != "ok"
                bar(len(rows), 0, total, force=True)
    except KeyboardInterrupt:
        interrupted = True
    except OSError as error:  # no scheduler at that address, cannot start workers
        bar.close()
        return _fail("sweep", OSError(f"cannot use the cluster ({where}): {error}"))
    finally:
        bar.close()
        rows = sweeping.ordered(plan, rows)
        csv = write_runs(rows, names, out / "runs.csv")
    wall = time.monotonic() - began
    info = {"systems": plan.systems, "samples": plan.samples, "seed": plan.seed,
            "vary": [v.text for v in plan.variations], "fixed": plan.fixed,
            "settings": vars(settings), "cluster": where, "runs": len(rows),
            "wall_time": wall}
    _write_info(out / "sweep.json", info)
    if interrupted:
        print(f"auv-fmi sweep: interrupted after {len(rows)} of {total} runs; they are in "
              f"{csv}", file=sys.stderr)
        return 130
    try:
        tables = _sweep_summary(rows, names, args)
    except ValueError as error:  # a --by column no system has: the rows are written
        return _fail("sweep", error, 2)
    (out / "summary.md").write_text(tables)
    plot = plot_sweep(rows, out / "sweep.png", (args.threshold or [0.02])[0])
    print(tables, end="")
    crashed = sum(1 for r in rows if r["status"] == "crashed")
    print(f"{len(rows)} runs in {wall:.1f} s wall, {failed - crashed} failed, {crashed} "
          f"crashed; wrote {csv}, "
          f"{out / 'summary.md'}, {plot}")
    return 1 if rows and failed == len(rows) else 0


def _realism(args: argparse.Namespace) -> int:
    from auv_fmi.studies import realism

    if args.workers < 1 or args.stop_time <= 60.0:
        return _fail("realism", ValueError("give --workers >= 1 and a --stop-time above "
                                           "the 60 s transient"), 2)
    print(realism.main(args.out, args.workers, args.stop_time, quiet=args.quiet > 0), end="")
    return 0


def _ablation(args: argparse.Namespace) -> int:
    from auv_fmi.studies import ablation

    which = "vehicles" if args.vehicles else "cases"
    table = ablation.table(ablation.run_all(workers=args.workers, table=which,
                                            quiet=args.quiet > 0))
    print(table)
    if args.out:
        Path(args.out).write_text(table + "\n")
    return 0


def _plant_demo(args: argparse.Namespace) -> int:
    from auv_fmi.studies import plant_demo

    fmu = Path(args.fmu)
    if not fmu.is_file():
        return _fail("plant-demo", FileNotFoundError(f"{fmu} does not exist (run "
                                                      "'auv-fmi build' first)"), 2)
    return plant_demo.main(fmu, args.stop_time)


# ---------------------------------------------------------------------------- parser
class _Help(argparse.HelpFormatter):
    """Shows an option's default after its help, unless the help already says it or
    there is none worth showing."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if "default" in text or not action.option_strings or action.default in (
                None, False, True, [], argparse.SUPPRESS):
            return text
        return f"{text} (default: %(default)s)"


def parser() -> argparse.ArgumentParser:
    """The argument parser of ``auv-fmi``."""
    from auv_fmi import __version__

    def verbosity(parser: argparse.ArgumentParser, default) -> None:
        parser.add_argument("-v", "--verbose", action="count", default=default,
                            help="more log output (FMU messages at info level with -v)")
        parser.add_argument("-q", "--quiet", action="count", default=default,
                            help="less log output")

    main = argparse.ArgumentParser(prog="auv-fmi", description=__doc__)
    main.add_argument("--version", action="version", version=f"auv-fmi {__version__}")
    verbosity(main, 0)
    common = argparse.ArgumentParser(add_help=False)  # -v / -q after the subcommand too
    verbosity(common, argparse.SUPPRESS)
    commands = main.add_subparsers(dest="command", required=True)
    add_parser = commands.add_parser

    def window(parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--window", type=_window, metavar="START:END",
                            help="time window of the tracking metrics [s], END empty for the "
                                 "end of the run (default: [60, T] if the run is longer than "
                                 "60 s, else its second half)")

    def command(name: str, **kwargs) -> argparse.ArgumentParser:
        return add_parser(name, parents=[common],
                          formatter_class=_Help, **kwargs)

    build = command("build", help="build every FMU of the project")
    build.add_argument("--out", default="fmus", help="folder for the FMUs (default: fmus)")
    build.add_argument("--no-status-bridge", dest="status_bridge", action="store_false",
                       help="keep pythonfmu's binary alone (errors then show as fmi2Discard)")
    build.add_argument("--fmi-version", choices=("2", "3"), default=None,
                       help="only the FMUs of this FMI version (3: the FMI 3.0 editions of "
                            "the pythonfmu FMUs, by pythonfmu3, and of the C FMUs); default: "
                            "both")
    build.set_defaults(run=_build)

    export = command("export", help="package a pythonfmu slave of your own as the "
                     "project's FMUs are: it then runs in every FMI host (docs/exporting.md)")
    export.add_argument("script", metavar="SCRIPT.py", help="the slave's script")
    export.add_argument("--project-files", nargs="+", action="extend", default=[],
                        metavar="PATH", help="folders and files the slave imports or reads, "
                                             "bundled into the FMU (as pythonfmu's)")
    export.add_argument("--out", default="fmus", help="folder for the FMU (default: fmus)")
    export.add_argument("--fmi-version", choices=("2", "3"), default="2",
                        help="FMI version (3: pythonfmu3, for a slave written on "
                             "fmu_common.slave.GuardedSlave; docs/exporting.md)")
    export.add_argument("--osp", action="store_true",
                        help="also write the OSP model description beside the FMU")
    export.add_argument("--class", dest="class_name", metavar="NAME",
                        help="the slave class, if the script has several")
    export.add_argument("--state", action="store_true",
                        help="declare the slave's registered variables all of its state: the "
                             "FMU then saves and restores it (a slave with its own "
                             "_get_fmu_state and _set_fmu_state gets FMU state anyway)")
    export.set_defaults(run=_export)

    run = command("run", help="co-simulate an SSP system or one FMU (or run it in-process)")
    run.add_argument("system", nargs="?", help="system file (.ssd, .ssp) or one FMU (.fmu)")
    run.add_argument("--stop-time", type=float, help="default: the system's")
    run.add_argument("--step", type=float, help="communication step [s]; default: the system's")
    run.add_argument("--algorithm", choices=("gauss-seidel", "jacobi"),
                     help="coupling algorithm (default: the system's: Jacobi for the Open "
                          "Simulation Platform's fixed step, else Gauss-Seidel)")
    run.add_argument("--order", help="Gauss-Seidel order, e.g. controller,plant,reference")
    run.add_argument("--param", action="append", type=parse_assignment, default=[],
                     metavar="COMPONENT.NAME=VALUE", help="override a parameter (repeatable)")
    run.add_argument("--parameters", action="append", default=[], metavar="FILE.ssv",
                     help="parameter values (names component.variable), repeatable")
    run.add_argument("--record", help="comma-separated component.variable to record "
                                      "(default: every output)")
    run.add_argument("--output-interval", type=float, help="multiple of the step")
    run.add_argument("--component-step", action="append", type=_component_step, default=[],
                     metavar="NAME=H", help="a component's own communication step, a whole "
                                            "multiple of the step (repeatable)")
    run.add_argument("--out", default="results/run", help="output folder")
    window(run)
    run.add_argument("--in-process", action="store_true",
                     help="run the system's components as their Python slaves in this "
                          "process, no FMI (system default: systems/paper.ssd)")
    run.add_argument("--strict", action="store_true", help=STRICT_HELP)
    run.add_argument("--real-time", nargs="?", const=1.0, type=_factor, metavar="FACTOR",
                     help="hold the run to the wall clock, FACTOR simulated seconds per "
                          "second (default 1; 0: as fast as it can, also where the system "
                          "file asks for real time); run.json gives the factor achieved "
                          "and the late steps")
    isolation(run, call_default=None)
    run.set_defaults(run=_run)

    sweep = command(
        "sweep", help="Monte Carlo sweep: many runs with sampled parameters, on dask")
    sweep.add_argument("systems", nargs="*", metavar="SYSTEM", help="system file(s)")
    sweep.add_argument("--system", action="append", default=[],
                       help="another system to compare, with the same parameter sets")
    sweep.add_argument("--samples", type=int, required=True, help="parameter sets to draw")
    sweep.add_argument("--vary", action="append", type=_variation, default=[],
                       metavar="COMPONENT.NAME=RANGE",
                       help="uniform within -30%%:+30%% or x0.5:x2 of the system's value, or "
                            "within low:high (repeatable)")
    sweep.add_argument("--param", action="append", type=parse_assignment, default=[],
                       metavar="COMPONENT.NAME=VALUE", help="a fixed value for every run")
    sweep.add_argument("--seed", type=int, default=1, help="of the sampling (default 1)")
    where = sweep.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                       help="worker processes of a local cluster (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="use the dask cluster at this scheduler address instead")
    sweep.add_argument("--stop-time", type=float, help="default: the system's")
    sweep.add_argument("--step", type=float, help="default: the system's")
    sweep.add_argument("--algorithm", choices=("gauss-seidel", "jacobi"),
                       help="default: the system's (see run --algorithm)")
    sweep.add_argument("--strict", action="store_true", help=STRICT_HELP)
    isolation(sweep, call_default=SWEEP_CALL_TIMEOUT)
    sweep_tables(sweep)
    sweep.add_argument("--out", default="results/sweep", help="output folder")
    window(sweep)
    sweep.set_defaults(run=_sweep)

    report = command("report", help="tracking metrics of a run -> metrics.json; of a "
                     "sweep's folder (its runs.csv) -> summary.md")
    report.add_argument("dir")
    window(report)
    sweep_tables(report)
    report.set_defaults(run=_report_command)

    plot = command("plot", help="the paper's figures of a run, as PNG")
    plot.add_argument("dir")
    plot.set_defaults(run=_plot)

    pack = command("pack", help="pack a .ssd and its FMUs into one .ssp archive")
    pack.add_argument("system")
    pack.add_argument("--out", required=True, help="the .ssp file to write")
    pack.set_defaults(run=_pack)

    info = command("info", help="list the components and variables of a system or an FMU: "
                                "causality, type, unit, value, bounds")
    info.add_argument("system", help="system file (.ssd, .ssp) or one FMU (.fmu)")
    info.add_argument("--causality", choices=("parameter", "calculatedParameter", "input",
                                              "output", "local", "independent"),
                      help="only variables of this causality")
    info.add_argument("--strict", action="store_true", help=STRICT_HELP)
    info.set_defaults(run=_info)

    native = command(
        "check-native", help="run an FMU in a native host (no Python) with a minimal "
                             "environment: does it load, run and exit cleanly here?")
    native.add_argument("fmu", help="an FMU, or a system (.ssd) of native FMUs")
    native.add_argument("--steps", type=int, help="default 1000 (with "
                        "--platform or a system: its DefaultExperiment unless given)")
    native.add_argument("--step", type=float, default=0.01, help="default 0.01 s")
    native.add_argument("--platform", action="append",
                        choices=["linux64", "win64", "aarch64-linux", "all"],
                        help="also run its binaries for this platform (win64 under wine64, "
                             "aarch64-linux under qemu-user) in the plain C loop and "
                             "compare every output with linux64's; repeatable")
    native.set_defaults(run=_check_native)

    ablation = command("ablation", help="the controller's ablation table")
    ablation.add_argument("--workers", type=int, default=2)
    ablation.add_argument("--vehicles", action="store_true",
                          help="the vehicles table instead: each vehicle with only its "
                               "values and thrust limits set on the controller")
    ablation.add_argument("--out", help="also write the table to this file")
    ablation.set_defaults(run=_ablation)

    realism = command("realism", help="the tables of docs/realism.md: ARC against LOS + PID "
                      "over sensor noise, thrust lag and controller period")
    realism.add_argument("--workers", type=int, default=2)
    realism.add_argument("--stop-time", type=float, default=300.0)
    realism.add_argument("--out", help="also write the tables to this file")
    realism.set_defaults(run=_realism)

    demo = command("plant-demo", help="simulate AUVPlant.fmu alone with fmpy")
    demo.add_argument("--fmu", default="fmus/AUVPlant.fmu")
    demo.add_argument("--stop-time", type=float, default=60.0)
    demo.set_defaults(run=_plant_demo)
    return main


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    level = logging.WARNING - 10 * args.verbose + 10 * args.quiet
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    return args.run(args)


def entry() -> None:
    """The ``auv-fmi`` console script: :func:`main`, then leave without Python's
    interpreter teardown.

    pythonfmu 0.7's binary releases its static Python state twice when the process exits
    (from the C++ exit handlers, then again from its library destructor): seen here as
    an intermittent glibc abort ("corrupted double-linked list", exit 134) after a run
    had finished and written everything. Our FMUs' status bridge prevents that
    (fmu_common/status_bridge.c), but a pythonfmu FMU from elsewhere still has it. Every
    file is closed by then, so the process flushes its streams and exits with the
    command's status directly."""
    try:
        code = main()
    except SystemExit as exit_:  # argparse errors, --help
        code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 2)
    except KeyboardInterrupt:
        code = 130
    except BrokenPipeError:  # the reader went away (auv-fmi info ... | head): not an error
        code = 0
    logging.shutdown()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (BrokenPipeError, ValueError):
            pass
    os._exit(code)


if __name__ == "__main__":
    entry()
