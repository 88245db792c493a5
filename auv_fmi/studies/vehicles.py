"""Published vehicle parameter sets, their thrust limits, and the controller for each.

Every value stays an FMU parameter: a user who has the paper's Table I enters it there.
The controller takes a vehicle's nominal model under the plant's own names and derives
everything else from it (controller_fmu.design); :func:`controller_for` sets exactly that.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

from controller_fmu.parameters import ARCParameters
from plant_fmu.core import Disturbance, VehicleParameters

#: Default: the heavy underactuated vehicle of K. D. Do and Z. P. Jiang (ERRATA.md).
DO_JIANG = VehicleParameters()

#: BlueROV2 heavy configuration, C.-J. Wu (2018), as listed in ERRATA.md.
BLUEROV2 = VehicleParameters(m_u=17.0, m_v=24.2, m_r=0.28, m_w=26.07, k_u=4.03, k_uu=18.18,
                             k_v=6.22, k_vv=21.66, k_r=0.07, k_rr=1.55, k_w=5.18, k_ww=36.99,
                             W=-2.0)

#: REMUS 100 torpedo AUV, from T. Prestero, "Verification of a six-degree of freedom
#: simulation model for the REMUS autonomous underwater vehicle", MIT/WHOI MSc thesis,
#: 2001, tables of Ch. 4: mass W/g = 299 N / 9.81 = 30.48 kg, I_zz = 3.45 kg m2; added
#: mass X_udot = -0.93 kg, Y_vdot = Z_wdot = -35.5 kg, N_rdot = -4.88 kg m2; cross-flow
#: drag X_u|u| = -1.62 kg/m, Y_v|v| = -1310 kg/m, Z_w|w| = -131 kg/m, N_r|r| = -94 kg m2;
#: body lift Y_uv = Z_uw = -28.6 kg/m and N_ur = -2.00 kg m, linearised at the paper's
#: 0.5 m/s (k_v = k_w = 28.6 x 0.5, k_r = 2.00 x 0.5); W - B = 299 - 306 N. The 4-DOF
#: model has no roll or pitch and keeps its own Munk moment (m_u - m_v) u v in yaw.
REMUS100 = VehicleParameters(m_u=31.41, m_v=65.98, m_r=8.33, m_w=65.98, k_u=0.0, k_uu=1.62,
                             k_v=14.3, k_vv=1310.0, k_r=1.0, k_rr=94.0, k_w=14.3,
                             k_ww=131.0, W=-7.0)

#: The default vehicle with its surge mass above its sway mass, and with the two equal:
#: the cases for which the paper's course law fails (COURSE-CONTROL.md).
HEAVY_SURGE = replace(DO_JIANG, m_u=300.0, m_v=230.0)
EQUAL_MASSES = replace(DO_JIANG, m_u=265.0, m_v=265.0)


@dataclass(frozen=True)
class ThrustLimits:
    """Actuator limits of a vehicle, under the controller's parameter names."""

    tau_u_max: float  # N
    tau_r_max: float  # N m
    tau_w_max: float  # N


#: name: (vehicle, thrust limits). REMUS 100: the limits of issue 16 (60 N / 20 N m / 60 N);
#: BlueROV2: T200 thrusters (about 40 N each in reverse at 16 V), four vectored at 45 deg
#: for surge and yaw, four vertical: rounded down to 100 N / 20 N m / 120 N.
VEHICLES: dict[str, tuple[VehicleParameters, ThrustLimits]] = {
    "do_jiang": (DO_JIANG, ThrustLimits(500.0, 200.0, 500.0)),
    "remus100": (REMUS100, ThrustLimits(60.0, 20.0, 60.0)),
    "heavy_surge": (HEAVY_SURGE, ThrustLimits(500.0, 200.0, 500.0)),
    "equal_masses": (EQUAL_MASSES, ThrustLimits(500.0, 200.0, 500.0)),
    "bluerov2": (BLUEROV2, ThrustLimits(100.0, 20.0, 120.0)),
}

DAMPING = ("k_u", "k_uu", "k_v", "k_vv", "k_r", "k_rr", "k_w", "k_ww")
MODEL = ("m_u", "m_v", "m_r", "m_w", "W", *DAMPING)


def controller_for(vehicle: VehicleParameters, limits: ThrustLimits | None = None,
                   base: ARCParameters | None = None) -> ARCParameters:
    """``base`` (default: the defaults) with the vehicle's nominal model and, if given, its
    thrust limits set, and nothing else: the controller derives the rest."""
    values = asdict(vehicle)
    changes = {name: values[name] for name in MODEL}
    if limits is not None:
        changes |= asdict(limits)
    return replace(base or ARCParameters(), **changes)


def mass_scale(vehicle: VehicleParameters) -> float:
    """The vehicle's mean translational mass (m_u + m_v + m_w) / 3 over the default's."""
    return ((vehicle.m_u + vehicle.m_v + vehicle.m_w)
            / (DO_JIANG.m_u + DO_JIANG.m_v + DO_JIANG.m_w))


def scaled_disturbance(vehicle: VehicleParameters, base: Disturbance | None = None
                       ) -> Disturbance:
    """The paper's disturbance (or ``base``) with every force scaled by
    :func:`mass_scale`: the same accelerations on a lighter or heavier vehicle."""
    base = base or Disturbance()
    k = mass_scale(vehicle)
    forces = ("sigma_u", "sigma_v", "sigma_r", "sigma_w", "delta_u", "delta_v", "delta_r",
              "delta_w")
    return replace(base, **{name: getattr(base, name) * k for name in forces})


def parameter_set(name: str) -> dict[str, float]:
    """The values, as ``component.name``, that put vehicle ``name`` into
    systems/paper.ssd: the plant's model and scaled disturbance, and on the controller
    the vehicle's model and thrust limits only."""
    vehicle, limits = VEHICLES[name]
    values = {f"plant.{k}": v for k, v in asdict(vehicle).items()}
    disturbance, paper = asdict(scaled_disturbance(vehicle)), asdict(Disturbance())
    values |= {f"plant.{k}": v for k, v in disturbance.items() if v != paper[k]}
    controller = asdict(controller_for(vehicle, limits))
    values |= {f"controller.{k}": controller[k] for k in (*MODEL, *asdict(limits))}
    return values


def write_parameter_set(name: str, path, comment: str) -> None:
    """Write :func:`parameter_set` as an SSP 1.0 ``.ssv`` file."""
    from pathlib import Path
    from xml.sax.saxutils import quoteattr

    rows = "\n".join(f'    <ssv:Parameter name={quoteattr(k)}><ssv:Real value="{v!r}"/>'
                     "</ssv:Parameter>" for k, v in parameter_set(name).items())
    Path(path).write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f"<!-- {comment}\n     Written by "
        f"auv_fmi.studies.vehicles.write_parameter_set({name!r}). -->\n"
        f'<ssv:ParameterSet version="1.0" name="{name}"\n'
        '    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">\n'
        f"  <ssv:Parameters>\n{rows}\n  </ssv:Parameters>\n</ssv:ParameterSet>\n")
