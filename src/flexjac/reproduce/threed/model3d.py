"""The one door from the 3-D reproduction to the 3-D model (issue 12 item 5).

Every 3-D model evaluation of ``flexjac.reproduce.threed`` and of ``flexjac.control3d`` goes
through the five names below, with the argument orders of the runtime API
(``flexjac.flexion_jacobian_3d``, ``orientation_jacobian``, ``estimate_3d``, ``forward_3d``,
``lever_jacobian_3d``).  Where the runtime has them (branch gen3d) they are used as they are.

TEMPORARY fallback while the runtime API is not merged: the closed forms of docs/model-3d.md
evaluated through the *planar* runtime in the bending plane (the 3-D model is the planar one
rotated about the chord, docs/model-3d.md section 1): the least-squares plane of section 3, the
planar estimate/Jacobian of flexjac in the (e, n) frame, and the out-of-plane column
(1 - L/a) b b^T of section 4.  Poses (7,) / (N, 7) = x, y, z, qx, qy, qz, qw (scalar last,
sensor -> world, sensor +z along the shaft tangent wrist -> tip); world frame, SI units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

import flexjac

#: True when the runtime's 3-D API is used, False while this module's fallback is.
RUNTIME = all(hasattr(flexjac, n) for n in ("flexion_jacobian_3d", "estimate_3d", "forward_3d",
                                            "orientation_jacobian", "lever_jacobian_3d"))

_Z = np.array([0.0, 0.0, 1.0])


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _rows(a, width, name):
    a = np.asarray(a, dtype=float)
    batched = a.ndim == 2
    a = np.atleast_2d(a)
    if a.ndim != 2 or a.shape[1] != width:
        raise ValueError(f"{name}: expected shape ({width},) or (N, {width}), got {np.shape(a)}")
    return a, batched


def tangents(poses: np.ndarray) -> np.ndarray:
    """The sensor +z axes (the shaft tangents, world) of poses (N, 7): (N, 3)."""
    return Rotation.from_quat(poses[:, 3:]).apply(_Z)


@dataclass(frozen=True)
class _Estimate3D:
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    port_position: np.ndarray
    plane_normal: np.ndarray
    chord_direction: np.ndarray
    in_plane_normal: np.ndarray
    plane_residual: np.ndarray
    valid: np.ndarray
    planar_jacobian: np.ndarray  # (N, 2, 2) in the (e, n) frame (fallback only)


def _fallback_estimate(wrist, tip, length, sign_hint=None):
    tw, tt = tangents(wrist), tangents(tip)
    chord = tip[:, :3] - wrist[:, :3]
    c = _unit(chord)
    S = c[:, :, None] * c[:, None] + tw[:, :, None] * tw[:, None] + tt[:, :, None] * tt[:, None]
    lam, vec = np.linalg.eigh(S)  # section 3 step 2: the least-squares plane normal
    b = vec[:, :, 0]
    h = _Z if sign_hint is None else np.asarray(sign_hint, float)
    b = np.where((b @ h if h.ndim == 1 else (b * h).sum(-1))[:, None] < 0, -b, b)
    e = _unit(chord - (chord * b).sum(-1, keepdims=True) * b)
    n = np.cross(b, e)
    chord_in_plane = (chord * e).sum(-1)
    ang = lambda t: np.arctan2((t * n).sum(-1), (t * e).sum(-1))  # noqa: E731
    w2 = np.column_stack([np.zeros((len(e), 2)), ang(tw)])
    t2 = np.column_stack([chord_in_plane, np.zeros(len(e)), ang(tt)])
    J2, info = flexjac.flexion_jacobian(w2, t2, length, return_info=True)
    est = info.estimate
    port2 = np.asarray(est.port_position).reshape(-1, 2)
    port = wrist[:, :3] + port2[:, :1] * e + port2[:, 1:] * n  # eq. (8) in the plane
    behind = ((tw * c).sum(-1) <= 0) | ((tt * c).sum(-1) <= 0)
    valid = np.asarray(info.valid) & ~behind & np.isfinite(J2).all(axis=(1, 2))
    return _Estimate3D(np.asarray(est.port_arc_length).ravel(),
                       np.asarray(est.port_force_over_ei).ravel(), port, b, e, n, lam[:, 0],
                       valid, np.asarray(J2).reshape(-1, 2, 2))


def estimate_3d(wrist_pose, tip_pose, length, *, sign_hint=None):
    """The plane, a (m), F_p/EI (1/m^2) and the port (m, world) from 6-DoF poses."""
    if RUNTIME:
        return flexjac.estimate_3d(wrist_pose, tip_pose, length, sign_hint=sign_hint)
    w, _ = _rows(wrist_pose, 7, "wrist_pose")
    t, _ = _rows(tip_pose, 7, "tip_pose")
    return _fallback_estimate(w, t, length, sign_hint)


@dataclass(frozen=True)
class _Info:
    valid: np.ndarray
    estimate: _Estimate3D


def flexion_jacobian_3d(wrist_pose, tip_pose, length, *, return_info=False):
    """J (N, 3, 3), J[i, j] = d p_tip[i] / d p_wrist[j], world; NaN where not resolved.

    With return_info also an info with ``valid`` (the resolved rows) and ``estimate``.
    """
    if RUNTIME:
        return flexjac.flexion_jacobian_3d(wrist_pose, tip_pose, length, return_info=return_info)
    w, batched = _rows(wrist_pose, 7, "wrist_pose")
    t, _ = _rows(tip_pose, 7, "tip_pose")
    est = _fallback_estimate(w, t, length)
    P = np.stack([est.chord_direction, est.in_plane_normal], axis=2)  # (N, 3, 2)
    b = est.plane_normal
    J = P @ est.planar_jacobian @ P.transpose(0, 2, 1)  # the planar J in the plane
    J = J + (1 - length / est.port_arc_length)[:, None, None] * b[:, :, None] * b[:, None]
    J[~est.valid] = np.nan
    J = J if batched else J[0]
    return (J, _Info(est.valid, est)) if return_info else J


def orientation_jacobian(wrist_pose, tip_pose, length, *, reading="exact"):
    """W (N, 3, 3): the tip's angular velocity (world, rad/m) per unit wrist velocity (world)."""
    if RUNTIME:
        return flexjac.orientation_jacobian(wrist_pose, tip_pose, length, reading=reading)
    if reading not in ("exact", "registration"):
        raise ValueError(f"reading must be 'exact' or 'registration', not {reading!r}")
    w, batched = _rows(wrist_pose, 7, "wrist_pose")
    t, _ = _rows(tip_pose, 7, "tip_pose")
    est = _fallback_estimate(w, t, length)
    a, c, L = est.port_arc_length, est.port_force_over_ei, float(length)
    e, n, b = est.chord_direction, est.in_plane_normal, est.plane_normal
    g2 = (est.planar_jacobian[:, 1, :] - np.array([0.0, 1.0])) / L  # L n g^T = J - I (in-plane)
    g = g2[:, :1] * e + g2[:, 1:] * n
    outer = lambda x, y: x[:, :, None] * y[:, None]  # noqa: E731
    W = outer(b, g) + outer(n, b) / a[:, None, None]  # W_reg, docs/model-3d.md section 4
    if reading == "exact":
        y = -c * a**2 * (L - a) ** 2 / (3 * L)  # eq. (10), F_p/EI held
        dy = -2 * c * a * (L - a) * (L - 2 * a) / (3 * L)
        slope_tip = c * a * (L**2 - a**2) / (6 * L)  # y_m'(L), eq. (1) differentiated
        dbeta = c * (L**2 - 3 * a**2) / (6 * L) / (1 + slope_tip**2)
        delta = est.port_position - w[:, :3]
        W = W - outer(b, delta) * (dbeta / (a + y * dy))[:, None, None]
    W[~est.valid] = np.nan
    return W if batched else W[0]


@dataclass(frozen=True)
class _Forward3D:
    wrist_pose: np.ndarray
    tip_pose: np.ndarray
    port_arc_length: np.ndarray
    port_position: np.ndarray


def sensor_rotation(tangent, plane_normal, roll=0.0) -> Rotation:
    """The sensor frame [b x T, b, T] Rz(roll) of docs/model-3d.md section 2 (N rows)."""
    T, b = _unit(np.atleast_2d(tangent)), _unit(np.atleast_2d(plane_normal))
    m = np.stack([np.cross(b, T), b, T], axis=2)
    return Rotation.from_matrix(m) * Rotation.from_rotvec(np.outer(np.atleast_1d(roll), _Z))


def forward_3d(wrist_position, port_position, load_direction, port_force_over_ei, length, *,
               wrist_roll=0.0, held="port"):
    """Wrist and tip poses (N, 7) for a fixed port, load direction and force (eq. 18 in the plane).

    held "port": the force is F_p/EI; "tip": it is F_t/EI (1/m^2).
    """
    if RUNTIME:
        return flexjac.forward_3d(wrist_position, port_position, load_direction,
                                  port_force_over_ei, length, wrist_roll=wrist_roll, held=held)
    pw, batched = _rows(wrist_position, 3, "wrist_position")
    pp = np.broadcast_to(np.asarray(port_position, float), pw.shape)
    m = np.broadcast_to(np.asarray(load_direction, float), pw.shape)
    delta = pp - pw
    d = np.linalg.norm(delta, axis=1)
    b = _unit(np.cross(delta, m))
    u1 = delta / d[:, None]
    u2 = np.cross(b, u1)
    force = np.broadcast_to(np.asarray(port_force_over_ei, float), d.shape)
    key = "port_force_over_ei" if held == "port" else "tip_force_over_ei"
    if held not in ("port", "tip"):
        raise ValueError(f"held must be 'port' or 'tip', not {held!r}")
    fwd = flexjac.forward(np.zeros((len(d), 2)), np.column_stack([d, np.zeros(len(d))]), length,
                          **{key: force})
    tip2 = np.asarray(fwd.tip_pose).reshape(-1, 3)
    tw = np.cos(fwd.wrist_angle)[:, None] * u1 + np.sin(fwd.wrist_angle)[:, None] * u2
    tt = np.cos(tip2[:, 2:]) * u1 + np.sin(tip2[:, 2:]) * u2
    tip = pw + tip2[:, :1] * u1 + tip2[:, 1:2] * u2
    roll = np.broadcast_to(np.asarray(wrist_roll, float), d.shape)
    qw = sensor_rotation(tw, b, roll).as_quat()
    qt = sensor_rotation(tt, b, roll).as_quat()
    out = _Forward3D(np.column_stack([pw, qw]), np.column_stack([tip, qt]),
                     np.asarray(fwd.port_arc_length).ravel(), pp.copy())
    if batched:
        return out
    return _Forward3D(out.wrist_pose[0], out.tip_pose[0], out.port_arc_length[0], pp[0])


def lever_jacobian_3d(wrist_position, port_position, length):
    """The 3-D lever about the port, I - (L/d)(I - u u^T), u = (p_p - p_w)/d: (N, 3, 3)."""
    if RUNTIME:
        return flexjac.lever_jacobian_3d(wrist_position, port_position, length)
    pw, batched = _rows(wrist_position, 3, "wrist_position")
    delta = np.asarray(port_position, float) - pw
    d = np.linalg.norm(delta, axis=1)
    u = delta / d[:, None]
    J = np.eye(3) - (length / d)[:, None, None] * (np.eye(3) - u[:, :, None] * u[:, None])  # eq. 17
    return J if batched else J[0]
