"""Published vehicle parameter sets, and the matching controller settings.

Every value stays an FMU parameter: a user who has the paper's Table I enters it there.
"""

from __future__ import annotations

from dataclasses import asdict, replace

from controller_fmu.parameters import ARCParameters
from plant_fmu.core import VehicleParameters

#: Default: the heavy underactuated vehicle of K. D. Do and Z. P. Jiang (ERRATA.md).
DO_JIANG = VehicleParameters()

#: BlueROV2 heavy configuration, C.-J. Wu (2018), as listed in ERRATA.md.
BLUEROV2 = VehicleParameters(m_u=17.0, m_v=24.2, m_r=0.28, m_w=26.07, k_u=4.03, k_uu=18.18,
                             k_v=6.22, k_vv=21.66, k_r=0.07, k_rr=1.55, k_w=5.18, k_ww=36.99,
                             W=-2.0)

VEHICLES = {"do_jiang": DO_JIANG, "bluerov2": BLUEROV2}

DAMPING = ("k_u", "k_uu", "k_v", "k_vv", "k_r", "k_rr", "k_w", "k_ww")
MASSES = ("m_u", "m_v", "m_r", "m_w")


#: Speed-loop gains and the mass each one scales with (the sampled loops' limits are m / h).
GAIN_MASS = {"k_us1": "m_u", "k_ub": "m_u", "eps_u": "m_u", "k_rs1": "m_r", "k_rb": "m_r",
             "eps_r": "m_r", "k_ws1": "m_w", "k_wb": "m_w", "eps_w": "m_w"}


def controller_for(vehicle: VehicleParameters, base: ARCParameters | None = None,
                   scale_gains: bool = False) -> ARCParameters:
    """``base`` (default gains) with the vehicle's known damping, and mass estimates that
    start at 70 % of its masses within bounds of 0.5 to 1.5 times them. With
    ``scale_gains`` the speed-loop gains are scaled by the ratio of the vehicle's masses to
    the default vehicle's, which keeps the closed-loop speed-loop dynamics the same."""
    base = base or ARCParameters()
    values, default = asdict(vehicle), asdict(DO_JIANG)
    changes = {name: values[name] for name in DAMPING}
    if scale_gains:
        changes |= {gain: getattr(base, gain) * values[mass] / default[mass]
                    for gain, mass in GAIN_MASS.items()}
    for name in MASSES:
        changes |= {f"{name}_hat0": 0.7 * values[name], f"{name}_min": 0.5 * values[name],
                    f"{name}_max": 1.5 * values[name]}
    return replace(base, **changes)
