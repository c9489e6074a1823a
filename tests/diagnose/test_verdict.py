"""The verdict of `flexjac diagnose` and its naming rules in an open world (issue 11, items 1-3).

Promises checked:

- the verdict (flexjac.diagnose.verdict) is a calibrated goodness-of-fit test: its p-value is
  the bootstrap share of null held-out chi-squares reaching the observed one, ``unexplained``
  exactly when p < alpha; the bootstrap's null chi-square has the mean a Gaussian residual
  with that covariance gives (3 per held-out row, plus what refitting on the training rows
  costs); the excess per quantity is sqrt(RMS^2 - floor^2);
- a session hiding a fault outside the catalogue (tests/support/diagnose_open_world.py: the answers
  stay in tests/) is judged ``unexplained`` and no effect is named: the effects that only
  partly stand in for it are reported as ``partial``; a candidate whose likelihood gain comes
  from its covariance (it does not lower the held-out tip error under the step's common
  noise model) is reported, not named; the CLI exits 1, the JSON carries the verdict;
- a session with nothing missing is ``none`` and ``explained``.

The 40-seed rates are measured by tools/measure/diagnose_verdict.py (docs/diagnose.md);
here a few sessions of 200 samples with 500 draws keep the file to ~20 s.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from flexjac.cli.command import main
from flexjac.diagnose import diagnose
from flexjac.diagnose.candidates import Candidate, Evaluator, Rows
from flexjac.diagnose.fit import evaluate
from flexjac.diagnose.noise import Noise
from flexjac.diagnose.select import adjusted_evidence
from flexjac.diagnose.session import _decide
from flexjac.diagnose.verdict import MAX_LEFT, MIN_SHARE, judge, null_chi2
from tests.support import diagnose_open_world as O
from tests.support import diagnose_sessions as D

DRAWS = 500
VERDICT_KEYS = {"verdict", "p_value", "alpha", "chi2", "dof", "chi2_per_dof", "margin", "null_mean",
                "threshold", "draws", "excess", "follows", "noise_estimated", "note", "partial",
                "excess_left", "share_of_excess"}


def test_judge_p_value_and_excess():
    """p = (1 + #{(1 + m) null >= T}) / (1 + draws) (m the relevance margin); unexplained iff
    p < alpha; excess per quantity sqrt(max(RMS^2 - floor^2, 0)) and the ratio RMS / floor."""
    null = np.arange(1000.0)
    after = {"tip_position_rms_m": 5e-4, "tip_angle_rms_rad": 2e-3}
    floor = {"tip_position_rms_m": 3e-4, "tip_angle_rms_rad": 3e-3}
    v = judge(995.5, null, 100, 0.01, after, floor, {}, False, margin=0.0)
    assert v["p_value"] == pytest.approx(5 / 1001) and v["verdict"] == "unexplained"
    assert judge(985.5, null, 100, 0.01, after, floor, {}, False, margin=0.0)["verdict"] == "explained"
    assert judge(1.1 * 995.5, null, 100, 0.01, after, floor, {}, False, margin=0.1)["p_value"] == \
        pytest.approx(5 / 1001)
    assert judge(995.5, null, 100, 0.01, after, floor, {}, False)["verdict"] == "explained"
    assert v["excess"]["position"]["excess"] == pytest.approx(4e-4)
    assert v["excess"]["angle"]["excess"] == 0.0 and v["excess"]["angle"]["ratio"] == pytest.approx(2 / 3)
    assert v["dof"] == 300 and v["chi2_per_dof"] == pytest.approx(995.5 / 300)


def test_bootstrap_null_chi2_has_the_gaussian_mean(tmp_path):
    """The verdict's null (the paper model refitted on bootstrap residuals ~ N(0, Sigma)):
    mean 3 n_test within 3 %: a model with no free parameter adds nothing to it."""
    cfg = D.random_config(7, n_samples=200)
    csv_path, session = D.write(cfg, tmp_path)
    r = session.recorded
    rows = Rows(np.c_[r["x_w"], r["y_w"], r["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[r["fx_t"], r["fy_t"]], np.c_[r["x_t"], r["y_t"], r["theta_t"]],
                cfg.length_m, cfg.ei_n_m2)
    ev = Evaluator(rows)
    paper = evaluate(ev, Candidate())
    train, test = np.arange(140), np.arange(140, 200)
    noise = Noise(cfg.position_noise_m, cfg.angle_noise_rad, False)
    null = null_chi2(ev, paper, noise, train, test, 2000, np.random.default_rng(1))
    assert np.mean(null) == pytest.approx(3 * len(test), rel=0.03)


def _scores(**over):
    base = {"value": None, "unit": None, "gain": 50.0, "penalty": 2.0, "misfit_factor": 1.0,
            "tip_error_gain": 10.0, "_fitted": None}
    out = []
    for name, (evidence, lowers) in over.items():
        out.append({**base, "name": name, "evidence": evidence, "adjusted_evidence": evidence,
                    "lowers_tip_error": lowers, "tip_error_gain": 10.0 if lowers else -5.0})
    return out


def test_a_candidate_that_does_not_lower_the_tip_error_is_reported_not_named():
    """The step's rule: the largest evidence among the candidates that lower the held-out tip
    error under the common noise model; a larger evidence without that is listed in
    not_named with the reason."""
    null = np.zeros((10, 2))
    step, best = _decide(_scores(wrist_clamp=(300.0, False), tip_angle_bias=(20.0, True)), null,
                         5.0, Noise(1e-4, 1e-3, False), 1)
    assert step["name"] == "tip_angle_bias" and best["name"] == "tip_angle_bias"
    assert [c["name"] for c in step["not_named"]] == ["wrist_clamp"]
    assert "covariance" in step["not_named"][0]["why"]
    step, _ = _decide(_scores(wrist_clamp=(300.0, False), tip_angle_bias=(3.0, True)), null, 5.0,
                      Noise(1e-4, 1e-3, False), 1)
    assert step["name"] == "none"


def test_the_decision_counts_the_gain_under_the_common_weight():
    """A candidate most of whose own held-out gain does not show under the step's common
    weight is credited with what shows, counted against its misfit (gain / phi): a stand-in
    clamp whose own likelihood gains +1174 nats by its covariance and +4 under the common
    weight (an out-of-catalogue lateral load, misfit x3.1) is credited 4 / 3.1, below a
    threshold of 1.8; a true clamp (+1106 own, +695 common, misfit 1.43: its theta_w noise
    is not in the pinned common weight) keeps its own gain; with both gains equal the rule
    is the plain misfit-adjusted one."""
    assert adjusted_evidence(1174.0, 3.09, 0.0, 4.1) == pytest.approx(4.1 / 3.09)
    assert adjusted_evidence(1174.0, 3.09, 0.0, 4.1) < 1.8
    assert adjusted_evidence(1106.0, 1.43, 0.0, 695.0) == pytest.approx(1106.0 / 1.43)
    assert adjusted_evidence(50.0, 2.0, 2.8, 60.0) == pytest.approx(50.0 / 2.0 - 2.8)
    assert adjusted_evidence(-5.0, 2.0, 2.8, 60.0) == pytest.approx(-5.0 - 2.8)  # a loss unshrunk


@pytest.fixture(scope="module")
def offset_bias(tmp_path_factory):
    """A tip tracker whose positions are all 2 floors off (tip_position_bias, seed 900)."""
    session, amp, gap = O.faulty_session(900, "tip_position_bias", 2.0, n_samples=200)
    csv_path = O.write(session, tmp_path_factory.mktemp("bias"))
    return csv_path, session, amp, gap, diagnose(csv_path, progress=None, draws=DRAWS)


def test_out_of_catalogue_fault_is_unexplained_with_no_name(offset_bias):
    """Gap 2x the floor, a fault no effect describes: verdict unexplained (p < alpha), no
    effect named; what was tried is in verdict.partial with the share of the excess it
    removed (< MIN_SHARE) or the excess it leaves (> MAX_LEFT of the noise variance); the
    final model is the paper's, the gap reported as it is."""
    csv_path, session, amp, gap, rep = offset_bias
    assert gap == pytest.approx(2.0, rel=0.01)
    v = rep.summary["verdict"]
    assert VERDICT_KEYS <= set(v)
    assert v["verdict"] == "unexplained" and v["p_value"] < v["alpha"], rep.table()
    assert rep.named_effects == [] and rep.summary["gap"]["after"] == rep.summary["gap"]["before"]
    assert v["partial"] is None or (v["partial"]["share_of_excess"] < MIN_SHARE
                                    or v["partial"]["excess_left"] > MAX_LEFT)
    assert v["excess"]["position"]["ratio"] > 1.5
    assert "UNEXPLAINED" in rep.table()
    if v["partial"]:
        assert "partial, not named: " + ", ".join(v["partial"]["effects"]) in rep.table()


def test_a_covariance_only_gain_is_reported_not_named(offset_bias):
    """wrist_clamp's own likelihood clears the threshold (it claims more noise), but it
    does not lower the held-out tip error under the common noise model: reported in the
    step's not_named and in the printed table, never named."""
    rep = offset_bias[-1]
    reported = [(s["step"], c) for s in rep.summary["steps"] for c in s["not_named"]]
    clamp = [c for _, c in reported if c["name"] == "wrist_clamp"]
    assert clamp and all("covariance" in c["why"] for c in clamp), rep.table()
    assert all(c["evidence"] > s["threshold"] for s in rep.summary["steps"] for c in s["not_named"])
    assert "wrist_clamp not named" in rep.table()


def test_cli_exits_1_on_unexplained(tmp_path, capsys):
    """flexjac diagnose on a tip angle read 1 + e times its departure from the session's mean
    (gap 2x the floor): exit code 1, the JSON's verdict "unexplained", no effect named."""
    session, _, _ = O.faulty_session(900, "tip_angle_gain", 2.0, n_samples=200)
    csv_path = O.write(session, tmp_path)
    report = tmp_path / "report.json"
    code = main(["diagnose", str(csv_path), "--out", str(tmp_path / "d"), "--json", str(report),
                 "--no-plots", "--draws", str(DRAWS), "--quiet"])
    out = capsys.readouterr().out
    rep = json.loads(report.read_text())
    assert code == 1 and rep["verdict"]["verdict"] == "unexplained", out
    assert rep["named_effects"] == [] and "verdict: UNEXPLAINED" in out


def test_nothing_missing_is_none_and_explained(tmp_path):
    """A session with no effect (departure of the elastica < 1 % of the floor): none, explained."""
    cfg = D.random_config(3, n_samples=200)
    cfg = D.scale_load(cfg, (0.01 / max(D.departure(cfg))) ** 0.5)
    csv_path, _ = D.write(cfg, tmp_path)
    rep = diagnose(csv_path, progress=None, draws=DRAWS)
    assert rep.named_effects == [] and rep.summary["verdict"]["verdict"] == "explained", rep.table()
    assert main(["diagnose", str(csv_path), "--out", str(tmp_path / "d"), "--no-plots",
                 "--draws", str(DRAWS), "--quiet"]) == 0
