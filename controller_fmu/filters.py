"""Discrete filters of the controller, each discretised exactly for its input model.

* :class:`CommandFilter`: second-order command filter (dynamic surface) that gives the
  derivative alphadot of a virtual control alpha, which the paper needs in Psi_i (36)-(38)
  without saying how to get it. Input linear between samples; exact discretisation.
* :class:`RegressionFilter`: H_f(s) = 1 / (tau_f s + 1) of eq (24) applied to a vector of
  signals, exactly for piecewise-linear inputs (sampled continuous signals: first-order
  hold) or piecewise-constant inputs (the thrust, which the controller holds).
"""

from __future__ import annotations

import cmath
import math

import numpy as np


def second_order_transition(omega: float, zeta: float, h: float) -> tuple[float, ...]:
    """exp(A h) for A = [[0, 1], [-omega^2, -2 zeta omega]], as (p11, p12, p21, p22).

    Cayley-Hamilton: exp(A h) = c0 I + c1 A with c0, c1 from the eigenvalues of A.
    """
    root = cmath.sqrt(complex(zeta * zeta - 1.0))
    l1, l2 = omega * (-zeta + root), omega * (-zeta - root)
    if abs(l1 - l2) < 1e-9 * omega:  # repeated eigenvalue (critical damping)
        e = cmath.exp(l1 * h)
        c1, c0 = h * e, (1.0 - l1 * h) * e
    else:
        e1, e2 = cmath.exp(l1 * h), cmath.exp(l2 * h)
        c1 = (e1 - e2) / (l1 - l2)
        c0 = (l1 * e2 - l2 * e1) / (l1 - l2)
    c0, c1 = c0.real, c1.real
    w2 = omega * omega
    return (c0, c1, -w2 * c1, c0 - 2.0 * zeta * omega * c1)


class CommandFilter:
    """alpha_f'' = omega^2 (alpha - alpha_f) - 2 zeta omega alpha_f'.

    ``update(alpha, h)`` advances the filter over the interval of length h that ends at the
    current sample, with alpha taken as linear between the previous sample and this one
    (first-order hold: exact for a ramp, so a ramp's slope comes out exactly), and returns
    (alpha_f, alphadot_f). The first call sets the filter at rest at alpha.
    """

    def __init__(self, omega: float, zeta: float):
        self.omega, self.zeta = omega, zeta
        self.value: float | None = None
        self.rate = 0.0
        self.alpha = 0.0  # input at the previous sample
        # exp(A h) by h: sample intervals t_k+1 - t_k take a few values that differ in the
        # last bits, so a single-entry cache would miss every other step
        self._phi: dict[float, tuple[float, ...]] = {}

    def update(self, alpha: float, h: float) -> tuple[float, float]:
        if self.value is None or h <= 0.0:
            if self.value is None:
                self.value, self.rate = alpha, 0.0
            self.alpha = alpha
            return self.value, self.rate
        phi = self._phi.get(h)
        if phi is None:
            if len(self._phi) > 64:
                self._phi.clear()
            phi = self._phi[h] = second_order_transition(self.omega, self.zeta, h)
        p11, p12, p21, p22 = phi
        # the response to a ramp of slope s is the particular solution
        # x_p = [alpha(t) - 2 zeta s / omega, s] plus Phi times the initial deviation from it
        slope = (alpha - self.alpha) / h
        lag = 2.0 * self.zeta * slope / self.omega
        e0 = self.value - (self.alpha - lag)
        e1 = self.rate - slope
        self.value = alpha - lag + p11 * e0 + p12 * e1
        self.rate = slope + p21 * e0 + p22 * e1
        self.alpha = alpha
        return self.value, self.rate

    def state(self) -> list:
        return [self.value, self.rate, self.alpha]

    def set_state(self, state: list) -> None:
        self.value, self.rate, self.alpha = state


class RegressionFilter:
    """H_f(s) = 1 / (tau_f s + 1) on ``n_linear`` sampled continuous signals (first-order
    hold between samples) and ``n_held`` piecewise-constant ones (zero-order hold).

    Filtering a signal and its derivative with the same H_f is what lets (24) avoid
    accelerations: H_f(s) s x = (x - x_f) / tau_f, exact for the piecewise-linear x.
    """

    def __init__(self, tau_f: float, n_linear: int, n_held: int):
        self.tau_f = tau_f
        self.n_linear, self.n_held = n_linear, n_held
        self.linear: np.ndarray | None = None  # filtered continuous signals
        self.held: np.ndarray | None = None  # filtered held signals
        self._weights: dict[float, tuple[float, float, float]] = {}  # by h, see CommandFilter

    def initialize(self, linear: np.ndarray, held: np.ndarray) -> None:
        """Start at rest: every filtered signal equal to its current value."""
        self.linear, self.held = np.array(linear, float), np.array(held, float)

    def update(self, previous: np.ndarray, current: np.ndarray, held: np.ndarray,
               h: float) -> None:
        """Advance over an interval of length h: continuous signals went linearly from
        ``previous`` to ``current``; ``held`` signals were constant."""
        weights = self._weights.get(h)
        if weights is None:
            if len(self._weights) > 64:
                self._weights.clear()
            a = math.exp(-h / self.tau_f)
            # a: memory; 1 - a: the value at the start of the interval; c: the ramp
            weights = self._weights[h] = (a, 1.0 - a, 1.0 - self.tau_f / h * (1.0 - a))
        a, b, c = weights
        self.linear = a * self.linear + b * previous + c * (current - previous)
        self.held = a * self.held + b * held
