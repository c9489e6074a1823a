"""Issue 25, situation 3: a wrist force/torque sensor that disagrees with the poses.

The wrench section judges the recorded wrench against the statics the pose model implies
(wrench_check.statics) under the noise the prediction carries (wrench_verdict), says
consistent / inconsistent with its evidence, and names the sensor effect ``wrench_scale``
(gain, and offsets where the data determine them) when a gain makes it consistent.  The
statics are checked against the truth simulator's elastica (flexjac_truth, which never imports
flexjac), the covariance against Monte Carlo, the fit against exact synthetic data.
"""

from __future__ import annotations

import csv
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexjac.diagnose import diagnose
from flexjac.diagnose import wrench_check as W
from flexjac.diagnose import wrench_verdict as V
from flexjac.diagnose.candidates import Rows
from flexjac.effects.model_file import read_model_toml
from flexjac_truth.config import SimulationError
from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

QUIET = dict(position_noise_m=0.0, angle_noise_rad=0.0, force_noise_n=0.0, moment_noise_n_m=0.0)
SD = {"force_n": 1 / 160, "moment_n_m": 5e-4}  # the simulator's default wrench noise


def _truth_rows(s) -> Rows:
    t, r = s.truth, s.recorded
    return Rows(np.c_[t["x_w"], t["y_w"], t["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[t["fx_t"], t["fy_t"]], np.c_[t["x_t"], t["y_t"], t["theta_t"]],
                s.config.length_m, s.config.ei_n_m2)


@pytest.mark.parametrize("effects, values", [
    ({"none": None}, {}),
    ({"distributed_load": 3.0}, {"distributed_load": 3.0}),
    ({"port_compliance": 1200.0}, {"port_compliance": 1200.0}),
    ({"stiffness_scale": 0.6}, {"stiffness_scale": 0.6}),
])
def test_statics_are_the_elastica_wrist_reaction_of_a_pinned_shaft(effects, values):
    """Noise-free sessions of the truth simulator (its elastica's wrist reaction): the pinned
    statics with the port force normal to the shaft at the port (the tilt of eqs. 1, 2, 10)
    and the load's lever over the bent shape predict fx_w, fy_w to well under the force
    noise (RMS < 0.2 sd, max < 1 sd); mz_w of a pinned wrist is 0.  Without the tilt (the
    port force normal to the wrist-port line) the error was 2-5 sd RMS."""
    s = simulate_session(SessionConfig(n_samples=150, seed=3, effects=effects, **QUIET))
    t = s.truth
    err = W.predicted_wrench(_truth_rows(s), values)[:, :2] - np.c_[t["fx_w"], t["fy_w"]]
    assert np.sqrt(np.mean(err**2)) < 0.2 * SD["force_n"], effects
    assert np.abs(err).max() < SD["force_n"], effects
    assert np.all(W.predicted_wrench(_truth_rows(s), values)[:, 2] == 0.0)


def test_statics_of_a_clamped_wrist_follow_the_elastica_to_small_deflection_accuracy():
    """A clamped wrist's port force comes from the cantilever's compatibility (EI-dependent,
    linear): within a few % of the elastica's wrist force and moment at the default loads
    (the beam-column effect of the axial load is second order and left out)."""
    s = simulate_session(SessionConfig(n_samples=150, seed=3, effects={"wrist_clamp": None}, **QUIET))
    t = s.truth
    true = np.c_[t["fx_w"], t["fy_w"], t["m_w"]]
    err = W.predicted_wrench(_truth_rows(s), {"wrist_clamp": None}) - true
    assert np.all(np.sqrt(np.mean(err**2, axis=0)) < 0.05 * np.sqrt(np.mean(true**2, axis=0)))


def test_prediction_covariance_is_that_of_the_wrist_noise_by_monte_carlo():
    """The prediction's covariance from the recorded wrist pose's noise (central differences)
    equals the spread of the prediction over 400 draws of that noise, per row, to the
    sampling error (the sensor's own noise is the diagonal added on top)."""
    s = simulate_session(SessionConfig(n_samples=6, seed=5, effects={"wrist_clamp": None}, **QUIET))
    rows = _truth_rows(s)
    sp, sa = 3e-4, 2e-3
    for clamped in (False, True):
        values = {"wrist_clamp": None} if clamped else {}

        def predict(w, values=values):
            return W.statics(w, rows.port, rows.force, rows.length, rows.ei, values)

        _, C = V.prediction_covariance(predict, rows.wrist.copy(), clamped, SD, (sp, sa))
        comp = V.components(clamped)
        rng = np.random.default_rng(1)
        draws = np.array([predict(rows.wrist + rng.normal(0, 1, rows.wrist.shape)
                                  * [sp, sp, sa if clamped else 0.0])[:, comp] for _ in range(400)])
        empirical = np.einsum("dni,dnj->nij", draws - draws.mean(0), draws - draws.mean(0)) / 399
        pose_part = C - np.eye(len(comp)) * np.array([SD["force_n"]] * 2 + [SD["moment_n_m"]])[comp] ** 2
        # per row, the matrix as a whole (a component with almost no spread has a noisy ratio)
        rel = np.linalg.norm(empirical - pose_part, axis=(1, 2)) / np.linalg.norm(pose_part, axis=(1, 2))
        assert np.all(rel < 0.2), (clamped, rel)


@settings(max_examples=40, deadline=None)
@given(g=st.floats(0.5, 2.0), ox=st.floats(-0.2, 0.2), oy=st.floats(-0.2, 0.2),
       seed=st.integers(0, 10_000))
def test_gain_and_offsets_are_recovered_from_an_exact_reading(g, ox, oy, seed):
    """measured = g predicted + o exactly (derive's recorded_wrench): the generalized least
    squares returns g and o to rounding, for any gain and offsets, whatever the weights."""
    rng = np.random.default_rng(seed)
    pred = rng.normal(0, 1, (50, 2))
    C = np.einsum("nij,nkj->nik", A := rng.normal(0, 0.1, (50, 2, 2)), A) + 1e-3 * np.eye(2)
    theta, _ = V.fit_gain(g * pred + [ox, oy], pred, C, offsets=True)
    assert theta == pytest.approx([g, ox, oy], abs=1e-9)


def test_offsets_are_not_fitted_when_the_wrench_barely_varies():
    """A wrench that is nearly the same on every row cannot tell a gain from an offset: the
    offsets are 'not determined' (fixed at 0, no standard error) and the gain alone is fitted;
    a varying wrench determines them."""
    rng = np.random.default_rng(0)
    n = 200
    C = np.broadcast_to(np.eye(2) * SD["force_n"] ** 2, (n, 2, 2)).copy()
    train, test = np.arange(140), np.arange(140, n)
    steady = np.c_[np.full(n, 1.0), np.full(n, -0.5)] + rng.normal(0, 1e-3, (n, 2))
    out = V.judge(np.c_[1.1 * steady, np.zeros(n)] + rng.normal(0, SD["force_n"], (n, 3)),
                  np.c_[steady, np.zeros(n)], C, False, train, test, 0.01)
    assert not out["offsets_determined"] and out["offset_se_inflation"] > V.OFFSET_INFLATION
    assert out["offset"]["fx_w"] == {"value": 0.0, "se": None, "unit": "N"}
    varying = rng.normal(0, 1, (n, 2))
    out = V.judge(np.c_[1.1 * varying + [0.05, -0.03], np.zeros(n)] + rng.normal(0, SD["force_n"], (n, 3)),
                  np.c_[varying, np.zeros(n)], C, False, train, test, 0.01)
    assert out["offsets_determined"] and out["wrench_scale_named"]
    assert abs(out["offset"]["fx_w"]["value"] - 0.05) < 4 * out["offset"]["fx_w"]["se"]
    assert abs(out["gain"]["value"] - 1.1) < 4 * out["gain"]["se"]


def _session(tmp_path: Path, name: str, effects: dict, **kw) -> Path:
    cfg = SessionConfig(n_samples=300, seed=11, effects=effects, **kw)
    return write_session(simulate_session(cfg), tmp_path, name)[0]


def _diagnose(path, out=None):
    return diagnose(path, progress=None, plots=False, draws=200, out_dir=out)


def test_a_wrench_reading_110_percent_is_inconsistent_and_named_wrench_scale(tmp_path):
    """The issue's case: the F/T sensor reads 1.10x the true wrench, the poses are right.  The
    section says 'inconsistent' with its evidence (held-out chi2/dof of the plain prediction
    far above 1, after the gain ~1), names wrench_scale with g within 4 se of 1.10, adds it to
    the named effects and the model.toml; EI from poses + the corrected wrench holds the
    nominal EI, the uncorrected one is ~1.10x.  The pose search's own names are unchanged."""
    rep = _diagnose(_session(tmp_path, "gain", {"wrench_scale": 1.1}), out=tmp_path / "out")
    v = rep.summary["wrench"]["verdict"]
    assert v["verdict"] == "inconsistent" and v["wrench_scale_named"]
    assert v["plain"]["chi2_per_dof"] > 10 and v["after_gain"]["chi2_per_dof"] < 1.5
    assert abs(v["gain"]["value"] - 1.1) < 4 * v["gain"]["se"]
    assert rep.named_effects[-1] == "wrench_scale" == rep.summary["named_effects"][-1]
    assert rep.summary["fitted_values"]["wrench_scale"] == v["gain"]["value"]
    assert "wrench_scale" not in rep.final.effects  # no pose model carries it
    assert read_model_toml(tmp_path / "out" / "model.toml").effects["wrench_scale"] == pytest.approx(
        v["gain"]["value"], rel=1e-12)
    ei = rep.summary["wrench"]["ei"]
    assert ei["nominal_in_interval"] and abs(ei["ratio_to_nominal"] - 1) < 0.03
    assert abs(ei["uncorrected"]["ratio_to_nominal"] - 1.1) < 0.03
    assert "wrench verdict: INCONSISTENT" in rep.table() and "wrench_scale" in rep.table()


def test_gain_and_offset_of_the_sensor_are_both_recovered(tmp_path):
    """A gain of 0.92 with force offsets (0.04, -0.03) N: named, the gain and each offset
    within 4 of their standard errors of the truth."""
    rep = _diagnose(_session(tmp_path, "off", {"wrench_scale": 0.92}, wrench_offset=(0.04, -0.03, 0.0)))
    v = rep.summary["wrench"]["verdict"]
    assert v["wrench_scale_named"] and v["offsets_determined"]
    assert abs(v["gain"]["value"] - 0.92) < 4 * v["gain"]["se"]
    for key, true in (("fx_w", 0.04), ("fy_w", -0.03)):
        assert abs(v["offset"][key]["value"] - true) < 4 * v["offset"][key]["se"], key


def test_a_consistent_sensor_names_nothing(tmp_path):
    """Poses and wrench from one shaft (no effect, and a softer shaft the search names): the
    section says 'consistent', with chi2/dof near 1, and no wrench_scale."""
    for name, effects in (("null", {"none": None}), ("soft", {"stiffness_scale": 0.6})):
        rep = _diagnose(_session(tmp_path, name, effects))
        v = rep.summary["wrench"]["verdict"]
        assert v["verdict"] == "consistent" and not v["wrench_scale_named"], (name, v["why"])
        assert 0.7 < v["plain"]["chi2_per_dof"] < 1.3 and "wrench_scale" not in rep.named_effects


def test_a_disagreement_that_is_no_gain_is_inconsistent_without_a_name(tmp_path):
    """A sensor mounted turned by 0.1 rad about z (its fx_w, fy_w rotated: outside the
    catalogue): inconsistent, and the gain fit does not make it consistent, so no name; the
    reason says so."""
    path = _session(tmp_path, "turned", {"none": None})
    with open(path) as fh:
        table = list(csv.DictReader(fh))
    c, s = math.cos(0.1), math.sin(0.1)
    for row in table:
        fx, fy = float(row["fx_w"]), float(row["fy_w"])
        row["fx_w"], row["fy_w"] = repr(c * fx - s * fy), repr(s * fx + c * fy)
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(table[0]))
        writer.writeheader()
        writer.writerows(table)
    v = _diagnose(path).summary["wrench"]["verdict"]
    assert v["verdict"] == "inconsistent" and not v["wrench_scale_named"]
    assert "does not explain it" in v["why"] and not v["after_gain"]["consistent"]


def test_the_simulator_refuses_a_gain_it_cannot_record():
    """Bad input to the truth simulator: a gain <= 0, or a gain without the F/T sensor, is a
    SimulationError naming the option."""
    from flexjac_truth.config import resolve_effects

    with pytest.raises(SimulationError, match="wrench_scale.*> 0"):
        resolve_effects([("wrench_scale", 0.0)])
    cfg = SessionConfig(n_samples=5, seed=0, effects={"wrench_scale": 1.1}, wrench=False)
    with pytest.raises(SimulationError, match="needs the wrist force/torque sensor"):
        cfg.validate()
    with pytest.raises(SimulationError, match="wrench offset"):
        replace(cfg, wrench=True, wrench_offset=(0.0, math.nan, 0.0)).validate()
