"""The 6-DOF plant's core (plant6_fmu.core, Fossen's vectorial model) against an
independent integration of the same physics: scipy's DOP853 on the equations written the
other way round, Newton-Euler with the current's acceleration on the added mass
(M_RB nu' + C_RB(nu) nu + M_A nu_r' + C_A(nu_r) nu_r + D(nu_r) nu_r + g = tau), where the
core uses Fossen's Property 8.1 (the same equations in nu_r). Also the BlueROV2 Heavy's
published values, the 4-DOF values a 4-DOF controller is told, a vehicle at rest in
equilibrium staying there, and the parameter checks."""

from __future__ import annotations

import math
import re
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from fmu_common.validate import ParameterError
from plant6_fmu.core import (
    BLUEROV2_HEAVY,
    OUTPUT_NAMES,
    Plant6Model,
    Vehicle6Parameters,
    four_dof,
)

#: the BlueROV2 Heavy with its centres of gravity and buoyancy moved off the origin, so
#: that every coupling term of M_RB, C_RB and g(eta) is exercised
OFF_CENTRE = replace(BLUEROV2_HEAVY, x_g=0.01, y_g=-0.005, z_g=0.02, x_b=0.005, y_b=0.004,
                     z_b=-0.01)


def newton_euler(p: Vehicle6Parameters, tau, current):
    """The right-hand side written independently of plant6_fmu.core: vectors, no
    matrices of C, the current's acceleration on the added mass."""
    m, W, B = p.m, p.m * p.g, p.rho * p.g * p.volume
    r_g, r_b = np.array([p.x_g, p.y_g, p.z_g]), np.array([p.x_b, p.y_b, p.z_b])
    I_b = np.diag([p.I_x, p.I_y, p.I_z]) - m * (np.outer(r_g, r_g) - r_g @ r_g * np.eye(3))
    A1 = -np.array([p.X_udot, p.Y_vdot, p.Z_wdot])
    A2 = -np.array([p.K_pdot, p.M_qdot, p.N_rdot])
    lin = -np.array([p.X_u, p.Y_v, p.Z_w, p.K_p, p.M_q, p.N_r])
    quad = -np.array([p.X_uu, p.Y_vv, p.Z_ww, p.K_pp, p.M_qq, p.N_rr])
    M_rb = np.zeros((6, 6))
    M_rb[:3, :3] = m * np.eye(3)
    M_rb[:3, 3:] = np.array([[0, m * r_g[2], -m * r_g[1]],  # -m S(r_g), S(r) x = r x x
                             [-m * r_g[2], 0, m * r_g[0]], [m * r_g[1], -m * r_g[0], 0]])
    M_rb[3:, :3] = -M_rb[:3, 3:]
    M_rb[3:, 3:] = I_b
    M_A = np.diag(np.concatenate((A1, A2)))
    tau, current = np.asarray(tau, float), np.asarray(current, float)

    def rhs(_, s):
        phi, theta, psi = s[3:6]
        v, w = s[6:9], s[9:]
        cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta),
                                  math.sin(theta), math.cos(psi), math.sin(psi))
        # R = Rz(psi) Ry(theta) Rx(phi)
        Rx = np.array([[1, 0, 0], [0, cf, -sf], [0, sf, cf]])
        Ry = np.array([[ct, 0, st], [0, 1, 0], [-st, 0, ct]])
        Rz = np.array([[cp, -sp, 0], [sp, cp, 0], [0, 0, 1]])
        R = Rz @ Ry @ Rx
        v_c = R.T @ current
        v_r = v - v_c
        nu_r = np.concatenate((v_r, w))
        rigid = np.concatenate((m * (np.cross(w, v) + np.cross(w, np.cross(w, r_g))),
                                m * np.cross(r_g, np.cross(w, v)) + np.cross(w, I_b @ w)))
        added = np.concatenate((np.cross(w, A1 * v_r),
                                np.cross(v_r, A1 * v_r) + np.cross(w, A2 * w)))
        damping = (lin + quad * np.abs(nu_r)) * nu_r
        # the restoring forces: weight and buoyancy in NED, their moments about the origin
        f_w, f_b = R.T @ np.array([0, 0, W]), R.T @ np.array([0, 0, -B])
        g = -np.concatenate((f_w + f_b, np.cross(r_g, f_w) + np.cross(r_b, f_b)))
        nu_c_dot = np.concatenate((-np.cross(w, v_c), np.zeros(3)))
        nu_dot = np.linalg.solve(M_rb + M_A, tau - rigid - added - damping - g
                                 + M_A @ nu_c_dot)
        T = np.array([[1, sf * st / ct, cf * st / ct], [0, cf, -sf], [0, sf / ct, cf / ct]])
        return np.concatenate((R @ v, T @ w, nu_dot))

    return rhs


@pytest.mark.parametrize(("vehicle", "current"), [
    (BLUEROV2_HEAVY, (0.0, 0.0, 0.0)), (BLUEROV2_HEAVY, (0.2, -0.1, 0.02)),
    (OFF_CENTRE, (0.15, 0.1, -0.03))])
def test_the_plant_is_the_independent_integration_within_a_micrometre(vehicle, current):
    """10 s of a wrench that rolls, pitches and turns the vehicle (roll and pitch reach
    tens of degrees), from a state that moves in every degree of freedom."""
    tau = (25.0, 6.0, 12.0, 0.3, -0.4, 1.2)
    start = (1.0, -2.0, 3.0, 0.1, -0.05, 0.3, 0.2, -0.1, 0.05, 0.05, -0.02, 0.1)
    plant = Plant6Model(vehicle, start, h_max=0.002)
    for k in range(1000):
        plant.step(0.01 * k, 0.01, tau, current)
    exact = solve_ivp(newton_euler(vehicle, tau, current), (0.0, 10.0), start,
                      method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]
    assert np.abs(plant.state[:3] - exact[:3]).max() <= 1e-6  # m
    assert np.abs(plant.state[3:] - exact[3:]).max() <= 1e-6  # rad, m/s, rad/s
    assert np.abs(plant.state[3:5]).max() > 0.1  # the attitude moved: a 6-DOF case


def test_the_bluerov2_heavy_is_its_published_values():
    """von Benzon et al. 2022, Table A1: and the 4-DOF values that follow."""
    p = BLUEROV2_HEAVY
    assert (p.m, p.volume, p.g, p.rho, p.z_b) == (13.5, 0.0134, 9.82, 1000.0, -0.01)
    values = four_dof(p)
    assert values["m_u"] == pytest.approx(19.86) and values["m_v"] == pytest.approx(20.62)
    assert values["m_w"] == pytest.approx(32.18) and values["m_r"] == pytest.approx(0.592)
    assert values["W"] == pytest.approx(13.5 * 9.82 - 1000.0 * 9.82 * 0.0134)  # 0.98 N
    assert values["k_u"] == 13.7 and values["k_vv"] == 217.0 and values["k_v"] == 0.0


def test_a_neutral_vehicle_at_rest_stays_there():
    neutral = replace(BLUEROV2_HEAVY, volume=BLUEROV2_HEAVY.m / BLUEROV2_HEAVY.rho)
    plant = Plant6Model(neutral, (0.0,) * 12)
    for k in range(500):
        plant.step(0.01 * k, 0.01, (0.0,) * 6)
    assert np.array_equal(plant.state, np.zeros(12))
    out = plant.outputs((0.0,) * 6)
    assert tuple(out) == OUTPUT_NAMES and all(v == 0.0 for v in out.values())


def test_buoyancy_above_gravity_rights_a_rolled_vehicle():
    """Released at 20 deg of roll, the BlueROV2 (centre of buoyancy 1 cm above the centre
    of gravity) rolls back towards level."""
    plant = Plant6Model(BLUEROV2_HEAVY, (0.0, 0.0, 0.0, math.radians(20.0)) + (0.0,) * 8)
    for k in range(1000):
        plant.step(0.01 * k, 0.01, (0.0,) * 6)
    assert abs(plant.state[3]) < math.radians(5.0)


def test_a_parameter_the_model_cannot_run_with_is_named():
    with pytest.raises(ParameterError, match=re.escape("parameter X_udot = 6.36 must be <= 0")):
        replace(BLUEROV2_HEAVY, X_udot=6.36)
    with pytest.raises(ParameterError, match=re.escape("parameter m = -1.0 must be > 0")):
        replace(BLUEROV2_HEAVY, m=-1.0)
    with pytest.raises(ParameterError, match="parameter I_z = nan is not finite"):
        replace(BLUEROV2_HEAVY, I_z=float("nan"))
    with pytest.raises(ParameterError, match=re.escape("parameter h_max = 0.0 must be > 0")):
        Plant6Model(BLUEROV2_HEAVY, h_max=0.0)
