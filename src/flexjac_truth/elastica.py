"""Static, geometrically exact planar elastica through a port: the truth simulator.

This module stands apart from the model it judges: it imports only the
standard library and numpy (never ``flexjac`` model code, ``derive`` or
``generated``).

Physics (SI units, one fixed planar world frame)
------------------------------------------------
An inextensible rod of length ``L`` [m] and bending stiffness
``kappa * EI`` [N m^2] runs from the wrist (arc length s = 0) to the tip
(s = L).  State along s: position ``(x, y)`` [m], tangent angle ``theta``
[rad, counter-clockwise from world +x], internal moment ``m`` [N m] with
``m = kappa * EI * theta'``.  ``n(s)`` [N] is the internal force that the
distal part (s' > s) exerts on the proximal part; it is known in closed
form once the port force is::

    n(s) = f_t + q_vec * (L - s) + [s < a] * F_p,      q_vec = (0, -q)
    x' = cos(theta),  y' = sin(theta),  theta' = m / (kappa EI w(s / L)),
    m' = n_x sin(theta) - n_y cos(theta).

Loads: tip force ``f_t`` at s = L (free end, m(L) = 0); the port force
``F_p`` on the shaft at the unknown arc length ``a`` where the shaft passes
through the port (frictionless, so ``F_p`` is normal to the shaft there);
an optional uniform load ``q`` [N/m] in world -y along the whole shaft.
The stiffness is uniform (w = 1) unless an ``ei_profile`` w gives its
dimensionless multiplier along the shaft (a tapered shaft).
A compliant port of stiffness ``k`` [N/m] sits at ``p_p + F_on_port / k``
with ``F_on_port = -F_p``.  The wrist is a pin (m(0) = 0, ``theta_w``
unknown) or a clamp (``theta_w`` given, the wrist transmits a moment).

Numerics: shooting from the wrist.  Unknowns ``u = (u0, a, F_px, F_py)``
with ``u0 = theta_w`` (pin) or ``u0 = m(0)`` (clamp); conditions ``x(a),
y(a)`` on the port, ``F_p . t(a) = 0`` and ``m(L) = 0``.  Each segment
[0, a] and [a, L] is integrated with a fixed number of classical RK4 steps
(so the residual is a smooth function of ``a``), vectorised over a batch of
samples; the 4x4 Jacobian is by forward differences inside the same batch;
a damped Newton iteration starts from the straight shaft through the port
and falls back to load continuation for hard cases (:mod:`flexjac_truth.newton`,
shared with the 3-D rod).

Reactions are reported as loads *on the shaft*: ``wrist_force = -n(0)``,
``wrist_moment = -m(0)`` (counter-clockwise positive), so that
``wrist_force + port_force + tip_force + (0, -q L) = 0``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .inputs import as_col, check_reach, port_compliance, shaft_columns
from .newton import Shooting, solve

STEPS_PER_SEGMENT = 48
#: EI multiplier w(s / L) > 0 of a non-uniform shaft, given the normalised arc length (array)
EIProfile = Callable[[np.ndarray], np.ndarray]
_PROFILE_CHECK_NODES = 257  # where an ei_profile is checked positive and finite before solving
_MAX_NEWTON = 25


class ElasticaError(ValueError):
    """No static solution exists, or the solver could not find it."""


@dataclass(frozen=True)
class ElasticaBatch:
    """Solutions of N elastica problems; every array has leading shape (N,).

    Positions [m] and angles [rad] in the world frame, forces [N] and the
    wrist moment [N m] are loads acting on the shaft.  ``shape_s`` (N, K)
    are arc lengths of the recorded nodes (``K = 2 * steps + 1``; node
    ``steps`` is the port), with positions ``shape_x``, ``shape_y`` and
    tangent angles ``shape_theta``.
    """

    x_t: np.ndarray
    y_t: np.ndarray
    theta_t: np.ndarray
    theta_w: np.ndarray
    a: np.ndarray
    port_force: np.ndarray  # (N, 2) on the shaft
    port_position: np.ndarray  # (N, 2) actual (displaced if compliant)
    wrist_force: np.ndarray  # (N, 2) on the shaft
    wrist_moment: np.ndarray  # (N,) on the shaft, CCW positive
    converged: np.ndarray  # (N,) bool
    max_residual: np.ndarray  # (N,) scaled
    shape_s: np.ndarray
    shape_x: np.ndarray
    shape_y: np.ndarray
    shape_theta: np.ndarray
    port_index: int  # shape node at s = a


@dataclass(frozen=True)
class ElasticaSolution:
    """One static solution.  See :class:`ElasticaBatch` for units and frames."""

    x_t: float
    y_t: float
    theta_t: float
    theta_w: float
    a: float
    port_force: np.ndarray  # (2,) on the shaft [N]
    port_position: np.ndarray  # (2,) actual port position [m]
    wrist_force: np.ndarray  # (2,) on the shaft [N]
    wrist_moment: float  # on the shaft [N m], CCW positive
    converged: bool
    max_residual: float
    shape_s: np.ndarray  # (K,) arc length [m]
    shape_x: np.ndarray  # (K,)
    shape_y: np.ndarray  # (K,)
    shape_theta: np.ndarray  # (K,)
    port_index: int  # shape node at s = a: shape_s[port_index] == a

    def shape(self, s: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Positions (x(s), y(s)) [m] at arc lengths ``s`` in [0, L] (cubic Hermite)."""
        s = np.asarray(s, dtype=float)
        nodes = self.shape_s
        i = np.clip(np.searchsorted(nodes, s, side="right") - 1, 0, len(nodes) - 2)
        h = nodes[i + 1] - nodes[i]
        t = np.where(h > 0, (s - nodes[i]) / np.where(h > 0, h, 1.0), 0.0)
        h00, h10 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t
        h01, h11 = -2 * t**3 + 3 * t**2, t**3 - t**2
        th0, th1 = self.shape_theta[i], self.shape_theta[i + 1]
        x = (h00 * self.shape_x[i] + h10 * h * np.cos(th0)
             + h01 * self.shape_x[i + 1] + h11 * h * np.cos(th1))
        y = (h00 * self.shape_y[i] + h10 * h * np.sin(th0)
             + h01 * self.shape_y[i + 1] + h11 * h * np.sin(th1))
        return x, y

    @property
    def tip_position(self) -> np.ndarray:
        """(x_t, y_t) [m]."""
        return np.array([self.x_t, self.y_t])


def _as_pairs(value, n: int, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape[-1:] != (2,):
        raise ElasticaError(f"{name} must have shape (2,) or (N, 2), got {arr.shape}")
    arr = np.broadcast_to(arr, (n, 2)).copy()
    if not np.all(np.isfinite(arr)):
        raise ElasticaError(f"{name} must be finite")
    return arr


def _integrate(x, y, th, m, s0, h, steps, nx, ny0, q, length, inv_ei, record=None,
               ei_profile: EIProfile | None = None):
    """RK4 over ``steps`` steps of size h (arrays); n_y(s) = ny0 - q (L - s); 1 / EI at each
    stage's arc length divided by ``ei_profile(s / L)`` (None: uniform, inv_ei throughout)."""
    i_a = i_b = i_c = inv_ei
    for _ in range(steps):
        ny_a = ny0 - q * (length - s0)
        ny_b = ny_a + q * (0.5 * h)
        ny_c = ny_a + q * h
        if ei_profile is not None:
            i_a, i_b, i_c = (inv_ei / ei_profile(s / length) for s in (s0, s0 + 0.5 * h, s0 + h))
        c1, s1 = np.cos(th), np.sin(th)
        dth1, dm1 = m * i_a, nx * s1 - ny_a * c1
        th2, m2 = th + 0.5 * h * dth1, m + 0.5 * h * dm1
        c2, s2 = np.cos(th2), np.sin(th2)
        dth2, dm2 = m2 * i_b, nx * s2 - ny_b * c2
        th3, m3 = th + 0.5 * h * dth2, m + 0.5 * h * dm2
        c3, s3 = np.cos(th3), np.sin(th3)
        dth3, dm3 = m3 * i_b, nx * s3 - ny_b * c3
        th4, m4 = th + h * dth3, m + h * dm3
        c4, s4 = np.cos(th4), np.sin(th4)
        dth4, dm4 = m4 * i_c, nx * s4 - ny_c * c4
        h6 = h / 6.0
        x = x + h6 * (c1 + 2 * c2 + 2 * c3 + c4)
        y = y + h6 * (s1 + 2 * s2 + 2 * s3 + s4)
        th = th + h6 * (dth1 + 2 * dth2 + 2 * dth3 + dth4)
        m = m + h6 * (dm1 + 2 * dm2 + 2 * dm3 + dm4)
        s0 = s0 + h
        if record is not None:
            record.append((s0, x, y, th, m))
    return x, y, th, m


def _shoot(u, p, steps, record=None, ei_profile=None):
    """Scaled residual (N, 4) of the shooting conditions for unknowns u (N, 4)."""
    length, clamp = p["L"], p["clamp"]
    th0 = np.where(clamp, p["theta_clamp"], u[:, 0])
    m0 = np.where(clamp, u[:, 0], 0.0)
    a, fpx, fpy = u[:, 1], u[:, 2], u[:, 3]
    if record is not None:
        record.append((np.zeros_like(a), p["xw"], p["yw"], th0, m0))
    xa, ya, tha, ma = _integrate(p["xw"], p["yw"], th0, m0, 0.0, a / steps, steps,
                                 p["fx"] + fpx, p["fy"] + fpy, p["q"], length,
                                 p["inv_ei"], record, ei_profile)
    _, _, _, m_l = _integrate(xa, ya, tha, ma, a, (length - a) / steps, steps,
                              p["fx"], p["fy"], p["q"], length, p["inv_ei"], record, ei_profile)
    port_x = p["xp"] - fpx * p["inv_k"]
    port_y = p["yp"] - fpy * p["inv_k"]
    f_scale = p["f_scale"]
    return np.stack([(xa - port_x) / length, (ya - port_y) / length,
                     (fpx * np.cos(tha) + fpy * np.sin(tha)) / f_scale,
                     (m_l - p["mt"]) / (f_scale * length)], axis=1)


def _fd_steps(p: dict) -> np.ndarray:
    """Forward-difference steps (N, 4) of the unknowns (theta_w or m(0), a, F_px, F_py)."""
    n, length = len(p["L"]), p["L"]
    fd = np.stack([np.full(n, 1e-7), 1e-7 * length, 1e-7 * p["f_scale"],
                   1e-7 * p["f_scale"]], axis=1)
    fd[:, 0] = np.where(p["clamp"], 1e-7 * p["f_scale"] * length, 1e-7)
    return fd


def _problem(steps: int, ei_profile: EIProfile | None) -> Shooting:
    return Shooting(
        residual=lambda u, p: _shoot(u, p, steps, ei_profile=ei_profile),
        fd_steps=_fd_steps, initial_guess=_initial_guess, loads=("fx", "fy", "q", "mt"),
        angle_columns=slice(0, 1), arc_column=1, max_iter=_MAX_NEWTON)


def _initial_guess(p, load_factor=1.0):
    """Straight shaft from the wrist through the port, lever-balanced port force."""
    dx, dy = p["xp"] - p["xw"], p["yp"] - p["yw"]
    dist = np.hypot(dx, dy)
    ex, ey = dx / dist, dy / dist
    # moment about the wrist of tip force and distributed load, straight shaft
    moment = load_factor * (p["L"] * (ex * p["fy"] - ey * p["fx"])
                            - 0.5 * p["L"] ** 2 * p["q"] * ex + p["mt"])
    f_normal = -moment / dist  # port force along the normal (-ey, ex)
    u0 = np.where(p["clamp"], 0.0, np.arctan2(dy, dx))
    return np.stack([u0, dist, -ey * f_normal, ex * f_normal], axis=1)


def solve_elastica_batch(
    wrist: np.ndarray,
    port: np.ndarray,
    tip_force: np.ndarray,
    *,
    length: float | np.ndarray,
    ei: float | np.ndarray,
    stiffness_scale: float | np.ndarray = 1.0,
    clamp_angle: np.ndarray | float | None = None,
    distributed_load: float | np.ndarray = 0.0,
    port_stiffness: float | np.ndarray | None = None,
    steps: int = STEPS_PER_SEGMENT,
    tip_moment: float | np.ndarray = 0.0,
    ei_profile: EIProfile | None = None,
) -> ElasticaBatch:
    """Solve N independent elastica problems at once.

    wrist, port, tip_force: (N, 2) or (2,) [m, m, N], world frame; ``port``
    is the calibrated port position.  length [m], ei (nominal EI) [N m^2],
    stiffness_scale (kappa, true stiffness = kappa*EI), distributed_load q
    [N/m, acting in world -y]: scalars or (N,).  clamp_angle [rad]: None
    for a pinned wrist, else the clamped wrist tangent angle (scalar or
    (N,); NaN entries mean pin).  port_stiffness k [N/m]: None or inf for a
    rigid port.  tip_moment [N m, CCW]: a moment applied at the tip (m(L) = it instead of 0;
    e.g. a tendon-driven wrist).  ei_profile: None for a uniform shaft, else w with the
    bending stiffness at arc length s equal to stiffness_scale * ei * w(s / L) (w takes and
    returns arrays, must be > 0 on [0, 1]; e.g. a taper ``lambda u: 1 + g * (0.5 - u)``).
    Raises :class:`ElasticaError` when a port is out of reach or ``ei_profile`` is not
    positive; samples that fail to converge are flagged in ``converged``.
    """
    wrist = np.atleast_2d(np.asarray(wrist, dtype=float))
    n = max(wrist.shape[0], np.atleast_2d(port).shape[0], np.atleast_2d(tip_force).shape[0])
    wrist = _as_pairs(wrist, n, "wrist")
    port = _as_pairs(port, n, "port")
    force = _as_pairs(tip_force, n, "tip_force")
    length, ei_eff, q = shaft_columns(length, ei, stiffness_scale, distributed_load, n,
                                      ElasticaError)
    if ei_profile is not None:
        w = np.asarray(ei_profile(np.linspace(0.0, 1.0, _PROFILE_CHECK_NODES)), dtype=float)
        if not np.all(np.isfinite(w) & (w > 0)):
            raise ElasticaError("ei_profile must be finite and > 0 along the shaft, s / L in [0, 1]")
    theta_clamp = np.full(n, np.nan) if clamp_angle is None else np.broadcast_to(
        np.asarray(clamp_angle, dtype=float), (n,)).copy()
    clamp = np.isfinite(theta_clamp)
    inv_k = port_compliance(port_stiffness, n, ElasticaError)
    check_reach(np.hypot(*(port - wrist).T), length, ElasticaError)
    mt = as_col(tip_moment, n, "tip_moment", ElasticaError)
    p = {"xw": wrist[:, 0], "yw": wrist[:, 1], "xp": port[:, 0], "yp": port[:, 1],
         "fx": force[:, 0], "fy": force[:, 1], "q": q, "L": length,
         "inv_ei": 1.0 / ei_eff, "inv_k": inv_k, "clamp": clamp,
         "theta_clamp": np.where(clamp, theta_clamp, 0.0), "mt": mt,
         "f_scale": np.hypot(*force.T) + np.abs(q) * length + 1e-6 * ei_eff / length**2}
    p["f_scale"] = p["f_scale"] + np.abs(p["mt"]) / length
    u, res, ok = solve(_problem(steps, ei_profile), p)
    return _collect(u, res, ok, p, steps, ei_profile)


def _collect(u, res, ok, p, steps, ei_profile=None) -> ElasticaBatch:
    record: list = []
    _shoot(u, p, steps, record, ei_profile)
    s, x, y, th, m = (np.stack([r[i] * np.ones_like(u[:, 0]) for r in record], axis=1)
                      for i in range(5))
    s[:, steps], s[:, -1] = u[:, 1], p["L"]  # exact node positions despite round-off
    fp = u[:, 2:4]
    n0 = np.stack([p["fx"] + fp[:, 0], p["fy"] + fp[:, 1] - p["q"] * p["L"]], axis=1)
    port_position = np.stack([p["xp"], p["yp"]], axis=1) - fp * p["inv_k"][:, None]
    return ElasticaBatch(
        x_t=x[:, -1], y_t=y[:, -1], theta_t=th[:, -1], theta_w=th[:, 0], a=u[:, 1],
        port_force=fp.copy(), port_position=port_position, wrist_force=-n0,
        wrist_moment=0.0 - m[:, 0], converged=ok, max_residual=np.max(np.abs(res), axis=1),
        shape_s=s, shape_x=x, shape_y=y, shape_theta=th, port_index=steps)


def solve_elastica(
    wrist: np.ndarray,
    port: np.ndarray,
    tip_force: np.ndarray,
    *,
    length: float,
    ei: float,
    stiffness_scale: float = 1.0,
    wrist_angle: float | None = None,
    distributed_load: float = 0.0,
    port_stiffness: float | None = None,
    steps: int = STEPS_PER_SEGMENT,
    raise_on_failure: bool = True,
    ei_profile: EIProfile | None = None,
) -> ElasticaSolution:
    """Solve one elastica: wrist (2,) [m], calibrated port (2,) [m], tip force (2,) [N].

    ``wrist_angle=None`` pins the wrist; a value [rad] clamps it at that
    tangent angle.  Other arguments as in :func:`solve_elastica_batch`.
    Raises :class:`ElasticaError` if no solution exists or none is found
    (unless ``raise_on_failure=False``, then check ``converged``).
    """
    wrist, port, tip_force = (np.asarray(v, dtype=float).reshape(1, 2)
                              for v in (wrist, port, tip_force))
    batch = solve_elastica_batch(
        wrist, port, tip_force, length=length, ei=ei, stiffness_scale=stiffness_scale,
        clamp_angle=None if wrist_angle is None else float(wrist_angle),
        distributed_load=distributed_load, port_stiffness=port_stiffness, steps=steps,
        ei_profile=ei_profile)
    if raise_on_failure and not batch.converged[0]:
        raise ElasticaError(
            f"no static equilibrium found (scaled residual {batch.max_residual[0]:.3g}): the "
            "load may exceed what the shaft can carry through the port (buckling, or the "
            "shaft would have to leave the port)")
    return ElasticaSolution(
        x_t=float(batch.x_t[0]), y_t=float(batch.y_t[0]), theta_t=float(batch.theta_t[0]),
        theta_w=float(batch.theta_w[0]), a=float(batch.a[0]),
        port_force=batch.port_force[0], port_position=batch.port_position[0],
        wrist_force=batch.wrist_force[0], wrist_moment=float(batch.wrist_moment[0]),
        converged=bool(batch.converged[0]), max_residual=float(batch.max_residual[0]),
        shape_s=batch.shape_s[0], shape_x=batch.shape_x[0], shape_y=batch.shape_y[0],
        shape_theta=batch.shape_theta[0], port_index=batch.port_index)
