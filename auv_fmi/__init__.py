"""auv-fmi: FMI 2.0 co-simulation of adaptive robust AUV trajectory tracking.

The Python API (docs/python.md):

- :func:`simulate` a system file or one FMU with fmpy's argument names; the result is a
  NumPy structured array, as ``fmpy.simulate_fmu`` returns;
- :func:`variables` of a system or an FMU, with causality, unit, start, bounds, value;
- :func:`tracking_metrics` and :func:`run_metrics` of a result, over a time window;
- :func:`plot_figures`: the paper's Figs. 2-4 and the thrusts, as PNG files.

:func:`master.simulate` and :class:`Runner` (:class:`master.Runner`) give the richer
:class:`master.Results` and reuse the loaded FMUs across runs.

The package's rooms (docs: README, "Where things are"): :mod:`auv_fmi.packaging` builds
and packages FMUs, :mod:`auv_fmi.running` runs systems in process and reads results,
:mod:`auv_fmi.runners` runs them in other hosts, :mod:`auv_fmi.studies` holds the
studies, :mod:`auv_fmi.cli` the command line on top.
"""

from auv_fmi.running.api import simulate, variables
from auv_fmi.running.metrics import default_window, tracking_metrics
from auv_fmi.running.report import run_metrics, true_values
from master import Runner  # loaded by the API already

__version__ = "0.1.0"


def __getattr__(name: str):
    """plot_figures on first use: matplotlib takes half a second to import, which every
    command line call would otherwise pay."""
    if name == "plot_figures":
        from auv_fmi.running.plots import plot_all

        return plot_all
    raise AttributeError(f"module 'auv_fmi' has no attribute {name!r}")


__all__ = ["Runner", "__version__", "default_window", "plot_figures", "run_metrics", "simulate",
           "tracking_metrics", "true_values", "variables"]
