"""Static, geometrically exact 3-D elastica through a port: the 3-D truth simulator.

It stands apart from the model it judges: it imports only the standard library and
numpy (never ``flexjac`` model code, ``derive`` or ``generated``).

Physics (SI units, one fixed world frame)
-----------------------------------------
A Kirchhoff rod, inextensible and unshearable, isotropic bending stiffness
``kappa * EI`` [N m^2], length ``L`` [m], from the wrist (s = 0) to the tip (s = L).
State along s: position ``r`` [m], unit tangent ``t``, internal moment ``m`` [N m]
(``m = kappa EI t x t'``), and the wrist sensor's x axis ``d1`` (a unit vector normal
to ``t``).  ``n(s)`` [N], the force the distal part exerts on the proximal part, is known
in closed form once the port force ``F_p`` is (the only loads are the tip force ``f_t``,
the port force at the unknown arc length ``a`` and the uniform load ``q`` along world -z)::

    n(s) = f_t + (0, 0, -q) (L - s) + [s < a] F_p
    r' = t,   t' = (m x t) / (kappa EI),   m' = n x t,   d1' = (m / (kappa EI)) x d1.

Every load acts on the centerline, so no twisting moment arises: ``m . t`` is conserved
(d/ds (m.t) = (n x t).t + m.(m x t)/EI = 0) and zero from the wrist on.  An isotropic rod
without twisting moment has no twist, so its material frame is parallel transported along
the centerline: ``d1`` turns with the Darboux vector ``t x t' = m / EI``, and the tip
sensor frame is the wrist sensor frame carried along the shaft (the sensors' +z is the
tangent from wrist toward tip, x = d1, y = t x d1).

Boundary conditions: wrist a spherical pin, ``r(0) = p_w`` and ``m(0) = 0`` (the tangent
free: 2 unknowns), or a clamp (``t(0)`` given, ``m(0)`` normal to it unknown: 2
unknowns); the port frictionless, ``r(a) = p_p + F_on_port / k`` (``F_on_port = -F_p``;
rigid when k is None) and ``F_p . t(a) = 0``; the tip free, ``m(L) = 0`` (two components:
the one along ``t(L)`` is zero already).  Unknowns ``(u1, u2, a, F_p)``: six, for six
conditions.  Shooting from the wrist with fixed-step RK4 per segment [0, a], [a, L]
(smooth in ``a``), vectorised over a batch; damped Newton with a forward-difference 6x6
Jacobian from the straight shaft through the port, load continuation for hard cases
(:mod:`flexjac_truth.newton`, shared with the planar rod).
The shape is solved in 3-D as it is (gravity out of the plane of the tip force bends the
shaft out of that plane), never by superposing planar solutions.

Reactions are loads *on the shaft*: ``wrist_force = -n(0)``, ``wrist_moment = -m(0)``
(about the wrist point), so ``wrist_force + port_force + tip_force + (0, 0, -q L) = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .inputs import as_col, check_reach, port_compliance, shaft_columns
from .newton import Shooting, solve

STEPS_PER_SEGMENT = 48
_MAX_NEWTON = 30
_N_UNKNOWN = 6


class Elastica3DError(ValueError):
    """No static solution exists, the request is malformed, or the solver found none."""


@dataclass(frozen=True)
class Elastica3DBatch:
    """Solutions of N 3-D elastica problems (world frame, SI units; loads on the shaft).

    Per sample (leading axis N): ``tip`` (N, 3) [m], ``tip_tangent``, ``wrist_tangent``
    (N, 3) unit; ``wrist_x_axis``, ``tip_x_axis`` (N, 3): the sensor x axis d1 at both
    ends (parallel transported); ``a`` (N,) [m] the port arc length; ``port_force``,
    ``port_position`` (actual), ``wrist_force`` [N], ``wrist_moment`` [N m] (N, 3);
    ``converged`` (N,) bool; ``max_residual`` (N,) scaled.  The shape: ``shape_s`` (N, K)
    arc lengths (K = 2 steps + 1; node ``port_index`` is the port), ``shape_r``,
    ``shape_t``, ``shape_d1`` (N, K, 3) positions, tangents, sensor x axes.
    """

    tip: np.ndarray
    tip_tangent: np.ndarray
    wrist_tangent: np.ndarray
    wrist_x_axis: np.ndarray
    tip_x_axis: np.ndarray
    a: np.ndarray
    port_force: np.ndarray
    port_position: np.ndarray
    wrist_force: np.ndarray
    wrist_moment: np.ndarray
    converged: np.ndarray
    max_residual: np.ndarray
    shape_s: np.ndarray
    shape_r: np.ndarray
    shape_t: np.ndarray
    shape_d1: np.ndarray
    port_index: int


def _as_vectors(value, n: int, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape[-1:] != (3,) or arr.ndim > 2:
        raise Elastica3DError(f"{name} must have shape (3,) or (N, 3), got {arr.shape}")
    try:
        arr = np.broadcast_to(arr, (n, 3)).copy()
    except ValueError:
        raise Elastica3DError(f"{name} has {arr.shape[0]} rows, expected {n}") from None
    if not np.all(np.isfinite(arr)):
        raise Elastica3DError(f"{name} must be finite")
    return arr


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def normal_basis(t: np.ndarray, hint: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors (N, 3) completing unit ``t`` (N, 3) to a right-handed frame
    (v1, v2, t): v1 along ``hint`` x t (default hint world +z, world +x where t is near z)."""
    hint = np.broadcast_to(np.array([0.0, 0.0, 1.0]) if hint is None else hint, t.shape)
    v1 = np.cross(hint, t)
    weak = np.linalg.norm(v1, axis=1) < 1e-3
    v1[weak] = np.cross(np.array([1.0, 0.0, 0.0]), t[weak])
    v1 = _unit(v1)
    return v1, np.cross(t, v1)


def _rates(t, m, d1, nvec, inv_ei):
    w = m * inv_ei[:, None]  # Darboux vector t x t' of the twist-free frame
    return t, np.cross(w, t), np.cross(nvec, t), np.cross(w, d1)


def _integrate(state, s0, h, steps, n_const, qz, length, inv_ei, record=None):
    """RK4 over ``steps`` steps of size h (N,); n(s) = n_const + (0, 0, -q (L - s))."""
    r, t, m, d1 = state
    z = np.array([0.0, 0.0, 1.0])

    def force(s):
        return n_const - (qz * (length - s))[:, None] * z

    for _ in range(steps):
        n_a, n_b, n_c = force(s0), force(s0 + 0.5 * h), force(s0 + h)
        k1 = _rates(t, m, d1, n_a, inv_ei)
        y2 = [v + (0.5 * h)[:, None] * k for v, k in zip((r, t, m, d1), k1, strict=True)]
        k2 = _rates(*y2[1:], n_b, inv_ei)
        y3 = [v + (0.5 * h)[:, None] * k for v, k in zip((r, t, m, d1), k2, strict=True)]
        k3 = _rates(*y3[1:], n_b, inv_ei)
        y4 = [v + h[:, None] * k for v, k in zip((r, t, m, d1), k3, strict=True)]
        k4 = _rates(*y4[1:], n_c, inv_ei)
        h6 = (h / 6.0)[:, None]
        r, t, m, d1 = (v + h6 * (a1 + 2 * a2 + 2 * a3 + a4)
                       for v, a1, a2, a3, a4 in zip((r, t, m, d1), k1, k2, k3, k4, strict=True))
        # keep the frame orthonormal (RK4 drifts at O(h^5)): a smooth projection
        t = _unit(t)
        d1 = _unit(d1 - np.sum(d1 * t, axis=1, keepdims=True) * t)
        s0 = s0 + h
        if record is not None:
            record.append((s0, r, t, m, d1))
    return r, t, m, d1


def _start(u, p):
    """Wrist tangent, moment and sensor x axis from the unknowns u (N, 6)."""
    v1, v2, base = p["v1"], p["v2"], p["base"]
    clamp = p["clamp"][:, None]
    t_pin = _unit(base + u[:, 0:1] * v1 + u[:, 1:2] * v2)
    t0 = np.where(clamp, base, t_pin)
    m_scale = (p["f_scale"] * p["L"])[:, None]
    m0 = np.where(clamp, m_scale * (u[:, 0:1] * v1 + u[:, 1:2] * v2), 0.0)
    # the sensor x axis: the reference axis normal to the wrist tangent, turned by the roll
    r1, r2 = normal_basis(t0, p["hint"])
    d1 = np.cos(p["roll"])[:, None] * r1 + np.sin(p["roll"])[:, None] * r2
    return t0, m0, d1


def _shoot(u, p, steps, record=None):
    """Scaled residual (N, 6) of the shooting conditions for unknowns u (N, 6)."""
    length = p["L"]
    t0, m0, d1 = _start(u, p)
    a, fp = u[:, 2], u[:, 3:6]
    r0 = p["wrist"]
    if record is not None:
        record.append((np.zeros_like(a), r0, t0, m0, d1))
    r_a, t_a, m_a, d_a = _integrate((r0, t0, m0, d1), np.zeros_like(a), a / steps, steps,
                                    p["ft"] + fp, p["q"], length, p["inv_ei"], record)
    _, t_l, m_l, _ = _integrate((r_a, t_a, m_a, d_a), a, (length - a) / steps, steps,
                                p["ft"], p["q"], length, p["inv_ei"], record)
    port = p["port"] - fp * p["inv_k"][:, None]
    f_scale = p["f_scale"]
    # m(L) . t(L) = 0 already (conserved), so m(L) = 0 iff its components along v1, v2 (normal
    # to the wrist-to-port line) vanish, as long as the tip has not turned by 90 degrees
    w1, w2 = p["v1"], p["v2"]
    m_scale = f_scale * length
    return np.concatenate([
        (r_a - port) / length[:, None],
        (np.sum(fp * t_a, axis=1) / f_scale)[:, None],
        (np.sum(m_l * w1, axis=1) / m_scale)[:, None],
        (np.sum(m_l * w2, axis=1) / m_scale)[:, None]], axis=1)


def _fd_steps(p: dict) -> np.ndarray:
    """Forward-difference steps (N, 6) of the unknowns (u1, u2, a, F_p)."""
    n = len(p["L"])
    return np.column_stack([np.full(n, 1e-7), np.full(n, 1e-7), 1e-7 * p["L"],
                            *(1e-7 * p["f_scale"] for _ in range(3))])


def _problem(steps: int) -> Shooting:
    return Shooting(
        residual=lambda u, p: _shoot(u, p, steps), fd_steps=_fd_steps,
        initial_guess=_initial_guess, loads=("ft", "q"), angle_columns=slice(0, 2),
        arc_column=2, max_iter=_MAX_NEWTON)


def _initial_guess(p, load_factor=1.0):
    """Straight shaft from the wrist through the port; the port force balancing the moments
    of the tip force and the distributed load about the wrist (normal to the shaft)."""
    e, dist, length = p["base"], p["dist"], p["L"]
    load = load_factor * (length[:, None] * p["ft"]
                          - (0.5 * length**2 * p["q"])[:, None] * np.array([0.0, 0.0, 1.0]))
    # moment about the wrist: L e x f_t + (L^2/2) e x q_vec + d e x F_p = 0, F_p normal to e
    perp = load - np.sum(load * e, axis=1, keepdims=True) * e
    fp = -perp / dist[:, None]
    u = np.zeros((len(dist), _N_UNKNOWN))
    u[:, 2], u[:, 3:6] = dist, fp
    return u


def solve_elastica3d_batch(
    wrist: np.ndarray,
    port: np.ndarray,
    tip_force: np.ndarray,
    *,
    length: float | np.ndarray,
    ei: float | np.ndarray,
    stiffness_scale: float | np.ndarray = 1.0,
    distributed_load: float | np.ndarray = 0.0,
    port_stiffness: float | np.ndarray | None = None,
    clamp_direction: np.ndarray | None = None,
    wrist_roll: float | np.ndarray = 0.0,
    roll_hint: np.ndarray | None = None,
    steps: int = STEPS_PER_SEGMENT,
) -> Elastica3DBatch:
    """Solve N independent 3-D elastica problems at once.

    wrist, port (the calibrated port), tip_force: (N, 3) or (3,) [m, m, N], world frame.
    length [m], ei (nominal EI) [N m^2], stiffness_scale (kappa: true stiffness kappa EI),
    distributed_load q [N/m, along world -z]: scalars or (N,).  port_stiffness k [N/m]:
    None for a rigid port.  clamp_direction (N, 3) or None: the clamped wrist tangent (rows
    of NaN mean pin).  wrist_roll [rad] (scalar or (N,)): the wrist sensor's x axis is
    ``cos(roll) v1 + sin(roll) v2`` with (v1, v2) = :func:`normal_basis` of the solved wrist
    tangent and ``roll_hint`` (default world +z: v1 along hint x t); the mechanics does not
    depend on it (a pin and a frictionless port leave the spin about the shaft free).
    Raises :class:`Elastica3DError` when a port is out of reach; samples that fail to
    converge are flagged in ``converged``.
    """
    n = max(np.atleast_2d(v).shape[0] for v in (wrist, port, tip_force))
    wrist = _as_vectors(wrist, n, "wrist")
    port = _as_vectors(port, n, "port")
    force = _as_vectors(tip_force, n, "tip_force")
    length, ei_eff, q = shaft_columns(length, ei, stiffness_scale, distributed_load, n,
                                      Elastica3DError)
    inv_k = port_compliance(port_stiffness, n, Elastica3DError)
    delta = port - wrist
    dist = np.linalg.norm(delta, axis=1)
    check_reach(dist, length, Elastica3DError)
    base = delta / dist[:, None]
    clamp = np.zeros(n, dtype=bool)
    if clamp_direction is not None:
        cd = np.broadcast_to(np.asarray(clamp_direction, dtype=float), (n, 3)).copy()
        clamp = np.all(np.isfinite(cd), axis=1)
        if np.any(np.linalg.norm(cd[clamp], axis=1) == 0):
            raise Elastica3DError("clamp_direction rows must be nonzero (or NaN for a pin)")
        base[clamp] = _unit(cd[clamp])
    hint = np.broadcast_to(np.array([0.0, 0.0, 1.0]) if roll_hint is None
                           else np.asarray(roll_hint, dtype=float), (n, 3)).copy()
    v1, v2 = normal_basis(base, hint)
    f_scale = np.linalg.norm(force, axis=1) + np.abs(q) * length + 1e-6 * ei_eff / length**2
    p = {"wrist": wrist, "port": port, "ft": force, "q": q, "L": length,
         "inv_ei": 1.0 / ei_eff, "inv_k": inv_k, "clamp": clamp, "base": base, "v1": v1,
         "v2": v2, "dist": dist, "f_scale": f_scale, "hint": hint,
         "roll": as_col(wrist_roll, n, "wrist_roll", Elastica3DError)}
    u, res, ok = solve(_problem(steps), p)
    return _collect(u, res, ok, p, steps)


def _collect(u, res, ok, p, steps) -> Elastica3DBatch:
    record: list = []
    _shoot(u, p, steps, record)
    s = np.stack([np.broadcast_to(rec[0], u[:, 0].shape) for rec in record], axis=1)
    r, t, m, d1 = (np.stack([rec[i] for rec in record], axis=1) for i in range(1, 5))
    s[:, steps], s[:, -1] = u[:, 2], p["L"]  # exact node positions despite round-off
    fp = u[:, 3:6]
    n0 = p["ft"] + fp - (p["q"] * p["L"])[:, None] * np.array([0.0, 0.0, 1.0])
    return Elastica3DBatch(
        tip=r[:, -1], tip_tangent=t[:, -1], wrist_tangent=t[:, 0], wrist_x_axis=d1[:, 0],
        tip_x_axis=d1[:, -1], a=u[:, 2].copy(), port_force=fp.copy(),
        port_position=p["port"] - fp * p["inv_k"][:, None], wrist_force=-n0,
        wrist_moment=-m[:, 0], converged=ok, max_residual=np.max(np.abs(res), axis=1),
        shape_s=s, shape_r=r, shape_t=t, shape_d1=d1, port_index=steps)
