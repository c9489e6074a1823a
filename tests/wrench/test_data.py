"""Issue 13 item 4, "Data and diagnosis": the wrist force/torque sensor in simulated sessions,
in the dataset loader and in `flexjac diagnose`.

The contract (shared/spec/dataset.md): fx_w, fy_w, mz_w are the force and the moment about the
wrist point that the robot applies to the shaft, world frame; optional, all three or none.
The statics they must obey are derive/wrench/wrench.py's (docs/sensing.md).
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
from scipy.stats import chi2

import flexjac
from flexjac.dataset import DatasetError, load_dataset
from flexjac.diagnose import diagnose
from flexjac.diagnose import wrench_check as W
from flexjac.diagnose.candidates import Rows
from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

QUIET = dict(position_noise_m=0.0, angle_noise_rad=0.0, force_noise_n=0.0, moment_noise_n_m=0.0)


def _inputs(session):
    r = session.recorded
    return (np.c_[r["x_w"], r["y_w"], r["theta_w"]], np.c_[r["fx_w"], r["fy_w"], r["mz_w"]],
            np.c_[r["x_p"], r["y_p"]], np.c_[r["x_t"], r["y_t"], r["theta_t"]])


def _rows(session):
    wp, _, pp, tip = _inputs(session)
    r, c = session.recorded, session.config
    return Rows(wp, pp, np.c_[r["fx_t"], r["fy_t"]], tip, c.length_m, c.ei_n_m2)


@pytest.mark.parametrize("effect,model", [("none", "pinned"), ("wrist_clamp", "clamped")])
def test_noise_free_simulated_wrench_is_the_models_wrench(effect, model):
    """The simulator's wrench is its own elastica's wrist reaction, in the contract's sign
    convention: flexjac.estimate_from_wrench (derive/wrench/wrench.py's statics) recovers the
    simulated port force and tip pose from it to small-deflection accuracy; a pinned wrist
    carries no moment, a clamped one its clamp moment."""
    s = simulate_session(SessionConfig(n_samples=120, seed=4, effects={effect: None}, **QUIET))
    wp, wr, pp, tip = _inputs(s)
    est = flexjac.estimate_from_wrench(wp, wr, pp, 0.355, 1.15, model=model, moment_sd=1.0)
    assert est.valid.all()
    fp = np.hypot(s.truth["fx_p"], s.truth["fy_p"])
    assert np.abs(np.abs(est.port_force) - fp).max() < 0.01 * fp.max()
    assert np.abs(est.tip_pose[:, :2] - tip[:, :2]).max() < 1e-4  # m; deflection ~ 1 cm
    turn = (est.tip_pose[:, 2] - tip[:, 2] + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(turn).max() < 1e-3  # rad
    if effect == "none":
        assert np.all(wr[:, 2] == 0.0)
    else:
        assert np.abs(wr[:, 2]).max() > 0.01  # N m: the clamp's moment, far above 0.5 mN m


def test_predicted_wrench_of_each_model_matches_the_simulated_one():
    """diagnose's predicted wrench (wrench_check.predicted_wrench) is the simulated wrench up
    to small-deflection accuracy for the paper's pinned wrist, a distributed load and a
    clamp, when the model names what the session holds (and not when it does not)."""
    for effects, values in (({"none": None}, {}), ({"distributed_load": 5.0}, {"distributed_load": 5.0}),
                            ({"wrist_clamp": None}, {"wrist_clamp": None})):
        s = simulate_session(SessionConfig(n_samples=100, seed=2, effects=effects, **QUIET))
        wr = _inputs(s)[1]
        err = np.abs(W.predicted_wrench(_rows(s), values) - wr).max(axis=0)
        # small deflection: the port force tilts with the shaft, a few % of the wrist force
        scale = np.abs(wr).max(axis=0)
        assert np.all(err[:2] < 0.06 * scale[:2]) and err[2] < 0.06 * scale[2] + 1e-6, (effects, err)
        if values:
            assert np.abs(W.predicted_wrench(_rows(s), {}) - wr).max() > 0.1


def test_wrench_columns_leave_the_other_columns_byte_identical(tmp_path):
    """On by default; --no-wrench (wrench=False) writes the same seeded session without the
    three columns; the sidecar carries the wrench noise; the noise has the sigma asked."""
    cfg = SessionConfig(n_samples=300, seed=9, effects={"none": None})
    with_w = write_session(simulate_session(cfg), tmp_path, "w")[0]
    without = write_session(simulate_session(replace(cfg, wrench=False)), tmp_path, "n")[0]
    a = [line.split(",") for line in with_w.read_text().splitlines()]
    b = [line.split(",") for line in without.read_text().splitlines()]
    assert a[0][12:15] == ["fx_w", "fy_w", "mz_w"] and "fx_w" not in b[0]
    assert [row[:12] + row[15:] for row in a] == b
    side = json.loads(with_w.with_suffix(".json").read_text())["noise"]
    assert side["force_n"] == 1 / 160 and side["moment_n_m"] == 5e-4
    ds = load_dataset(with_w)
    assert ds.wrist_wrench.shape == (300, 3) and load_dataset(without).wrist_wrench is None
    assert np.std(ds.wrist_wrench[:, 2]) == pytest.approx(5e-4, rel=0.15)  # pinned: noise only


def _write(tmp_path, header, rows):
    path = tmp_path / "d.csv"
    path.write_text("\n".join([header, *rows]) + "\n")
    path.with_suffix(".json").write_text(json.dumps({"length_m": 0.355, "ei_n_m2": 1.15}))
    return path


BASE = "x_w,y_w,theta_w,x_t,y_t,theta_t,x_p,y_p,fx_t,fy_t"
ROW = "0.0,0.0,0.01,0.35,0.01,0.03,0.2,0.002,0.1,1.0"


def test_loader_refuses_a_partial_or_non_finite_wrench(tmp_path):
    """All three or none: a partial set is refused naming the file and the missing column; a
    non-finite cell naming its row and column, as for the required columns."""
    with pytest.raises(DatasetError, match=r"d\.csv: row 1 \(header\), column 'mz_w': missing"):
        load_dataset(_write(tmp_path, BASE + ",fx_w,fy_w", [ROW + ",0.1,0.2"] * 3))
    with pytest.raises(DatasetError, match=r"d\.csv: row 3, column 'fy_w': nan is not a finite"):
        load_dataset(_write(tmp_path, BASE + ",fx_w,fy_w,mz_w",
                            [ROW + ",0.1,0.2,0.0", ROW + ",0.1,nan,0.0"]))
    ds = load_dataset(_write(tmp_path, BASE + ",mz_w,fx_w,fy_w", [ROW + ",0.003,0.1,0.2"] * 2))
    assert ds.wrist_wrench.tolist() == [[0.1, 0.2, 0.003]] * 2
    assert ds.subset(np.array([1])).wrist_wrench.shape == (1, 3)


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    out = tmp_path_factory.mktemp("wrench_sessions")
    paths = {}
    for name, effects, wrench in (("none", {"none": None}, True), ("bare", {"none": None}, False),
                                  ("clamp", {"wrist_clamp": None}, True),
                                  ("soft", {"stiffness_scale": 0.6}, True)):
        cfg = SessionConfig(n_samples=300, seed=7, effects=effects, wrench=wrench)
        paths[name] = write_session(simulate_session(cfg), out, name)[0]
    return paths


def _diagnose(path):
    return diagnose(path, progress=None, plots=False, draws=100, max_effects=1)


def test_diagnose_has_a_wrench_section_only_with_the_columns(sessions):
    """Without fx_w, fy_w, mz_w the report is as before; with them it has the "wrench"
    section (JSON and printed), and a pinned session's moment is not a contradiction: its mz_w
    residual is the simulator's moment noise, within chi-square bounds on both sides."""
    bare = _diagnose(sessions["bare"])
    assert "wrench" not in bare.summary and "force/torque" not in bare.table()
    rep = _diagnose(sessions["none"])
    w = rep.summary["wrench"]
    assert "wrist force/torque sensor" in rep.table()
    assert not w["clamp_test"]["contradicts_pinned"]
    # two-sided, against the truth: a pinned session's mz_w is the simulator's moment noise
    # alone (the true mz_w is 0 N m), so n (RMS / sd_true)^2 over the n held-out rows is
    # chi^2 with n dof; bounds at 1e-4 on each side (about 0.76 to 1.25 for the ratio)
    n, res = w["held_out_rows"], w["residual"]["paper"]
    assert n == len(rep.test)
    sd_true = SessionConfig(n_samples=1, seed=0).moment_noise_n_m  # the fixture's, by default
    stat = n * (res["rms"]["mz_w"] / sd_true) ** 2
    assert chi2.ppf(1e-4, n) < stat < chi2.isf(1e-4, n)
    # the ratio is the RMS over the noise the section states, per component
    for k, sd in (("fx_w", "force_n"), ("fy_w", "force_n"), ("mz_w", "moment_n_m")):
        assert res["rms_over_noise"][k] == pytest.approx(res["rms"][k] / w["noise"][sd], rel=1e-12)
    lo, hi = w["ei"]["interval_95_n_m2"]
    assert lo < 1.15 * 1.05 and hi > 1.15 * 0.95
    json.dumps(w)  # plain numbers: the JSON report writes it as it is


def test_a_clamped_wrist_contradicts_the_pinned_model_in_the_wrench_section(sessions):
    """A clamped wrist shows directly in mz_w: the clamp test's p-value is far below its
    threshold, and the section says so and whether the search named wrist_clamp."""
    rep = _diagnose(sessions["clamp"])
    ct = rep.summary["wrench"]["clamp_test"]
    assert ct["contradicts_pinned"] and ct["p_value"] < 1e-6
    assert ct["wrist_clamp_named"] == ("wrist_clamp" in rep.named_effects)
    assert "mz_w contradicts a pinned wrist" in rep.table()


def test_the_wrench_makes_ei_identifiable(sessions):
    """With poses and wrench EI is identified (derive/wrench/wrench.py's identifiability): on a
    session whose true stiffness is 0.6 EI the estimate's interval holds 0.6 EI and not the
    nominal EI, and the tip predicted from the wrench with the estimated EI beats the nominal."""
    rep = _diagnose(sessions["soft"])
    ei = rep.summary["wrench"]["ei"]
    lo, hi = ei["interval_95_n_m2"]
    assert lo < 0.6 * 1.15 * 1.03 and hi > 0.6 * 1.15 * 0.97 and not ei["nominal_in_interval"]
    add = rep.summary["wrench"]["added"]
    assert add["wrench_estimated_ei"]["tip_position_rms_m"] < add["wrench_nominal_ei"]["tip_position_rms_m"]


def test_a_wrench_without_a_port_calibration_is_a_clear_error():
    """Bad input: the wrench alone cannot locate the port (derive/wrench/wrench.py: not determined);
    diagnose always has the port columns, the inversion it uses refuses None, naming it."""
    s = simulate_session(SessionConfig(n_samples=5, seed=1, effects={"none": None}))
    wp, wr, _, _ = _inputs(s)
    with pytest.raises(ValueError, match="port_position is required"):
        flexjac.estimate_from_wrench(wp, wr, None, 0.355, 1.15)


def test_simulate_dataset_options_for_the_wrench(tmp_path, capsys):
    """`flexjac simulate-dataset`: --no-wrench omits the columns, --force-noise and
    --moment-noise set the sidecar's levels, a negative level exits 2 with one line."""
    from flexjac.cli.command import main

    base = ["simulate-dataset", "--effect", "none", "--samples", "12", "--seed", "3",
            "--out", str(tmp_path)]
    assert main([*base, "--name", "a", "--no-wrench"]) == 0
    assert load_dataset(tmp_path / "a.csv").wrist_wrench is None
    assert main([*base, "--name", "b", "--force-noise", "0.1", "--moment-noise", "0.002"]) == 0
    ds = load_dataset(tmp_path / "b.csv")
    assert ds.noise["force_n"] == 0.1 and ds.noise["moment_n_m"] == 0.002
    capsys.readouterr()
    assert main([*base, "--name", "c", "--moment-noise", "-1"]) == 2
    err = capsys.readouterr().err
    assert "must be >= 0" in err and err.count("\n") == 1 and not (tmp_path / "c.csv").exists()
