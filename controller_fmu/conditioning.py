"""Conditioning of the measurements the guidance uses, for measurement noise
(docs/controller.md, "The controller in a real loop").

The guidance (errors (5)-(9), virtual controls (13)-(20), the crab angle) differentiates
what it is given: the command filters give alphadot, the sideslip rate is a difference,
the crab angle's observer a filtered derivative. At a sample period T a jump of size
delta in a measurement becomes a rate of delta / T, which the mass turns into thrust. So
the guidance gets conditioned copies of the measurements, one steady-state Kalman filter
per channel, each a complementary filter that needs no model of the vehicle:

* position x, y and depth z: predicted with the measured velocity and heading (eq (1)),
  so that the conditioning adds no lag to the vehicle's motion, corrected by the
  measurement with gain K_p;
* heading psi: predicted with the yaw rate r, corrected with gain K_psi;
* velocities u, v, w: corrected with gain K_nu toward the measurement (a random walk
  whose step is the acceleration the controller does not know, the disturbance bound
  delta_bound_i / m_i).

K is the steady-state gain of the scalar random walk x+ = x + q w, y = x + r n:
P- = (q^2 + sqrt(q^4 + 4 q^2 r^2)) / 2, K = P- / (P- + r^2), q the process step over one
period (velocity noise times T for positions, yaw-rate noise times T for the heading,
the acceleration scale times T for velocities) and r the measurement's noise figure. A
channel whose noise figure is 0 is passed through unchanged (K = 1, exactly). The speed
loops (10)-(12), (41) and the adaptation keep the measurements themselves: the
conditioning's lag stays out of the inner loops.
"""

from __future__ import annotations

import math


def steady_gain(process: float, noise: float) -> float:
    """Steady-state Kalman gain of a scalar random walk with step ``process`` (1 sigma
    per sample) measured with noise ``noise`` (1 sigma); 1 without noise."""
    if noise <= 0.0:
        return 1.0
    q2, r2 = process * process, noise * noise
    predicted = 0.5 * (q2 + math.sqrt(q2 * q2 + 4.0 * q2 * r2))
    return predicted / (predicted + r2)


class Conditioning:
    """The conditioned (x, y, z, psi, u, v, r, w) for the guidance, at period T."""

    def __init__(self, p, period: float):
        T = period
        accel = (p.delta_bound_u / p.m_u, p.delta_bound_u / p.m_v, p.delta_bound_w / p.m_w)
        self.k_pos = steady_gain(p.velocity_noise * T, p.position_noise)
        self.k_depth = steady_gain(p.velocity_noise * T, p.depth_noise)
        self.k_psi = steady_gain(p.yaw_rate_noise * T, p.heading_noise)
        self.k_nu = tuple(steady_gain(a * T, p.velocity_noise) for a in accel)
        self.active = (p.position_noise > 0.0 or p.depth_noise > 0.0
                       or p.heading_noise > 0.0 or p.velocity_noise > 0.0)
        self.state: list[float] | None = None

    @staticmethod
    def _correct(predicted: float, measured: float, gain: float) -> float:
        return measured if gain == 1.0 else predicted + gain * (measured - predicted)

    def update(self, state, dt: float, accelerations=None) -> tuple[float, ...]:
        """The conditioned state at this sample (``state`` measured, dt since the last;
        ``accelerations``: udot, vdot, wdot, which then predict the velocities)."""
        if not self.active:
            return tuple(state)
        x, y, z, psi, u, v, r, w = state
        if self.state is None or dt <= 0.0:
            self.state = [x, y, z, psi, u, v, r, w]
            return tuple(self.state)
        cx, cy, cz, cpsi, cu, cv, _, cw = self.state
        c, s = math.cos(psi), math.sin(psi)  # eq (1) with the measured speeds: no lag
        px, py, pz = cx + dt * (u * c - v * s), cy + dt * (u * s + v * c), cz + dt * w
        ppsi = cpsi + dt * r
        if accelerations is not None:  # the velocities predicted with them: no lag
            cu = cu + dt * accelerations[0]
            cv = cv + dt * accelerations[1]
            cw = cw + dt * accelerations[2]
        k_u, k_v, k_w = self.k_nu
        # the heading's correction toward the measurement, wrapped (psi is not)
        psi_c = psi if self.k_psi == 1.0 else ppsi + self.k_psi * math.remainder(
            psi - ppsi, 2.0 * math.pi)
        self.state = [self._correct(px, x, self.k_pos), self._correct(py, y, self.k_pos),
                      self._correct(pz, z, self.k_depth), psi_c,
                      self._correct(cu, u, k_u), self._correct(cv, v, k_v), r,
                      self._correct(cw, w, k_w)]
        return tuple(self.state)

    def save(self) -> list[float] | None:
        return None if self.state is None else list(self.state)

    def restore(self, state: list[float] | None) -> None:
        self.state = None if state is None else list(state)
