"""The paper's reference X_d(t) = [R sin(omega t) + x_c, R cos(omega t) + y_c, z_0 + c t]
(Section IV) and its first three time derivatives, in closed form."""

from __future__ import annotations

import math
from dataclasses import dataclass

from fmu_common.validate import finite

OUTPUT_NAMES = (
    "x_d", "y_d", "z_d",
    "dx_d", "dy_d", "dz_d",
    "ddx_d", "ddy_d", "ddz_d",
    "dddx_d", "dddy_d", "dddz_d",
)


@dataclass(frozen=True)
class Helix:
    """Helix of radius ``radius`` about (x_center, y_center), angular rate ``omega``, climbing
    at ``z_rate`` from ``z_start``. Defaults: the paper's scenario (speed R omega = 0.5 m/s)."""

    radius: float = 10.0  # m
    omega: float = 0.05  # rad/s
    x_center: float = 5.0  # m
    y_center: float = 5.0  # m
    z_start: float = 2.0  # m
    z_rate: float = 0.1  # m/s

    def __post_init__(self) -> None:
        for name in ("radius", "omega", "x_center", "y_center", "z_start", "z_rate"):
            finite(name, getattr(self, name))

    def evaluate(self, t: float) -> tuple[float, ...]:
        """Position and its first, second and third derivatives at t, in OUTPUT_NAMES order."""
        R, w = self.radius, self.omega
        s, c = math.sin(w * t), math.cos(w * t)
        return (
            R * s + self.x_center, R * c + self.y_center, self.z_start + self.z_rate * t,
            R * w * c, -R * w * s, self.z_rate,
            -R * w * w * s, -R * w * w * c, 0.0,
            -R * w**3 * c, R * w**3 * s, 0.0,
        )
