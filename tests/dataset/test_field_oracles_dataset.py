"""Every field of the loaded dataset types (Dataset, Dataset3D, their Session base) against the
file it was read from: a CSV and sidecar written here by hand, cell by cell, with a distinct
value in every cell, so a column read into the wrong field (or a row shifted) shows.  SI units,
world frame; the planar angles are written already unwrapped (the loader leaves them)."""

from __future__ import annotations

import json

import numpy as np

from flexjac.dataset import REQUIRED_COLUMNS, WRENCH_COLUMNS, load_dataset
from flexjac.dataset.threed import REQUIRED_COLUMNS_3D, WRENCH_COLUMNS_3D, load_dataset_3d

SIDECAR = {"length_m": 0.355, "ei_n_m2": 1.15, "noise": {"position_m": 3e-4, "angle_rad": 2e-3},
           "description": "by hand"}


def _write(tmp_path, name, table: dict[str, np.ndarray], n: int):
    labels = ["train", "test", "train", "test"][:n]
    cols = ["sample", "t", "split", *table]
    lines = [",".join(cols)]
    for i in range(n):
        cells = [repr(float(v[i])) for v in table.values()]
        lines.append(",".join([f"id{i}", repr(0.5 * i), labels[i], *cells]))
    path = tmp_path / f"{name}.csv"
    path.write_text("\n".join(lines) + "\n")
    (tmp_path / f"{name}.json").write_text(json.dumps(SIDECAR))
    return path, labels


def _session_fields(ds, path, labels, n):
    assert ds.n_samples == len(ds) == n
    assert list(ds.sample) == [f"id{i}" for i in range(n)]
    assert list(ds.split) == labels
    np.testing.assert_array_equal(ds.t, 0.5 * np.arange(n))
    assert (ds.length_m, ds.ei_n_m2) == (0.355, 1.15)
    assert ds.noise == SIDECAR["noise"] and ds.description == "by hand" and ds.path == path


def test_planar_dataset_fields_are_the_files_cells(tmp_path):
    """Dataset: x_w, y_w, theta_w, x_t, y_t, theta_t, x_p, y_p, fx_t, fy_t each the column of
    its name, wrist_wrench (N, 3) the fx_w, fy_w, mz_w columns in that order, and the Session
    fields (sample, split, t, length_m, ei_n_m2, noise, description, path, n_samples) from the
    CSV and the sidecar."""
    n = 4
    rng = np.random.default_rng(1)
    table = {c: rng.uniform(-0.1, 0.1, n) + k for k, c in enumerate(REQUIRED_COLUMNS)}
    table["theta_w"] = rng.uniform(-0.3, 0.3, n)  # angles near the chord: no unwrapping
    table["theta_t"] = table["theta_w"] + rng.uniform(-0.1, 0.1, n)
    table["x_t"], table["y_t"] = table["x_w"] + 0.35 * np.cos(table["theta_w"]), \
        table["y_w"] + 0.35 * np.sin(table["theta_w"])
    table.update({c: rng.uniform(-1, 1, n) + 10 * (k + 1) for k, c in enumerate(WRENCH_COLUMNS)})
    path, labels = _write(tmp_path, "planar", table, n)
    ds = load_dataset(path)
    for c in REQUIRED_COLUMNS:  # the unwrapping's modular arithmetic may move an angle's last bit
        np.testing.assert_allclose(getattr(ds, c), table[c], rtol=0,
                                   atol=1e-15 if c.startswith("theta") else 0, err_msg=c)
    np.testing.assert_array_equal(ds.wrist_wrench, np.column_stack([table[c] for c in WRENCH_COLUMNS]))
    _session_fields(ds, path, labels, n)


def test_3d_dataset_fields_are_the_files_cells(tmp_path):
    """Dataset3D: wrist_pose, tip_pose (N, 7) = position then quaternion (x, y, z, w), port and
    tip_force (N, 3), wrist_wrench (N, 6) = fx_w .. mz_w, each in its file order, and the
    Session fields."""
    n = 3
    rng = np.random.default_rng(2)
    q = rng.normal(size=(2, n, 4))
    q /= np.linalg.norm(q, axis=2, keepdims=True)
    table = {c: rng.uniform(-0.1, 0.1, n) + k for k, c in enumerate(REQUIRED_COLUMNS_3D)}
    for end, quat in zip("wt", q):
        for i, a in enumerate("xyzw"):
            table[f"q{a}_{end}"] = quat[:, i]
    table.update({c: rng.uniform(-1, 1, n) + 10 * (k + 1) for k, c in enumerate(WRENCH_COLUMNS_3D)})
    path, labels = _write(tmp_path, "threed", table, n)
    ds = load_dataset_3d(path)
    col = lambda *names: np.column_stack([table[c] for c in names])  # noqa: E731
    np.testing.assert_array_equal(ds.wrist_pose, col("x_w", "y_w", "z_w", "qx_w", "qy_w", "qz_w", "qw_w"))
    np.testing.assert_array_equal(ds.tip_pose, col("x_t", "y_t", "z_t", "qx_t", "qy_t", "qz_t", "qw_t"))
    np.testing.assert_array_equal(ds.port, col("x_p", "y_p", "z_p"))
    np.testing.assert_array_equal(ds.tip_force, col("fx_t", "fy_t", "fz_t"))
    np.testing.assert_array_equal(ds.wrist_wrench, col(*WRENCH_COLUMNS_3D))
    _session_fields(ds, path, labels, n)
