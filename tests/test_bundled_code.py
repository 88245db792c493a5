"""Every FMU runs the code it carries, even in a Python process that already imported the
project's packages from elsewhere (all pythonfmu FMUs in a process share one interpreter
and its sys.modules): auv-fmi build bundles the packages under names tagged with a hash
of their content (auv_fmi.packaging.build.bundle)."""

from __future__ import annotations

import shutil
import sys
import zipfile

from auv_fmi.packaging.build import COMMON, ROOT, FmuSpec, build_all
from tests.fmu_tools import Instance


def test_an_fmu_built_from_modified_sources_runs_them(fmu_dir, tmp_path):
    import controller_fmu.parameters as checkout  # the host imported the checkout's code

    sources = tmp_path / "src"
    shutil.copytree(ROOT / "controller_fmu", sources / "controller_fmu",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(COMMON, sources / "fmu_common", ignore=shutil.ignore_patterns("__pycache__"))
    parameters = sources / "controller_fmu" / "parameters.py"
    text = parameters.read_text()
    assert "tau_u_max: float = 500.0" in text
    parameters.write_text(text.replace("tau_u_max: float = 500.0", "tau_u_max: float = 321.0"))
    spec = FmuSpec("ARCController", sources / "controller_fmu" / "slave_arccontroller.py",
                   (sources / "controller_fmu", sources / "fmu_common"))
    modified = build_all(tmp_path / "out", (spec,))[0]
    with zipfile.ZipFile(modified) as archive:
        names = archive.namelist()
    assert not any(n.startswith("resources/controller_fmu/") for n in names)

    original, changed = Instance(fmu_dir / "ARCController.fmu", "original"), None
    try:
        changed = Instance(modified, "modified")
        # the slave's own default, read before anything is set: each FMU's own code
        assert changed.get("tau_u_max") == [321.0]
        assert original.get("tau_u_max") == [500.0]
        assert checkout.ARCParameters().tau_u_max == 500.0  # the host's modules untouched
        assert sys.modules["controller_fmu.parameters"] is checkout
    finally:
        original.close()
        if changed is not None:
            changed.close()
