"""Numbers as results-file text: each finite double as the shortest decimal that reads
back as the same double (orjson's formatter, Ryu's algorithm: the digits repr() gives,
about twenty times faster), non-finite values as Python writes them (``nan``, ``inf``,
``-inf``, which numpy and fmpy read back).

The one difference from repr() is the notation, not the number: orjson writes
``0.00001`` and ``1e-7`` where repr() writes ``1e-05`` and ``1e-07``. Every writer of
results files (master.recorder in process, master.csv_stream's child) uses this module,
so a file is the same bytes whichever wrote it.
"""

from __future__ import annotations

import math

import numpy as np
import orjson

_NUMPY = orjson.OPT_SERIALIZE_NUMPY
_COMMA, _NEWLINE = ord(","), ord("\n")


def cell(value: object) -> str:
    """One value: a float (numpy's too) as described above, an integer (numpy's too) in
    decimal; anything else as repr() writes it (master.recorder writes Strings, Binary
    and Booleans its own way)."""
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return orjson.dumps(value).decode() if math.isfinite(value) else repr(value)
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        return str(int(value))
    return repr(value)


def line(values: list) -> str:
    """One row of Real values (Python floats or ints), comma-separated, no newline."""
    text = orjson.dumps(values, option=_NUMPY)
    if b"null" in text:  # a NaN or an infinity: orjson writes null for those
        return ",".join(map(cell, values))
    return text[1:-1].decode()


def rows_text(rows: np.ndarray) -> bytes | bytearray:
    """Rows of a (n, columns) float64 array as CSV lines, each ending in a newline.

    The values are written as one flat JSON list, "[v,v,...]" (orjson), and every
    ``columns``-th comma becomes the newline that ends a row, in place: the text keeps
    its length, where replacing the "],[" between the rows of a nested list would copy
    it twice over (that took as long as the formatting itself)."""
    rows = np.ascontiguousarray(rows, dtype=np.float64)
    if rows.size == 0:
        return b""
    if not np.isfinite(rows).all():
        return "".join(line(row) + "\n" for row in rows.tolist()).encode()
    text = bytearray(orjson.dumps(rows.reshape(-1), option=_NUMPY))
    characters = np.frombuffer(text, dtype=np.uint8)
    characters[np.flatnonzero(characters == _COMMA)[rows.shape[1] - 1::rows.shape[1]]] = _NEWLINE
    del characters  # the view, before the text is resized
    text[-1] = _NEWLINE  # the closing "]"
    del text[0]  # the opening "[" (O(1) for a bytearray)
    return text
