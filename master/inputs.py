"""Inputs given as time series (fmpy's ``input=``): a structured array with a ``time``
field and one field per ``component.variable`` input, applied at every communication
point the way fmpy's ``Input`` applies it: a Real linearly interpolated (at a time given
twice, a step change, the later value), any other type held from its last sample; before
the first sample the first value, after the last the last."""

from __future__ import annotations

import numpy as np

from master.errors import SystemFileError
from master.system import Endpoint


class InputSeries:
    """The input time series of a run, checked against the system."""

    def __init__(self, table: np.ndarray, checked, connected: set[Endpoint]):
        names = getattr(getattr(table, "dtype", None), "names", None)
        if not names or "time" not in names:
            raise SystemFileError("input: expected a structured array with a 'time' field "
                                  "and one field per component.variable")
        self.time = np.asarray(table["time"], float)
        if self.time.size == 0 or not np.all(np.isfinite(self.time)) or \
                np.any(np.diff(self.time) < 0):
            raise SystemFileError("input: 'time' must be finite and non-decreasing, with at "
                                  "least one sample")
        self.columns: dict[Endpoint, tuple[np.ndarray, str]] = {}
        for name in names:
            if name == "time":
                continue
            component, _, variable_name = name.partition(".")
            variable = checked.variables.get(component, {}).get(variable_name)
            if variable is None:
                raise SystemFileError(f"input: {name!r} is no component.variable of "
                                      f"{checked.system.source}")
            if variable.causality != "input":
                raise SystemFileError(f"input: {name} is {variable.causality}, not an input")
            endpoint = Endpoint(component, variable_name)
            if endpoint in connected:
                raise SystemFileError(f"input: {name} is already driven by a connection")
            values = np.asarray(table[name])
            if variable.type == "Real":
                values = values.astype(float)
                if not np.all(np.isfinite(values)):
                    raise SystemFileError(f"input: {name} has a value that is not finite")
            self.columns[endpoint] = (values, variable.type)

    def values_at(self, t: float) -> dict[Endpoint, object]:
        """Every input's value at ``t``."""
        times = self.time
        i = int(np.searchsorted(times, t, side="right"))  # times[i - 1] <= t < times[i]
        out = {}
        for endpoint, (values, kind) in self.columns.items():
            if i == 0:
                value = values[0]
            elif i == times.size or kind != "Real" or times[i - 1] == t:
                value = values[i - 1]
            else:  # fmpy's weights, so that the values are fmpy's bit for bit
                w0 = (times[i] - t) / (times[i] - times[i - 1])
                value = w0 * values[i - 1] + (1 - w0) * values[i]
            out[endpoint] = value.item() if hasattr(value, "item") else value
        return out
