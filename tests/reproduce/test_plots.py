"""The reproduction's figures are readable (issue 10, item 5): legends cover no curve,
noise-level legends say what their entries are, curves and legend entries are told apart."""

from __future__ import annotations

from dataclasses import replace

import matplotlib.colors as mcolors
import numpy as np
import pytest

from flexjac.reproduce import plots, run_reproduction


@pytest.fixture(scope="module")
def reproduction(tmp_path_factory) -> tuple[dict, dict]:
    """A quick reproduction with every figure kept open: ({name: Figure}, {name: FigureData})."""
    kept, data = {}, {}

    def keep(fig, path):
        kept[path.stem] = fig
        fig.canvas.draw()  # legend positions are known only after a draw
        fig.savefig(path, dpi=plots._DPI, bbox_inches="tight")
        return path

    def recording(plot):
        def run(d, path):
            data[d.name] = d
            return plot(d, path)
        return run

    out = tmp_path_factory.mktemp("figures")
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(plots, "_save", keep)
        for name, plot in list(plots.PLOTTERS.items()):
            mp.setitem(plots.PLOTTERS, name, recording(plot))
        run_reproduction(out, None, progress=None, quick=True)
        yield kept, data
    for fig in kept.values():
        plots.plt.close(fig)


@pytest.fixture(scope="module")
def figures(reproduction) -> dict:
    return reproduction[0]


def legends(fig) -> list:
    """Every legend of every axes of fig (an axes may hold two: ax.add_artist)."""
    return [child for ax in fig.axes for child in ax.get_children()
            if child.__class__.__name__ == "Legend"]


def test_fig7_legends_lie_outside_the_curves(figures):
    """Fig. 7: no legend box overlaps the plotting area (the curves fill all of it)."""
    fig = figures["fig7"]
    ax = fig.axes[0]
    area = ax.get_window_extent()
    boxes = [leg.get_window_extent() for leg in legends(fig)]
    assert len(boxes) == 2
    assert all(box.x0 >= area.x1 for box in boxes), (area, boxes)


@pytest.mark.parametrize("name", ["fig7", "fig8", "fig9"])
def test_noise_level_legends_have_a_title(name, figures):
    """The legend whose entries are noise levels is titled 'noise half-widths ...', and
    holds only the levels (reference lines go to another legend)."""
    titled = [leg for leg in legends(figures[name])
              if leg.get_title().get_text().startswith("noise half-widths")]
    assert len(titled) == 1
    assert all(" L, " in t.get_text() and t.get_text().endswith(" rad")
               for t in titled[0].get_texts())


def test_rotation_curves_have_distinct_colours(reproduction, tmp_path):
    """fig7_rotation (b): one colour per rotation, for the 13 rotations of the full run
    (tab10 gave 13 curves 10 colours; the quick run has 5, so they are made 13 here)."""
    import numpy as np

    data = reproduction[1]["fig7_rotation"]
    first = next(iter(data.summary["curves"].values()))
    thirteen = {f"worst_rot{a:.4f}": first for a in np.linspace(0, np.pi / 2, 13)}
    data = replace(data, summary={**data.summary, "curves": thirteen})
    with pytest.MonkeyPatch.context() as mp:
        kept = {}
        mp.setattr(plots, "_save", lambda fig, path: kept.setdefault("fig", fig))
        plots.plot_fig7_rotation(data, tmp_path / "r.png")
    ax = kept["fig"].axes[1]
    curves = [line for line in ax.get_lines() if len(line.get_xdata()) > 2]
    assert len(curves) == 13
    colours = {mcolors.to_hex(line.get_color(), keep_alpha=True) for line in curves}
    plots.plt.close(kept["fig"])
    assert len(colours) == 13


def test_closed_loop_legend_entries_differ(figures):
    """closed_loop: two legend entries of a panel in the same colour differ in their marker
    or its fill, which a legend's short line sample shows (a dash pattern alone did not:
    the cartesian and two-link entries looked the same)."""
    for ax in figures["closed_loop"].axes:
        handles, _ = ax.get_legend_handles_labels()
        looks = [(mcolors.to_hex(h.get_color()), h.get_marker(),
                  str(h.get_markerfacecolor())) for h in handles]
        assert len(set(looks)) == len(looks), looks


def test_fig6_draws_the_fitted_proportionality_line(reproduction):
    """Fig. 6 (b): the dotted black line is the fit k r/L of its legend, k the summary's slope
    through the origin (a mutation sample survivor drew k - r/L)."""
    figures, data = reproduction
    fit = data["fig6"].summary["fits"]["motion_error_lever_true_port_ft_fixed"]
    lines = [ln for ln in figures["fig6"].axes[1].get_lines() if ln.get_linestyle() == ":"]
    assert len(lines) == 1
    x, y = lines[0].get_xdata(), lines[0].get_ydata()
    assert np.allclose(y, fit["slope_through_origin"] * np.asarray(x))


def test_fig7_draws_the_liberty_curve_and_band(reproduction):
    """Fig. 7: the Liberty level (0.0021 L, 0.0026 rad) of the summary is drawn, its random-
    sampling curve and its convergent band both in the legend."""
    figures, data = reproduction
    assert any((lv["position_noise_over_length"], lv["angle_noise_rad"]) == (0.0021, 0.0026)
               for lv in data["fig7"].summary["levels"])
    labels = {t.get_text() for leg in legends(figures["fig7"]) for t in leg.get_texts()}
    assert {"Liberty, random sampling only", "our Liberty band (vertices)"} <= labels


def test_the_sensing_figure_title_states_the_force_resolution_in_mN(reproduction):
    """The sensing figure's panel (a) names the F/T sensor's force resolution in mN, the
    summary's newtons times 1000."""
    figures, data = reproduction
    res = data["sensing"].summary["force_sensor"]["force_resolution_n"]
    assert f"Gamma F/T ({1e3 * res:.2f} mN)" in figures["sensing"].axes[0].get_title()
