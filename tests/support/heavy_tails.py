"""Heavy-tailed tracker noise on a simulated session (issue 25, situation 4): the helper of
tests/diagnose/test_tails.py and tools/measure/heavy_tails.py (not a test module)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np

from flexjac_truth.sessions import simulate_session, write_session
from tests.support import diagnose_sessions as D


def heavy_session(folder: Path, seed: int, samples: int, share: float) -> tuple[Path, set]:
    """Write the session; returns its CSV and the planted outlier rows (0-based)."""
    cfg = D.random_config(seed, n_samples=samples)
    sp, sa = cfg.position_noise_m, cfg.angle_noise_rad
    quiet = replace(cfg, position_noise_m=0.0, angle_noise_rad=0.0)
    csv_path, sidecar, answers = write_session(simulate_session(quiet), folder, f"t{seed}")
    answers.unlink()
    meta = json.loads(sidecar.read_text())
    meta["noise"] = {**meta.get("noise", {}), "position_m": sp, "angle_rad": sa}  # as declared
    sidecar.write_text(json.dumps(meta))
    lines = csv_path.read_text().splitlines()
    head = lines[0].split(",")
    rng = np.random.default_rng(5000 + seed)
    cells = [line.split(",") for line in lines[1:]]
    n = len(cells)

    def add(col: str, delta: np.ndarray, rows=None) -> None:
        j = head.index(col)
        for i, d in zip(range(n) if rows is None else rows, delta):
            cells[i][j] = repr(float(cells[i][j]) + float(d))

    for col, sigma in (("x_w", sp), ("y_w", sp), ("theta_w", sa), ("x_t", sp), ("y_t", sp),
                       ("theta_t", sa)):
        add(col, sigma * rng.standard_t(3, n))
    planted = rng.choice(n, max(1, round(share * n)), replace=False)
    turn = rng.uniform(0, 2 * np.pi, len(planted))
    add("x_t", 10 * sp * np.cos(turn), planted)
    add("y_t", 10 * sp * np.sin(turn), planted)
    out = [lines[0]] + [",".join(row) for row in cells]
    csv_path.write_text("\n".join(out) + "\n")
    return csv_path, set(planted.tolist())
