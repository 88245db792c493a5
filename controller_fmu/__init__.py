"""ARC + backstepping trajectory-tracking controller (paper Section III): FMI-free core
and pythonfmu slave."""

from controller_fmu.core import OUTPUTS, REFERENCE_INPUTS, STATE_INPUTS, ARCController
from controller_fmu.parameters import THETA_NAMES, ARCParameters

__all__ = ["OUTPUTS", "REFERENCE_INPUTS", "STATE_INPUTS", "THETA_NAMES", "ARCController",
           "ARCParameters"]
