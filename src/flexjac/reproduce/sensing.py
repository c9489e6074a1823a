"""Which sensing gives eq. (4) the larger convergent region: the Discussion's wrist F/T sensor.

Fig. 7's axes (worst-case ||I - J Jhat^-1||_2 over the noise box against r/L, the box's
vertices as in :mod:`flexjac.reproduce.noise`) for three measurements of the same shaft:

(a) the endpoint poses, the paper's pipeline (eqs. 8-14), Liberty noise on both poses;
(b) the wrist pose (Liberty) + the wrist wrench + the calibrated port, fused
    (:func:`wrench.fuse`): no tip tracker;
(c) all of them fused.

Noise half-widths: the Liberty level the paper quotes (0.0021 L, 0.0026 rad); the force
resolution of the ATI Gamma SI-32-2.5 (1/160 N, :data:`GAMMA_FORCE_N`) and, for a cheaper
sensor, the Robotiq FT 300-S (0.1 N); the port calibration error :data:`PORT_CALIBRATION_M`
(stated, swept in :data:`PORT_ERRORS_M`).  The fused estimator weighs each axis by the sd of
its uniform box (half-width / sqrt 3).  mz_w does not enter the pinned estimate (its model
value is 0), so it has no axis in the box.  The true J is the noise-free flexion Jacobian
(port and F_p/EI fixed), as in Fig. 7.  See docs/sensing.md.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np

from flexjac import planar, wrench
from flexjac.reproduce.figures import FigureData, grid_minimum
from flexjac.reproduce.geometry import (
    PAPER_FORCE_SIGN,
    PAPER_LENGTH_M,
    PAPER_TIP_FORCE_OVER_EI,
    configurations_at_depths,
    true_flexion_jacobian,
)
from flexjac.reproduce.noise import LIBERTY, NoiseLevel, convergent_bands, vertex_worst_case_at
from flexjac.wrench import api as W
from flexjac.wrench.fusion import SensorNoise

#: ATI Gamma SI-32-2.5 resolution of Fx, Fy: 1/160 N = 6.25 mN (docs/sensing.md: the source).
GAMMA_FORCE_N = 1.0 / 160.0
#: Robotiq FT 300-S resolution: 0.1 N (same source), a cheaper wrist sensor.
FT300_FORCE_N = 0.1
#: The stated port calibration accuracy: 1 mm (pivot calibration with a Liberty-class tracker,
#: whose RMS accuracy is 0.76 mm; docs/sensing.md), and the sweep around it.
PORT_CALIBRATION_M = 1e-3
PORT_ERRORS_M = (0.0, 0.5e-3, 1e-3, 2e-3, 4e-3)
#: The estimator's EI over the true EI: a stiffness known to +-20 %.
EI_SCALES = (0.8, 1.2)
#: A port calibration error large enough for (b) to diverge somewhere, for the closed loop's
#: divergent side, m.
STRESS_PORT_M = 10e-3
#: The step ratio may exceed the first-order bound by this factor (a finite step: near the
#: port, r/L = 0.95, a 0.2 mm step is 1 % of the wrist-to-port distance).
RATIO_TOL = 1.10
#: A predicted tip error below this ends the closed loop (converged), m.
CONVERGED_M = 1e-9
#: The nominal EI the simulated sessions use, N m^2 (the dataset contract's example).
EI_N_M2 = 1.15
#: The sd floor of an axis with no noise (its weight stays finite, the information matrix
#: well above the rank test's 1e-12), m or N.
SD_FLOOR = 1e-6
SETUPS = {"a": ("wrist_pose", "tip_pose"), "b": ("wrist_pose", "wrist_wrench", "port_position"),
          "c": ("wrist_pose", "tip_pose", "wrist_wrench", "port_position")}
LABELS = {"a": "(a) endpoint poses (paper)", "b": "(b) wrist pose + wrench + port",
          "c": "(c) all fused"}
_AXES = {"wrist_pose": 3, "tip_pose": 3, "wrist_wrench": 2, "port_position": 2}
_FORCE = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI


def half_widths(length: float, force_n: float, port_m: float, level: NoiseLevel = LIBERTY) -> dict:
    """The noise box per sensor: (3,), (3,), (2,) fx fy, (2,); m, rad, N."""
    p, q = level.position_over_length * length, level.angle_rad
    return {"wrist_pose": np.array([p, p, q]), "tip_pose": np.array([p, p, q]),
            "wrist_wrench": np.array([force_n, force_n]), "port_position": np.array([port_m, port_m])}


def _vertices(sensors, hw) -> np.ndarray:
    """The box's vertices over the axes with noise (zero-width axes stay 0): (V, total axes)."""
    widths = np.concatenate([hw[s] for s in sensors])
    live = np.flatnonzero(widths > 0)
    out = np.zeros((2 ** len(live), len(widths)))
    out[:, live] = np.array(list(itertools.product((-1.0, 1.0), repeat=len(live))))
    return out * widths


def measurements(config, ei: float = EI_N_M2) -> dict:
    """Noise-free readings of every sensor (N rows); the wrench from the statics of eq. (1)."""
    d = config.tip_pose[:, :2] - config.wrist_pose[:, :2]
    wrench = W.wrist_wrench_of(np.arctan2(d[:, 1], d[:, 0]), config.port_arc_length,
                               config.port_force_over_ei, config.length, ei)
    return {"wrist_pose": config.wrist_pose, "tip_pose": config.tip_pose, "wrist_wrench": wrench,
            "port_position": config.port_position}


def _noise(hw) -> SensorNoise:
    sd = {k: np.maximum(v / np.sqrt(3.0), SD_FLOOR) for k, v in hw.items()}
    return SensorNoise(wrist_pose=tuple(sd["wrist_pose"]), tip_pose=tuple(sd["tip_pose"]),
                       wrist_wrench=(*sd["wrist_wrench"], W.MOMENT_SD_N_M),
                       port_position=tuple(sd["port_position"]))


def _readings(config, sensors, offsets, ei: float = EI_N_M2) -> dict:
    """Every configuration's readings + every offset: {sensor: (N V, width)}."""
    n, v = len(config), len(offsets)
    meas = measurements(config, ei)
    cols, k = {}, 0
    for s in sensors:
        off = offsets[:, k:k + _AXES[s]]
        k += _AXES[s]
        if s == "wrist_wrench":
            off = np.column_stack([off, np.zeros(v)])
        cols[s] = np.repeat(meas[s], v, axis=0) + np.tile(off, (n, 1))
    return cols


def fused_motion_error(config, j_true, sensors, hw, offsets, ei: float = EI_N_M2,
                       ei_scale: float = 1.0) -> np.ndarray:
    """||G|| (N, V) of the fused estimate at the readings + each offset (V, total axes);
    inf where the estimate is undetermined or Jhat singular (no usable step).  ``ei_scale``:
    the estimator's EI over the true one (a stiffness the estimator gets wrong)."""
    cols = _readings(config, sensors, offsets, ei)
    return _evaluate(config, j_true, cols, hw, ei * ei_scale, len(offsets))[0]


def _evaluate(config, j_true, cols, hw, ei, v):
    """(||G|| (N, V), |predicted - true tip| (N, V), m) of the fused estimates of ``cols``."""
    n = len(config)
    est = wrench.fuse(config.length, ei, noise=_noise(hw), **cols)
    g = np.full(n * v, np.inf)
    tip_err = np.full(n * v, np.inf)
    ok = est.determined & np.isfinite(est.jacobian).all(axis=(1, 2))
    if ok.any():
        g[ok] = planar.motion_error(np.repeat(j_true, v, axis=0)[ok], est.jacobian[ok])
        tip_err[ok] = np.hypot(*(est.tip_pose[ok, :2] - np.repeat(config.tip_pose[:, :2], v, axis=0)[ok]).T)
    return g.reshape(n, v), tip_err.reshape(n, v)


def depth_grid(step: float = 0.01) -> np.ndarray:
    """r/L from 0.01 to 0.99: (b) and (c) converge beyond the 0.05-0.95 of Figs. 7-10."""
    n = int(round(0.98 / step)) + 1
    return np.round(np.linspace(0.01, 0.99, n), 12)


def tip_prediction_error(r_over_length, setup: str, **kw) -> np.ndarray:
    """Max |predicted - true tip| over the noise box's vertices (m): what the tip tracker, absent
    in (b), would have measured; (a) predicts nothing (the tip is tracked): 0."""
    x = np.atleast_1d(np.asarray(r_over_length, float))
    if setup == "a":
        return np.zeros(len(x))
    cfg = configurations_at_depths(x, length=PAPER_LENGTH_M, tip_force_over_ei=_FORCE)
    hw = half_widths(cfg.length, kw.get("force_n", GAMMA_FORCE_N), kw.get("port_m", PORT_CALIBRATION_M))
    offsets = _vertices(SETUPS[setup], hw)
    cols = _readings(cfg, SETUPS[setup], offsets)
    return _evaluate(cfg, true_flexion_jacobian(cfg), cols, hw, EI_N_M2, len(offsets))[1].max(axis=1)


def worst_case(r_over_length, setup: str, *, force_n: float = GAMMA_FORCE_N,
               port_m: float = PORT_CALIBRATION_M, level: NoiseLevel = LIBERTY,
               length: float = PAPER_LENGTH_M, tip_force_over_ei: float = _FORCE,
               ei_scale: float = 1.0) -> np.ndarray:
    """Max ||G|| over the noise box's vertices at each depth, for setup "a", "b" or "c"."""
    x = np.atleast_1d(np.asarray(r_over_length, float))
    if setup == "a":
        return vertex_worst_case_at(x, level, length=length, tip_force_over_ei=tip_force_over_ei)
    cfg = configurations_at_depths(x, length=length, tip_force_over_ei=tip_force_over_ei)
    hw = half_widths(length, force_n, port_m, level)
    return fused_motion_error(cfg, true_flexion_jacobian(cfg), SETUPS[setup], hw,
                              _vertices(SETUPS[setup], hw), ei_scale=ei_scale).max(axis=1)


def _bands(x, values, fn, steps):
    return convergent_bands(x, values, refine=fn, bisection_steps=steps)


def sensing_study(r_over_length, *, port_errors_m=PORT_ERRORS_M, bisection_steps: int = 20,
                  progress: Callable[[str], None] | None = None, closed_loop_steps: int = 20
                  ) -> tuple[FigureData, FigureData]:
    """The three setups at the stated levels, the port-error sweep, a cheaper F/T sensor, an
    EI the estimator gets wrong, and a closed loop of (b): (curves, closed loop) figure data."""
    x = np.asarray(r_over_length, float)
    say = progress or (lambda _m: None)
    cols = {"r_over_length": x}
    summary = {"tracker": {"position_noise_over_length": LIBERTY.position_over_length,
                           "angle_noise_rad": LIBERTY.angle_rad},
               "force_sensor": {"model": "ATI Gamma SI-32-2.5", "force_resolution_n": GAMMA_FORCE_N},
               "cheaper_force_sensor": {"model": "Robotiq FT 300-S", "force_resolution_n": FT300_FORCE_N},
               "port_calibration_m": PORT_CALIBRATION_M, "ei_n_m2": EI_N_M2,
               "worst_case": "vertices of the noise box", "setups": {}}
    for s in ("a", "b", "c"):
        say(f"sensing: setup {LABELS[s]}")
        vals = worst_case(x, s)
        cols[f"worst_{s}"] = vals
        fn = lambda r, s=s: worst_case(r, s)  # noqa: E731
        xm, vm = grid_minimum(x, vals)
        summary["setups"][s] = {"label": LABELS[s], "sensors": list(SETUPS[s]),
                                "convergent_bands": _bands(x, vals, fn, bisection_steps),
                                "min_r_over_length": xm, "min_motion_error": vm}
    sweep = []
    for e in port_errors_m:
        say(f"sensing: port calibration error {1e3 * e:g} mm")
        row = {"port_error_m": e}
        for s in ("b", "c"):
            vals = cols[f"worst_{s}"] if e == PORT_CALIBRATION_M else worst_case(x, s, port_m=e)
            cols[f"worst_{s}_port{1e3 * e:g}mm"] = vals
            row[f"bands_{s}"] = _bands(x, vals, lambda r, s=s, e=e: worst_case(r, s, port_m=e),
                                       bisection_steps)
        sweep.append(row)
    summary["port_error_sweep"] = sweep
    for s in ("b", "c"):
        tip = tip_prediction_error(x, s)
        cols[f"tip_prediction_error_m_{s}"] = tip
        summary["setups"][s]["max_tip_prediction_error_m"] = float(np.max(tip[np.isfinite(tip)]))
        summary["setups"][s]["tip_prediction_error_m_at"] = {
            f"{v:g}": float(np.interp(v, x, tip)) for v in (0.1, 0.5, 0.9)}
    cheap = {}
    for s in ("b", "c"):
        say(f"sensing: {LABELS[s]} with the FT 300-S")
        vals = worst_case(x, s, force_n=FT300_FORCE_N)
        cols[f"worst_{s}_ft300"] = vals
        cheap[s] = _bands(x, vals, lambda r, s=s: worst_case(r, s, force_n=FT300_FORCE_N),
                          bisection_steps)
    summary["cheaper_force_sensor"]["convergent_bands"] = cheap
    ei_rows = []
    for scale in EI_SCALES:  # the wrench needs EI, the poses do not
        say(f"sensing: (b) with the estimator's EI x {scale:g}")
        vals = worst_case(x, "b", ei_scale=scale)
        cols[f"worst_b_ei{scale:g}"] = vals
        ei_rows.append({"ei_scale": scale, "max_motion_error": float(np.max(vals)),
                        "bands_b": _bands(x, vals, lambda r, k=scale: worst_case(r, "b", ei_scale=k),
                                          bisection_steps)})
    summary["ei_error_sweep"] = ei_rows
    summary["comparison"] = compare(summary["setups"])
    say("sensing: closed loop of (b)")
    loop_cols, loop = closed_loop_b(x, cols["worst_b"], n_steps=closed_loop_steps)
    summary["closed_loop_b"] = loop
    return (FigureData("sensing", "Which sensing converges: poses, wrench + port, all fused", cols,
                       summary),
            FigureData("sensing_closed_loop", "Eq. (4) with the wrench as the measurement (b)",
                       loop_cols, loop))


def _width(bands) -> float:
    return float(sum(hi - lo for lo, hi in bands))


def compare(setups: dict) -> dict:
    """Where (b) and (c) extend or shrink (a)'s convergent region, in r/L."""
    a = setups["a"]["convergent_bands"]
    out = {f"width_{k}": _width(v["convergent_bands"]) for k, v in setups.items()}
    for k in ("b", "c"):
        bands = setups[k]["convergent_bands"]
        lo_a = a[0][0] if a else None
        hi_a = a[-1][1] if a else None
        lo, hi = (bands[0][0], bands[-1][1]) if bands else (None, None)
        out[f"{k}_vs_a"] = {"lower_edge_shift": None if None in (lo, lo_a) else lo - lo_a,
                            "upper_edge_shift": None if None in (hi, hi_a) else hi - hi_a,
                            "width_ratio": (_width(bands) / _width(a)) if a else None}
    return out


def closed_loop_b(grid, worst_b, *, n_steps: int = 20, start_error_m: float = 2e-4,
                  length: float = PAPER_LENGTH_M) -> tuple[dict, dict]:
    """Eq. (4) with the wrench as the measurement (setup b) under the worst vertex's constant
    bias, at the depth where (b)'s metric is smallest and, if there is one, where it exceeds 1
    most; the measured error is against the tip the wrench predicts (no tip tracker)."""
    x, g = np.asarray(grid, float), np.asarray(worst_b, float)
    finite = np.isfinite(g)
    cases = {"converging": (float(x[finite][np.argmin(g[finite])]), PORT_CALIBRATION_M)}
    above = finite & (g > 1)
    if above.any():
        cases["diverging"] = (float(x[above][np.argmax(g[above])]), PORT_CALIBRATION_M)
    else:  # (b) converges everywhere at the stated levels: its worst depth, and the depth just
        # past the threshold (the smallest metric above 1) under a 10 mm port error
        cases["worst_depth"] = (float(x[finite][np.argmax(g[finite])]), PORT_CALIBRATION_M)
        gs = worst_case(x, "b", port_m=STRESS_PORT_M)
        over = np.isfinite(gs) & (gs > 1)
        if over.any():
            cases[f"port{1e3 * STRESS_PORT_M:g}mm"] = (float(x[over][np.argmin(gs[over])]), STRESS_PORT_M)
    sensors = SETUPS["b"]
    cols, runs = {"step": np.arange(n_steps + 1)}, []
    for name, (depth, port_m) in cases.items():
        hw = half_widths(length, GAMMA_FORCE_N, port_m)
        cfg = configurations_at_depths([depth], length=length, tip_force_over_ei=_FORCE)
        j_true0 = true_flexion_jacobian(cfg)
        offsets = _vertices(sensors, hw)
        gv = fused_motion_error(cfg, j_true0, sensors, hw, offsets)[0]
        bias = offsets[int(np.argmax(gv))]
        run = _run_b(cfg, bias, start_error_m, n_steps, hw)
        for key in ("predicted_error_m", "true_error_m"):
            col = np.full(n_steps + 1, np.nan)
            col[:len(run[key])] = run[key]
            cols[f"{key}_{name}"] = col
        pe = np.asarray(run["predicted_error_m"])
        me = np.asarray(run["motion_error"][:len(pe) - 1])
        mp = np.asarray(run["motion_error_predicted"][:len(pe) - 1])
        ratio = pe[1:] / pe[:-1]
        G0 = run["G0"]
        runs.append({"name": name, "r_over_length": depth, "port_error_m": port_m,
                     "worst_vertex_motion_error": float(gv.max()), "status": run["status"],
                     "steps": max(len(pe) - 1, 0),
                     "first_step_error_ratio": float(ratio[0]) if len(ratio) else None,
                     "first_step_motion_error": float(me[0]) if len(me) else None,
                     "max_ratio_over_metric": float(np.max(ratio / me)) if len(ratio) else None,
                     "max_ratio_over_predicted_tip_metric": float(np.max(ratio / mp))
                     if len(ratio) else None,
                     "spectral_radius_G": None if G0 is None
                     else float(np.max(np.abs(np.linalg.eigvals(G0)))),
                     "monotone_decrease": bool(len(pe) > 1 and np.all(np.diff(pe) < 0)),
                     "first_step_grew": bool(len(ratio) and ratio[0] > 1),
                     "final_predicted_error_m": float(pe[-1]) if len(pe) else None,
                     "final_true_error_m": float(run["true_error_m"][-1]) if len(pe) else None})
    # where the metric is < 1 the error falls every step; where it is > 1 the first step, taken
    # along G's top singular vector, grows it (the loop may still converge when G's spectral
    # radius is < 1).  The step ratio is bounded by ||I - J~ Jhat^-1||, J~ the predicted tip's
    # sensitivity (equal to J to first order in the bias), not by the tracked-tip metric.
    agree = all((r["status"] == "ok" and r["monotone_decrease"]
                 and r["max_ratio_over_predicted_tip_metric"] <= RATIO_TOL)
                if r["worst_vertex_motion_error"] < 1 else r["first_step_grew"] for r in runs)
    return cols, {"runs": runs, "agrees_with_metric": agree}


def _run_b(cfg, bias, start_error_m, n_steps, hw, fd_step_m: float = 1e-6):
    """One closed loop; the plant holds the port and F_p/EI (as the flexion Jacobian assumes).
    Also J~ = d(predicted tip)/d(wrist) by central differences through plant, biased sensors and
    estimator: without a tip tracker the loop's error moves with J~, not with J."""
    length, port, c = cfg.length, cfg.port_position[0], float(cfg.port_force_over_ei[0])
    noise = _noise(hw)

    def sense(wrist):
        f = planar.forward(wrist, port, length, port_force_over_ei=c, allow_invalid=True)
        if not bool(f.valid):
            return f, None
        tip = np.asarray(f.tip_pose)
        ph = np.arctan2(tip[1] - wrist[1], tip[0] - wrist[0])
        wr = W.wrist_wrench_of(ph, float(f.port_arc_length), c, length, EI_N_M2)
        est = wrench.fuse(length, EI_N_M2, noise=noise, wrist_pose=np.r_[wrist, f.wrist_angle] + bias[:3],
                           wrist_wrench=wr + np.r_[bias[3:5], 0.0], port_position=port + bias[5:7])
        return f, est

    wrist = cfg.wrist_pose[0, :2].copy()
    out = {"predicted_error_m": [], "true_error_m": [], "motion_error": [], "motion_error_predicted": [],
           "status": "ok", "G0": None}
    target = None
    for _k in range(n_steps + 1):
        f, est = sense(wrist)
        if est is None or not bool(est.determined):
            out["status"] = f"left the model: {f.reason}" if est is None else f"no estimate: {est.reason}"
            break
        tip, tip_hat = np.asarray(f.tip_pose), np.asarray(est.tip_pose)[:2]
        j_true = planar.fixed_port_jacobian(wrist, port, f.port_arc_length, length, port_force_over_ei=c)
        if target is None:  # the start error along the worst direction of G
            G = np.eye(2) - j_true @ np.linalg.inv(est.jacobian)
            target = tip_hat + start_error_m * np.linalg.svd(G)[2][0]
            out["G0"] = G
        err = float(np.linalg.norm(target - tip_hat))
        if out["predicted_error_m"] and err < CONVERGED_M:
            break  # at the target to rounding: no ratio to take
        out["predicted_error_m"].append(err)
        out["true_error_m"].append(float(np.linalg.norm(target - tip[:2])))
        out["motion_error"].append(float(planar.motion_error(j_true, est.jacobian)))
        j_pred = np.empty((2, 2))
        for j in range(2):
            e = np.zeros(2)
            e[j] = fd_step_m
            hi, lo = sense(wrist + e)[1], sense(wrist - e)[1]
            j_pred[:, j] = (np.asarray(hi.tip_pose)[:2] - np.asarray(lo.tip_pose)[:2]) / (2 * fd_step_m)
        out["motion_error_predicted"].append(float(planar.motion_error(j_pred, est.jacobian)))
        wrist = wrist + np.linalg.solve(est.jacobian, target - tip_hat)  # eq. (4), J_r = I
    return out
