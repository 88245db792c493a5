"""The master's C helper (hotloop.c), compiled on first use with the
machine's C compiler into a cache folder (``$XDG_CACHE_HOME/auv-fmi``, else
``~/.cache/auv-fmi``), one file per source content, so that an edited source is compiled
again and parallel first uses are safe. Without a compiler the callers fall back to
Python (and say so once in the log)."""

from __future__ import annotations

import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

LOG = logging.getLogger(__name__)
HERE = Path(__file__).parent


def cache_folder() -> Path:
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "auv-fmi"


def compiled(name: str) -> Path | None:
    """The shared library built from ``master/<name>.c``, or None (no compiler, or it
    did not compile: logged)."""
    source = HERE / f"{name}.c"
    tag = hashlib.sha256(source.read_bytes()).hexdigest()[:12]
    cache = cache_folder()
    path = cache / f"{name}-{tag}.so"
    if path.exists():
        return path
    compiler = shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")
    if compiler is None:
        LOG.info("no C compiler for master/%s.c: the master does its work in Python", name)
        return None
    try:
        cache.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=cache) as folder:
            built = Path(folder) / path.name
            # -ffp-contract=off: no fused multiply-add, the same bits as Python's arithmetic
            subprocess.run([compiler, "-O2", "-fPIC", "-shared", "-ffp-contract=off",
                            "-o", str(built), str(source), "-lm"], check=True,
                           capture_output=True, text=True)
            os.replace(built, path)  # atomic
    except (OSError, subprocess.CalledProcessError) as error:
        LOG.info("master/%s.c did not compile (%s): the master does its work in Python",
                 name, getattr(error, "stderr", "") or error)
        return None
    return path
