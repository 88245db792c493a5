"""auv-fmi: FMI 2.0 co-simulation of adaptive robust AUV trajectory tracking."""

__version__ = "0.1.0"
