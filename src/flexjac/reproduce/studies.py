"""The studies around Fig. 7 and the Discussion: the Liberty band, its dependence on
the rotation of the configuration and on how the worst case is sampled, the
closed loop of eq. (4), and the introduction's cantilever.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from flexjac import planar
from flexjac.reproduce.control import TwoLinkArm, simulate
from flexjac.reproduce.figures import FigureData, grid_minimum
from flexjac.reproduce.geometry import (
    PAPER_FORCE_SIGN,
    PAPER_LENGTH_M,
    PAPER_TIP_FORCE_OVER_EI,
    configurations_at_depths,
    true_flexion_jacobian,
)
from flexjac.reproduce.noise import (
    LIBERTY,
    NoiseLevel,
    box_vertices,
    convergent_bands,
    evaluate_noise,
    vertex_worst_case_at,
)

#: The Discussion's band for the Liberty noise: 0.55 < r/L < 0.85.
PAPER_LIBERTY_BAND = (0.55, 0.85)
#: Fig. 7's text: errors smallest at about 70 % insertion.
PAPER_MIN_R_OVER_LENGTH = 0.7

_DEFAULT_FORCE = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI


def liberty_band(r_over_length, *, level: NoiseLevel = LIBERTY, length: float = PAPER_LENGTH_M,
                 tip_force_over_ei: float = _DEFAULT_FORCE, rotation_rad: float = 0.0) -> dict:
    """The Discussion's numbers for one rotation: vertex worst case, its minimum and its bands.

    Bands: where max ||G|| over the 64 vertices is < 1, edges bisected to 1e-9 in r/L.
    """
    x = np.asarray(r_over_length, float)

    def fn(r):
        return vertex_worst_case_at(r, level, length=length, tip_force_over_ei=tip_force_over_ei,
                                    rotation_rad=rotation_rad)

    values = fn(x)
    xm, vm = grid_minimum(x, values)
    return {"rotation_rad": float(rotation_rad), "min_r_over_length": xm, "min_motion_error": vm,
            "convergent_bands": convergent_bands(x, values, refine=fn), "_values": values}


def rotation_study(r_over_length, angles_rad=None, *, level: NoiseLevel = LIBERTY,
                   length: float = PAPER_LENGTH_M,
                   tip_force_over_ei: float = _DEFAULT_FORCE, n_random: int = 2000,
                   seed: int = 12) -> FigureData:
    """The Liberty band as the whole configuration turns about the port.

    The per-axis noise box is not rotation invariant.  It is invariant under
    quarter turns, so [0, pi/2) covers every case; the mirror y -> -y maps
    (angle, F_t/EI) to (-angle, -F_t/EI), so for a fixed force sign the
    curve need not be symmetric about pi/4.
    """
    angles = np.linspace(0, np.pi / 2, 13) if angles_rad is None else np.asarray(angles_rad, float)
    x = np.asarray(r_over_length, float)
    rows = [liberty_band(x, level=level, length=length, tip_force_over_ei=tip_force_over_ei,
                         rotation_rad=a) for a in angles]
    cols = {"rotation_rad": angles}
    cols["band_lower_r_over_length"] = np.array([r["convergent_bands"][0][0]
                                                 if r["convergent_bands"] else np.nan for r in rows])
    cols["band_upper_r_over_length"] = np.array([r["convergent_bands"][-1][1]
                                                 if r["convergent_bands"] else np.nan for r in rows])
    cols["n_bands"] = np.array([len(r["convergent_bands"]) for r in rows])
    cols["min_r_over_length"] = np.array([r["min_r_over_length"] for r in rows])
    cols["min_motion_error"] = np.array([r["min_motion_error"] for r in rows])
    # the random-sampling reading of the worst case (n_random draws per depth), per angle
    rng = np.random.default_rng(seed)
    lo_r, hi_r = [], []
    for a in angles:
        cfg = configurations_at_depths(x, length=length, tip_force_over_ei=tip_force_over_ei,
                                       rotation_rad=a)
        g = evaluate_noise(cfg, true_flexion_jacobian(cfg), level.half_widths(length),
                           rng.uniform(-1, 1, (len(x), n_random, 6))).motion_error.max(axis=1)
        b = convergent_bands(x, g)
        lo_r.append(b[0][0] if b else np.nan)
        hi_r.append(b[-1][1] if b else np.nan)
    cols["random_band_lower_r_over_length"] = np.array(lo_r)
    cols["random_band_upper_r_over_length"] = np.array(hi_r)
    for r, lo, hi in zip(rows, lo_r, hi_r):
        r["random_sampling_outer_band"] = [lo, hi]
    curves = {f"worst_rot{a:.4f}": r["_values"] for a, r in zip(angles, rows)}
    summary = [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]
    width = cols["band_upper_r_over_length"] - cols["band_lower_r_over_length"]
    return FigureData("fig7_rotation", "Liberty band against the rotation of the configuration",
                      cols, {"per_angle": summary, "curves_r_over_length": x.tolist(),
                             "curves": {k: v.tolist() for k, v in curves.items()},
                             "lower_edge_range": [float(np.nanmin(cols["band_lower_r_over_length"])),
                                                  float(np.nanmax(cols["band_lower_r_over_length"]))],
                             "upper_edge_range": [float(np.nanmin(cols["band_upper_r_over_length"])),
                                                  float(np.nanmax(cols["band_upper_r_over_length"]))],
                             "width_range": [float(np.nanmin(width)), float(np.nanmax(width))]})


def sampling_study(r_over_length, counts=(10, 100, 1000, 10000), *, repeats: int = 3,
                   level: NoiseLevel = LIBERTY, length: float = PAPER_LENGTH_M,
                   tip_force_over_ei: float = _DEFAULT_FORCE, seed: int = 11,
                   progress: Callable[[str], None] | None = None) -> FigureData:
    """How the worst case found by random sampling depends on the number of samples.

    At every depth, ``count`` fresh uniform samples of the noise box
    (repeated ``repeats`` times with independent draws) against the vertex
    maximum; bands by log-linear interpolation on the grid.
    """
    x = np.asarray(r_over_length, float)
    config = configurations_at_depths(x, length=length, tip_force_over_ei=tip_force_over_ei)
    j_true = true_flexion_jacobian(config)
    hw = level.half_widths(length)
    vertex = evaluate_noise(config, j_true, hw, box_vertices()).motion_error.max(axis=1)
    rng = np.random.default_rng(seed)
    cols = {"r_over_length": x, "worst_vertices": vertex}
    per_count = []
    finite = np.isfinite(vertex)
    for n in counts:
        if progress:
            progress(f"sampling study: {n} samples per depth x {repeats}")
        bands, ratios = [], []
        for rep in range(repeats):
            g = evaluate_noise(config, j_true, hw,
                               rng.uniform(-1, 1, (len(x), n, 6))).motion_error.max(axis=1)
            if rep == 0:
                cols[f"worst_random_{n}"] = g
            bands.append(convergent_bands(x, g))
            ok = finite & np.isfinite(g)
            ratios.append(float(np.median(g[ok] / vertex[ok])))
        lows = [b[0][0] for b in bands if b]
        highs = [b[-1][1] for b in bands if b]
        per_count.append({"samples": n, "bands_per_repeat": bands,
                          "outer_band_mean": [float(np.mean(lows)), float(np.mean(highs))]
                          if lows else None,
                          "median_ratio_to_vertex_max": float(np.mean(ratios))})
    return FigureData("fig7_sampling", "Worst case by random sampling against the vertices", cols,
                      {"per_count": per_count, "repeats": repeats,
                       "vertex_bands": convergent_bands(x, vertex)})


def closed_loop_study(*, converging_depth: float = 0.7, diverging_depth: float = 0.45,
                      level: NoiseLevel = LIBERTY, length: float = PAPER_LENGTH_M,
                      tip_force_over_ei: float = _DEFAULT_FORCE, n_steps: int = 25,
                      bias_step_m: float = 2e-3, target_offset_m: float = 5e-3,
                      seed: int = 4) -> FigureData:
    """Eq. (4) in closed loop at a depth where the metric says < 1 and one where it says > 1.

    Scenarios per depth: the flexion controller under a constant sensor bias
    equal to the worst vertex of the noise box, the measured error starting
    along the top right singular vector of that G (Cartesian wrist and a
    two-link arm); the flexion controller with fresh uniform noise every
    cycle; and the lever controller about the ray-estimated port, without
    noise.  The plant holds F_p/EI, as the flexion Jacobian assumes.
    """
    hw = level.half_widths(length)
    vertices = box_vertices()
    cols, scenarios = {"step": np.arange(n_steps + 1)}, []
    for depth_name, depth in (("converging", converging_depth), ("diverging", diverging_depth)):
        cfg = configurations_at_depths([depth], length=length, tip_force_over_ei=tip_force_over_ei)
        j_true = true_flexion_jacobian(cfg)
        g = evaluate_noise(cfg, j_true, hw, vertices).motion_error[0]
        u = vertices[int(np.argmax(g))]
        w_meas = cfg.wrist_pose[0] + u[:3] * hw[:3]
        t_meas = cfg.tip_pose[0] + u[3:] * hw[3:]
        G = np.eye(2) - j_true[0] @ np.linalg.inv(planar.flexion_jacobian(w_meas, t_meas, length))
        top_in = np.linalg.svd(G)[2][0]
        wrist0, port = cfg.wrist_pose[0, :2], cfg.port_position[0]
        arm = TwoLinkArm(base=tuple(wrist0 - np.array([0.1, 0.45])))
        common = {"port_force_over_ei": float(cfg.port_force_over_ei[0]), "n_steps": n_steps}
        runs = [
            ("flexion_bias_cartesian", simulate(wrist0, port, length, t_meas[:2] + bias_step_m * top_in,
                                                noise_half_widths=hw, noise="fixed", noise_unit=u,
                                                **common)),
            ("flexion_bias_two_link", simulate(wrist0, port, length, t_meas[:2] + bias_step_m * top_in,
                                               noise_half_widths=hw, noise="fixed", noise_unit=u,
                                               arm=arm, **common)),
            ("flexion_uniform_cartesian", simulate(
                wrist0, port, length, cfg.tip_pose[0, :2] + target_offset_m / np.sqrt(2),
                noise_half_widths=hw, noise="uniform", rng=np.random.default_rng(seed), **common)),
            ("lever_rays_cartesian", simulate(wrist0, port, length,
                                              cfg.tip_pose[0, :2] + target_offset_m / np.sqrt(2),
                                              controller="lever", **common)),
        ]
        for name, tr in runs:
            key = f"{depth_name}_{name}"
            col = np.full(n_steps + 1, np.nan)
            col[:len(tr.measured_error)] = tr.measured_error
            cols[f"measured_error_m_{key}"] = col
            col = np.full(n_steps + 1, np.nan)
            col[:len(tr.error)] = tr.error
            cols[f"true_error_m_{key}"] = col
            # eq. (15)'s error map holds step to step only when the noise does not change
            constant_noise = "_uniform_" not in name
            ratio = tr.error_ratio[np.isfinite(tr.error_ratio)] if constant_noise else np.array([])
            me = tr.motion_error[:len(ratio)]
            grows = bool(tr.measured_error[min(len(tr.measured_error) - 1, 5)]
                         > tr.measured_error[0]) or tr.status in ("diverged", "left_domain")
            scenarios.append({
                "name": key, "r_over_length": depth, "controller": tr.controller, "robot": tr.robot,
                "worst_vertex_motion_error": float(g.max()), "status": tr.status,
                "reason": tr.reason, "steps": tr.steps,
                "first_step_error_ratio": float(ratio[0]) if len(ratio) else None,
                "first_step_motion_error": float(me[0]) if len(me) else None,
                "max_ratio_over_metric": float(np.max(ratio / me)) if len(ratio) else None,
                "initial_measured_error_m": float(tr.measured_error[0]),
                "final_measured_error_m": float(tr.measured_error[-1]),
                "final_true_error_m": float(tr.error[-1]),
                "error_grew": grows,
                "motion_error_range": [float(tr.motion_error.min()), float(tr.motion_error.max())],
                "monotone_decrease": bool(np.all(np.diff(tr.measured_error) < 0)),
            })
    bias = [s for s in scenarios if "_bias_" in s["name"]]
    agree = all((s["worst_vertex_motion_error"] < 1) == s["monotone_decrease"] and
                (s["worst_vertex_motion_error"] > 1) == s["error_grew"] for s in bias)
    return FigureData("closed_loop", "Closed loop, eq. (4): tip error against controller cycles",
                      cols, {"scenarios": scenarios, "bias_runs_agree_with_metric": agree,
                             "converging_depth": converging_depth,
                             "diverging_depth": diverging_depth})


def cantilever() -> dict:
    """The introduction's 15 mm cantilever (flexjac.reproduce.instruments), plus what F_t/EI = 3 means."""
    from flexjac.reproduce.instruments import zeus_cantilever

    out = dict(zeus_cantilever())
    out["tip_force_n_for_paper_force_over_ei"] = PAPER_TIP_FORCE_OVER_EI * out["ei_n_m2"]
    out["tip_force_n_for_paper_force_over_ei_implied_ei"] = (PAPER_TIP_FORCE_OVER_EI
                                                            * out["implied_ei_n_m2"])
    return out
