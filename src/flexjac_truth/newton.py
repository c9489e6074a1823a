"""The shooting solver both truth rods share: damped Newton, then load continuation.

A :class:`Shooting` problem is a batch of N independent samples, each with K unknowns ``u``
(N, K) and K scaled conditions ``residual(u, p)`` (N, K) that vanish at a static solution;
``p`` is a dict of per-sample parameter arrays (leading axis N).  :func:`solve` runs a damped
Newton iteration on every sample from ``initial_guess(p, 1.0)`` and falls back to load
continuation for the samples it leaves unconverged.  The planar rod
(:mod:`flexjac_truth.elastica`, K = 4) and the 3-D rod (:mod:`flexjac_truth.elastica3d`,
K = 6) differ only in what the problem holds.  Imports only numpy.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

TOL = 1e-11  # max scaled residual (positions / L, forces / F_scale, moments / (F_scale L))
_LINE_SEARCH_HALVINGS = 8
_CONTINUATION_STEPS = 60
_CONTINUATION_NEWTON = 12  # Newton iterations per load increment


@dataclass(frozen=True)
class Shooting:
    """One family of shooting problems, vectorised over a batch of N samples.

    ``residual(u, p)``: the scaled conditions (N, K) of unknowns ``u`` (N, K).
    ``fd_steps(p)``: forward-difference step of each unknown (N, K), in the unknown's units.
    ``initial_guess(p, load_factor)``: the starting unknowns (N, K) for the loads scaled by
    ``load_factor`` (0 to 1).  ``loads``: the keys of ``p`` continuation scales from 0 to 1
    (arrays of leading axis N).  ``angle_columns``: the unknowns that are wrist angles [rad]
    of a pinned wrist (``p["clamp"]`` False), whose Newton step is bounded to 0.5 rad.
    ``arc_column``: the unknown that is the port arc length a [m], kept inside
    (0, ``p["L"]``).  ``max_iter``: Newton iterations of the first attempt.
    """

    residual: Callable[[np.ndarray, dict], np.ndarray]
    fd_steps: Callable[[dict], np.ndarray]
    initial_guess: Callable[[dict, float], np.ndarray]
    loads: tuple[str, ...]
    angle_columns: slice
    arc_column: int
    max_iter: int


def take(p: dict, idx: np.ndarray) -> dict:
    """The samples ``idx`` of every per-sample array in ``p``."""
    return {k: v[idx] for k, v in p.items()}


def solve(problem: Shooting, p: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve every sample: (u (N, K), residual (N, K), converged (N,) bool)."""
    u, res, ok = newton(problem, problem.initial_guess(p, 1.0), p, problem.max_iter)
    hard = np.flatnonzero(~ok)
    if hard.size:  # rare hard cases
        u[hard], res[hard], ok[hard] = continuation(problem, take(p, hard))
    return u, res, ok


def newton(problem: Shooting, u: np.ndarray, p: dict,
           max_iter: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Damped Newton on every sample of the batch from ``u`` (N, K); returns (u, residual,
    converged).  The Jacobian is by forward differences, its K columns solved as one batch
    of K N samples; each step is halved until the squared residual decreases."""
    k_unk = u.shape[1]
    u = u.copy()
    res = problem.residual(u, p)
    merit = np.max(np.abs(res), axis=1)
    converged = merit < TOL
    fd = problem.fd_steps(p)
    for _ in range(max_iter):
        act = np.flatnonzero(~converged & np.isfinite(merit))
        if act.size == 0:
            break
        pa, ua, ra, fda = take(p, act), u[act], res[act], fd[act]
        k = act.size
        perturbed = np.repeat(ua[None], k_unk, axis=0)  # (K, k, K)
        for j in range(k_unk):
            perturbed[j, :, j] += fda[:, j]
        pk = {key: np.concatenate([val] * k_unk) for key, val in pa.items()}
        rk = problem.residual(perturbed.reshape(k_unk * k, k_unk), pk).reshape(k_unk, k, k_unk)
        jac = np.transpose((rk - ra[None]) / fda.T[:, :, None], (1, 2, 0))  # (k, eq, unk)
        try:
            step = -np.linalg.solve(jac, ra[:, :, None])[:, :, 0]
        except np.linalg.LinAlgError:
            step = -np.stack([np.linalg.lstsq(j_, r_, rcond=None)[0]
                              for j_, r_ in zip(jac, ra, strict=True)])
        # keep steps physical: bounded angle change, a inside (0, L)
        pin, cols = ~pa["clamp"], problem.angle_columns
        step[pin, cols] = np.clip(step[pin, cols], -0.5, 0.5)
        alpha = np.ones(k)
        old = np.sum(ra**2, axis=1)
        todo = np.ones(k, dtype=bool)
        new_u, new_r = ua.copy(), ra.copy()
        for _ in range(_LINE_SEARCH_HALVINGS):
            idx = np.flatnonzero(todo)
            trial = ua[idx] + alpha[idx, None] * step[idx]
            la, col = pa["L"][idx], problem.arc_column
            trial[:, col] = np.clip(trial[:, col], 1e-6 * la, (1 - 1e-6) * la)
            rt = problem.residual(trial, take(pa, idx))
            ok = np.all(np.isfinite(rt), axis=1) & (np.sum(rt**2, axis=1) < old[idx])
            new_u[idx[ok]], new_r[idx[ok]] = trial[ok], rt[ok]
            todo[idx[ok]] = False
            alpha[idx[~ok]] *= 0.5
            if not todo.any():
                break
        stalled = act[todo]
        u[act], res[act] = new_u, new_r
        merit[act] = np.max(np.abs(new_r), axis=1)
        converged = merit < TOL
        merit[stalled] = np.where(converged[stalled], merit[stalled], np.inf)
    return u, res, converged


def continuation(problem: Shooting, p: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ramp the loads ``problem.loads`` from 0 to 1 with adaptive increments per sample,
    Newton at each; returns (u, residual at the full loads, reached the full loads)."""
    n = len(p["L"])
    u = problem.initial_guess(p, 0.0)
    lam, dlam = np.zeros(n), np.full(n, 0.125)
    done = np.zeros(n, dtype=bool)
    for _ in range(_CONTINUATION_STEPS):
        act = np.flatnonzero(~done & (dlam > 1.0 / 128))
        if act.size == 0:
            break
        target = np.minimum(1.0, lam[act] + dlam[act])
        pa = take(p, act)
        for key in problem.loads:
            pa[key] = pa[key] * target.reshape((-1,) + (1,) * (pa[key].ndim - 1))
        u_new, _, ok = newton(problem, u[act], pa, _CONTINUATION_NEWTON)
        good, bad = act[ok], act[~ok]
        u[good], lam[good], dlam[good] = u_new[ok], target[ok], dlam[good] * 1.5
        dlam[bad] *= 0.25  # near a fold (no solution beyond): give up quickly
        done[good[lam[good] >= 1.0]] = True
    return u, problem.residual(u, p), done
