"""The 3-D evaluation (issue 12 item 5, ``flexjac reproduce --3d``) as cheap properties.

One quick run (coarse grid, few samples) is shared; the planar-recovery and symmetry checks
evaluate a handful of configurations directly.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from flexjac.cli.command import main as cli_main
from flexjac.reproduce.noise import LIBERTY
from flexjac.reproduce.noise import vertex_worst_case_at as planar_vertex_worst_case
from flexjac.reproduce.threed import FIGURES_3D, run_reproduction_3d
from flexjac.reproduce.threed import noise3d as N
from flexjac.reproduce.threed.geometry3d import configurations_3d, plane_orientation

DEPTHS = np.array([0.3, 0.5, 0.65, 0.72, 0.8, 0.9])


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("r3d")
    summary = run_reproduction_3d(out, out / "summary.json", progress=None, quick=True)
    return out, summary


def test_quick_run_writes_every_figure_csv_and_the_json_summary(quick):
    """``reproduce --3d`` promises a PNG and a CSV per figure and a JSON summary beside them
    with the 3-D Liberty band, its planar counterpart, and each study's section."""
    out, summary = quick
    for name in FIGURES_3D:
        assert (out / f"{name}.png").stat().st_size > 1000
        header = (out / f"{name}.csv").read_text().splitlines()[0]
        assert header.count(",") >= 2
    on_disk = json.loads((out / "summary.json").read_text())
    assert set(on_disk) >= {"parameters", "liberty_3d", "orientation", "fig6_3d", "fig9_3d",
                            "closed_loop_3d", "files", "runtime_s"}
    lib = on_disk["liberty_3d"]
    for key in ("convergent_bands", "planar", "axis_sets", "ball", "max_optimizer_gain",
                "convergent_bands_box_worst", "planar_recovered_max_rel_diff"):
        assert key in lib, key
    assert lib["axis_sets"]["all"]["n_vertices"] == 4096


def test_zero_out_of_plane_noise_recovers_the_planar_metric():
    """Bending in the world x-y plane with noise only on the planar study's six axes
    (x, y, rotation about z of wrist and tip): the 3-D worst case over the 64 vertices is the
    planar one (reproduce.noise) at every depth, the divergent depths included."""
    got = N.vertex_worst_case_at(DEPTHS, LIBERTY, axes=N.IN_PLANE_AXES)
    want = planar_vertex_worst_case(DEPTHS, LIBERTY, length=0.355, tip_force_over_ei=-3.0)
    assert np.array_equal(np.isfinite(got), np.isfinite(want))
    ok = np.isfinite(want)
    np.testing.assert_allclose(got[ok], want[ok], rtol=1e-9)


def test_quick_run_reports_the_planar_recovery_and_a_band_inside_the_planar_one(quick):
    """The summary's in-plane-only curve equals the planar study's, and the 6-DoF box
    (4096 vertices) is convergent on one band no wider than the planar band."""
    lib = quick[1]["liberty_3d"]
    assert lib["planar_recovered_max_rel_diff"] < 1e-9
    assert lib["planar_recovered_same_divergent_depths"]
    (lo, hi), = lib["convergent_bands"]
    (plo, phi), = lib["planar"]["convergent_bands"]
    assert plo - 1e-6 <= lo < hi <= phi + 1e-6


def test_closed_loop_agrees_with_the_metric(quick):
    """Eq. (4) in 3-D (controller_step_3d on forward_3d) under the worst 12-D vertex as a
    constant bias: the error shrinks exactly where ||G|| < 1, and the first step's ratio is
    ||G|| to first order (within 5 %)."""
    loop = quick[1]["closed_loop_3d"]
    assert loop["all_agree_with_metric"]
    metrics = [r["metric"] for r in loop["runs"].values()]
    assert min(metrics) < 1 < max(metrics)  # both outcomes are exercised
    for run in loop["runs"].values():
        assert abs(run["first_step_ratio"] / run["metric"] - 1) < 0.05


def test_the_model_is_equivariant_so_ball_noise_ignores_the_plane_orientation():
    """Turning the configuration and the noise offsets by the same rotation leaves ||G|| the
    same, so noise whose law is rotation invariant (a ball per position and per rotation) has
    the same worst case for every bending-plane orientation, unlike the per-axis box."""
    Q = plane_orientation(0.7, (1.0, 0.6, 0.4))
    base, turned = configurations_3d(DEPTHS[:3]), configurations_3d(DEPTHS[:3], orientation=Q)
    u = N.to_ball(np.random.default_rng(3).uniform(-1, 1, (40, 12)))
    u_turned = Q.apply(u.reshape(-1, 3)).reshape(u.shape)
    hw = N.half_widths(LIBERTY, 0.355)
    g0 = N.evaluate_noise(base, N.true_jacobian(base), hw, u).motion_error
    g1 = N.evaluate_noise(turned, N.true_jacobian(turned), hw, u_turned).motion_error
    np.testing.assert_allclose(g1, g0, rtol=1e-7)


def test_optimizer_finds_an_interior_maximum_in_twelve_dimensions():
    """The local optimiser that checks the vertices can find a maximum inside the box."""
    centre = np.linspace(-0.5, 0.5, 12)
    value, u = N.maximize_over_box(lambda p: np.exp(-((p - centre) ** 2).sum(axis=1)),
                                   np.zeros((1, 12)))
    np.testing.assert_allclose(u, centre, atol=1e-4)
    assert value > 1 - 1e-8


def test_cli_3d_refuses_to_overwrite_its_figures(tmp_path, capsys):
    """``flexjac reproduce --3d`` refuses (non-zero exit, the file named) to overwrite a figure
    without --force (user promise: never an overwritten input); the run itself: test_quick_run."""
    out = tmp_path / "o"
    out.mkdir()
    (out / "fig7_3d.png").write_bytes(b"x")
    assert cli_main(["reproduce", "--3d", "--quick", "--quiet", "--out", str(out)]) != 0
    assert "fig7_3d.png" in capsys.readouterr().err


def test_fig9_3d_summary_takes_its_maximum_over_the_stated_depths(quick):
    """fig9_3d's summary 'max_plane_normal_error_rad_at_r_over_length_0.5_to_0.9' is the
    largest plane-normal error of its CSV at 0.5 <= r/L <= 0.9, not over other depths (a
    mutation sample survivor took it over r/L < 0.5)."""
    out, summary = quick
    table = np.genfromtxt(out / "fig9_3d.csv", delimiter=",", names=True)
    x, err = table["r_over_length"], table["plane_normal_error_rad"]
    inside = (x >= 0.5) & (x <= 0.9)
    assert inside.any() and (~inside).any()
    assert summary["fig9_3d"]["max_plane_normal_error_rad_at_r_over_length_0.5_to_0.9"] == \
        pytest.approx(float(np.nanmax(err[inside])), rel=1e-9)  # the CSV: 10 digits


def test_fig9_3d_summary_ratio_range_is_that_of_its_columns(quick):
    """fig9_3d's 'ratio_3d_to_in_plane_range' is [min, max] of the 3-D worst port error over the
    in-plane-only one, over the depths where both are finite and the latter positive."""
    out, summary = quick
    table = np.genfromtxt(out / "fig9_3d.csv", delimiter=",", names=True)
    e3, e2 = table["port_position_error_m_3d"], table["port_position_error_m_in_plane"]
    ok = np.isfinite(e3) & np.isfinite(e2) & (e2 > 0)
    lo, hi = summary["fig9_3d"]["ratio_3d_to_in_plane_range"]
    assert lo == pytest.approx(float((e3 / e2)[ok].min()), rel=1e-8)  # the CSV: 10 digits
    assert hi == pytest.approx(float((e3 / e2)[ok].max()), rel=1e-8)
