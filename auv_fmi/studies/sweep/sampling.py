"""Seeded parameter sets for a sweep: ``--vary NAME=RANGE``, uniform within each range.

A range is relative to the parameter's value in the system (``-30%:+30%``), a factor on it
(``x0.5:x2``) or absolute (``150:250``). The draws are unit uniforms from
``numpy.random.default_rng(seed)``, one row per run and one column per ``--vary`` in the
order given, so the same seed and the same ``--vary`` list give the same parameter sets on
any machine, whatever the number of workers. An Integer parameter (a noise seed) takes
the whole numbers of its range, each with the same probability: floor(low + u (high - low
+ 1)).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_FORMS = {
    "relative": re.compile(rf"^({_NUMBER})%:({_NUMBER})%$"),
    "factor": re.compile(rf"^x({_NUMBER}):x({_NUMBER})$"),
    "absolute": re.compile(rf"^({_NUMBER}):({_NUMBER})$"),
}


@dataclass(frozen=True)
class Variation:
    """One ``--vary``: parameter ``name`` (component.variable) over [low, high] of a kind."""

    name: str
    kind: str  # relative (percent of the nominal), factor (on the nominal) or absolute
    low: float
    high: float
    text: str  # as given, for error messages and the sweep's record

    def bounds(self, nominal: float) -> tuple[float, float]:
        """The absolute range for a parameter whose value in the system is ``nominal``."""
        if self.kind == "absolute":
            return self.low, self.high
        if nominal == 0.0:
            raise ValueError(f"--vary {self.text}: {self.name} is 0 in the system, so a "
                             f"{self.kind} range gives no variation; give an absolute range "
                             "(low:high)")
        if self.kind == "relative":
            ends = nominal * (1 + self.low / 100), nominal * (1 + self.high / 100)
        else:
            ends = nominal * self.low, nominal * self.high
        return min(ends), max(ends)


def parse_variation(text: str) -> Variation:
    """``plant.m_u=-30%:+30%``, ``plant.delta_u=x0.5:x2`` or ``plant.W=-8:-2``."""
    name, sep, spec = text.partition("=")
    name, spec = name.strip(), spec.replace(" ", "")
    if not sep or "." not in name:
        raise ValueError(f"--vary {text!r}: expected component.variable=RANGE")
    for kind, form in _FORMS.items():
        match = form.match(spec)
        if match:
            low, high = float(match[1]), float(match[2])
            if not (math.isfinite(low) and math.isfinite(high)) or low > high:
                raise ValueError(f"--vary {text!r}: the range must be finite and low <= high")
            if kind == "factor" and low <= 0.0:
                raise ValueError(f"--vary {text!r}: factors must be > 0")
            return Variation(name, kind, low, high, text)
    raise ValueError(f"--vary {text!r}: RANGE must be -30%:+30%, x0.5:x2 or low:high")


def parameter_sets(variations: list[Variation], nominals: Mapping[str, object], samples: int,
                   seed: int) -> list[dict[str, float]]:
    """``samples`` parameter sets, uniform within each variation's range around the value
    in ``nominals`` ({"component.variable": value in the system})."""
    if samples < 1:
        raise ValueError(f"--samples {samples}: must be >= 1")
    names = [v.name for v in variations]
    if len(set(names)) != len(names):
        raise ValueError("--vary: a parameter is given twice")
    bounds, integer = [], []
    for v in variations:
        if v.name not in nominals:
            raise ValueError(f"--vary {v.text}: the system has no parameter {v.name}")
        nominal = nominals[v.name]
        if isinstance(nominal, bool) or not isinstance(nominal, int | float):
            raise ValueError(f"--vary {v.text}: {v.name} is not a number ({nominal!r})")
        bounds.append(v.bounds(float(nominal)))
        integer.append(isinstance(nominal, int))
        if integer[-1] and math.ceil(bounds[-1][0]) > math.floor(bounds[-1][1]):
            raise ValueError(f"--vary {v.text}: {v.name} is an Integer and the range holds "
                             "no whole number")
    unit = np.random.default_rng(seed).random((samples, len(variations)))
    sets = []
    for row in unit:
        values = {}
        for name, u, (low, high), whole in zip(names, row, bounds, integer):
            if whole:
                low, high = math.ceil(low), math.floor(high)
                values[name] = min(high, math.floor(low + u * (high - low + 1)))
            else:
                values[name] = float(low + u * (high - low))
        sets.append(values)
    return sets
