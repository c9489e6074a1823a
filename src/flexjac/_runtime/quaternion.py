"""Unit quaternions, scalar last (x, y, z, w; scipy's and ROS's order), as (N, 4) arrays.

The few operations the 3-D runtime and its applications need on the poses' orientations
(controller_step_3d's orientation error, the reproduction's rotation noise), in one place.
The truth simulator keeps its own (flexjac_truth.frames3d): it must not import the model.
"""

from __future__ import annotations

import numpy as np


def multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton products p (x) q of (N, 4) quaternions, scalar last."""
    pv, pw, qv, qw = p[:, :3], p[:, 3:], q[:, :3], q[:, 3:]
    return np.column_stack([pw * qv + qw * pv + np.cross(pv, qv),
                            pw * qw - (pv * qv).sum(axis=1, keepdims=True)])


def inverse(q: np.ndarray) -> np.ndarray:
    """q^-1 of unit quaternions (N, 4): the conjugate."""
    return np.column_stack([-q[:, :3], q[:, 3:]])


def to_rotvec(q: np.ndarray) -> np.ndarray:
    """Rotation vectors (N, 3), rad, of unit quaternions (N, 4) (the shortest arc: q and -q alike)."""
    q = np.where(q[:, 3:] < 0, -q, q)
    s = np.linalg.norm(q[:, :3], axis=1)
    angle = 2 * np.arctan2(s, q[:, 3])
    k = np.where(s > 1e-12, angle / np.where(s > 0, s, 1.0), 2.0)
    return q[:, :3] * k[:, None]


def from_rotvec(v: np.ndarray) -> np.ndarray:
    """Unit quaternions (N, 4) of rotation vectors (N, 3), rad."""
    angle = np.linalg.norm(v, axis=1)
    half = 0.5 * angle
    # sin(x/2)/x without 0/0: its series below 1e-4 rad (error < 1e-17)
    k = np.where(angle > 1e-4, np.sin(half) / np.where(angle > 0, angle, 1.0),
                 0.5 - angle**2 / 48)
    return np.column_stack([v * k[:, None], np.cos(half)])
