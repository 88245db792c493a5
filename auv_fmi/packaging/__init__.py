"""Building and packaging FMUs (``auv-fmi build``, ``auv-fmi pack``, docs/native.md):

- :mod:`auv_fmi.packaging.build`: the project's FMUs, the pythonfmu ones (with the status
  bridge and the Python launcher) and the C twins, for linux64 and the cross platforms;
- :mod:`auv_fmi.packaging.c_model`: a C twin's modelDescription.xml and variable header,
  written from its pythonfmu slave class;
- :mod:`auv_fmi.packaging.fmi3_edition`: the FMI 3.0 edition of a C FMU;
- :mod:`auv_fmi.packaging.units`: units in modelDescription.xml, after pythonfmu's build;
- :mod:`auv_fmi.packaging.osp_groups`: the OSP model descriptions (variable groups);
- :mod:`auv_fmi.packaging.pack`: a ``.ssd`` and its files into one ``.ssp`` archive.
"""
