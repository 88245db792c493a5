"""docs/python.md is a notebook in prose: its code blocks run in order, in a folder with
systems/ and the built fmus/, and print what the page says they print."""

from __future__ import annotations

import contextlib
import io
import re

from auv_fmi.packaging.build import ROOT

PAGE = ROOT / "docs" / "python.md"


def test_the_python_page_runs_as_written(paper_ssd, monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", PAGE.read_text(), re.DOTALL)
    assert len(blocks) >= 5
    monkeypatch.chdir(paper_ssd.parent.parent)  # holds systems/ and fmus/
    namespace: dict = {}
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        for block in blocks:
            exec(compile(block, str(PAGE), "exec"), namespace)
    out = printed.getvalue()
    assert "('time', 'plant.x', 'plant.y', 'plant.z')" in out
    assert "401 40.0" in out
    assert "20.0 40.0" in out  # the default window of a 40 s run
    assert "m_u 250.0 kg" not in out and "m_u 215.0 kg" in out  # the system's own value
    assert "('time', 'u', 'tau_u')" in out
    assert "100.0 N up to 5.01 s" in out
    assert out.rstrip().endswith("2.0")
