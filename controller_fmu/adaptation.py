"""Indirect parameter adaptation, eqs (24)-(32): filtered linear regression, recursive
least squares with forgetting, normalisation and covariance freeze, element-wise
projection.

The paper writes the estimator in continuous time. Sampled at interval h, it is applied as
the exact discrete-time equivalent of the covariance law (30) over one sample,

    Gamma+ = (Gamma^-1 + (h / n) phi_f phi_f^T)^-1 = Gamma - Gamma phi_f (n/h I + phi_f^T
             Gamma phi_f)^-1 phi_f^T Gamma,        n = 1 + kappa tr(phi_f^T Gamma phi_f),

which keeps Gamma symmetric positive definite for any h (an Euler step would not), followed
by theta_hat+ = Proj(theta_hat + h Gamma+ zeta) with zeta from (29). The projection (32)
zeroes the components that push against an active bound; after the finite step the
estimate is clipped to the box, so property P1 (33) holds exactly at every sample.
"""

from __future__ import annotations

import numpy as np

N_THETA = 9
_EYE4 = np.eye(4)


def regression(lin_f: np.ndarray, lin: np.ndarray, held_f: np.ndarray, tau_f: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """phi_f (9 x 4) and v_f (4) of eqs (24)-(27) from the filtered signals.

    ``lin`` = [u, v, r, w, v r, u r, u v, cos psi, sin psi, d_u u, d_v v, d_r r, d_w w] at
    the current sample and ``lin_f`` their filtered values; ``held_f`` = filtered
    [tau_u, tau_r, tau_w] as applied (after the actuator limits). H_f s x = (x - x_f)/tau_f
    gives the filtered accelerations, and a filtered constant is the constant.
    """
    udot, vdot, rdot, wdot = (lin[:4] - lin_f[:4]) / tau_f
    vr, ur, uv, c, s, du_u, dv_v, dr_r, dw_w = lin_f[4:]
    phi = np.zeros((N_THETA, 4))
    # eq (27), one column per regression row: surge, sway, yaw, heave
    phi[:, 0] = (udot, -vr, 0.0, 0.0, 0.0, -c, -s, 0.0, 0.0)
    phi[:, 1] = (ur, vdot, 0.0, 0.0, 0.0, s, -c, 0.0, 0.0)
    phi[:, 2] = (-uv, uv, rdot, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0)
    phi[:, 3] = (0.0, 0.0, 0.0, wdot, -1.0, 0.0, 0.0, 0.0, -1.0)
    # eq (25)
    v_f = np.array((-du_u + held_f[0], -dv_v, -dr_r + held_f[1], -dw_w + held_f[2]))
    return phi, v_f


def project(theta: np.ndarray, step: np.ndarray, low: np.ndarray, high: np.ndarray
            ) -> np.ndarray:
    """theta + Proj(step), eq (32), then clipped to [low, high] (P1, eq 33)."""
    blocked = ((theta >= high) & (step > 0.0)) | ((theta <= low) & (step < 0.0))
    return np.clip(theta + np.where(blocked, 0.0, step), low, high)


class RLSEstimator:
    """theta_hat and Gamma of eqs (28)-(32)."""

    def __init__(self, theta0, theta_min, theta_max, gamma0, mu: float, kappa: float,
                 lambda_M: float):
        self.theta = np.array(theta0, float)
        self.low, self.high = np.array(theta_min, float), np.array(theta_max, float)
        self.Gamma = np.diag(np.array(gamma0, float))
        self.mu, self.kappa, self.lambda_M = mu, kappa, lambda_M
        self.frozen = False

    def lambda_max(self) -> float:
        """Largest eigenvalue of Gamma (symmetric)."""
        return float(np.linalg.eigvalsh(self.Gamma)[-1])

    def _below_limit(self) -> bool:
        # trace >= lambda_max for a positive definite matrix: a cheap sufficient test
        trace = float(np.trace(self.Gamma))
        return trace <= self.lambda_M or self.lambda_max() <= self.lambda_M

    def update(self, phi: np.ndarray, v_f: np.ndarray, h: float) -> np.ndarray:
        """One sample of the estimator with regressor phi (9 x 4), measurement v_f (4)."""
        G = self.Gamma
        G_phi = G @ phi
        info = phi.T @ G_phi  # phi^T Gamma phi (4 x 4)
        n = 1.0 + self.kappa * float(np.trace(info))  # normalisation of (29)-(30)
        sigma_p = phi.T @ self.theta - v_f  # prediction error (28)
        zeta = -(phi @ sigma_p) / n  # (29)
        self.frozen = not self._below_limit()
        if not self.frozen:  # (30): Gamma frozen when lambda_max > lambda_M
            gain = np.linalg.solve((n / h) * _EYE4 + info, G_phi.T)
            G = G - G_phi @ gain + (h * self.mu) * G
            self.Gamma = G = 0.5 * (G + G.T)  # keep it symmetric against round-off
        self.theta = project(self.theta, h * (G @ zeta), self.low, self.high)  # (31)
        return self.theta
