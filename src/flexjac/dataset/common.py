"""What the planar and 3-D dataset readers share: the error type, the sidecar, the cell
reader, the bounds of the sidecar's numbers, and the cue that a file is a 3-D session."""

from __future__ import annotations

import csv
import errno
import io
import json
import math
import os
import re
import stat
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Self

import numpy as np

from flexjac._runtime.noise import PRESETS, TrackerNoise

SPLIT_VALUES = ("train", "test")
TIME_COLUMN = "t"  # optional, s, non-decreasing
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
_COINCIDE_REL = 1e-9  # wrist and tip coincide if closer than this times L


class DatasetError(ValueError):
    """A dataset that breaks the contract; the message names file, row, column."""



@dataclass(frozen=True, kw_only=True)
class Session:
    """What every loaded session has, planar or 3-D: ``sample`` (N,) the ids (str), ``split``
    (N,) 'train'/'test' labels or None, the sidecar's ``length_m`` (m), ``ei_n_m2`` (N m^2),
    ``noise`` and ``description``, the ``path`` read, ``t`` (N,) the time column (s,
    non-decreasing) or None, and the wrist force/torque sensor's ``wrist_wrench`` or None.
    ``tracker_noise``: the sidecar's noise as a flexjac.TrackerNoise (its ``preset`` and its
    numbers over the preset's; None where it declares no tracker noise), the ``noise=`` the
    pipelines take, so that a tool and a caller use the same one."""

    sample: np.ndarray
    split: np.ndarray | None
    length_m: float
    ei_n_m2: float
    noise: dict[str, float] | None = None
    description: str = ""
    path: Path | None = None
    t: np.ndarray | None = None
    wrist_wrench: np.ndarray | None = None
    tracker_noise: TrackerNoise | None = None

    def __len__(self) -> int:
        return len(self.sample)

    @property
    def n_samples(self) -> int:
        """Number of samples N."""
        return len(self.sample)

    def subset(self, indices: np.ndarray) -> Self:
        """The samples at ``indices`` (same metadata): every per-sample array indexed."""
        idx = np.asarray(indices, dtype=np.intp)
        n = len(self)
        rows = {f.name: value[idx] for f in fields(self)
                if isinstance(value := getattr(self, f.name), np.ndarray) and value.shape[:1] == (n,)}
        return replace(self, **rows)

    def split_indices(self, seed: int = 0,
                      test_fraction: float = 0.3) -> tuple[np.ndarray, np.ndarray]:
        """(train_idx, test_idx), sorted integer arrays.

        The file's ``split`` column if present (either part may then be
        empty), else a reproducible random split: round(test_fraction * N)
        test samples (at least 1 and at most N - 1 when N >= 2) drawn with
        ``numpy.random.default_rng(seed)``.
        """
        n = self.n_samples
        if self.split is not None:
            return (np.flatnonzero(self.split == "train"), np.flatnonzero(self.split == "test"))
        if not 0.0 <= test_fraction < 1.0:
            raise ValueError(f"test_fraction must be in [0, 1), got {test_fraction}")
        n_test = int(round(test_fraction * n))
        if n >= 2:
            n_test = min(max(n_test, 1), n - 1)
        else:
            n_test = 0
        order = np.random.default_rng(seed).permutation(n)
        return np.sort(order[n_test:]), np.sort(order[:n_test])


LENGTH_BOUNDS_M = (1e-6, 1e3)
EI_BOUNDS_N_M2 = (1e-15, 1e12)
NOISE_MIN = 1e-12  # a noise std below this (but > 0) is 0 for float64 covariances
#: The sidecar's noise keys: (unit, the largest std accepted; None: the shaft length).  A std
#: beyond these is a unit mistake (mm for m, degrees for rad), not a sensor.
NOISE_KEYS = {"position_m": ("m", None), "angle_rad": ("rad", math.pi),
              "orientation_rad": ("rad", math.pi), "force_n": ("N", 1e6), "moment_n_m": ("N m", 1e6)}


def noise_problem(key: str, value: float, length_m: float) -> str | None:
    """Why the sidecar's ``noise.KEY`` = ``value`` is refused (a shaft ``length_m`` m long),
    or None if it is accepted: it must be 0 (unknown) or in [NOISE_MIN, top] (NOISE_KEYS).
    flexjac_truth.config mirrors this for simulate-dataset (it imports no flexjac)."""
    unit, top = NOISE_KEYS[key]
    top = length_m if top is None else top
    if value == 0 or NOISE_MIN <= value <= top:
        return None
    return (f"must be 0 (unknown) or in [{NOISE_MIN:g}, {top:.6g}] {unit} "
            "(at most the shaft length / pi / 1e6)")


def check_dataset_file(path: Path) -> None:
    """Raise DatasetError unless ``path`` is a regular file that can be read: a missing file,
    a symbolic link that loops or dangles, a folder, a FIFO or a device (which a read would
    wait on, or never finish) are each named."""
    try:
        st = os.stat(path)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise DatasetError(f"{path}: a symbolic link that loops (it never reaches a "
                               "file)") from None
        if os.path.islink(path):
            raise DatasetError(f"{path}: a symbolic link to a missing file "
                               f"({os.readlink(path)})") from None
        if exc.errno == errno.ENOENT:
            raise DatasetError(f"{path}: no such dataset file") from None
        raise DatasetError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if stat.S_ISDIR(st.st_mode):
        raise DatasetError(f"{path}: is a folder, not a dataset file")
    if not stat.S_ISREG(st.st_mode):
        raise DatasetError(f"{path}: not a regular file (a FIFO, socket or device); give "
                           "the dataset's CSV file")


def _finite_float(value, where: str, unit: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DatasetError(f"{where} must be a number ({unit}), got {value!r:.80}")
    try:
        number = float(value)
    except OverflowError:  # a JSON integer of hundreds of digits
        raise DatasetError(f"{where} must be a finite number ({unit}), got an integer of "
                           f"{len(str(abs(value)))} digits") from None
    if not math.isfinite(number):
        raise DatasetError(f"{where} must be a finite number ({unit}), got {value!r}")
    return number


def _positive(value, where: str, unit: str, bounds: tuple[float, float] | None = None) -> float:
    number = _finite_float(value, where, unit)
    if number <= 0:
        raise DatasetError(f"{where} must be a finite number > 0 ({unit}), got {value!r}")
    if bounds is not None and not bounds[0] <= number <= bounds[1]:
        raise DatasetError(f"{where} must lie in [{bounds[0]:g}, {bounds[1]:g}] {unit}, "
                           f"got {value!r}")
    return number


def _read_sidecar(csv_path: Path, length, ei):
    """(length_m, ei_n_m2, noise, description, tracker_noise) from NAME.json and the
    overrides.  A ``noise.preset`` (flexjac.TrackerNoise's presets) gives ``position_m``,
    ``angle_rad`` and ``orientation_rad`` where the sidecar does not give its own."""
    json_path = csv_path.with_suffix(".json")
    if length is not None:
        length = _positive(length, f"{csv_path}: --length", "m", LENGTH_BOUNDS_M)
    if ei is not None:
        ei = _positive(ei, f"{csv_path}: --ei", "N m^2", EI_BOUNDS_N_M2)
    if not os.path.lexists(json_path) or os.path.isdir(json_path):
        if length is not None and ei is not None:
            return length, ei, None, "", None
        raise DatasetError(f"{json_path}: sidecar not found (it must sit next to {csv_path.name}"
                           "; or give both --length and --ei)")
    check_dataset_file(json_path)
    try:
        meta = json.loads(json_path.read_bytes().decode("utf-8-sig"))
    except UnicodeDecodeError as exc:
        raise DatasetError(f"{json_path}: not UTF-8 text ({exc.reason})") from None
    except json.JSONDecodeError as exc:
        raise DatasetError(f"{json_path}: malformed JSON at line {exc.lineno}, "
                           f"column {exc.colno}: {exc.msg}") from None
    except RecursionError:  # deeply nested (even unknown) keys
        raise DatasetError(f"{json_path}: JSON nested too deeply to read") from None
    except ValueError as exc:  # an integer beyond Python's 4300-digit conversion limit
        raise DatasetError(f"{json_path}: unreadable JSON number ({exc})") from None
    if not isinstance(meta, dict):
        raise DatasetError(f"{json_path}: must hold a JSON object, got {type(meta).__name__}")
    for key, override in (("length_m", length), ("ei_n_m2", ei)):
        if override is None and key not in meta:
            raise DatasetError(f"{json_path}: missing required key '{key}'")
    length = length if length is not None else _positive(
        meta["length_m"], f"{json_path}: key 'length_m'", "m", LENGTH_BOUNDS_M)
    ei = ei if ei is not None else _positive(
        meta["ei_n_m2"], f"{json_path}: key 'ei_n_m2'", "N m^2", EI_BOUNDS_N_M2)
    noise = meta.get("noise")
    if noise is not None:
        if not isinstance(noise, dict):
            raise DatasetError(f"{json_path}: key 'noise' must be an object, got {noise!r}")
        parsed = {}
        for key, (unit, _) in NOISE_KEYS.items():
            if key in noise:
                where = f"{json_path}: key 'noise.{key}'"
                value = _finite_float(noise[key], where, unit)
                problem = noise_problem(key, value, length)
                if problem is not None:
                    raise DatasetError(f"{where} {problem}, got {noise[key]!r}")
                parsed[key] = value
        tracker = _tracker_noise(noise, parsed, json_path)
        noise = parsed
    else:
        tracker = None
    description = meta.get("description")
    return length, ei, noise, "" if description is None else str(description), tracker


def _tracker_noise(noise: dict, parsed: dict, json_path: Path) -> TrackerNoise | None:
    """The TrackerNoise of the sidecar's ``noise`` object; ``parsed`` (its numbers) gets the
    preset's where the sidecar gives none, so the tools that read the numbers (diagnose) see
    the preset too."""
    preset = noise.get("preset")
    if preset is not None:
        if preset not in PRESETS:
            raise DatasetError(f"{json_path}: key 'noise.preset' must be one of "
                               f"{', '.join(sorted(PRESETS))}, got {preset!r}")
        own = PRESETS[preset].to_sidecar()
        for key in ("position_m", "angle_rad", "orientation_rad"):
            parsed.setdefault(key, own[key])
    given = {k: parsed[k] for k in ("position_m", "angle_rad", "orientation_rad") if k in parsed}
    try:
        return TrackerNoise.from_sidecar({**given, **({"preset": preset} if preset else {}),
                                          **({"covariance": noise["covariance"]}
                                             if "covariance" in noise else {})})
    except ValueError as exc:
        raise DatasetError(f"{json_path}: key 'noise': {exc}") from None


# ------------------------------------------------------------------ CSV
def records(path: Path, text: str) -> tuple[list[str], int, list[tuple[int, list[str]]]]:
    """(header, its row, [(row, cells)]) of a CSV text, blank lines skipped (row numbers are
    the file's lines)."""
    reader = csv.reader(io.StringIO(text, newline=""))
    header, header_row, rows = None, 0, []
    try:
        for record in reader:
            if not record or (len(record) == 1 and not record[0].strip()):
                continue
            if header is None:
                header, header_row = [name.strip() for name in record], reader.line_num
            else:
                rows.append((reader.line_num, record))
    except csv.Error as exc:
        raise DatasetError(f"{path}: row {reader.line_num}: malformed CSV ({exc})") from None
    if header is None:
        raise DatasetError(f"{path}: empty file (no header row, no data rows)")
    return header, header_row, rows


def column_index(header: list[str], where_header: str) -> dict[str, int]:
    """Each column name's index; a name given twice is a DatasetError at ``where_header``."""
    seen: dict[str, int] = {}
    for i, name in enumerate(header):
        if name in seen:
            raise DatasetError(f"{where_header}, column '{name}': duplicated column name "
                               f"(columns {seen[name] + 1} and {i + 1})")
        seen[name] = i
    return seen


def labels(record: list[str], seen: dict[str, int], k: int, where: str) -> tuple[str, str | None]:
    """The row's sample id ("k" without a ``sample`` column) and its split label (None without
    a ``split`` column; anything but train/test is a DatasetError at ``where``)."""
    sample = record[seen["sample"]].strip() if "sample" in seen else str(k)
    if "split" not in seen:
        return sample, None
    label = record[seen["split"]].strip()
    if label not in SPLIT_VALUES:
        raise DatasetError(f"{where}, column 'split': must be 'train' or 'test', got {label!r}")
    return sample, label


def _cell_value(cell: str, where: str) -> float:
    text = cell.strip()
    if not text:
        raise DatasetError(f"{where}: empty cell")
    if not _NUMBER.fullmatch(text):
        lowered = text.lower().lstrip("+-")
        if lowered == "nan":
            raise DatasetError(f"{where}: nan is not a finite number")
        if lowered in ("inf", "infinity"):
            raise DatasetError(f"{where}: {text} is not a finite number")
        raise DatasetError(f"{where}: not a number: {text!r}")
    value = float(text)
    if not math.isfinite(value):
        raise DatasetError(f"{where}: {text} overflows (not a finite number)")
    return value


# columns only a 3-D session has (the planar loader's cue to refuse the file)
THREE_D_MARKERS = ("z_w", "qw_w", "z_t", "qw_t")


def is_3d_header(names) -> bool:
    """True if the column names are a 3-D session's (the contract's 3-D pose columns)."""
    return all(name in names for name in THREE_D_MARKERS)


def refuse_3d_header(path: Path, header_row: int, names) -> None:
    """Raise DatasetError if ``names`` (a planar load's header) is a 3-D session's."""
    if is_3d_header(names):
        raise DatasetError(
            f"{path}: row {header_row} (header): a 3-D session (columns z_w, qx_w..qw_w, z_t, "
            "qx_t..qw_t): 3-D sessions are not diagnosed yet; flexjac diagnose and the planar "
            "loader read planar sessions (x_w, y_w, theta_w, ...) only "
            "(flexjac.dataset.threed.load_dataset_3d reads this file)")
