"""The real vehicles' system files (docs/vehicles.md), written from one description:

- ``systems/bluerov2_6dof.ssd``: the paper's helix on the BlueROV2 Heavy, 6-DOF
  (AUVPlant6), through ThrustAllocation (the controller's tau_u, tau_r, tau_w and a roll
  and pitch hold) and its eight T200Thrusters, in an OceanCurrent; ARC told only the
  4-DOF values that follow from the 6-DOF parameters (plant6_fmu.core.four_dof) and the
  limits that follow from the thruster geometry and curve (Allocation.limits);
- ``systems/bluerov2_6dof_lospid.ssd``: the same loop with LOS + PID, its gains scaled to
  the vehicle's masses (:func:`lospid_bindings`);
- ``systems/bluerov2_6dof_wrench.ssd``: the allocation's ideal, the controller's forces
  and the hold's moments straight into the plant as a body wrench;
- ``systems/remus100_6dof.ssd``: the REMUS 100, 6-DOF, by a body wrench, roll and pitch
  held by the allocation FMU's hold alone (its moments; the REMUS's fins do this job:
  without it the Munk moment (Z_wdot - X_udot) u w turns it over in the approach);
- each with ``_native`` (every FMU's C twin: no Python in the loop).

Gauss-Seidel at 0.01 s in the order controller, allocation, thrusters, plant, current,
reference: the controller reads at t the state and the reference shown at t, the
allocation its thrust and the plant's attitude at t. The current is 0 in the files
(``--param current.speed_mean=0.2`` gives one, with ``controller.current_max=0.2``
telling ARC; its variation is off). ``python -m
auv_fmi.studies.six_dof`` rewrites them; tests/test_vehicles6.py keeps them equal to what
this module writes.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

from allocation_fmu.core import Allocation
from auv_fmi.studies.systems import CURRENT, REFERENCE, STATE, THRUST, system_text
from auv_fmi.studies.systems import NATIVE as REALISTIC_NATIVE
from lospid_fmu.core import LOSPIDParameters
from plant6_fmu.core import BLUEROV2_HEAVY, INPUT_NAMES, REMUS100, Vehicle6Parameters, four_dof
from t200_fmu.core import COMMANDS

ROOT = Path(__file__).resolve().parents[2]
WRITER = "auv_fmi.studies.six_dof"
ATTITUDE = ("phi", "theta", "p", "q")
WRENCH = INPUT_NAMES[:6]  # the plant's body wrench, as the thrusters output it
ORDER = ("controller", "allocation", "thrusters", "plant", "current", "reference")
#: the C twin of each FMU of these loops: the realistic loop's and the vehicles' own
NATIVE = REALISTIC_NATIVE | {"AUVPlant6": "AUVPlant6C", "ThrustAllocation": "ThrustAllocationC",
                           "T200Thrusters": "T200ThrustersC"}
#: no current in the files (set current.speed_mean), and none of its variation
STILL_WATER = {"current.speed_mean": 0.0, "current.speed_sigma": 0.0,
               "current.direction_sigma": 0.0}
#: the T200's slowest motor time constant (poles of K(s): -13.2 rad/s, t200_fmu.core)
T200_LAG = 0.08
#: REMUS 100's thrust limits, as for its 4-DOF model (auv_fmi.studies.vehicles)
REMUS100_LIMITS = {"tau_u_max": 60.0, "tau_r_max": 20.0, "tau_w_max": 60.0}


def arc_bindings(vehicle: Vehicle6Parameters, limits: dict[str, float],
                 **extra: float) -> dict[str, float]:
    """What the systems set on ARC: the 4-DOF values of ``vehicle`` and ``limits``; the
    controller derives the rest (controller_fmu.design)."""
    return {f"controller.{k}": v for k, v in (four_dof(vehicle) | limits | extra).items()}


def lospid_bindings(vehicle: Vehicle6Parameters,
                    limits: dict[str, float]) -> dict[str, float]:
    """LOS + PID for ``vehicle``: the default gains (tuned by hand for the default vehicle,
    m_u, m_r, m_w = 215 kg, 80 kg m2, 265 kg) scaled by the vehicle's surge, yaw and heave
    masses, so that its closed-loop speed, heading and depth dynamics are the tuned
    ones; the integrator clamps scaled with the thrust limits; the guidance unchanged."""
    values, default = four_dof(vehicle), LOSPIDParameters()
    scale = {"u": values["m_u"] / 215.0, "psi": values["m_r"] / 80.0,
             "z": values["m_w"] / 265.0}
    limit_of = {"u": "tau_u_max", "psi": "tau_r_max", "z": "tau_w_max"}
    gains = {}
    for name, value in asdict(default).items():
        axis = name.rsplit("_", 1)[-1]
        if name.startswith("k") and axis in scale:
            gains[name] = value * scale[axis]
        elif name.startswith("integral_limit_"):
            gains[name] = value * limits[limit_of[axis]] / getattr(default, limit_of[axis])
    return {f"controller.{k}": v for k, v in (gains | limits).items()}


def bluerov2_links(wrench: bool = False) -> list[tuple[str, str, str, str]]:
    """(start, output, end, input) of the BlueROV2 loop: through the allocation and the
    thrusters, or (``wrench``) the allocation's ideal, its demanded wrench into the plant."""
    links = [("reference", d, "controller", d) for d in REFERENCE]
    links += [("plant", s, "controller", s) for s in STATE]
    links += [("controller", t, "allocation", t) for t in THRUST]
    links += [("plant", a, "allocation", a) for a in ATTITUDE]
    if wrench:
        links += [("controller", t, "plant", t) for t in THRUST]
        links += [("allocation", t, "plant", t) for t in ("tau_p", "tau_q")]
    else:
        links += [("allocation", c, "thrusters", c) for c in COMMANDS]
        links += [("thrusters", t, "plant", t) for t in WRENCH]
    links += [("current", c, "plant", c) for c in CURRENT]
    return links


def body_wrench_links() -> list[tuple[str, str, str, str]]:
    """The loop of a vehicle driven by a body wrench (REMUS 100): the paper's loop with
    the current, and a roll and pitch hold (the allocation FMU's, its moments alone)."""
    links = [("reference", d, "controller", d) for d in REFERENCE]
    links += [("plant", s, "controller", s) for s in STATE]
    links += [("controller", t, "plant", t) for t in THRUST]
    links += [("plant", a, "hold", a) for a in ATTITUDE]
    links += [("hold", t, "plant", t) for t in ("tau_p", "tau_q")]
    links += [("current", c, "plant", c) for c in CURRENT]
    return links


def _plant(vehicle: Vehicle6Parameters) -> dict[str, float]:
    """The plant's parameters where ``vehicle`` differs from AUVPlant6's default (the
    BlueROV2 Heavy)."""
    return {f"plant.{k}": v for k, v in asdict(vehicle).items()
            if v != getattr(BLUEROV2_HEAVY, k)}


def _with_native(name: str, fmus: dict[str, str], links, order, bindings, comment: str):
    """(path, text) of the system and of its native twin."""
    native = {c: NATIVE[f] for c, f in fmus.items()}
    return [(ROOT / "systems" / f"{name}.ssd",
             system_text(name, fmus, links, order, bindings, comment, writer=WRITER)),
            (ROOT / "systems" / f"{name}_native.ssd",
             system_text(f"{name}_native", native, links, order, bindings,
                         f"The loop of systems/{name}.ssd with the C twin of every FMU: "
                         "no Python in the loop.", writer=WRITER))]


def files() -> dict[Path, str]:
    """path -> text of the real vehicles' system files."""
    limits = Allocation().limits()
    arc = arc_bindings(BLUEROV2_HEAVY, limits, thrust_lag=T200_LAG)
    fmus = {"reference": "HelixReference", "controller": "ARCController",
            "allocation": "ThrustAllocation", "thrusters": "T200Thrusters",
            "plant": "AUVPlant6", "current": "OceanCurrent"}
    wrench_fmus = {k: v for k, v in fmus.items() if k != "thrusters"}
    remus_fmus = {"reference": "HelixReference", "controller": "ARCController",
                  "hold": "ThrustAllocation", "plant": "AUVPlant6", "current": "OceanCurrent"}
    remus_order = ("controller", "hold", "plant", "current", "reference")
    remus_hold = {f"hold.{k}": getattr(REMUS100, k) for k in ("I_x", "I_y", "K_pdot",
                                                               "M_qdot")}
    wrench_order = tuple(c for c in ORDER if c in wrench_fmus)
    written = []
    written += _with_native(
        "bluerov2_6dof", fmus, bluerov2_links(), ORDER, arc | STILL_WATER,
        "The paper's helix on the BlueROV2 Heavy, 6-DOF (docs/vehicles.md): ARC, the\n"
        "     allocation with roll and pitch hold, eight T200 thrusters, an ocean current.")
    written += _with_native(
        "bluerov2_6dof_lospid", dict(fmus, controller="LOSPIDController"), bluerov2_links(),
        ORDER, lospid_bindings(BLUEROV2_HEAVY, limits) | STILL_WATER,
        "The loop of systems/bluerov2_6dof.ssd with LOS + PID as the controller: the "
        "baseline.")
    written += _with_native(
        "bluerov2_6dof_wrench", wrench_fmus, bluerov2_links(wrench=True), wrench_order,
        arc_bindings(BLUEROV2_HEAVY, limits) | STILL_WATER,
        "The BlueROV2 Heavy, 6-DOF, driven by the allocation's ideal: ARC's forces and the\n"
        "     roll and pitch hold's moments as the body wrench (docs/vehicles.md).")
    written += _with_native(
        "remus100_6dof", remus_fmus, body_wrench_links(), remus_order,
        _plant(REMUS100) | remus_hold | arc_bindings(REMUS100, REMUS100_LIMITS)
        | STILL_WATER,
        "The paper's helix on the REMUS 100, 6-DOF (Prestero 2001), driven by a body "
        "wrench, roll\n     and pitch held as its fins would (docs/vehicles.md).")
    return dict(written)


def write_all() -> list[Path]:
    """Rewrite the real vehicles' system files; return their paths."""
    for path, text in files().items():
        path.write_text(text, encoding="utf-8")
    return list(files())


#: the currents of docs/vehicles.md's tables: (speed [m/s], direction [deg])
CURRENTS = ((0.0, 0.0), (0.2, 0.0), (0.2, 90.0), (0.2, 180.0))


@dataclass(frozen=True)
class Row:
    """One run's figures over [60, 300] s: horizontal error max and RMS, |z error| max,
    largest roll or pitch."""

    system: str
    speed: float
    direction: float
    max: float
    rms: float
    depth: float
    attitude: float  # deg


def measure(system: str, speed: float = 0.0, direction: float = 0.0,
            stop_time: float = 300.0, folder: Path = ROOT / "systems") -> Row:
    """Run ``<folder>/<system>.ssd`` in a constant current of ``speed`` toward
    ``direction`` [deg], ARC told it (``current_max`` = speed) where ARC is the
    controller."""
    import math

    import numpy as np

    import auv_fmi

    values = {"current.speed_mean": speed, "current.direction_mean": math.radians(direction),
              "current.speed_max": max(speed, 0.2)}
    path = folder / f"{system}.ssd"
    if "lospid" not in system:
        values["controller.current_max"] = speed
    result = auv_fmi.simulate(path, stop_time=stop_time, start_values=values)
    m = auv_fmi.tracking_metrics(result, (60.0, None))
    window = result["time"] >= m["window_start"] - 1e-9
    attitude = np.maximum(np.abs(result["plant.phi"]), np.abs(result["plant.theta"]))[window]
    return Row(system, speed, direction, m["horizontal_max"], m["horizontal_rms"],
               m["depth_max"], float(np.degrees(attitude.max())))


def table(systems: list[str]) -> str:
    """The markdown table of :data:`CURRENTS` on each of ``systems``."""
    lines = ["| system | current | max [m] | RMS [m] | depth [m] | roll / pitch [deg] |",
             "|---|---|---|---|---|---|"]
    for system in systems:
        for speed, direction in CURRENTS:
            row = measure(system, speed, direction)
            current = "none" if speed == 0.0 else f"{speed:g} m/s at {direction:g} deg"
            lines.append(f"| {system} | {current} | {row.max:.4f} | {row.rms:.4f} | "
                         f"{row.depth:.4f} | {row.attitude:.2f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Rewrite the system files, or (``--table SYSTEM ...``) print the table."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m auv_fmi.studies.six_dof")
    parser.add_argument("--table", nargs="+", metavar="SYSTEM",
                        help="print docs/vehicles.md's table for these systems/*.ssd")
    args = parser.parse_args(argv)
    if args.table:
        print(table(args.table))
        return 0
    for path in write_all():
        print(path.relative_to(ROOT))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
