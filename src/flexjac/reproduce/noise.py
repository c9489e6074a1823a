"""Sensor noise and the worst case over the noise box (Sec. IV.B, Figs. 7-10).

"The noise has a uniform distribution along each sensor axis, with a maximum
equal to the number listed in the figures and a minimum equal to the negative
of the same number ... For a given insertion depth, the maximum error across
noise values is shown."

The six sensor axes are (x_w, y_w, theta_w, x_t, y_t, theta_t) in the world
frame; a noise level (n_pos / L, n_ang) gives half-widths
(n_pos, n_pos, n_ang, n_pos, n_pos, n_ang) (m, m, rad, ...).  Offsets are
written as unit vectors u in [-1, 1]^6 times those half-widths.

The worst case over the box is read as max over u of ||G(u)|| (eqs. 15-16)
with J_i the noise-free flexion Jacobian and Jhat_i the flexion Jacobian of
the noisy poses.  It is searched three ways: the 64 vertices, random interior
points, and a bounded local optimiser (L-BFGS-B on log ||G||) started from
the best points.  A noisy sample the flexion model cannot resolve (the port
estimate a outside (0, L), a non-finite Jacobian) or a singular Jhat_i
counts as divergent, ||G|| = inf: the controller has no usable step there.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from flexjac import planar
from flexjac.reproduce.geometry import Configurations, configurations_at_depths

#: Rows per call into flexjac (bounds memory; the compiled backend is row-wise anyway).
CHUNK_ROWS = 200_000
#: Cap on ||G|| inside the optimiser's objective (log of it); inf is recorded separately.
_OBJECTIVE_CAP = 1e12


@dataclass(frozen=True)
class NoiseLevel:
    """Uniform noise half-widths: position as a fraction of L, angle in rad."""

    position_over_length: float
    angle_rad: float

    def half_widths(self, length: float) -> np.ndarray:
        """(6,) half-widths on (x_w, y_w, theta_w, x_t, y_t, theta_t): m, m, rad, m, m, rad."""
        p, q = self.position_over_length * length, self.angle_rad
        return np.array([p, p, q, p, p, q])

    @property
    def label(self) -> str:
        return f"{self.position_over_length:g} L, {self.angle_rad:g} rad"


#: Polhemus Liberty RMS accuracy as the Discussion quotes it: 0.76 mm ~ 0.0021 L, 0.15 deg ~ 0.0026 rad.
LIBERTY = NoiseLevel(0.0021, 0.0026)


def box_vertices() -> np.ndarray:
    """The 64 vertices of the unit noise box, (64, 6) entries +-1."""
    return np.array(list(itertools.product((-1.0, 1.0), repeat=6)))


@dataclass(frozen=True)
class NoisySamples:
    """Metrics of M noisy samples of each of N configurations, each (N, M).

    motion_error: ||G||, eqs. (15)-(16); inf where unresolved or Jhat singular.
    port_force_error: |F_p/EI estimate / true - 1|, eq. (11) (inf if not finite).
    port_position_error: |p_p estimate - p_p|, m, eq. (8) (inf if not finite).
    resolved: the flexion model located the port from the noisy poses.
    """

    motion_error: np.ndarray
    port_force_error: np.ndarray
    port_position_error: np.ndarray
    resolved: np.ndarray


def evaluate_noise(config: Configurations, j_true: np.ndarray, half_widths: np.ndarray,
                   unit_offsets: np.ndarray) -> NoisySamples:
    """The metrics at the noisy poses p + u * half_widths.

    config: N configurations; j_true: (N, 2, 2) noise-free J_i.
    half_widths: (6,).  unit_offsets: (M, 6) shared by all configurations or
    (N, M, 6) per configuration, entries in [-1, 1].
    """
    n = len(config)
    u = np.asarray(unit_offsets, dtype=float)
    u = np.broadcast_to(u, (n, *u.shape)) if u.ndim == 2 else u
    m = u.shape[1]
    noise = (u * half_widths).reshape(n * m, 6)
    wrist = np.repeat(config.wrist_pose, m, axis=0) + noise[:, :3]
    tip = np.repeat(config.tip_pose, m, axis=0) + noise[:, 3:]
    jt = np.repeat(j_true, m, axis=0)
    c_true = np.repeat(config.port_force_over_ei, m)
    port_true = np.repeat(config.port_position, m, axis=0)
    g = np.full(n * m, np.inf)
    c_err = np.full(n * m, np.inf)
    p_err = np.full(n * m, np.inf)
    resolved = np.zeros(n * m, dtype=bool)
    for s in range(0, n * m, CHUNK_ROWS):
        sl = slice(s, min(s + CHUNK_ROWS, n * m))
        j_est, info = planar.flexion_jacobian(wrist[sl], tip[sl], config.length,
                                               return_info=True)
        ok = info.valid & np.isfinite(j_est).all(axis=(1, 2))
        idx = np.flatnonzero(ok) + s
        if idx.size:
            g[idx] = planar.motion_error(jt[idx], j_est[ok])  # eqs. (15)-(16); inf if singular
        resolved[sl] = ok
        est = info.estimate
        ce = np.abs(est.port_force_over_ei / c_true[sl] - 1.0)
        pe = np.hypot(*(est.port_position - port_true[sl]).T)
        c_err[sl] = np.where(np.isfinite(ce), ce, np.inf)
        p_err[sl] = np.where(np.isfinite(pe), pe, np.inf)
    shape = (n, m)
    return NoisySamples(g.reshape(shape), c_err.reshape(shape), p_err.reshape(shape),
                        resolved.reshape(shape))


@dataclass(frozen=True)
class WorstCase:
    """The worst case over the noise box per configuration, each (N,) unless noted.

    vertex: max ||G|| over the 64 vertices.  random: max over the random
    interior points.  optimized: max found by the local optimiser (NaN where
    it was not run: the vertex maximum is already inf, or optimize=False).
    box: the largest of the three (the reported worst case).
    argmax_unit: (N, 6) unit noise offset of ``box``.  at_vertex: the box
    maximum is attained at a vertex (no interior or optimised point exceeds
    the vertex maximum by more than a relative 1e-9).
    optimizer_gain: optimized / vertex - 1 (NaN where not run).
    port_force_error, port_position_error: the worst of those metrics over
    the vertices and random points (the optimiser chases ||G|| only).
    resolved_fraction: share of vertex and random samples the model resolved.
    """

    vertex: np.ndarray
    random: np.ndarray
    optimized: np.ndarray
    box: np.ndarray
    argmax_unit: np.ndarray
    at_vertex: np.ndarray
    optimizer_gain: np.ndarray
    port_force_error: np.ndarray
    port_position_error: np.ndarray
    resolved_fraction: np.ndarray


def maximize_over_box(values: Callable[[np.ndarray], np.ndarray], starts, *,
                      max_iter: int = 40, step: float = 1e-6) -> tuple[float, np.ndarray]:
    """Local maximum of a function over the unit box [-1, 1]^D, from several starts (D = the
    starts' width: 6 for the planar noise, 12 for the 3-D study).

    values: vectorised function (K, D) -> (K,) (here ||G||, possibly inf).
    starts: (S, D) starting points.  L-BFGS-B on -log(value) with bounds,
    gradients by central differences evaluated as one batch of 2 D + 1 points
    (one-sided at the bounds).  Returns the largest value seen at any
    evaluated point (inf if one was unresolvable) and that point.
    """
    starts = np.atleast_2d(np.asarray(starts, dtype=float))
    dim = starts.shape[1]
    eye = np.eye(dim)
    best = {"value": -np.inf, "u": starts[0].copy()}

    def fun(u):
        pts = np.vstack([u, np.clip(u + step * eye, -1, 1), np.clip(u - step * eye, -1, 1)])
        g = np.asarray(values(pts), dtype=float)
        i = int(np.argmax(g))
        if g[i] > best["value"]:
            best["value"], best["u"] = float(g[i]), pts[i].copy()
        f = -np.log(np.clip(g, 1e-300, _OBJECTIVE_CAP))
        h = np.diag(pts[1:dim + 1] - pts[dim + 1:])
        return f[0], (f[1:dim + 1] - f[dim + 1:]) / h

    for x0 in starts:
        minimize(fun, x0, jac=True, method="L-BFGS-B", bounds=[(-1.0, 1.0)] * dim,
                 options={"maxiter": max_iter})
    return best["value"], best["u"]


def worst_case_over_box(config: Configurations, j_true: np.ndarray, level: NoiseLevel, *,
                        n_random: int = 2000, n_starts: int = 3, optimize: bool = True,
                        rng: np.random.Generator | None = None, max_iter: int = 40,
                        progress: Callable[[str], None] | None = None,
                        label: str = "") -> WorstCase:
    """Max ||G|| over the noise box: 64 vertices, n_random interior points, local optimiser.

    The optimiser (L-BFGS-B with bounds [-1, 1]^6 on log ||G||, finite-difference
    gradients) starts from the n_starts - 1 best samples and the best interior
    random sample of each configuration.  progress, if given, receives
    "<label>: depth i/N" lines during the optimisation.
    """
    rng = np.random.default_rng(0) if rng is None else rng
    n = len(config)
    hw = level.half_widths(config.length)
    vertices = box_vertices()
    interior = rng.uniform(-1, 1, size=(n, n_random, 6))
    vs = evaluate_noise(config, j_true, hw, vertices)
    rs = evaluate_noise(config, j_true, hw, interior) if n_random else None
    vertex = vs.motion_error.max(axis=1)
    random = rs.motion_error.max(axis=1) if rs is not None else np.full(n, -np.inf)
    optimized = np.full(n, np.nan)
    box = np.maximum(vertex, random)
    argmax = np.where((vertex >= random)[:, None], vertices[np.argmax(vs.motion_error, axis=1)],
                      interior[np.arange(n), np.argmax(rs.motion_error, axis=1)]
                      if rs is not None else 0.0)
    if optimize:
        every = max(1, n // 10)
        for i in range(n):
            if progress and (i % every == 0 or i == n - 1):
                progress(f"{label}: depth {i + 1}/{n}")
            if not np.isfinite(vertex[i]):
                continue
            cfg = config.take([i])
            starts = [vertices[j] for j in np.argsort(vs.motion_error[i])[::-1][: max(0, n_starts - 1)]]
            if rs is not None:
                starts.append(interior[i, int(np.argmax(rs.motion_error[i]))])
            jt_i = j_true[i:i + 1]
            value, u_best = maximize_over_box(
                lambda pts, c=cfg, j=jt_i: evaluate_noise(c, j, hw, pts).motion_error[0],
                np.array(starts), max_iter=max_iter)
            optimized[i] = value
            if value > box[i]:
                box[i], argmax[i] = value, u_best
    tol = 1e-9
    at_vertex = ~(box > vertex * (1 + tol))
    gain = optimized / vertex - 1.0
    samples_c = [vs.port_force_error] + ([rs.port_force_error] if rs is not None else [])
    samples_p = [vs.port_position_error] + ([rs.port_position_error] if rs is not None else [])
    resolved = np.concatenate([vs.resolved] + ([rs.resolved] if rs is not None else []), axis=1)
    return WorstCase(vertex, random, optimized, box, argmax, at_vertex, gain,
                     np.concatenate(samples_c, axis=1).max(axis=1),
                     np.concatenate(samples_p, axis=1).max(axis=1), resolved.mean(axis=1))


def vertex_worst_case_at(r_over_length, level: NoiseLevel, *, length: float,
                         tip_force_over_ei: float, rotation_rad: float = 0.0) -> np.ndarray:
    """Max ||G|| over the 64 vertices at the given depths (N,): the band criterion."""
    from flexjac.reproduce.geometry import true_flexion_jacobian

    config = configurations_at_depths(r_over_length, length=length,
                                      tip_force_over_ei=tip_force_over_ei,
                                      rotation_rad=rotation_rad)
    j_true = true_flexion_jacobian(config)
    return evaluate_noise(config, j_true, level.half_widths(length),
                          box_vertices()).motion_error.max(axis=1)


def convergent_bands(grid, values, *, refine: Callable[[np.ndarray], np.ndarray] | None = None,
                     threshold: float = 1.0, bisection_steps: int = 30) -> list[tuple[float, float]]:
    """The intervals of ``grid`` where ``values`` < threshold, with refined edges.

    grid: (K,) increasing r/L.  values: (K,) worst-case ||G|| (inf allowed).
    refine: if given, a vectorised function r/L (E,) -> values (E,) used to
    bisect every edge between its two grid points (all edges in one batch
    per step); otherwise edges are interpolated linearly in log ||G|| (the
    midpoint when one side is inf).  A band touching the end of the grid
    ends at that grid point.
    """
    x = np.asarray(grid, dtype=float)
    v = np.asarray(values, dtype=float)
    below = v < threshold
    edges = []  # (x_lo, x_hi, kind): kind "rise" (below -> above) or "fall"
    for k in range(len(x) - 1):
        if below[k] != below[k + 1]:
            edges.append([x[k], x[k + 1], "fall" if below[k + 1] else "rise"])
    if edges and refine is not None:
        lo = np.array([e[0] for e in edges])
        hi = np.array([e[1] for e in edges])
        lo_below = np.array([e[2] == "rise" for e in edges])
        for _ in range(bisection_steps):
            mid = 0.5 * (lo + hi)
            mid_below = refine(mid) < threshold
            same = mid_below == lo_below
            lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
        crossing = 0.5 * (lo + hi)
    else:
        crossing = []
        for k, (x0, x1, _) in zip(np.flatnonzero(below[:-1] != below[1:]), edges):
            v0, v1 = v[k], v[k + 1]
            if np.isfinite(v0) and np.isfinite(v1) and v0 > 0 and v1 > 0:
                t = (np.log(threshold) - np.log(v0)) / (np.log(v1) - np.log(v0))
                crossing.append(x0 + t * (x1 - x0))
            else:
                crossing.append(0.5 * (x0 + x1))
    bands, start = [], (x[0] if below[0] else None)
    for (_, _, kind), xc in zip(edges, crossing):
        if kind == "fall":
            start = float(xc)
        else:
            bands.append((float(start), float(xc)))
            start = None
    if start is not None:
        bands.append((float(start), float(x[-1])))
    return bands
