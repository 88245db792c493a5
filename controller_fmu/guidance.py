"""Control objectives of the paper's Section II.B-C: errors (5)-(9), virtual controls
(13)-(15), (19)-(20), the cross-track extension and the soft switch, with their singular
points regularised. Plain floats; every function is pure.

Conventions: z positive down; angles in rad; gamma_e wrapped to (-pi, pi].
"""

from __future__ import annotations

import math

TWO_PI = 2.0 * math.pi


def wrap(angle: float) -> float:
    """Wrap an angle to (-pi, pi]."""
    wrapped = math.fmod(angle + math.pi, TWO_PI)
    if wrapped <= 0.0:
        wrapped += TWO_PI
    return wrapped - math.pi


def clamp(value: float, low: float, high: float) -> float:
    """``value`` limited to [low, high]."""
    return low if value < low else high if value > high else value


def sideslip(u: float, v: float, speed_scale: float) -> float:
    """Regularised sideslip angle beta = atan2(v, u) of eqs (6), (9).

    Two singular cases need care. At rest atan2(v, u) is undefined, and the paper's
    initial state is at rest. Moving backwards, beta is near +-pi, and course = psi + beta
    can match the path with the bow pointing the wrong way: a stable equilibrium in which
    the vehicle tracks in reverse (ERRATA.md). So the unit vector of (u, v) is blended with
    the body x axis with weight s = u+^2 / (u+^2 + U0^2), u+ = max(u, 0), U0 the
    ``speed_scale``: beta -> atan2(v, u) when moving ahead with u >> U0, and beta -> 0
    (course = heading) at rest and when not moving ahead, so that the yaw loop turns the
    bow onto the desired course. Blending vectors rather than angles avoids the jump of a
    blended angle at +-pi.
    """
    if u <= 0.0:
        return 0.0
    speed2 = u * u + v * v
    weight = u * u / (u * u + speed_scale * speed_scale)
    inv_speed = 1.0 / math.sqrt(speed2)
    return math.atan2(weight * v * inv_speed, weight * u * inv_speed + (1.0 - weight))


def sideslip_rate(u: float, v: float, udot: float, vdot: float, speed_scale: float) -> float:
    """The rate of :func:`sideslip` for the accelerations udot, vdot: its exact derivative
    (the chain rule through the blend with the body x axis), (u vdot - v udot) / (u^2 + v^2)
    of (14), (20) when moving ahead with u >> U0. No difference quotient: the rate of a
    navigation filter's velocity estimate, which it corrects in steps, is not smooth; its
    accelerations are (docs/controller.md, "The controller in a real loop")."""
    if u <= 0.0:
        return 0.0
    u2, s2 = u * u, speed_scale * speed_scale
    n2 = u2 + v * v
    n = math.sqrt(n2)
    weight = u2 / (u2 + s2)
    dweight = 2.0 * u * s2 / ((u2 + s2) * (u2 + s2)) * udot
    cu, cv = u / n, v / n
    dcu = (v * v * udot - u * v * vdot) / (n2 * n)
    dcv = (u2 * vdot - u * v * udot) / (n2 * n)
    X, Y = weight * cu + (1.0 - weight), weight * cv
    dX = dweight * (cu - 1.0) + weight * dcu
    dY = dweight * cv + weight * dcv
    return (X * dY - Y * dX) / (X * X + Y * Y)


def soft_switch(distance: float, switch_distance: float) -> float:
    """Stage weight sigma = tanh((d / d0)^2): 1 far from the reference (approach stage),
    0 on it (tracking stage); smooth, with zero slope at d = 0 so that tracking is not
    disturbed by small errors. d0 = ``switch_distance``; sigma = 0.76 at d = d0."""
    ratio = distance / switch_distance
    return math.tanh(ratio * ratio)


def blend_angles(weight: float, a: float, b: float) -> float:
    """The angle of weight * e(a) + (1 - weight) * e(b), e the unit vector: a smooth
    blend that does not jump when a and b lie on either side of +-pi."""
    return math.atan2(weight * math.sin(a) + (1.0 - weight) * math.sin(b),
                      weight * math.cos(a) + (1.0 - weight) * math.cos(b))


def safe_inverse(value: float, scale: float) -> float:
    """1/value regularised as value / (value^2 + scale^2): used for 1/x_eb in (13), which
    is singular whenever the reference point is abeam."""
    return value / (value * value + scale * scale)


def path_course(dx_d: float, dy_d: float, ddx_d: float, ddy_d: float, speed_scale: float
                ) -> tuple[float, float]:
    """Course of the reference path atan2(ydot_d, xdot_d) of (9) and its rate
    (yddot_d xdot_d - xddot_d ydot_d) / (xdot_d^2 + ydot_d^2) of (20), the denominator
    floored at speed_scale^2 (the rate is undefined where the reference stops)."""
    rate = (ddy_d * dx_d - ddx_d * dy_d) / max(dx_d * dx_d + dy_d * dy_d, speed_scale**2)
    return math.atan2(dy_d, dx_d), rate
