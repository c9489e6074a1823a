"""3-D measurement datasets (the contract's "3-D sessions", shared/spec/dataset.md): load, validate.

A 3-D dataset is the planar contract's ``NAME.csv`` + ``NAME.json`` with 6-DoF poses:
wrist and tip positions ``x_w, y_w, z_w``, ``x_t, y_t, z_t`` (m); orientations as unit
quaternions, scalar last (scipy's ``Rotation.as_quat`` order, and ROS's),
``qx_w, qy_w, qz_w, qw_w`` and ``qx_t, qy_t, qz_t, qw_t``, each the rotation from the
sensor's frame to the world frame, the sensor's +z along the shaft tangent from the wrist
toward the tip; the port ``x_p, y_p, z_p`` (m); the tip force ``fx_t, fy_t, fz_t`` (N).
Optional: ``sample``, ``split`` (train/test), ``t`` (s, non-decreasing) and the wrist
force/torque sensor's ``fx_w, fy_w, fz_w, mx_w, my_w, mz_w`` (all six or none).

Errors follow flexjac.dataset's convention (the same :class:`~flexjac.dataset.DatasetError`,
the file, ``row R`` = the CSV line number, header = row 1, and the column): a missing required
column, an empty / NaN / inf / non-numeric cell, a quaternion whose norm is not 1 within
QUATERNION_NORM_TOL (1e-3, the pipeline's: 4-decimal and float32 output pass), wrist and tip
that coincide, time going backwards.  The sidecar is read exactly as for planar datasets.
The quaternions are returned as recorded (not renormalised, not sign-canonicalised): the
pipeline divides each by its norm.

The planar loader (:func:`flexjac.dataset.load_dataset`) refuses a 3-D file with a message
saying so (:func:`refuse_3d_header`): ``flexjac diagnose`` is planar.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from flexjac._runtime import artifact as _artifact
from flexjac.dataset.common import (
    _COINCIDE_REL,
    TIME_COLUMN,
    DatasetError,
    Session,
    _cell_value,
    _read_sidecar,
    check_dataset_file,
    column_index,
    is_3d_header,
    labels,
    records,
    refuse_3d_header,
)

POSITION_COLUMNS = {"wrist": ("x_w", "y_w", "z_w"), "tip": ("x_t", "y_t", "z_t"),
                    "port": ("x_p", "y_p", "z_p")}
QUATERNION_COLUMNS = {"wrist": ("qx_w", "qy_w", "qz_w", "qw_w"),
                      "tip": ("qx_t", "qy_t", "qz_t", "qw_t")}
FORCE_COLUMNS = ("fx_t", "fy_t", "fz_t")
REQUIRED_COLUMNS_3D = (*POSITION_COLUMNS["wrist"], *QUATERNION_COLUMNS["wrist"],
                       *POSITION_COLUMNS["tip"], *QUATERNION_COLUMNS["tip"],
                       *POSITION_COLUMNS["port"], *FORCE_COLUMNS)
WRENCH_COLUMNS_3D = ("fx_w", "fy_w", "fz_w", "mx_w", "my_w", "mz_w")
#: A quaternion whose norm is not 1 within this is an error: the 3-D pipeline's gate, read from
#: its generated decisions (derive/threed/decisions.py), so the file and the call agree.
QUATERNION_NORM_TOL = float(_artifact.load(_artifact.shipped("threed")).decide.QUATERNION_NORM_TOL)


@dataclass(frozen=True, kw_only=True)
class Dataset3D(Session):
    """A loaded 3-D dataset; SI units, world frame, N samples.

    ``wrist_pose``, ``tip_pose`` (N, 7): position (m) then the unit quaternion (x, y, z, w),
    sensor to world, sensor +z along the shaft tangent from wrist toward tip.  ``port`` (N, 3)
    m, ``tip_force`` (N, 3) N on the tip.  ``sample`` (N,) ids (str), ``split`` (N,)
    'train'/'test' or None, ``t`` (N,) s or None, ``wrist_wrench`` (N, 6) (fx_w, fy_w, fz_w N,
    mx_w, my_w, mz_w N m: what the robot applies to the shaft at the wrist point) or None.
    """

    wrist_pose: np.ndarray
    tip_pose: np.ndarray
    port: np.ndarray
    tip_force: np.ndarray


def load_dataset_3d(csv_path: str | Path, *, length: float | None = None,
                    ei: float | None = None) -> Dataset3D:
    """Load and validate a 3-D ``NAME.csv`` with its sidecar ``NAME.json``.

    ``length`` [m], ``ei`` [N m^2] override the sidecar (as the planar loader).  Raises
    :class:`~flexjac.dataset.DatasetError` naming file, row and column on any breach.
    """
    path = Path(csv_path)
    check_dataset_file(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise DatasetError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    header, header_row, rows = records(path, text)
    where_header = f"{path}: row {header_row} (header)"
    seen = column_index(header, where_header)
    missing = [name for name in REQUIRED_COLUMNS_3D if name not in seen]
    if missing:
        hint = (" (this looks like a planar session: use flexjac.dataset.load_dataset)"
                if "theta_w" in seen else "")
        raise DatasetError(f"{where_header}, column {', '.join(repr(m) for m in missing)}: "
                           f"missing required column{'s' if len(missing) > 1 else ''}{hint}")
    wrench_present = [c for c in WRENCH_COLUMNS_3D if c in seen]
    if 0 < len(wrench_present) < len(WRENCH_COLUMNS_3D):
        gone = ", ".join(repr(c) for c in WRENCH_COLUMNS_3D if c not in seen)
        raise DatasetError(f"{where_header}, column {gone}: missing: the wrist force/torque "
                           "columns fx_w, fy_w, fz_w, mx_w, my_w, mz_w come all six or none")
    if not rows:
        raise DatasetError(f"{path}: no data rows (only the header, row {header_row})")
    numeric = (*REQUIRED_COLUMNS_3D, *((TIME_COLUMN,) if TIME_COLUMN in seen else ()),
               *wrench_present)
    values = {name: np.empty(len(rows)) for name in numeric}
    sample = np.empty(len(rows), dtype=object)
    split = np.empty(len(rows), dtype=object) if "split" in seen else None
    row_numbers = np.array([row_no for row_no, _ in rows])
    for k, (row_no, record) in enumerate(rows):
        if len(record) != len(header):
            raise DatasetError(f"{path}: row {row_no}: the row has {len(record)} cells, the "
                               f"header {len(header)}")
        for name in numeric:
            values[name][k] = _cell_value(record[seen[name]], f"{path}: row {row_no}, column '{name}'")
        sample[k], label = labels(record, seen, k, f"{path}: row {row_no}")
        if split is not None:
            split[k] = label
    for end, cols in QUATERNION_COLUMNS.items():
        norm = np.sqrt(sum(values[c] ** 2 for c in cols))
        bad = np.flatnonzero(np.abs(norm - 1.0) > QUATERNION_NORM_TOL)
        if bad.size:
            i = bad[0]
            raise DatasetError(
                f"{path}: row {row_numbers[i]}, columns {', '.join(repr(c) for c in cols)}: the "
                f"{end} quaternion has norm {norm[i]:.9g}, not 1 within {QUATERNION_NORM_TOL:g} "
                f"({bad.size} such row(s))")
    length_m, ei_n_m2, noise, description, tracker = _read_sidecar(path, length, ei)

    def stack(cols):
        return np.column_stack([values[c] for c in cols])

    wrist = stack(POSITION_COLUMNS["wrist"] + QUATERNION_COLUMNS["wrist"])
    tip = stack(POSITION_COLUMNS["tip"] + QUATERNION_COLUMNS["tip"])
    chord = np.linalg.norm(tip[:, :3] - wrist[:, :3], axis=1)
    bad = np.flatnonzero(chord <= _COINCIDE_REL * length_m)
    if bad.size:
        raise DatasetError(f"{path}: row {row_numbers[bad[0]]}, columns 'x_w', 'y_w', 'z_w', "
                           f"'x_t', 'y_t', 'z_t': wrist and tip coincide ({bad.size} such row(s))")
    t = values.get(TIME_COLUMN)
    if t is not None and np.any(np.diff(t) < 0):
        back = int(np.flatnonzero(np.diff(t) < 0)[0]) + 1
        raise DatasetError(f"{path}: row {row_numbers[back]}, column 't': time goes backwards "
                           f"({t[back]!r} s after {t[back - 1]!r} s); rows must be in time order")
    return Dataset3D(wrist_pose=wrist, tip_pose=tip, port=stack(POSITION_COLUMNS["port"]),
                     tip_force=stack(FORCE_COLUMNS), sample=sample, split=split,
                     length_m=length_m, ei_n_m2=ei_n_m2, noise=noise, description=description,
                     path=path, t=t, wrist_wrench=stack(WRENCH_COLUMNS_3D) if wrench_present else None,
                     tracker_noise=tracker)


__all__ = ["QUATERNION_NORM_TOL", "REQUIRED_COLUMNS_3D", "WRENCH_COLUMNS_3D", "Dataset3D",
           "is_3d_header", "load_dataset_3d", "refuse_3d_header"]
