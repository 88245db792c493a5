"""The helper module of smoothed.py: the exact gain of a first-order lag over a step."""

import math


def gain(step: float, time_constant: float) -> float:
    return 1.0 - math.exp(-step / time_constant)
