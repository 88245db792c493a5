"""An independent statement of the paper's model in its own matrix form, eq (3)-(4):

    M nudot + C(nu) nu + D(nu) nu + g(X) = tau + J(psi)^-1 sigma + Delta

written with numpy matrices exactly as printed (plus the external input), so that the
tests check plant_fmu.core against the paper and not against itself.
"""

from __future__ import annotations

import numpy as np


def paper_rhs(t, state, tau, vehicle: dict, disturbance: dict, ext=(0.0, 0.0, 0.0, 0.0)):
    """d/dt of (x, y, z, psi, u, v, r, w) for inputs tau = (tau_u, tau_r, tau_w)."""
    _, _, _, psi, u, v, r, w = state
    p, d = vehicle, disturbance
    # eq (2), in the paper's order X = [x, y, psi, z], nu = [u, v, r, w]
    J = np.array([[np.cos(psi), -np.sin(psi), 0, 0],
                  [np.sin(psi), np.cos(psi), 0, 0],
                  [0, 0, 1, 0],
                  [0, 0, 0, 1]])
    nu = np.array([u, v, r, w])
    M = np.diag([p["m_u"], p["m_v"], p["m_r"], p["m_w"]])
    C = np.array([[0, 0, -p["m_v"] * v, 0],  # eq (4)
                  [0, 0, p["m_u"] * u, 0],
                  [p["m_v"] * v, -p["m_u"] * u, 0, 0],
                  [0, 0, 0, 0]])
    D = np.diag([p["k_u"] + p["k_uu"] * abs(u), p["k_v"] + p["k_vv"] * abs(v),
                 p["k_r"] + p["k_rr"] * abs(r), p["k_w"] + p["k_ww"] * abs(w)])
    g = np.array([0, 0, 0, -p["W"]])
    sigma = np.array([d["sigma_u"], d["sigma_v"], d["sigma_r"], d["sigma_w"]])
    Delta = np.array([d["delta_u"], d["delta_v"], d["delta_r"], d["delta_w"]]) * np.cos(
        d["delta_omega"] * t)
    tau_vec = np.array([tau[0], 0.0, tau[1], tau[2]])
    nudot = np.linalg.solve(M, tau_vec + np.linalg.inv(J) @ sigma + Delta + np.asarray(ext)
                            - C @ nu - D @ nu - g)
    Xdot = J @ nu  # eq (1): [xdot, ydot, psidot, zdot]
    return np.array([Xdot[0], Xdot[1], Xdot[3], Xdot[2], *nudot])
