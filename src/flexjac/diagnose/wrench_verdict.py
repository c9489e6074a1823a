"""Does the wrist force/torque sensor agree with the poses?  The wrench section's verdict and
the sensor effect ``wrench_scale`` (docs/diagnose.md, "Wrist force/torque sensor").

The pose model (the paper's plus the effects the search named) predicts the wrist wrench from
the recorded wrist pose, the calibrated port and the recorded tip force
(wrench_check.statics).  The prediction carries the wrist pose's noise: its covariance per
row is

    C_i = diag(sd_f^2, sd_f^2[, sd_m^2]) + sigma_p^2 J_p J_p^T [+ sigma_a^2 J_a J_a^T]

with J_p, J_a the prediction's derivatives in the recorded wrist position and (clamped wrist
only) angle, by central differences.  The components judged: fx_w, fy_w with a pinned wrist
(its mz_w is the clamp test's), all three with a clamped one.

- **consistent / inconsistent**: T = sum_test r_i^T C_i^-1 r_i over the held-out rows,
  r = measured - predicted, against chi^2 with k n_test degrees of freedom and the relevance
  margin of the pose verdict (p = P(chi^2 >= T / (1 + m)), m = verdict.MARGIN): inconsistent
  when p < alpha (the run's alpha).
- **wrench_scale**: measured = g predicted + o by generalized least squares on the training
  rows (g one gain for every component, o one offset per component).  The offsets are
  *determined* when freeing them widens the gain's standard error by less than
  OFFSET_INFLATION (the predicted wrench varies enough across the session to tell a gain from
  an offset); otherwise they stay 0 and the section says so.  With a named
  ``distributed_load`` the constant on fy_w is its q L's correction (the two cannot be told
  apart), fitted always and never counted as the sensor's.  The held-out T after the fit
  (T_fit, its p_fit) and the sensor's own evidence decide: an inconsistent wrench that the
  fit makes consistent, with g against 1 or a sensor offset against 0 beyond the normal
  quantile 1 - alpha / (2 n_z) (Bonferroni over them), names ``wrench_scale`` with the value
  g; one that stays inconsistent is a disagreement the gain does not explain (no name).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import chi2, norm

from .verdict import MARGIN

#: Freeing the offsets may widen the gain's standard error by at most this factor for them to
#: count as determined (beyond it gain and offset trade off: the wrench barely varies).
OFFSET_INFLATION = 3.0
#: Finite-difference steps of the prediction's derivatives: position (m), angle (rad).
STEP_M, STEP_RAD = 1e-6, 1e-6
#: The effects whose wrench wrench_check.statics predicts (the load, clamp, stiffness and port
#: enter it; the tip sensor's effects, a lagged tip stream and the encoder's scale leave the
#: wrench as it is; large_deflection only while the loads stay small, LOAD_LIMIT).  Under any
#: other (a user effect: its loads are unknown) the section gives no verdict.
JUDGED = ("distributed_load", "wrist_clamp", "tip_angle_bias", "stiffness_scale",
          "port_compliance", "large_deflection", "tip_sensor_offset", "stream_lag",
          "wrist_angle_scale", "wrench_scale")
#: The largest 95th-percentile tip load F L^2 / (kappa EI) judged: the small-deflection
#: statics were measured to 0.1 sigma of the default force noise up to 0.25 (tools/measure/
#: wrench_verdict.py); beyond LOAD_LIMIT the elastica's geometry changes the port force.
LOAD_LIMIT = 0.5


def components(clamped: bool) -> list[int]:
    """The judged columns of (fx_w, fy_w, mz_w): forces, and the moment with a clamped wrist."""
    return [0, 1, 2] if clamped else [0, 1]


def prediction_covariance(predict, wrist: np.ndarray, clamped: bool, sd: dict,
                          pose_noise: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """(prediction (N, 3), covariance (N, k, k) of measured - predicted in the judged
    components).  ``predict(wrist)`` -> (N, 3); ``sd``: {"force_n", "moment_n_m"};
    ``pose_noise``: (sigma_p m, sigma_a rad) of the recorded poses."""
    comp = components(clamped)
    base = predict(wrist)
    sensor = np.array([sd["force_n"], sd["force_n"], sd["moment_n_m"]])[comp] ** 2
    C = np.zeros((len(wrist), len(comp), len(comp)))
    C[:, range(len(comp)), range(len(comp))] = sensor
    sp, sa = pose_noise
    for j, (step, sigma) in enumerate(((STEP_M, sp), (STEP_M, sp), (STEP_RAD, sa))):
        if j == 2 and not clamped:
            break  # a pinned model does not read theta_w
        up, down = wrist.copy(), wrist.copy()
        up[:, j] += step
        down[:, j] -= step
        d = ((predict(up) - predict(down)) / (2 * step))[:, comp]
        C += sigma**2 * d[:, :, None] * d[:, None, :]
    return base, C


def _chi2(r: np.ndarray, C: np.ndarray) -> float:
    return float(np.sum(r * np.linalg.solve(C, r[..., None])[..., 0]))


def _test(T: float, dof: int, alpha: float) -> dict:
    p = float(chi2.sf(T / (1 + MARGIN), dof))
    return {"chi2": T, "dof": dof, "chi2_per_dof": T / dof, "p_value": p,
            "consistent": p >= alpha}


def fit_gain(measured: np.ndarray, predicted: np.ndarray, C: np.ndarray, offsets: bool,
             load: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Generalized least squares of measured (N, k) = g predicted (N, k) + o (k) with the
    per-row covariance C (N, k, k): (theta = (g, o_1..o_k), or (g,) without ``offsets``, or
    (g, o_fy) with ``load`` alone: the constant on fy_w a distributed load's q L adds; its
    covariance)."""
    n, k = measured.shape
    X = predicted[:, :, None]
    if offsets:
        X = np.concatenate([X, np.broadcast_to(np.eye(k), (n, k, k))], axis=2)
    elif load:
        X = np.concatenate([X, np.broadcast_to(np.eye(k)[:, 1:2], (n, k, 1))], axis=2)
    Ci_X = np.linalg.solve(C, X)
    A = np.einsum("nkp,nkq->pq", X, Ci_X)
    rhs = np.einsum("nkp,nk->p", Ci_X, measured)
    cov = np.linalg.inv(A)
    return cov @ rhs, cov


def judge(measured: np.ndarray, predicted: np.ndarray, C: np.ndarray, clamped: bool,
          train: np.ndarray, test: np.ndarray, alpha: float, load: bool = False) -> dict:
    """The verdict of the wrench against the pose model (module docstring).  ``measured``,
    ``predicted``: (N, 3) fx_w, fy_w N, mz_w N m; ``C``: (N, k, k) of the judged components;
    ``train``, ``test``: row indices; ``load``: a distributed load is named, so a constant on
    fy_w is its q L's correction, not evidence of the sensor (``load_fy_n``)."""
    comp = components(clamped)
    m, p = measured[:, comp], predicted[:, comp]
    k = len(comp)
    dof = k * len(test)
    plain = _test(_chi2((m - p)[test], C[test]), dof, alpha)
    g_only, cov_g = fit_gain(m[train], p[train], C[train], offsets=False, load=load)
    theta, cov = fit_gain(m[train], p[train], C[train], offsets=True)
    inflation = math.sqrt(cov[0, 0] / cov_g[0, 0])
    determined = inflation <= OFFSET_INFLATION
    if not determined:  # the gain alone (and the load's constant on fy_w)
        theta = np.zeros(1 + k)
        cov = np.zeros((1 + k, 1 + k))
        keep = [0, 2] if load else [0]
        theta[keep] = g_only
        cov[np.ix_(keep, keep)] = cov_g
    g, o = float(theta[0]), theta[1:]
    fitted = _test(_chi2((m - g * p - o)[test], C[test]), dof, alpha)
    se = np.sqrt(np.diag(cov))
    names = ("fx_w", "fy_w", "mz_w")
    offset = {names[c]: {"value": float(o[i]), "se": float(se[1 + i]) if determined else None,
                         "unit": "N m" if c == 2 else "N"} for i, c in enumerate(comp)}
    # the sensor's own evidence: g against 1 and the offsets it owns against 0 (Bonferroni)
    z = [abs(g - 1) / se[0]] + [abs(o[i]) / se[1 + i] for i in range(k)
                                if determined and not (load and comp[i] == 1)]
    z_level = float(norm.isf(alpha / (2 * len(z))))
    sensor = max(z) > z_level
    # with a distributed_load named, the small-deflection statics' error in the load's share is
    # itself a gain-like misfit of the wrench (seen as a false wrench_scale in a load-only
    # session): a sensor gain is not told apart from it, so it is reported, not named
    confounded = bool(load) and (not plain["consistent"]) and fitted["consistent"] and sensor
    named = (not plain["consistent"]) and fitted["consistent"] and sensor and not confounded
    if plain["consistent"]:
        verdict, why = "consistent", (
            f"the wrench agrees with the poses' statics (held-out chi2/dof "
            f"{plain['chi2_per_dof']:.3g}, p = {plain['p_value']:.3g} >= alpha {alpha:g} with the "
            f"{MARGIN:.0%} margin)")
    else:
        verdict = "inconsistent"
        why = (f"the wrench disagrees with the poses' statics (held-out chi2/dof "
               f"{plain['chi2_per_dof']:.3g}, p = {plain['p_value']:.3g} < alpha {alpha:g}); ")
        if named:
            why += (f"a sensor gain g = {g:.4g} +- {se[0]:.2g}" + (" with offsets" if determined else "")
                    + f" makes it consistent (chi2/dof {fitted['chi2_per_dof']:.3g}, p = "
                    f"{fitted['p_value']:.3g}): wrench_scale")
        elif confounded:
            why += (f"a sensor gain g = {g:.4g} +- {se[0]:.2g} makes it consistent, but with "
                    "distributed_load named the statics cannot tell a sensor gain from the "
                    "load's share of the wrench: not wrench_scale")
        elif fitted["consistent"]:
            why += (f"the fit makes it consistent but the sensor's gain and offsets do not "
                    f"differ from (1, 0) (largest |z| {max(z):.3g} <= {z_level:.3g}): "
                    + ("the distributed load's share (fy_w) differs from the poses' fit"
                       if load else "the disagreement is no sensor effect") + "; not wrench_scale")
        else:
            why += (f"a sensor gain (g = {g:.4g}) does not explain it (chi2/dof after the fit "
                    f"{fitted['chi2_per_dof']:.3g}, p = {fitted['p_value']:.3g}): not wrench_scale")
    out = {"verdict": verdict, "why": why, "components": [names[c] for c in comp],
           "alpha": alpha, "margin": MARGIN, "plain": plain, "after_gain": fitted,
           "gain": {"value": g, "se": float(se[0]), "z_from_1": (g - 1) / float(se[0])},
           "offsets_determined": determined, "offset_se_inflation": inflation,
           "offset": offset, "sensor_z": max(z), "sensor_z_level": z_level,
           "wrench_scale_named": named}
    if load:  # the fy_w constant belongs to the load, not to the sensor
        out["load_fy_n"] = float(o[1])
        out["offset"]["fy_w"]["note"] = "the distributed load's q L correction, not the sensor's"
    return out


def not_judged(reason: str) -> dict:
    """The verdict entry when the statics cannot predict the wrench."""
    return {"verdict": "not judged", "why": reason, "wrench_scale_named": False}


def correct(wrench: np.ndarray, verdict: dict) -> np.ndarray:
    """The wrench (N, 3) with a named wrench_scale undone: (reading - o) / g (derive's
    recorded_wrench inverted); unchanged otherwise."""
    if not verdict.get("wrench_scale_named"):
        return wrench
    o = np.zeros(3)
    for i, name in enumerate(("fx_w", "fy_w", "mz_w")):
        if name in verdict["offset"] and "note" not in verdict["offset"][name]:
            o[i] = verdict["offset"][name]["value"]
    return (wrench - o) / verdict["gain"]["value"]
