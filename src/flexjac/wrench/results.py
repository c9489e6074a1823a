"""flexjac.wrench's result, :class:`WrenchEstimate`, and how it is assembled from the outputs
of generated/wrench's functions: one row on Python floats (``_one``), many rows on arrays
(``_rows``), the thin path's arrays (``_from_kernel``), with the same flags and reasons
(derive/wrench/wrench.py's REASONS, from the artifact's manifest) in each.  The thin path's single call
builds the same object in C (csrc/flexjac_wrench_ext.c, by its slots)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)  # slots: flexjac._wrench_fast writes them (a single call)
class WrenchEstimate:
    """The model recovered from the wrist pose, the wrist wrench and the calibrated port.

    port_arc_length: a, m.  port_force_over_ei: F_p/EI, 1/m^2 (eq. 1's sign).  port_force:
    F_p, N (nominal EI).  port_deflection: y_m(a), m (pinned; the clamp frame's y(a) for the
    clamped model).  chord_angle: phi, rad (pinned; theta_w for the clamped model).
    tip_pose: predicted (x_t, y_t, theta_t), m and rad, world; (3,) or (N, 3).  tip_force:
    the force on the tip from the environment, N, world, (2,) or (N, 2) (force balance, its
    axial part included).  tip_force_axial: its component along the chord, N.
    tip_force_over_ei: F_t/EI normal to the shaft, 1/m^2.  clamp_moment: mz_w, N m (the
    clamp's for model "clamped"; the consistency residual for "pinned").
    wrist_angle_residual: predicted minus measured theta_w, rad (pinned: theta_w is not used
    by the inversion, so this checks it).  jacobian: J_i, (2, 2) or (N, 2, 2) (NaN for the
    clamped model and for invalid rows).  valid, reason: per row ("" where valid).
    """

    model: str
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    port_force: np.ndarray
    port_deflection: np.ndarray
    chord_angle: np.ndarray
    tip_pose: np.ndarray
    tip_force: np.ndarray
    tip_force_axial: np.ndarray
    tip_force_over_ei: np.ndarray
    clamp_moment: np.ndarray
    wrist_angle_residual: np.ndarray
    jacobian: np.ndarray
    valid: np.ndarray
    reason: np.ndarray


def _from_kernel(out, sd: float, sigmas: float, meta: dict) -> WrenchEstimate:
    """The batch estimate from flexjac._wrench_fast.pinned_batch's arrays (its status per row:
    derive/wrench/simd.py's STATUS, whose keys name derive/wrench/wrench.py's REASONS; ``meta``:
    the artifact manifest's model_meta)."""
    J, a, c, fp, ya, ph, tip, f_tip, f_ax, ct, d_th, mz, status = out
    valid = status == 0
    if valid.all():
        reason = np.zeros(len(a), "<U1")
    else:
        text = meta["reasons"]
        table = [""] * (max(meta["pinned_kernel"]["status"].values()) + 1)
        for key, code in meta["pinned_kernel"]["status"].items():
            table[code] = text.get(key, "")
        reason = np.array(table, dtype=object)[status]
        bad_m = np.flatnonzero(status == meta["pinned_kernel"]["status"]["moment"])
        reason[bad_m] = [_moment_reason(text, m, sigmas, sd) for m in mz[bad_m]]
        reason = reason.astype(str)
    return WrenchEstimate("pinned", a, c, fp, ya, ph, tip, f_tip, f_ax, ct, mz, d_th, J, valid,
                          reason)


def _moment_reason(text: dict, mz: float, sigmas: float, sd: float) -> str:
    """The reason of a pinned row flagged for its wrist moment: derive/wrench/wrench.py's text and the
    figures behind it (|mz_w| against sigmas x sd, N m)."""
    return f"{text['moment']} (|mz_w| = {abs(mz):.3g} N m > {sigmas:g} x {sd:.3g} N m)"


def _one(model, o, wrist_pose, wrist_wrench, port_position, length, sd, sigmas, b):
    """The estimate of one configuration from the generated function's output row ``o``:
    the same flags as :func:`_rows`, on Python floats (a single call stays thin)."""
    text = b.manifest["model_meta"]["reasons"]
    row = o.tolist()
    d = math.hypot(float(port_position[0]) - float(wrist_pose[0]),
                   float(port_position[1]) - float(wrist_pose[1]))
    at_wrist = b.artifact.decide.HINT_AT_WRIST_REL * length  # no lever about a port there
    reason = "" if (d > at_wrist and d < length) else text["outside"]
    if not reason and not all(map(math.isfinite, row)):
        reason = text["nonfinite"]
    f64 = np.float64
    if model == "pinned":
        a, c = row[4], row[5]
        tol = b.manifest["model_meta"]["newton_tol"]
        mz = float(wrist_wrench[2])
        if not reason and not (abs(row[16]) <= tol and abs(row[17]) <= tol):
            reason = text["no_convergence"]
        if not reason and not (0.0 < a < length):
            reason = text["outside"]
        if not reason and not abs(mz) <= sigmas * sd:
            reason = _moment_reason(text, mz, sigmas, sd)
        J = o[:4].reshape(2, 2) if not reason else np.full((2, 2), np.nan)
        return WrenchEstimate(model, o[4], o[5], o[6], o[7], o[8], o[9:12], o[12:14], o[14],
                              f64(c * a / length), f64(mz), o[15], J, np.bool_(not reason),
                              np.str_(reason))
    a, ph = row[0], float(wrist_pose[2])
    if not reason and not (0.0 < a < length):
        reason = text["outside"]
    f_ax = row[9] * math.cos(ph) + row[10] * math.sin(ph)
    return WrenchEstimate(model, o[0], o[1], o[3], o[12], f64(ph), o[6:9], o[9:11],
                          f64(f_ax), o[2], o[5], f64(0.0), np.full((2, 2), np.nan),
                          np.bool_(not reason), np.str_(reason))


def _rows(model, out, wrist, wr, port, length, sd, moment_sigmas, batched, b) -> WrenchEstimate:
    """The estimate of every row from the generated function's output (N, n_out)."""
    n = len(out)
    text = b.manifest["model_meta"]["reasons"]
    # the first flag of each row as a small integer (object arrays of text are slow to test)
    code = np.zeros(n, np.int8)

    def flag(k: int, bad: np.ndarray) -> None:
        code[(code == 0) & bad] = k

    d = np.hypot(*(port - wrist[:, :2]).T)
    flag(1, ~((d > b.artifact.decide.HINT_AT_WRIST_REL * length) & (d < length)))
    with np.errstate(invalid="ignore", divide="ignore"):
        flag(2, ~np.isfinite(out).all(axis=1))
        if model == "pinned":
            J = out[:, :4].reshape(n, 2, 2).copy()
            a, c, fp, ya, ph = (out[:, k] for k in range(4, 9))
            tip = out[:, 9:12]
            f_tip, f_ax, d_th = out[:, 12:14], out[:, 14], out[:, 15]
            tol = b.manifest["model_meta"]["newton_tol"]
            flag(3, ~((np.abs(out[:, 16]) <= tol) & (np.abs(out[:, 17]) <= tol)))
            flag(1, ~((a > 0) & (a < length)))
            ct = c * a / length
            mz = wr[:, 2]
            flag(4, ~(np.abs(mz) <= moment_sigmas * sd))
        else:
            a, c, ct, fp = (out[:, k] for k in range(4))
            mz, tip, f_tip = out[:, 5], out[:, 6:9], out[:, 9:11]
            ya = out[:, 12]
            ph = wrist[:, 2].copy()
            t = np.column_stack([np.cos(ph), np.sin(ph)])
            f_ax = (f_tip * t).sum(axis=1)
            d_th = np.zeros(n)
            J = np.full((n, 2, 2), np.nan)
            flag(1, ~((a > 0) & (a < length)))
    valid = code == 0
    J[~valid] = np.nan
    reason = np.array(["", text["outside"], text["nonfinite"], text["no_convergence"], ""],
                      dtype=object)[code]
    bad_m = np.flatnonzero(code == 4)
    reason[bad_m] = [_moment_reason(text, m, moment_sigmas, sd) for m in mz[bad_m]]
    s = (lambda x: x) if batched else (lambda x: x[0])
    return WrenchEstimate(model, s(a), s(c), s(fp), s(ya), s(ph), s(np.ascontiguousarray(tip)),
                          s(np.ascontiguousarray(f_tip)), s(f_ax), s(ct), s(mz), s(d_th), s(J),
                          s(valid), s(reason.astype(str)))
