"""Geometrically exact (elastica) model of the shaft through the port: ``large_deflection``.

The dataset contract's ``large_deflection`` effect has no closed form: the
small-deflection beam of the paper (eqs. 1-2, with the effects of
derive/effects/effects.py) is replaced by Kirchhoff's planar rod, solved here
numerically at run time.  :func:`flexjac.load_model` calls :func:`predict`
when a model.toml names ``large_deflection``; ``flexjac diagnose`` calls
:func:`solve` to score it as a candidate.

Physics (SI units, one planar world frame).  An inextensible rod of length
L and stiffness kappa EI, arc length s from the wrist (s = 0) to the tip
(s = L); position (x, y), tangent angle theta, internal moment m = kappa EI
theta' and internal force n(s) (exerted by the distal part on the proximal
part).  Equilibrium: n' = -(distributed load), m' = n_x sin(theta) - n_y
cos(theta), with

    n(s) = f_t + (0, -q) (L - s) + [s < a] F_p,    F_p = f_n nu(theta(a)),

f_t the tip force, q the uniform load per length (world -y), F_p the port's
force on the shaft, normal to it at the port (nu = (-sin, cos) of the
tangent: the port is frictionless) at the unknown arc length a.  Boundary
conditions: m(L) = 0 (free tip); at the wrist either a pin (m(0) = 0) or a
clamp (theta(0) = recorded theta_w); the shaft passes through the port,
which sits at p_p - F_p / k when it is compliant (it yields along the force
the shaft exerts on it, -F_p).  The same optional effects as the linear
model: q (N/m), beta (rad, added to the recorded tip angle), kappa, 1/k.

Numerics (written independently of the truth simulator flexjac_truth, which
must stay the judge): shooting *from the port outward*.  Unknowns at the
port u = (theta(a), m(a), a, f_n); the distal segment [a, L] and the proximal
segment [a, 0] (integrated backwards) are each integrated with a fixed
number of classical RK4 steps; the four conditions are m(L) = 0, the
wrist's position (2) and the wrist condition.  Damped Newton with a
forward-difference Jacobian (batched with the rows), started from the
straight shaft through the port, with load continuation for rows that do
not converge.  Accuracy against the truth solver (48 RK4 steps per segment to
these 24): below 1e-7 L in position and 1e-6 rad in angle up to F L^2/EI = 2.5,
tip slopes of about 1 rad (tests/effects/test_elastica.py).  A Newton solve per row makes a
prediction far dearer than the linear model's compiled functions, which is why diagnose
screens large-deflection candidates (flexjac.diagnose.surrogate; docs/performance.md).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

STEPS_PER_SEGMENT = 24
TOLERANCE = 1e-12  # max scaled residual
MAX_NEWTON = 30


@dataclass(frozen=True)
class ElasticaPrediction:
    """Solutions for N rows (arrays (N,) unless said).

    tip_pose (N, 3): recorded tip pose (x_t, y_t, theta_t + beta), m, rad, world.
    wrist_angle: theta(0), rad, world.  port_arc_length: a, m.
    port_force_over_ei: F_p / EI (nominal EI), 1/m^2, positive when the port
    pushes the shaft toward -y_m (the paper's sign, eq. 1).
    converged: the Newton residual reached TOLERANCE with 0 < a < L.
    unknowns (N, 4): the scaled unknowns, a warm start for a nearby problem.
    """

    tip_pose: np.ndarray
    wrist_angle: np.ndarray
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    converged: np.ndarray
    unknowns: np.ndarray


def _rk4(x, y, th, m, s, h, steps, nx, ny0, q, length, inv_kei):
    """Integrate the rod ODE over ``steps`` RK4 steps of (signed) size h from arc length s.

    n_x = nx, n_y(s) = ny0 - q (L - s) (ny0: the s-independent part)."""
    for _ in range(steps):
        states = []
        dx = dy = dth = dm = 0.0
        for weight, frac in ((1.0, 0.0), (2.0, 0.5), (2.0, 0.5), (1.0, 1.0)):
            if frac == 0.0:
                th_k, m_k = th, m
            else:
                th_k, m_k = th + frac * h * states[-1][0], m + frac * h * states[-1][1]
            c, sn = np.cos(th_k), np.sin(th_k)
            ny = ny0 - q * (length - (s + frac * h))
            k_th, k_m = m_k * inv_kei, nx * sn - ny * c
            states.append((k_th, k_m))
            dx, dy = dx + weight * c, dy + weight * sn
            dth, dm = dth + weight * k_th, dm + weight * k_m
        h6 = h / 6.0
        x, y, th, m = x + h6 * dx, y + h6 * dy, th + h6 * dth, m + h6 * dm
        s = s + h
    return x, y, th, m


def _residual(v, p, steps):
    """Scaled shooting residual (N, 4) for scaled unknowns v (N, 4)."""
    L, fs = p["L"], p["fs"]
    th_a, m_a, a, f_n = v[:, 0], v[:, 1] * fs * L, v[:, 2] * L, v[:, 3] * fs
    nu_x, nu_y = -np.sin(th_a), np.cos(th_a)
    fpx, fpy = f_n * nu_x, f_n * nu_y
    xa, ya = p["xp"] - fpx * p["compliance"], p["yp"] - fpy * p["compliance"]
    _, _, _, m_tip = _rk4(xa, ya, th_a, m_a, a, (L - a) / steps, steps, p["fx"], p["fy"], p["q"], L,
                          p["inv_kei"])
    x0, y0, th0, m0 = _rk4(xa, ya, th_a, m_a, a, -a / steps, steps, p["fx"] + fpx, p["fy"] + fpy,
                           p["q"], L, p["inv_kei"])
    wrist_condition = np.where(p["clamp"], np.sin(th0 - p["theta_clamp"]), m0 / (fs * L))
    return np.stack([m_tip / (fs * L), (x0 - p["xw"]) / L, (y0 - p["yw"]) / L, wrist_condition], axis=1)


def _take(p, idx):
    return {k: (v[idx] if isinstance(v, np.ndarray) else v) for k, v in p.items()}


def _scale_loads(p, factor):
    return {**p, "fx": p["fx"] * factor, "fy": p["fy"] * factor, "q": p["q"] * factor}


def _newton(v, p, steps, max_iter=MAX_NEWTON):
    """Damped Newton on every row; returns (v, max |residual|, converged)."""
    v = v.copy()
    r = _residual(v, p, steps)
    merit = np.max(np.abs(r), axis=1)
    eps = 1e-7
    for _ in range(max_iter):
        act = np.flatnonzero(~(merit < TOLERANCE) & np.isfinite(merit))
        if act.size == 0:
            break
        pa, va, ra = _take(p, act), v[act], r[act]
        k = act.size
        stacked = np.repeat(va[None], 4, axis=0)
        for j in range(4):
            stacked[j, :, j] += eps
        p4 = {key: (np.tile(val, 4) if isinstance(val, np.ndarray) else val) for key, val in pa.items()}
        r4 = _residual(stacked.reshape(4 * k, 4), p4, steps).reshape(4, k, 4)
        jac = np.transpose((r4 - ra[None]) / eps, (1, 2, 0))  # (row, condition, unknown)
        ok_det = np.abs(np.linalg.det(jac)) > 1e-300
        step = np.zeros_like(va)
        step[ok_det] = -np.linalg.solve(jac[ok_det], ra[ok_det][:, :, None])[:, :, 0]
        step[:, 0] = np.clip(step[:, 0], -0.3, 0.3)  # angle steps stay moderate
        alpha, pending = np.ones(k), ok_det.copy()
        best_v, best_r = va.copy(), ra.copy()
        old = np.sum(ra**2, axis=1)
        for _ in range(10):
            idx = np.flatnonzero(pending)
            if idx.size == 0:
                break
            trial = va[idx] + alpha[idx, None] * step[idx]
            trial[:, 2] = np.clip(trial[:, 2], 1e-6, 1 - 1e-6)
            rt = _residual(trial, _take(pa, idx), steps)
            good = np.all(np.isfinite(rt), axis=1) & (np.sum(rt**2, axis=1) < old[idx])
            best_v[idx[good]], best_r[idx[good]] = trial[good], rt[good]
            pending[idx[good]] = False
            alpha[idx[~good]] *= 0.5
        v[act], r[act] = best_v, best_r
        new_merit = np.max(np.abs(best_r), axis=1)
        new_merit[pending & ~(new_merit < TOLERANCE)] = np.inf  # stalled: hand to continuation
        merit[act] = new_merit
    return v, merit, merit < TOLERANCE


def _straight_guess(p, load=1.0):
    """Straight shaft from the wrist through the (rest) port; loads balanced on it."""
    dx, dy = p["xp"] - p["xw"], p["yp"] - p["yw"]
    d = np.hypot(dx, dy)
    tx, ty = dx / d, dy / d
    L, fs = p["L"], p["fs"]
    t_cross_f = tx * p["fy"] - ty * p["fx"]
    # m(0) = L (t x f_t) - tx q L^2 / 2 + a f_n = 0 on a straight pinned shaft (t x nu = 1)
    f_n = -load * (L * t_cross_f - tx * p["q"] * L**2 / 2) / d
    m_a = load * ((L - d) * t_cross_f - tx * p["q"] * (L - d) ** 2 / 2)
    return np.stack([np.arctan2(dy, dx), m_a / (fs * L), d / L, f_n / fs], axis=1)


def _continuation(p, steps):
    """Ramp the loads from 0 to 1 with adaptive increments, row by row."""
    n = len(p["L"])
    v = _straight_guess(p, 0.0)
    lam, dlam = np.zeros(n), np.full(n, 0.1)
    done = np.zeros(n, dtype=bool)
    for _ in range(80):
        act = np.flatnonzero(~done & (dlam > 1e-3))
        if act.size == 0:
            break
        target = np.minimum(1.0, lam[act] + dlam[act])
        pa = _scale_loads(_take(p, act), target)
        v_new, _, ok = _newton(v[act], pa, steps, max_iter=15)
        good, bad = act[ok], act[~ok]
        v[good], lam[good], dlam[good] = v_new[ok], target[ok], dlam[good] * 1.5
        dlam[bad] *= 0.3
        done[good[lam[good] >= 1.0]] = True
    merit = np.max(np.abs(_residual(v, p, steps)), axis=1)
    return v, merit, done & (merit < TOLERANCE)


def _broadcast(x, n, width, name):
    arr = np.asarray(x, dtype=float)
    arr = arr.reshape(1, width) if arr.ndim == 1 else arr
    if arr.shape[1] != width or arr.shape[0] not in (1, n):
        raise ValueError(f"{name}: expected shape ({width},), (1, {width}) or ({n}, {width}), got "
                         f"{np.shape(x)}")
    return np.broadcast_to(arr, (n, width))


def solve(wrist_pose, port_position, tip_force, *, length: float, ei: float, q: float = 0.0,
          beta: float = 0.0, kappa: float = 1.0, compliance: float = 0.0, clamp: bool = False,
          initial: np.ndarray | None = None, steps: int = STEPS_PER_SEGMENT, offset: float = 0.0,
          epsilon: float = 0.0) -> ElasticaPrediction:
    """Solve N elastica rows.

    wrist_pose (N, 3) (x_w, y_w, theta_w; theta_w used only when ``clamp``),
    port_position (N, 2) calibrated port, tip_force (N, 2) environment force on
    the tip, N, world; rows of 1 broadcast.  length L m, ei nominal EI N m^2,
    q N/m (world -y), beta rad, kappa (true EI = kappa EI), compliance 1/k m/N.
    ``initial``: the ``unknowns`` of an earlier solution (a warm start).  The sensor
    effects: ``offset`` d m (tip_sensor_offset: the tip pose returned is the shaft's at
    s = L - d), ``epsilon`` (wrist_angle_scale: theta_w is the encoder's reading, the true
    angle theta_w / (1 + epsilon); the wrist angle returned is read the same way).
    Rows without a solution are returned with ``converged`` False.
    """
    n = max(len(np.atleast_2d(a)) for a in (wrist_pose, port_position, tip_force))
    wrist = _broadcast(wrist_pose, n, 3, "wrist_pose")
    port = _broadcast(port_position, n, 2, "port_position")
    force = _broadcast(tip_force, n, 2, "tip_force")
    kei = kappa * ei
    if not (length > 0 and kei > 0 and compliance >= 0):
        raise ValueError(f"need length > 0, kappa EI > 0 and compliance >= 0, got L={length}, "
                         f"kappa EI={kei}, 1/k={compliance}")
    p = {"xw": wrist[:, 0].copy(), "yw": wrist[:, 1].copy(),
         "theta_clamp": wrist[:, 2] / (1.0 + epsilon),
         "xp": port[:, 0].copy(), "yp": port[:, 1].copy(), "fx": force[:, 0].copy(),
         "fy": force[:, 1].copy(), "L": np.full(n, float(length)), "q": np.full(n, float(q)),
         "inv_kei": np.full(n, 1.0 / kei), "compliance": np.full(n, float(compliance)),
         "clamp": np.full(n, bool(clamp))}
    p["fs"] = np.hypot(p["fx"], p["fy"]) + abs(q) * length + 1e-3 * kei / length**2
    d = np.hypot(p["xp"] - p["xw"], p["yp"] - p["yw"])
    inside = (d > 1e-9 * length) & (d < length)
    v0 = _straight_guess(p) if initial is None else np.array(initial, dtype=float)
    v, merit, ok = np.full((n, 4), np.nan), np.full(n, np.inf), np.zeros(n, dtype=bool)
    idx = np.flatnonzero(inside)
    if idx.size:
        pi = _take(p, idx)
        vi, mi, oki = _newton(v0[idx], pi, steps)
        hard = np.flatnonzero(~oki)
        if hard.size:
            vi[hard], mi[hard], oki[hard] = _continuation(_take(pi, hard), steps)
        v[idx], merit[idx], ok[idx] = vi, mi, oki
    out = _collect(v, ok, p, steps, beta, ei, offset)
    if epsilon:
        out = replace(out, wrist_angle=(1.0 + epsilon) * out.wrist_angle)
    return out


def _collect(v, ok, p, steps, beta, ei, offset=0.0) -> ElasticaPrediction:
    n = len(v)
    good = np.flatnonzero(ok)
    tip = np.full((n, 3), np.nan)
    wrist_angle = np.full(n, np.nan)
    if good.size:
        pg, vg = _take(p, good), v[good]
        L, fs = pg["L"], pg["fs"]
        th_a, m_a, a, f_n = vg[:, 0], vg[:, 1] * fs * L, vg[:, 2] * L, vg[:, 3] * fs
        fpx, fpy = -f_n * np.sin(th_a), f_n * np.cos(th_a)
        xa, ya = pg["xp"] - fpx * pg["compliance"], pg["yp"] - fpy * pg["compliance"]
        # the tip sensor at s = L - d: distal of the port as usual, else back from it
        end = L - offset
        distal = end >= a
        xt, yt, tht, _ = _rk4(xa, ya, th_a, m_a, a, (end - a) / steps, steps,
                              pg["fx"] + np.where(distal, 0.0, fpx),
                              pg["fy"] + np.where(distal, 0.0, fpy), pg["q"], L, pg["inv_kei"])
        _, _, th0, _ = _rk4(xa, ya, th_a, m_a, a, -a / steps, steps, pg["fx"] + fpx, pg["fy"] + fpy,
                            pg["q"], L, pg["inv_kei"])
        tip[good] = np.stack([xt, yt, tht + beta], axis=1)
        wrist_angle[good] = th0
    a_all = v[:, 2] * p["L"]
    force_over_ei = np.where(ok, -v[:, 3] * p["fs"] / ei, np.nan)
    return ElasticaPrediction(tip, wrist_angle, np.where(ok, a_all, np.nan), force_over_ei, ok, v)


def params_of(effects: dict) -> dict:
    """solve()'s keyword arguments from a model's effects {name: value} (k in N/m)."""
    k = effects.get("port_compliance")
    return {"q": effects.get("distributed_load") or 0.0, "beta": effects.get("tip_angle_bias") or 0.0,
            "kappa": effects.get("stiffness_scale") or 1.0, "compliance": 1.0 / k if k else 0.0,
            "clamp": "wrist_clamp" in effects, "offset": effects.get("tip_sensor_offset") or 0.0,
            "epsilon": effects.get("wrist_angle_scale") or 0.0}


def predict(model, wrist, port, force, length: float, batched: bool):
    """What :meth:`flexjac.effects.model.EffectModel.predict` returns for a model with
    ``large_deflection``: the recorded tip pose of dataset rows (a ForwardResult).

    model: an EffectModel (its ``effects`` and ``ei_n_m2``); wrist (N, 3), port (N, 2),
    force (N, 2) world, N (rows of 1 broadcast); length m; batched: keep the row axis.
    """
    from flexjac.planar.results import ForwardResult

    sol = solve(wrist, port, force, length=length, ei=model.ei_n_m2, **params_of(model.effects))
    reason = np.where(sol.converged, "", "no elastica equilibrium through the port found").astype(str)

    def s(x):
        return x if batched else x[0]

    return ForwardResult(s(sol.tip_pose), s(sol.wrist_angle), s(sol.port_arc_length),
                         s(sol.port_force_over_ei), s(sol.converged), s(reason))
