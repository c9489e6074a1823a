"""PNGs of the reproduction (matplotlib, Agg backend), one function per figure.

Each takes the :class:`~flexjac.reproduce.figures.FigureData` of its figure
and a path; infinite values (unresolvable noisy poses) are left as gaps.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from flexjac.reproduce.figures import FigureData  # noqa: E402

_PAPER_BAND = (0.55, 0.85)
_DPI = 110


def _finite(v):
    v = np.asarray(v, float)
    return np.where(np.isfinite(v), v, np.nan)


_LEVELS_TITLE = "noise half-widths (position, angle)"
# one colour per rotation of fig7_rotation: an ordered variable, so a sequential map (tab10
# repeated its 10 colours over the 13 curves)
_ROTATION_CMAP = "viridis"
# where a legend would cover curves it goes outside the axes, to the right
_OUTSIDE = {"loc": "upper left", "bbox_to_anchor": (1.01, 1.0), "borderaxespad": 0.0}


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    # "tight": a legend outside the axes is kept inside the PNG
    from flexjac._runtime.outputs import save_figure

    save_figure(fig, path, dpi=_DPI, bbox_inches="tight")
    plt.close(fig)
    return Path(path)


def _mark_convergence(ax, band=True):
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="||G|| = 1 (divergence threshold)")
    if band:
        ax.axvspan(*_PAPER_BAND, color="tab:green", alpha=0.12,
                   label="paper: Liberty band 0.55 < r/L < 0.85")


def plot_fig6(data: FigureData, path: Path) -> Path:
    c = data.columns
    x = c["r_over_length"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.plot(x, 1e3 * c["tip_error_lever_ray_port_m"], "o-", ms=3, label="lever about ray-estimated port")
    a1.plot(x, 1e3 * c["tip_error_lever_true_port_m"], "s--", ms=3, label="lever about true port")
    a1.set_xlabel("insertion depth r/L")
    a1.set_ylabel("tip position error of eq. (17), mm")
    a1.set_title("(a) tip error without tip tracking")
    a1.set_xlim(0, 1)
    a1.legend()
    a1.grid(alpha=0.3)
    styles = {"fp": "-", "ft": "--"}
    for key in c:
        if key.startswith("motion_error_lever_"):
            held = key.rsplit("_", 2)[-2]
            port = "ray port" if "ray_port" in key else "true port"
            force = "F_p/EI fixed" if held == "fp" else "F_t/EI fixed"
            a2.plot(x, _finite(c[key]), styles[held], marker="o" if "ray" in key else "s", ms=3,
                    label=f"lever ({port}) vs flexion J, {force}")
    fit = data.summary["fits"]["motion_error_lever_true_port_ft_fixed"]
    a2.plot(x, fit["slope_through_origin"] * x, ":", color="k",
            label=f"k r/L, k = {fit['slope_through_origin']:.3f}, R^2 = "
                  f"{fit['r2_through_origin']:.4f} (fit: true port, F_t/EI fixed)")
    ft_max = max(np.nanmax(c[k]) for k in c if k.endswith("_ft_fixed"))
    a2.set_ylim(0, 1.8 * ft_max)  # linear axes show proportionality; F_p/EI-fixed curves leave the top
    a2.set_xlim(0, 1)
    a2.set_xlabel("insertion depth r/L")
    a2.set_ylabel("motion error ||G||, eq. (16)")
    a2.set_title("(b) lever Jacobian against the flexion Jacobian")
    a2.legend(fontsize=7, loc="upper left")
    a2.grid(alpha=0.3)
    fig.suptitle(f"Fig. 6 reproduced: L = {data.summary['length_m']:g} m, "
                 f"|F_t/EI| = {abs(data.summary['tip_force_over_ei']):g} 1/m^2", fontsize=10)
    return _save(fig, path)


def _axes(ax, xlabel: str, ylabel: str, title: str, *, log=False, xlim=None, ylim=None,
          title_size=None, legend: dict | None = None, grid=False) -> None:
    """Labels, limits, a legend (the keyword arguments of ax.legend; None for none) and the
    grid of one panel, the same calls for every figure."""
    if log:
        ax.set_yscale("log")
    if ylim is not None:
        ax.set_ylim(*ylim)
    if xlim is not None:
        ax.set_xlim(*xlim)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, **({} if title_size is None else {"fontsize": title_size}))
    if legend is not None:
        ax.legend(**legend)
    if grid:
        ax.grid(alpha=0.3, which="both")


def _depth_axes(ax, ylabel: str, title: str, *, ylim=None, xlim=(0, 1), title_size=10,
                legend: dict | None = None) -> None:
    """The log-scale axes against insertion depth that Figs. 7-9 share."""
    _axes(ax, "insertion depth r/L", ylabel, title, log=True, xlim=xlim, ylim=ylim,
          title_size=title_size, legend=None if legend is None else {"fontsize": 7, **legend},
          grid=True)


def _level_curves(ax, data: FigureData, prefix: str, scale=1.0) -> list:
    """One curve per noise level; returns the lines (for a legend of their own)."""
    lines = []
    for lv in data.summary["levels"]:
        key = f"{prefix}p{lv['position_noise_over_length']:g}_a{lv['angle_noise_rad']:g}"
        lines += ax.plot(data.columns["r_over_length"], scale * _finite(data.columns[key]),
                         lw=1.6, label=f"{lv['position_noise_over_length']:g} L, "
                         f"{lv['angle_noise_rad']:g} rad")
    return lines


def _level_legends(ax, levels: list) -> None:
    """Two legends outside the axes (the curves fill the plot): the noise levels under their
    title, then the reference lines (which are no noise level)."""
    ax.add_artist(ax.legend(handles=levels, title=_LEVELS_TITLE, fontsize=7, title_fontsize=7,
                            **_OUTSIDE))
    others = [h for h in ax.get_legend_handles_labels()[0] if h not in levels]
    if others:
        ax.legend(handles=others, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 0.55),
                  borderaxespad=0.0)


def plot_fig7(data: FigureData, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7.5, 5))
    levels = _level_curves(ax, data, "worst_")
    lib = [lv for lv in data.summary["levels"]
           if (lv["position_noise_over_length"], lv["angle_noise_rad"]) == (0.0021, 0.0026)]
    if lib:
        ax.plot(data.columns["r_over_length"], _finite(data.columns["random_p0.0021_a0.0026"]),
                ":", color="k", lw=1.2, label="Liberty, random sampling only")
        for lo, hi in lib[0]["convergent_bands"]:
            ax.plot([lo, hi], [0.9, 0.9], "|-", color="tab:red", lw=2, ms=10)
        ax.plot([], [], "|-", color="tab:red", label="our Liberty band (vertices)")
    _mark_convergence(ax)
    ax.axvline(0.7, color="gray", ls=":", lw=1, label="paper: smallest near r/L = 0.7")
    _depth_axes(ax, "worst-case motion error ||G|| over the noise box",
                "Fig. 7 reproduced (gaps: some noisy pose unresolvable, ||G|| = inf)",
                ylim=(0.1, 100), legend=None)
    _level_legends(ax, levels)
    return _save(fig, path)


def plot_fig7_sampling(data: FigureData, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7.5, 5))
    x = data.columns["r_over_length"]
    for key in data.columns:
        if key.startswith("worst_random_"):
            ax.plot(x, _finite(data.columns[key]), lw=1.2,
                    label=f"max of {key.rsplit('_', 1)[-1]} random samples")
    ax.plot(x, _finite(data.columns["worst_vertices"]), "k-", lw=2, label="max over the 64 vertices")
    _mark_convergence(ax)
    _depth_axes(ax, "worst-case motion error ||G||",
                "Liberty noise (0.0021 L, 0.0026 rad): the worst case against the sampling",
                ylim=(0.1, 100), legend={})
    return _save(fig, path)


def plot_fig7_rotation(data: FigureData, path: Path) -> Path:
    c = data.columns
    deg = np.degrees(c["rotation_rad"])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.plot(deg, c["band_lower_r_over_length"], "o-", label="lower edge")
    a1.plot(deg, c["band_upper_r_over_length"], "s-", label="upper edge")
    a1.plot(deg, c["random_band_lower_r_over_length"], "o:", color="tab:blue", mfc="none",
            label="lower edge, random sampling (2000 draws)")
    a1.plot(deg, c["random_band_upper_r_over_length"], "s:", color="tab:orange", mfc="none",
            label="upper edge, random sampling (2000 draws)")
    for v in _PAPER_BAND:
        a1.axhline(v, color="tab:green", ls="--", lw=1)
    a1.plot([], [], "--", color="tab:green", label="paper: 0.55 and 0.85")
    a1.set_xlabel("rotation of the configuration about the port, deg")
    a1.set_ylabel("Liberty band edge r/L (worst case = 1)")
    a1.set_title("(a) band edges (solid: 64 vertices; no marker: no band)", fontsize=10)
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3)
    x = np.asarray(data.summary["curves_r_over_length"])
    angles = {key: np.degrees(float(key[9:])) for key in data.summary["curves"]}
    top = max(max(angles.values()), 1e-9)
    cmap = plt.get_cmap(_ROTATION_CMAP)
    for key, vals in data.summary["curves"].items():
        a2.plot(x, _finite(vals), lw=1.2, color=cmap(angles[key] / top))
    # the rotation is read off a colour bar, not a 13-entry legend
    bar = fig.colorbar(plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, top)), ax=a2,
                       pad=0.02)
    bar.set_label("rotation about the port, deg", fontsize=8)
    _mark_convergence(a2)
    _depth_axes(a2, "max ||G|| over the 64 vertices", "(b) worst case per rotation",
                ylim=(0.3, 30), xlim=(0.3, 1), title_size=None,
                legend={"fontsize": 7, "loc": "upper right"})
    return _save(fig, path)


def plot_fig8(data: FigureData, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7.5, 5))
    levels = _level_curves(ax, data, "force_rel_error_")
    ax.axvline(0.5, color="gray", ls=":", lw=1, label="paper: best near r/L = 0.5")
    _depth_axes(ax, "worst |F_p/EI estimate / true - 1|",
                "Fig. 8 reproduced: error of the F_p/EI estimate (eq. 11)", legend=None)
    _level_legends(ax, levels)
    return _save(fig, path)


def plot_fig9(data: FigureData, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7.5, 5))
    _level_curves(ax, data, "port_error_m_", scale=1e3)
    _depth_axes(ax, "worst port position error, mm",
                "Fig. 9 reproduced: error of the port estimate (eq. 8); paper: falls with depth",
                legend={"title": _LEVELS_TITLE, "title_fontsize": 7, **_OUTSIDE})
    return _save(fig, path)


def plot_fig10(data: FigureData, path: Path) -> Path:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    x = data.columns["r_over_length"]
    for ax, varied in zip(axes, ("length", "force")):
        for cv in data.summary["curves"]:
            if cv["varied"] == varied:
                lab = (f"L = {cv['length_m']:g} m" if varied == "length"
                       else f"|F_t/EI| = {cv['tip_force_over_ei']:g} 1/m^2")
                ax.plot(x, _finite(data.columns[cv["column"]]), lw=1.6, label=lab)
        _mark_convergence(ax, band=False)
        ax.set_yscale("log")
        ax.set_ylim(0.1, 100)
        ax.set_xlim(0, 1)
        ax.set_xlabel("insertion depth r/L")
        ax.set_title("(a) L varied, |F_t/EI| = 3 1/m^2" if varied == "length"
                     else "(b) F_t/EI varied, L = 0.355 m", fontsize=10)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("worst-case ||G|| (noise 0.002 L, 0.002 rad)")
    fig.suptitle("Fig. 10 reproduced: paper: longer L or larger F_t/EI converges better",
                 fontsize=10)
    return _save(fig, path)


def plot_closed_loop(data: FigureData, path: Path) -> Path:
    c = data.columns
    k = c["step"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.4))
    colors = {"converging": "tab:blue", "diverging": "tab:red"}
    for s in data.summary["scenarios"]:
        depth = s["name"].split("_", 1)[0]
        name = s["name"].split("_", 1)[1]
        lab = f"r/L = {s['r_over_length']:g} (worst ||G|| = {s['worst_vertex_motion_error']:.2f})"
        if "_bias_" in s["name"]:
            # the two robots give nearly the same curve: told apart by line, marker and fill
            cartesian = "cartesian" in name
            a1.plot(k, 1e3 * c[f"measured_error_m_{s['name']}"], "-" if cartesian else "--",
                    marker="o" if cartesian else "s", ms=3 if cartesian else 6,
                    mfc=colors[depth] if cartesian else "none", color=colors[depth],
                    label=f"{lab}, {s['robot']}")
        else:
            flexion = s["controller"] == "flexion"
            what = "flexion, uniform noise" if flexion else "lever, ray port"
            # depth by colour, controller by line and marker (the legend shows the marker)
            a2.plot(k, 1e3 * c[f"true_error_m_{s['name']}"], "-" if flexion else ":",
                    marker="o" if flexion else "x", ms=4, color=colors[depth],
                    label=f"{lab}: {what}")
    panel = {"log": True, "title_size": 10, "legend": {"fontsize": 7}, "grid": True}
    _axes(a1, "controller cycle k", "measured tip error |p_desired - p_t|, mm",
          "(a) flexion J, constant worst-vertex sensor bias", **panel)
    _axes(a2, "controller cycle k", "true tip error, mm",
          "(b) per-cycle Liberty noise; noise-free lever", **panel)
    fig.suptitle("Closed loop, eq. (4): L = 0.355 m, |F_t/EI| = 3 1/m^2, plant holds F_p/EI",
                 fontsize=10)
    return _save(fig, path)


_SETUP_STYLE = {"a": ("tab:gray", "-"), "b": ("tab:blue", "-"), "c": ("tab:red", "--")}


def plot_sensing(data: FigureData, path: Path) -> Path:
    """(a) the three sensings at the stated levels with their bands; (b) the port error sweep."""
    c, sm = data.columns, data.summary
    x = c["r_over_length"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6), sharey=True)
    for k, (color, ls) in _SETUP_STYLE.items():
        st = sm["setups"][k]
        a1.plot(x, _finite(c[f"worst_{k}"]), ls, color=color, lw=1.8, label=st["label"])
        y = {"a": 0.8, "b": 0.65, "c": 0.5}[k]
        for lo, hi in st["convergent_bands"]:
            a1.plot([lo, hi], [y, y], "|-", color=color, lw=2, ms=9)
    for k in ("b", "c"):
        a1.plot(x, _finite(c[f"worst_{k}_ft300"]), ":", color=_SETUP_STYLE[k][0], lw=1.2,
                label=f"{sm['setups'][k]['label']}, FT 300-S (0.1 N)")
    _mark_convergence(a1, band=False)
    _depth_axes(a1, "worst-case ||I - J Jhat^-1|| over the noise box (vertices)",
                f"(a) Liberty tracker, Gamma F/T ({1e3 * sm['force_sensor']['force_resolution_n']:.2f} mN), "
                f"port {1e3 * sm['port_calibration_m']:g} mm; bars: convergent bands", ylim=(0.005, 3000),
                title_size=9, legend={"loc": "upper center", "fontsize": 7})
    cmap = plt.get_cmap("viridis")
    errs = [row["port_error_m"] for row in sm["port_error_sweep"]]
    for i, e in enumerate(errs):
        col = cmap(i / max(len(errs) - 1, 1))
        a2.plot(x, _finite(c[f"worst_b_port{1e3 * e:g}mm"]), "-", color=col, lw=1.5,
                label=f"(b), port error {1e3 * e:g} mm")
        a2.plot(x, _finite(c[f"worst_c_port{1e3 * e:g}mm"]), "--", color=col, lw=1.0)
    a2.plot([], [], "k--", lw=1.0, label="(c) all fused (same colours)")
    a2.plot(x, _finite(c["worst_a"]), color="tab:gray", lw=1.2, label="(a) endpoint poses")
    _mark_convergence(a2, band=False)
    _depth_axes(a2, "", "(b) the port calibration error swept", ylim=(0.005, 3000), title_size=9,
                legend={"loc": "upper center", "fontsize": 7})
    fig.suptitle("Wrist F/T sensor vs endpoint poses: L = 0.355 m, |F_t/EI| = 3 1/m^2, EI = "
                 f"{sm['ei_n_m2']:g} N m^2", fontsize=10)
    return _save(fig, path)


def plot_sensing_closed_loop(data: FigureData, path: Path) -> Path:
    c = data.columns
    k = c["step"]
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    colors = plt.get_cmap("tab10")
    for i, r in enumerate(data.summary["runs"]):
        lab = (f"r/L = {r['r_over_length']:g}, port error {1e3 * r['port_error_m']:g} mm "
               f"(worst ||G|| = {r['worst_vertex_motion_error']:.2f})")
        ax.plot(k, 1e3 * c[f"predicted_error_m_{r['name']}"], "o-", ms=3, color=colors(i),
                label=f"{lab}: predicted tip")
        ax.plot(k, 1e3 * c[f"true_error_m_{r['name']}"], ":", color=colors(i), label="  true tip")
    ax.set_yscale("log")
    ax.set_xlabel("controller cycle k")
    ax.set_ylabel("tip error |p_desired - p_t|, mm")
    ax.set_title("Eq. (4) from the wrist pose + wrench + port (no tip tracker), worst-vertex bias",
                 fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    return _save(fig, path)


PLOTTERS = {"fig6": plot_fig6, "fig7": plot_fig7, "fig7_sampling": plot_fig7_sampling,
            "fig7_rotation": plot_fig7_rotation, "fig8": plot_fig8, "fig9": plot_fig9,
            "fig10": plot_fig10, "closed_loop": plot_closed_loop, "sensing": plot_sensing,
            "sensing_closed_loop": plot_sensing_closed_loop}
