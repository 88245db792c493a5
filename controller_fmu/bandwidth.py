"""The controller's loops for the loop it runs in: its sample period, the thrusters' lag,
the delay of its measurements and their noise (docs/controller.md, "The controller in a
real loop"). Computed once, at the first sample (the design period is the controller's
communication step); for the paper's loop (T = 0.01 s, no delay, lag or noise) every
setting below is the paper design's, to the last bit. docs/controller.md ("The
controller in a real loop") gives the measurements behind each rule.

**Bandwidth per axis.** Each speed loop of Section III with its position loop, linearised
in the tracking stage,

    rho' = e - k_pos rho,   m e' = -k_s1 e - k_b rho          (10)-(12), (41), (44)-(46)

is a second-order loop s^2 + 2 zeta omega_n s + omega_n^2 with omega_n^2 = (k_pos k_s1 +
k_b) / m and 2 zeta omega_n = k_pos + k_s1 / m (surge: k_rho, m_u; yaw: k_gamma, m_r;
heave: k_z, m_w): its open loop omega_n^2 / (s (s + 2 zeta omega_n)) crosses over at
omega_c = omega_n sqrt(sqrt(1 + 4 zeta^4) - 2 zeta^2), 2.1, 1.9 and 8.1 rad/s with the
gains of controller_fmu.design. Sample and hold (a delay of T/2), the measurements'
delay d and the thrust lag T_a (phase atan(omega T_a)) take phase from every loop at its
crossover; the highest crossover omega_max is where they take ``phase_budget`` (20 deg):

    omega (T/2 + d) + atan(omega T_a) = phase_budget.

An axis whose crossover lies above it is slowed by lambda = omega_max / omega_c, keeping
its shape and damping: k_pos -> lambda k_pos, k_s1 -> lambda k_s1, k_b -> lambda^2 k_b
(and the robust slope like k_s1). 10 Hz with a 0.2 s lag: omega_max = 1.43 rad/s,
lambda = 0.68, 0.75, 0.18; 100 Hz without lag: 70 rad/s, lambda = 1.

**Command filters.** Their derivative's high-frequency gain grows as omega_f^2 T: a filter
above about half the Nyquist frequency pi / T passes each sample's jump as a rate, which
the mass turns into thrust. omega_f <= 0.6 pi / T (19 rad/s at 10 Hz; 188 rad/s, so the
paper's 60, at 100 Hz).

**Course authority.** Steering psi + w beta (controller_fmu.crab) leaves the internal sway
mode at a / (1 - w m_u/m_v), a = k_v / m_v; with the measured sideslip's rate fed
forward, the yaw loop must be faster than that mode, and the phase the loop loses lowers
what it can follow. The least direct gain of r on the steered angle is therefore at
least 2 a / omega_max (and ``course_authority``, at most 1): 0.53 at 10 Hz with a 0.2 s
lag, w = 0.58 for the default vehicle; 0.011 at 100 Hz, where the paper's 0.15 stays.

**Noisy velocities** (``velocity_noise`` > 0). The paper's course law feeds back the
sideslip atan2(v, u) and its difference quotient; the crab angle's disturbance observer
differentiates v (H_f s v). With noisy v both put each sample's noise into the yaw
torque, times (k_rs1 + m_r / T) / T. So the heading is steered alone (w = 0) to the
course minus the crab angle, whose measured part is the sideslip low-passed by
F(s) = omega_c / (s + omega_c) (controller_fmu.crab) at twice the yaw loop's bandwidth
(below the course zero for m_u > m_v, as always), and the observer's term is left out
(the steady crab angle of the reference's turn stays).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

AXES = ("u", "r", "w")
#: command filters at most this share of the Nyquist frequency pi / T
NYQUIST_SHARE = 0.6
#: the internal sway pole a / kappa at most 1 / this of the phase-limited bandwidth
AUTHORITY_MARGIN = 2.0


@dataclass(frozen=True)
class LoopDesign:
    """The settings the loop implies, for one design period."""

    period: float
    omega_max: float  # rad/s, phase-limited bandwidth
    omega_n: tuple[float, float, float]  # rad/s, the loops' natural frequencies, unscaled
    lam: tuple[float, float, float]  # bandwidth scale per axis (surge, yaw, heave)
    filter_omega: float  # rad/s, the command filters' natural frequency
    course_authority: float  # kappa in use
    heading_law: bool  # True: w = 0, crab angle from the low-passed sideslip, no observer
    crab_filter_max: float  # rad/s, bandwidth limit of F(s) in use


def natural_frequency(k_pos: float, k_s1: float, k_b: float, mass: float) -> float:
    """omega_n = sqrt((k_pos k_s1 + k_b) / m) of the linearised position and speed loop."""
    return math.sqrt((k_pos * k_s1 + k_b) / mass)


def phase_bandwidth(period: float, delay: float, lag: float, budget: float) -> float:
    """The omega where omega (period / 2 + delay) + atan(omega lag) = budget, by
    bisection (the left side rises monotonically from 0)."""
    def phase(omega: float) -> float:
        return omega * (0.5 * period + delay) + math.atan(omega * lag)

    high = 1.0
    while phase(high) < budget:
        high *= 2.0
    low = 0.0
    for _ in range(60):
        middle = 0.5 * (low + high)
        if phase(middle) < budget:
            low = middle
        else:
            high = middle
    return low


def crossover(k_pos: float, k_s1: float, k_b: float, mass: float) -> float:
    """The gain crossover of the loop's open loop omega_n^2 / (s (s + 2 zeta omega_n)),
    whose closed loop is s^2 + 2 zeta omega_n s + omega_n^2 with 2 zeta omega_n =
    k_pos + k_s1 / m: omega_c = omega_n sqrt(sqrt(1 + 4 zeta^4) - 2 zeta^2)."""
    omega_n = natural_frequency(k_pos, k_s1, k_b, mass)
    zeta = (k_pos + k_s1 / mass) / (2.0 * omega_n)
    z2 = zeta * zeta
    return omega_n * math.sqrt(math.sqrt(1.0 + 4.0 * z2 * z2) - 2.0 * z2)


def crossovers(p) -> tuple[float, float, float]:
    """omega_c of the surge, yaw and heave loops of the derived parameters ``p``."""
    return (crossover(p.k_rho, p.k_us1, p.k_ub, p.m_u),
            crossover(p.k_gamma, p.k_rs1, p.k_rb, p.m_r),
            crossover(p.k_z, p.k_ws1, p.k_wb, p.m_w))


def loop_frequencies(p) -> tuple[float, float, float]:
    """omega_n of the surge, yaw and heave loops of the derived parameters ``p``."""
    return (natural_frequency(p.k_rho, p.k_us1, p.k_ub, p.m_u),
            natural_frequency(p.k_gamma, p.k_rs1, p.k_rb, p.m_r),
            natural_frequency(p.k_z, p.k_ws1, p.k_wb, p.m_w))


def design(p, period: float) -> LoopDesign:
    """The loop settings for the derived parameters ``p`` sampled at ``period``."""
    omega_max = phase_bandwidth(period, p.input_delay, p.thrust_lag, p.phase_budget)
    omega_n = loop_frequencies(p)
    omega_c = crossovers(p)
    lam = tuple(min(1.0, omega_max / w) for w in omega_c)
    filter_omega = min(p.filter_omega, NYQUIST_SHARE * math.pi / period)
    a = p.k_v / p.m_v  # the sway pole at v = 0
    authority = min(1.0, max(p.course_authority, AUTHORITY_MARGIN * a / omega_max))
    heading_law = p.velocity_noise > 0.0 and not p.acceleration_inputs
    crab_filter_max = p.crab_filter_max
    if heading_law:
        crab_filter_max = max(crab_filter_max, 2.0 * lam[1] * omega_n[1])
    return LoopDesign(period, omega_max, omega_n, lam, filter_omega, authority, heading_law,
                      crab_filter_max)


def scaled(p, d: LoopDesign):
    """``p`` with each axis's loop gains scaled by its lambda (unchanged where 1)."""
    changes = {}
    for lam, (k_pos, k_s1, k_b) in zip(d.lam, (("k_rho", "k_us1", "k_ub"),
                                               ("k_gamma", "k_rs1", "k_rb"),
                                               ("k_z", "k_ws1", "k_wb"))):
        if lam < 1.0:
            changes |= {k_pos: lam * getattr(p, k_pos), k_s1: lam * getattr(p, k_s1),
                        k_b: lam * lam * getattr(p, k_b)}
    return replace(p, **changes) if changes else p
