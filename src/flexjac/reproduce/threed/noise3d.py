"""6-DoF sensor noise and its worst case (the 3-D Fig. 7; the planar version: reproduce.noise).

Twelve noise axes, world frame: the wrist's position (x, y, z) and rotation (about x, y, z),
then the tip's: AXES.  A position offset is added to the position; a rotation offset is the
rotation vector of a small rotation applied on the world side (q_noisy = q_noise (x) q), so
the planar study's theta noise is the rotation about world z.  A noise level (n_pos / L, n_ang)
gives half-widths (n_pos x 3, n_ang x 3, n_pos x 3, n_ang x 3); an offset is a unit vector u
times those, u in the box [-1, 1]^12 (the Liberty's per-axis accuracy) or in the product of
four unit balls (isotropic noise, one ball per position and per rotation, radius the per-axis
half-width).

The worst case over the noise is max over u of ||G(u)|| = ||I - J_i Jhat_i^-1||_2 (eqs. 15-16
with 3x3 Jacobians), J_i the noise-free flexion Jacobian, Jhat_i the 3-D flexion Jacobian of the
noisy poses; unresolved samples or a singular Jhat_i count as divergent (inf), as in the plane.
Searched as the planar study does: the 4096 vertices of the box, random interior points, and a
bounded local optimiser (L-BFGS-B on log ||G||) from the best points.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from flexjac._runtime import quaternion as Q
from flexjac.reproduce.noise import NoiseLevel, maximize_over_box
from flexjac.reproduce.threed import model3d
from flexjac.reproduce.threed.geometry3d import Configurations3D, configurations_3d

AXES = ("x_w", "y_w", "z_w", "rx_w", "ry_w", "rz_w", "x_t", "y_t", "z_t", "rx_t", "ry_t", "rz_t")
#: The planar study's six axes (x_w, y_w, theta_w, x_t, y_t, theta_t) among AXES, for bending in
#: the world x-y plane: zero noise on the others is "no out-of-plane noise".
IN_PLANE_AXES = (0, 1, 5, 6, 7, 11)
CHUNK_ROWS = 200_000
#: |det Jhat| / ||Jhat||_F^3 at or below which Jhat counts as singular (the metric is inf).
_SINGULAR_REL = 1e-14


def half_widths(level: NoiseLevel, length: float, axes=None) -> np.ndarray:
    """(12,) half-widths on AXES (m or rad); axes: indices kept (others 0), default all."""
    p, q = level.position_over_length * length, level.angle_rad
    hw = np.array([p, p, p, q, q, q] * 2)
    if axes is not None:
        keep = np.zeros(12, bool)
        keep[list(axes)] = True
        hw = np.where(keep, hw, 0.0)
    return hw


def box_vertices(axes=None) -> np.ndarray:
    """The vertices of the unit box on ``axes`` (default all 12: 4096 rows), zero elsewhere."""
    axes = list(range(12)) if axes is None else list(axes)
    corners = np.array(list(itertools.product((-1.0, 1.0), repeat=len(axes))))
    u = np.zeros((len(corners), 12))
    u[:, axes] = corners
    return u


def to_ball(u: np.ndarray) -> np.ndarray:
    """Map the unit box onto the product of four unit balls (each 3-block clipped radially)."""
    blocks = u.reshape(*u.shape[:-1], 4, 3)
    r = np.linalg.norm(blocks, axis=-1, keepdims=True)
    return (blocks / np.maximum(r, 1.0)).reshape(u.shape)


def ball_directions() -> np.ndarray:
    """4096 points of the product of the four unit spheres: each block on a cube diagonal."""
    return box_vertices() / np.sqrt(3.0)


def noisy_poses(wrist: np.ndarray, tip: np.ndarray, offsets: np.ndarray):
    """Poses (K, 7) with offsets (K, 12) (m, rad; AXES order) applied (rotation: world side)."""
    def apply(pose, off):
        q = Q.multiply(Q.from_rotvec(off[:, 3:]), pose[:, 3:])
        return np.column_stack([pose[:, :3] + off[:, :3], q])

    return apply(wrist, offsets[:, :6]), apply(tip, offsets[:, 6:])


def spectral_norm_3x3(G: np.ndarray) -> np.ndarray:
    """||G||_2 (K,) of (K, 3, 3): the root of the largest eigenvalue of G^T G (Viete's closed
    form, trig: elementwise numpy over the K matrices, cheaper than a batched singular-value-only
    SVD; docs/performance.md)."""
    A = G.transpose(0, 2, 1) @ G
    q = np.trace(A, axis1=1, axis2=2) / 3
    off = A[:, 0, 1] ** 2 + A[:, 0, 2] ** 2 + A[:, 1, 2] ** 2
    p = np.sqrt(((A[:, 0, 0] - q) ** 2 + (A[:, 1, 1] - q) ** 2 + (A[:, 2, 2] - q) ** 2
                 + 2 * off) / 6)
    safe = np.where(p > 0, p, 1.0)
    B = (A - q[:, None, None] * np.eye(3)) / safe[:, None, None]
    phi = np.arccos(np.clip(np.linalg.det(B) / 2, -1.0, 1.0)) / 3
    return np.sqrt(np.maximum(q + 2 * p * np.cos(phi), 0.0))


def motion_error_3d(j_true: np.ndarray, j_est: np.ndarray) -> np.ndarray:
    """||I - J Jhat^-1||_2 (K,) for (K, 3, 3) Jacobians; inf where Jhat is singular or not finite.

    Singular: |det Jhat| <= 1e-14 ||Jhat||_F^3 (a scale-free test, ~ sigma_min / sigma_max).
    """
    out = np.full(len(j_est), np.inf)
    ok = np.isfinite(j_est).all(axis=(1, 2))
    ok[ok] = np.abs(np.linalg.det(j_est[ok])) > _SINGULAR_REL * (j_est[ok] ** 2).sum(axis=(1, 2)) ** 1.5
    good = np.flatnonzero(ok)
    if good.size:
        G = np.eye(3) - j_true[good] @ np.linalg.inv(j_est[good])  # eqs. (15)-(16)
        out[good] = spectral_norm_3x3(G)
    return out


@dataclass(frozen=True)
class NoisySamples3D:
    """Metrics of M noisy samples of each of N configurations, each (N, M).

    motion_error ||G||; port_force_error |F_p/EI est / true - 1|; port_position_error
    |p_p est - p_p| (m); plane_error: angle between the estimated and true plane normals (rad);
    resolved: the 3-D flexion model resolved the noisy poses.
    """

    motion_error: np.ndarray
    port_force_error: np.ndarray
    port_position_error: np.ndarray
    plane_error: np.ndarray
    resolved: np.ndarray


def evaluate_noise(config: Configurations3D, j_true: np.ndarray, hw: np.ndarray,
                   unit_offsets: np.ndarray, *, ball: bool = False) -> NoisySamples3D:
    """The metrics at the noisy poses (offset = unit_offsets * hw).

    j_true (N, 3, 3); hw (12,); unit_offsets (M, 12) shared or (N, M, 12) per configuration;
    ball: map the offsets into the product of unit balls first (:func:`to_ball`).
    """
    n = len(config)
    u = np.asarray(unit_offsets, dtype=float)
    u = np.broadcast_to(u, (n, *u.shape)) if u.ndim == 2 else u
    m = u.shape[1]
    u = to_ball(u) if ball else u
    offsets = (u * hw).reshape(n * m, 12)
    rep = lambda a: np.repeat(a, m, axis=0)  # noqa: E731
    wrist, tip = noisy_poses(rep(config.wrist_pose), rep(config.tip_pose), offsets)
    jt, c_true = rep(j_true), rep(config.port_force_over_ei)
    port_true, b_true = rep(config.port_position), rep(config.plane_normal)
    out = {k: np.full(n * m, np.inf) for k in ("g", "c", "p", "b")}
    resolved = np.zeros(n * m, dtype=bool)
    for s in range(0, n * m, CHUNK_ROWS):
        sl = slice(s, min(s + CHUNK_ROWS, n * m))
        j_est, info = model3d.flexion_jacobian_3d(wrist[sl], tip[sl], config.length,
                                                  return_info=True)
        j_est, est = np.asarray(j_est).reshape(-1, 3, 3), info.estimate
        ok = np.asarray(info.valid) & np.isfinite(j_est).all(axis=(1, 2))
        resolved[sl] = ok
        g = motion_error_3d(jt[sl], j_est)
        out["g"][sl] = np.where(ok, g, np.inf)
        # the port force's sign follows the plane normal's sign hint: compare magnitudes
        ce = np.abs(np.abs(np.asarray(est.port_force_over_ei)) / np.abs(c_true[sl]) - 1.0)
        pe = np.linalg.norm(np.asarray(est.port_position) - port_true[sl], axis=1)
        cos_b = np.abs((np.asarray(est.plane_normal) * b_true[sl]).sum(-1))
        be = np.arccos(np.clip(cos_b, 0.0, 1.0))
        for key, v in (("c", ce), ("p", pe), ("b", be)):
            out[key][sl] = np.where(np.isfinite(v), v, np.inf)
    shape = (n, m)
    return NoisySamples3D(out["g"].reshape(shape), out["c"].reshape(shape),
                          out["p"].reshape(shape), out["b"].reshape(shape),
                          resolved.reshape(shape))


@dataclass(frozen=True)
class WorstCase3D:
    """Per configuration (N,): vertex (max over the structured points: box vertices, or the
    ball's cube-diagonal directions), random (max over random points), optimized (local
    optimiser; NaN where not run), box (the largest: the reported worst case), at_vertex,
    optimizer_gain (optimized / vertex - 1), and the worst port_force_error,
    port_position_error (m), plane_error (rad) over the structured and random points;
    resolved_fraction."""

    vertex: np.ndarray
    random: np.ndarray
    optimized: np.ndarray
    box: np.ndarray
    at_vertex: np.ndarray
    optimizer_gain: np.ndarray
    port_force_error: np.ndarray
    port_position_error: np.ndarray
    plane_error: np.ndarray
    resolved_fraction: np.ndarray


def worst_case(config: Configurations3D, j_true: np.ndarray, hw: np.ndarray, *,
               points: np.ndarray | None = None, ball: bool = False, n_random: int = 500,
               n_starts: int = 3, optimize: bool = True, rng: np.random.Generator | None = None,
               max_iter: int = 40, progress: Callable[[str], None] | None = None,
               label: str = "") -> WorstCase3D:
    """Max ||G|| over the noise set: structured points, n_random random points, optimiser.

    points: the structured points (default: the 4096 box vertices, or the ball's 4096
    cube-diagonal directions with ball=True).  Random points are uniform in the box (mapped
    into the balls with ball=True).  The optimiser starts from the n_starts - 1 best
    structured points and the best random point of each configuration.
    """
    rng = np.random.default_rng(0) if rng is None else rng
    n = len(config)
    pts = (ball_directions() if ball else box_vertices()) if points is None else points
    vs = evaluate_noise(config, j_true, hw, pts)  # directions already on the spheres
    interior = rng.uniform(-1, 1, size=(n, n_random, 12))
    rs = evaluate_noise(config, j_true, hw, interior, ball=ball) if n_random else None
    vertex = vs.motion_error.max(axis=1)
    random = rs.motion_error.max(axis=1) if rs is not None else np.full(n, -np.inf)
    optimized = np.full(n, np.nan)
    box = np.maximum(vertex, random)
    if optimize:
        every = max(1, n // 5)
        for i in range(n):
            if progress and (i % every == 0 or i == n - 1):
                progress(f"{label}: optimiser, depth {i + 1}/{n}")
            if not np.isfinite(vertex[i]):
                continue
            cfg, jt = config.take([i]), j_true[i:i + 1]
            order = np.argsort(vs.motion_error[i])[::-1][: max(0, n_starts - 1)]
            # a ball's direction d lies on the sphere; the box point d * sqrt(3) maps onto it
            starts = [pts[j] * (np.sqrt(3.0) if ball else 1.0) for j in order]
            if rs is not None:
                starts.append(interior[i, int(np.argmax(rs.motion_error[i]))])
            value, _ = maximize_over_box(
                lambda p, c=cfg, j=jt: evaluate_noise(c, j, hw, p, ball=ball).motion_error[0],
                np.clip(np.array(starts), -1, 1), max_iter=max_iter)
            optimized[i] = value
            box[i] = max(box[i], value)
    at_vertex = ~(box > vertex * (1 + 1e-9))
    gain = optimized / vertex - 1.0
    both = [vs] + ([rs] if rs is not None else [])
    worst = lambda attr: np.concatenate([getattr(s, attr) for s in both], axis=1).max(axis=1)  # noqa: E731
    resolved = np.concatenate([s.resolved for s in both], axis=1).mean(axis=1)
    return WorstCase3D(vertex, random, optimized, box, at_vertex, gain,
                       worst("port_force_error"), worst("port_position_error"),
                       worst("plane_error"), resolved)


def true_jacobian(config: Configurations3D) -> np.ndarray:
    """The noise-free J_i (N, 3, 3) (the paper's reading: port, load direction, F_p/EI held)."""
    return np.asarray(model3d.flexion_jacobian_3d(config.wrist_pose, config.tip_pose,
                                                  config.length)).reshape(-1, 3, 3)


def vertex_worst_case_at(r_over_length, level: NoiseLevel, *, orientation=None,
                         axes=None) -> np.ndarray:
    """Max ||G|| over the box's vertices at depths r/L (N,): the band criterion."""
    config = configurations_3d(r_over_length, orientation=orientation)
    return evaluate_noise(config, true_jacobian(config), half_widths(level, config.length, axes),
                          box_vertices(axes)).motion_error.max(axis=1)
