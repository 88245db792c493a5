"""Thrust allocation and attitude hold for the BlueROV2 Heavy: the FMI-free core."""
