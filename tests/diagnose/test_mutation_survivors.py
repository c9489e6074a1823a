"""Survivors of `make mutation-sample` in diagnose/, each killed here by a check of what the user
reads (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import pytest

from flexjac.diagnose.report import format_table


def _report() -> dict:
    """A one-model report (the paper model alone) with four distinct RMS figures in SI units."""
    return {"models": [{"tip_position_rms_m": 0.0012, "tip_angle_rms_rad": 0.0034,
                        "noise_floor": {"tip_position_rms_m": 0.0005, "tip_angle_rms_rad": 0.0007}}],
            "steps": [], "noise": {"estimated": True, "position_m": 0.0005, "angle_rad": 0.0007},
            "named_effects": [], "alpha": 0.01, "draws": 100, "wrench": None, "verdict": None}


def test_the_gap_shrink_table_prints_each_rms_in_mm_and_mrad():
    """The table's four RMS columns (held-out tip position and angle, and their noise floors)
    are the report's metres and radians times 1000, under the headers 'mm' and 'mrad'."""
    lines = format_table(_report()).splitlines()
    assert "RMS pos mm" in lines[0] and "floor ang mrad" in lines[0]
    row = lines[2].split()
    assert row[:2] == ["0", "(paper"]
    assert [float(v) for v in row[-4:]] == [1.2, 3.4, 0.5, 0.7]


def test_the_verdicts_threshold_is_the_nulls_1_minus_alpha_quantile():
    """judge reports as 'threshold' the (1 - alpha) quantile of the (margin-scaled) bootstrap
    null: the chi-square above which the verdict is 'unexplained' at that alpha."""
    import numpy as np

    from flexjac.diagnose.verdict import judge

    rms = {"tip_position_rms_m": 1e-3, "tip_angle_rms_rad": 1e-3}
    null = np.arange(1.0, 101.0)
    v = judge(50.0, null, 10, 0.05, rms, rms, {}, False, margin=0.0)
    assert v["threshold"] == float(np.quantile(null, 0.95)) and v["threshold"] < null.max()
    scaled = judge(50.0, null, 10, 0.05, rms, rms, {}, False, margin=0.5)
    assert scaled["threshold"] == float(np.quantile(1.5 * null, 0.95))


def test_a_user_effect_is_forgotten_when_its_block_ends():
    """user_effects.registered: within the block diagnose knows the file's effect (its unit,
    bounds, symbol, model-file entry); after it, none of the tables names it, so the next run
    without --effects sees the catalogue alone."""
    from pathlib import Path

    from flexjac.diagnose import candidates, report, user_effects
    from flexjac.effects import model_file

    example = Path(__file__).resolve().parents[2] / "examples" / "effects" / "tendon_tip_moment.py"
    tables = (candidates.UNITS, candidates.BOUNDS, report.SYMBOLS, model_file.USER_EFFECTS)
    with user_effects.registered([example]) as names:
        assert names and all(n in t for n in names for t in tables)
    assert not any(n in t for n in names for t in tables)


def test_the_ei_slope_of_no_load_is_not_a_number_not_a_crash():
    """The wrench check's EI fit (y = x / EI through the origin) on rows that carry no load
    (every x zero) has no slope: (nan, nan, nan), not a ZeroDivisionError; three loaded rows
    give the exact EI."""
    import math

    import numpy as np

    from flexjac.diagnose.wrench_check import _slope_inverse

    assert all(math.isnan(v) for v in _slope_inverse(np.array([1.0, 2.0, 3.0]), np.zeros(3)))
    ei, lo, hi = _slope_inverse(np.array([0.5, 1.0, 1.5]), np.array([1.0, 2.0, 3.0]))
    assert ei == 2.0 and lo <= ei <= hi


def test_a_port_off_the_wrist_tip_line_is_not_diagnosable():
    """check_geometry refuses rows whose port lies a median distance off the wrist-tip line
    larger than PORT_OFF_CHORD_OVER_LENGTH L (the shaft cannot pass through it), naming the
    distance in m and in L; the same rows with the port on the line pass."""
    from types import SimpleNamespace

    import numpy as np
    import pytest

    from flexjac.diagnose.sanity import PORT_OFF_CHORD_OVER_LENGTH, NotDiagnosable, check_geometry

    L, n = 0.3, 5
    wrist = np.zeros((n, 3))
    tip = np.tile([0.29, 0.0, 0.0], (n, 1))
    off = 2 * PORT_OFF_CHORD_OVER_LENGTH * L
    rows = SimpleNamespace(length=L, wrist=wrist, tip=tip, port=np.tile([0.1, off], (n, 1)))
    with pytest.raises(NotDiagnosable, match=r"off the wrist-tip line"):
        check_geometry("s.csv", rows)
    check_geometry("s.csv", SimpleNamespace(length=L, wrist=wrist, tip=tip, port=np.tile([0.1, 0.0], (n, 1))))


def test_the_normal_noise_is_read_across_the_shaft_not_along_its_mirror():
    """residuals.sigmas: the normal component's noise sd is sqrt(n^T P n) with n the unit normal
    to the wrist-port line (t turned by +90 degrees); with correlated x-y noise it differs
    from the axial sd, by hand: t = (1, 1)/sqrt 2, P = [[4, 1], [1, 1]] gives 1.5 and 3.5."""
    from types import SimpleNamespace

    import numpy as np

    from flexjac.diagnose.residuals import sigmas

    rows = SimpleNamespace(wrist=np.array([[0.0, 0.0, 0.0]]), port=np.array([[0.1, 0.1]]))
    C = np.zeros((1, 3, 3))
    C[0, :2, :2] = [[4.0, 1.0], [1.0, 1.0]]
    C[0, 2, 2] = 0.25
    s = sigmas(rows, C)
    np.testing.assert_allclose([s["position_normal_m"][0], s["position_axial_m"][0]],
                               np.sqrt([1.5, 3.5]), rtol=1e-12)
    assert s["angle_rad"][0] == 0.5 and s["position_abs_m"][0] == np.sqrt(5.0)


def test_the_ei_interval_is_the_slopes_95_percent_interval_inverted():
    """_slope_inverse's interval: the slope s = sum(xy)/sum(x^2) has the standard error
    sqrt(sum of squared residuals / (n - 1) / sum(x^2)); EI's 95 % interval is 1/(s +- 1.96 se).
    By hand for x = (1, 2, 3), y = (0.6, 0.9, 1.6): s = 7.2/14."""
    import math

    import numpy as np

    from flexjac.diagnose.wrench_check import _slope_inverse

    x, y = np.array([1.0, 2.0, 3.0]), np.array([0.6, 0.9, 1.6])
    s = 7.2 / 14
    rss = (0.6 - s) ** 2 + (0.9 - 2 * s) ** 2 + (1.6 - 3 * s) ** 2
    se = math.sqrt(rss / 2 / 14)
    ei, lo, hi = _slope_inverse(y, x)
    np.testing.assert_allclose([ei, lo, hi], [1 / s, 1 / (s + 1.959963984540054 * se),
                                              1 / (s - 1.959963984540054 * se)], rtol=1e-12)


def test_the_table_notes_only_the_effects_that_replaced_another():
    """Below the gap-shrink table, a note for each step whose effect replaced an earlier one
    ('x replaced y (penalized held-out NLL ... nats lower)'); an effect that was simply added
    gets no note."""
    base = _report()["models"][0]
    step = {"tip_position_rms_m": 0.0008, "tip_angle_rms_rad": 0.002, "noise_floor": base["noise_floor"]}
    report = {**_report(), "models": [
        base,
        {**step, "added": "stiffness_scale", "values": {"stiffness_scale": 0.8}, "evidence": 12.0,
         "threshold": 3.0, "how": "added"},
        {**step, "added": "wrist_clamp", "values": {"wrist_clamp": None}, "evidence": 4.5,
         "threshold": None, "how": "replaced port_compliance"}]}
    text = format_table(report)
    assert "wrist_clamp replaced port_compliance (penalized held-out NLL 4.5 nats lower)" in text
    assert "stiffness_scale added" not in text and "stiffness_scale replaced" not in text


def test_the_wrench_sections_ratio_is_its_ei_over_the_nominal():
    """The wrench section's ratio_to_nominal is EI from poses + wrench divided by the
    sidecar's nominal EI (1.15 N m^2 here): the figure a user compares with 1."""
    import numpy as np

    from flexjac.diagnose import wrench_check as WC
    from tests.diagnose.test_decision_branches import _session

    ds, rows, summary = _session({"none": None}, seed=6, n=90)
    EI = rows.ei
    sec = WC.wrench_section(ds, rows, np.arange(0, 90, 3), summary)
    assert EI == 1.15
    assert sec["ei"]["ratio_to_nominal"] == sec["ei"]["ei_n_m2"] / EI
    assert abs(sec["ei"]["ratio_to_nominal"] - 1) < 0.1


def test_the_fleet_trend_line_is_its_level_at_the_reference_plus_the_slope_times_the_distance():
    """Trend.line(x) = intercept + slope (x - x_ref): the intercept is the trend's level at
    x_ref (the points' weighted centre), so a line evaluated there is the intercept and one
    day later is intercept + slope."""
    import numpy as np

    from flexjac.diagnose.trend import fit_trend

    x = np.array([3.0, 4.0, 5.0, 6.0, 7.0, 8.0])
    tr = fit_trend(x, 2.0 + 0.5 * x + np.array([0.01, -0.02, 0.0, 0.02, -0.01, 0.0]))
    assert tr.x_ref > 1.0  # a reference far from 0 tells (x - x_ref) from x % x_ref
    got = tr.line(np.array([tr.x_ref, tr.x_ref + 1.0, 10.0]))
    np.testing.assert_allclose(got, [tr.intercept, tr.intercept + tr.slope,
                                     tr.intercept + tr.slope * (10.0 - tr.x_ref)], rtol=1e-14)
    np.testing.assert_allclose(tr.line(np.array([0.0])), 2.0, atol=0.05)


def test_the_residual_figure_draws_residuals_and_their_noise_band_in_mm_and_mrad(monkeypatch, tmp_path):
    """diagnose's residual figure: each panel's points are the residual component times 1000
    (mm, mrad), and its grey ticks are +-1 sigma of the sensor noise in the same unit, so a
    person reads at a glance which residuals stand out of the noise. Checked against
    residuals.components and residuals.sigmas on a hand-made covariance (position sd 0.5 mm
    and 0.7 mm, angle sd 2 mrad)."""
    import numpy as np

    from flexjac.diagnose import report
    from flexjac.diagnose.candidates import Rows
    from flexjac.diagnose.residuals import LABELS, VARIABLES, components, sigmas

    rng = np.random.default_rng(1)
    n = 12
    wrist = np.c_[rng.normal(0, 0.01, n), rng.normal(0, 0.01, n), rng.normal(0, 0.05, n)]
    port = np.c_[np.full(n, 0.2), rng.normal(0, 0.005, n)]
    tip = np.c_[np.full(n, 0.35), rng.normal(0, 0.01, n), rng.normal(0, 0.05, n)]
    rows = Rows(wrist, port, rng.normal(0, 0.5, (n, 2)), tip, 0.355, 1.15)
    residual = rng.normal(0, 1e-3, (n, 4))
    C = np.zeros((n, 3, 3))
    C[:, 0, 0], C[:, 1, 1], C[:, 2, 2] = 0.0005**2, 0.0007**2, 0.002**2
    figures = []
    monkeypatch.setattr(report, "save_figure", lambda fig, path, **kw: figures.append(fig))
    report.plot_residuals(rows, residual, np.arange(0, n, 2), tmp_path / "r.png", "t", C)
    (fig,) = figures
    parts, sd = components(residual, rows), sigmas(rows, C)
    panels = np.array(fig.axes).reshape(3, 4)
    for i, q in enumerate(("position_normal_m", "position_axial_m", "angle_rad")):
        low, high, train, held = panels[i, 0].collections[:4]
        np.testing.assert_allclose(high.get_offsets()[:, 1], 1e3 * sd[q], rtol=1e-12)
        np.testing.assert_allclose(low.get_offsets()[:, 1], -1e3 * sd[q], rtol=1e-12)
        shown = np.r_[train.get_offsets()[:, 1], held.get_offsets()[:, 1]]
        expect = np.r_[np.delete(parts[q], np.arange(0, n, 2)), parts[q][::2]]
        np.testing.assert_allclose(shown, 1e3 * expect, rtol=1e-12)
    # the session variables label the bottom row only, the components the first column only
    assert [ax.get_xlabel() for ax in panels[-1]] == [LABELS[v] for v in VARIABLES]
    assert not any(ax.get_xlabel() for ax in panels[:-1].ravel())
    shown_q = ("position_normal_m", "position_axial_m", "angle_rad")
    assert [ax.get_ylabel() for ax in panels[:, 0]] == [f"residual {LABELS[q]}" for q in shown_q]
    assert not any(ax.get_ylabel() for ax in panels[:, 1:].ravel())


def test_a_prediction_with_the_port_behind_the_wrist_is_not_a_valid_row():
    """A model's prediction is valid only with the port inside the shaft, 0 < a < L: a clamped
    wrist pointing away from the port solves eq. (18) with a < 0 (the port behind the wrist),
    a finite tip pose that no shaft through that port has, and diagnose must not fit it.  The
    same rows with the wrist turned to face the port (a > 0) are valid."""
    import numpy as np

    from flexjac.diagnose.candidates import Candidate, Evaluator, Rows

    n = 6
    port = np.c_[np.full(n, 0.2), np.linspace(-0.004, 0.004, n)]
    force = np.c_[np.zeros(n), np.linspace(0.2, 0.7, n)]
    tip = np.c_[np.full(n, 0.35), np.zeros(n), np.zeros(n)]
    facing = np.c_[np.zeros(n), np.zeros(n), np.linspace(-0.01, 0.01, n)]
    away = facing + [0.0, 0.0, np.pi]
    clamped = Candidate(("wrist_clamp",))
    out_facing = Evaluator(Rows(facing, port, force, tip, 0.355, 1.15))
    out_away = Evaluator(Rows(away, port, force, tip, 0.355, 1.15))
    pred, valid = out_facing.predict(clamped)
    assert valid.all() and np.isfinite(pred).all()
    _, valid = out_away.predict(clamped)
    assert not valid.any()


def test_the_verdict_sentence_gives_the_excess_over_the_noise_in_mm_and_mrad():
    """The printed verdict: RMS / floor ratios and the excess (sqrt(rms^2 - floor^2)) in mm and
    mrad, from judge's own fields: position 1.3 mm over a 1.2 mm floor is an excess of 0.5 mm,
    angle 2.5 mrad over 2.0 mrad of 1.5 mrad."""
    import numpy as np

    from flexjac.diagnose.verdict import judge, sentence

    after = {"tip_position_rms_m": 1.3e-3, "tip_angle_rms_rad": 2.5e-3}
    floor = {"tip_position_rms_m": 1.2e-3, "tip_angle_rms_rad": 2.0e-3}
    v = judge(500.0, np.arange(1.0, 101.0), 100, 0.01, after, floor, {}, False)
    text = sentence({**v, "partial": None})
    assert "position x1.08 (excess 0.5 mm)" in text
    assert "angle x1.25 (excess 1.5 mrad)" in text


def test_the_ei_fit_weights_each_recorded_pose_by_its_own_noise():
    """The wrench check's EI fit whitens the observables (tip x, y, tip angle, wrist angle) by
    the sidecar's noise: weights 1/sd_p, 1/sd_p, 1/sd_a, 1/sd_a (a 0.3 mm tracker and a
    2 mrad encoder here), so position and angle residuals count in units of their noise."""
    import numpy as np

    from flexjac.diagnose.candidates import Rows
    from flexjac.diagnose.wrench_check import _pose_response

    n = 4
    rows = Rows(np.zeros((n, 3)), np.c_[np.full(n, 0.2), np.zeros(n)], np.zeros((n, 2)),
                np.c_[np.full(n, 0.355), np.zeros(n), np.zeros(n)], 0.355, 1.15)
    _, g, w = _pose_response(rows, np.linspace(-2, 2, n), 3e-4, 2e-3)
    np.testing.assert_allclose(w, [1 / 3e-4, 1 / 3e-4, 1 / 2e-3, 1 / 2e-3], rtol=1e-15)
    assert g.shape == (n, 4) and np.isfinite(g).all()


@pytest.mark.parametrize("q", [2.0, -2.0])
def test_the_clamped_wrench_with_a_distributed_load_is_the_truth_simulators(q):
    """predicted_wrench for a clamped wrist under a distributed load q (N/m) and a tip force:
    the cantilever statics EI y(a) = F_t a^2 (3L - a)/6 - F_p a^3/3 + w a^2 (6L^2 - 4La + a^2)/24
    give the port force and so the wrist force and the clamp moment.  Checked against the truth
    simulator's wrist reaction (an elastica, flexjac_truth, with sensor noise set to zero):
    within 3 % of the load's scale, where leaving the load term out misses by far more."""
    import numpy as np

    from flexjac.diagnose.candidates import Rows
    from flexjac.diagnose.wrench_check import predicted_wrench
    from flexjac_truth.config import SessionConfig
    from flexjac_truth.sessions import simulate_session

    cfg = SessionConfig(n_samples=40, seed=3, effects={"wrist_clamp": None, "distributed_load": q},
                        position_noise_m=0.0, angle_noise_rad=0.0, force_noise_n=0.0,
                        moment_noise_n_m=0.0, force_min=0.05, force_max=0.3)
    s = simulate_session(cfg)
    r = s.recorded
    rows = Rows(np.c_[r["x_w"], r["y_w"], r["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[r["fx_t"], r["fy_t"]], np.c_[r["x_t"], r["y_t"], r["theta_t"]],
                cfg.length_m, s.config.ei_n_m2)
    truth = np.c_[r["fx_w"], r["fy_w"], r["mz_w"]]
    got = predicted_wrench(rows, {"wrist_clamp": None, "distributed_load": q})
    without = predicted_wrench(rows, {"wrist_clamp": None, "distributed_load": 0.0})
    scale = abs(q) * cfg.length_m  # the load's resultant, N
    force_err = np.abs(got[:, :2] - truth[:, :2]).max() / scale
    moment_err = np.abs(got[:, 2] - truth[:, 2]).max() / (scale * cfg.length_m)
    assert force_err < 0.03 and moment_err < 0.03, (force_err, moment_err)
    assert np.abs(without[:, :2] - truth[:, :2]).max() / scale > 0.2


def test_a_swap_reports_how_much_lower_the_penalized_nll_is(monkeypatch):
    """swap_pass replaces an earlier effect when another lowers the penalized held-out NLL
    without raising the tip error; it reports the replacement and its gain, start - best, in
    nats (the report's 'x replaced y (... nats lower)').  Scores are stubbed: the current
    (a, b) scores 10.0, (c, b) 7.5 and every other swap 12.0, so the gain is 2.5 nats."""
    from types import SimpleNamespace

    from flexjac.diagnose import search as S

    def model(effects):
        return SimpleNamespace(effects=tuple(effects), clamped=True, large=False, coords={})

    current = SimpleNamespace(model=model(("a", "b")), residual=None)
    scores = {("a", "b"): 10.0, ("c", "b"): 7.5}
    monkeypatch.setattr(S, "CANDIDATES", ("a", "b", "c", "d"))
    monkeypatch.setattr(S, "Corrected", lambda ev, cur: ev)
    monkeypatch.setattr(S, "common_weight", lambda *a, **k: None)
    monkeypatch.setattr(S, "tip_chi2", lambda *a, **k: 0.0)
    monkeypatch.setattr(S, "fit_effects", lambda ev, effects, *a: SimpleNamespace(model=model(effects),
                                                                                   residual=None))
    monkeypatch.setattr(S, "penalized_nll", lambda ev, fitted, *a: scores.get(fitted.model.effects, 12.0))
    best, info = S.swap_pass(None, current, None, None, None, lambda _: None, "t")
    assert best.model.effects == ("c", "b")
    assert info == {"replaced": "a", "by": "c", "gain_nats": 2.5}


def test_the_table_ends_with_the_step_that_named_nothing():
    """When the search stopped because no candidate passed its threshold, the table's last row
    is that step: 'none', the best candidate it tried, its evidence and threshold; a search
    that ended by naming an effect (or hitting the effect limit) has no such row."""
    stopped = {**_report(), "steps": [{"name": "none", "best_candidate": "tip_angle_bias",
                                       "evidence": 1.5, "threshold": 6.25}]}
    last = format_table(stopped).splitlines()[3].split()
    assert last[:3] == ["1", "none", "(best:"] and last[-2:] == ["1.5", "6.2"]
    named = {**_report(), "steps": [{"name": "stiffness_scale", "best_candidate": "stiffness_scale",
                                     "evidence": 30.0, "threshold": 6.25}]}
    assert "(best:" not in format_table(named)


def test_the_gap_figure_draws_rms_and_floor_in_mm_and_mrad(monkeypatch, tmp_path):
    """diagnose's gap figure: per model a bar of the held-out RMS and a red tick at its noise
    floor, both times 1000 (mm, mrad), and a dotted line at the tip sensor alone."""
    import numpy as np

    from flexjac.diagnose import report

    models = [{"added": None, "tip_position_rms_m": 2e-3, "tip_angle_rms_rad": 4e-3,
               "noise_floor": {"tip_position_rms_m": 5e-4, "tip_angle_rms_rad": 9e-4}},
              {"added": "stiffness_scale", "tip_position_rms_m": 6e-4, "tip_angle_rms_rad": 1e-3,
               "noise_floor": {"tip_position_rms_m": 5.5e-4, "tip_angle_rms_rad": 9.5e-4}}]
    rep = {"models": models, "tip_sensor_only": {"tip_position_rms_m": 4e-4, "tip_angle_rms_rad": 8e-4}}
    figures = []
    monkeypatch.setattr(report, "save_figure", lambda fig, path, **kw: figures.append(fig))
    report.plot_gap(rep, tmp_path / "gap.png")
    (fig,) = figures
    for ax, key in zip(fig.axes[:2], ("tip_position_rms_m", "tip_angle_rms_rad")):
        heights = [p.get_height() for p in ax.patches]
        np.testing.assert_allclose(heights, [1e3 * m[key] for m in models], rtol=1e-12)
        ticks = ax.collections[0].get_offsets()[:, 1]
        np.testing.assert_allclose(ticks, [1e3 * m["noise_floor"][key] for m in models], rtol=1e-12)
        dotted = [ln for ln in ax.lines if ln.get_linestyle() == ":"]
        assert dotted and dotted[0].get_ydata()[0] == 1e3 * rep["tip_sensor_only"][key]


def test_the_wrench_ei_over_the_fitted_stiffness_is_ratio_to_fitted():
    """With stiffness_scale named (kappa), the wrench section compares its EI with the fitted
    one: ratio_to_fitted = EI_wrench / (kappa EI_nominal), and says whether kappa EI lies in
    its interval."""

    import numpy as np

    from flexjac.diagnose import wrench_check as WC
    from flexjac.diagnose.candidates import Rows
    from flexjac_truth.config import SessionConfig
    from flexjac_truth.sessions import simulate_session

    s = simulate_session(SessionConfig(n_samples=90, seed=8, effects={"stiffness_scale": 0.8}))
    r = s.recorded
    rows = Rows(np.c_[r["x_w"], r["y_w"], r["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[r["fx_t"], r["fy_t"]], np.c_[r["x_t"], r["y_t"], r["theta_t"]],
                s.config.length_m, s.config.ei_n_m2)
    wrench = np.c_[r["fx_w"], r["fy_w"], r["mz_w"]]
    out = WC.ei_estimate(rows, wrench, {"stiffness_scale": 0.8},
                         (s.config.position_noise_m, s.config.angle_noise_rad))
    assert out["ratio_to_fitted"] == out["ei_n_m2"] / (0.8 * rows.ei)
    assert abs(out["ratio_to_fitted"] - 1) < 0.15 and out["fitted_stiffness_scale"] == 0.8
