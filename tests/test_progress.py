"""The progress bar draws only on a terminal and shows the fraction of the horizon."""

from __future__ import annotations

import io

from auv_fmi.running.progress import ProgressBar


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_draws_on_a_terminal():
    stream = Terminal()
    bar = ProgressBar(stream, delay=0.0)
    bar(150.0, 100.0, 200.0)
    bar.close()
    assert " 50.0 %" in stream.getvalue() and "t =   150.00 s" in stream.getvalue()
    assert stream.getvalue().endswith("\n")


def test_silent_when_not_a_terminal():
    stream = io.StringIO()
    bar = ProgressBar(stream, delay=0.0)
    bar(150.0, 100.0, 200.0)
    bar.close()
    assert not bar.enabled and stream.getvalue() == ""


def test_counts_runs_of_a_sweep():
    stream = Terminal()
    bar = ProgressBar(stream, delay=0.0,
                      describe=lambda done, _, total: f"{done:.0f}/{total:.0f} runs")
    bar(3, 0, 8)
    bar(4, 0, 8, force=True)  # drawn although 0.2 s have not passed
    bar.close()
    assert " 37.5 %  3/8 runs" in stream.getvalue() and " 50.0 %  4/8 runs" in stream.getvalue()
