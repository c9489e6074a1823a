"""Specification of the 3-D dataset reader (src/flexjac/dataset/threed.py) and of the planar tools'
refusal of 3-D files (the contract's "3-D sessions", shared/spec/dataset.md).

A 3-D file loads into arrays (poses (N, 7): position then the quaternion scalar last);
any breach is refused with the file, the row (CSV line, header = row 1) and the column; the
planar loader and `flexjac diagnose` refuse a 3-D file saying that 3-D sessions are not
diagnosed yet (one line, no traceback).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from flexjac.cli.command import main
from flexjac.dataset import DatasetError, load_dataset
from flexjac.dataset.threed import REQUIRED_COLUMNS_3D, WRENCH_COLUMNS_3D, load_dataset_3d

# a straight shaft along world x, sensor frames turned so that their +z is world +x:
# the rotation by +90 degrees about world y, (x, y, z, w) = (0, sin 45, 0, cos 45)
_Q = (0.0, 0.7071067811865476, 0.0, 0.7071067811865476)


def _row(i: int) -> dict[str, float]:
    row = {"x_w": 0.01 * i, "y_w": 0.0, "z_w": 0.0, "x_t": 0.355 + 0.01 * i, "y_t": 0.0,
           "z_t": 0.0, "x_p": 0.2, "y_p": 0.0, "z_p": 0.0, "fx_t": 0.0, "fy_t": 0.1, "fz_t": 0.0}
    for end in "wt":
        row.update(zip((f"q{a}_{end}" for a in "xyzw"), _Q, strict=True))
    return row


def _write(tmp_path, rows=3, edit=None, columns=REQUIRED_COLUMNS_3D, name="s3d"):
    """A 3-D dataset of ``rows`` samples; ``edit(row_index, row_dict)`` alters cells (as text)."""
    lines = [",".join(columns)]
    for i in range(rows):
        cells = {k: repr(v) for k, v in _row(i).items()}
        cells.update({c: "0.0" for c in WRENCH_COLUMNS_3D})
        if edit is not None:
            edit(i, cells)
        lines.append(",".join(cells[c] for c in columns))
    path = tmp_path / f"{name}.csv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    (tmp_path / f"{name}.json").write_text(json.dumps({"length_m": 0.355, "ei_n_m2": 1.15}))
    return path


def test_a_3d_file_loads_into_pose_arrays(tmp_path):
    """The contract's columns give (N, 7) poses (position, quaternion x, y, z, w as
    recorded), (N, 3) port and tip force, the sidecar's L and EI, and the optional
    wrist wrench (N, 6) when all six columns are there."""
    data = load_dataset_3d(_write(tmp_path))
    assert data.n_samples == 3 and data.wrist_pose.shape == (3, 7)
    assert np.array_equal(data.tip_pose[1], [0.365, 0, 0, *_Q])
    assert np.array_equal(data.tip_force[0], [0, 0.1, 0]) and data.wrist_wrench is None
    assert data.length_m == 0.355 and data.ei_n_m2 == 1.15
    full = load_dataset_3d(_write(tmp_path, columns=REQUIRED_COLUMNS_3D + WRENCH_COLUMNS_3D,
                                  name="wrench"))
    assert full.wrist_wrench.shape == (3, 6)


def _bad_norm(i, cells):
    if i == 1:
        cells["qw_t"] = "0.7089"  # norm 1 + 1.27e-3: beyond QUATERNION_NORM_TOL (1e-3)


def _nan(i, cells):
    if i == 2:
        cells["fz_t"] = "nan"


@pytest.mark.parametrize("edit, columns, message", [
    (_bad_norm, REQUIRED_COLUMNS_3D,
     r"row 3, columns 'qx_t', 'qy_t', 'qz_t', 'qw_t': the tip quaternion has norm 1.00126"),
    (_nan, REQUIRED_COLUMNS_3D, r"row 4, column 'fz_t': nan is not a finite number"),
    (None, tuple(c for c in REQUIRED_COLUMNS_3D if c != "qy_w"),
     r"row 1 \(header\), column 'qy_w': missing required column"),
    (None, REQUIRED_COLUMNS_3D + WRENCH_COLUMNS_3D[:3],
     r"column 'mx_w', 'my_w', 'mz_w': missing: the wrist force/torque columns"),
])
def test_bad_cells_are_refused_naming_file_row_and_column(tmp_path, edit, columns, message):
    """A quaternion whose norm is off by more than 1e-6 (the contract's tolerance), a NaN
    cell, a missing required column, a partial wrench: DatasetError with the file, the row
    (CSV line: the header is row 1) and the column."""
    path = _write(tmp_path, edit=edit, columns=columns)
    with pytest.raises(DatasetError, match=message) as info:
        load_dataset_3d(path)
    assert str(info.value).startswith(str(path))


def test_a_quaternion_within_the_tolerance_loads_unchanged(tmp_path):
    """Norm 1 within QUATERNION_NORM_TOL (1e-3: a tracker's 4-decimal output, float32) is
    accepted and returned as recorded (not renormalised: the pipeline divides by the norm)."""
    def edit(i, cells):
        cells["qw_w"] = "0.7074"  # norm 1 + 2.1e-4
        cells["qy_t"] = "0.7071"  # a tracker's 4 decimals

    data = load_dataset_3d(_write(tmp_path, edit=edit))
    assert data.wrist_pose[0, 6] == 0.7074 and data.tip_pose[0, 4] == 0.7071


def test_planar_loader_and_diagnose_refuse_a_3d_file(tmp_path, capsys):
    """`flexjac diagnose` stays planar (issue 12): a 3-D file is refused by the planar
    loader with a DatasetError saying 3-D sessions are not diagnosed yet, and the CLI exits
    with the user-error code (2, flexjac.cli.command's convention), one line, no traceback."""
    path = _write(tmp_path)
    with pytest.raises(DatasetError, match="3-D sessions are not diagnosed yet"):
        load_dataset(path)
    capsys.readouterr()
    code = main(["diagnose", str(path), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2
    assert "3-D sessions are not diagnosed yet" in err and "Traceback" not in err
    assert len([line for line in err.splitlines() if line.startswith("flexjac: error")]) == 1
