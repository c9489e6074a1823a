"""Issue 25, situation 5: a session unlike the rest of the fleet is a finding, with the session
named (flexjac.diagnose.fleet_findings; docs/diagnose.md, "Many sessions").

Promises: an effect named in one session only is a finding naming it; a parameter outside the
fleet's spread (its externally studentized residual about the others' straight line, Student
t, Bonferroni over the sessions) is a finding naming it, with a false-finding rate per
parameter at most FLEET_ALPHA on fleets without an odd session; a drift is the line, not an
outlier; the end-to-end fleet of the issue (a port spring softening 3 % a day, one session
with a tracker fault) lists the faulty session among its findings and the exit code says so.
"""

from __future__ import annotations

import json
from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexjac.diagnose import fleet as F
from flexjac.diagnose import fleet_findings as FF
from flexjac.diagnose import fleet_report as FR
from flexjac_truth.sessions import SessionConfig, simulate_session, write_session


def _record(name: str, x: float, effects: dict) -> dict:
    return {"name": name, "status": "diagnosed", "x": x, "named_effects": list(effects),
            "fitted_values": dict(effects), "verdict": "explained"}


def _assemble(records: list[dict]) -> dict:
    return FR.assemble(records, {"kind": "order", "unit": "sessions", "origin": None, "note": "order"}, {})


def test_an_effect_named_in_one_session_only_is_a_finding_naming_it():
    """Six sessions name port_compliance; s3 alone also names tip_sensor_offset: the findings
    name s3 and the effect, the JSON lists it under rare_effects; port_compliance (in all)
    is no finding.  Fewer than MIN_FLEET sessions: nothing is rare."""
    recs = [_record(f"s{i}", i, {"port_compliance": 1200.0 * 0.97**i}) for i in range(6)]
    recs[3]["named_effects"].append("tip_sensor_offset")
    recs[3]["fitted_values"]["tip_sensor_offset"] = 0.005
    fleet = _assemble(recs)
    assert fleet["rare_effects"] == [{"effect": "tip_sensor_offset", "sessions": ["s3"], "of": 6,
                                      "values": [0.005]}]
    assert any("tip_sensor_offset named in s3 only" in f for f in fleet["findings"])
    assert not any("port_compliance named" in f for f in fleet["findings"])
    assert FF.rare_effects(recs[:FF.MIN_FLEET - 1]) == []
    assert F.exit_code(fleet) == 1


def test_a_parameter_off_the_fleets_line_is_a_finding_but_the_drift_is_not():
    """k falls 3 % a session in eight sessions (a drift: no outlier), s5's k is 40 % low: the
    finding names s5, port_compliance and its value, and only s5."""
    recs = [_record(f"s{i}", i, {"port_compliance": 1200.0 * 0.97**i * (1 + 0.01 * (-1) ** i)})
            for i in range(8)]
    assert FR.assemble(recs, {"kind": "order", "unit": "sessions", "origin": None, "note": ""},
                       {})["outliers"] == []
    recs[5]["fitted_values"]["port_compliance"] *= 0.6
    odd = _assemble(recs)["outliers"]
    assert [(o["session"], o["parameter"]) for o in odd] == [("s5", "port_compliance")]
    assert any(f.startswith("s5: port_compliance = ") and "outside the fleet's spread" in f
               for f in _assemble(recs)["findings"])


@settings(max_examples=30, deadline=None)
@given(n=st.integers(5, 15), seed=st.integers(0, 10_000), distinct=st.booleans())
def test_studentized_residual_is_the_leave_one_out_prediction_error(n, seed, distinct):
    """t_i from the hat matrix equals, row by row, the brute-force leave-one-out form: the
    line fitted to the others, row i's prediction error over the others' scatter times
    sqrt(1 + x_i^T (X^T X)^-1 x_i) (a constant when fewer than 3 distinct times)."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(0, 30, n) if distinct else np.r_[np.zeros(n - 1), 1.0]
    y = 2.0 - 0.1 * x + rng.normal(0, 1, n)
    t, dof = FF.studentized(x, y)
    line = len(np.unique(x)) >= 3
    for i in range(n):
        keep = np.arange(n) != i
        X = np.c_[np.ones(n), x - x.mean()] if line else np.ones((n, 1))
        beta, *_ = np.linalg.lstsq(X[keep], y[keep], rcond=None)
        resid = y[keep] - X[keep] @ beta
        s2 = resid @ resid / (keep.sum() - X.shape[1])
        scale = np.sqrt(s2 * (1 + X[i] @ np.linalg.inv(X[keep].T @ X[keep]) @ X[i]))
        assert t[i] == pytest.approx((y[i] - X[i] @ beta) / scale, rel=1e-8, abs=1e-10)
    assert dof == n - (2 if line else 1) - 1


def test_false_outlier_findings_are_at_most_fleet_alpha_and_a_planted_one_is_found():
    """Monte Carlo, 4000 fleets of 8 sessions scattering normally about a drifting line: the
    share with any outlier finding is <= FLEET_ALPHA (+ 3 binomial sd); the same fleets with
    one session 12 sd off are found (that session named) in >= 90 %."""
    rng = np.random.default_rng(7)
    n, fleets = 8, 4000
    x = np.arange(n, dtype=float)
    false = found = 0
    for _ in range(fleets):
        y = 1000.0 - 30.0 * x + rng.normal(0, 10.0, n)
        pts = [{"name": f"s{i}", "x": x[i], "value": y[i]} for i in range(n)]
        false += bool(FF.outliers({"k": {"unit": "N/m", "points": pts}}))
        j = int(rng.integers(n))
        pts[j] = {**pts[j], "value": pts[j]["value"] + 120.0}
        odd = FF.outliers({"k": {"unit": "N/m", "points": pts}})
        found += any(o["session"] == f"s{j}" for o in odd)
    bound = FF.FLEET_ALPHA + 3 * np.sqrt(FF.FLEET_ALPHA * (1 - FF.FLEET_ALPHA) / fleets)
    assert false / fleets <= bound
    assert found / fleets >= 0.9


def _session(folder: Path, i: int, effects: dict) -> None:
    cfg = SessionConfig(n_samples=300, seed=400 + i, effects=effects)
    _, sidecar, answers = write_session(simulate_session(cfg), folder, f"day{i:02d}")
    answers.unlink()
    meta = json.loads(sidecar.read_text())
    meta["recorded_at"] = (datetime(2026, 3, 2, 9, tzinfo=UTC) + timedelta(days=i)).isoformat()
    sidecar.write_text(json.dumps(meta))


def test_the_issues_fleet_names_the_session_with_the_tracker_fault(tmp_path):
    """The issue's fleet: a port spring softening 3 % a day over six daily sessions, day03 with
    its tip tracker 5 mm behind the tip.  day03 is named in a finding (tip_sensor_offset named
    there only); no other session is named in a finding of that kind."""
    folder = tmp_path / "fleet"
    folder.mkdir()
    for i in range(6):
        effects = {"port_compliance": 1200.0 * 0.97**i}
        if i == 3:
            effects["tip_sensor_offset"] = 0.005
        _session(folder, i, effects)
    fleet = F.diagnose_fleet([folder], out_dir=tmp_path / "out", jobs=1, plots=False, draws=200)
    assert fleet["counts"]["diagnosed"] == 6
    rare = {r["effect"]: r["sessions"] for r in fleet["rare_effects"]}
    assert rare.get("tip_sensor_offset") == ["day03"], fleet["findings"]
    assert any("day03" in f for f in fleet["findings"]) and F.exit_code(fleet) == 1
    assert not any(o["session"] != "day03" for o in fleet["outliers"])
    assert "unlike the rest of the fleet" in (tmp_path / "out" / "fleet.txt").read_text()
