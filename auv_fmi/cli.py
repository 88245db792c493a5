"""Command line: ``auv-fmi build | plant-demo``."""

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
