"""Measurement datasets (docs/dataset-format.md; the contract: shared/spec/dataset.md): load, validate, write.

A dataset is ``NAME.csv`` (one header row, one row per static sample, SI
units, one planar world frame) plus the sidecar ``NAME.json`` next to it.

Error convention: every violation of the contract raises
:class:`DatasetError` (a ``ValueError``) whose message starts with the
offending file and, where it applies, ``row R, column 'NAME'``.  **Row R is
the line number of the CSV file: the header is row 1, the first sample
row 2** (blank lines are skipped but still counted; for a cell quoted over
several lines it is the record's last line).  Errors in the overrides name
the option (``--length``, ``--ei``); errors in the sidecar name its key.

Angles: the contract accepts ``theta_w`` and ``theta_t`` in any 2*pi
branch.  The loaded arrays are unwrapped: ``theta_w`` is shifted by a
multiple of 2*pi to lie within pi of the wrist-to-tip chord angle
``atan2(y_t - y_w, x_t - x_w)``, and ``theta_t`` to lie within pi of that
``theta_w``.  The input files are only read, never modified.

The optional time column ``t`` (s) must be finite and non-decreasing (rows in time
order); it is :attr:`Dataset.t` (None without it).  The optional wrist force/torque columns
``fx_w, fy_w`` (N) and ``mz_w`` (N m) come all three or none (a partial set is refused, naming
the missing column) and must be finite; they are :attr:`Dataset.wrist_wrench` (N, 3) (None
without them), their noise the sidecar's ``noise.force_n`` and ``noise.moment_n_m``.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from flexjac._runtime.noise import PRESETS, TrackerNoise
from flexjac._runtime.outputs import replacing
from flexjac.dataset.common import (
    _COINCIDE_REL,
    SPLIT_VALUES,
    TIME_COLUMN,
    DatasetError,
    Session,
    _cell_value,
    _positive,
    _read_sidecar,
    check_dataset_file,
    column_index,
    labels,
    records,
    refuse_3d_header,
)
from flexjac.dataset.fast import read_fast

REQUIRED_COLUMNS = ("x_w", "y_w", "theta_w", "x_t", "y_t", "theta_t",
                    "x_p", "y_p", "fx_t", "fy_t")
WRENCH_COLUMNS = ("fx_w", "fy_w", "mz_w")  # optional, all three or none: N, N, N m



@dataclass(frozen=True, kw_only=True)
class Dataset(Session):
    """A loaded dataset.  Every array has shape (N,); SI units, world frame.

    Positions in m, angles in rad (unwrapped, see the module docstring),
    tip force (fx_t, fy_t) in N acting on the tip.  ``sample`` holds the
    ids (strings; "0".."N-1" if the file has no ``sample`` column),
    ``split`` the 'train'/'test' labels or None, ``t`` the time column (s,
    non-decreasing) or None, ``wrist_wrench`` (N, 3) the wrist force/torque sensor's
    (fx_w, fy_w, mz_w): the force (N) and the moment about the wrist point (N m) the robot
    applies to the shaft, world frame, or None.
    """

    x_w: np.ndarray
    y_w: np.ndarray
    theta_w: np.ndarray
    x_t: np.ndarray
    y_t: np.ndarray
    theta_t: np.ndarray
    x_p: np.ndarray
    y_p: np.ndarray
    fx_t: np.ndarray
    fy_t: np.ndarray

    def columns(self) -> dict[str, np.ndarray]:
        """The required columns by name (the arrays themselves, not copies)."""
        return {name: getattr(self, name) for name in REQUIRED_COLUMNS}


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angle in [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


def unwrap_angles(x_w, y_w, theta_w, x_t, y_t, theta_t) -> tuple[np.ndarray, np.ndarray]:
    """(theta_w, theta_t) moved by multiples of 2 pi as described in the module docstring."""
    chord = np.arctan2(np.asarray(y_t) - y_w, np.asarray(x_t) - x_w)
    tw = chord + _wrap(np.asarray(theta_w, dtype=float) - chord)
    tt = tw + _wrap(np.asarray(theta_t, dtype=float) - tw)
    return tw, tt


# ------------------------------------------------------------------ sidecar
# Physical bounds beyond the contract's "> 0": outside them L^3, EI / L^3 and the squared
# noise over- or underflow float64 downstream (a length of 1e-300 m divided by zero, 1e300 m
# overflowed), so such a value is refused here, naming its key, rather than as a traceback.

def _parse_slow(path: Path, text: str):
    """(values, sample, split, row numbers) by the csv module, cell by cell: every breach
    of the contract raises a DatasetError naming its row and column."""
    header, header_row, rows = records(path, text)
    where_header = f"{path}: row {header_row}"
    seen = column_index(header, where_header)
    missing = [name for name in REQUIRED_COLUMNS if name not in seen]
    if missing:
        refuse_3d_header(path, header_row, seen)
        names = ", ".join(f"'{m}'" for m in missing)
        raise DatasetError(f"{where_header} (header), column {names}: missing required "
                           f"column{'s' if len(missing) > 1 else ''}")
    if not rows:
        raise DatasetError(f"{path}: no data rows (only the header, row {header_row})")
    values = {name: np.empty(len(rows)) for name in REQUIRED_COLUMNS}
    sample = np.empty(len(rows), dtype=object)
    split = np.empty(len(rows), dtype=object) if "split" in seen else None
    for k, (row_no, record) in enumerate(rows):
        if len(record) > len(header):
            raise DatasetError(f"{path}: row {row_no}, column {len(header) + 1}: the row has "
                               f"{len(record)} cells but the header only {len(header)} "
                               "(a comma inside a value?)")
        if len(record) < len(header):
            raise DatasetError(f"{path}: row {row_no}, column '{header[len(record)]}': missing "
                               f"cell (the row has {len(record)} cells, the header "
                               f"{len(header)})")
        for name in REQUIRED_COLUMNS + tuple(c for c in (TIME_COLUMN, *WRENCH_COLUMNS) if c in seen):
            where = f"{path}: row {row_no}, column '{name}'"
            values.setdefault(name, np.empty(len(rows)))[k] = _cell_value(record[seen[name]], where)
        sample[k], label = labels(record, seen, k, f"{path}: row {row_no}")
        if split is not None:
            split[k] = label
    return values, sample, split, np.array([row_no for row_no, _ in rows])


def load_dataset(csv_path: str | Path, *, length: float | None = None,
                 ei: float | None = None) -> Dataset:
    """Load and validate ``NAME.csv`` with its sidecar ``NAME.json``.

    ``length`` [m] and ``ei`` [N m^2] (the CLI's ``--length``, ``--ei``)
    override the sidecar; a missing sidecar is an error unless both are
    given.  Unknown columns and sidecar keys are ignored.  Raises
    :class:`DatasetError` on any breach of the contract.  A clean file is parsed
    by numpy in one pass (flexjac.dataset.fast); any doubt
    sends it through the csv module, which finds and names the bad cell.
    """
    path = Path(csv_path)
    check_dataset_file(path)
    raw = path.read_bytes()

    def text() -> str:  # read again: the bytes are not kept while the arrays are built
        try:
            return path.read_bytes().decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise DatasetError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None

    if not raw.isascii():
        try:  # the contract's message for a file that is not UTF-8, before anything else
            raw.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise DatasetError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    fast = read_fast(path, raw, REQUIRED_COLUMNS, SPLIT_VALUES,
                     optional=(TIME_COLUMN, *WRENCH_COLUMNS))
    del raw
    if fast is None:
        values, sample, split, row_numbers = _parse_slow(path, text())
    else:
        (values, sample, split), row_numbers = fast, None
        if sample is None:
            sample = np.arange(len(values["x_w"])).astype(str)
    length_m, ei_n_m2, noise, description, tracker = _read_sidecar(path, length, ei)
    t = values.pop(TIME_COLUMN, None)
    wrench = [values.pop(c) for c in WRENCH_COLUMNS if c in values]
    if 0 < len(wrench) < len(WRENCH_COLUMNS):
        gone = [f"'{c}'" for c in WRENCH_COLUMNS if c not in _header(path, text())]
        raise DatasetError(f"{path}: row 1 (header), column {', '.join(gone)}: missing: the wrist "
                           "force/torque columns fx_w, fy_w, mz_w come all three or none")
    if t is not None and np.any(np.diff(t) < 0):
        back = int(np.flatnonzero(np.diff(t) < 0)[0]) + 1
        row = (_parse_slow(path, text())[3] if row_numbers is None else row_numbers)[back]
        raise DatasetError(f"{path}: row {row}, column 't': time goes backwards ({t[back]!r} s "
                           f"after {t[back - 1]!r} s); rows must be in time order")
    chord = np.hypot(values["x_t"] - values["x_w"], values["y_t"] - values["y_w"])
    bad = np.flatnonzero(chord <= _COINCIDE_REL * length_m)
    if bad.size:
        if row_numbers is None:  # the fast path does not keep line numbers
            row_numbers = _parse_slow(path, text())[3]
        raise DatasetError(f"{path}: row {row_numbers[bad[0]]}, columns 'x_w', 'y_w', 'x_t', "
                           f"'y_t': wrist and tip coincide ({bad.size} such row(s))")
    values["theta_w"], values["theta_t"] = unwrap_angles(
        values["x_w"], values["y_w"], values["theta_w"],
        values["x_t"], values["y_t"], values["theta_t"])
    return Dataset(**values, sample=sample, split=split, length_m=length_m,
                   ei_n_m2=ei_n_m2, noise=noise, description=description, path=path, t=t,
                   wrist_wrench=np.column_stack(wrench) if wrench else None, tracker_noise=tracker)


def _header(path: Path, text: str) -> list[str]:
    """The header's column names (the first non-blank record)."""
    for record in csv.reader(io.StringIO(text, newline="")):
        if record and not (len(record) == 1 and not record[0].strip()):
            return [name.strip() for name in record]
    return []


# ------------------------------------------------------------------ writing
def write_dataset(data: Dataset | Mapping[str, np.ndarray], csv_path: str | Path, *,
                  length_m: float | None = None, ei_n_m2: float | None = None,
                  noise: Mapping[str, float] | TrackerNoise | None = None,
                  description: str | None = None,
                  split: np.ndarray | None = None, sample: np.ndarray | None = None,
                  overwrite: bool = False) -> tuple[Path, Path]:
    """Write ``NAME.csv`` and its sidecar ``NAME.json`` by the contract.

    ``data`` is a :class:`Dataset` or a mapping with the required columns
    (arrays of shape (N,), SI units); keyword arguments override the
    Dataset's metadata (``length_m`` and ``ei_n_m2`` are required for a
    mapping).  ``noise``: the sidecar's numbers, or a flexjac.TrackerNoise (written as its
    preset's name and numbers; a Dataset's own ``tracker_noise`` is written so too).
    Only the contract's columns are written (``sample`` first, the time
    ``t`` if the data has it, ``split`` last if given); floats round-trip exactly.  Refuses to
    replace an existing CSV or sidecar unless ``overwrite=True``.  Returns
    (csv_path, json_path).
    """
    csv_path = Path(csv_path)
    json_path = csv_path.with_suffix(".json")
    if isinstance(data, Dataset):
        columns = data.columns()
        length_m = data.length_m if length_m is None else length_m
        ei_n_m2 = data.ei_n_m2 if ei_n_m2 is None else ei_n_m2
        if noise is None:
            noise = data.noise
            tn = data.tracker_noise
            if tn is not None and tn.name in PRESETS and PRESETS[tn.name] == tn:
                noise = {**(noise or {}), "preset": tn.name}  # its numbers are in data.noise
        description = data.description if description is None else description
        split = data.split if split is None else split
        sample = data.sample if sample is None else sample
    else:
        missing = [name for name in REQUIRED_COLUMNS if name not in data]
        if missing:
            raise DatasetError(f"{csv_path}: missing required column(s) {', '.join(missing)}")
        columns = {name: data[name] for name in REQUIRED_COLUMNS}
    times = data.t if isinstance(data, Dataset) else data.get(TIME_COLUMN)
    if times is not None:
        columns[TIME_COLUMN] = times
    if isinstance(data, Dataset) and data.wrist_wrench is not None:
        columns.update(zip(WRENCH_COLUMNS, np.asarray(data.wrist_wrench, float).T))
    elif not isinstance(data, Dataset) and all(c in data for c in WRENCH_COLUMNS):
        columns.update((c, data[c]) for c in WRENCH_COLUMNS)
    if length_m is None or ei_n_m2 is None:
        raise DatasetError(f"{json_path}: length_m and ei_n_m2 are required")
    length_m = _positive(length_m, f"{json_path}: key 'length_m'", "m")
    ei_n_m2 = _positive(ei_n_m2, f"{json_path}: key 'ei_n_m2'", "N m^2")
    arrays = {name: np.asarray(col, dtype=float).reshape(-1) for name, col in columns.items()}
    n = len(arrays["x_w"])
    for name, arr in arrays.items():
        if len(arr) != n or n == 0:
            raise DatasetError(f"{csv_path}: column '{name}' must have N >= 1 values "
                               f"like x_w ({n}), got {len(arr)}")
        if not np.all(np.isfinite(arr)):
            row = int(np.flatnonzero(~np.isfinite(arr))[0]) + 2
            raise DatasetError(f"{csv_path}: row {row}, column '{name}': not a finite number")
    if split is not None:
        split = np.asarray(split, dtype=object)
        if len(split) != n or not all(label in SPLIT_VALUES for label in split):
            raise DatasetError(f"{csv_path}: column 'split' must hold N 'train'/'test' labels")
    sample = [str(i) for i in range(n)] if sample is None else [str(s) for s in sample]
    if not overwrite:
        for target in (csv_path, json_path):
            if os.path.lexists(target):  # a dangling link too: never written through
                raise DatasetError(f"{target}: exists; refusing to overwrite it")
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    written = [c for c in (*REQUIRED_COLUMNS, TIME_COLUMN, *WRENCH_COLUMNS) if c in arrays]
    header = ["sample", *written] + (["split"] if split is not None else [])
    with replacing(csv_path, "w", overwrite=overwrite, newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(header)
        for i in range(n):
            row = [sample[i], *(repr(float(arrays[c][i])) for c in written)]
            writer.writerow(row + ([split[i]] if split is not None else []))
    meta: dict = {"length_m": length_m, "ei_n_m2": ei_n_m2}
    if isinstance(noise, TrackerNoise):  # its preset's name and numbers (TrackerNoise.to_sidecar)
        meta["noise"] = noise.to_sidecar()
    elif noise is not None:
        meta["noise"] = {k: v if k in ("preset", "covariance") else float(v) for k, v in noise.items()}
    meta["description"] = description or ""
    with replacing(json_path, "w", overwrite=overwrite, encoding="utf-8") as handle:
        json.dump(meta, handle, indent=2)
        handle.write("\n")
    return csv_path, json_path


__all__ = ["REQUIRED_COLUMNS", "WRENCH_COLUMNS", "Dataset", "DatasetError", "load_dataset", "unwrap_angles",
           "write_dataset"]
