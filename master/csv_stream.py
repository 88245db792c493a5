"""Results rows written to CSV by a child process, so that the run's process does not
spend its time turning floats into text (master.csv_text: about 0.1 us a value, but a
300 s run of a system with 40 outputs has 1.2 million of them).

The parent (:class:`CsvStream`) sends blocks of float64 rows through a pipe; the child
(this file run as a script) writes them with master.csv_text, so the file is byte for
byte what the in-process writer gives. On a run that fails, the parent still sends what
it has and waits for the child, so no row is lost; if the parent dies, the child writes
every block it received and ends at end of file. Only tables of Real (float64) columns
go this way; others stay in process.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from array import array
from pathlib import Path

HEADER = 8  # bytes: the number of values in the block that follows (little endian)


class CsvStreamError(OSError):
    """The child writing the results file failed."""


class CsvStream:
    """Append rows of ``columns`` floats to ``path`` (its header already written)."""

    def __init__(self, path: Path, columns: int):
        self.path, self.columns = path, columns
        self._errors = tempfile.TemporaryFile()
        # its own session: a Ctrl-C for the run must not stop the writer; it ends when the
        # parent closes the pipe
        # -I: neither PYTHONPATH nor the user's site folder; csv_text.py is passed to the
        # child as a file, so that it does not need this package installed
        self._child = subprocess.Popen(
            [sys.executable, "-I", __file__, str(path), str(columns),
             str(Path(__file__).with_name("csv_text.py"))],
            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=self._errors,
            start_new_session=True)
        self.block = array("d")
        self._error: CsvStreamError | None = None  # once the child failed

    def send(self) -> None:
        """Send the rows in :attr:`block` to the child."""
        if self._error is not None:
            raise self._error
        if not self.block:
            return
        try:
            self._child.stdin.write(len(self.block).to_bytes(HEADER, "little"))
            self._child.stdin.write(self.block.tobytes())
        except (BrokenPipeError, OSError):
            self._fail()
        del self.block[:]

    def close(self) -> None:
        """Send the last rows, wait until the child has written them all."""
        if self._error is not None:
            raise self._error
        try:
            self.send()
        finally:
            try:
                self._child.stdin.close()
            except OSError:
                pass
            code = self._child.wait()
        if code != 0:
            self._fail()
        self._errors.close()

    def _fail(self) -> None:
        """Raise the child's error (its last line on stderr), the same every time."""
        if self._error is None:
            try:
                self._child.stdin.close()
            except OSError:
                pass
            self._child.wait()
            self._errors.seek(0)
            said = self._errors.read().decode(errors="replace").strip().splitlines()
            self._errors.close()
            self._error = CsvStreamError(
                f"{self.path}: the results writer failed"
                + (f": {said[-1]}" if said else f" (exit {self._child.returncode})"))
        raise self._error


def _main(path: str, columns: int, csv_text: str) -> None:
    """Append each block from stdin to ``path``, written by the module ``csv_text``."""
    import importlib.util

    import numpy as np

    spec = importlib.util.spec_from_file_location("csv_text", csv_text)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    source = sys.stdin.buffer
    with open(path, "ab") as out:
        while True:
            head = source.read(HEADER)
            if len(head) < HEADER:
                return
            size = 8 * int.from_bytes(head, "little")
            data = source.read(size)
            whole = len(data) // (8 * columns) * 8 * columns  # less if the parent died
            values = np.frombuffer(data[:whole], dtype="<f8").reshape(-1, columns)
            out.write(module.rows_text(values))
            out.flush()
            if len(data) < size:
                return


if __name__ == "__main__":
    _main(sys.argv[1], int(sys.argv[2]), sys.argv[3])
