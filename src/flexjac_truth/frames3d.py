"""Sensor frames of the 3-D truth: quaternions (scalar last), rotation vectors, a shaft point.

The dataset contract's convention (shared/spec/dataset.md, "3-D sessions"): a unit quaternion
(x, y, z, w), scalar last as scipy's ``Rotation.as_quat`` and ROS, is the rotation from the
sensor's frame to the world frame, the sensor's +z along the shaft tangent from wrist toward
tip.  Imports only numpy and flexjac_truth.
"""

from __future__ import annotations

import numpy as np

from .elastica3d import Elastica3DBatch, _unit


def shape_point(batch: Elastica3DBatch, s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(r, t, d1), each (N, 3), of every solution at arc length ``s`` [m]: cubic Hermite
    positions (the nodes' tangents are the derivatives), frames interpolated linearly and
    re-orthonormalised (a tracker mounted at s = L - d reads this pose)."""
    nodes = batch.shape_s
    rows = np.arange(len(nodes))
    i = np.clip((nodes <= s).sum(axis=1) - 1, 0, nodes.shape[1] - 2)
    s0, s1 = nodes[rows, i], nodes[rows, i + 1]
    h = s1 - s0
    w = np.where(h > 0, (s - s0) / np.where(h > 0, h, 1.0), 0.0)[:, None]
    h00, h10, h01, h11 = 2 * w**3 - 3 * w**2 + 1, w**3 - 2 * w**2 + w, -2 * w**3 + 3 * w**2, w**3 - w**2
    t0, t1 = batch.shape_t[rows, i], batch.shape_t[rows, i + 1]
    r = (h00 * batch.shape_r[rows, i] + h10 * h[:, None] * t0
         + h01 * batch.shape_r[rows, i + 1] + h11 * h[:, None] * t1)
    t = _unit((1 - w) * t0 + w * t1)
    d = (1 - w) * batch.shape_d1[rows, i] + w * batch.shape_d1[rows, i + 1]
    d = _unit(d - np.sum(d * t, axis=1, keepdims=True) * t)
    return r, t, d


def frame_quaternions(tangent: np.ndarray, x_axis: np.ndarray) -> np.ndarray:
    """Unit quaternions (N, 4), scalar last (x, y, z, w), of the sensor frames with columns
    (x_axis, tangent x x_axis, tangent): the rotation from the sensor frame to the world
    (the dataset contract: sensor +z along the shaft tangent from wrist toward tip)."""
    z = _unit(np.asarray(tangent, dtype=float))
    x = np.asarray(x_axis, dtype=float)
    x = _unit(x - np.sum(x * z, axis=1, keepdims=True) * z)
    y = np.cross(z, x)
    rot = np.stack([x, y, z], axis=2)  # columns
    return matrix_to_quaternion(rot)


def matrix_to_quaternion(rot: np.ndarray) -> np.ndarray:
    """Rotation matrices (N, 3, 3) -> unit quaternions (N, 4), scalar last, w >= 0
    (Shepperd's method: the largest of w, x, y, z is computed first)."""
    rot = np.asarray(rot, dtype=float)
    tr = np.trace(rot, axis1=1, axis2=2)
    diag = np.stack([rot[:, 0, 0], rot[:, 1, 1], rot[:, 2, 2], tr], axis=1)
    pick = np.argmax(diag, axis=1)
    q = np.empty((len(rot), 4))
    for k in range(4):
        sel = pick == k
        r = rot[sel]
        if k == 3:
            w = 0.5 * np.sqrt(1 + tr[sel])
            q[sel] = np.column_stack([(r[:, 2, 1] - r[:, 1, 2]) / (4 * w),
                                      (r[:, 0, 2] - r[:, 2, 0]) / (4 * w),
                                      (r[:, 1, 0] - r[:, 0, 1]) / (4 * w), w])
            continue
        i, j, l = k, (k + 1) % 3, (k + 2) % 3
        v = 0.5 * np.sqrt(1 + r[:, i, i] - r[:, j, j] - r[:, l, l])
        out = np.empty((sel.sum(), 4))
        out[:, i] = v
        out[:, j] = (r[:, j, i] + r[:, i, j]) / (4 * v)
        out[:, l] = (r[:, l, i] + r[:, i, l]) / (4 * v)
        out[:, 3] = (r[:, l, j] - r[:, j, l]) / (4 * v)
        q[sel] = out
    q *= np.where(q[:, 3:4] < 0, -1.0, 1.0)
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def rotation_matrices(rotvec: np.ndarray) -> np.ndarray:
    """Rotation vectors (N, 3) [rad] -> matrices (N, 3, 3) (Rodrigues)."""
    rotvec = np.asarray(rotvec, dtype=float)
    angle = np.linalg.norm(rotvec, axis=1)
    axis = rotvec / np.where(angle > 0, angle, 1.0)[:, None]
    kx = np.zeros((len(rotvec), 3, 3))
    kx[:, 0, 1], kx[:, 0, 2], kx[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    kx = kx - np.transpose(kx, (0, 2, 1))
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * kx + (1 - c) * kx @ kx
