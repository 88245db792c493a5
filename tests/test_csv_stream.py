"""Results files written by a child process (master.csv_stream): the same bytes as the
in-process writer, no row lost when a run stops, and a clear error when the writer fails."""

from __future__ import annotations

import math
import random

import pytest

from master.csv_stream import CsvStream, CsvStreamError
from master.recorder import STREAM_ROWS, Recorder
from master.results import read_csv

NAMES = ["a.x", "a.y", "b.z"]
SPECIAL = [0.1, 1e-05, 1e16, -0.0, 3.0, math.nan, math.inf, -math.inf, 5e-324,
           1.7976931348623157e308]


def rows(n: int) -> list[list[float]]:
    generator = random.Random(7)
    table = [[generator.uniform(-1e3, 1e3) for _ in NAMES] for _ in range(n)]
    for i, value in enumerate(SPECIAL):
        table[i][i % len(NAMES)] = value
    return table


def write(path, expected_rows: int, table, keep: bool = False) -> Recorder:
    recorder = Recorder(NAMES, expected_rows, path, keep=keep)
    for k, values in enumerate(table):
        recorder.record(k * 0.01, values)
    recorder.close()
    return recorder


@pytest.mark.parametrize("keep", [False, True])
def test_the_child_writes_the_bytes_of_the_in_process_writer(tmp_path, keep):
    table = rows(4321)  # not a multiple of the block size
    streamed = write(tmp_path / "streamed.csv", STREAM_ROWS + 1, table, keep)
    write(tmp_path / "direct.csv", 10, table)  # below STREAM_ROWS: in this process
    assert streamed.count == 4321
    assert (tmp_path / "streamed.csv").read_bytes() == (tmp_path / "direct.csv").read_bytes()
    back = read_csv(tmp_path / "streamed.csv")
    assert back["a.x"][0] == SPECIAL[0] and math.isnan(back["b.z"][5])
    assert len(back["time"]) == 4321


def test_a_run_that_stops_early_keeps_every_row_it_recorded(tmp_path):
    recorder = Recorder(NAMES, 100_000, tmp_path / "r.csv", keep=False)
    with pytest.raises(RuntimeError):
        try:
            for k, values in enumerate(rows(999)):
                recorder.record(k * 0.01, values)
            raise RuntimeError("the run failed here")
        finally:
            recorder.close()
    assert len(read_csv(tmp_path / "r.csv")["time"]) == 999


def test_a_failing_writer_is_an_error_naming_the_file(tmp_path):
    target = tmp_path / "missing folder" / "r.csv"  # the child cannot open it
    stream = CsvStream(target, 2)
    stream.block.extend([0.0, 1.0])
    with pytest.raises(CsvStreamError, match=r"missing folder/r\.csv: the results writer "
                                             r"failed: .*No such file or directory"):
        for _ in range(10_000):  # until the pipe notices that the child is gone
            stream.block.extend([0.0, 1.0])
            stream.send()
    with pytest.raises(CsvStreamError, match="missing folder"):  # the same error again
        stream.close()


def test_auv_fmi_run_says_when_the_results_writer_fails(paper_ssd, tmp_path, monkeypatch,
                                                        capsys):
    """The child writer dies (here: it is not Python); the run ends with exit 1 and the
    file named, no traceback."""
    import sys

    from auv_fmi import cli

    monkeypatch.setattr(sys, "executable", "/bin/false")
    out = tmp_path / "out"
    code = cli.main(["run", str(paper_ssd.with_name("paper_native.ssd")), "--stop-time", "30",
                     "--out", str(out)])
    assert code == 1
    said = capsys.readouterr().err
    assert f"auv-fmi run: {out / 'results.csv'}: the results writer failed" in said
    assert "Traceback" not in said


def test_the_c_formatter_writes_what_repr_writes(tmp_path):
    """master/csv_format.c (PyOS_double_to_string, as repr) against the repr() writer, on
    the special values and 20000 random doubles of every magnitude."""
    import struct
    import subprocess
    import sys

    from master import csv_stream
    from master.compiled import compiled

    formatter = compiled("csv_format")
    if formatter is None:
        pytest.skip("no C compiler for master/csv_format.c")
    generator = random.Random(11)
    values = SPECIAL + [generator.uniform(-1, 1) * 10.0 ** generator.randint(-320, 308)
                        for _ in range(20000)] + [float(k) for k in range(-5, 5)]
    values += [0.0] * (-len(values) % 3)
    block = len(values).to_bytes(csv_stream.HEADER, "little") + struct.pack(
        f"{len(values)}d", *values)
    texts = []
    for how in (str(formatter), ""):
        path = tmp_path / f"out{bool(how)}.csv"
        path.write_text("")
        subprocess.run([sys.executable, "-I", "-S", csv_stream.__file__, str(path), "3", how],
                       input=block, check=True)
        texts.append(path.read_bytes())
    assert texts[0] == texts[1]
    assert texts[0].startswith(b"0.1,1e-05,1e+16\n-0.0,3.0,nan\ninf,-inf,5e-324\n")
