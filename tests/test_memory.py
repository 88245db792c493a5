"""Peak memory does not grow with the horizon: results are streamed, not kept."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))

from memory import measure


def test_peak_rss_does_not_grow_with_the_horizon(paper_ssd, tmp_path, record_property):
    # ten times the horizon (make bench measures 3600 s)
    short, long = measure(10.0, tmp_path, paper_ssd), measure(100.0, tmp_path, paper_ssd)
    record_property("peak_rss_10s_mb", short["peak_rss_mb"])
    record_property("peak_rss_100s_mb", long["peak_rss_mb"])
    print(f"\npeak RSS: 10 s {short['peak_rss_mb']:.1f} MB, 100 s {long['peak_rss_mb']:.1f} MB")
    assert long["rows"] == 10001 and not long["nan"]
    assert long["peak_rss_mb"] - short["peak_rss_mb"] < 10.0
