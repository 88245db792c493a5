"""Peak memory (RSS) of `auv-fmi run systems/paper.ssd` against the horizon.

Each horizon runs in a fresh process that reports its own peak RSS; the results are
streamed to disk, so the peak must not grow with the horizon. Also checks that the long
run's results.csv has no NaN. Usage: python benchmarks/memory.py [T ...] (default 300 3600).
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CHILD = """
import json, resource, sys
from master import simulate
simulate(sys.argv[1], stop_time=float(sys.argv[2]), results_file=sys.argv[3], keep=False)
print(json.dumps({"peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def measure(stop_time: float, folder: Path, system: Path = ROOT / "systems" / "paper.ssd"
            ) -> dict:
    """Run ``system`` for ``stop_time`` s in a child process; its peak RSS."""
    csv = folder / f"results_{stop_time:g}.csv"
    began = time.monotonic()
    done = subprocess.run([sys.executable, "-c", CHILD, str(system), repr(stop_time),
                           str(csv)], capture_output=True, text=True, check=True)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    result["wall_s"] = time.monotonic() - began
    text = csv.read_text()
    result["rows"] = text.count("\n") - 1
    result["nan"] = "nan" in text.lower()
    return result


def main(horizons: list[float]) -> int:
    with tempfile.TemporaryDirectory() as folder:
        print("horizon [s]  steps    peak RSS [MB]  wall [s]  NaN in results")
        for stop_time in horizons:
            r = measure(stop_time, Path(folder))
            print(f"{stop_time:10g}  {r['rows'] - 1:7d}  {r['peak_rss_mb']:13.1f}  "
                  f"{r['wall_s']:8.1f}  {'yes' if r['nan'] else 'no'}")
    return 0


if __name__ == "__main__":
    sys.exit(main([float(a) for a in sys.argv[1:]] or [300.0, 3600.0]))
