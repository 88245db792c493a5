"""What the project's slaves are built on in both FMI versions: :class:`SlaveBase`, the
registration helpers, the model's hooks and the FMU state, behind the status guard
(fmu_common.guard). fmu_common.slave.GuardedSlave puts it on pythonfmu (FMI 2.0),
fmu_common.slave3.GuardedSlave3 on pythonfmu3 (FMI 3.0): each names its version's
variable classes and enumerations, nothing else differs, so the same slave code is
behind both editions of an FMU (auv_fmi.packaging.export.bundle writes the FMI 3.0
edition's script from the FMI 2.0 one).
"""

from __future__ import annotations

from abc import abstractmethod
from dataclasses import fields
from typing import Any, ClassVar

from fmu_common.guard import Guard, Status


class SlaveBase(Guard):
    """A slave whose initialisation and steps fail with a status, never a crash.

    Subclasses implement :meth:`initialize` (validate parameters, build the core, compute
    the initial outputs) and :meth:`step` (advance the core from ``t`` to ``t + h``).
    """

    #: the FMI version's variable classes (Real / Float64, Integer / Int32, Boolean) and
    #: its causality, variability and initial enumerations
    _FLOAT: ClassVar[type]
    _INTEGER: ClassVar[type]
    _BOOLEAN: ClassVar[type]
    _CAUSALITY: ClassVar[Any]
    _VARIABILITY: ClassVar[Any]
    _INITIAL: ClassVar[Any]

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._status = Status.ok

    # -- registration helpers: every variable gets an explicit causality and variability --
    def add_parameter(self, name: str, value: float, description: str) -> None:
        """Register a fixed Real parameter stored in attribute ``name``."""
        setattr(self, name, float(value))
        self.register_variable(self._FLOAT(name, causality=self._CAUSALITY.parameter,
                                           variability=self._VARIABILITY.fixed,
                                           description=description))

    def add_boolean_parameter(self, name: str, value: bool, description: str) -> None:
        """Register a fixed Boolean parameter stored in attribute ``name``."""
        setattr(self, name, bool(value))
        self.register_variable(self._BOOLEAN(name, causality=self._CAUSALITY.parameter,
                                             variability=self._VARIABILITY.fixed,
                                             description=description))

    def add_integer_parameter(self, name: str, value: int, description: str) -> None:
        """Register a fixed Integer parameter stored in attribute ``name``."""
        setattr(self, name, int(value))
        self.register_variable(self._INTEGER(name, causality=self._CAUSALITY.parameter,
                                             variability=self._VARIABILITY.fixed,
                                             description=description))

    def add_input(self, name: str, value: float, description: str) -> None:
        """Register a continuous Real input stored in attribute ``name``."""
        setattr(self, name, float(value))
        self.register_variable(self._FLOAT(name, causality=self._CAUSALITY.input,
                                           variability=self._VARIABILITY.continuous,
                                           description=description))

    def add_output(self, name: str, value: float, description: str) -> None:
        """Register a continuous Real output with ``initial=exact`` stored in ``name``."""
        setattr(self, name, float(value))
        self.register_variable(self._FLOAT(name, causality=self._CAUSALITY.output,
                                           variability=self._VARIABILITY.continuous,
                                           initial=self._INITIAL.exact,
                                           description=description))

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
        Return False (after logging why) to discard the step: fmi2Discard / fmi3Discard."""

    # -- FMI callbacks --
    def exit_initialization_mode(self):
        self._guard("initialisation", self.initialize)

    def do_step(self, current_time: float, step_size: float):
        return self._step_result(self._guarded_step(self.step, current_time, step_size))

    def _get_fmu_state(self):
        """The complete state, for fmi2GetFMUstate / fmi3GetFMUState and (as JSON) their
        serialisation:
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
            self._status = Status(state["status"])
        except Exception as error:
            self.fail(f"{self.modelName} '{self.instance_name}': restoring the state failed "
                      f"with {type(error).__name__}: {error}")
