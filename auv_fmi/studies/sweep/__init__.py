"""Monte Carlo sweeps on dask.distributed (``auv-fmi sweep``, docs/sweep.md):

- :mod:`auv_fmi.studies.sweep.sampling`: the variations (``-30%:+30%``, ``x0.5:x2``) and the
  parameter sets drawn from them;
- :mod:`auv_fmi.studies.sweep.runs`: the plan, the cluster, the runs on the workers;
- :mod:`auv_fmi.studies.sweep.report`: ``runs.csv``, the summary tables and the figure.

The names of :mod:`auv_fmi.studies.sweep.runs` are importable from here; they are loaded on first
use, so that the sampling and the report need no dask.
"""

RUNS = ("RunSettings", "RunnerCache", "SweepPlan", "archive_of", "cluster", "execute",
        "ordered", "plan", "run_on_worker")

__all__ = list(RUNS)


def __getattr__(name: str):
    if name in RUNS:
        from auv_fmi.studies.sweep import runs

        return getattr(runs, name)
    raise AttributeError(f"module 'auv_fmi.studies.sweep' has no attribute {name!r}")
