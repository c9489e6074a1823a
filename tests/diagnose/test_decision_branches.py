"""Branches that decide what the user is told, each run with its answer asserted.

The coverage report (docs/testing.md) found these decisions run by no test, or run with
nothing asserted about the answer they give:

- the wrench check's clamped wrist when the clamp test, not the search, says so
  (flexjac.diagnose.wrench_check.wrench_section): the EI and the tip then come from the
  clamped statics;
- a pinned wrist whose moment is NEGATIVE and beyond the noise, in the checked path of
  flexjac.estimate_from_wrench (the C path hands such a row back to Python): flagged as a
  positive one is;
- the fleet trend's excess scatter (flexjac.diagnose.trend): sessions whose stated
  uncertainties do not explain their scatter are judged by the scatter, so a noisy fleet
  without drift is not reported significant;
- the selection penalty (flexjac.diagnose.select.penalty): (p / 2) ln n_train, which decides
  between an effect with a free parameter and one without when both explain the data.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from scipy import stats

import flexjac
from flexjac.diagnose import select as S
from flexjac.diagnose import session as SE
from flexjac.diagnose import verdict as V
from flexjac.diagnose import wrench_check as WC
from flexjac.diagnose.candidates import Rows
from flexjac.diagnose.trend import fit_trend
from flexjac.wrench import MOMENT_SD_N_M, MOMENT_SIGMAS
from flexjac.wrench import api as WA
from flexjac_truth.sessions import SessionConfig, simulate_session

L, EI = 0.355, 1.15


# ---------------------------------------------------------------- the wrench check's wrist


def _session(effects, seed=5, n=240):
    s = simulate_session(SessionConfig(n_samples=n, seed=seed, effects=effects))
    r = s.recorded
    rows = Rows(np.c_[r["x_w"], r["y_w"], r["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[r["fx_t"], r["fy_t"]], np.c_[r["x_t"], r["y_t"], r["theta_t"]],
                s.config.length_m, s.config.ei_n_m2)
    ds = SimpleNamespace(wrist_wrench=np.c_[r["fx_w"], r["fy_w"], r["mz_w"]],
                         noise={"force_n": s.config.force_noise_n,
                                "moment_n_m": s.config.moment_noise_n_m})
    gap = {"tip_position_rms_m": 1e-3, "tip_angle_rms_rad": 1e-3}
    summary = {"fitted_values": {}, "named_effects": [], "gap": {"before": gap, "after": gap},
               "noise": {"position_m": s.config.position_noise_m, "angle_rad": s.config.angle_noise_rad}}
    return ds, rows, summary


@pytest.fixture(scope="module")
def clamped():
    return _session({"wrist_clamp": None})


def test_a_clamp_the_search_missed_is_judged_with_the_clamped_statics(clamped):
    """A clamped session whose search named nothing: the clamp test contradicts the pinned
    wrist, and the section then estimates EI and the tip with the clamped statics ("clamped
    (the clamp test)"): EI within 3 % of the true 1.15 N m^2 with the truth in its interval,
    and the tip from the wrench within 1 mm.  The pinned statics on the same rows miss EI by
    far more (the check that the branch decides something)."""
    ds, rows, summary = clamped
    test = np.arange(0, len(rows.port), 3)
    sec = WC.wrench_section(ds, rows, test, summary)
    ct, ei = sec["clamp_test"], sec["ei"]
    assert ct["contradicts_pinned"] and not ct["wrist_clamp_named"]
    assert "did NOT name wrist_clamp" in ct["verdict"]
    assert ei["wrist"] == "clamped (the clamp test)" and ei["relation"].startswith("clamped")
    assert ei["ei_n_m2"] == pytest.approx(EI, rel=0.03)
    lo, hi = ei["interval_95_n_m2"]
    assert lo <= EI <= hi and ei["nominal_in_interval"]
    for key in ("wrench_nominal_ei", "wrench_estimated_ei"):
        tip = sec["added"][key]
        assert tip["model"] == "clamped" and tip["rows_valid"] == len(test)
        assert tip["tip_position_rms_m"] < 1e-3
    pinned = WC.ei_estimate(rows, ds.wrist_wrench, {}, (summary["noise"]["position_m"],
                                                         summary["noise"]["angle_rad"]))
    assert not 0.8 < pinned["ei_n_m2"] / EI < 1.25


def test_a_clamp_the_search_named_is_said_to_be_named(clamped):
    """The same session with wrist_clamp named: the wrist is "clamped (named)", the verdict
    says the search named it, and EI is the same clamped estimate."""
    ds, rows, summary = clamped
    named = {**summary, "named_effects": ["wrist_clamp"], "fitted_values": {"wrist_clamp": None}}
    test = np.arange(0, len(rows.port), 3)
    sec = WC.wrench_section(ds, rows, test, named)
    assert sec["ei"]["wrist"] == "clamped (named)"
    assert sec["clamp_test"]["verdict"].endswith("the search named wrist_clamp")
    assert sec["ei"]["ei_n_m2"] == pytest.approx(EI, rel=0.03)


def test_a_pinned_wrist_stays_pinned_and_a_named_clamp_is_questioned():
    """A pinned session: the clamp test does not contradict it, the section uses the pinned
    statics, and a wrist_clamp the search named anyway is reported unsupported."""
    ds, rows, summary = _session({"none": None}, seed=6, n=150)
    ct = WC.clamp_test(ds.wrist_wrench[:, 2], ds.noise["moment_n_m"], ["wrist_clamp"])
    assert not ct["contradicts_pinned"] and ct["p_value"] > WC.CLAMP_P
    assert "which the moment does not support" in ct["verdict"]
    sec = WC.wrench_section(ds, rows, np.arange(0, 150, 3), summary)
    assert sec["ei"]["wrist"] == "pinned" and sec["added"]["wrench_nominal_ei"]["model"] == "pinned"
    assert sec["ei"]["ei_n_m2"] == pytest.approx(EI, rel=0.05)


def test_the_clamp_test_is_chi_square_of_the_moment_over_its_noise():
    """chi^2 = sum (mz / sd)^2 with N degrees of freedom, hand-computed; the sign of a moment
    does not matter (it enters squared)."""
    mz = np.array([1.0, -2.0, 2.0]) * 1e-3
    ct = WC.clamp_test(mz, 1e-3, [])
    assert ct["chi2_per_row"] == pytest.approx(9.0 / 3)
    assert ct["p_value"] == pytest.approx(stats.chi2.sf(9.0, 3))
    assert ct["max_abs_z"] == pytest.approx(2.0) and ct["mean_mz_n_m"] == pytest.approx(1e-3 / 3)
    assert WC.clamp_test(-mz, 1e-3, [])["p_value"] == ct["p_value"]


# ------------------------------------------------- the moment check of a pinned wrist's rows


def _pinned_rows(n=5):
    """Noise-free pinned rows: the model's own wrench (estimate_from_wrench recovers them)."""
    wrist = np.c_[np.zeros(n), np.zeros(n), np.linspace(-0.2, 0.2, n)]
    t = np.c_[np.cos(wrist[:, 2]), np.sin(wrist[:, 2])]
    port = 0.2 * t + 0.002 * np.c_[-t[:, 1], t[:, 0]]
    wrench = np.c_[np.full(n, 0.02), np.full(n, 0.3), np.zeros(n)]
    return wrist, wrench, port


@pytest.fixture(params=["public", "checked"])
def estimate(request, monkeypatch):
    """The public call (the C path, which hands a flagged row back to Python) and the checked
    path alone (the thin C path switched off)."""
    if request.param == "checked":
        monkeypatch.setattr(WA, "_fast", lambda: False)
        monkeypatch.setattr(WA, "_thin_one", WA._none)
        return WA._estimate_from_wrench
    return flexjac.estimate_from_wrench


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_a_moment_beyond_the_noise_is_flagged_whatever_its_sign(estimate, sign):
    """A pinned wrist carries no moment: |mz_w| > moment_sigmas x moment_sd flags the row
    (valid False, NaN Jacobian, the reason quoting |mz_w|), for a negative moment as for a
    positive one, in a single call and in a batch; |mz_w| at the bound itself is accepted."""
    wrist, wrench, port = _pinned_rows()
    bound = MOMENT_SIGMAS * MOMENT_SD_N_M
    ok = estimate(wrist[4], wrench[4], port[4], L, EI)
    assert ok.valid
    over = wrench.copy()
    over[:, 2] = sign * np.array([0.0, 2 * bound, 0.0, np.nextafter(bound, 1.0), bound])
    one = estimate(wrist[1], over[1], port[1], L, EI)
    assert not one.valid and "|mz_w| = " in str(one.reason) and np.isnan(one.jacobian).all()
    at = estimate(wrist[4], over[4], port[4], L, EI)
    assert at.valid and np.array_equal(at.jacobian, ok.jacobian)
    batch = estimate(wrist, over, port, L, EI)
    assert batch.valid.tolist() == [True, False, True, False, True]
    assert all("|mz_w| = " in str(r) for r in batch.reason[[1, 3]])
    assert np.isnan(batch.jacobian[[1, 3]]).all() and np.isfinite(batch.jacobian[[0, 2, 4]]).all()
    assert batch.clamp_moment.tolist() == over[:, 2].tolist()


# --------------------------------------------------------------- the fleet trend's scatter


X = np.arange(8.0)
# no drift, a scatter of ~1 about the mean: alternating, so that no slope hides in it
Y_NOISY = np.array([1.0, -1.0, 1.2, -0.9, 1.1, -1.2, 0.9, -1.0])


def test_a_noisy_fleet_without_drift_is_not_significant():
    """Sessions that state tiny uncertainties (0.01) but scatter by ~1: the stated sigmas do
    not explain the scatter, so the scatter judges the slope (Student's t, n - 2 dof): the
    p-value is ordinary least squares' (scipy.stats.linregress, equal weights), ~0.6 here, and
    the drift is not significant.  Taking the stated sigmas as known would report p ~ 1e-300."""
    tr = fit_trend(X, Y_NOISY, np.full(len(X), 0.01))
    ols = stats.linregress(X, Y_NOISY)
    assert tr.dof == len(X) - 2 and tr.scale > 10
    assert tr.slope == pytest.approx(ols.slope, rel=1e-12)
    assert tr.slope_se == pytest.approx(ols.stderr, rel=1e-9)
    assert tr.p_value == pytest.approx(ols.pvalue, rel=1e-9) and tr.p_value > 0.5
    assert not tr.significant


def test_uncertainties_that_explain_the_scatter_are_taken_as_known():
    """Stated uncertainties at least as large as the scatter: s = 1, normal quantiles (dof
    inf), slope_se = sigma / sqrt(sum (x - x_bar)^2), hand-computed; a narrower scatter never
    shrinks the interval."""
    sigma = 2.0
    tr = fit_trend(X, Y_NOISY, np.full(len(X), sigma))
    se = sigma / math.sqrt(np.sum((X - X.mean()) ** 2))
    assert math.isinf(tr.dof) and tr.scale == 1.0
    assert tr.slope_se == pytest.approx(se, rel=1e-12)
    assert tr.p_value == pytest.approx(2 * stats.norm.sf(abs(tr.slope) / se), rel=1e-9)
    half = tr.slope_ci[1] - tr.slope
    assert half == pytest.approx(stats.norm.ppf(0.975) * se, rel=1e-12)


def test_a_real_drift_in_a_noisy_fleet_is_significant():
    """The same scatter on a slope of 1 per session: significant, p as least squares'."""
    y = Y_NOISY + X
    tr = fit_trend(X, y, np.full(len(X), 0.01))
    assert tr.significant and tr.p_value == pytest.approx(stats.linregress(X, y).pvalue, rel=1e-9)


# ------------------------------------------------------------------ the selection penalty


def test_the_penalty_is_half_ln_n_per_parameter():
    """(p / 2) ln n_train nats, hand-computed; an effect without a parameter pays nothing."""
    assert S.penalty(1, 1000) == pytest.approx(0.5 * math.log(1000), rel=1e-15)
    assert S.penalty(2, 300) == pytest.approx(math.log(300), rel=1e-15)
    assert S.penalty(0, 1000) == 0.0


def _candidate(name, gain, new, n_train):
    pen = S.penalty(new, n_train)
    return {"name": name, "value": 1.0 if new else None, "unit": None, "gain": gain,
            "penalty": pen, "evidence": gain - pen, "misfit_factor": 1.0,
            "adjusted_evidence": S.adjusted_evidence(gain, 1.0, pen, gain),
            "tip_error_gain": gain, "lowers_tip_error": True}


@pytest.mark.parametrize("margin,winner", [(0.75, "stiffness_scale"), (0.25, "wrist_clamp")])
def test_the_penalty_decides_between_a_parameter_and_none(margin, winner):
    """A parametric effect (1 parameter) gains ``margin`` ln n more held-out likelihood than
    a parameterless one: it is named if that beats its penalty of 0.5 ln n (margin 0.75),
    else the parameterless one is (0.25).  A doubled penalty (ln n) would name wrist_clamp in
    both cases."""
    n_train = 700
    base = 40.0
    scores = [_candidate("wrist_clamp", base, 0, n_train),
              _candidate("stiffness_scale", base + margin * math.log(n_train), 1, n_train)]
    null = np.zeros((10, 2))
    noise = SimpleNamespace(as_dict=lambda: {})
    step, best = SE._decide(scores, null, 5.0, noise, 1)
    assert step["name"] == winner and best["name"] == winner


# ------------------------------------------------------------------------- the verdict


def _judge(chi2, null, alpha, margin=V.MARGIN):
    rms = {"tip_position_rms_m": 2e-4, "tip_angle_rms_rad": 1e-3}
    return V.judge(chi2, np.asarray(null), 10, alpha, rms, rms, {}, False, margin)


def test_the_verdict_is_the_bootstrap_p_value_with_its_margin_against_alpha():
    """p = (1 + #{(1 + m) T_null >= T}) / (1 + draws), hand-counted; "unexplained" exactly
    when p < alpha (a p equal to alpha is explained); a null draw equal to T counts."""
    null = np.full(99, 10.0)
    edge = (1.0 + V.MARGIN) * 10.0
    at = _judge(edge, null, 0.01)
    assert at["p_value"] == 1.0 and at["verdict"] == "explained"
    beyond = _judge(float(np.nextafter(edge, np.inf)), null, 0.01)
    assert beyond["p_value"] == 0.01 and beyond["verdict"] == "explained"
    assert _judge(float(np.nextafter(edge, np.inf)), null, float(np.nextafter(0.01, 1)))["verdict"] \
        == "unexplained"
    # without the margin, T = 10.5 is beyond every draw; with it, within all of them
    assert _judge(10.5, null, 0.05, margin=0.0)["verdict"] == "unexplained"
    assert _judge(10.5, null, 0.05)["p_value"] == 1.0
    v = _judge(33.0, np.arange(1.0, 21.0), 0.05, margin=0.0)
    assert v["p_value"] == pytest.approx(1 / 21) and v["null_mean"] == pytest.approx(10.5)
    assert v["excess_left"] == pytest.approx(33.0 / 10.5 - 1) and v["chi2_per_dof"] == 33.0 / 30
