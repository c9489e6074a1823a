"""The contract's sensor effects (issue 11, item 4): tip_sensor_offset, stream_lag and
wrist_angle_scale, and the optional time column ``t`` (shared/spec/dataset.md).

Promises checked:

- the truth simulator produces each from its own physics, as the contract defines it
  (the recorded tip pose is the elastica's at s = L - d; the recorded tip pose of time t
  is the tip of the configuration at t - tau; the encoder reads (1 + eps) theta_w) and
  writes a ``t`` column the loader reads (and a backwards time is refused, naming the row
  and the column);
- ``flexjac diagnose`` names each one hidden alone, with its default options, and
  recovers its parameter;
- ``flexjac.load_model`` of a model.toml naming each applies it: on noise-free data the
  prediction matches the truth far better than the model without it, through the shipped
  catalogue and through a model regenerated with the value folded in.
"""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac.dataset import DatasetError, load_dataset
from flexjac.diagnose import diagnose
from flexjac.effects import stream_lag
from flexjac_truth.elastica import solve_elastica
from flexjac_truth.sessions import SessionConfig, simulate_session
from tests.support import diagnose_sessions as D

ROOT = Path(__file__).resolve().parents[2]
VALUES = {"tip_sensor_offset": 0.006, "stream_lag": 0.04, "wrist_angle_scale": 0.02}


def session(effect, value=None, seed=3, n=200, noise=True):
    effects = {effect: VALUES[effect] if value is None else value}
    cfg = SessionConfig(n_samples=n, seed=seed, effects=effects)
    if not noise:
        cfg = replace(cfg, position_noise_m=0.0, angle_noise_rad=0.0)
    return simulate_session(cfg)


def test_tip_sensor_offset_records_the_shaft_point_at_L_minus_d():
    """The noise-free recorded tip pose is the elastica's position and tangent at s = L - d
    (checked against a separate single-row solve and its own shape), d behind the tip."""
    s = session("tip_sensor_offset", n=40, noise=False)
    cfg, t, r = s.config, s.truth, s.recorded
    d = VALUES["tip_sensor_offset"]
    for i in (0, 17, 39):
        one = solve_elastica(np.array([t["x_w"][i], t["y_w"][i]]), np.array(s.port_calibrated),
                             np.array([t["fx_t"][i], t["fy_t"][i]]), length=cfg.length_m,
                             ei=cfg.ei_n_m2)
        x, y = one.shape(cfg.length_m - d)
        np.testing.assert_allclose([r["x_t"][i], r["y_t"][i]], [x, y], atol=1e-9)
    gap = np.hypot(t["x_t"] - r["x_t"], t["y_t"] - r["y_t"])
    assert np.all(gap <= d * (1 + 1e-9)) and np.all(gap > d * (1 - 1e-4))  # a chord of the bent shaft
    assert np.max(np.abs(r["theta_t"] - t["theta_t"])) < 0.01  # the tangent d before the tip


def test_stream_lag_records_the_tip_of_the_configuration_tau_earlier():
    """With tau = 2 sample periods the recorded (noise-free) tip of sample i is the true tip
    of sample i - 2, while the wrist, the force and theta_w are those of sample i; the
    session follows a smooth path (consecutive samples are nearby configurations)."""
    dt = 0.05
    s = session("stream_lag", value=2 * dt, n=60, noise=False)
    t, r = s.truth, s.recorded
    np.testing.assert_allclose(r["t"], np.arange(60) * dt)
    np.testing.assert_allclose(r["x_t"][2:], t["x_t"][:-2], atol=1e-9)
    np.testing.assert_allclose(r["y_t"][2:], t["y_t"][:-2], atol=1e-9)
    np.testing.assert_allclose(r["x_w"], t["x_w"], atol=0)
    step = np.hypot(np.diff(t["x_w"]), np.diff(t["y_w"]))
    assert step.max() < 0.02 * s.config.length_m


def test_wrist_angle_scale_records_the_scaled_encoder():
    """Noise-free recorded theta_w = (1 + eps) true theta_w in the branch within pi of the
    wrist-to-tip chord (written unwrapped); the loader keeps that branch."""
    eps = VALUES["wrist_angle_scale"]
    s = session("wrist_angle_scale", n=50, noise=False, seed=8)
    t, r = s.truth, s.recorded
    chord = np.arctan2(t["y_t"] - t["y_w"], t["x_t"] - t["x_w"])
    true = chord + (t["theta_w"] - chord + math.pi) % (2 * math.pi) - math.pi
    np.testing.assert_allclose(r["theta_w"], (1 + eps) * true, atol=1e-12)


def test_time_column_is_written_loaded_and_must_not_go_back(tmp_path):
    """The simulator writes ``t``; the loader reads it; a time that decreases is refused with
    the file, the row and the column named."""
    cfg = SessionConfig(n_samples=12, seed=1)
    csv_path, _ = D.write(cfg, tmp_path)
    ds = load_dataset(csv_path)
    np.testing.assert_allclose(ds.t, np.arange(12) * cfg.sample_period_s)
    lines = csv_path.read_text().splitlines()
    col = lines[0].split(",").index("t")
    cells = lines[5].split(",")
    cells[col] = "-1.0"
    lines[5] = ",".join(cells)
    csv_path.write_text("\n".join(lines) + "\n")
    with pytest.raises(DatasetError, match=r"row 6, column 't': time goes backwards"):
        load_dataset(csv_path)


def test_lagged_inputs_interpolate_in_time():
    """flexjac.effects.stream_lag: an integer lag in samples shifts the rows (ends held); a half
    sample interpolates halfway; with t, tau is in seconds."""
    values = np.c_[np.arange(6.0), 10 * np.arange(6.0)]
    np.testing.assert_allclose(stream_lag.lagged(values, None, 2.0)[2:], values[:-2])
    np.testing.assert_allclose(stream_lag.lagged(values, None, 2.0)[:2], values[[0, 0]])
    np.testing.assert_allclose(stream_lag.lagged(values, None, 0.5)[1:, 0], np.arange(5) + 0.5)
    np.testing.assert_allclose(stream_lag.lagged(values, 0.1 * np.arange(6), 0.1)[1:], values[:-1])


CASES = [("tip_sensor_offset", 1), ("tip_sensor_offset", 2), ("stream_lag", 1), ("stream_lag", 4),
         ("wrist_angle_scale", 1), ("wrist_angle_scale", 5)]
#: the sizes hidden: d / L, tau s, eps (a few noise sigmas per row at most)
SIZES = {"tip_sensor_offset": 0.01, "stream_lag": 0.02, "wrist_angle_scale": 0.01}


@pytest.mark.parametrize(("effect", "seed"), CASES, ids=[f"{e}-{s}" for e, s in CASES])
def test_diagnose_names_a_sensor_effect_hidden_alone(effect, seed, tmp_path):
    """Hidden alone in a random session (tests/support/diagnose_sessions.py), the effect is named
    first with default options and its parameter recovered within 5 %."""
    cfg = D.random_config(seed)
    value = SIZES[effect] * (cfg.length_m if effect == "tip_sensor_offset" else 1.0)
    csv_path, _ = D.write(replace(cfg, effects={effect: value}), tmp_path)
    rep = diagnose(csv_path, progress=None)
    assert rep.named_effects and rep.named_effects[0] == effect, rep.table()
    assert rep.summary["fitted_values"][effect] == pytest.approx(value, rel=0.05), rep.table()


def write_model(folder: Path, effects: dict, length: float, ei: float) -> Path:
    lines = ['name = "sensors"', f"length_m = {length!r}", f"ei_n_m2 = {ei!r}"]
    for name, value in effects.items():
        lines += ["[[effects]]", f'name = "{name}"', f"value = {value!r}"]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "model.toml").write_text("\n".join(lines) + "\n")
    return folder / "model.toml"


def _rms(a, b):
    return float(np.sqrt(np.mean(np.sum((a[:, :2] - b[:, :2]) ** 2, axis=1))))


@pytest.mark.parametrize("effect", list(VALUES))
def test_load_model_applies_a_sensor_effect(effect, tmp_path):
    """On noise-free data, load_model's prediction with the effect matches what the sensors
    recorded (the truth) to < 5 % of the effect's own size (the rest: elastica vs beam),
    and the recorded wrist angle too (wrist_angle_scale)."""
    s = session(effect, n=120, noise=False, seed=11)
    cfg, r = s.config, s.recorded
    wrist = np.c_[r["x_w"], r["y_w"], r["theta_w"]]
    port, force = np.c_[r["x_p"], r["y_p"]], np.c_[r["fx_t"], r["fy_t"]]
    tip = np.c_[r["x_t"], r["y_t"], r["theta_t"]]
    with pytest.warns(RuntimeWarning) if effect == "stream_lag" else _nothing():
        model = flexjac.load_model(write_model(tmp_path, {effect: VALUES[effect]}, cfg.length_m,
                                               cfg.ei_n_m2))
    plain = flexjac.load_model(write_model(tmp_path / "plain", {}, cfg.length_m, cfg.ei_n_m2))
    with_it = model.predict(wrist, port, force, t=r["t"])
    without = plain.predict(wrist, port, force)
    assert with_it.valid.all()
    if effect == "wrist_angle_scale":
        off = np.abs(without.wrist_angle - r["theta_w"]).max()
        assert np.abs(with_it.wrist_angle - r["theta_w"]).max() < 0.05 * off
    else:  # stream_lag: rows within tau of the start hold the first configuration (no past)
        keep = r["t"] >= VALUES["stream_lag"] if effect == "stream_lag" else slice(None)
        assert _rms(with_it.tip_pose[keep], tip[keep]) < 0.05 * _rms(without.tip_pose[keep], tip[keep])


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_regenerated_sensor_model_matches_the_catalogue_and_inverts_its_poses(tmp_path):
    """`make regenerate MODEL=...` folds d and eps into the generated code: the same
    predictions as the catalogue; both estimate the port force and port position back
    from the recorded poses they predict (the inversion reads the sensor at L - d and the
    scaled encoder)."""
    s = session("tip_sensor_offset", n=30, noise=False, seed=2)
    cfg, r = s.config, s.recorded
    wrist = np.c_[r["x_w"], r["y_w"], r["theta_w"]]
    port, force = np.c_[r["x_p"], r["y_p"]], np.c_[r["fx_t"], r["fy_t"]]
    effects = {"tip_sensor_offset": 0.008, "wrist_angle_scale": 0.03}
    path = write_model(tmp_path, effects, cfg.length_m, cfg.ei_n_m2)
    catalogue = flexjac.load_model(path)
    subprocess.run([sys.executable, "-m", "derive", "--model", str(path)], check=True, cwd=ROOT,
                   capture_output=True)
    special = flexjac.load_model(path, trust=True)  # the build we just made
    assert special.specialized and not catalogue.specialized
    for model in (catalogue, special):
        pred = model.predict(wrist, port, force)
        np.testing.assert_allclose(pred.tip_pose, catalogue.predict(wrist, port, force).tip_pose,
                                   atol=1e-12)
        est = model.estimate(np.c_[wrist[:, :2], pred.wrist_angle], pred.tip_pose, cfg.length_m)
        np.testing.assert_allclose(est.port_force_over_ei, pred.port_force_over_ei, rtol=1e-7,
                                   atol=1e-9)
        np.testing.assert_allclose(est.port_position, port, atol=1e-9)


@pytest.mark.parametrize("effect", ["tip_sensor_offset", "wrist_angle_scale"])
def test_a_clamped_wrist_takes_the_sensor_effects_too(effect, tmp_path):
    """With wrist_clamp the model clamps at the true angle theta_w / (1 + eps) and reads the
    tracker at L - d: on noise-free data it leaves what the clamped model leaves on a
    session without the sensor effect (the elastica's departure), not the effect."""
    effects = {"wrist_clamp": None, effect: VALUES[effect]}
    cfg = SessionConfig(n_samples=80, seed=5, effects=effects, position_noise_m=0.0,
                        angle_noise_rad=0.0)
    r = simulate_session(cfg).recorded
    wrist = np.c_[r["x_w"], r["y_w"], r["theta_w"]]
    port, force = np.c_[r["x_p"], r["y_p"]], np.c_[r["fx_t"], r["fy_t"]]
    lines = ['name = "c"', f"length_m = {cfg.length_m!r}", f"ei_n_m2 = {cfg.ei_n_m2!r}",
             "[[effects]]", 'name = "wrist_clamp"']
    (tmp_path / "model.toml").write_text("\n".join(
        lines + ["[[effects]]", f'name = "{effect}"', f"value = {VALUES[effect]!r}"]) + "\n")
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "model.toml").write_text("\n".join(lines) + "\n")
    with_it = flexjac.load_model(tmp_path / "model.toml").predict(wrist, port, force)
    clamp_only = flexjac.load_model(tmp_path / "c" / "model.toml").predict(wrist, port, force)
    tip = np.c_[r["x_t"], r["y_t"], r["theta_t"]]
    baseline = simulate_session(replace(cfg, effects={"wrist_clamp": None})).recorded
    departure = _rms(flexjac.load_model(tmp_path / "c" / "model.toml").predict(
        np.c_[baseline["x_w"], baseline["y_w"], baseline["theta_w"]], port, force).tip_pose,
        np.c_[baseline["x_t"], baseline["y_t"]])
    assert _rms(with_it.tip_pose, tip) < 1.5 * departure < 0.2 * _rms(clamp_only.tip_pose, tip)
