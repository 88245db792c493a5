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

from dataclasses import dataclass

import numpy as np

from fmu_common.validate import nonnegative, positive
from plant6_fmu.core import BLUEROV2_HEAVY, Vehicle6Parameters
from t200_fmu.core import F_MAX, command_for, configuration

#: the controller's axes in the wrench (X, Y, Z, K, M, N)
SURGE, HEAVE, YAW = 0, 2, 5


@dataclass(frozen=True)
class AttitudeHold:
    """The roll and pitch PD: natural frequency [rad/s] and damping ratio."""

    omega: float = 8.0
    zeta: float = 1.0

    def __post_init__(self) -> None:
        positive("omega", self.omega)
        nonnegative("zeta", self.zeta)

    def gains(self, vehicle: Vehicle6Parameters) -> tuple[float, float, float, float]:
        """(k_phi, d_phi, k_theta, d_theta) from the vehicle's inertias with added mass."""
        J_phi, J_theta = vehicle.I_x - vehicle.K_pdot, vehicle.I_y - vehicle.M_qdot
        w, z = self.omega, self.zeta
        return J_phi * w * w, 2 * z * w * J_phi, J_theta * w * w, 2 * z * w * J_theta


class Allocation:
    """The wrench demand to the eight commands, with the thrusters' ``weights``."""

    def __init__(self, vehicle: Vehicle6Parameters = BLUEROV2_HEAVY,
                 hold: AttitudeHold | None = None, weights=(1.0,) * 8):
        self.hold = hold or AttitudeHold()
        self.k_phi, self.d_phi, self.k_theta, self.d_theta = self.hold.gains(vehicle)
        w = np.array([positive(f"weight {i + 1}", v) for i, v in enumerate(weights)])
        B = configuration()
        W_inv = np.diag(1.0 / w)
        self.B = B
        self.B_plus = W_inv @ B.T @ np.linalg.inv(B @ W_inv @ B.T)

    def wrench(self, tau_u: float, tau_r: float, tau_w: float, phi: float, theta: float,
               p: float, q: float) -> np.ndarray:
        """tau_d: the controller's forces and the attitude hold's moments."""
        return np.array([tau_u, 0.0, tau_w, -self.k_phi * phi - self.d_phi * p,
                         -self.k_theta * theta - self.d_theta * q, tau_r])

    def thrusts(self, demand: np.ndarray) -> np.ndarray:
        """The eight thrusts for ``demand``, scaled as a whole to within +-F_MAX."""
        f = self.B_plus @ demand
        largest = np.abs(f).max()
        return f * (F_MAX / largest) if largest > F_MAX else f

    def commands(self, demand: np.ndarray) -> list[float]:
        """The eight normalised commands for ``demand``."""
        return [command_for(float(f)) for f in self.thrusts(demand)]

    def limits(self) -> dict[str, float]:
        """The largest surge force, yaw moment and heave force the allocation delivers
        alone: what the controller is told (tau_u_max, tau_r_max, tau_w_max)."""
        unit = np.eye(6)
        return {name: float(F_MAX / np.abs(self.B_plus @ unit[axis]).max())
                for name, axis in (("tau_u_max", SURGE), ("tau_r_max", YAW),
                                   ("tau_w_max", HEAVE))}
