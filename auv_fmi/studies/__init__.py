"""The studies behind docs/ (each runs its loops with auv_fmi.running):

- :mod:`auv_fmi.studies.closed_loop`: the paper's scenario, the three cores in process;
- :mod:`auv_fmi.studies.realistic`: the realistic loop's seven cores in process, and
  :mod:`auv_fmi.studies.systems`, the description its system files are written from;
- :mod:`auv_fmi.studies.realism`: ``auv-fmi realism``, ARC against LOS + PID over noise,
  lag and period (docs/realism.md);
- :mod:`auv_fmi.studies.ablation`, :mod:`auv_fmi.studies.vehicles`: the controller's
  ablations and the published vehicles (docs/robustness.md);
- :mod:`auv_fmi.studies.back_to_back`: the C twins against the Python FMUs;
- :mod:`auv_fmi.studies.sweep`: ``auv-fmi sweep``, Monte Carlo on dask (docs/sweep.md);
- :mod:`auv_fmi.studies.plant_demo`: the plant FMU alone in fmpy, a smoke test.
"""
