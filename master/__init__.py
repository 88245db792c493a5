"""Generic FMI 2.0 co-simulation master built on fmpy (knows nothing about AUVs)."""
