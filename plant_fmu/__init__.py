"""4-DOF underactuated AUV plant (paper eqs 1-4): FMI-free core and pythonfmu slave."""

from plant_fmu.core import (
    STATE_NAMES,
    AUVPlantModel,
    Disturbance,
    VehicleParameters,
)

__all__ = ["STATE_NAMES", "AUVPlantModel", "Disturbance", "VehicleParameters"]
