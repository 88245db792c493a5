"""Back-to-back tests of the C controller (ARCControllerC) against the Python one, the
reference: the industrial practice for production code generated or written from a
readable model.

* :func:`closed_loop`: the same system twice through our master (C plant, Python
  reference), once with ARCController (the Python core in a pythonfmu FMU), once with
  ARCControllerC; the plant positions and the thrusts compared sample by sample.
* :func:`open_loop`: the Python core and the C FMU fed the same recorded inputs, step by
  step; every output compared.

``python -m auv_fmi.studies.back_to_back`` prints the table of docs/native.md.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
SYSTEM = "paper_cplant.ssd"  # C plant, Python reference, ARCController
THRUSTS = ("tau_u", "tau_r", "tau_w")
POSITIONS = ("x", "y", "z")


@dataclass(frozen=True)
class Case:
    """A scenario of the paper system: parameter values on top of its bindings."""

    title: str
    parameters: dict[str, object] = field(default_factory=dict)
    vehicle: str | None = None  # a vehicle of auv_fmi.studies.vehicles, put into the system


CASES = {
    "paper": Case("paper scenario"),
    "saturated": Case("thrust limits 150 N / 60 N m / 150 N, start 42 m away",
                      {"controller.tau_u_max": 150.0, "controller.tau_r_max": 60.0,
                       "controller.tau_w_max": 150.0, "plant.x0": -25.0, "plant.y0": -15.0}),
    "remus100": Case("REMUS 100", vehicle="remus100"),
    "heavy_surge": Case("m_u 300 / m_v 230 (crab compensation active)",
                        vehicle="heavy_surge"),
    "adaptation_off": Case("adaptation off", {"controller.adaptation": False}),
    "bluerov2": Case("BlueROV2", vehicle="bluerov2"),
    "current_max": Case("bounds widened for a 0.2 m/s current",
                        {"controller.current_max": 0.2}),
}


def case_parameters(case: Case) -> dict[str, object]:
    """Every parameter value of ``case``."""
    values: dict[str, object] = {}
    if case.vehicle is not None:
        from auv_fmi.studies.vehicles import parameter_set

        values |= parameter_set(case.vehicle)
    return values | case.parameters


def native_controller_system(system: Path) -> Path:
    """``system`` with its controller's source ARCController.fmu replaced by
    ARCControllerC.fmu, written next to it (so its relative sources still resolve)."""
    text = system.read_text(encoding="utf-8")
    if '"../fmus/ARCController.fmu"' not in text:
        raise ValueError(f"{system}: no component with source ../fmus/ARCController.fmu")
    target = system.with_name(system.stem + "_ccontroller.ssd")
    target.write_text(text.replace('"../fmus/ARCController.fmu"',
                                   '"../fmus/ARCControllerC.fmu"'), encoding="utf-8")
    return target


@dataclass(frozen=True)
class Comparison:
    """Closed loop, C controller against Python: the largest differences."""

    case: str
    position: float  # m, max over time and x, y, z
    thrust: float  # N or N m, max over time and tau_u, tau_r, tau_w
    identical: bool  # every position and thrust bit for bit
    saturated: float  # share of the samples with some thrust at its limit
    horizontal_max: float  # the Python run's max horizontal error over [60, 300] s, m


def closed_loop(systems: Path, name: str, stop_time: float = 300.0) -> Comparison:
    """Run case ``name`` of :data:`CASES` with both controllers (``systems``: a folder
    with paper_cplant.ssd next to ../fmus)."""
    from auv_fmi.running.metrics import tracking_metrics
    from master import simulate

    case = CASES[name]
    parameters = case_parameters(case)
    python_system = systems / SYSTEM
    c_system = native_controller_system(python_system)
    runs = [simulate(s, stop_time=stop_time, parameters=parameters)
            for s in (python_system, c_system)]
    python, native = runs
    position = max(float(np.max(np.abs(python[f"plant.{n}"] - native[f"plant.{n}"])))
                   for n in POSITIONS)
    thrust = max(float(np.max(np.abs(python[f"controller.{n}"] - native[f"controller.{n}"])))
                 for n in THRUSTS)
    identical = all(np.array_equal(python[c], native[c])
                    for c in [f"plant.{n}" for n in POSITIONS]
                    + [f"controller.{n}" for n in THRUSTS])
    limits = [python.info["parameters"][f"controller.{n}_max"] for n in THRUSTS]
    at_limit = np.zeros(len(python["time"]), bool)
    for n, limit in zip(THRUSTS, limits):
        at_limit |= np.abs(python[f"controller.{n}"]) >= limit
    metrics = tracking_metrics(python)
    return Comparison(name, position, thrust, identical, float(at_limit[1:].mean()),
                      metrics["horizontal_max"])


def open_loop(fmu: Path, parameters: dict[str, object] | None = None,
              stop_time: float = 60.0, step: float = 0.01) -> dict[str, float]:
    """The Python core and the C FMU ``fmu`` fed the same inputs, step by step: those the
    Python controller saw in the in-process paper loop (with controller ``parameters``,
    by name). The largest difference of each output over the run."""
    from dataclasses import replace

    from auv_fmi.studies.closed_loop import Scenario, simulate
    from controller_fmu import OUTPUTS, REFERENCE_INPUTS, STATE_INPUTS
    from controller_fmu.core import ARCController
    from controller_fmu.parameters import ARCParameters

    params = replace(ARCParameters(), **(parameters or {}))
    recorded = simulate(Scenario(controller=params, stop_time=stop_time, step=step))
    states = np.column_stack([recorded[f"plant.{n}"] for n in STATE_INPUTS])
    refs = np.column_stack([recorded[f"reference.{n}"] for n in REFERENCE_INPUTS])
    python = ARCController(params)
    worst = dict.fromkeys(OUTPUTS, 0.0)
    with CInstance(fmu, parameters or {}) as native:
        for k in range(len(states) - 1):
            t = k * step
            wanted = python.step(t, step, states[k].tolist(), refs[k].tolist())
            got = native.step(t, step, [*states[k], *refs[k]], OUTPUTS)
            for name, value in zip(OUTPUTS, got):
                worst[name] = max(worst[name], abs(value - wanted[name]))
    return worst


class CInstance:
    """An FMU (C or pythonfmu) driven call by call (fmpy): ``parameters`` by name (Real,
    Integer or Boolean), the ``inputs`` (names; default: the controller's, in the order
    of STATE_INPUTS + REFERENCE_INPUTS) set to ``initial`` before initialisation."""

    def __init__(self, fmu: Path, parameters: dict[str, object],
                 inputs: list[str] | None = None, initial: list[float] | None = None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        from controller_fmu import REFERENCE_INPUTS, STATE_INPUTS

        self.description = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        types = {v.name: v.type for v in self.description.modelVariables}
        self.unzipped = extract(str(fmu))
        self.slave = FMU2Slave(guid=self.description.guid, unzipDirectory=self.unzipped,
                               modelIdentifier=self.description.coSimulation.modelIdentifier,
                               instanceName="back_to_back")
        self.slave.instantiate()
        for name, value in parameters.items():
            if types[name] == "Boolean":
                self.slave.setBoolean([self.vr[name]], [bool(value)])
            elif types[name] == "Integer":
                self.slave.setInteger([self.vr[name]], [int(value)])
            else:
                self.slave.setReal([self.vr[name]], [float(value)])
        names = inputs if inputs is not None else (*STATE_INPUTS, *REFERENCE_INPUTS)
        self.inputs = [self.vr[n] for n in names]
        if initial is not None and self.inputs:
            self.slave.setReal(self.inputs, [float(v) for v in initial])
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def outputs(self) -> list[str]:
        """The names of the FMU's outputs, in value-reference order."""
        return [v.name for v in self.description.modelVariables if v.causality == "output"]

    def step(self, t: float, h: float, inputs: list[float], outputs) -> list[float]:
        """Set the inputs, fmi2DoStep(t, h), return the ``outputs`` by name."""
        if self.inputs:
            self.slave.setReal(self.inputs, [float(v) for v in inputs])
        self.slave.doStep(t, h)
        return self.get(outputs)

    def get(self, names) -> list[float]:
        return self.slave.getReal([self.vr[n] for n in names])

    def __enter__(self) -> CInstance:
        return self

    def __exit__(self, *exc) -> None:
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def lockstep(python_fmu: Path, native_fmu: Path, inputs: dict[str, np.ndarray],
             step: float, parameters: dict[str, object] | None = None,
             points: int | None = None) -> dict[str, float]:
    """The pythonfmu FMU and its C twin fed the same ``inputs`` (name -> one value per
    communication point, the first before initialisation; an FMU without inputs runs
    ``points`` points), stepped by ``step`` side by side: the largest difference of each
    output over the run, after initialisation included."""
    names = list(inputs)
    series = (np.column_stack([np.asarray(inputs[n], float) for n in names]) if names
              else np.zeros((points or 0, 0)))
    parameters = parameters or {}
    with CInstance(python_fmu, parameters, names, series[0]) as python, \
            CInstance(native_fmu, parameters, names, series[0]) as native:
        outputs = python.outputs()
        worst = {n: abs(a - b) for n, a, b in zip(outputs, python.get(outputs),
                                                 native.get(outputs))}
        for k in range(len(series) - 1):
            t = k * step
            wanted = python.step(t, step, series[k], outputs)
            got = native.step(t, step, series[k], outputs)
            for name, a, b in zip(outputs, wanted, got):
                worst[name] = max(worst[name], abs(a - b))
    return worst


def markdown(rows: list[Comparison]) -> str:
    """The back-to-back table."""
    lines = ["| scenario | max position difference [m] | max thrust difference [N, N m] "
             "| bit-identical | samples at a thrust limit | max horiz. error [m] |",
             "|---|---|---|---|---|---|"]
    for row in rows:
        lines.append(f"| {CASES[row.case].title} | {row.position:.1e} | {row.thrust:.1e} | "
                     f"{'yes' if row.identical else 'no'} | {100 * row.saturated:.0f} % | "
                     f"{row.horizontal_max:.4f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop-time", type=float, default=300.0)
    parser.add_argument("cases", nargs="*", help=f"of {', '.join(CASES)} (default: all)")
    args = parser.parse_args(argv)
    unknown = [name for name in args.cases if name not in CASES]
    if unknown:
        parser.error(f"no case {unknown[0]!r}: the cases are {', '.join(CASES)}")
    from master.errors import MasterError

    with tempfile.TemporaryDirectory() as folder:
        systems = Path(folder) / "systems"
        systems.mkdir()
        shutil.copy(ROOT / "systems" / SYSTEM, systems / SYSTEM)
        (Path(folder) / "fmus").symlink_to(ROOT / "fmus")
        try:
            rows = [closed_loop(systems, name, args.stop_time)
                    for name in args.cases or CASES]
        except MasterError as error:  # e.g. the FMUs are not built: auv-fmi build
            print(f"back_to_back: {error}", file=sys.stderr)
            return 1
    print(markdown(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
