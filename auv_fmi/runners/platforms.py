"""The C FMUs' binaries for each platform stepped where they run: a system of native FMUs
(or one FMU alone) in the plain C loop of ``loop_host.c``, built for Linux x86_64, for
Windows x86_64 (mingw-w64, run under wine64) and for Linux aarch64 (the GNU cross-compiler,
run under qemu-user), each loading its own platform's binaries; every Real output at the
end compared with the Linux x86_64 run's.

``auv-fmi check-native SYSTEM_OR_FMU --platform win64`` uses it (docs/importing.md,
"Platforms"); tests/test_platforms.py runs it on the paper's and the realistic loop's
native systems, in both FMI editions.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from auv_fmi.runners.native import (
    HOST_PLATFORMS,
    NativeHostError,
    compile_host,
    emulator,
    host_path,
    missing_tools,
)

SOURCE = Path(__file__).with_name("loop_host.c")
PLATFORMS = tuple(HOST_PLATFORMS)  # linux64 (the reference), win64, aarch64-linux
#: variables whose differences are reported in metres and newtons (the issue's bounds)
POSITIONS = ("x", "y", "z")
THRUSTS = ("tau_u", "tau_r", "tau_w", "tau_u_actual", "tau_r_actual", "tau_w_actual")


@dataclass
class LoopRun:
    """What one run of the loop host printed."""

    platform: str
    us_per_step: float
    values: dict[str, float]  # "component.variable" -> its value at the end


@dataclass
class Comparison:
    """One platform's run against the Linux x86_64 run of the same loop."""

    platform: str
    outputs: int
    identical: int  # outputs equal to the bit
    largest: float  # largest absolute difference of any output
    largest_position: float  # of the outputs named x, y, z [m]
    largest_thrust: float  # of the thrust outputs [N, N m]
    worst: str  # the output with the largest difference
    by_component: dict[str, float]  # component -> largest difference of its outputs

    def line(self) -> str:
        return (f"{self.platform}: {self.outputs} outputs, {self.identical} bit for bit; "
                f"largest difference {self.largest:.3g} ({self.worst}), positions "
                f"{self.largest_position:.3g} m, thrusts {self.largest_thrust:.3g} N")


def loop_arguments(system: Path, platform: str, stop_time: float | None = None,
                   folder: Path | None = None) -> tuple[list[str], list[str]]:
    """The loop host's arguments for ``system`` (an .ssd of native FMUs, or one .fmu) on
    ``platform``, and the names of the outputs it prints, in their order. The FMUs are
    unpacked into ``folder`` (default: a new temporary one, left to the caller)."""
    from fmpy import extract

    folder = Path(folder or tempfile.mkdtemp(prefix="auv_fmi_loop_"))
    if system.suffix == ".fmu":
        return _fmu_arguments(system, platform, stop_time, folder)
    from master import Runner

    with Runner(system, stop_time=stop_time) as runner:
        s = runner.settings
        if s.algorithm != "gauss-seidel":
            raise NativeHostError(f"{system}: the loop host runs Gauss-Seidel only")
        every = {name: n for name, n, _ in s.ratios}
        index = {name: i for i, name in enumerate(runner.order)}
        arguments = ["--steps", str(s.steps), "--step", repr(s.step)]
        for name in runner.order:
            description = runner.checked.descriptions[name]
            unpacked = Path(extract(str(runner.description.components[name].fmu),
                                    str(folder / name)))
            arguments += _fmu_option(unpacked, description, platform, every.get(name, 1),
                                     name)
        for name in runner.order:
            for variable, value in runner.bindings[name].items():
                v = runner.checked.variables[name][variable]
                arguments += _start_option(index[name], v, value, f"{name}.{variable}")
        for c in runner.description.connections:
            kinds = {runner.checked.variable(e).type for e in (c.start, c.end)}
            if not kinds <= {"Real", "Float64"} or c.factor != 1.0 or c.offset != 0.0 \
                    or c.sum or c.mapping_kind:
                raise NativeHostError(f"{system}: connection {c}: the loop host passes "
                                      "Real values as they are, nothing else")
            arguments += ["--link", str(index[c.start.component]),
                          str(runner.checked.variable(c.start).valueReference),
                          str(index[c.end.component]),
                          str(runner.checked.variable(c.end).valueReference)]
        names = []
        for name in runner.order:
            for v in runner.checked.descriptions[name].modelVariables:
                if v.causality == "output" and v.type in ("Real", "Float64"):
                    arguments += ["--out", str(index[name]), str(v.valueReference)]
                    names.append(f"{name}.{v.name}")
    return arguments, names


def _fmu_option(unpacked: Path, description, platform: str, every: int, name: str
                ) -> list[str]:
    """``--fmu2 DIR ID GUID EVERY`` (or --fmu3) for the FMU unpacked in ``unpacked``."""
    if description.coSimulation is None:
        raise NativeHostError(f"{name}: the FMU has no co-simulation interface")
    fmi3 = description.fmiVersion.startswith("3")
    if description.fmiVersion not in ("2.0", "3.0"):
        raise NativeHostError(f"{name}: FMI {description.fmiVersion}; the loop host runs "
                              "FMI 2.0 and 3.0")
    identifier = description.coSimulation.modelIdentifier
    target = HOST_PLATFORMS[platform].target
    binary = unpacked / "binaries" / (target.fmi3 if fmi3 else target.fmi2) / \
        f"{identifier}{target.suffix}"
    if not binary.is_file():
        raise NativeHostError(f"{name}: the FMU has no {platform} binary "
                              f"({binary.relative_to(unpacked)})")
    return [f"--fmu{3 if fmi3 else 2}", host_path(platform, unpacked), identifier,
            description.guid, str(every)]


def _start_option(index: int, variable, value, what: str) -> list[str]:
    """``--real/--int/--bool I VR VALUE`` for a start value."""
    kind = {"Real": "--real", "Float64": "--real", "Integer": "--int", "Int32": "--int",
            "Boolean": "--bool"}.get(variable.type)
    if kind is None:
        raise NativeHostError(f"{what}: a {variable.type} start value; the loop host sets "
                              "Real, Integer and Boolean ones")
    if kind == "--bool":
        text = "1" if value in (True, 1, "true", "1") else "0"
    elif kind == "--int":
        text = str(int(value))
    else:
        number = float(value)
        if not math.isfinite(number):
            raise NativeHostError(f"{what} = {number}: not a finite start value")
        text = repr(number)
    return [kind, str(index), str(variable.valueReference), text]


def _fmu_arguments(fmu: Path, platform: str, stop_time: float | None, folder: Path
                   ) -> tuple[list[str], list[str]]:
    """One FMU alone: its DefaultExperiment (or 10 s at 0.01 s), inputs at their starts."""
    from fmpy import extract, read_model_description

    if not fmu.is_file():
        raise NativeHostError(f"{fmu}: no such FMU")
    try:
        unpacked = Path(extract(str(fmu), str(folder / "fmu")))
        description = read_model_description(str(unpacked), validate=False)
    except Exception as error:
        raise NativeHostError(f"{fmu}: not a readable FMU ({error})") from None
    experiment = description.defaultExperiment
    step = (experiment.stepSize if experiment and experiment.stepSize else None) or 0.01
    stop = stop_time if stop_time is not None else \
        (experiment.stopTime if experiment and experiment.stopTime else None) or 10.0
    arguments = ["--steps", str(round(float(stop) / float(step))), "--step", repr(float(step)),
                 *_fmu_option(unpacked, description, platform, 1, fmu.name)]
    names = []
    for v in description.modelVariables:
        if v.causality == "output" and v.type in ("Real", "Float64"):
            arguments += ["--out", "0", str(v.valueReference)]
            names.append(v.name)
    return arguments, names


def printed_outputs(stdout: str) -> dict[str, dict[int, float]]:
    """``fmi2_host --print``'s outputs: {identifier: {value reference: value}}."""
    return {m.group(1): {int(vr): float(v) for vr, v in re.findall(r"(\d+)=(\S+)", m.group(2))}
            for m in re.finditer(r"^fmi2_host: (\S+) outputs:(.*)$", stdout, re.MULTILINE)}


def run_alone(unpacked: Path, platform: str, work: Path, inputs: dict[str, float],
              steps: int = 1000) -> dict[int, float]:
    """The FMI 2.0 FMU unpacked in ``unpacked`` alone in the native host (fmi2_host.c)
    built for ``platform`` (kept in ``work`` for the next call), two instances, ``steps``
    steps of 0.01 s, Real inputs at ``inputs`` (default: their starts): every Real output
    of the first instance at the end, by value reference. Raises NativeHostError with the
    host's messages when it fails."""
    from auv_fmi.runners.native import fmu_args, minimal_environment

    host = work / f"fmi2_host_{platform}{'.exe' if platform == 'win64' else ''}"
    if not host.is_file():
        compile_host(host, platform)
    args = ["--steps", str(steps), "--print", *fmu_args(unpacked, inputs)]
    args = [host_path(platform, unpacked) if a == str(unpacked) else a for a in args]
    done = subprocess.run([*emulator(platform), str(host), *args], capture_output=True,
                          text=True, timeout=600,
                          env=minimal_environment(work) if platform == "linux64" else
                          environment())
    if done.returncode != 0 or ": ok" not in done.stdout:
        raise NativeHostError(f"{unpacked.name} alone on {platform}: the native host exited "
                              f"with {done.returncode}:\n{done.stderr[-2000:]}")
    outputs = printed_outputs(done.stdout)
    if len(outputs) != 1:
        raise NativeHostError(f"{unpacked.name} alone on {platform}: no outputs printed")
    return next(iter(outputs.values()))


def build_loop_host(folder: Path, platform: str) -> Path:
    """The loop host compiled for ``platform`` into ``folder``, unless it is there from an
    earlier call (as :func:`run_alone` keeps the native host)."""
    host = folder / f"loop_host_{platform}{'.exe' if platform == 'win64' else ''}"
    return host if host.is_file() else compile_host(host, platform, SOURCE)


def environment() -> dict[str, str]:
    """This process's environment for the emulators, wine quiet unless WINEDEBUG is set
    (its prefix: WINEPREFIX, else ~/.wine, which the first run creates)."""
    return {**os.environ, "WINEDEBUG": os.environ.get("WINEDEBUG", "-all")}


def run_loop(system: Path, platform: str = "linux64", stop_time: float | None = None,
             folder: Path | None = None, host: Path | None = None,
             timeout: float = 1200) -> LoopRun:
    """Run ``system`` (.ssd or .fmu) in the loop host on ``platform`` (under its
    emulator); what it printed. Raises NativeHostError naming what is missing or what
    failed."""
    if platform not in HOST_PLATFORMS:
        raise NativeHostError(f"no platform {platform!r}: one of {', '.join(PLATFORMS)}")
    missing = missing_tools(platform)
    if missing:
        raise NativeHostError(missing)
    with tempfile.TemporaryDirectory(prefix="auv_fmi_loop_") as work:
        folder = Path(folder or work)
        host = host or build_loop_host(folder, platform)
        arguments, names = loop_arguments(system, platform, stop_time, folder / platform)
        done = subprocess.run([*emulator(platform), str(host), *arguments],
                              capture_output=True, text=True, env=environment(),
                              timeout=timeout)
    if done.returncode != 0:
        raise NativeHostError(f"{system} on {platform}: the loop host exited with "
                              f"{done.returncode}:\n{done.stderr[-3000:]}")
    lines = done.stdout.split("\n")
    values = [float(line.split()[3]) for line in lines if line.startswith("out ")]
    if len(values) != len(names):
        raise NativeHostError(f"{system} on {platform}: {len(values)} values printed for "
                              f"{len(names)} outputs:\n{done.stdout[-2000:]}")
    return LoopRun(platform, float(lines[0].split()[1]), dict(zip(names, values)))


def compare(reference: LoopRun, run: LoopRun) -> Comparison:
    """``run`` against ``reference`` (the Linux x86_64 run), output by output."""
    if set(run.values) != set(reference.values):
        raise NativeHostError(f"{run.platform} printed other outputs than "
                              f"{reference.platform}")
    differences = {n: abs(run.values[n] - reference.values[n]) for n in reference.values}
    if any(math.isnan(d) for d in differences.values()):
        differences = {n: math.inf if math.isnan(d) else d for n, d in differences.items()}
    worst = max(differences, key=differences.get)
    short = lambda n: n.rpartition(".")[2]  # noqa: E731
    return Comparison(
        run.platform, len(differences),
        sum(run.values[n] == reference.values[n] for n in differences), differences[worst],
        max((d for n, d in differences.items() if short(n) in POSITIONS), default=0.0),
        max((d for n, d in differences.items() if short(n) in THRUSTS), default=0.0), worst,
        {c: max(d for n, d in differences.items() if n.partition(".")[0] == c)
         for c in dict.fromkeys(n.partition(".")[0] for n in differences)})


def check_platforms(system: Path, platforms: list[str], stop_time: float | None = None
                    ) -> tuple[LoopRun, list[Comparison]]:
    """``system`` in the loop host on Linux x86_64 and on each of ``platforms``; the
    reference run and each platform's comparison with it."""
    with tempfile.TemporaryDirectory(prefix="auv_fmi_platforms_") as work:
        reference = run_loop(system, "linux64", stop_time, Path(work))
        return reference, [compare(reference, run_loop(system, p, stop_time, Path(work)))
                           for p in platforms if p != "linux64"]
