"""The BlueROV2 Heavy's eight T200 thrusters: the FMI-free core."""
