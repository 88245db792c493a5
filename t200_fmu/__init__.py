"""The BlueROV2 Heavy's eight T200 thrusters: the FMI-free core (core.py), its pythonfmu
slave (slave_t200thrusters.py) and its C twin (c/); docs/vehicles.md."""
