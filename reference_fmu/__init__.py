"""Helical reference trajectory of the paper's Section IV: FMI-free core and pythonfmu slave."""

from reference_fmu.core import OUTPUT_NAMES, Helix

__all__ = ["OUTPUT_NAMES", "Helix"]
