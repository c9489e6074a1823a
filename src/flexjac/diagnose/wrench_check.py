"""What a wrist force/torque sensor adds to `flexjac diagnose` (the report's "wrench" section).

Runs after the search, only when the dataset has the optional columns ``fx_w, fy_w, mz_w``
(the force and the moment about the wrist point that the robot applies to the shaft, world
frame; shared/spec/dataset.md).  It changes nothing the search decided; it checks it:

- **residual**: measured minus predicted wrist wrench of the paper's model and of the final
  one, per component, RMS over the held-out rows against the wrench noise (sidecar
  ``noise.force_n``, ``noise.moment_n_m``, else the defaults of flexjac.wrench).  The
  prediction (:func:`statics`) is the small-deflection statics with the recorded tip force and
  the port force normal to the shaft at the port: pinned, the moment balance about the wrist
  with m_z = 0; with ``distributed_load`` q its share; with ``wrist_clamp`` the clamped beam's
  F_p from the port's offset from the recorded wrist line, and m_z from the balance.
- **verdict** (flexjac.diagnose.wrench_verdict): the wrench consistent or inconsistent with
  that prediction under the noise it carries, and the sensor effect ``wrench_scale`` (gain,
  offsets) when a gain makes it consistent; a named gain is undone before the EI and the tip.
- **clamp test**: under a pinned wrist mz_w is noise: chi^2 = sum (mz_w / sd_m)^2 with N
  degrees of freedom; p < CLAMP_P contradicts the pinned wrist (a clamped wrist shows
  directly), and the section says whether the search named ``wrist_clamp``.
- **EI**: the recorded poses are linear in F_p/EI (planar.forward, eq. 18, linearised; the
  clamped beam's tip offset and turn from the recorded wrist line when ``wrist_clamp`` is
  named or the clamp test contradicts the pinned wrist), the
  wrench gives F_p in newtons (wrench.estimate_from_wrench): the weighted slope of one on the
  other is 1/EI, with a 95 % interval, beside the nominal EI and the fitted
  ``stiffness_scale`` if named.
- **added**: the held-out tip predicted from the wrist pose, the wrench and the calibrated
  port alone (wrench.estimate_from_wrench, nominal EI and the estimated EI; the clamped model
  under the same condition as the EI) beside the pose model's held-out residual.

Cost: a few batched generated calls, small beside the search's fits.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import chi2

from flexjac.wrench import FORCE_SD_N, MOMENT_SD_N_M

from . import wrench_verdict

#: A p-value of the clamp test below this contradicts the pinned wrist.
CLAMP_P = 1e-3
Z95 = 1.959963984540054
COMPONENTS = ("fx_w", "fy_w", "mz_w")


def _frame(rows, angle=None):
    """(t, n, a, v): the unit chord (wrist to port, or along ``angle``), its normal, the port's
    coordinates along and across it."""
    rel = rows.port - rows.wrist[:, :2]
    if angle is None:
        t = rel / np.hypot(*rel.T)[:, None]
    else:
        t = np.c_[np.cos(angle), np.sin(angle)]
    n = np.c_[-t[:, 1], t[:, 0]]
    return t, n, np.sum(rel * t, axis=1), np.sum(rel * n, axis=1)


#: Fixed-point passes of the port force's tilt (its change is O(tilt^2) per pass: 3 leave
#: < 1e-6 of F_p at F L^2 / EI ~ 0.25)
TILT_PASSES = 3


def _turn(v: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """The vectors v (N, 2) turned CCW by ``angle`` (N,)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.c_[c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1]]


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]


def statics(wrist: np.ndarray, port: np.ndarray, force: np.ndarray, length: float, ei: float,
            values: dict) -> np.ndarray:
    """The wrist wrench (N, 3: fx_w, fy_w N, mz_w N m, world frame) a model predicts from the
    wrist pose (N, 3; theta_w used by a clamped wrist only), the calibrated port (N, 2) and
    the tip force (N, 2, on the shaft).  ``values``: the named effects {name: value or None}.

    Small-deflection statics with the port force normal to the *shaft at the port*
    (frictionless): the normal of the wrist-to-port line turned by the shaft's tilt there
    (pinned: y'(a) - y(a)/a, derive/effects/effects.py port_tilt; clamped: y'(a) in the frame
    of theta_w, clamped_port_slope), the tip force acting at the model's tip (pinned: L along
    the chord, which the port sits y(a) off, eq. 10; clamped: (L, y(L)) of the cantilever),
    the port moved by F_p / k along its normal with ``port_compliance``.  Force balance
    f_w - F_p n_p + f + (0, -q L) = 0; moment about the wrist
    m_z - F_p (r_p x n_p) + r_t x f + M_q = 0 (pinned: m_z = 0 gives F_p), M_q the load's
    moment over the bent shape (derive's pinned_area).
    """
    L = length
    q = float(values.get("distributed_load") or 0.0)
    kei = ei * float(values.get("stiffness_scale") or 1.0)
    k = values.get("port_compliance")
    comp = 0.0 if not k else 1.0 / float(k)
    f = np.asarray(force, float)
    wp = np.asarray(wrist, float)[:, :2]
    n_rows = len(f)
    Fp = np.zeros(n_rows)
    if "wrist_clamp" in values:
        theta = np.asarray(wrist, float)[:, 2] / (1.0 + float(values.get("wrist_angle_scale") or 0.0))
        t = np.c_[np.cos(theta), np.sin(theta)]
        n = np.c_[-t[:, 1], t[:, 0]]
        rel = port - wp
        a, v = np.sum(rel * t, axis=1), np.sum(rel * n, axis=1)
        Ft = np.sum(f * n, axis=1)
        w = -q * t[:, 0]  # the load's normal component per length
        # cantilever from the clamp, the port where the beam passes (moved by F_p / k):
        # EI y(a) = F_t a^2 (3L - a)/6 - F_p a^3/3 + w a^2 (6L^2 - 4La + a^2)/24 = EI (v + F_p/k)
        Fp = ((Ft * a**2 * (3 * L - a) / 6 + w * a**2 * (6 * L**2 - 4 * L * a + a**2) / 24 - kei * v)
              / (a**3 / 3 + kei * comp))
        c, ct, wn = Fp / kei, Ft / kei, w / kei
        slope = -c * a**2 / 2 + ct * a * (2 * L - a) / 2 + wn * a * (3 * L**2 - 3 * L * a + a**2) / 6
        n_p = _turn(n, np.arctan(slope))
        y_tip = ct * L**3 / 3 - c * a**2 * (3 * L - a) / 6 + wn * L**4 / 8
        tip = L * t + y_tip[:, None] * n
        r_p = rel + (Fp * comp)[:, None] * n_p
        load_moment = -q * L**2 * t[:, 0] / 2  # of (0, -q) per length about the wrist
        mz = Fp * _cross(r_p, n_p) - _cross(tip, f) - load_moment
    else:
        n_p = None
        for _ in range(TILT_PASSES + 1):
            rel = port - wp + (0.0 if n_p is None else (Fp * comp)[:, None] * n_p)
            a = np.hypot(*rel.T)
            t = rel / a[:, None]
            n = np.c_[-t[:, 1], t[:, 0]]
            b = L - a
            c = Fp / kei
            wn = -q * t[:, 0] / kei  # (the chord's normal differs by O(y(a)/a): second order)
            y_a = -c * a**2 * b**2 / (3 * L) + wn * a * (L**3 - 2 * L * a**2 + a**3) / 24  # eq. (10)
            tilt = c * a**2 * b / (3 * L) + wn * a**2 * (3 * a - 4 * L) / 24  # port_tilt
            chord = _turn(t, -np.arctan(y_a / a))
            n_p = _turn(n, tilt)
            lever = L * _cross(chord, f)
            # the load at x u + y(x) n_u along the chord: -q int r_x = -q (u_x L^2/2 - u_y Y)
            area = wn * L**5 / 120 - c * a * (L**3 - 2 * L * a**2 + a**3) / 24  # pinned_area
            load_moment = -q * (L**2 * chord[:, 0] / 2 - chord[:, 1] * area)
            Fp = (lever + load_moment) / _cross(rel, n_p)  # pinned: m_z = 0
        mz = np.zeros(n_rows)
    fw = Fp[:, None] * n_p - f + np.c_[np.zeros(n_rows), np.full(n_rows, q * L)]
    return np.c_[fw, mz]


def predicted_wrench(rows, values: dict) -> np.ndarray:
    """The wrist wrench (N, 3) a model predicts from the recorded wrist, port and tip force
    (:func:`statics`; ``values``: the report's ``fitted_values``, {} for the paper's model)."""
    return statics(rows.wrist, rows.port, rows.force, rows.length, rows.ei, values)


def _noise(ds) -> dict:
    given = ds.noise or {}
    sf, sm = given.get("force_n"), given.get("moment_n_m")
    return {"force_n": float(sf) if sf else FORCE_SD_N, "moment_n_m": float(sm) if sm else MOMENT_SD_N_M,
            "source": "sidecar" if (sf and sm) else
            "default (docs/sensing.md: ATI Gamma force resolution, assumed moment noise)"
            + ("; force from the sidecar" if sf else "") + ("; moment from the sidecar" if sm else "")}


def _residual(measured, predicted, idx, sd) -> dict:
    r = (measured - predicted)[idx]
    rms = np.sqrt(np.mean(r**2, axis=0))
    scale = np.array([sd["force_n"], sd["force_n"], sd["moment_n_m"]])
    return {"rms": dict(zip(COMPONENTS, rms.tolist())),
            "rms_over_noise": dict(zip(COMPONENTS, (rms / scale).tolist()))}


def clamp_test(mz: np.ndarray, sd_m: float, named: list[str]) -> dict:
    """mz_w against 0 (a pinned wrist) in units of its noise: chi^2 with N dof."""
    z = mz / sd_m
    stat = float(np.sum(z**2))
    p = float(chi2.sf(stat, len(z)))
    contradicted = p < CLAMP_P
    clamp_named = "wrist_clamp" in named
    if contradicted:
        verdict = ("mz_w contradicts a pinned wrist: the wrist transmits a moment (wrist_clamp); "
                   + ("the search named wrist_clamp" if clamp_named else
                      "the search did NOT name wrist_clamp: the pose model's effects are "
                      "contradicted by the wrench"))
    else:
        verdict = ("mz_w is consistent with a pinned wrist" +
                   ("; but the search named wrist_clamp, which the moment does not support"
                    if clamp_named else ""))
    return {"chi2_per_row": stat / len(z), "p_value": p, "threshold_p": CLAMP_P,
            "max_abs_z": float(np.max(np.abs(z))), "share_beyond_5_sigma": float(np.mean(np.abs(z) > 5)),
            "mean_mz_n_m": float(np.mean(mz)), "contradicts_pinned": contradicted,
            "wrist_clamp_named": clamp_named, "verdict": verdict}


def _slope_inverse(y, x) -> tuple[float, float, float]:
    """y = x / EI through the origin (y noisy, x nearly exact): (EI, low, high), 95 %."""
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    sxx = float(np.sum(x**2))
    if len(x) < 3 or sxx == 0:
        return math.nan, math.nan, math.nan
    s = float(np.sum(x * y)) / sxx
    se = math.sqrt(float(np.sum((y - s * x) ** 2)) / (len(x) - 1) / sxx)
    lo, hi = s - Z95 * se, s + Z95 * se
    return 1.0 / s, (1.0 / hi if hi > 0 else math.nan), (1.0 / lo if lo > 0 else math.inf)


def _pose_response(rows, c0: np.ndarray, sd_p: float, sd_a: float):
    """The recorded poses as y = g c (pinned, eq. 18 linearised at c0 = F_p/EI): the
    observables (tip x, y, angle, wrist angle) minus the prediction at c0 plus g c0, the
    derivative g and the weights 1/sd, each (N, 4)."""
    from flexjac import planar

    h = 1e-4 / rows.length**2
    wp, pp, L = rows.wrist[:, :2], rows.port, rows.length
    f0 = planar.forward(wp, pp, L, port_force_over_ei=c0, allow_invalid=True)
    f1 = planar.forward(wp, pp, L, port_force_over_ei=c0 + h, allow_invalid=True)

    def obs(f):
        return np.c_[f.tip_pose, f.wrist_angle]

    g = (obs(f1) - obs(f0)) / h
    rec = np.c_[rows.tip, rows.wrist[:, 2]]
    d = rec - obs(f0)
    d[:, 2:] = (d[:, 2:] + math.pi) % (2 * math.pi) - math.pi
    ok = np.asarray(f0.valid) & np.asarray(f1.valid)
    w = np.array([1 / sd_p, 1 / sd_p, 1 / sd_a, 1 / sd_a])
    return np.where(ok[:, None], d + g * c0[:, None], np.nan), g, w


def ei_estimate(rows, wrench, values: dict, pose_noise: tuple[float, float]) -> dict:
    """EI from the poses' F_p/EI against the wrench's F_p (all rows): the poses are linear
    in F_p/EI (y = g F_p / EI), the wrench gives F_p in newtons; weighted least squares of
    y on g F_p through the origin gives 1/EI."""
    from flexjac.wrench import api as wrench_api

    L = rows.length
    out = {"nominal_ei_n_m2": rows.ei, "relation": None}
    if "distributed_load" in values:
        return {**out, "ei_n_m2": None, "note": "not estimated: the point-load relation of the "
                "poses and the wrench does not hold under the named distributed_load"}
    sd_p, sd_a = pose_noise
    if "wrist_clamp" in values:
        t, n, a, _ = _frame(rows, rows.wrist[:, 2])
        Ft = np.sum(rows.force * n, axis=1)
        Fp = np.sum(wrench[:, :2] * n, axis=1) + Ft  # R_w - F_p + F_t = 0
        # the cantilever from the clamp: EI y(L) = F_t L^3/3 - F_p a^2 (3L - a)/6 and
        # EI y'(L) = F_t L^2/2 - F_p a^2/2; y(L), y'(L) from the recorded tip and wrist poses
        rel = rows.tip[:, :2] - rows.wrist[:, :2]
        turn = (rows.tip[:, 2] - rows.wrist[:, 2] + math.pi) % (2 * math.pi) - math.pi
        x = np.c_[Ft * L**3 / 3 - Fp * a**2 * (3 * L - a) / 6, Ft * L**2 / 2 - Fp * a**2 / 2].ravel()
        y = np.c_[np.sum(rel * n, axis=1), np.tan(turn)].ravel()
        wt = np.tile([1.0 / math.hypot(sd_a * L, sd_p), 1.0 / (sd_a * math.sqrt(2))], len(a))
        out["relation"] = ("clamped: the tip's offset and turn from the recorded wrist line "
                           "against the wrench's loads")
    else:
        est = wrench_api.estimate_from_wrench(rows.wrist, wrench, rows.port, L, rows.ei,
                                           moment_sd=1e300)  # the moment is the clamp test's
        Fp = np.where(np.asarray(est.valid), np.asarray(est.port_force, float), np.nan)
        ei0 = rows.ei * float(values.get("stiffness_scale") or 1.0)  # linearised there
        yy, g, w = _pose_response(rows, np.nan_to_num(Fp) / ei0, sd_p, sd_a)
        x, y, wt = (g * Fp[:, None]).ravel(), yy.ravel(), np.tile(w, len(Fp))
        out["relation"] = ("pinned: the recorded poses (eq. 18 linearised in F_p/EI) against the "
                           "wrench's F_p (wrench.estimate_from_wrench)")
    ei, lo, hi = _slope_inverse(y * wt, x * wt)
    out.update(ei_n_m2=ei, interval_95_n_m2=[lo, hi], ratio_to_nominal=ei / rows.ei,
               interval_note="from the scatter only: the small-deflection relation's own bias "
               "(~1 % of EI at F L^2/EI ~ 0.1, more at larger loads) is not in it")
    if "stiffness_scale" in values:
        k = float(values["stiffness_scale"])
        out["fitted_stiffness_scale"] = k
        out["stiffness_scale_in_interval"] = bool(lo <= k * rows.ei <= hi)
        out["ratio_to_fitted"] = ei / (k * rows.ei)
    out["nominal_in_interval"] = bool(lo <= rows.ei <= hi)
    return out


def _tip_gap(rows, wrench, idx, ei, model) -> dict:
    from flexjac.wrench import api as wrench_api

    est = wrench_api.estimate_from_wrench(rows.wrist[idx], wrench[idx], rows.port[idx], rows.length, ei,
                                       model=model, moment_sd=1e300)  # the moment is judged by the clamp test
    ok = np.asarray(est.valid)
    d = est.tip_pose[ok] - rows.tip[idx][ok]
    ang = (d[:, 2] + math.pi) % (2 * math.pi) - math.pi
    return {"ei_n_m2": ei, "model": model, "rows_valid": int(ok.sum()), "rows": int(len(idx)),
            "tip_position_rms_m": (float(np.sqrt(np.mean(np.sum(d[:, :2] ** 2, axis=1))))
                                   if ok.any() else None),
            "tip_angle_rms_rad": float(np.sqrt(np.mean(ang**2))) if ok.any() else None,
            "flags": sorted({str(r) for r in np.atleast_1d(est.reason)[~ok]})}


def _verdict(rows, wrench, values, sd, pose, test, alpha) -> dict:
    """wrench_verdict.judge of the wrench against the model ``values`` (or why not)."""
    odd = [e for e in values if e not in wrench_verdict.JUDGED]
    if odd:
        return wrench_verdict.not_judged(
            f"not judged: the small-deflection statics do not predict the wrench under {odd[0]}")
    kei = rows.ei * float(values.get("stiffness_scale") or 1.0)
    load = float(np.percentile(np.hypot(*np.asarray(rows.force, float).T), 95)) * rows.length**2 / kei
    if load > wrench_verdict.LOAD_LIMIT:
        return wrench_verdict.not_judged(
            f"not judged: tip loads F L^2/EI up to {load:.3g} (95th percentile), beyond the "
            f"small-deflection statics' {wrench_verdict.LOAD_LIMIT:g}")
    clamped = "wrist_clamp" in values
    train = np.setdiff1d(np.arange(len(wrench)), test)
    pred, C = wrench_verdict.prediction_covariance(
        lambda w: statics(w, rows.port, rows.force, rows.length, rows.ei, values),
        np.array(rows.wrist, float), clamped, sd, (pose["position_m"], pose["angle_rad"]))
    ok = np.all(np.isfinite(pred), axis=1) & np.all(np.isfinite(C), axis=(1, 2))
    if ok.sum() < len(ok):
        train, test = np.intersect1d(train, np.flatnonzero(ok)), np.intersect1d(test, np.flatnonzero(ok))
    if len(train) < 3 or len(test) < 3:
        return wrench_verdict.not_judged("not judged: fewer than 3 training or held-out rows "
                                         "with a finite prediction")
    load = "distributed_load" in values
    out = {**wrench_verdict.judge(wrench, pred, C, clamped, train, test, alpha, load=load),
           "rows_judged": int(len(test))}
    if load:  # what the wrench says of the load: fy_w's constant is q L's correction
        q = float(values["distributed_load"] or 0.0)
        out["load_from_wrench"] = {"q_n_per_m": q + out["load_fy_n"] / rows.length,
                                   "fitted_q_n_per_m": q}
    return out


def wrench_section(ds, rows, test: np.ndarray, summary: dict) -> dict | None:
    """The report's "wrench" section (module docstring), or None without the columns."""
    wrench = getattr(ds, "wrist_wrench", None)
    if wrench is None:
        return None
    raw = np.asarray(wrench, float)
    sd = _noise(ds)
    final = summary["fitted_values"]
    named = summary["named_effects"]
    clamp = clamp_test(raw[:, 2], sd["moment_n_m"], named)
    # the wrench's own verdict on the wrist decides which statics the EI and the tip use
    wrist = ("clamped (named)" if "wrist_clamp" in named else
             "clamped (the clamp test)" if clamp["contradicts_pinned"] else "pinned")
    values = {**final, "wrist_clamp": None} if wrist != "pinned" else final
    pose = summary["noise"]
    verdict = _verdict(rows, raw, values, sd, pose, test, summary.get("alpha", 0.01))
    # a named wrench_scale is undone before the wrench estimates EI and the tip
    wrench = wrench_verdict.correct(raw, verdict)
    ei = {**ei_estimate(rows, wrench, values, (pose["position_m"], pose["angle_rad"])), "wrist": wrist}
    if verdict["wrench_scale_named"]:
        before = ei_estimate(rows, raw, values, (pose["position_m"], pose["angle_rad"]))
        ei["wrench"] = "corrected by the named wrench_scale: (reading - offset) / gain"
        ei["uncorrected"] = {k: before.get(k) for k in ("ei_n_m2", "interval_95_n_m2",
                                                         "ratio_to_nominal", "nominal_in_interval")}
    model = "pinned" if wrist == "pinned" else "clamped"
    added = {"pose_model": {"paper": summary["gap"]["before"], "final": summary["gap"]["after"]},
             "wrench_nominal_ei": _tip_gap(rows, wrench, test, rows.ei, model)}
    if ei.get("ei_n_m2") and math.isfinite(ei["ei_n_m2"]) and ei["ei_n_m2"] > 0:
        added["wrench_estimated_ei"] = _tip_gap(rows, wrench, test, ei["ei_n_m2"], model)
    return {"noise": sd, "held_out_rows": int(len(test)),
            "residual": {"paper": _residual(raw, predicted_wrench(rows, {}), test, sd),
                         "final": _residual(raw, predicted_wrench(rows, final), test, sd)},
            "clamp_test": clamp, "verdict": verdict, "ei": ei, "added": added}


def name_wrench_scale(summary: dict) -> None:
    """Add ``wrench_scale`` (value: the gain) to the report's named effects and fitted values
    when the wrench section named it; the pose search's names and verdict are untouched."""
    verdict = (summary.get("wrench") or {}).get("verdict") or {}
    if verdict.get("wrench_scale_named") and "wrench_scale" not in summary["named_effects"]:
        summary["named_effects"].append("wrench_scale")
        summary["fitted_values"]["wrench_scale"] = verdict["gain"]["value"]


def format_lines(section: dict | None) -> list[str]:
    """The printed lines of the section ([] without it)."""
    if not section:
        return []
    res, ct, ei, add = section["residual"], section["clamp_test"], section["ei"], section["added"]
    lines = [f"wrist force/torque sensor (noise {section['noise']['force_n'] * 1e3:.3g} mN, "
             f"{section['noise']['moment_n_m'] * 1e3:.3g} mN m; {section['noise']['source']}):"]
    for tag in ("paper", "final"):
        r = res[tag]["rms_over_noise"]
        lines.append(f"  wrench residual, {tag + ' model':<12} RMS/noise fx_w {r['fx_w']:.3g}, "
                     f"fy_w {r['fy_w']:.3g}, mz_w {r['mz_w']:.3g} (held out)")
    lines.append(f"  clamp test: chi2/N = {ct['chi2_per_row']:.3g}, p = {ct['p_value']:.3g}: {ct['verdict']}")
    wv = section.get("verdict")
    if wv:
        lines.append(f"  wrench verdict: {wv['verdict'].upper()}: {wv['why']}")
    if ei.get("ei_n_m2") is None:
        lines.append(f"  EI: {ei['note']}")
    else:
        lo, hi = ei["interval_95_n_m2"]
        text = (f"  EI from poses + wrench ({ei['wrist']} wrist): {ei['ei_n_m2']:.4g} N m^2 "
                f"(95 % {lo:.4g} - {hi:.4g}), "
                f"{ei['ratio_to_nominal']:.3g} x nominal {ei['nominal_ei_n_m2']:.4g}")
        if "fitted_stiffness_scale" in ei:
            text += (f"; fitted kappa = {ei['fitted_stiffness_scale']:.4g}, "
                     + ("inside" if ei["stiffness_scale_in_interval"] else "OUTSIDE")
                     + f" the interval ({ei['ratio_to_fitted']:.4g} x kappa EI)")
        lines.append(text)
    pm = add["pose_model"]
    lines.append(f"  held-out tip RMS, pose model: paper {pm['paper']['tip_position_rms_m'] * 1e3:.4g} mm / "
                 f"{pm['paper']['tip_angle_rms_rad'] * 1e3:.4g} mrad, final "
                 f"{pm['final']['tip_position_rms_m'] * 1e3:.4g} mm / "
                 f"{pm['final']['tip_angle_rms_rad'] * 1e3:.4g} mrad")
    for key, label in (("wrench_nominal_ei", "nominal EI"), ("wrench_estimated_ei", "estimated EI")):
        g = add.get(key)
        if g is None:
            continue
        if g["tip_position_rms_m"] is None:
            lines.append(f"  tip from wrist pose + wrench + port ({label}): no valid row "
                         f"({'; '.join(g['flags'])})")
            continue
        lines.append(f"  tip from wrist pose + wrench + port ({g['model']}, {label}): "
                     f"{g['tip_position_rms_m'] * 1e3:.4g} mm / {g['tip_angle_rms_rad'] * 1e3:.4g} mrad "
                     f"({g['rows_valid']}/{g['rows']} rows valid)")
    return lines
