"""The dataset loader's fast path: the whole CSV parsed by numpy's C reader in one pass.

The contract's error messages name the row and the column of a bad cell, which the
csv-module path of flexjac.dataset finds, with Python work per cell (slow on large files).
Most files are clean, so this path parses them with ``np.loadtxt``, an order of magnitude
faster (docs/performance.md), and gives up (returns None) on anything it cannot prove it
reads exactly as the slow path does: then the slow path runs and either finds the bad cell
or gives the same arrays.  It gives up on

* quotes, NUL bytes or a lone CR (csv-module semantics that loadtxt does not share),
* a header that is not on line 1 or breaks the contract (the slow path words the error),
* any cell loadtxt cannot read, a row with another number of cells than the header,
* a non-finite value (nan, inf, overflow), a ``split`` label other than train/test,
* a ``sample`` id or ``split`` label as long as its field (it might have been truncated).

loadtxt accepts exactly the numbers the slow path's pattern accepts, plus nan/inf
(checked after) and the same surrounding whitespace (tests/dataset/test_reliability.py).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

_SAMPLE_CHARS = 40  # a longer id takes the slow path
_ASCII_SPACE = (b" ", b"\t", b"\x0b", b"\x0c", b"\x1c", b"\x1d", b"\x1e", b"\x1f")


def read_fast(path: Path, raw: bytes, required: tuple[str, ...], split_values: tuple[str, ...],
              optional: tuple[str, ...] = ()):
    """(values {required column, and each ``optional`` float column present: (N,) float},
    sample (N,) str or None, split (N,) str or None) of the CSV ``path`` whose bytes are
    ``raw``, or None to use the slow path."""
    if b'"' in raw or b"\x00" in raw or (b"\r" in raw and raw.count(b"\r") != raw.count(b"\r\n")):
        return None
    # the slow path strips the cells (str.strip); skip that pass when there is nothing to strip
    strip = np.char.strip if not raw.isascii() or any(c in raw for c in _ASCII_SPACE) else None
    end = raw.find(b"\n")
    if end <= 0:
        return None
    try:
        header = raw[:end].decode("utf-8-sig").rstrip("\r").split(",")
    except UnicodeDecodeError:
        return None
    names = [name.strip() for name in header]
    if len(set(names)) != len(names) or any(name not in names for name in required):
        return None
    fields = []
    for i, name in enumerate(names):
        if name in required or name in optional:
            fields.append((f"c{i}", "f8"))
        elif name == "sample":
            fields.append((f"c{i}", f"U{_SAMPLE_CHARS}"))
        elif name == "split":
            fields.append((f"c{i}", "U8"))
        else:  # ignored column: read (so the cell count is checked) but not kept
            fields.append((f"c{i}", "U1"))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "input contained no data": the slow path words it
            table = np.loadtxt(path, delimiter=",", skiprows=1, dtype=np.dtype(fields),
                               comments=None, quotechar=None, encoding="utf-8-sig", ndmin=1)
    except (ValueError, UnicodeError):
        return None
    if table.shape[0] == 0:
        return None
    values = {}
    for name in (*required, *(o for o in optional if o in names)):
        column = np.ascontiguousarray(table[f"c{names.index(name)}"])
        if not np.isfinite(column).all():
            return None
        values[name] = column
    sample = split = None
    if "sample" in names:
        ids = table[f"c{names.index('sample')}"]
        if np.char.str_len(ids).max() >= _SAMPLE_CHARS:
            return None
        sample = ids if strip is None else strip(ids)  # np.str_ items: str, no copy to objects
    if "split" in names:
        labels = table[f"c{names.index('split')}"]
        if np.char.str_len(labels).max() >= 8:  # might have been truncated
            return None
        labels = labels if strip is None else strip(labels)
        if not np.isin(labels, split_values).all():
            return None
        split = labels
    return values, sample, split
