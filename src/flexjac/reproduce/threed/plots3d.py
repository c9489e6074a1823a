"""PNGs of the 3-D reproduction (matplotlib, Agg), one function per figure (PLOTTERS_3D)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from flexjac.reproduce.figures import FigureData
from flexjac.reproduce.plots import _OUTSIDE, _axes, _finite, _mark_convergence, _save, plt


def plot_fig7_3d(data: FigureData, path: Path) -> Path:
    c = data.columns
    x = c["r_over_length"]
    fig, ax = plt.subplots(figsize=(8.5, 4.6))
    ax.semilogy(x, _finite(c["motion_error_planar_study"]), "k-", lw=2.5, alpha=0.35,
                label="planar study (64 vertices)")
    ax.semilogy(x, _finite(c["motion_error_in_plane"]), "k--", lw=1,
                label="3-D, in-plane noise only (64 vertices)")
    ax.semilogy(x, _finite(c["motion_error_all"]), "o-", ms=3, color="tab:red",
                label="3-D, 6-DoF box (4096 vertices)")
    ax.semilogy(x, _finite(c["motion_error_box_worst"]), "-", lw=1, color="tab:orange",
                label="3-D box: vertices, random, optimiser")
    ax.semilogy(x, _finite(c["motion_error_box_random"]), ":", color="tab:red",
                label="3-D box: random points only")
    ax.semilogy(x, _finite(c["motion_error_ball"]), "s-", ms=3, color="tab:blue",
                label="3-D ball noise (radius = half-width)")
    _mark_convergence(ax)
    _axes(ax, "insertion depth r/L", "worst-case ||G|| (eqs. 15-16)",
          "Fig. 7 in 3-D: Liberty noise on all six axes of wrist and tip", xlim=(0, 1),
          legend={"fontsize": 8, **_OUTSIDE})
    return _save(fig, path)


def plot_fig7_3d_orientation(data: FigureData, path: Path) -> Path:
    c = data.columns
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for chord in dict.fromkeys(c["chord"]):
        sel = c["chord"] == chord
        deg = np.degrees(c["roll_rad"][sel].astype(float))
        a1.plot(deg, c["min_motion_error"][sel].astype(float), "o-", ms=4, label=f"chord {chord}")
        a2.plot(deg, c["band_lower_r_over_length"][sel].astype(float), "v-", ms=4,
                label=f"chord {chord}: lower edge")
        a2.plot(deg, c["band_upper_r_over_length"][sel].astype(float), "^--", ms=4,
                label=f"chord {chord}: upper edge")
    a1.axhline(1.0, color="k", lw=0.8, ls="--", label="||G|| = 1")
    roll = "roll of the bending plane about the chord, deg"
    _axes(a1, roll, "minimum over depth of the worst-case ||G||", "(a) best depth's worst case",
          legend={"fontsize": 8})
    _axes(a2, roll, "convergent band edge, r/L", "(b) the band (missing: no convergent depth)",
          ylim=(0, 1), legend={"fontsize": 7, **_OUTSIDE})
    return _save(fig, path)


def plot_fig6_3d(data: FigureData, path: Path) -> Path:
    c = data.columns
    x = c["r_over_length"]
    fig, ax = plt.subplots(figsize=(8.5, 4.4))
    for tag, name in (("fp", "F_p/EI held"), ("ft", "F_t/EI held")):
        ax.plot(x, c[f"motion_error_lever_planar_{tag}_fixed"], "-", lw=3, alpha=0.35,
                label=f"planar, {name}")
        ax.plot(x, c[f"motion_error_lever_3d_{tag}_fixed"], "--", label=f"3-D, {name}")
        ax.plot(x, c[f"motion_error_out_of_plane_{tag}_fixed"], ":",
                label=f"3-D out-of-plane part, {name}")
    _axes(ax, "insertion depth r/L", "||G|| of the lever about the true port",
          "Fig. 6 in 3-D: the rigid lever's motion error", xlim=(0, 1),
          legend={"fontsize": 8, **_OUTSIDE})
    return _save(fig, path)


def plot_fig9_3d(data: FigureData, path: Path) -> Path:
    c = data.columns
    x = c["r_over_length"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.semilogy(x, 1e3 * _finite(c["port_position_error_m_in_plane"]), "k-", lw=2.5, alpha=0.35,
                label="in-plane noise only (the planar study)")
    a1.semilogy(x, 1e3 * _finite(c["port_position_error_m_3d"]), "o-", ms=3, color="tab:red",
                label="6-DoF noise")
    _axes(a1, "insertion depth r/L", "worst port position error, mm",
          "(a) the port estimate, eq. (8) in the plane", legend={"fontsize": 8})
    a2.semilogy(x, _finite(c["plane_normal_error_rad"]), "o-", ms=3)
    _axes(a2, "insertion depth r/L", "worst plane normal error, rad",
          "(b) the least-squares bending plane")
    return _save(fig, path)


def plot_closed_loop_3d(data: FigureData, path: Path) -> Path:
    c = data.columns
    fig, ax = plt.subplots(figsize=(8.5, 4.4))
    for k in c:
        if k.startswith("measured_error_m_"):
            run = k.removeprefix("measured_error_m_")
            g = data.summary["runs"][run]["metric"]
            ax.semilogy(c["step"], 1e3 * _finite(c[k]), "o-", ms=3, label=f"{run} (||G|| = {g:.3g})")
    ax.set_xlabel("controller cycle")
    ax.set_ylabel("measured tip error, mm")
    ax.set_title("Eq. (4) in 3-D, worst 12-D vertex as a constant bias")
    ax.legend(fontsize=8, **_OUTSIDE)
    return _save(fig, path)


PLOTTERS_3D = {"fig7_3d": plot_fig7_3d, "fig7_3d_orientation": plot_fig7_3d_orientation,
               "fig6_3d": plot_fig6_3d, "fig9_3d": plot_fig9_3d,
               "closed_loop_3d": plot_closed_loop_3d}
