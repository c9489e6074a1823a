"""Where model and data disagree: the residual against the session's variables.

The residual's position part is resolved in the shaft frame (normal to and
along the wrist-to-port line, the direction the paper's model bends in and
the one it foreshortens along), beside the angle residual.  Each is compared
with the insertion depth r = |p_t - p_p| (m), the tip force magnitude |f_t|
(N), the shaft angle (direction from the wrist to the port, rad, unwrapped
about its circular mean) and the sample order (time) by Spearman's rank
correlation, which needs no assumption on the shape of the dependence.  The
residuals are first divided by their own noise standard deviation (per row, from
the model's noise covariance): the floor grows with depth (the lever about the
port), so raw residual sizes follow the depth even when nothing is missing.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import spearmanr

from .candidates import Rows

VARIABLES = ("insertion_depth_m", "tip_force_n", "shaft_angle_rad", "sample_order")
QUANTITIES = ("position_normal_m", "position_axial_m", "position_abs_m", "angle_rad")
LABELS = {"insertion_depth_m": "insertion depth r (m)", "tip_force_n": "|tip force| (N)",
          "shaft_angle_rad": "shaft angle (rad)", "sample_order": "sample (time order)",
          "position_normal_m": "normal (mm)", "position_axial_m": "axial (mm)",
          "position_abs_m": "|position| (mm)", "angle_rad": "angle (mrad)"}


def explanatory(rows: Rows) -> dict[str, np.ndarray]:
    """The session variables, each (N,)."""
    direction = np.arctan2(rows.port[:, 1] - rows.wrist[:, 1], rows.port[:, 0] - rows.wrist[:, 0])
    centre = math.atan2(np.mean(np.sin(direction)), np.mean(np.cos(direction)))
    return {"insertion_depth_m": np.hypot(*(rows.tip[:, :2] - rows.port).T),
            "tip_force_n": np.hypot(*rows.force.T),
            "shaft_angle_rad": centre + (direction - centre + math.pi) % (2 * math.pi) - math.pi,
            "sample_order": np.arange(len(rows), dtype=float)}


def components(residual: np.ndarray, rows: Rows, C: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The residual (N, 3+) as shaft-frame position components (m) and the angle (rad); with
    the tip covariance C (N, 3, 3), each divided by its per-row standard deviation."""
    d = rows.port - rows.wrist[:, :2]
    t = d / np.hypot(*d.T)[:, None]
    n = np.c_[-t[:, 1], t[:, 0]]
    out = {"position_normal_m": np.sum(n * residual[:, :2], axis=1),
           "position_axial_m": np.sum(t * residual[:, :2], axis=1),
           "position_abs_m": np.hypot(residual[:, 0], residual[:, 1]), "angle_rad": residual[:, 2].copy()}
    if C is not None:
        for key, sigma in sigmas(rows, C).items():
            out[key] = out[key] / sigma
    return out


def sigmas(rows: Rows, C: np.ndarray) -> dict[str, np.ndarray]:
    """Per-row noise standard deviation of each component of :func:`components`."""
    d = rows.port - rows.wrist[:, :2]
    t = d / np.hypot(*d.T)[:, None]
    n = np.c_[-t[:, 1], t[:, 0]]
    P = C[:, :2, :2]
    return {"position_normal_m": np.sqrt(np.einsum("ni,nij,nj->n", n, P, n)),
            "position_axial_m": np.sqrt(np.einsum("ni,nij,nj->n", t, P, t)),
            "position_abs_m": np.sqrt(P[:, 0, 0] + P[:, 1, 1]), "angle_rad": np.sqrt(C[:, 2, 2])}


def correlations(residual: np.ndarray, rows: Rows, C: np.ndarray) -> dict:
    """Spearman rho of every standardized residual quantity with every variable, over all
    rows, and the pair with the largest |rho| (what the residual follows most)."""
    variables, parts = explanatory(rows), components(residual, rows, C)
    table: dict[str, dict[str, float]] = {}
    best = {"variable": None, "quantity": None, "rho": 0.0, "p_value": 1.0}
    for v in VARIABLES:
        table[v] = {}
        for q in QUANTITIES:
            if np.ptp(variables[v]) == 0 or np.ptp(parts[q]) == 0:
                rho, p = 0.0, 1.0
            else:
                res = spearmanr(variables[v], parts[q])
                rho, p = float(res.statistic), float(res.pvalue)
            table[v][q] = rho
            if abs(rho) > abs(best["rho"]):
                best = {"variable": v, "quantity": q, "rho": rho, "p_value": p}
    return {"spearman": table, "follows": best, "standardized": True}
