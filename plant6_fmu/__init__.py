"""The 6-DOF vehicle (Fossen's vectorial model): the FMI-free core (core.py), its
pythonfmu slave (slave_auvplant6.py) and its C twin (c/); docs/vehicles.md."""

from plant6_fmu.core import (
    BLUEROV2_HEAVY,
    INPUT_NAMES,
    OUTPUT_NAMES,
    REMUS100,
    STATE_NAMES,
    Plant6Model,
    Vehicle6Parameters,
    four_dof,
)

__all__ = ["BLUEROV2_HEAVY", "INPUT_NAMES", "OUTPUT_NAMES", "REMUS100", "STATE_NAMES",
           "Plant6Model", "Vehicle6Parameters", "four_dof"]
