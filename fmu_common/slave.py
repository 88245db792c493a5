"""Error-safe base class for the project's pythonfmu slaves.

:class:`GuardedSlave` is a pythonfmu slave behind fmu_common.guard.StatusGuard (no Python
exception reaches pythonfmu: an error is logged with status fmi2Error, the instance enters
the error state, and the status bridge returns fmi2Error to the host), with helpers that
register every variable with an explicit causality and variability and hooks for the
model (:meth:`GuardedSlave.initialize`, :meth:`GuardedSlave.step`). Without the bridge
(no C compiler at build time) a failure shows up as fmi2Discard at the first step, with
the same log message.

FMU state (fmi2GetFMUstate/SetFMUstate, serialised as JSON) covers every registered
variable plus what :meth:`GuardedSlave.save_core` returns.

The class statement of a slave must read ``class Name(Fmi2Slave):`` for pythonfmu's loader to
find it, so the slave scripts import this class under that name.
"""

from __future__ import annotations

from abc import abstractmethod
from dataclasses import fields

from pythonfmu import (
    Boolean,
    DefaultExperiment,
    Fmi2Causality,
    Fmi2Initial,
    Fmi2Slave,
    Fmi2Variability,
    Integer,
    Real,
)
from pythonfmu.enums import Fmi2Status

from fmu_common.guard import STATUS_VR, StatusGuard

__all__ = ["PAPER_EXPERIMENT", "STATUS_VR", "GuardedSlave"]

#: The paper's scenario (Section IV): 300 s at a communication step of 0.01 s, for the
#: DefaultExperiment of the project's FMUs (so that `fmpy simulate` runs it as it is).
PAPER_EXPERIMENT = DefaultExperiment(start_time=0.0, stop_time=300.0, step_size=0.01)

class GuardedSlave(StatusGuard, Fmi2Slave):
    """A pythonfmu slave whose initialisation and steps fail with a status, never a crash.

    Subclasses implement :meth:`initialize` (validate parameters, build the core, compute
    the initial outputs) and :meth:`step` (advance the core from ``t`` to ``t + h``).
    """

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._status = Fmi2Status.ok

    # -- registration helpers: every variable gets an explicit causality and variability --
    def add_parameter(self, name: str, value: float, description: str) -> None:
        """Register a fixed Real parameter stored in attribute ``name``."""
        setattr(self, name, float(value))
        self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed, description=description))

    def add_boolean_parameter(self, name: str, value: bool, description: str) -> None:
        """Register a fixed Boolean parameter stored in attribute ``name``."""
        setattr(self, name, bool(value))
        self.register_variable(Boolean(name, causality=Fmi2Causality.parameter,
                                       variability=Fmi2Variability.fixed,
                                       description=description))

    def add_integer_parameter(self, name: str, value: int, description: str) -> None:
        """Register a fixed Integer parameter stored in attribute ``name``."""
        setattr(self, name, int(value))
        self.register_variable(Integer(name, causality=Fmi2Causality.parameter,
                                       variability=Fmi2Variability.fixed,
                                       description=description))

    def add_input(self, name: str, value: float, description: str) -> None:
        """Register a continuous Real input stored in attribute ``name``."""
        setattr(self, name, float(value))
        self.register_variable(Real(name, causality=Fmi2Causality.input,
                                    variability=Fmi2Variability.continuous,
                                    description=description))

    def add_output(self, name: str, value: float, description: str) -> None:
        """Register a continuous Real output with ``initial=exact`` stored in ``name``."""
        setattr(self, name, float(value))
        self.register_variable(Real(name, causality=Fmi2Causality.output,
                                    variability=Fmi2Variability.continuous,
                                    initial=Fmi2Initial.exact, description=description))

    def values_of(self, spec):
        """An instance of the dataclass ``spec`` from the parameters of the same names."""
        return spec(**{f.name: getattr(self, f.name) for f in fields(spec)})

    # -- hooks for subclasses --
    def save_core(self) -> dict:
        """Hidden state beyond the registered variables (integrator, filters, estimates),
        as a JSON-able dict of fresh objects (no aliasing of the live state)."""
        return {}

    def restore_core(self, state: dict) -> None:
        """Restore what :meth:`save_core` returned."""

    def initialize(self) -> None:
        """Validate parameters and prepare the model; raise ParameterError if invalid."""

    @abstractmethod
    def step(self, t: float, h: float) -> bool | None:
        """Advance the model from ``t`` to ``t + h``; raise InputError on a bad input.
        Return False (after logging why) to discard the step: fmi2Discard."""

    # -- FMI callbacks --
    def exit_initialization_mode(self):
        self._guard("initialisation", self.initialize)

    def do_step(self, current_time: float, step_size: float) -> bool:
        return self._guarded_step(self.step, current_time, step_size)

    def _get_fmu_state(self):
        """The complete state, for fmi2GetFMUstate and (as JSON) fmi2SerializeFMUstate:
        every registered variable, the error status and the core's hidden state."""
        try:
            return {"variables": {v.name: v.getter() for v in self.vars.values()},
                    "status": int(self._status), "core": self.save_core()}
        except Exception as error:  # never let an exception become fmi2Fatal
            self.fail(f"{self.modelName} '{self.instance_name}': saving the state failed "
                      f"with {type(error).__name__}: {error}")
            return {"variables": {}, "status": int(self._status), "core": None}

    def _set_fmu_state(self, state):
        try:
            for variable in self.vars.values():
                if variable.name in state["variables"] and variable.setter is not None:
                    variable.setter(state["variables"][variable.name])
            if state["core"] is None:
                raise ValueError("the state was saved from an instance in the error state")
            self.restore_core(state["core"])
            self._status = Fmi2Status(state["status"])
        except Exception as error:
            self.fail(f"{self.modelName} '{self.instance_name}': restoring the state failed "
                      f"with {type(error).__name__}: {error}")
