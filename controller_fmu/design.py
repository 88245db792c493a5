"""The controller's gains, bounds, initial estimates and covariance from the vehicle's
nominal model (m_u, m_v, m_r, m_w, W, the damping) and its thrust limits.

Every parameter listed in :data:`DERIVED` whose value is 0 (for a pair of bounds: both 0)
is derived here (controller_fmu.parameters.derive puts the values in); a value set
explicitly wins. The formulas, their reasoning and a worked example are in
docs/controller.md ("Gains from the vehicle"). For the default vehicle and thrust limits
they give exactly the gains tuned for the paper scenario.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

THETA_NAMES = ("m_u", "m_v", "m_r", "m_w", "W", "sigma_u", "sigma_v", "sigma_r", "sigma_w")
MASSES = ("m_u", "m_v", "m_r", "m_w")

#: Speed loops (39)-(46), per unit of the loop's mass (surge m_u, yaw m_r, heave m_w): the
#: closed-loop speed dynamics m_i edot_i = -k_is1 e_i - ... are then the same for every
#: vehicle. Values: the gains tuned for the default vehicle (215 / 80 / 265) over its mass.
PER_MASS = {
    "k_us1": 632.0 / 215.0, "k_rs1": 571.0 / 80.0, "k_ws1": 508.0 / 265.0,  # 1/s
    "k_ub": 1265.0 / 215.0, "k_rb": 286.0 / 80.0, "k_wb": 20340.0 / 265.0,  # 1/s2
    "eps_u": 12.6 / 215.0, "eps_r": 1429.0 / 80.0, "eps_w": 1.02 / 265.0,  # W/kg
}
GAIN_MASS = {gain: {"u": "m_u", "r": "m_r", "w": "m_w"}[gain.split("_")[1][0]]
             for gain in PER_MASS}

#: Bounds of the unknown disturbances as shares of the thrust limit that must hold them:
#: |sigma_u|, |sigma_v| <= 4 % of tau_u_max, |sigma_r| <= 2.5 % of tau_r_max,
#: |sigma_w|, |W - W_nominal| <= 2 % of tau_w_max; |Delta_i| in h_i (43) <= 2 %, 0.25 %,
#: 1 % of tau_i_max.
SIGMA_SHARE = {"sigma_u": ("tau_u_max", 0.04), "sigma_v": ("tau_u_max", 0.04),
               "sigma_r": ("tau_r_max", 0.025), "sigma_w": ("tau_w_max", 0.02),
               "W": ("tau_w_max", 0.02)}
DELTA_SHARE = {"delta_bound_u": ("tau_u_max", 0.02), "delta_bound_r": ("tau_r_max", 0.0025),
               "delta_bound_w": ("tau_w_max", 0.01)}

#: The bounds a current widens: the constant world-frame forces of (26).
CURRENT_BOUNDS = ("sigma_u", "sigma_v")

#: Mass estimates start at 70 % of the nominal mass, within 50 % to 150 % of it.
MASS_START, MASS_LOW, MASS_HIGH = 0.7, 0.5, 1.5

#: Initial RLS covariance. Under a change of vehicle size that scales masses and forces
#: alike, Gamma (units theta^2 / (N^2 s)) is unchanged for the masses and the forces; the
#: yaw inertia's entry scales with the inertia length squared, m_r / m_u.
GAMMA0 = {"m_u": 50.0, "m_v": 50.0, "m_w": 50.0, "W": 50.0, "sigma_u": 50.0,
          "sigma_v": 50.0, "sigma_r": 5.0, "sigma_w": 50.0}
GAMMA0_M_R_PER_LENGTH2 = 0.5 * 215.0 / 80.0  # Gamma0_m_r = this * m_r / m_u

#: Every parameter this module derives when it is 0.
DERIVED = (tuple(PER_MASS) + tuple(DELTA_SHARE)
           + tuple(f"{m}{s}" for m in MASSES for s in ("_hat0", "_min", "_max"))
           + ("W_hat0",)
           + tuple(f"{n}{s}" for n in SIGMA_SHARE for s in ("_min", "_max"))
           + tuple(f"Gamma0_{n}" for n in THETA_NAMES))


def pending(params: Any) -> list[str]:
    """The derivable parameters of ``params`` (an ARCParameters) still at 0 (bounds:
    pairs at 0, 0)."""
    values = asdict(params)
    names = [n for n in DERIVED if values[n] == 0.0]
    for name in SIGMA_SHARE:  # a single bound at 0 is a value, not a request
        low, high = f"{name}_min", f"{name}_max"
        if (low in names) != (high in names):
            names = [n for n in names if n not in (low, high)]
    return names


def derived_values(params: Any) -> dict[str, float]:
    """Every derivable parameter's formula value for the vehicle and limits of ``params``
    (an ARCParameters)."""
    p = asdict(params)
    values = {gain: per_mass * p[GAIN_MASS[gain]] for gain, per_mass in PER_MASS.items()}
    values |= {name: share * p[limit] for name, (limit, share) in DELTA_SHARE.items()}
    for mass in MASSES:
        values |= {f"{mass}_hat0": MASS_START * p[mass], f"{mass}_min": MASS_LOW * p[mass],
                   f"{mass}_max": MASS_HIGH * p[mass]}
    drag = current_drag(p)
    for name, (limit, share) in SIGMA_SHARE.items():
        centre = p["W"] if name == "W" else 0.0
        bound = share * p[limit] + (drag if name in CURRENT_BOUNDS else 0.0)
        values |= {f"{name}_min": centre - bound, f"{name}_max": centre + bound}
    values["W_hat0"] = p["W"]
    values |= {f"Gamma0_{n}": g for n, g in GAMMA0.items()}
    values["Gamma0_m_r"] = GAMMA0_M_R_PER_LENGTH2 * p["m_r"] / p["m_u"]
    return values


def current_drag(p: dict[str, float]) -> float:
    """What a current of speed c = ``current_max`` adds to the constant world-frame forces
    sigma_u, sigma_v: the model (3) damps the velocity over ground, the water the velocity
    relative to it. Its drag change d(U + c)(U + c) - d(U) U, taken at a vehicle moving
    at U = c over ground, k c + 3 k_q c^2, in surge or in sway, whichever is larger (sway
    for the vehicles here). It is neither constant nor world-fixed (it turns with the
    heading), so the bound lets the adaptation and the robust term (43) carry it; 0 for
    c = 0: the paper's bounds, to the bit."""
    c = p["current_max"]
    return max(p["k_u"] * c + 3.0 * p["k_uu"] * c * c, p["k_v"] * c + 3.0 * p["k_vv"] * c * c)
