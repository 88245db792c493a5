"""The BlueROV2 Heavy's eight Blue Robotics T200 thrusters: their geometry, the thrust
curve, and the motor and propeller dynamics, as M. von Benzon et al., "An Open-Source
Benchmark Simulator: Control of a BlueROV2 Underwater Robot", J. Mar. Sci. Eng. 10 (2022)
1898, give them (eqs. (14)-(18); the geometry as ../shared/paper/VEHICLES.md corrects one
printed angle).

Each thruster i takes a normalised command V_i in [-1, 1]. Its steady thrust is the
paper's fit of Blue Robotics' performance data, eq. (18),

    F(V) = -140.3 V^9 + 389.9 V^7 - 404.1 V^5 + 176.0 V^3 + 8.9 V  [N],

odd, rising to F_MAX = 30.62 N at |V| = V_PEAK = 0.9717 and falling slightly beyond (the
fit is not monotone to 1). The delivered thrust follows F(V) through the motor and
propeller dynamics K(s) = (6136 s + 108700) / (s^3 + 89 s^2 + 9258 s + 108700), unity
gain (poles -13.2 and -37.9 +- 82.6j rad/s: the slowest time constant is 0.076 s). The
body wrench of the eight thrusts is tau = B f, B = [d_i; r_i x d_i] (Fossen 2021, eq.
11.2), with the positions r_i and directions d_i of :func:`geometry`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fmu_common.validate import positive

#: the eight thrusters' normalised commands, as the thrusters' and the allocation's FMUs
#: name them (ArduSub's numbering: T1-T4 vectored, T5-T8 vertical)
COMMANDS = tuple(f"V_{i}" for i in range(1, 9))
#: eq. (18): the coefficients of V^9, V^7, V^5, V^3, V
CURVE = (-140.3, 389.9, -404.1, 176.0, 8.9)
#: K(s), numerator and denominator, highest power first
MOTOR_NUMERATOR = (6136.0, 108700.0)
MOTOR_DENOMINATOR = (1.0, 89.0, 9258.0, 108700.0)


def thrust(V: float) -> float:
    """The steady thrust of command ``V`` (clipped to [-1, 1]), eq. (18) [N]."""
    V = min(1.0, max(-1.0, V))
    V2 = V * V
    a9, a7, a5, a3, a1 = CURVE
    return V * (a1 + V2 * (a3 + V2 * (a5 + V2 * (a7 + V2 * a9))))


def _peak() -> float:
    """The command where eq. (18) peaks: the root of F'(V) in [0.5, 1], by bisection to
    the last bit (F' > 0 at 0.5, < 0 at 1; the C twins repeat these operations)."""
    a9, a7, a5, a3, a1 = CURVE

    def slope(V: float) -> float:  # F'(V) = 9 a9 V^8 + 7 a7 V^6 + 5 a5 V^4 + 3 a3 V^2 + a1
        x = V * V
        return a1 + x * (3 * a3 + x * (5 * a5 + x * (7 * a7 + x * 9 * a9)))

    low, high = 0.5, 1.0
    while True:
        middle = 0.5 * (low + high)
        if middle in (low, high):
            return low
        if slope(middle) > 0.0:
            low = middle
        else:
            high = middle


V_PEAK = _peak()
F_MAX = thrust(V_PEAK)


def command_for(force: float) -> float:
    """The command in [-V_PEAK, V_PEAK] whose steady thrust is ``force`` (eq. (18)
    inverted on its rising branch, by bisection to the last bit); +-V_PEAK beyond
    +-F_MAX."""
    if force >= F_MAX:
        return V_PEAK
    if force <= -F_MAX:
        return -V_PEAK
    low, high = -V_PEAK, V_PEAK
    for _ in range(200):
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        if thrust(middle) < force:
            low = middle
        else:
            high = middle
    return high if abs(thrust(high) - force) < abs(thrust(low) - force) else low


def geometry() -> tuple[np.ndarray, np.ndarray]:
    """(positions r_i, directions d_i), 8 x 3 each, in the body frame (x forward, y
    starboard, z down) [m]: T1-T4 horizontal at (0.156, 0.111, 0.085) rotated about z by
    0, 5.05, 1.91, pi rad, thrusting along (1, -1, 0)/sqrt(2) rotated by 0, pi/2, 3 pi/2,
    pi; T5-T8 vertical at (0.12, 0.218, 0) rotated by 0, 4.15, 1.01, pi rad, thrusting
    along (0, 0, -1) (up)."""
    def rz(angle: float, v) -> np.ndarray:
        c, s = math.cos(angle), math.sin(angle)
        return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])

    horizontal = (0.156, 0.111, 0.085)
    slant = (1.0 / math.sqrt(2.0), -1.0 / math.sqrt(2.0), 0.0)
    positions = [rz(a, horizontal) for a in (0.0, 5.05, 1.91, math.pi)]
    directions = [rz(a, slant) for a in (0.0, math.pi / 2, 3 * math.pi / 2, math.pi)]
    positions += [rz(a, (0.12, 0.218, 0.0)) for a in (0.0, 4.15, 1.01, math.pi)]
    directions += [np.array([0.0, 0.0, -1.0])] * 4
    return np.array(positions), np.array(directions)


def configuration() -> np.ndarray:
    """B (6 x 8): the body wrench (X, Y, Z, K, M, N) of unit thrusts."""
    r, d = geometry()
    return np.vstack((d.T, np.cross(r, d).T))


@dataclass(frozen=True)
class T200Parameters:
    """The thrusters' integration: the largest RK4 sub-step of K(s) [s]."""

    h_max: float = 0.001

    def __post_init__(self) -> None:
        positive("h_max", self.h_max)


class Motors:
    """The eight thrusters' motor and propeller dynamics K(s) in controllable canonical
    form, each driven by the steady thrust F(V_i) of its held command."""

    def __init__(self, h_max: float = 0.001):
        self.h_max = positive("h_max", h_max)
        _, a1, a2, a3 = MOTOR_DENOMINATOR
        b1, b0 = MOTOR_NUMERATOR
        self.A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-a3, -a2, -a1]])
        self.C = np.array([b0, b1, 0.0])  # y = b0 x1 + b1 x2; at rest x1 = u / a3, b0 = a3
        self.states = np.zeros((8, 3))
        self.thrusts = np.zeros(8)

    def _output(self, states: np.ndarray) -> np.ndarray:
        return states @ self.C

    def step(self, h: float, commands) -> np.ndarray:
        """Advance over h with ``commands`` (8 values in [-1, 1]) held; return the mean
        delivered thrust of each thruster over the step (trapezoidal over RK4 sub-steps
        of at most h_max) [N]."""
        u = np.array([thrust(V) for V in commands])
        n = max(1, math.ceil(h / self.h_max - 1e-9))
        dt = h / n
        A, x = self.A, self.states
        # x' = A x + e3 u per thruster
        forcing = np.zeros((8, 3))
        forcing[:, 2] = u

        def f(states: np.ndarray) -> np.ndarray:
            return states @ A.T + forcing

        y = self._output(x)
        total = np.zeros(8)
        for _ in range(n):
            k1 = f(x)
            k2 = f(x + 0.5 * dt * k1)
            k3 = f(x + 0.5 * dt * k2)
            k4 = f(x + dt * k3)
            x = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            y_next = self._output(x)
            total += 0.5 * (y + y_next)
            y = y_next
        self.states = x
        self.thrusts = y
        return total / n
