"""Progress (tqdm) draws only on a terminal and not when quiet, and shows the fraction of
the horizon or of the runs."""

from __future__ import annotations

import io

from auv_fmi.running.progress import ProgressBar, track


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_draws_on_a_terminal():
    stream = Terminal()
    bar = ProgressBar(stream, delay=0.0)
    bar(150.0, 100.0, 200.0, force=True)
    bar.close()
    assert " 50.0 %" in stream.getvalue() and "t =   150.00 s" in stream.getvalue()
    assert stream.getvalue().endswith("\n")


def test_silent_when_not_a_terminal_or_quiet():
    for stream, quiet in ((io.StringIO(), False), (Terminal(), True)):
        bar = ProgressBar(stream, delay=0.0, quiet=quiet)
        bar(150.0, 100.0, 200.0, force=True)
        bar.close()
        assert not bar.enabled and stream.getvalue() == ""


def test_counts_runs_of_a_sweep():
    stream = Terminal()
    bar = ProgressBar(stream, delay=0.0,
                      describe=lambda done, _, total: f"{done:.0f}/{total:.0f} runs")
    bar(3, 0, 8, force=True)
    bar(4, 0, 8, force=True)  # drawn although 0.2 s have not passed
    bar.close()
    assert " 37.5 % " in stream.getvalue() and "3/8 runs" in stream.getvalue()
    assert " 50.0 % " in stream.getvalue() and "4/8 runs" in stream.getvalue()


def test_track_passes_the_items_and_draws_only_on_a_terminal():
    stream = Terminal()
    assert list(track(iter(range(5)), 5, "runs", stream=stream)) == [0, 1, 2, 3, 4]
    assert "5/5" in stream.getvalue() and "runs" in stream.getvalue()
    quiet = Terminal()
    assert list(track(range(3), 3, "runs", quiet=True, stream=quiet)) == [0, 1, 2]
    assert quiet.getvalue() == ""
