"""Results files written by a child process (master.csv_stream): the same bytes as the
in-process writer, no row lost when a run stops, and a clear error when the writer fails."""

from __future__ import annotations

import math
import random
import struct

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


def test_an_isolated_runs_parent_writes_a_large_file_itself(tmp_path):
    """stream=False (master.isolation's parent): no writer process whatever the size,
    the same bytes as the child writes."""
    table = rows(STREAM_ROWS + 5)
    recorder = Recorder(NAMES, STREAM_ROWS + 5, tmp_path / "own.csv", keep=False,
                        stream=False)
    assert recorder._stream is None
    for k, values in enumerate(table):
        recorder.record(k * 0.01, values)
    recorder.close()
    write(tmp_path / "streamed.csv", STREAM_ROWS + 5, table)
    assert (tmp_path / "own.csv").read_bytes() == (tmp_path / "streamed.csv").read_bytes()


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
    file named, no traceback. (--no-isolate: an isolated run's parent writes the file
    itself, master.recorder.Recorder's stream=False.)"""
    import sys

    from auv_fmi import cli

    monkeypatch.setattr(sys, "executable", "/bin/false")
    out = tmp_path / "out"
    code = cli.main(["run", str(paper_ssd.with_name("paper_native.ssd")), "--stop-time", "30",
                     "--no-isolate", "--out", str(out)])
    assert code == 1
    said = capsys.readouterr().err
    assert f"auv-fmi run: {out / 'results.csv'}: the results writer failed" in said
    assert "Traceback" not in said


def special_and_random_values(n: int = 20000) -> list[float]:
    """SPECIAL, ``n`` random doubles of every magnitude (subnormals included), integers,
    short decimals and powers of ten: the cases a shortest-digits formatter gets wrong."""
    generator = random.Random(11)
    values = SPECIAL + [generator.uniform(-1, 1) * 10.0 ** generator.randint(-320, 308)
                        for _ in range(n)]
    values += [float(k) for k in range(-5, 5)] + [k / 100 for k in range(-300, 300)]
    values += [10.0 ** k for k in range(-320, 309)] + [2.0 ** k for k in range(-1074, 1024)]
    values += [struct.unpack("<d", generator.getrandbits(64).to_bytes(8, "little"))[0]
               for _ in range(n)]  # every bit pattern, NaNs with payloads too
    return values + [0.0] * (-len(values) % 3)


def test_each_value_is_the_shortest_decimal_that_reads_back_as_itself():
    """The digits are repr()'s (the shortest that round-trip, the closest of those), only
    the notation may differ (0.00001 for 1e-05); non-finite values as repr() writes them."""
    from decimal import Decimal

    from master.csv_text import cell

    for value in special_and_random_values():
        text = cell(value)
        if math.isnan(value):
            assert text == "nan"
        elif math.isinf(value):
            assert text == repr(value)
        else:
            assert float(text) == value and math.copysign(1, float(text)) == \
                math.copysign(1, value), text
            assert Decimal(text) == Decimal(repr(value)), (text, repr(value))


def test_rows_lines_and_cells_write_the_same_text():
    """A block (master.hotloop's rows, the child writer), a row (record()) and single
    values give the same bytes, with or without non-finite values in the block."""
    import numpy as np

    from master.csv_text import cell, line, rows_text

    values = special_and_random_values(3000)
    table = np.array(values).reshape(-1, 3)
    expected = "".join(",".join(map(cell, row)) + "\n" for row in table.tolist()).encode()
    assert rows_text(table) == expected
    assert b"".join(line(row).encode() + b"\n" for row in table.tolist()) == expected
    finite = table[np.isfinite(table).all(axis=1)]
    assert rows_text(finite) == b"".join(rows_text(row[None, :]) for row in finite)
    assert rows_text(table[:0]) == b""
    # numpy scalars (an in-process loop's values) as the Python numbers they are
    assert line([np.float64(0.1), np.float64(math.nan), np.int32(3), 2]) == \
        f"{cell(0.1)},nan,3,2" == "0.1,nan,3,2"
    assert line([np.float64(1e-05), np.int64(-4)]) == "0.00001,-4"
    assert [cell(v) for v in (np.uint64(2**64 - 1), -(2**62), "text", b"\x01", True)] == \
        ["18446744073709551615", str(-(2**62)), "'text'", "b'\\x01'", "True"]


def test_the_child_writes_the_bytes_of_the_csv_text_module(tmp_path):
    """The child (run as the master runs it) writes every value as master.csv_text does;
    a block cut short (the parent died mid-block) leaves its whole rows in the file."""
    import subprocess
    import sys
    from pathlib import Path

    import numpy as np

    from master import csv_stream
    from master.csv_text import rows_text

    values = special_and_random_values(3000)
    block = len(values).to_bytes(csv_stream.HEADER, "little") + struct.pack(
        f"{len(values)}d", *values)
    module = str(Path(csv_stream.__file__).with_name("csv_text.py"))
    path = tmp_path / "out.csv"
    path.write_text("")
    subprocess.run([sys.executable, "-I", csv_stream.__file__, str(path), "3", module],
                   input=block + block[:8 + 8 * 7], check=True)  # 2 rows and a bit more
    expected = rows_text(np.array(values).reshape(-1, 3))
    assert path.read_bytes() == expected + rows_text(np.array(values[:6]).reshape(-1, 3))
    assert path.read_bytes().startswith(b"0.1,0.00001,1e+16\n-0.0,3.0,nan\ninf,-inf,5e-324\n")
