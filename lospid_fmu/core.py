"""Classic line-of-sight (LOS) guidance and PID autopilots for surge speed, heading and
depth: the baseline a marine engineer would compare the ARC controller with.

Guidance, from the same measurements and reference as ARCController:
* far from the reference point (soft switch sigma = tanh((d / d0)^2), as in ARC), head for
  it at ``u_max``; near it, follow the path: course chi_path - atan(e_c / Delta) (LOS on the
  cross-track error e_c) and surge speed U_path - k_at e_a (e_a the along-track error);
* the desired heading is the desired course minus the measured sideslip (crab angle).
Autopilots: PI on surge speed, PID on heading (derivative on the yaw rate), PID on depth
(derivative on the depth rate error), each with an integrator clamp (anti-windup) and the
same actuator limits as ARC. No model, no adaptation.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from controller_fmu.guidance import clamp, wrap
from fmu_common.validate import ParameterError, nonnegative, positive


@dataclass(frozen=True)
class LOSPIDParameters:
    """Gains for the default (Do/Jiang) vehicle, tuned by hand on the paper scenario."""

    switch_distance: float = 2.0  # m
    lookahead: float = 1.0  # m, Delta
    k_at: float = 1.0  # 1/s, along-track speed correction
    u_max: float = 1.5  # m/s
    kp_u: float = 1500.0  # N s/m
    ki_u: float = 200.0  # N/m
    kp_psi: float = 1600.0  # N m/rad
    ki_psi: float = 20.0  # N m/(rad s)
    kd_psi: float = 600.0  # N m s/rad
    kp_z: float = 1500.0  # N/m
    ki_z: float = 100.0  # N/(m s)
    kd_z: float = 1500.0  # N s/m
    integral_limit_u: float = 300.0  # N, anti-windup: |ki * integral| <= limit
    integral_limit_psi: float = 50.0  # N m
    integral_limit_z: float = 100.0  # N
    tau_u_max: float = 500.0  # N
    tau_r_max: float = 200.0  # N m
    tau_w_max: float = 500.0  # N

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            if name.startswith("k"):
                nonnegative(name, value)
            else:
                positive(name, value)
        if self.kp_u == 0.0 or self.kp_psi == 0.0 or self.kp_z == 0.0:
            raise ParameterError("parameters kp_u, kp_psi, kp_z must be > 0")


class LOSPIDController:
    """Sampled like ARCController: ``step(t, h, state, ref)`` uses the values at t and
    returns the thrust held over [t, t + h]."""

    def __init__(self, params: LOSPIDParameters | None = None):
        self.p = params or LOSPIDParameters()
        self.integral = [0.0, 0.0, 0.0]  # surge speed, heading, depth
        self.outputs = {"tau_u": 0.0, "tau_r": 0.0, "tau_w": 0.0}

    def step(self, t: float, h: float, state, ref) -> dict[str, float]:
        p = self.p
        x, y, z, psi, u, v, r, w = state
        x_d, y_d, z_d, dx_d, dy_d, dz_d = ref[:6]
        x_e, y_e = x - x_d, y - y_d
        distance = math.hypot(x_e, y_e)
        sigma = math.tanh((distance / p.switch_distance) ** 2)
        path = math.atan2(dy_d, dx_d)
        speed = math.hypot(dx_d, dy_d)
        c, s = math.cos(path), math.sin(path)
        e_along, e_cross = c * x_e + s * y_e, -s * x_e + c * y_e
        course_path = path - math.atan(e_cross / p.lookahead)
        course_point = math.atan2(-y_e, -x_e) if distance > 0.0 else psi
        course = math.atan2(sigma * math.sin(course_point) + (1 - sigma) * math.sin(course_path),
                            sigma * math.cos(course_point) + (1 - sigma) * math.cos(course_path))
        u_d = min(p.u_max, max(0.0, sigma * p.u_max + (1 - sigma) * (speed - p.k_at * e_along)))
        crab = math.atan2(v, u) if u > 0.05 else 0.0
        e_psi = wrap(course - crab - psi)
        errors = (u_d - u, e_psi, z_d - z)
        limits = (p.integral_limit_u / max(p.ki_u, 1e-12), p.integral_limit_psi /
                  max(p.ki_psi, 1e-12), p.integral_limit_z / max(p.ki_z, 1e-12))
        for i, (error, limit) in enumerate(zip(errors, limits)):
            self.integral[i] = clamp(self.integral[i] + error * h, -limit, limit)
        tau_u = p.kp_u * errors[0] + p.ki_u * self.integral[0]
        tau_r = p.kp_psi * e_psi + p.ki_psi * self.integral[1] - p.kd_psi * r
        tau_w = p.kp_z * errors[2] + p.ki_z * self.integral[2] + p.kd_z * (dz_d - w)
        self.outputs = {"tau_u": clamp(tau_u, -p.tau_u_max, p.tau_u_max),
                        "tau_r": clamp(tau_r, -p.tau_r_max, p.tau_r_max),
                        "tau_w": clamp(tau_w, -p.tau_w_max, p.tau_w_max)}
        return self.outputs
