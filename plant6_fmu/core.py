"""A 6-DOF underwater vehicle: Fossen's vectorial model (Fossen, Handbook of Marine Craft
Hydrodynamics and Motion Control, 2nd ed., 2021; the equation numbers below are the
2011 edition's, where they differ the 2021 edition has the same equations in ch. 3-8).

    eta' = J(eta) nu                                        (2.40)
    M nu_r' + C(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau    (8.26, current: 10.1-10.2)

eta = (x, y, z, phi, theta, psi) in NED, nu = (u, v, w, p, q, r) in the body frame, over
ground; nu_r = nu - nu_c with nu_c = (R(Theta)^T v_c, 0, 0, 0) for an irrotational
current of constant NED velocity v_c, so that nu' = nu_r' - (S(omega) R^T v_c, 0) with
omega = (p, q, r). M = M_RB + M_A (3.44, 6.41; the added mass diagonal), C = C_RB + C_A
(C_RB in the parametrisation independent of the linear velocity, 3.57, for which
M_RB nu' + C_RB(nu) nu = M_RB nu_r' + C_RB(nu_r) nu_r holds, Property 8.1; C_A 6.43),
D(nu_r) = -diag(X_u, ..., N_r) - diag(X_u|u| |u_r|, ..., N_r|r| |r|) (linear and
quadratic damping), g(eta) the restoring forces of W = m g and B = rho g V acting at the
centres of gravity r_g and buoyancy r_b (4.6). tau is the body wrench (X, Y, Z, K, M, N).

Integrated with the classic RK4 at sub-steps of at most ``h_max`` over each step, inputs
held. Plain numpy on 6-vectors: this core is the readable reference (its C twin is the
fast one); tests/test_plant6.py holds it to an independent integration (scipy).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from fmu_common.validate import ParameterError, finite, positive

STATE_NAMES = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
#: the body wrench (X, Y, Z, K, M, N), named as the 4-DOF plant's thrust inputs where they
#: overlap (tau_u, tau_w, tau_r), and the current's NED velocity, as the 4-DOF plant's
INPUT_NAMES = ("tau_u", "tau_v", "tau_w", "tau_p", "tau_q", "tau_r",
               "current_x", "current_y", "current_z")
#: the 4-DOF plant's outputs under the same names, then roll, pitch and their rates
OUTPUT_NAMES = ("x", "y", "z", "psi", "u", "v", "r", "w", "udot", "vdot", "rdot", "wdot",
                "phi", "theta", "p", "q")


#: the parameters that must be > 0 (the rest: finite; the hydrodynamic derivatives <= 0)
POSITIVE = ("m", "volume", "rho", "g", "I_x", "I_y", "I_z")


@dataclass(frozen=True)
class Vehicle6Parameters:
    """Rigid body, added mass, damping and restoring forces of a 6-DOF vehicle (SI units,
    Fossen's notation: added-mass and damping derivatives are negative)."""

    m: float = 1.0  # kg
    volume: float = 0.001  # m3, displaced (the defaults: neutral in fresh water)
    rho: float = 1000.0  # kg/m3
    g: float = 9.81  # m/s2
    x_g: float = 0.0  # m, centre of gravity in the body frame
    y_g: float = 0.0
    z_g: float = 0.0
    x_b: float = 0.0  # m, centre of buoyancy
    y_b: float = 0.0
    z_b: float = 0.0
    I_x: float = 1.0  # kg m2, about the body origin's axes through the centre of gravity
    I_y: float = 1.0
    I_z: float = 1.0
    X_udot: float = 0.0  # kg (added mass)
    Y_vdot: float = 0.0
    Z_wdot: float = 0.0
    K_pdot: float = 0.0  # kg m2
    M_qdot: float = 0.0
    N_rdot: float = 0.0
    X_u: float = 0.0  # N s/m (linear damping)
    Y_v: float = 0.0
    Z_w: float = 0.0
    K_p: float = 0.0  # N m s
    M_q: float = 0.0
    N_r: float = 0.0
    X_uu: float = 0.0  # N s2/m2 (quadratic damping, X_u|u|)
    Y_vv: float = 0.0
    Z_ww: float = 0.0
    K_pp: float = 0.0  # N m s2
    M_qq: float = 0.0
    N_rr: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):  # in field order, which the C twin follows
            finite(f.name, getattr(self, f.name))
            if f.name in POSITIVE:
                positive(f.name, getattr(self, f.name))
        for f in fields(self):
            if f.name[:1] in "XYZKMN" and getattr(self, f.name) > 0.0:
                raise ParameterError(f"parameter {f.name} = {getattr(self, f.name)} must be "
                                     "<= 0 (Fossen's sign: added mass and damping oppose)")
        # with m > 0, positive principal inertias and these signs, M = M_RB + M_A is
        # positive definite for any r_g: the model can always be solved for nu_r

    @property
    def W(self) -> float:  # noqa: N802 (Fossen's symbol)
        """Weight m g [N]."""
        return self.m * self.g

    @property
    def B(self) -> float:  # noqa: N802 (Fossen's symbol)
        """Buoyancy rho g V [N]."""
        return self.rho * self.g * self.volume


def skew(a) -> np.ndarray:
    """S(a), with S(a) b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def _inertia(p: Vehicle6Parameters) -> tuple[np.ndarray, np.ndarray]:
    """r_g and I_b = I_g - m S(r_g)^2, the inertia about the body origin (3.37)."""
    r_g = np.array([p.x_g, p.y_g, p.z_g])
    s = skew(r_g)
    return r_g, np.diag([p.I_x, p.I_y, p.I_z]) - p.m * s @ s


def mass_matrix(p: Vehicle6Parameters) -> np.ndarray:
    """M = M_RB + M_A (3.44 and the added mass's diagonal)."""
    r_g, inertia = _inertia(p)
    s = skew(r_g)
    m_rb = np.block([[p.m * np.eye(3), -p.m * s], [p.m * s, inertia]])
    m_a = -np.diag([p.X_udot, p.Y_vdot, p.Z_wdot, p.K_pdot, p.M_qdot, p.N_rdot])
    return m_rb + m_a


#: The BlueROV2 Heavy: M. von Benzon, F. F. Sorensen, E. Uth, J. Jouffroy, J. Liniger,
#: S. Pedersen, "An Open-Source Benchmark Simulator: Control of a BlueROV2 Underwater
#: Robot", J. Mar. Sci. Eng. 10 (2022) 1898, Table A1 (the added mass with Fossen's sign:
#: the paper prints it positive); fresh water, g = 9.82 m/s2 as there.
BLUEROV2_HEAVY = Vehicle6Parameters(
    m=13.5, volume=0.0134, rho=1000.0, g=9.82, z_b=-0.01,
    I_x=0.26, I_y=0.23, I_z=0.37,
    X_udot=-6.36, Y_vdot=-7.12, Z_wdot=-18.68, K_pdot=-0.189, M_qdot=-0.135, N_rdot=-0.222,
    X_u=-13.7, Y_v=0.0, Z_w=-33.0, K_p=0.0, M_q=-0.8, N_r=0.0,
    X_uu=-141.0, Y_vv=-217.0, Z_ww=-190.0, K_pp=-1.19, M_qq=-0.47, N_rr=-1.5)


def _remus100() -> Vehicle6Parameters:
    """The REMUS 100 of T. Prestero, "Verification of a Six-Degree of Freedom Simulation
    Model for the REMUS Autonomous Underwater Vehicle", MSc thesis, MIT/WHOI, 2001, ch. 4
    (as Fossen 2021 uses it), with the origin at the centre of buoyancy: W = 299 N, B =
    306 N in sea water (rho = 1030 kg/m3), z_g = 0.0196 m; I_x, I_y, I_z = 0.177, 3.45,
    3.45 kg m2; added mass X_udot = -0.93 kg, Y_vdot = Z_wdot = -35.5 kg, K_pdot = -0.0704,
    M_qdot = N_rdot = -4.88 kg m2 (the diagonal; the cross terms Y_rdot, Z_qdot are left
    out); cross-flow drag X_u|u| = -1.62, Y_v|v| = -1310, Z_w|w| = -131 kg/m, K_p|p| =
    -1.3e-4, M_q|q| = -188, N_r|r| = -94 kg m2; the body lift Y_uv = Z_uw = -28.6 kg/m and
    N_ur = M_uq = -2.0 kg m linearised at the paper's 0.5 m/s, as the project's 4-DOF
    REMUS 100 (auv_fmi.studies.vehicles.REMUS100). Roll and pitch get linear damping of
    ratio 0.3 and 0.8 at their restoring natural frequencies, as Fossen's Python Vehicle
    Simulator (vehicles/remus100.py) does: Prestero's tables have none in roll, and his
    pitch damping comes from the fins."""
    rho, g, W, B, z_g = 1030.0, 9.81, 299.0, 306.0, 0.0196
    m, I_x, I_y, K_pdot, M_qdot = W / g, 0.177, 3.45, -0.0704, -4.88

    def damping(zeta: float, inertia: float) -> float:
        """-2 zeta omega_n J with omega_n = sqrt(z_g W / J): the linear damping [N m s]."""
        return -2.0 * zeta * math.sqrt(z_g * W / inertia) * inertia

    return Vehicle6Parameters(
        m=m, volume=B / (rho * g), rho=rho, g=g, z_g=z_g, I_x=I_x, I_y=I_y, I_z=3.45,
        X_udot=-0.93, Y_vdot=-35.5, Z_wdot=-35.5, K_pdot=K_pdot, M_qdot=M_qdot,
        N_rdot=-4.88, X_u=0.0, Y_v=-14.3, Z_w=-14.3, K_p=damping(0.3, I_x - K_pdot),
        M_q=damping(0.8, I_y - M_qdot), N_r=-1.0, X_uu=-1.62, Y_vv=-1310.0, Z_ww=-131.0,
        K_pp=-1.3e-4, M_qq=-188.0, N_rr=-94.0)


REMUS100 = _remus100()


def rotation(phi: float, theta: float, psi: float) -> np.ndarray:
    """R(Theta), body to NED (2.18), zyx convention."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta),
                              math.sin(theta), math.cos(psi), math.sin(psi))
    return np.array([[cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
                     [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
                     [-st, ct * sf, ct * cf]])


def euler_rates(phi: float, theta: float) -> np.ndarray:
    """T(Theta), body angular velocity to Euler-angle rates (2.28); singular at
    theta = +-90 deg."""
    cf, sf, ct, tt = math.cos(phi), math.sin(phi), math.cos(theta), math.tan(theta)
    return np.array([[1.0, sf * tt, cf * tt], [0.0, cf, -sf], [0.0, sf / ct, cf / ct]])


class Plant6Model:
    """The vehicle of ``params`` from ``state`` (STATE_NAMES order), stepped with its
    inputs held."""

    def __init__(self, params: Vehicle6Parameters = BLUEROV2_HEAVY,
                 state=(0.0,) * 12, h_max: float = 0.001):
        self.p = params
        positive("h_max", h_max)
        self.h_max = float(h_max)
        if len(state) != 12:
            raise ValueError(f"state must have 12 entries {STATE_NAMES}, got {len(state)}")
        self.state = np.array([finite(f"{n}0", v) for n, v in zip(STATE_NAMES, state)])
        self.M = mass_matrix(params)
        self.M_inv = np.linalg.inv(self.M)
        self.r_g, self.I_b = _inertia(params)
        self.r_b = np.array([params.x_b, params.y_b, params.z_b])
        self.A11 = -np.diag([params.X_udot, params.Y_vdot, params.Z_wdot])
        self.A22 = -np.diag([params.K_pdot, params.M_qdot, params.N_rdot])
        self.linear = -np.array([params.X_u, params.Y_v, params.Z_w, params.K_p, params.M_q,
                                 params.N_r])
        self.quadratic = -np.array([params.X_uu, params.Y_vv, params.Z_ww, params.K_pp,
                                    params.M_qq, params.N_rr])

    def coriolis(self, nu_r: np.ndarray) -> np.ndarray:
        """C(nu_r) nu_r = (C_RB + C_A)(nu_r) nu_r (3.57, 6.43)."""
        m, r_g, inertia = self.p.m, self.r_g, self.I_b
        v1, v2 = nu_r[:3], nu_r[3:]
        s2 = skew(v2)
        c_rb = np.block([[m * s2, -m * s2 @ skew(r_g)],
                         [m * skew(r_g) @ s2, -skew(inertia @ v2)]])
        a1, a2 = self.A11 @ v1, self.A22 @ v2
        c_a = np.block([[np.zeros((3, 3)), -skew(a1)], [-skew(a1), -skew(a2)]])
        return (c_rb + c_a) @ nu_r

    def restoring(self, phi: float, theta: float) -> np.ndarray:
        """g(eta) (4.6)."""
        p, r_g, r_b = self.p, self.r_g, self.r_b
        W, B = p.W, p.B
        sf, cf, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
        (x_g, y_g, z_g), (x_b, y_b, z_b) = r_g, r_b
        return np.array([
            (W - B) * st,
            -(W - B) * ct * sf,
            -(W - B) * ct * cf,
            -(y_g * W - y_b * B) * ct * cf + (z_g * W - z_b * B) * ct * sf,
            (z_g * W - z_b * B) * st + (x_g * W - x_b * B) * ct * cf,
            -(x_g * W - x_b * B) * ct * sf - (y_g * W - y_b * B) * st])

    def derivatives(self, state: np.ndarray, tau: np.ndarray,
                    current: np.ndarray) -> np.ndarray:
        """(eta', nu') at ``state`` for the wrench ``tau`` and the NED current."""
        phi, theta, psi = state[3:6]
        nu = state[6:]
        R = rotation(phi, theta, psi)
        nu_c1 = R.T @ current
        nu_r = nu.copy()
        nu_r[:3] -= nu_c1
        damping = (self.linear + self.quadratic * np.abs(nu_r)) * nu_r
        nu_r_dot = self.M_inv @ (tau - self.coriolis(nu_r) - damping
                                 - self.restoring(phi, theta))
        nu_dot = nu_r_dot.copy()
        nu_dot[:3] -= np.cross(nu[3:], nu_c1)  # d/dt R^T v_c = -S(omega) R^T v_c
        eta_dot = np.concatenate((R @ nu[:3], euler_rates(phi, theta) @ nu[3:]))
        return np.concatenate((eta_dot, nu_dot))

    def step(self, t: float, h: float, tau, current=(0.0, 0.0, 0.0)) -> np.ndarray:
        """Advance from t to t + h with the wrench ``tau`` (X, Y, Z, K, M, N) and the NED
        ``current`` held; return the new state."""
        tau, current = np.asarray(tau, dtype=float), np.asarray(current, dtype=float)
        n = max(1, math.ceil(h / self.h_max - 1e-9))
        dt = h / n
        x = self.state
        f = self.derivatives
        for _ in range(n):
            k1 = f(x, tau, current)
            k2 = f(x + 0.5 * dt * k1, tau, current)
            k3 = f(x + 0.5 * dt * k2, tau, current)
            k4 = f(x + dt * k3, tau, current)
            x = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        self.state = x
        return x

    def outputs(self, tau, current=(0.0, 0.0, 0.0)) -> dict[str, float]:
        """OUTPUT_NAMES at the current state, the accelerations for ``tau`` and
        ``current``."""
        x = self.state
        rates = self.derivatives(x, np.asarray(tau, dtype=float),
                                 np.asarray(current, dtype=float))
        values = dict(zip(STATE_NAMES, x.tolist()))
        values |= {"udot": float(rates[6]), "vdot": float(rates[7]),
                   "wdot": float(rates[8]), "rdot": float(rates[11])}
        return {name: values[name] for name in OUTPUT_NAMES}


def four_dof(params: Vehicle6Parameters) -> dict[str, float]:
    """The 4-DOF values a 4-DOF controller is told for this vehicle: m_u = m - X_udot,
    m_v = m - Y_vdot, m_w = m - Z_wdot, m_r = I_z - N_rdot, the linear and quadratic
    damping, and W = m g - rho g V (the net weight, heave down positive)."""
    p = params
    damping = {"k_u": p.X_u, "k_uu": p.X_uu, "k_v": p.Y_v, "k_vv": p.Y_vv, "k_r": p.N_r,
               "k_rr": p.N_rr, "k_w": p.Z_w, "k_ww": p.Z_ww}
    return {"m_u": p.m - p.X_udot, "m_v": p.m - p.Y_vdot, "m_w": p.m - p.Z_wdot,
            "m_r": p.I_z - p.N_rdot, **{k: 0.0 - v for k, v in damping.items()},
            "W": p.W - p.B}
