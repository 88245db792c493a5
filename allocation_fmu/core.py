"""Thrust allocation with attitude hold for the BlueROV2 Heavy's eight T200 thrusters.

A 4-DOF controller commands surge force tau_u, yaw moment tau_r and heave force tau_w;
the vehicle also needs its roll and pitch held level, as ArduSub's stabilise mode does.
The allocation builds the demanded body wrench

    tau_d = (tau_u, 0, tau_w, K, M, tau_r),
    K = -k_phi phi - d_phi p,  M = -k_theta theta - d_theta q,

(no sway force: the controller's vehicle is underactuated), with the attitude hold a PD
whose gains put roll and pitch at the natural frequency ``omega`` with damping ``zeta``
from the vehicle's inertias with added mass, J_phi = I_x - K_pdot and J_theta = I_y -
M_qdot: k = J omega^2, d = 2 zeta omega J. The thrusts are the weighted pseudo-inverse
f = W^-1 B^T (B W^-1 B^T)^-1 tau_d (Fossen 2021, eq. 11.15; B from t200_fmu.core). A
demand beyond the thrusters' reach is scaled down as a whole until the largest thrust is
F_MAX, so that the delivered wrench keeps the demanded direction; the commands are eq.
(18) inverted (t200_fmu.core.command_for).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from fmu_common.validate import ParameterError, finite, nonnegative, positive
from plant6_fmu.core import BLUEROV2_HEAVY, Vehicle6Parameters
from t200_fmu.core import F_MAX, command_for, configuration

#: the controller's axes in the wrench (X, Y, Z, K, M, N)
SURGE, HEAVE, YAW = 0, 2, 5
#: Allocation.limits: the vectored thrusters' share given to surge (the rest: yaw), and
#: the roll and pitch error whose hold moments are kept in reserve [rad] (5 deg). 0.9:
#: the paper's 0.5 m/s into a 0.2 m/s current is 0.7 m/s through the water, whose drag
#: on the BlueROV2 Heavy (13.7 u + 141 u^2 = 78.7 N) is 0.91 of its 86.6 N of surge;
#: 0.8 to 0.96 measured in docs/vehicles.md
SURGE_SHARE = 0.9
ATTITUDE_MARGIN = 0.0873


@dataclass(frozen=True)
class AllocationParameters:
    """The attitude hold (natural frequency [rad/s], damping ratio), the vehicle's roll
    and pitch inertias it is designed from (the 6-DOF plant's names: I_x, I_y [kg m2],
    the added inertias K_pdot, M_qdot <= 0 [kg m2]; default the BlueROV2 Heavy's) and
    the thrusters' allocation weights (larger: less used)."""

    omega: float = 8.0
    zeta: float = 1.0
    I_x: float = BLUEROV2_HEAVY.I_x
    I_y: float = BLUEROV2_HEAVY.I_y
    K_pdot: float = BLUEROV2_HEAVY.K_pdot
    M_qdot: float = BLUEROV2_HEAVY.M_qdot
    weight_1: float = 1.0
    weight_2: float = 1.0
    weight_3: float = 1.0
    weight_4: float = 1.0
    weight_5: float = 1.0
    weight_6: float = 1.0
    weight_7: float = 1.0
    weight_8: float = 1.0

    def __post_init__(self) -> None:
        for f in fields(self):  # in field order, which the C twin follows
            check = nonnegative if f.name == "zeta" else (
                finite if f.name.endswith("dot") else positive)
            check(f.name, getattr(self, f.name))
        for name in ("K_pdot", "M_qdot"):
            if getattr(self, name) > 0.0:
                raise ParameterError(f"parameter {name} = {getattr(self, name)} must be "
                                     "<= 0 (Fossen's sign: added mass and damping oppose)")

    @classmethod
    def of(cls, vehicle: Vehicle6Parameters, **values: float) -> AllocationParameters:
        """The parameters for ``vehicle``'s inertias, with ``values`` (omega, ...)."""
        return cls(I_x=vehicle.I_x, I_y=vehicle.I_y, K_pdot=vehicle.K_pdot,
                   M_qdot=vehicle.M_qdot, **values)

    @property
    def weights(self) -> tuple[float, ...]:
        return tuple(getattr(self, f"weight_{i}") for i in range(1, 9))

    def gains(self) -> tuple[float, float, float, float]:
        """(k_phi, d_phi, k_theta, d_theta): k = J omega^2, d = 2 zeta omega J with
        J_phi = I_x - K_pdot, J_theta = I_y - M_qdot."""
        J_phi, J_theta = self.I_x - self.K_pdot, self.I_y - self.M_qdot
        w, z = self.omega, self.zeta
        return J_phi * w * w, 2 * z * w * J_phi, J_theta * w * w, 2 * z * w * J_theta


def commands_for(thrusts) -> list[float]:
    """The normalised commands whose steady thrusts are ``thrusts`` (eq. (18) inverted)."""
    return [command_for(float(f)) for f in thrusts]


class Allocation:
    """The wrench demand to the eight commands (f = B+ tau_d, B+ the weighted
    pseudo-inverse)."""

    def __init__(self, params: AllocationParameters | None = None):
        self.p = params or AllocationParameters()
        self.k_phi, self.d_phi, self.k_theta, self.d_theta = self.p.gains()
        B = configuration()
        W_inv = np.diag([1.0 / w for w in self.p.weights])
        self.B = B
        self.B_plus = W_inv @ B.T @ np.linalg.inv(B @ W_inv @ B.T)

    def wrench(self, tau_u: float, tau_r: float, tau_w: float, phi: float, theta: float,
               p: float, q: float) -> np.ndarray:
        """tau_d: the controller's forces and the attitude hold's moments."""
        return np.array([tau_u, 0.0, tau_w, -self.k_phi * phi - self.d_phi * p,
                         -self.k_theta * theta - self.d_theta * q, tau_r])

    def allocate(self, demand: np.ndarray) -> tuple[np.ndarray, float]:
        """The eight thrusts for ``demand``, scaled as a whole to within +-F_MAX, and the
        scale (the share of the demand delivered: 1 unless a thrust saturates)."""
        f = self.B_plus @ demand
        largest = float(np.abs(f).max())
        if largest > F_MAX:
            share = F_MAX / largest
            return f * share, share
        return f, 1.0

    def thrusts(self, demand: np.ndarray) -> np.ndarray:
        """The eight thrusts for ``demand`` (:meth:`allocate`)."""
        return self.allocate(demand)[0]

    def commands(self, demand: np.ndarray) -> list[float]:
        """The eight normalised commands for ``demand``."""
        return commands_for(self.thrusts(demand))

    def axis_limits(self) -> dict[str, float]:
        """The largest surge force, yaw moment and heave force the allocation delivers,
        each alone (tau_u_max, tau_r_max, tau_w_max)."""
        unit = np.eye(6)
        return {name: float(F_MAX / np.abs(self.B_plus @ unit[axis]).max())
                for name, axis in (("tau_u_max", SURGE), ("tau_r_max", YAW),
                                   ("tau_w_max", HEAVE))}

    def limits(self, surge_share: float = SURGE_SHARE,
               attitude: float = ATTITUDE_MARGIN) -> dict[str, float]:
        """What the controller is told: limits it can demand all at once. Surge and yaw
        share the four vectored thrusters, so the limits of :meth:`axis_limits` cannot be
        had together: a demand at both saturates, and the scaling that keeps the
        direction takes from every axis (a limit cycle through the yaw loop,
        docs/vehicles.md). Here surge gets ``surge_share`` of its limit and yaw the rest
        of its own (the vectored thrusters carry only these two); the vertical thrusters
        carry the pitch moment of the surge force (the vectored ones sit below the
        origin), the hold's moments at an ``attitude`` error [rad] of roll and pitch, and
        heave gets what is left of them. No corner of the box saturates a thruster."""
        if not 0.0 < surge_share < 1.0:
            raise ValueError(f"surge_share = {surge_share} must be between 0 and 1")
        alone = self.axis_limits()
        box = np.zeros(6)
        box[SURGE] = surge_share * alone["tau_u_max"]
        box[YAW] = (1.0 - surge_share) * alone["tau_r_max"]
        box[3], box[4] = self.k_phi * attitude, self.k_theta * attitude
        used = np.abs(self.B_plus) @ box  # each thruster's largest thrust without heave
        heave = np.abs(self.B_plus[:, HEAVE])
        if used.max() > F_MAX * (1.0 + 1e-12):
            raise ValueError(f"attitude = {attitude} rad leaves no thrust for heave")
        share = min((F_MAX - u) / c for u, c in zip(used, heave) if c > 1e-12)
        return {"tau_u_max": float(box[SURGE]), "tau_r_max": float(box[YAW]),
                "tau_w_max": float(share)}
