"""Thrust allocation and attitude hold for the BlueROV2 Heavy: the FMI-free core
(core.py), its pythonfmu slave (slave_thrustallocation.py) and its C twin (c/);
docs/vehicles.md."""
