"""Our systems and FMUs in other tools' hosts, for the interoperability tests and
benchmarks (docs/interoperability.md, docs/importing.md):

- :mod:`auv_fmi.runners.libcosim`: libcosim (Open Simulation Platform) in this process,
  through libcosimpy, from an SSP file or an OSP configuration it writes;
- :mod:`auv_fmi.runners.ecos`: ecos, a native host in a separate process;
- :mod:`auv_fmi.runners.native`: ``auv-fmi check-native``, a small FMI 2.0 host in C
  (``fmi2_host.c``) without Python, built for linux64, win64 or aarch64-linux;
- :mod:`auv_fmi.runners.platforms`: ``auv-fmi check-native --platform``, a plain C loop
  over a system's native FMUs (``loop_host.c``) on each platform, under wine64 or
  qemu-user, against linux64.
"""
