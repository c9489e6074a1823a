"""The 3-D evaluation: Fig. 7's band for 6-DoF noise, Figs. 6 and 9 in 3-D,
the planar results recovered, the bending plane's orientation, ball noise, the closed loop.

Each function returns a :class:`~flexjac.reproduce.figures.FigureData` (CSV columns, SI units,
and a JSON-able summary).  Geometry: :mod:`flexjac.reproduce.threed.geometry3d` (the planar
configurations turned about the port); noise: :mod:`flexjac.reproduce.threed.noise3d`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from flexjac._runtime.errors import FlexionError
from flexjac.reproduce.figures import FigureData, grid_minimum, proportionality
from flexjac.reproduce.noise import LIBERTY, NoiseLevel, convergent_bands
from flexjac.reproduce.studies import liberty_band
from flexjac.reproduce.threed import model3d
from flexjac.reproduce.threed import noise3d as N
from flexjac.reproduce.threed.geometry3d import (
    configurations_3d,
    load_direction,
    plane_orientation,
)
from flexjac.threed.control import controller_step_3d

#: Noise-axis subsets (AXES indices) for bending in the world x-y plane (b = +z).
AXIS_SETS = {
    "in_plane": N.IN_PLANE_AXES,                                   # the planar study's six
    "in_plane+z_position": (*N.IN_PLANE_AXES, 2, 8),               # + out-of-plane positions
    "in_plane+tilt_rotation": (*N.IN_PLANE_AXES, 3, 4, 9, 10),     # + rotations off z
    "all": tuple(range(12)),                                       # the 12-D box: 4096 vertices
}
#: Chords of the orientation study (world), each scanned over the roll of the plane about it.
ORIENTATION_CHORDS = {"x": (1.0, 0.0, 0.0), "xy_diagonal": (1.0, 1.0, 0.0),
                      "cube_diagonal": (1.0, 1.0, 1.0)}


def band(grid, level: NoiseLevel = LIBERTY, *, orientation=None, axes=None, values=None,
         bisection_steps: int = 30) -> dict:
    """The vertex worst case on ``grid``, its minimum and its convergent bands (edges bisected).

    values: the vertex worst case on ``grid`` when the caller has it already (the same numbers;
    the edges' bisection still evaluates its own depths)."""
    x = np.asarray(grid, float)

    def fn(r):
        return N.vertex_worst_case_at(r, level, orientation=orientation, axes=axes)

    values = fn(x) if values is None else np.asarray(values)
    xm, vm = grid_minimum(x, values)
    return {"values": values, "min_r_over_length": xm, "min_motion_error": vm,
            "convergent_bands": convergent_bands(x, values, refine=fn,
                                                 bisection_steps=bisection_steps)}


def _edges(bands):
    return (bands[0][0], bands[-1][1]) if bands else (np.nan, np.nan)


def fig7_3d(grid, *, level: NoiseLevel = LIBERTY, n_random: int = 2000, n_starts: int = 3,
            max_iter: int = 40, seed: int = 7, bisection_steps: int = 30,
            progress: Callable[[str], None] | None = None) -> tuple[FigureData, FigureData]:
    """Fig. 7 for 6-DoF Liberty noise: the worst case over the 12-D box (4096 vertices, random
    points, optimiser), by axis subset, beside the planar study; and the ball noise.  Returns
    the figure and the port-estimate columns of the same samples (for :func:`fig9_3d`)."""
    say = progress or (lambda _m: None)
    x = np.asarray(grid, float)
    cfg = configurations_3d(x)
    j_true = N.true_jacobian(cfg)
    hw = N.half_widths(level, cfg.length)
    say(f"fig7_3d: 12-D box, {len(x)} depths x 4096 vertices + {n_random} random points")
    wc = N.worst_case(cfg, j_true, hw, n_random=n_random, n_starts=n_starts, max_iter=max_iter,
                      rng=np.random.default_rng(seed), progress=say, label="fig7_3d box")
    say("fig7_3d: ball noise (radius = the per-axis half-width)")
    wb = N.worst_case(cfg, j_true, hw, ball=True, n_random=n_random, n_starts=n_starts,
                      max_iter=max_iter, rng=np.random.default_rng(seed + 1), progress=say,
                      label="fig7_3d ball")
    cols = {"r_over_length": x, "motion_error_box_vertex": wc.vertex,
            "motion_error_box_random": wc.random, "motion_error_box_optimized": wc.optimized,
            "motion_error_box_worst": wc.box, "motion_error_ball": wb.box}
    planar = liberty_band(x, level=level)
    cols["motion_error_planar_study"] = planar["_values"]
    summary = {"position_noise_over_length": level.position_over_length,
               "angle_noise_rad": level.angle_rad, "worst_case": "vertices of the 12-D box",
               "planar": {"convergent_bands": planar["convergent_bands"],
                          "min_r_over_length": planar["min_r_over_length"],
                          "min_motion_error": planar["min_motion_error"]},
               "axis_sets": {}}
    for name, axes in AXIS_SETS.items():
        say(f"fig7_3d: band with noise on {name} ({2 ** len(axes)} vertices)")
        # every axis: the 4096 vertices the box's worst case above evaluated already
        b = band(x, level, axes=axes, bisection_steps=bisection_steps,
                 values=wc.vertex if name == "all" else None)
        cols[f"motion_error_{name}"] = b["values"]
        summary["axis_sets"][name] = {k: b[k] for k in ("convergent_bands", "min_r_over_length",
                                                        "min_motion_error")}
        summary["axis_sets"][name]["n_vertices"] = 2 ** len(axes)
    inplane = cols["motion_error_in_plane"]
    finite = np.isfinite(inplane) & np.isfinite(planar["_values"])
    summary["planar_recovered_max_rel_diff"] = float(
        np.abs(inplane[finite] / planar["_values"][finite] - 1).max())
    summary["planar_recovered_same_divergent_depths"] = bool(
        np.array_equal(np.isfinite(inplane), np.isfinite(planar["_values"])))
    single = {}
    for k in sorted(set(range(12)) - set(N.IN_PLANE_AXES)):
        v = N.vertex_worst_case_at(x, level, axes=(*N.IN_PLANE_AXES, k))
        single[N.AXES[k]] = grid_minimum(x, v)[1]
    summary["min_motion_error_in_plane_plus_one_axis"] = single
    full = summary["axis_sets"]["all"]
    summary.update(convergent_bands=full["convergent_bands"],
                   min_r_over_length=full["min_r_over_length"],
                   min_motion_error=full["min_motion_error"],
                   max_at_vertex_fraction=float(wc.at_vertex[np.isfinite(wc.vertex)].mean()),
                   max_optimizer_gain=float(np.nanmax(wc.optimizer_gain)),
                   convergent_bands_random_interior=convergent_bands(x, wc.random))
    # in 3-D the vertices are not always the maximum (the optimiser beats them): the band of the
    # box's worst case (vertices, random points, optimiser) on the grid, edges interpolated
    summary["convergent_bands_box_worst"] = convergent_bands(x, wc.box)
    summary["min_motion_error_box_worst"] = grid_minimum(x, wc.box)[1]
    summary["ball"] = {"radius": "the per-axis half-width (the ball inside the box)",
                       "convergent_bands": convergent_bands(x, wb.box),
                       "min_r_over_length": grid_minimum(x, wb.box)[0],
                       "min_motion_error": grid_minimum(x, wb.box)[1],
                       "max_optimizer_gain_finite": float(np.nanmax(np.where(
                           np.isfinite(wb.optimizer_gain), wb.optimizer_gain, np.nan))),
                       "depths_where_only_the_optimizer_found_divergence": int(
                           (np.isfinite(np.maximum(wb.vertex, wb.random))
                            & ~np.isfinite(wb.box)).sum())}
    fig9 = _fig9_columns(x, wc)
    return FigureData("fig7_3d", "Fig. 7 in 3-D: 6-DoF Liberty noise", cols, summary), fig9


def _fig9_columns(x, wc) -> FigureData:
    cols = {"r_over_length": x, "port_position_error_m_3d": wc.port_position_error,
            "plane_normal_error_rad": wc.plane_error,
            "port_force_relative_error_3d": wc.port_force_error}
    return FigureData("fig9_3d", "Fig. 9 in 3-D: the port estimate under 6-DoF noise", cols, {})


def fig9_3d(grid, fig9: FigureData, *, level: NoiseLevel = LIBERTY, n_random: int = 2000,
            seed: int = 7) -> FigureData:
    """Fig. 9 in 3-D: the worst port position error (m) over the box (vertices and random points)
    beside the in-plane-only box (the planar study's), and the plane normal's error (rad)."""
    x = np.asarray(grid, float)
    cfg = configurations_3d(x)
    hw = N.half_widths(level, cfg.length, N.IN_PLANE_AXES)
    rng = np.random.default_rng(seed)
    inner = rng.uniform(-1, 1, (len(x), n_random, 12)) * (hw > 0)
    jt = N.true_jacobian(cfg)
    pts = [N.evaluate_noise(cfg, jt, hw, N.box_vertices(N.IN_PLANE_AXES)),
           N.evaluate_noise(cfg, jt, hw, inner)]
    planar = np.concatenate([p.port_position_error for p in pts], axis=1).max(axis=1)
    cols = dict(fig9.columns)
    cols["port_position_error_m_in_plane"] = planar
    e3, e2 = cols["port_position_error_m_3d"], planar
    at = {f"{r:g}": {"3d_m": float(e3[np.argmin(abs(x - r))]), "in_plane_m": float(e2[np.argmin(abs(x - r))])}
          for r in (0.1, 0.5, 0.9) if np.min(abs(x - r)) < 1e-9}
    ok = np.isfinite(e3) & np.isfinite(e2) & (e2 > 0)
    summary = {"worst_port_error_at": at,
               "ratio_3d_to_in_plane_range": [float((e3 / e2)[ok].min()), float((e3 / e2)[ok].max())],
               "monotone_3d": bool(np.all(np.diff(e3[np.isfinite(e3)]) < 0)),
               "max_plane_normal_error_rad_at_r_over_length_0.5_to_0.9": float(
                   np.nanmax(np.where((x >= 0.5) & (x <= 0.9), cols["plane_normal_error_rad"], np.nan)))}
    return FigureData("fig9_3d", fig9.title, cols, summary)


def fig6_3d(grid, *, orientation=None) -> FigureData:
    """Fig. 6 in 3-D: ||G|| of the 3-D lever about the true port against the true J (the
    runtime's closed form from the noise-free poses, F_p/EI or F_t/EI held: docs/model-3d.md
    section 4), beside the planar ||G||."""
    from flexjac import planar
    from flexjac.reproduce.geometry import true_flexion_jacobian

    x = np.asarray(grid, float)
    cfg = configurations_3d(x, orientation=orientation)
    lever = np.asarray(model3d.lever_jacobian_3d(cfg.wrist_pose[:, :3], cfg.port_position,
                                                 cfg.length)).reshape(-1, 3, 3)
    p = cfg.planar
    lever2 = planar.lever_jacobian(p.wrist_pose[:, :2], p.port_position, p.length)
    cols = {"r_over_length": x}
    summary = {"fits": {}}
    a = cfg.port_arc_length
    d = np.linalg.norm(cfg.port_position - cfg.wrist_pose[:, :3], axis=1)
    cols["out_of_plane_gain_true"] = 1 - cfg.length / a
    cols["out_of_plane_gain_lever"] = 1 - cfg.length / d
    for held, tag in (("port", "fp"), ("tip", "ft")):
        j3 = np.asarray(model3d.flexion_jacobian_3d(cfg.wrist_pose, cfg.tip_pose, cfg.length,
                                                    held=held)).reshape(-1, 3, 3)
        g3 = N.motion_error_3d(j3, lever)
        g2 = planar.motion_error(true_flexion_jacobian(p, held), lever2)
        cols[f"motion_error_lever_3d_{tag}_fixed"] = g3
        cols[f"motion_error_lever_planar_{tag}_fixed"] = g2
        b = cfg.plane_normal
        gb = np.abs(1 - np.einsum("ni,nij,nj->n", b, j3, b) / np.einsum("ni,nij,nj->n", b, lever, b))
        cols[f"motion_error_out_of_plane_{tag}_fixed"] = gb
        summary["fits"][f"3d_{tag}_fixed"] = proportionality(x, g3)
        summary["fits"][f"planar_{tag}_fixed"] = proportionality(x, g2)
        summary[f"max_3d_over_planar_{tag}_fixed"] = float(np.max(g3 / g2))
    summary["tip_error"] = ("the same as the planar Fig. 6 (the shape lies in its plane; the "
                            "lever's tip error is a distance in that plane)")
    return FigureData("fig6_3d", "Fig. 6 in 3-D: the lever about the true port", cols, summary)


def orientation_study(grid, rolls_rad=None, *, level: NoiseLevel = LIBERTY,
                      chords=ORIENTATION_CHORDS, bisection_steps: int = 16,
                      progress: Callable[[str], None] | None = None) -> FigureData:
    """The 12-D box band as the bending plane turns: per chord, the roll of the plane about it."""
    rolls = np.linspace(0, np.pi / 2, 7) if rolls_rad is None else np.asarray(rolls_rad, float)
    x = np.asarray(grid, float)
    rows = {k: [] for k in ("chord", "roll_rad", "band_lower_r_over_length",
                            "band_upper_r_over_length", "n_bands", "min_r_over_length",
                            "min_motion_error")}
    for cname, chord in chords.items():
        if progress:
            progress(f"orientation: chord {cname}, {len(rolls)} rolls")
        for roll in rolls:
            b = band(x, level, orientation=plane_orientation(roll, chord),
                     bisection_steps=bisection_steps)
            lo, hi = _edges(b["convergent_bands"])
            for k, v in (("chord", cname), ("roll_rad", roll), ("band_lower_r_over_length", lo),
                         ("band_upper_r_over_length", hi), ("n_bands", len(b["convergent_bands"])),
                         ("min_r_over_length", b["min_r_over_length"]),
                         ("min_motion_error", b["min_motion_error"])):
                rows[k].append(v)
    cols = {k: np.array(v) for k, v in rows.items()}
    me = cols["min_motion_error"]
    summary = {"per_orientation": [{k: (cols[k][i].item() if hasattr(cols[k][i], "item")
                                        else cols[k][i]) for k in cols} for i in range(len(me))],
               "min_motion_error_range": [float(me.min()), float(me.max())],
               "best": {"chord": str(cols["chord"][np.argmin(me)]),
                        "roll_rad": float(cols["roll_rad"][np.argmin(me)])},
               "worst": {"chord": str(cols["chord"][np.argmax(me)]),
                         "roll_rad": float(cols["roll_rad"][np.argmax(me)])},
               "convergent_orientations": int((cols["n_bands"] > 0).sum()),
               "orientations": len(me)}
    return FigureData("fig7_3d_orientation", "The band against the bending plane's orientation",
                      cols, summary)


def _closed_loop(cfg, hw, u, *, n_steps: int, bias_step_m: float) -> dict:
    """Eq. (4) (controller_step_3d) on forward_3d, with the constant sensor bias u * hw."""
    m = load_direction(cfg)[0]
    port, c, L = cfg.port_position[0], float(cfg.port_force_over_ei[0]), cfg.length
    off = (u * hw)[None]

    def measure(wrist):
        f = model3d.forward_3d(wrist, port, m, c, L)
        wm, tm = N.noisy_poses(f.wrist_pose[None], f.tip_pose[None], off)
        return f, wm[0], tm[0]

    wrist = cfg.wrist_pose[0, :3].copy()
    f, wm, tm = measure(wrist)
    j_true = N.true_jacobian(cfg)[0]
    G = np.eye(3) - j_true @ np.linalg.inv(model3d.flexion_jacobian_3d(wm, tm, L))
    target = tm[:3] + bias_step_m * np.linalg.svd(G)[2][0]
    measured, true, status = [], [], "max_steps"
    for _ in range(n_steps):
        measured.append(np.linalg.norm(target - tm[:3]))
        true.append(np.linalg.norm(target - f.tip_pose[:3]))
        if measured[-1] > 100 * bias_step_m:
            status = "diverged"
            break
        try:
            wrist = wrist + controller_step_3d(wm, tm, target, L)
            f, wm, tm = measure(wrist)
        except (FlexionError, ValueError):
            status = "no_jacobian"
            break
    else:
        measured.append(np.linalg.norm(target - tm[:3]))
        true.append(np.linalg.norm(target - f.tip_pose[:3]))
    measured = np.array(measured)
    if status == "max_steps":
        status = "converged" if measured[-1] < 1e-3 * bias_step_m else status
    metric = float(np.linalg.norm(G, 2))
    return {"metric": metric, "first_step_ratio": float(measured[1] / measured[0]),
            "measured_error_m": measured, "true_error_m": np.array(true), "status": status,
            "shrinks": bool(measured[-1] < measured[0]),
            "agrees_with_metric": bool((metric < 1) == (measured[-1] < measured[0]))}


def closed_loop_3d(*, depths=(0.7, 0.45), level: NoiseLevel = LIBERTY, n_steps: int = 25,
                   bias_step_m: float = 2e-3) -> FigureData:
    """Eq. (4) in 3-D closed loop under the worst 12-D vertex as a constant bias, the measured
    error starting along the top right singular vector of G: its first-step ratio is ||G||
    (to first order), and it converges exactly when the metric is < 1.  World-plane and
    tilted bending planes."""
    cols, runs = {"step": np.arange(n_steps + 1)}, {}
    for oname, Q in (("world_plane", None), ("tilted", plane_orientation(0.6, (1.0, 0.5, 0.3)))):
        for depth in depths:
            cfg = configurations_3d([depth], orientation=Q)
            hw = N.half_widths(level, cfg.length)
            g = N.evaluate_noise(cfg, N.true_jacobian(cfg), hw, N.box_vertices()).motion_error[0]
            u = N.box_vertices()[int(np.argmax(g))]
            run = _closed_loop(cfg, hw, u, n_steps=n_steps, bias_step_m=bias_step_m)
            key = f"{oname}_r{depth:g}"
            for name in ("measured_error_m", "true_error_m"):
                col = np.full(n_steps + 1, np.nan)
                col[:len(run[name])] = run[name]
                cols[f"{name}_{key}"] = col
            runs[key] = {k: v for k, v in run.items() if not isinstance(v, np.ndarray)}
            runs[key]["final_measured_error_m"] = float(run["measured_error_m"][-1])
    summary = {"runs": runs, "all_agree_with_metric": all(r["agrees_with_metric"]
                                                          for r in runs.values())}
    return FigureData("closed_loop_3d", "Eq. (4) in 3-D under the worst vertex as a bias",
                      cols, summary)
