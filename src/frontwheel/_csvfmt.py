"""The CSV text of a block of states, as ``frontwheel sweep`` and ``frontwheel loads`` write it.

:func:`format_rows` writes one row per state from a block of columns, the same text, byte for byte, as
``csv.writer`` with its default dialect (',' between cells, rows ending in ``\\r\\n``, a text cell
quoted as it quotes it: where it holds ',', '"', ``\\r`` or ``\\n``) given each row's cells as:

* ``"g"``, a number (float64; the column's factor to the CSV's unit already applied): ten significant
  digits, ``'%.10g' % (v + 0.0)`` (a negative zero written as 0), and empty where v is NaN or infinite;
* ``"d"``, an integer (int or bool): in decimal (``ok`` 0/1, ``rank``);
* ``"s"``, text: a ``str`` for every row of the block (``side``), or one ``str`` a row (``reason``).

The compiled formatter (``frontwheel._csv``, C) computes the ten digits exactly in integer arithmetic
wherever they fit in 128 bits (1e-18 <= |v| < 2**64), and elsewhere with the C library's ``snprintf``
(correctly rounded in glibc; the tests check it); text cells are quoted here, by the csv module itself,
once for each distinct text of a column.  It runs without the GIL, on two threads for a block of PARALLEL_MIN rows or more.
:func:`format_rows_python` is the same text written by the csv module row by row: used where the
extension is not built, and the reference the tests hold the compiled one to.
"""
from __future__ import annotations

import csv
import io
import os

import numpy as np

try:
    from frontwheel import _csv
except ImportError:  # a build without the extension: the same text, from Python
    _csv = None

KINDS = ("g", "d", "s")
# rows from which a block is split between two threads (a second thread's start and join: some 20 us; 4096 rows
# of a sweep: a few ms)
PARALLEL_MIN = 4096
_INT64_MAX = np.iinfo(np.int64).max


def format_rows(columns, kinds, *, threads: int | None = None) -> str:
    """The CSV rows of a block: ``columns[c]`` the values of column c for the block's n states (a 1-d
    array or sequence of n values; for ``kinds[c] == "s"`` also a single ``str`` for every row), of kind
    ``kinds[c]`` (``"g"``, ``"d"`` or ``"s"``: see the module).  Returns the n rows as one ``str``, each
    ending in ``\\r\\n`` (the header is the caller's).  threads: how many threads may format the block
    (at most 2 are used; default: 2 where the block has PARALLEL_MIN rows or more and the machine more
    than one core); the text is the same whatever the number."""
    kinds = _check_kinds(columns, kinds)
    if _csv is None:
        return format_rows_python(columns, kinds)
    prepared = [_prepare(col, kind, c) for c, (col, kind) in enumerate(zip(columns, kinds))]
    n = _rows(prepared, kinds)
    if threads is None:
        threads = 2 if n >= PARALLEL_MIN and (os.cpu_count() or 1) > 1 else 1
    elif not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"threads: a whole number, at least 1, not {threads!r}")
    return _csv.format_rows("".join(kinds), prepared, threads=min(int(threads), 2))


def format_rows_python(columns, kinds) -> str:
    """The same text as :func:`format_rows`, by the csv module, row by row (the fallback, and the
    reference; `make bench` times both)."""
    kinds = _check_kinds(columns, kinds)
    cells, n = [], None
    for c, (col, kind) in enumerate(zip(columns, kinds)):
        if kind == "s" and isinstance(col, str):
            cells.append(None)
            continue
        if kind == "g":
            values = [_cell(v) for v in _floats(col, c)]
        elif kind == "d":
            values = _integers(col, c).tolist()
        else:
            values = _texts(col, c)[0]
        if n is not None and len(values) != n:
            raise ValueError(f"column {c} has {len(values)} rows, an earlier one {n}")
        n = len(values)
        cells.append(values)
    if n is None:
        raise ValueError("no column gives the number of rows: a text for every row needs a column beside it")
    cells = [[col] * n if got is None else got for col, got in zip(columns, cells)]
    out = io.StringIO()
    csv.writer(out).writerows(zip(*cells))
    return out.getvalue()


def _cell(v) -> str:
    """A number as a CSV cell: ten significant digits, empty where it is not finite, a negative zero as 0."""
    return "" if not np.isfinite(v) else f"{v + 0.0:.10g}"


def _check_kinds(columns, kinds):
    kinds = list(kinds)
    if len(kinds) != len(columns) or not kinds:
        raise ValueError(f"{len(columns)} columns and {len(kinds)} kinds: one kind a column, at least one column")
    for c, kind in enumerate(kinds):
        if kind not in KINDS:
            raise ValueError(f"kind {kind!r} of column {c}: expected one of {', '.join(KINDS)}")
    return kinds


def _floats(col, c) -> np.ndarray:
    a = np.asarray(col)
    if a.ndim != 1 or a.dtype.kind not in "biuf":
        raise TypeError(f"column {c}: expected a 1-d array of numbers, got {a.dtype} of shape {a.shape}")
    return np.ascontiguousarray(a, dtype=np.float64)


def _integers(col, c) -> np.ndarray:
    a = np.asarray(col)
    if a.ndim != 1 or a.dtype.kind not in "biu":
        raise TypeError(f"column {c}: expected a 1-d array of integers, got {a.dtype} of shape {a.shape}")
    if a.dtype == np.uint64 and a.size and a.max() > _INT64_MAX:
        raise OverflowError(f"column {c}: an integer beyond int64")
    return np.ascontiguousarray(a, dtype=np.int64)


def _texts(col, c) -> tuple[list, dict]:
    """The texts of a column, and its distinct texts (in order of appearance) to their first index."""
    if isinstance(col, np.ndarray) and col.ndim != 1:
        raise TypeError(f"column {c}: expected a 1-d sequence of str, got shape {col.shape}")
    values = list(col)
    index = dict.fromkeys(values)
    for k, text in enumerate(index):
        if not isinstance(text, str):
            raise TypeError(f"column {c}: expected str, got {type(text).__name__}")
        index[text] = k
    return values, index


def _prepare(col, kind, c):
    """A column as frontwheel._csv takes it: float64 or int64 arrays; text as (codes or None, quoted cells)."""
    if kind == "g":
        return _floats(col, c)
    if kind == "d":
        return _integers(col, c)
    if isinstance(col, str):
        return None, _quoted([col])
    if isinstance(col, np.ndarray) and col.ndim != 1:
        raise TypeError(f"column {c}: expected a 1-d sequence of str, got shape {col.shape}")
    try:
        codes, distinct = _csv.text_codes(col)
    except TypeError as exc:
        raise TypeError(f"column {c}: {exc}") from None
    return np.frombuffer(codes, dtype=np.int64), _quoted(distinct)


def _rows(prepared, kinds) -> int:
    sizes = {len(p) if kind != "s" else len(p[0]) for p, kind in zip(prepared, kinds)
             if kind != "s" or p[0] is not None}
    if not sizes:
        raise ValueError("no column gives the number of rows: a text for every row needs a column beside it")
    if len(sizes) > 1:
        raise ValueError(f"the columns have different numbers of rows: {sorted(sizes)}")
    return sizes.pop()


def _quoted(texts) -> list[bytes]:
    """Each text as csv.writer writes it as a cell of a row of several, UTF-8."""
    out, cells = io.StringIO(), []
    w = csv.writer(out)
    for text in texts:
        out.seek(0)
        out.truncate()
        w.writerow(("", text))  # (beside another cell: a row of one empty cell alone is written '""')
        cells.append(out.getvalue()[1:-2].encode("utf-8"))
    return cells
