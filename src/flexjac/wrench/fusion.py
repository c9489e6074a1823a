"""Fuse any subset of {wrist pose, tip pose, wrist wrench, calibrated port} (derive/wrench/fusion.py).

Weighted least squares over the pinned shaft's state (x_w, y_w, phi, a, F_p/EI) with weights
1/sd^2 from the given noise levels; the generated ``fuse`` returns the estimate, J_i and the
sensitivities, and the first-order covariance is propagated here through them only:
P = (H^T W H)^-1 for the state, G P G^T for J_i (G = dJ/dstate) and for the derived
quantities (port, tip pose, F_p).  A subset that cannot determine the model (its information
matrix is singular: e.g. a wrench without a port, or the poses of a straight shaft) is
flagged per row with the undetermined state components named; its numbers are NaN.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from flexjac._runtime import validate as V
from flexjac.planar import api as planar
from flexjac.wrench import api as W

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

SENSORS = ("wrist_pose", "tip_pose", "wrist_wrench", "port_position")
WIDTHS = {"wrist_pose": 3, "tip_pose": 3, "wrist_wrench": 3, "port_position": 2}
#: Reciprocal condition number of the scaled information matrix below which the subset is
#: taken not to determine the model.
RCOND_MIN = 1e-12
#: Largest accepted last Gauss-Newton step (state scaled by L, 1, 1/L^2).
STEP_TOL = 1e-9


@dataclass(frozen=True)
class SensorNoise:
    """Standard deviations of each sensor's axes (SI): wrist_pose and tip_pose (m, m, rad),
    wrist_wrench (N, N, N m), port_position (m, m)."""

    wrist_pose: tuple = (0.76e-3, 0.76e-3, 0.0026)
    tip_pose: tuple = (0.76e-3, 0.76e-3, 0.0026)
    wrist_wrench: tuple = (W.FORCE_SD_N, W.FORCE_SD_N, W.MOMENT_SD_N_M)
    port_position: tuple = (1e-3, 1e-3)


@dataclass(frozen=True)
class FusedEstimate:
    """The fused estimate, per row (leading axis N when the inputs had one).

    state: (x_w, y_w, chord angle phi, a, F_p/EI), (5,) or (N, 5); covariance: (5, 5).  For
    model "clamped": (x_w, y_w, theta_w, a, F_p/EI, F_t/EI), (6,); covariance (6, 6).
    jacobian: J_i (2, 2); jacobian_covariance: (4, 4) over J row-major (NaN for "clamped":
    no flexion Jacobian of the clamped wrist is derived).
    port_position (2,), tip_pose (3,), wrist_angle, port_force (N), each with its standard
    deviation (``*_sd``), from the state.  derived_covariance: over the manifest's
    fusion_derived (pinned) or fusion_clamped_derived (port, tip pose, F_p, F_t, the clamp
    moment).  chi2: the weighted residual sum (its expectation
    is the number of measured axes minus 5, the wrist force's axial part not counted: it
    measures only the tip's axial force, so it is profiled out).  determined: the subset determines the model;
    reason: why not ("" where it does), naming the undetermined components.  sensors: the
    sensors used.
    """

    state: np.ndarray
    covariance: np.ndarray
    jacobian: np.ndarray
    jacobian_covariance: np.ndarray
    port_position: np.ndarray
    port_position_sd: np.ndarray
    tip_pose: np.ndarray
    tip_pose_sd: np.ndarray
    port_force: np.ndarray
    port_force_sd: np.ndarray
    derived_covariance: np.ndarray
    chi2: np.ndarray
    determined: np.ndarray
    reason: np.ndarray
    sensors: tuple
    model: str = "pinned"

    @property
    def port_arc_length(self):
        return self.state[..., 3]

    @property
    def port_force_over_ei(self):
        return self.state[..., 4]


def _sd(noise: SensorNoise, name: str) -> np.ndarray:
    sd = V.as_array(getattr(noise, name), f"noise.{name}")
    if sd.shape != (WIDTHS[name],) or not (np.isfinite(sd).all() and (sd > 0).all()):
        raise ValueError(f"noise.{name}: expected {WIDTHS[name]} finite standard deviations > 0, "
                         f"got {getattr(noise, name)!r}")
    return sd


def _start(x, have, length, ei):
    """A start for Gauss-Newton from the closed forms the subset allows (N, 5)."""
    n = len(next(iter(x.values())))
    st = np.full((n, 5), np.nan)
    wp, tp, wr, pp = (x.get(k) for k in SENSORS)
    if {"wrist_pose", "port_position", "wrist_wrench"} <= have:
        # the start only: mz_w enters the chi-square
        e = W.estimate_from_wrench(wp, wr, pp, length, ei, moment_sd=1e300)
        st[:] = np.column_stack([wp[:, :2], e.chord_angle, e.port_arc_length, e.port_force_over_ei])
    elif {"wrist_pose", "tip_pose"} <= have:
        e = planar.estimate(wp, tp, length)
        ph = np.arctan2(tp[:, 1] - wp[:, 1], tp[:, 0] - wp[:, 0])
        st[:] = np.column_stack([wp[:, :2], ph, np.where(e.valid, e.port_arc_length, 0.5 * length),
                                 np.where(e.valid, e.port_force_over_ei, 0.0)])
    elif {"wrist_pose", "port_position"} <= have:
        rel = pp - wp[:, :2]
        a = np.hypot(*rel.T)
        ph = np.arctan2(rel[:, 1], rel[:, 0])
        s0 = np.tan(wp[:, 2] - ph)
        b = length - a
        c = -6 * length * s0 / (a * b * (2 * length - a))  # eq. (2) at x_m = 0 solved for F_p/EI
        st[:] = np.column_stack([wp[:, :2], ph, a, c])
    elif {"tip_pose", "port_position"} <= have:
        rel = tp[:, :2] - pp
        r = np.hypot(*rel.T)
        ph = np.arctan2(rel[:, 1], rel[:, 0])
        wrist = tp[:, :2] - length * np.column_stack([np.cos(ph), np.sin(ph)])
        st[:] = np.column_stack([wrist, ph, length - r, np.zeros(n)])
    elif "wrist_pose" in have:
        st[:] = np.column_stack([wp[:, :2], wp[:, 2], np.full(n, 0.5 * length), np.zeros(n)])
    elif "tip_pose" in have:
        ph = tp[:, 2]
        st[:] = np.column_stack([tp[:, :2] - length * np.column_stack([np.cos(ph), np.sin(ph)]),
                                 ph, np.full(n, 0.5 * length), np.zeros(n)])
    return st


def _classify(info, length):
    """(determined (N,), the least-informed direction (N, k)) of information matrices (N, k, k),
    scaled to the state's units (L, L, 1, L, 1/L^2[, 1/L^2])."""
    k = info.shape[-1]
    s = np.array([length, length, 1.0, length, 1.0 / length**2, 1.0 / length**2])[:k]
    scaled = info * s[None, :, None] * s[None, None, :]
    ok = np.isfinite(scaled).all(axis=(1, 2))
    lam = np.zeros((len(info), k))
    vec = np.zeros((len(info), k, k))
    if ok.any():
        lam[ok], vec[ok] = np.linalg.eigh(scaled[ok])
    top = np.maximum(lam[:, -1], 1e-300)
    determined = ok & (lam[:, 0] > RCOND_MIN * top)
    return determined, vec[:, :, 0]


def fuse(length: float, ei: float, *, wrist_pose: ArrayLike | None = None,
         tip_pose: ArrayLike | None = None, wrist_wrench: ArrayLike | None = None,
         port_position: ArrayLike | None = None, noise: SensorNoise = SensorNoise(),
         model: str = "pinned") -> FusedEstimate:
    """The estimate from whichever sensors are given, with its covariance and J_i.

    Parameters
    ----------
    length : float
        Shaft length L, m (> 0).
    ei : float
        Nominal EI, N m^2 (> 0).
    wrist_pose, tip_pose : array_like, shape (3,) or (N, 3), optional
        (x, y, theta), m and rad, world.
    wrist_wrench : array_like, shape (3,) or (N, 3), optional
        (fx_w, fy_w, mz_w), N and N m, world (the dataset contract's columns).
    port_position : array_like, shape (2,) or (N, 2), optional
        The calibrated port, m, world.
    noise : SensorNoise
        The standard deviation of every axis of the sensors given.
    model : {"pinned", "clamped"}, default "pinned"
        The paper's pinned wrist (mz_w enters the chi-square only), or the ``wrist_clamp``
        effect: the state is then (x_w, y_w, theta_w, a, F_p/EI, F_t/EI) and mz_w measures the
        clamp moment EI (a F_p/EI - L F_t/EI); no flexion Jacobian (NaN).

    Returns
    -------
    FusedEstimate
        Rows the subset cannot determine are NaN, ``determined`` False and ``reason`` says
        which components stay free.

    Raises
    ------
    ValueError
        No sensor at all, malformed input, non-positive noise, length or ei.
    TypeError
        A noise that is not a :class:`SensorNoise`.
    """
    if model not in W.MODELS:
        raise ValueError(f"model must be one of {W.MODELS}, not {model!r}")
    length = V.positive_scalar(length, "length")
    ei_v = V._number(ei, "ei")
    if not (np.isfinite(ei_v) and ei_v > 0):
        raise ValueError(f"ei must be a finite number > 0 (N m^2), got {ei!r}")
    if not isinstance(noise, SensorNoise):
        raise TypeError(f"noise: expected a flexjac.SensorNoise (the standard deviation of every "
                        f"sensor axis), got {type(noise).__name__}")
    given = {"wrist_pose": wrist_pose, "tip_pose": tip_pose, "wrist_wrench": wrist_wrench,
             "port_position": port_position}
    have = {k for k, v in given.items() if v is not None}
    if not have:
        raise ValueError("fuse: give at least one of wrist_pose, tip_pose, wrist_wrench, port_position")
    arrays, batched, n = {}, None, 1
    for k in SENSORS:
        if k in have:
            arr, b = V.rows(given[k], k, WIDTHS[k])
            arrays[k] = (arr, b)
            if b:
                if batched and len(arr) != n:
                    raise ValueError(f"{k} has {len(arr)} rows, the other sensors {n}")
                batched, n = True, len(arr)
    batched = bool(batched)
    x = {k: np.ascontiguousarray(np.broadcast_to(arr, (n, WIDTHS[k]))) for k, (arr, _) in arrays.items()}
    weights = np.zeros(11)
    offsets = {"wrist_pose": 0, "tip_pose": 3, "wrist_wrench": 6, "port_position": 9}
    for k in have:
        weights[offsets[k]:offsets[k] + WIDTHS[k]] = 1.0 / _sd(noise, k) ** 2
    ins = [x.get(k, np.zeros((1, WIDTHS[k]))) for k in SENSORS]
    ins += [weights[None, :], np.array([[length]]), np.array([[ei_v]])]
    if model == "clamped":
        return _fuse_clamped(x, have, ins, length, ei_v, batched, n)
    start = _start(x, have, length, ei_v)
    bad_start = ~np.isfinite(start).all(axis=1)
    start[bad_start] = [0.0, 0.0, 0.0, 0.5 * length, 0.0]
    b = W.backend()
    info0 = b.evaluate("information", ins + [start], n).reshape(n, 5, 5)
    det0, null0 = _classify(info0, length)
    out = b.evaluate("fuse", ins + [np.ascontiguousarray(start)], n)
    converged = np.abs(out[:, -1]) <= STEP_TOL
    again = ~converged & det0
    if again.any():
        # one more pass from where the first stopped; with very unequal weights the last steps
        # stall at rounding, so a pass that moves the state by < 1 % of its sd has converged
        sub = [np.ascontiguousarray(v[again]) if len(v) == n else v for v in ins]
        first = out[again, :5].copy()
        out[again] = b.evaluate("fuse", sub + [np.ascontiguousarray(first)], int(again.sum()))
        redo = out[again]
        fin = np.isfinite(redo).all(axis=1)
        sd = np.full((len(redo), 5), np.nan)
        if fin.any():
            sd[fin] = np.sqrt(np.abs(np.diagonal(np.linalg.pinv(redo[fin, 9:34].reshape(-1, 5, 5)),
                                                 axis1=1, axis2=2)))
        with np.errstate(invalid="ignore"):
            converged[again] = fin & ((np.abs(redo[:, -1]) <= STEP_TOL)
                                      | (np.abs(redo[:, :5] - first) <= 0.01 * sd).all(axis=1))
    hint = ""
    if "wrist_wrench" in have and "port_position" not in have and "tip_pose" not in have:
        hint = f" ({W.reasons()['no_port']})"
    elif have == {"wrist_pose", "tip_pose"}:
        hint = " (a straight shaft: the poses carry no port information; add a port or a wrench)"
    return _finish(out[:, :5], out[:, 9:34].reshape(n, 5, 5), det0, null0, converged,
                   out[:, 54:61], out[:, 61:96].reshape(n, 7, 5), 6, out[:, 96],
                   length=length, have=have, batched=batched,
                   names=b.manifest["model_meta"]["fusion_state"], what="the model", hint=hint,
                   jacobian=out[:, 5:9].reshape(n, 2, 2), G=out[:, 34:54].reshape(n, 4, 5))


def _start_clamped(x, have, length, ei):
    """A start (N, 6) for the clamped model: its closed form with wrench and port, else the
    pinned shaft's (F_t/EI = F_p/EI a/L, the pinned moment balance)."""
    wp, wr, pp = (x.get(k) for k in ("wrist_pose", "wrist_wrench", "port_position"))
    if {"wrist_pose", "port_position", "wrist_wrench"} <= have:
        e = W.estimate_from_wrench(wp, wr, pp, length, ei, model="clamped")
        return np.column_stack([wp, e.port_arc_length, e.port_force_over_ei, e.tip_force_over_ei])
    st = _start(x, have, length, ei)
    if "wrist_pose" in have:
        st[:, 2] = wp[:, 2]
    st = np.column_stack([st, st[:, 4] * st[:, 3] / length])
    if "wrist_wrench" in have:  # both loads from the wrench's balance at the start's a
        a = np.where(np.isfinite(st[:, 3]) & (st[:, 3] > 0) & (st[:, 3] < length), st[:, 3],
                     0.5 * length)
        n = np.column_stack([-np.sin(st[:, 2]), np.cos(st[:, 2])])
        R, M = (wr[:, :2] * n).sum(axis=1), wr[:, 2]
        st[:, 3] = a
        st[:, 4] = (length * R - M) / (ei * (length - a))  # F_p = (L R_w - m_z)/(L - a)
        st[:, 5] = (a * R - M) / (ei * (length - a))  # F_t = (a R_w - m_z)/(L - a)
    return st


def _fuse_clamped(x, have, ins, length, ei, batched, n) -> FusedEstimate:
    """fuse() for model "clamped" (derive/wrench/fusion.py fuse_clamped): one Gauss-Newton pass from
    the start, flagged where the subset cannot determine the six states."""
    b = W.backend()
    start = _start_clamped(x, have, length, ei)
    start[~np.isfinite(start).all(axis=1)] = [0.0, 0.0, 0.0, 0.5 * length, 0.0, 0.0]
    start = np.ascontiguousarray(start)
    info0 = b.evaluate("information_clamped", ins + [start], n).reshape(n, 6, 6)
    out = b.evaluate("fuse_clamped", ins + [start], n)
    det0, null0 = _classify(info0, length)
    converged = np.abs(out[:, -1]) <= STEP_TOL
    nq = len(b.manifest["model_meta"]["fusion_clamped_derived"])
    return _finish(out[:, :6], out[:, 6:42].reshape(n, 6, 6), det0, null0, converged,
                   out[:, 42:42 + nq], out[:, 42 + nq:42 + nq + 6 * nq].reshape(n, nq, 6), 5,
                   out[:, -2], length=length, have=have, batched=batched,
                   names=b.manifest["model_meta"]["fusion_clamped_state"],
                   what="the clamped model", hint=" (a clamped wrist needs the wrench)",
                   model="clamped")


def _finish(state, info, det0, null0, converged, q, Dq, force, chi2, *, length, have, batched,
            names, what, hint, jacobian=None, G=None, model="pinned") -> FusedEstimate:
    """The tail fuse() shares between the models, from the generated solve's outputs (N rows).

    state (N, k), info = H^T W H at the estimate (N, k, k), q the derived quantities (N, m)
    with their sensitivities Dq (N, m, k) (q[:, force] is F_p), chi2 (N,); det0/null0 the
    start's _classify, converged the step test.  A row is determined where both information
    matrices are and the solve converged; otherwise its reason names the free components
    (``what`` cannot determine, then ``hint``) and its numbers are NaN.  P = info^-1, G P G^T
    for J_i (``jacobian`` (N, 2, 2) and G = dJ/dstate (N, 4, k); NaN where the model has no
    J), Dq P Dq^T for q.  One row is unwrapped where the inputs had no leading axis.
    """
    n, k = info.shape[0], info.shape[-1]
    det1, null1 = _classify(info, length)
    determined = det0 & det1 & converged
    sensors = tuple(name for name in SENSORS if name in have)
    used = "+".join(sensors)
    reason = np.full(n, "", dtype=object)
    for i in np.flatnonzero(~determined):
        if det0[i] and det1[i]:
            reason[i] = "the Gauss-Newton solve did not converge (deflection beyond the model?)"
            continue
        v = null0[i] if not det0[i] else null1[i]
        free = [names[j] for j in np.flatnonzero(np.abs(v) > 0.3)] or [names[int(np.argmax(np.abs(v)))]]
        reason[i] = (f"the sensors {used} cannot determine {what}: {', '.join(free)} "
                     f"{'stays' if len(free) == 1 else 'stay'} free{hint}")
    P = np.full((n, k, k), np.nan)
    if determined.any():
        P[determined] = np.linalg.inv(info[determined])
    with np.errstate(over="ignore", invalid="ignore"):
        cov_q = Dq @ P @ Dq.transpose(0, 2, 1)
        if jacobian is None:
            J, cov_J = np.full((n, 2, 2), np.nan), np.full((n, 4, 4), np.nan)
        else:
            J, cov_J = jacobian.copy(), G @ P @ G.transpose(0, 2, 1)
    # a determined row gives finite numbers or is not determined: an extreme ei (a force that
    # overflows, 0 x inf in an unused sensor's residual) must not pass as an estimate
    finite = (np.isfinite(state).all(axis=1) & np.isfinite(P).all(axis=(1, 2)) & np.isfinite(chi2)
              & np.isfinite(q).all(axis=1) & np.isfinite(cov_q).all(axis=(1, 2)))
    if jacobian is not None:
        finite &= np.isfinite(J).all(axis=(1, 2)) & np.isfinite(cov_J).all(axis=(1, 2))
    overflow = determined & ~finite
    reason[overflow] = ("the fused estimate or its covariance is not finite (an ei or a noise "
                        "level so extreme that a force or a weight overflows)")
    determined = determined & finite
    P[overflow] = np.nan
    cov_q[overflow] = np.nan
    cov_J[overflow] = np.nan
    state, q = state.copy(), q.copy()
    for arr in (state, J, q):
        arr[~determined] = np.nan
    sdq = np.sqrt(np.clip(np.diagonal(cov_q, axis1=1, axis2=2), 0, None))
    s = (lambda v: v) if batched else (lambda v: v[0])
    return FusedEstimate(s(state), s(P), s(J), s(cov_J), s(q[:, 0:2]), s(sdq[:, 0:2]), s(q[:, 2:5]),
                         s(sdq[:, 2:5]), s(q[:, force]), s(sdq[:, force]), s(cov_q), s(chi2),
                         s(determined), s(reason.astype(str)), sensors, model)
