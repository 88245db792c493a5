"""Generic FMI 2.0 co-simulation master built on fmpy (knows nothing about AUVs)."""

from master.recorder import Results
from master.runner import Runner, simulate

__all__ = ["Results", "Runner", "simulate"]
