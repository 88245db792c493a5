"""Results rows written to CSV by a child process, so that the run's process does not
spend its time turning floats into text (about half a microsecond a value with repr, as
much as a whole step of three C FMUs costs).

The parent (:class:`CsvStream`) sends blocks of float64 rows through a pipe; the child
(this file run as a script, standard library only) writes each row as ``repr`` of each
value, so the file is byte for byte what the in-process writer gives: in C with the
function repr() itself calls (master/csv_format.c, about twice as fast) when it compiled,
else with repr(). On a run that
fails, the parent still sends what it has and waits for the child, so no row is lost;
if the parent dies, the child writes every block it received and ends at end of file.
Only tables of Real (float64) columns go this way; others stay in process.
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
        from master.compiled import compiled  # not at the top: the child has no master

        formatter = compiled("csv_format")
        self._child = subprocess.Popen(
            [sys.executable, "-I", "-S", __file__, str(path), str(columns),
             str(formatter or "")],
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


def _main(path: str, columns: int, formatter: str = "") -> None:
    """Append each block from stdin to ``path``; with ``formatter`` (master/csv_format.c
    compiled) the text is made in C by the function repr() calls, else with repr()."""
    source = sys.stdin.buffer
    rows = None
    if formatter:
        import ctypes

        rows = ctypes.PyDLL(formatter).csv_rows
        rows.restype = ctypes.c_size_t
        rows.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t, ctypes.c_void_p]
        text = bytearray()
    with open(path, "ab") as out:
        while True:
            head = source.read(HEADER)
            if len(head) < HEADER:
                return
            values = array("d")
            values.frombytes(source.read(8 * int.from_bytes(head, "little")))
            if rows is not None:
                if len(text) < 32 * len(values):
                    text = bytearray(32 * len(values))
                where = (ctypes.c_char * len(text)).from_buffer(text)
                n = rows(values.buffer_info()[0], len(values), columns, where)
                del where
                if n == 0 and values:
                    raise MemoryError("the CSV formatter failed")
                out.write(memoryview(text)[:n])
            else:
                out.write("".join(",".join(map(repr, values[i: i + columns])) + "\n"
                                  for i in range(0, len(values), columns)).encode())
            out.flush()


if __name__ == "__main__":
    _main(sys.argv[1], int(sys.argv[2]), sys.argv[3] if len(sys.argv) > 3 else "")
