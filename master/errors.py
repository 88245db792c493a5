"""Errors of the master. Each message names the file, component, variable and time that
apply, so that the user can act on it without a traceback."""


class MasterError(Exception):
    """Base class: any error the master reports to the user."""


class SystemFileError(MasterError):
    """The system file (or a file it references) cannot be read or is inconsistent."""


class ConfigurationError(MasterError):
    """Invalid run settings: step, stop time, output interval, algorithm, order."""


class SimulationError(MasterError):
    """An FMU failed during instantiation, initialisation or a step."""

    def __init__(self, message: str, component: str | None = None, time: float | None = None,
                 status: int | None = None):
        super().__init__(message)
        self.component = component
        self.time = time
        self.status = status  # the fmi2Status of the failed call, if it was one


class Interrupted(MasterError):  # noqa: N818 - not an error: the user stopped the run
    """The run was stopped by SIGINT (Ctrl-C) between two steps."""

    def __init__(self, message: str, time: float):
        super().__init__(message)
        self.time = time
