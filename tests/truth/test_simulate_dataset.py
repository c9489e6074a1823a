"""Specification of ``flexjac simulate-dataset`` (src/flexjac_truth/cli.py, sessions.py)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from flexjac.cli.command import main
from flexjac.dataset import load_dataset
from flexjac_truth import sessions
from flexjac_truth.sessions import EFFECTS

L, EI = 0.355, 1.15


def simulate(tmp_path, *options: str, samples: int = 12, seed: int = 5, name: str = "s"):
    """Run the CLI; return (exit code, csv path, answers dict or None)."""
    code = main(["simulate-dataset", *options, "--samples", str(samples), "--seed", str(seed),
                 "--out", str(tmp_path), "--name", name])
    answers_path = tmp_path / f"{name}.answers.json"
    answers = json.loads(answers_path.read_text()) if answers_path.exists() else None
    return code, tmp_path / f"{name}.csv", answers


def wrapped(angle):
    return (np.asarray(angle) + math.pi) % (2 * math.pi) - math.pi


def test_simulated_dataset_follows_the_contract_and_hides_the_truth(tmp_path):
    """The CLI writes NAME.csv + NAME.json that load by the contract (nominal
    EI, noise, ~30 % test split), and the truth only into NAME.answers.json:
    neither the sidecar nor the CSV names the hidden effects or their values."""
    code, csv_path, answers = simulate(
        tmp_path, "--effect", "stiffness_scale", "--value", "0.6", "--effect", "wrist_clamp")
    assert code == 0
    ds = load_dataset(csv_path)
    assert ds.n_samples == 12 and (ds.length_m, ds.ei_n_m2) == (L, EI)
    assert ds.noise == {"position_m": 0.0003, "angle_rad": 0.002, "force_n": 1 / 160,
                        "moment_n_m": 0.0005}  # the wrist F/T sensor, on by default
    assert list(ds.split).count("test") == 4
    visible = csv_path.read_text() + csv_path.with_suffix(".json").read_text()
    for name in EFFECTS:
        assert name not in visible
    assert "0.6" not in json.dumps(json.loads(csv_path.with_suffix(".json").read_text()))
    assert [(e["name"], e["value"]) for e in answers["effects"]] == [
        ("stiffness_scale", 0.6), ("wrist_clamp", None)]
    assert answers["session"]["stiffness_scale"] == 0.6 and answers["session"]["wrist"] == "clamp"
    assert all(len(v) == 12 for v in answers["truth"].values())


def test_recorded_columns_are_truth_plus_sensor_noise_only_on_the_poses(tmp_path):
    """Noise goes on the wrist and tip poses only: the port columns are the
    calibrated port, the forces are exact, pose errors have the sigma asked."""
    code, csv_path, answers = simulate(tmp_path, "--effect", "none", samples=400)
    assert code == 0
    ds, truth = load_dataset(csv_path), {k: np.array(v) for k, v in answers["truth"].items()}
    port = answers["session"]["port_calibrated_m"]
    assert np.all(ds.x_p == port[0]) and np.all(ds.y_p == port[1])
    assert np.array_equal(ds.fx_t, truth["fx_t"]) and np.array_equal(ds.fy_t, truth["fy_t"])
    for col in ("x_w", "y_w", "x_t", "y_t"):
        assert np.std(getattr(ds, col) - truth[col]) == pytest.approx(3e-4, rel=0.15)
    for col in ("theta_w", "theta_t"):
        assert np.std(wrapped(getattr(ds, col) - truth[col])) == pytest.approx(2e-3, rel=0.15)
    depth = truth["depth_r_m"] / L
    assert 0.15 < depth.min() < 0.3 and 0.7 < depth.max() < 0.85  # spans ~0.2 L .. 0.8 L
    magnitude = np.hypot(truth["fx_t"], truth["fy_t"])
    low, high = sessions.NORMAL_LOAD_RANGE
    assert low * EI / L**2 <= magnitude.min() and magnitude.max() <= high * EI / L**2


def test_effects_are_realised_in_the_recorded_data(tmp_path):
    """Without noise: tip_angle_bias offsets the recorded theta_t by beta;
    wrist_clamp holds theta_w at the wrist-to-port angle; port_compliance
    moves the true port by |F_p| / k while x_p, y_p stay calibrated."""
    quiet = ("--position-noise", "0", "--angle-noise", "0")
    code, csv_path, answers = simulate(
        tmp_path, "--effect", "tip_angle_bias", "--value", "-0.01", "--effect", "wrist_clamp",
        "--effect", "port_compliance", *quiet)
    assert code == 0
    ds, truth = load_dataset(csv_path), {k: np.array(v) for k, v in answers["truth"].items()}
    assert np.allclose(wrapped(ds.theta_t - truth["theta_t"]), -0.01, atol=1e-12)
    assert np.array_equal(ds.x_w, truth["x_w"])
    to_port = np.arctan2(ds.y_p - ds.y_w, ds.x_p - ds.x_w)
    assert np.allclose(wrapped(ds.theta_w - to_port), 0.0, atol=1e-12)
    shift = np.hypot(truth["x_p_actual"] - ds.x_p, truth["y_p_actual"] - ds.y_p)
    k = answers["session"]["port_stiffness_n_per_m"]
    assert k == EFFECTS["port_compliance"][1]  # no --value: the documented default
    assert np.allclose(shift, np.hypot(truth["fx_p"], truth["fy_p"]) / k, rtol=1e-9)


def test_same_seed_same_bytes_and_options_shape_the_session(tmp_path):
    """A seed reproduces the dataset byte for byte; --no-split drops the split
    column; large_deflection draws tip forces of 1-2.5 EI/L^2; progress is
    reported on stderr for long runs."""
    simulate(tmp_path, "--effect", "none", name="a")
    simulate(tmp_path, "--effect", "none", name="b")
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    code, csv_path, _ = simulate(tmp_path, "--effect", "none", "--no-split", name="c")
    assert code == 0 and load_dataset(csv_path).split is None
    code, csv_path, answers = simulate(tmp_path, "--effect", "large_deflection", samples=260,
                                       name="d")
    assert code == 0
    lo, hi = answers["session"]["force_range_n"]
    assert (lo, hi) == pytest.approx((1.0 * EI / L**2, 2.5 * EI / L**2))


def test_progress_goes_to_stderr(tmp_path, capsys):
    """Runs of more than 250 samples print progress lines on stderr."""
    assert simulate(tmp_path, "--effect", "none", samples=260)[0] == 0
    captured = capsys.readouterr()
    assert "260/260 samples solved" in captured.err
    assert str(tmp_path / "s.csv") in captured.out


BAD_OPTIONS = [
    (["--effect", "gravity"], "unknown effect 'gravity'"),
    (["--effect", "wrist_clamp", "--value", "1"], "takes no --value"),
    (["--value", "1", "--effect", "distributed_load"], "must follow an --effect"),
    (["--effect", "distributed_load", "--value", "x"], "must be a number"),
    (["--effect", "port_compliance", "--value", "-5"], "must be > 0"),
    (["--effect", "none", "--effect", "wrist_clamp"], "cannot be combined"),
    (["--effect", "wrist_clamp", "--effect", "wrist_clamp"], "given twice"),
    ([], "required: --effect"),
    (["--effect", "none", "--depth-min", "0.9"], "--depth-max"),
]


@pytest.mark.parametrize(("options", "message"), BAD_OPTIONS)
def test_bad_options_exit_2_with_one_line(tmp_path, capsys, options, message):
    """Bad options give one error line on stderr and exit code 2, no files."""
    code, csv_path, _ = simulate(tmp_path, *options)
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1
    assert err.startswith("flexjac: error:") and not csv_path.exists()


def test_bad_sample_count_and_output_place_exit_2(tmp_path, capsys):
    """Negative --samples, an --out that is a file, and an existing dataset
    (without --overwrite) are refused with exit code 2."""
    assert simulate(tmp_path, "--effect", "none", samples=-3)[0] == 2
    assert "--samples must be >= 1" in capsys.readouterr().err
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    assert main(["simulate-dataset", "--effect", "none", "--samples", "3", "--seed", "1",
                 "--out", str(a_file)]) == 2
    assert "not a directory" in capsys.readouterr().err
    assert simulate(tmp_path, "--effect", "none")[0] == 0
    before = (tmp_path / "s.csv").read_bytes()
    assert simulate(tmp_path, "--effect", "none", seed=9)[0] == 2
    assert "refusing to overwrite" in capsys.readouterr().err
    assert (tmp_path / "s.csv").read_bytes() == before
    assert simulate(tmp_path, "--effect", "none", "--overwrite", seed=9)[0] == 0
    assert (tmp_path / "s.csv").read_bytes() != before


def test_sensor_noise_is_independent_per_axis_with_the_configured_sigma():
    """The simulated trackers add independent Gaussian noise per recorded axis: recorded minus
    truth has the configured sigma on each of x_w, y_w, theta_w, x_t, y_t, theta_t (within 10 %
    at 2000 samples) and no two axes are correlated (|r| < 0.1)."""
    cfg = sessions.SessionConfig(n_samples=2000, seed=4, effects={"none": None},
                                 position_noise_m=3e-4, angle_noise_rad=2e-3)
    s = sessions.simulate_session(cfg)
    axes = ("x_w", "y_w", "theta_w", "x_t", "y_t", "theta_t")
    d = np.array([(s.recorded[k] - s.truth[k] + math.pi) % (2 * math.pi) - math.pi
                  if k.startswith("theta") else s.recorded[k] - s.truth[k] for k in axes])
    sigma = [3e-4, 3e-4, 2e-3, 3e-4, 3e-4, 2e-3]
    np.testing.assert_allclose(d.std(axis=1), sigma, rtol=0.1)
    r = np.corrcoef(d)
    assert np.abs(r[~np.eye(6, dtype=bool)]).max() < 0.1, r
