"""The crab angle beta_hat that the heading must hold so that the course follows the path,
and the weight w of the measured sideslip in the steered angle psi + w beta + (1 - w)
beta_hat (docs/controller.md, "Course strategy for any vehicle").

Why (the paper's shared note COURSE-CONTROL.md): from the yaw rate r to the course
chi = psi + beta the transfer function ((1 - m_u/m_v) s + a) / (s (s + a)), a = d_v / m_v,
has a zero in the right half plane when m_u > m_v. The paper steers chi through r, which
inverts that zero; steering the heading (which r drives with gain 1 for any masses) to
chi_d - beta_hat does not. beta_hat is the sideslip that the sway equation (3),
m_v vdot = -m_u u r - d_v v + f_v, settles to along the reference (u and r the reference's
speed and turn rate, f_v the disturbances' sway force as an observer sees it), plus a
low-pass of the measured sideslip's deviation from it below the zero, plus an adaptive
line-of-sight (ALOS) integral of the cross-track error (Fossen 2023, IEEE TCST 31(6)).
Plain floats; every function is pure.
"""

from __future__ import annotations

import math


def steady_sway(force: float, k_v: float, k_vv: float, v_max: float) -> float:
    """The sway speed v with (k_v + k_vv |v|) v = force, limited to +-v_max: the root of
    the quadratic, or force / k_v without quadratic damping; +-v_max without damping."""
    magnitude = abs(force)
    if k_vv > 0.0:
        speed = 2.0 * magnitude / (k_v + math.sqrt(k_v * k_v + 4.0 * k_vv * magnitude))
    elif k_v > 0.0:
        speed = magnitude / k_v
    else:
        speed = v_max
    return math.copysign(min(speed, v_max), force)


def sway_force(m_u: float, m_v: float, v: float, v_f: float, ur_f: float, dvv_f: float,
               tau_f: float) -> float:
    """The body-frame sway force of the disturbances, H_f(s) f_v, from the sway equation
    (3): f_v = m_v vdot + m_u u r + d_v v, each term filtered by H_f = 1/(tau_f s + 1) as
    in (24) (H_f s v = (v - v_f) / tau_f), so no acceleration is measured. With the true
    masses it does not depend on the control: the observer adds no feedback of r."""
    return m_v * (v - v_f) / tau_f + m_u * ur_f + dvv_f


def crab_angle(speed: float, turn_rate: float, m_u: float, f_v: float, k_v: float,
               k_vv: float, beta_max: float) -> float:
    """The steady crab angle beta = atan2(v, u) of the sway equation (3) with vdot = 0,
    at surge ``speed`` and yaw rate ``turn_rate`` (the reference's) and sway force f_v:
    (k_v + k_vv |v|) v = -m_u u r + f_v. Limited to +-beta_max."""
    if speed <= 0.0:
        return 0.0
    v = steady_sway(-m_u * speed * turn_rate + f_v, k_v, k_vv, speed * math.tan(beta_max))
    return math.atan2(v, speed)


def alos_rate(e_c: float, lookahead: float, gain: float) -> float:
    """ALOS crab-angle adaptation beta_i' = gamma Delta e_c / sqrt(Delta^2 + e_c^2)
    (Fossen 2023): an integral of the cross-track error whose rate is bounded by
    gamma Delta, so a large error does not wind it up."""
    return gain * lookahead * e_c / math.sqrt(lookahead * lookahead + e_c * e_c)


def sideslip_filter_bandwidth(m_u: float, m_v: float, k_v: float, share: float,
                              limit: float, weight: float, damping: float) -> float:
    """Bandwidth omega_c of the low-pass F = omega_c / (s + omega_c) on the measured
    sideslip's deviation from the feed-forward. Steering psi + w beta + (1 - w) (beta_ff +
    F (beta - beta_ff)) gives, linearised, the zeros of r -> steered angle

        (1 - w mu) s^2 + (a + omega_c (1 - mu)) s + a omega_c,   mu = m_u / m_v,

    a = k_v / m_v (the sway pole at v = 0, its lowest value: quadratic damping only raises
    a). In the left half plane iff omega_c < z = a / (mu - 1) for mu > 1: omega_c = share *
    z, at most ``limit`` (also where mu <= 1). Then the largest such omega_c at which the
    zeros are damped at least ``damping``: their damping (a + (1 - mu) omega_c) /
    (2 sqrt((1 - w mu) a omega_c)) is that much iff, with x = sqrt(omega_c),
    (1 - mu) x^2 - b x + a >= 0, b = 2 damping sqrt((1 - w mu) a): it holds below the
    smaller positive root 2 a / (b + sqrt(b^2 - 4 (1 - mu) a)) and, for mu < 1, again
    above the larger one; everywhere where the discriminant is negative."""
    mu, a = m_u / m_v, k_v / m_v
    omega = limit if m_u <= m_v else min(limit, share * a / (mu - 1.0))
    lead = (1.0 - weight * mu) * a
    if a + (1.0 - mu) * omega >= 2.0 * damping * math.sqrt(lead * omega):
        return omega  # damped enough as it is
    b = 2.0 * damping * math.sqrt(lead)
    x = 2.0 * a / (b + math.sqrt(b * b - 4.0 * (1.0 - mu) * a))
    return min(omega, x * x)


def sideslip_weight(m_u: float, m_v: float, authority: float) -> float:
    """Weight w of the measured sideslip in the steered angle psi + w beta + (1 - w)
    beta_hat: w = min(1, (1 - kappa) m_v / m_u). With it the yaw rate's direct gain on
    the steered angle, 1 - w m_u / m_v, is at least kappa = ``authority`` > 0, so the
    internal sway dynamics of the closed loop stay stable (pole -a / (1 - w m_u / m_v))."""
    return min(1.0, (1.0 - authority) * m_v / m_u)


#: the look-ahead's scale with the sideslip fed back at weight w = 1 (acceleration inputs):
#: at least LOOKAHEAD_LOW of ``lookahead`` for mass ratios up to LOOKAHEAD_RATIO, then up by
#: LOOKAHEAD_SLOPE per unit of m_u / m_v, at most LOOKAHEAD_HIGH (docs/controller.md)
LOOKAHEAD_LOW, LOOKAHEAD_HIGH, LOOKAHEAD_SLOPE, LOOKAHEAD_RATIO = 0.5, 1.5, 2.5, 0.8


def course_lookahead(lookahead: float, m_u: float, m_v: float) -> float:
    """The line-of-sight look-ahead Delta with the measured sideslip fed back: the
    cross-track loop's bandwidth U / Delta can double where the course follows the
    measured sideslip at full weight (m_u / m_v <= 0.85, w = 1), and must fall where the
    steered angle leans on the crab estimate (w < 1) and, for m_u > m_v, below the course
    zero: Delta times 0.5 up to m_u / m_v = 0.8, rising linearly to 1 at 1.0 and 1.5 at
    1.2 (measured on the realistic loop's Monte Carlo, docs/realism.md)."""
    scale = LOOKAHEAD_LOW + LOOKAHEAD_SLOPE * (m_u / m_v - LOOKAHEAD_RATIO)
    return lookahead * min(max(scale, LOOKAHEAD_LOW), LOOKAHEAD_HIGH)
