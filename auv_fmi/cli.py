"""Command line: ``auv-fmi build | run | ablation | plant-demo``."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path


def _build(args: argparse.Namespace) -> int:
    from auv_fmi.build import BuildError, build_all

    try:
        for fmu in build_all(Path(args.out), status_bridge=args.status_bridge):
            print(f"built {fmu}")
    except BuildError as error:
        print(f"auv-fmi build: {error}", file=sys.stderr)
        return 1
    return 0


def _plant_demo(args: argparse.Namespace) -> int:
    from auv_fmi import plant_demo

    fmu = Path(args.fmu)
    if not fmu.is_file():
        print(f"auv-fmi plant-demo: {fmu} does not exist (run 'auv-fmi build' first)",
              file=sys.stderr)
        return 2
    return plant_demo.main(fmu, args.stop_time)


def parse_assignment(text: str) -> tuple[str, float | bool]:
    """``component.name=value`` -> (``component.name``, value); true/false are Booleans."""
    key, sep, raw = text.partition("=")
    if not sep or "." not in key:
        raise argparse.ArgumentTypeError(f"expected component.name=value, got {text!r}")
    if raw.strip().lower() in ("true", "false"):
        return key.strip(), raw.strip().lower() == "true"
    try:
        return key.strip(), float(raw)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{key}: value {raw!r} is not a number") from None


def _run(args: argparse.Namespace) -> int:
    if not args.in_process:
        print("auv-fmi run: co-simulation of a system file is not available yet; "
              "use --in-process", file=sys.stderr)
        return 2
    from auv_fmi.closed_loop import Scenario, simulate, with_parameters
    from auv_fmi.metrics import tracking_metrics
    from auv_fmi.report import summary, write_metrics
    from auv_fmi.vehicles import VEHICLES, controller_for
    from master.results import write_csv

    vehicle = VEHICLES[args.vehicle]
    scenario = Scenario(vehicle=vehicle, controller=controller_for(vehicle),
                        stop_time=args.stop_time, step=args.step)
    try:
        scenario = with_parameters(scenario, dict(args.param))
        results = simulate(scenario)
    except (KeyError, ValueError) as error:
        print(f"auv-fmi run: {error.args[0] if error.args else error}", file=sys.stderr)
        return 2
    out = Path(args.out)
    write_csv(out / "results.csv", results)
    metrics = tracking_metrics(results)
    write_metrics(out / "metrics.json", metrics)
    print(f"in-process closed loop, {args.stop_time:g} s at {args.step:g} s: "
          f"wrote {out / 'results.csv'} and {out / 'metrics.json'}")
    print(summary(metrics))
    return 0


def _ablation(args: argparse.Namespace) -> int:
    from auv_fmi import ablation

    table = ablation.table(ablation.run_all(workers=args.workers))
    print(table)
    if args.out:
        Path(args.out).write_text(table + "\n")
    return 0


def parser() -> argparse.ArgumentParser:
    """The argument parser of ``auv-fmi``."""
    main = argparse.ArgumentParser(prog="auv-fmi", description=__doc__)
    main.add_argument("-v", "--verbose", action="count", default=0, help="more log output")
    commands = main.add_subparsers(dest="command", required=True)

    build = commands.add_parser("build", help="build every FMU of the project")
    build.add_argument("--out", default="fmus", help="folder for the FMUs (default: fmus)")
    build.add_argument("--no-status-bridge", dest="status_bridge", action="store_false",
                       help="keep pythonfmu's binary alone (errors then show as fmi2Discard)")
    build.set_defaults(run=_build)

    run = commands.add_parser("run", help="run the paper scenario")
    run.add_argument("--in-process", action="store_true",
                     help="call the three pure cores directly, no FMI (the ground truth)")
    run.add_argument("--stop-time", type=float, default=300.0)
    run.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    run.add_argument("--vehicle", choices=("do_jiang", "bluerov2"), default="do_jiang",
                     help="plant parameter set (and matching controller damping and bounds)")
    run.add_argument("--param", action="append", type=parse_assignment, default=[],
                     metavar="COMPONENT.NAME=VALUE", help="override a parameter (repeatable)")
    run.add_argument("--out", default="results/in_process", help="output folder")
    run.set_defaults(run=_run)

    ablation = commands.add_parser("ablation", help="the controller's ablation table")
    ablation.add_argument("--workers", type=int, default=2)
    ablation.add_argument("--out", help="also write the table to this file")
    ablation.set_defaults(run=_ablation)

    demo = commands.add_parser("plant-demo", help="simulate AUVPlant.fmu alone with fmpy")
    demo.add_argument("--fmu", default="fmus/AUVPlant.fmu")
    demo.add_argument("--stop-time", type=float, default=60.0)
    demo.set_defaults(run=_plant_demo)
    return main


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    logging.basicConfig(level=logging.WARNING - 10 * args.verbose,
                        format="%(levelname)s %(name)s: %(message)s")
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
