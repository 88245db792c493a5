"""The platform table of docs/importing.md: every C FMU, in both FMI editions, on win64
(under wine64) and aarch64-linux (under qemu-user) against its linux64 binary, the largest
difference of its outputs alone in the native host (FMI 2.0: fmi2_host.c, 1000 steps at the
paper's ports at rest) and in the closed loops of systems/paper_native.ssd and
systems/realistic_native.ssd, 300 s (FMI 3.0: the same systems with the editions).

Prints figures (a Markdown table); tests/test_platforms.py holds the bounds.
Usage: python benchmarks/platform_table.py
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from auv_fmi.packaging.build import C_FMUS, c_fmu_version, with_fmi3_editions  # noqa: E402
from auv_fmi.runners.native import missing_tools  # noqa: E402
from auv_fmi.runners.platforms import compare, run_alone, run_loop  # noqa: E402

OTHERS = ("win64", "aarch64-linux")
SYSTEMS = ("paper_native.ssd", "realistic_native.ssd")


def alone(identifier: str, platform: str, work: Path) -> float:
    """The FMU alone in the native host on linux64 and on ``platform``: the largest
    output difference."""
    from fmpy import extract

    from tests.test_native_host import PAPER_INPUTS

    folder = Path(extract(str(ROOT / "fmus" / f"{identifier}.fmu"), str(work / identifier)))
    ours = run_alone(folder, "linux64", work, PAPER_INPUTS)
    theirs = run_alone(folder, platform, work, PAPER_INPUTS)
    return max(abs(ours[vr] - theirs[vr]) for vr in ours)


def in_loops(work: Path) -> dict[tuple[str, str], float]:
    """(FMU identifier, platform) -> the largest difference of its outputs in the loops."""
    systems = work / "systems"
    systems.mkdir()
    os.symlink(ROOT / "fmus", work / "fmus")
    paths = []
    for name in SYSTEMS:
        text = (ROOT / "systems" / name).read_text()
        (systems / name).write_text(text)
        (systems / name.replace(".ssd", "_fmi3.ssd")).write_text(with_fmi3_editions(text))
        paths += [systems / name, systems / name.replace(".ssd", "_fmi3.ssd")]
    found: dict[tuple[str, str], float] = {}
    for path in paths:
        from master import Runner

        with Runner(path) as runner:
            fmus = {name: c.fmu.stem for name, c in runner.description.components.items()}
        reference = run_loop(path, "linux64", 300.0, work)
        for platform in OTHERS:
            comparison = compare(reference, run_loop(path, platform, 300.0, work))
            print(f"{path.name}: {comparison.line()}", file=sys.stderr)
            for component, difference in comparison.by_component.items():
                key = (fmus[component], platform)
                found[key] = max(found.get(key, 0.0), difference)
    return found


def main() -> int:
    for platform in OTHERS:
        missing = missing_tools(platform)
        if missing:
            print(f"platform_table: {missing}", file=sys.stderr)
            return 1
    with tempfile.TemporaryDirectory(prefix="platform_table_") as folder:
        work = Path(folder)
        loops = in_loops(work)
        print("| FMU | FMI | linux64 / x86_64-linux | win64 / x86_64-windows, under wine64 "
              "| aarch64-linux, under qemu-aarch64 |")
        print("|---|---|---|---|---|")
        for identifier in C_FMUS:
            version = c_fmu_version(identifier)
            cells = []
            for platform in OTHERS:
                parts = []
                if version == "2.0":
                    parts.append(f"alone {alone(identifier, platform, work):.3g}")
                parts.append(f"in the loops {loops[(identifier, platform)]:.3g}")
                cells.append(", ".join(parts))
            checks = "fmpy validate, fmutool -check, native host, valgrind" if version == "2.0" \
                else "fmpy validate, fmutool -check, the C loop, valgrind in it"
            print(f"| {identifier} | {version} | the reference ({checks}) | {cells[0]} | "
                  f"{cells[1]} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
