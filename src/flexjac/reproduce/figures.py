"""The data behind the paper's Figs. 6-10, one function per figure.

Every function returns a :class:`FigureData`: the CSV columns (SI units,
named with their unit) and a JSON-able summary of the key numbers.  All
curves are against the insertion depth r / L (Sec. V), on the default
geometry of :mod:`flexjac.reproduce.geometry` (port at the origin, chord
along world +x, the paper's F_t along -y_m).
"""

from __future__ import annotations

import csv
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from flexjac import planar
from flexjac.planar.rays import port_from_rays
from flexjac.reproduce.geometry import (
    PAPER_FORCE_SIGN,
    PAPER_LENGTH_M,
    PAPER_TIP_FORCE_OVER_EI,
    configurations_at_depths,
    rotate_about_port,
    true_flexion_jacobian,
)
from flexjac.reproduce.noise import (
    LIBERTY,
    NoiseLevel,
    WorstCase,
    convergent_bands,
    vertex_worst_case_at,
    worst_case_over_box,
)

#: The noise levels of our Fig. 7 (position / L, angle rad); the Liberty level is the Discussion's.
FIG7_LEVELS = (NoiseLevel(0.0005, 0.0005), NoiseLevel(0.001, 0.001), NoiseLevel(0.002, 0.002),
               LIBERTY, NoiseLevel(0.004, 0.004))
#: Fig. 10's noise (caption): 0.002 L and 0.002 rad.
FIG10_LEVEL = NoiseLevel(0.002, 0.002)


@dataclass
class FigureData:
    """One figure's data: CSV columns (equal lengths) and the key numbers."""

    name: str
    title: str
    columns: dict[str, np.ndarray]
    summary: dict = field(default_factory=dict)

    def write_csv(self, path: Path) -> Path:
        """Write the columns as CSV (header row, %.10g numbers; inf and nan as text)."""
        path = Path(path)
        names = list(self.columns)
        cols = [np.asarray(self.columns[k]) for k in names]
        from flexjac._runtime.outputs import replacing

        with replacing(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(names)
            for row in zip(*cols):
                w.writerow([f"{v:.10g}" if isinstance(v, (float, np.floating)) else v for v in row])
        return path


def level_key(level: NoiseLevel) -> str:
    """A column-name-safe tag of a noise level: p<position/L>_a<angle rad>."""
    return f"p{level.position_over_length:g}_a{level.angle_rad:g}"


def grid_minimum(x, values) -> tuple[float, float]:
    """(x, value) of the minimum of a sampled curve, refined by a parabola through 3 points."""
    x, v = np.asarray(x, float), np.asarray(values, float)
    if not np.isfinite(v).any():
        return float("nan"), float("inf")
    i = int(np.nanargmin(np.where(np.isfinite(v), v, np.inf)))
    if 0 < i < len(x) - 1 and np.all(np.isfinite(v[i - 1:i + 2])):
        c = np.polyfit(x[i - 1:i + 2], v[i - 1:i + 2], 2)
        if c[0] > 0:
            xm = -c[1] / (2 * c[0])
            return float(xm), float(np.polyval(c, xm))
    return float(x[i]), float(v[i])


def proportionality(x, values) -> dict:
    """How well values = k x (a line through the origin) fits, with a free line for comparison.

    r2_through_origin = 1 - sum (v - k x)^2 / sum (v - mean v)^2 (k least squares);
    r2_line the same for v = k x + c; ratio_spread = max(v / x) / min(v / x).
    """
    x, v = np.asarray(x, float), np.asarray(values, float)
    ok = np.isfinite(v)
    x, v = x[ok], v[ok]
    k = float(x @ v / (x @ x))
    ss_tot = float(((v - v.mean()) ** 2).sum())
    slope, intercept = np.polyfit(x, v, 1)
    ratio = v / x
    return {
        "slope_through_origin": k,
        "r2_through_origin": 1 - float(((v - k * x) ** 2).sum()) / ss_tot,
        "line_slope": float(slope),
        "line_intercept": float(intercept),
        "r2_line": 1 - float(((v - slope * x - intercept) ** 2).sum()) / ss_tot,
        "ratio_spread": float(ratio.max() / ratio.min()),
    }


# -- Fig. 6 ---------------------------------------------------------------------
def ray_port_estimates(config, *, n_rays: int = 5, pivot_half_angle_rad: float = 0.1):
    """The lever controller's port (N, 2), m: rays at the wrist while the shaft pivots.

    "Successive controller cycles" are modelled as the noise-free shaft
    pivoting rigidly about the true port (the force fixed, so the shape is
    unchanged) through n_rays angles over +-pivot_half_angle_rad; each ray
    runs through the wrist along the wrist tangent theta_w, which misses the
    port of a bent shaft.  Also returns the (N,) RMS ray residuals, m.
    """
    ports, resid = np.empty((len(config), 2)), np.empty(len(config))
    turns = [rotate_about_port(config, t) for t in
             np.linspace(-pivot_half_angle_rad, pivot_half_angle_rad, n_rays)]
    for i in range(len(config)):
        pts = np.array([c.wrist_pose[i, :2] for c in turns])
        ang = np.array([c.wrist_pose[i, 2] for c in turns])
        est = port_from_rays(pts, ang)
        if not est.valid:
            raise ValueError(f"ray intersection failed at depth {config.r_over_length[i]}: "
                             f"{est.reason}")
        ports[i], resid[i] = est.port_position, est.residual_rms
    return ports, resid


def fig6_rigid_comparison(r_over_length, *, length: float = PAPER_LENGTH_M,
                          tip_force_over_ei: float = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI,
                          n_rays: int = 5, pivot_half_angle_rad: float = 0.1) -> FigureData:
    """Fig. 6: the rigid lever controller against the flexed shaft.

    Tip error: |p_t - p_t,lever| with p_t the true tip (eq. 18 solved, then
    eqs. 1, 6, 7: :func:`planar.forward`) and p_t,lever = p_w + L (p_p -
    p_w) / |p_p - p_w| (eq. 17) about the ray-estimated port and, for
    comparison, about the true port.  Motion error ||I - J_i J_lever^-1||
    (eqs. 15-16) with J_i the flexion Jacobian held at fixed F_p/EI and at
    fixed F_t/EI.
    """
    config = configurations_at_depths(r_over_length, length=length,
                                      tip_force_over_ei=tip_force_over_ei)
    wrist, tip, port = config.wrist_pose[:, :2], config.tip_pose[:, :2], config.port_position
    ray_port, ray_resid = ray_port_estimates(config, n_rays=n_rays,
                                             pivot_half_angle_rad=pivot_half_angle_rad)
    cols = {"r_over_length": config.r_over_length, "r_m": config.insertion_depth}
    summary = {"length_m": length, "tip_force_over_ei": tip_force_over_ei, "n_rays": n_rays,
               "pivot_half_angle_rad": pivot_half_angle_rad, "fits": {}}
    for name, p in (("ray_port", ray_port), ("true_port", port)):
        u = (p - wrist) / np.hypot(*(p - wrist).T)[:, None]
        tip_lever = wrist + length * u  # eq. (17), wrist offset included
        cols[f"tip_error_lever_{name}_m"] = np.hypot(*(tip_lever - tip).T)
    cols["ray_port_error_m"] = np.hypot(*(ray_port - port).T)
    cols["ray_residual_rms_m"] = ray_resid
    for held in ("port", "tip"):
        j_true = true_flexion_jacobian(config, held)
        for name, p in (("ray_port", ray_port), ("true_port", port)):
            key = f"motion_error_lever_{name}_{'fp' if held == 'port' else 'ft'}_fixed"
            cols[key] = planar.motion_error(j_true, planar.lever_jacobian(wrist, p, length))
            summary["fits"][key] = proportionality(config.r_over_length, cols[key])
    fits = summary["fits"]
    best = max(("fp", "ft"), key=lambda h: fits[f"motion_error_lever_ray_port_{h}_fixed"]
               ["r2_through_origin"])
    summary["proportional_to_depth"] = "F_t/EI fixed" if best == "ft" else "F_p/EI fixed"
    summary["max_tip_error_m"] = float(cols["tip_error_lever_ray_port_m"].max())
    summary["max_tip_error_true_port_m"] = float(cols["tip_error_lever_true_port_m"].max())
    summary["tip_error_increasing"] = bool(np.all(np.diff(cols["tip_error_lever_ray_port_m"]) > 0))
    return FigureData("fig6", "Fig. 6: rigid lever controller vs the flexed shaft", cols, summary)


# -- Figs. 7-9: one noise study, three views --------------------------------------
def noise_study(r_over_length, levels=FIG7_LEVELS, *, length: float = PAPER_LENGTH_M,
                tip_force_over_ei: float = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI,
                n_random: int = 2000, n_starts: int = 3, optimize: bool = True, seed: int = 7,
                progress: Callable[[str], None] | None = None) -> dict[NoiseLevel, WorstCase]:
    """The worst case over the noise box at every depth, for every noise level."""
    config = configurations_at_depths(r_over_length, length=length,
                                      tip_force_over_ei=tip_force_over_ei)
    j_true = true_flexion_jacobian(config)
    rng = np.random.default_rng(seed)
    out = {}
    for i, level in enumerate(levels):
        out[level] = worst_case_over_box(config, j_true, level, n_random=n_random,
                                         n_starts=n_starts, optimize=optimize, rng=rng,
                                         progress=progress,
                                         label=f"fig7 noise {i + 1}/{len(levels)} ({level.label})")
    return out


def fig7_motion_error(r_over_length, study: dict[NoiseLevel, WorstCase], *,
                      length: float = PAPER_LENGTH_M,
                      tip_force_over_ei: float = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI,
                      ) -> FigureData:
    """Fig. 7: worst-case ||G|| over the noise box against r/L, per noise level."""
    x = np.asarray(r_over_length, float)
    cols, levels = {"r_over_length": x}, []
    for level, wc in study.items():
        k = level_key(level)
        cols[f"worst_{k}"] = wc.box
        cols[f"vertex_{k}"] = wc.vertex
        cols[f"random_{k}"] = wc.random
        cols[f"at_vertex_{k}"] = wc.at_vertex.astype(int)
        fn = lambda r, lv=level: vertex_worst_case_at(r, lv, length=length,  # noqa: E731
                                                      tip_force_over_ei=tip_force_over_ei)
        xm, vm = grid_minimum(x, wc.box)
        finite = np.isfinite(wc.vertex)
        levels.append({
            "position_noise_over_length": level.position_over_length,
            "angle_noise_rad": level.angle_rad,
            "min_r_over_length": xm, "min_motion_error": vm,
            "convergent_bands": convergent_bands(x, wc.vertex, refine=fn),
            "convergent_bands_random_sampling": convergent_bands(x, wc.random),
            "max_at_vertex_fraction": float(wc.at_vertex[finite].mean()) if finite.any() else None,
            "max_optimizer_gain": float(np.nanmax(wc.optimizer_gain))
            if np.isfinite(wc.optimizer_gain).any() else None,
            "random_over_vertex_at_min": float(np.interp(xm, x[finite],
                                                          wc.random[finite] / wc.vertex[finite]))
            if finite.any() else None,
        })
    return FigureData("fig7", "Fig. 7: worst-case motion error under sensor noise", cols,
                      {"levels": levels, "length_m": length,
                       "tip_force_over_ei": tip_force_over_ei})


def fig8_force_estimate(r_over_length, study: dict[NoiseLevel, WorstCase]) -> FigureData:
    """Fig. 8: worst relative error of the F_p/EI estimate (eq. 11) over the noise samples."""
    x = np.asarray(r_over_length, float)
    cols, levels = {"r_over_length": x}, []
    for level, wc in study.items():
        cols[f"force_rel_error_{level_key(level)}"] = wc.port_force_error
        xm, vm = grid_minimum(x, np.log10(wc.port_force_error))
        bands = convergent_bands(x, wc.vertex)
        inside = np.zeros(len(x), bool)
        for lo, hi in bands:
            inside |= (x >= lo) & (x <= hi)
        levels.append({"position_noise_over_length": level.position_over_length,
                       "angle_noise_rad": level.angle_rad, "min_r_over_length": xm,
                       "min_rel_error": float(10**vm),
                       "max_rel_error": float(np.max(wc.port_force_error)),
                       "median_rel_error_inside_band": float(np.median(wc.port_force_error[inside]))
                       if inside.any() else None,
                       "median_rel_error_outside_band": float(np.median(wc.port_force_error[~inside]))
                       if (~inside).any() else None,
                       "max_rel_error_inside_band": float(np.max(wc.port_force_error[inside]))
                       if inside.any() else None,
                       "max_rel_error_outside_band": float(np.max(wc.port_force_error[~inside]))
                       if (~inside).any() else None})
    return FigureData("fig8", "Fig. 8: error of the F_p/EI estimate under noise", cols,
                      {"levels": levels})


def fig9_port_estimate(r_over_length, study: dict[NoiseLevel, WorstCase], *,
                       length: float = PAPER_LENGTH_M) -> FigureData:
    """Fig. 9: worst error of the port position estimate (eq. 8) over the noise samples, m."""
    x = np.asarray(r_over_length, float)
    cols, levels = {"r_over_length": x}, []
    for level, wc in study.items():
        e = wc.port_position_error
        cols[f"port_error_m_{level_key(level)}"] = e
        d = np.diff(e)
        levels.append({"position_noise_over_length": level.position_over_length,
                       "angle_noise_rad": level.angle_rad,
                       "fraction_of_steps_decreasing": float((d < 0).mean()),
                       "error_m_at": {f"{v:g}": float(np.interp(v, x, e)) for v in (0.1, 0.5, 0.9)},
                       "ratio_first_to_last": float(e[0] / e[-1])})
    return FigureData("fig9", "Fig. 9: error of the port position estimate under noise", cols,
                      {"levels": levels, "length_m": length})


# -- Fig. 10 --------------------------------------------------------------------
def fig10_length_and_force(r_over_length, *, lengths=(0.25, PAPER_LENGTH_M, 0.45),
                           forces=(1.5, PAPER_TIP_FORCE_OVER_EI, 4.5), level: NoiseLevel = FIG10_LEVEL,
                           n_random: int = 500, seed: int = 10,
                           progress: Callable[[str], None] | None = None) -> FigureData:
    """Fig. 10: worst-case ||G|| at 0.002 L, 0.002 rad for several L (F_t/EI = 3) and F_t/EI (L = 0.355).

    The position noise is 0.002 times each curve's own L (the caption's
    "0.002L").  Forces are magnitudes along the paper's -y_m.  The worst case
    is the max over the 64 vertices and n_random interior points (no local
    optimiser: Fig. 7 shows it never beats the vertices).
    """
    x = np.asarray(r_over_length, float)
    rng = np.random.default_rng(seed)
    cols, curves = {"r_over_length": x}, []
    cases = [(L, PAPER_TIP_FORCE_OVER_EI, "length") for L in lengths] + \
            [(PAPER_LENGTH_M, f, "force") for f in forces]
    for j, (L, f, varied) in enumerate(cases):
        if progress:
            progress(f"fig10: curve {j + 1}/{len(cases)} (L = {L:g} m, F_t/EI = {f:g} 1/m^2)")
        config = configurations_at_depths(x, length=L, tip_force_over_ei=PAPER_FORCE_SIGN * f)
        wc = worst_case_over_box(config, true_flexion_jacobian(config), level, n_random=n_random,
                                 optimize=False, rng=rng)
        key = f"worst_L{L:g}_F{f:g}"
        cols[key] = wc.box
        xm, vm = grid_minimum(x, wc.box)
        bands = convergent_bands(x, wc.box)
        curves.append({"varied": varied, "length_m": L, "tip_force_over_ei": f, "column": key,
                       "min_r_over_length": xm, "min_motion_error": vm, "convergent_bands": bands,
                       "convergent_width": float(sum(hi - lo for lo, hi in bands))})
    return FigureData("fig10", "Fig. 10: effect of L and F_t/EI on the worst-case motion error",
                      cols, {"curves": curves, "position_noise_over_length": level.position_over_length,
                             "angle_noise_rad": level.angle_rad})
