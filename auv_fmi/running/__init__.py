"""Running systems in this process and reading their results (docs/python.md):

- :mod:`auv_fmi.running.api`: :func:`auv_fmi.simulate` and :func:`auv_fmi.variables`,
  with fmpy's argument names;
- :mod:`auv_fmi.running.engine`: the in-process engine, the master's sampling rules once;
- :mod:`auv_fmi.running.in_process`: ``auv-fmi run --in-process``, a system file on the
  slave classes its FMUs carry;
- :mod:`auv_fmi.running.cores`: the engine's pure-core mode, each FMU as a block around
  its FMI-free core, for the studies;
- :mod:`auv_fmi.running.metrics`, :mod:`auv_fmi.running.report`,
  :mod:`auv_fmi.running.plots`, :mod:`auv_fmi.running.progress`: the tracking metrics, the
  summaries ``auv-fmi`` prints, the paper's figures, the progress bar.

Other hosts (libcosim, ecos, the native C hosts) are in :mod:`auv_fmi.runners`.
"""
