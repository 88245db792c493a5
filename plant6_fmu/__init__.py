"""The 6-DOF vehicle (Fossen's vectorial model): the FMI-free core."""

from plant6_fmu.core import (
    BLUEROV2_HEAVY,
    INPUT_NAMES,
    OUTPUT_NAMES,
    STATE_NAMES,
    Plant6Model,
    Vehicle6Parameters,
)

__all__ = ["BLUEROV2_HEAVY", "INPUT_NAMES", "OUTPUT_NAMES", "STATE_NAMES", "Plant6Model",
           "Vehicle6Parameters"]
