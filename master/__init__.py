"""Generic FMI 2.0 co-simulation master built on fmpy (knows nothing about AUVs)."""

from master.recorder import Results
from master.simulation import simulate

__all__ = ["Results", "simulate"]
