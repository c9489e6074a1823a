"""The paper's evaluation (Figs. 6-10, the Discussion) as properties on a coarse grid.

Tolerances.  The paper reads its numbers off plots ("approximately 70%",
"0.55 < r/L < 0.85"), so a location claim is held to +-0.05 in r/L: the
resolution at which such a number is quoted.  The Liberty band depends on
how "the maximum error across noise values" is read: the 64 vertices of
the noise box give the true maximum (a local optimiser never beats them),
and random sampling underestimates it, which widens the band.  We hold the
vertex band to lie inside the paper's band, and the random-sampling band
(the reading we think the paper used) to the paper's edges within 0.05.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import flexjac
from flexjac.cli.command import main as cli_main
from flexjac.reproduce import depth_grid, run_reproduction
from flexjac.reproduce import figures as F
from flexjac.reproduce import studies as S
from flexjac.reproduce.geometry import (
    configurations_at_depths,
    rotate_about_port,
    true_flexion_jacobian,
)
from flexjac.reproduce.noise import (
    LIBERTY,
    NoiseLevel,
    box_vertices,
    convergent_bands,
    maximize_over_box,
    vertex_worst_case_at,
)

L = 0.355
C = -3.0  # the paper's F_t/EI = 3 1/m^2 along -y_m, in flexjac's sign
GRID = depth_grid(0.05)  # 0.05 .. 0.95


@pytest.fixture(scope="module")
def study():
    return F.noise_study(GRID, F.FIG7_LEVELS, n_random=300, n_starts=2, seed=1)


def test_configurations_place_the_tip_at_the_depth():
    """Sec. V: r = |p_t - p_p|; default geometry: port at the origin, chord along +x."""
    cfg = configurations_at_depths(GRID)
    np.testing.assert_allclose(cfg.insertion_depth, GRID * L, rtol=1e-12)
    np.testing.assert_allclose(cfg.port_position, 0.0)
    np.testing.assert_allclose(cfg.tip_pose[:, 1], cfg.wrist_pose[:, 1], atol=1e-15)  # chord // x
    np.testing.assert_allclose(cfg.tip_pose[:, 0] - cfg.wrist_pose[:, 0], L, rtol=1e-12)  # eq. (6)
    # F_t along -y_m: the port load is along +y_m, so the port lies above the chord
    assert np.all(cfg.port_position[:, 1] > cfg.wrist_pose[:, 1])
    # the noise-free poses give the true port back (eqs. 8-14 invert the model)
    est = flexjac.estimate(cfg.wrist_pose, cfg.tip_pose, L)
    np.testing.assert_allclose(est.port_position, cfg.port_position, atol=1e-12)
    np.testing.assert_allclose(est.port_force_over_ei, cfg.port_force_over_ei, rtol=1e-9)


def test_metric_is_mirror_symmetric_in_the_force_sign():
    """The sign chosen for the paper's "F_t in -y_m" cannot matter: the mirror y -> -y maps
    the configuration with +F_t/EI onto -F_t/EI and the noise box onto itself."""
    a = vertex_worst_case_at(GRID, LIBERTY, length=L, tip_force_over_ei=C)
    b = vertex_worst_case_at(GRID, LIBERTY, length=L, tip_force_over_ei=-C)
    np.testing.assert_allclose(a, b, rtol=1e-9)


def test_rotation_matters_but_quarter_turns_do_not():
    """Sec. V leans on "rotational symmetry about the port"; per-axis noise breaks it: the
    worst case at 45 deg is larger than at 0 deg, while a quarter turn maps the noise box
    onto itself and changes nothing."""
    w0 = vertex_worst_case_at(GRID, LIBERTY, length=L, tip_force_over_ei=C)
    w90 = vertex_worst_case_at(GRID, LIBERTY, length=L, tip_force_over_ei=C,
                               rotation_rad=np.pi / 2)
    w45 = vertex_worst_case_at(GRID, LIBERTY, length=L, tip_force_over_ei=C,
                               rotation_rad=np.pi / 4)
    np.testing.assert_allclose(w0, w90, rtol=1e-8)
    finite = np.isfinite(w0) & np.isfinite(w45)
    assert finite.sum() >= 8 and np.all(w45[finite] > w0[finite])
    # rotate_about_port is the same rigid motion as building the configuration rotated
    cfg = rotate_about_port(configurations_at_depths(GRID), 0.3)
    ref = configurations_at_depths(GRID, rotation_rad=0.3)
    np.testing.assert_allclose(cfg.tip_pose, ref.tip_pose, atol=1e-14)


def test_fig6_tip_error_grows_with_depth_to_centimetres():
    """Sec. V.A: "The greater the insertion depth, the larger the error in tip position for
    the current Zeus controller"; Discussion: "on the order of centimeters"."""
    d = F.fig6_rigid_comparison(GRID)
    for key in ("tip_error_lever_ray_port_m", "tip_error_lever_true_port_m"):
        assert np.all(np.diff(d.columns[key]) > 0)
    assert 0.01 < d.summary["max_tip_error_m"] < 0.1


def test_fig6_proportional_to_depth_only_with_tip_force_fixed():
    """Sec. V.A: the lever's motion error "is proportional to the insertion depth".  That
    holds with F_t/EI fixed in the true Jacobian (line through the origin, R^2 > 0.99),
    not with F_p/EI fixed (R^2 < 0.8: it turns up as the wrist nears the port)."""
    fits = F.fig6_rigid_comparison(GRID).summary["fits"]
    assert fits["motion_error_lever_true_port_ft_fixed"]["r2_through_origin"] > 0.99
    assert fits["motion_error_lever_true_port_ft_fixed"]["ratio_spread"] < 1.1
    assert fits["motion_error_lever_ray_port_ft_fixed"]["r2_through_origin"] > 0.9
    assert fits["motion_error_lever_true_port_fp_fixed"]["r2_through_origin"] < 0.8
    assert F.fig6_rigid_comparison(GRID).summary["proportional_to_depth"] == "F_t/EI fixed"


def test_fig7_liberty_band_and_minimum():
    """Sec. V.B: errors smallest at about r/L = 0.7; Discussion: with Liberty noise convergent
    for 0.55 < r/L < 0.85.  Our vertex band is one interval containing 0.7 and inside the
    paper's band; the minimum is within 0.05 of 0.7."""
    band = S.liberty_band(GRID)
    assert band["min_r_over_length"] == pytest.approx(0.7, abs=0.05)
    assert band["min_motion_error"] < 1
    (lo, hi), = band["convergent_bands"]
    assert 0.55 <= lo < 0.7 < hi <= 0.85
    assert vertex_worst_case_at([lo - 1e-6, hi + 1e-6], LIBERTY, length=L,
                                tip_force_over_ei=C).min() > 1  # bisected edges are edges


def test_fig7_random_sampling_reading_matches_the_paper():
    """Discussion's 0.55 < r/L < 0.85 is reproduced when the worst case is the maximum over
    a few thousand random noise draws per depth: the outer band edges then lie within 0.05
    of the paper's.  Fewer draws find smaller maxima (a wider band), more draws approach
    the vertex maximum from below."""
    d = S.sampling_study(GRID, (10, 100, 1000, 3000), repeats=1, seed=3)
    per = {p["samples"]: p for p in d.summary["per_count"]}
    ratios = [per[n]["median_ratio_to_vertex_max"] for n in (10, 100, 1000, 3000)]
    assert ratios == sorted(ratios) and ratios[-1] <= 1
    lo, hi = per[3000]["outer_band_mean"]
    assert lo == pytest.approx(0.55, abs=0.05)
    assert hi == pytest.approx(0.85, abs=0.05)


def test_fig7_divergence_near_the_port_and_noise_ordering(study):
    """Sec. V.B: "The motions become divergent as either the tip or the wrist move close to
    the port.  Decreasing the sensor noise reduces the controller's motion errors."  The
    worst case falls to its minimum and rises again (U shape), exceeds 1 at r/L = 0.3 and
    0.9, and is ordered by noise level at every depth."""
    lib = study[LIBERTY].box
    i = int(np.argmin(lib))
    left, right = lib[: i + 1], lib[i:]
    assert np.all(np.diff(left[np.isfinite(left)]) < 0)
    assert np.all(np.diff(right[np.isfinite(right)]) > 0)
    assert lib[GRID == 0.3][0] > 1 and lib[GRID == 0.9][0] > 1
    ordered = [NoiseLevel(0.0005, 0.0005), NoiseLevel(0.001, 0.001), NoiseLevel(0.002, 0.002),
               NoiseLevel(0.004, 0.004)]
    for small, big in zip(ordered, ordered[1:]):
        a, b = study[small].box, study[big].box
        ok = np.isfinite(a)
        assert np.all(b[ok] >= a[ok])


def test_fig7_worst_case_lies_at_a_vertex(study):
    """Sec. V.B shows "the worst (maximum) values across all noise directions": the local
    optimiser over the box never finds more than the best of the 64 vertices, and random
    interior points find less."""
    for wc in study.values():
        ran = np.isfinite(wc.optimized)
        assert ran.any()
        assert np.all(wc.at_vertex)
        assert np.all(wc.optimized[ran] <= wc.vertex[ran] * (1 + 1e-9))
        fin = np.isfinite(wc.vertex)
        assert np.all(wc.random[fin] <= wc.vertex[fin])


def test_box_optimizer_finds_an_interior_maximum():
    """The vertex verdict above must be able to fail: on a function whose maximum over the
    box is interior, the same optimiser finds it (to 1e-5) from a vertex start."""
    centre = np.array([0.3, -0.2, 0.1, 0.5, -0.6, 0.0])

    def bump(u):
        return 1.0 / (1e-3 + ((u - centre) ** 2).sum(axis=1))

    value, u = maximize_over_box(bump, np.ones((1, 6)), max_iter=200)
    np.testing.assert_allclose(u, centre, atol=1e-5)
    assert value > bump(box_vertices()).max()


def test_fig8_force_estimate_best_near_half_and_bad_outside(study):
    """Sec. V.B: F_p/EI "can be incorrect by orders of magnitude outside of the convergent
    area ... but improves as r/L approaches 0.5"."""
    d = F.fig8_force_estimate(GRID, study)
    lib = next(lv for lv in d.summary["levels"] if lv["angle_noise_rad"] == LIBERTY.angle_rad)
    assert lib["min_r_over_length"] == pytest.approx(0.5, abs=0.05)
    assert lib["max_rel_error"] > 100 * lib["min_rel_error"]
    assert lib["max_rel_error_outside_band"] > 100 * lib["max_rel_error_inside_band"]
    assert lib["median_rel_error_outside_band"] > 3 * lib["median_rel_error_inside_band"]


def test_fig9_port_error_falls_with_depth(study):
    """Sec. V.B: "The error in estimating the port position decreases as the instrument tip
    moves further from the port"."""
    d = F.fig9_port_estimate(GRID, study)
    for lv in d.summary["levels"]:
        assert lv["fraction_of_steps_decreasing"] == 1.0
        assert lv["ratio_first_to_last"] > 5


def test_fig10_longer_or_more_loaded_converges_better():
    """Sec. V.B: "Increasing the instrument length, L, or the normalized force, F_t/EI,
    increases the convergence of the controller" (Fig. 10, noise 0.002 L and 0.002 rad)."""
    d = F.fig10_length_and_force(GRID, n_random=50)
    for varied in ("length", "force"):
        curves = [c for c in d.summary["curves"] if c["varied"] == varied]
        key = "length_m" if varied == "length" else "tip_force_over_ei"
        curves.sort(key=lambda c: c[key])
        mins = [c["min_motion_error"] for c in curves]
        widths = [c["convergent_width"] for c in curves]
        assert mins == sorted(mins, reverse=True) and mins[0] > 1.5 * mins[-1]
        assert widths == sorted(widths) and widths[-1] > widths[0]


def test_convergent_bands_bisection():
    """The band edges are where the worst case crosses 1, found by bisection."""
    grid = np.linspace(0, 1, 11)

    def f(x):
        return 1 + 10 * (np.asarray(x) - 0.33) * (np.asarray(x) - 0.71)

    bands = convergent_bands(grid, f(grid), refine=f)
    assert len(bands) == 1
    np.testing.assert_allclose(bands[0], (0.33, 0.71), atol=1e-8)
    with_inf = np.where(grid < 0.2, np.inf, f(grid))
    assert convergent_bands(grid, with_inf)[0][0] == pytest.approx(0.33, abs=0.06)
    assert convergent_bands(grid, np.full(11, 0.5)) == [(0.0, 1.0)]
    assert convergent_bands(grid, np.full(11, 2.0)) == []


def test_cantilever_block():
    """Sec. I: 1 N at the tip of the 355 mm ZEUS shaft "causes a 15mm tip deflection":
    with a handbook stainless E the tube geometry gives a deflection within 20 % of that,
    and F_t/EI = 3 1/m^2 corresponds to 3 EI newtons."""
    c = S.cantilever()
    assert c["deflection_m"] == pytest.approx(0.015, rel=0.2)
    assert c["tip_force_n_for_paper_force_over_ei"] == pytest.approx(3 * c["ei_n_m2"])
    assert 1e11 < c["implied_youngs_modulus_pa"] < 2.5e11


def test_run_reproduction_writes_every_figure(tmp_path):
    """`flexjac reproduce` (quick mode): a PNG and a CSV per figure and the JSON keys the
    issue asks for, with the closed loop agreeing with the metric."""
    lines = []
    s = run_reproduction(tmp_path / "out", tmp_path / "s.json", progress=lines.append, quick=True)
    names = ("fig6", "fig7", "fig8", "fig9", "fig10", "fig7_sampling", "fig7_rotation",
             "closed_loop", "sensing", "sensing_closed_loop")
    for n in names:
        assert (tmp_path / "out" / f"{n}.png").stat().st_size > 10_000
        assert (tmp_path / "out" / f"{n}.csv").read_text().count("\n") >= 2
    j = json.loads((tmp_path / "s.json").read_text())
    # quick mode is the coarse grid (r/L 0.05..0.95 in 0.05 steps) with 200 random samples
    assert (j["parameters"]["r_over_length_grid"], j["parameters"]["random_interior_samples"]) \
        == ([0.05, 0.95, 19], 200)
    lib = j["liberty"]
    assert (lib["position_noise_over_length"], lib["angle_noise_rad"]) == (0.0021, 0.0026)
    assert lib["worst_case"] == "vertices"
    assert all(len(b) == 2 and b[0] < b[1] for b in lib["convergent_bands"])
    # the reported minimum is the worst case over the 64 noise-box vertices, recomputed here
    # from perturbed poses (J_hat) and the model's fixed-port Jacobian (J_true), ||I - J Jhat^-1||
    def vertex_worst(r_over_length):
        cfg = configurations_at_depths([r_over_length])
        hw = LIBERTY.half_widths(cfg.length)
        j_true = true_flexion_jacobian(cfg)[0]
        U = box_vertices()
        W, T = cfg.wrist_pose[0] + U[:, :3] * hw[:3], cfg.tip_pose[0] + U[:, 3:] * hw[3:]
        J_hat = flexjac.flexion_jacobian(W, T, cfg.length)
        return max(np.linalg.norm(np.eye(2) - j_true @ np.linalg.inv(J), 2) for J in J_hat)

    xm, vm = lib["min_r_over_length"], lib["min_motion_error"]
    assert vertex_worst(xm) == pytest.approx(vm, rel=1e-3)  # the grid minimum is interpolated
    assert vm < 1 and any(lo < xm < hi for lo, hi in lib["convergent_bands"])
    assert min(vertex_worst(xm - 0.03), vertex_worst(xm + 0.03)) > vm  # a minimum over depth
    for key in ("ei_n_m2", "deflection_m", "youngs_modulus_pa"):
        assert j["cantilever"][key] > 0
    assert j["closed_loop"]["bias_runs_agree_with_metric"] is True
    sens = j["sensing"]  # docs/sensing.md: the three sensings side by side
    assert set(sens["setups"]) == {"a", "b", "c"} and sens["closed_loop_b"]["agrees_with_metric"]
    assert all(sens["setups"][k]["convergent_bands"] for k in "abc")
    assert s["liberty"] == lib
    assert any("fig7" in m and "depth" in m for m in lines)


def test_cli_reproduce_and_simulate(tmp_path, capsys):
    """The command line: `flexjac simulate` runs one scenario; user mistakes exit 2."""
    assert cli_main(["simulate", "--depth", "0.7", "--noise", "worst-vertex", "--steps", "5",
                     "--csv", str(tmp_path / "t.csv")]) == 0
    out = capsys.readouterr().out
    assert "status:" in out and "< 1: convergent" in out
    assert (tmp_path / "t.csv").read_text().count("\n") == 7
    assert cli_main(["simulate", "--depth", "1.5"]) == 2
    assert cli_main(["simulate", "--depth", "0.45", "--controller", "lever", "--noise", "none",
                     "--robot", "two-link", "--steps", "3"]) == 0
