"""flexjac.TrackerNoise: the tracker's noise as one input for every layer (docs/noise.md).

Promises: the presets carry the figures their sources state (the paper's Liberty numbers:
0.76 mm and 0.15 deg, about 0.0021 L and 0.0026 rad for L = 0.355 m, the noise of Fig. 7);
the covariance, the paper's box and the samples are the stated ones (the samples checked
against the covariance by their own statistics); bad values are refused naming the
argument; the five entry points and paper_model take ``noise=`` (a TrackerNoise or a preset
name), refuse anything else naming ``noise``, and give the answers of the call without it;
the dataset sidecar records it and reads it back as the same TrackerNoise.
"""

import json
import math

import numpy as np
import pytest

import flexjac
from flexjac.dataset import load_dataset, write_dataset
from flexjac.reproduce.noise import LIBERTY
from tests.support import tracker_streams as T

L = 0.355


def test_the_presets_are_their_sources_figures():
    """Liberty: 0.76 mm, 0.15 deg (the paper's Discussion), which the paper rounds to 0.0021 L
    and 0.0026 rad (flexjac.reproduce's LIBERTY noise level); Aurora: 0.48 mm, 0.30 deg."""
    lib = flexjac.TrackerNoise.preset("liberty")
    assert lib.position_sd == (0.76e-3, 0.76e-3)
    assert lib.orientation_sd[1] == pytest.approx(math.radians(0.15))
    assert round(lib.position_sd[0] / L, 4) == LIBERTY.position_over_length
    assert round(lib.orientation_sd[0], 4) == LIBERTY.angle_rad
    assert "Polhemus Liberty" in lib.source and lib.name == "liberty"
    aur = flexjac.TrackerNoise.preset("aurora")
    assert aur.position_sd[0] == 0.48e-3 and aur.orientation_sd[0] == pytest.approx(math.radians(0.3))
    assert "NDI Aurora" in aur.source
    with pytest.raises(ValueError, match="unknown preset 'polaris'.*aurora, liberty"):
        flexjac.TrackerNoise.preset("polaris")


def test_covariance_box_and_samples():
    """Per sensor (wrist, tip): the diagonal covariance of the sds (m^2, rad^2), its planar
    (x, y, theta) block, the paper's box (the sds as half-widths); a full covariance is kept
    and its samples have it as their covariance (20000 draws, 5 %)."""
    n = flexjac.TrackerNoise((1e-3, 2e-3), (0.01, 0.02))
    np.testing.assert_array_equal(n.covariance_of("wrist").diagonal(), [1e-6] * 3 + [1e-4] * 3)
    np.testing.assert_array_equal(n.planar_covariance("tip"), np.diag([4e-6, 4e-6, 4e-4]))
    np.testing.assert_allclose(n.box("tip"), [2e-3] * 3 + [0.02] * 3)
    np.testing.assert_allclose(n.box("wrist", dims=2), [1e-3, 1e-3, 0.01])
    A = np.random.default_rng(1).normal(size=(6, 6)) * 1e-3
    full = flexjac.TrackerNoise(covariance=A @ A.T)
    np.testing.assert_array_equal(full.covariance_of("tip"), A @ A.T)
    draws = full.sample(20000, np.random.default_rng(2), "wrist")
    np.testing.assert_allclose(np.cov(draws.T), A @ A.T, atol=0.05 * np.abs(A @ A.T).max())
    assert full.position_sd[0] == pytest.approx(math.sqrt(np.trace((A @ A.T)[:3, :3]) / 3))


@pytest.mark.parametrize("kwargs, match", [
    ({"position_sd": -1e-3, "orientation_sd": 0.01}, "position_sd"),
    ({"position_sd": 0.76, "orientation_sd": 0.15 * 180}, "orientation_sd"),  # degrees for rad
    ({"position_sd": 760.0, "orientation_sd": 0.01}, "position_sd"),          # mm for m
    ({"position_sd": float("nan"), "orientation_sd": 0.01}, "position_sd"),
    ({"position_sd": "1e-3", "orientation_sd": 0.01}, "position_sd"),
    ({"position_sd": (1e-3, 1e-3, 1e-3), "orientation_sd": 0.01}, "position_sd"),
    ({"position_sd": 1e-3}, "orientation_sd"),
    ({"covariance": np.eye(5)}, "covariance"),
    ({"covariance": -np.eye(6)}, "positive semi-definite"),
    ({"covariance": np.triu(np.ones((6, 6)))}, "symmetric"),
    ({"covariance": np.eye(6), "position_sd": 1e-3}, "not both"),
])
def test_bad_values_are_refused_naming_the_argument(kwargs, match):
    with pytest.raises(ValueError, match=match):
        flexjac.TrackerNoise(**kwargs)


def test_it_is_a_value():
    """Immutable, equal by value, hashable, and it pickles."""
    import pickle

    a, b = flexjac.TrackerNoise(1e-3, 0.01), flexjac.TrackerNoise(1e-3, 0.01)
    assert a == b and hash(a) == hash(b) and a != flexjac.TrackerNoise(1e-3, 0.02)
    assert pickle.loads(pickle.dumps(flexjac.TrackerNoise.preset("aurora"))) == \
        flexjac.TrackerNoise.preset("aurora")
    with pytest.raises(AttributeError, match="immutable"):
        a.position_sd = (0.0, 0.0)
    with pytest.raises(ValueError):
        a.covariance[0, 0] = 1.0


def _planar_case():
    port = np.array([0.2, 0.0])
    f = flexjac.forward(np.array([0.0, 0.0]), port, L, tip_force_over_ei=2.0)
    return np.array([0.0, 0.0, float(f.wrist_angle)]), np.asarray(f.tip_pose, dtype=float)


@pytest.mark.parametrize("noise", ["liberty", flexjac.TrackerNoise(3e-4, 0.002)], ids=["preset", "own"])
def test_the_entry_points_take_noise_and_their_answers_do_not_change(noise):
    """noise= on flexion_jacobian, controller_step (planar), flexion_jacobian_3d,
    controller_step_3d: the same numbers as without it (nothing reads it yet); a model made by
    paper_model(noise=) carries it, and the shared paper model does not."""
    w, t = _planar_case()
    np.testing.assert_array_equal(flexjac.flexion_jacobian(w, t, L, noise=noise),
                                  flexjac.flexion_jacobian(w, t, L))
    target = t[:2] + [0.001, 0.0]
    np.testing.assert_array_equal(flexjac.controller_step(w, t, target, L, noise=noise),
                                  flexjac.controller_step(w, t, target, L))
    s = T.stream(3, 1, noise=None)
    np.testing.assert_array_equal(flexjac.flexion_jacobian_3d(s.wrist, s.tip, L, noise=noise),
                                  flexjac.flexion_jacobian_3d(s.wrist, s.tip, L))
    goal = s.tip[:, :3] + 0.001
    np.testing.assert_array_equal(flexjac.controller_step_3d(s.wrist, s.tip, goal, L, noise=noise),
                                  flexjac.controller_step_3d(s.wrist, s.tip, goal, L))
    model = flexjac.paper_model(noise=noise)
    want = flexjac.TrackerNoise.preset(noise) if isinstance(noise, str) else noise
    assert model.noise == want and flexjac.paper_model().noise is None
    assert model is not flexjac.paper_model() and model.backend is flexjac.paper_model().backend
    np.testing.assert_array_equal(model.flexion_jacobian(w, t, L), flexjac.flexion_jacobian(w, t, L))


def test_a_bad_noise_is_refused_naming_noise():
    w, t = _planar_case()
    s = T.stream(2, 1, noise=None)
    calls = [lambda n: flexjac.flexion_jacobian(w, t, L, noise=n),
             lambda n: flexjac.controller_step(w, t, t[:2], L, noise=n),
             lambda n: flexjac.flexion_jacobian_3d(s.wrist, s.tip, L, noise=n),
             lambda n: flexjac.controller_step_3d(s.wrist, s.tip, s.tip[:, :3], L, noise=n),
             lambda n: flexjac.paper_model(noise=n)]
    for call in calls:
        with pytest.raises(ValueError, match=r"noise: expected a flexjac.TrackerNoise"):
            call(0.002)
        with pytest.raises(ValueError, match="unknown preset"):
            call("polhemus")


def _columns(n=30):
    rng = np.random.default_rng(0)
    cols = {"x_w": rng.uniform(-0.01, 0.01, n), "y_w": rng.uniform(-0.01, 0.01, n),
            "theta_w": rng.uniform(-0.1, 0.1, n)}
    cols.update(x_t=cols["x_w"] + 0.3, y_t=cols["y_w"] + 0.01, theta_t=cols["theta_w"] + 0.05,
                x_p=np.full(n, 0.2), y_p=np.zeros(n), fx_t=np.zeros(n), fy_t=np.full(n, 0.5))
    return cols


def test_the_sidecar_records_the_noise_and_reads_it_back(tmp_path):
    """write_dataset(noise=TrackerNoise) writes the preset's name and numbers
    (position_m, angle_rad, orientation_rad); load_dataset gives the same TrackerNoise as the
    session's tracker_noise and the numbers diagnose reads; a sidecar naming only the preset
    fills the numbers from it; its own number overrides the preset's; an unknown preset is the
    sidecar's error naming the key."""
    cols = _columns()
    lib = flexjac.TrackerNoise.preset("liberty")
    csv, js = write_dataset(cols, tmp_path / "s.csv", length_m=L, ei_n_m2=1.15, noise=lib)
    meta = json.loads(js.read_text())
    assert meta["noise"]["preset"] == "liberty" and meta["noise"]["position_m"] == 0.76e-3
    ds = load_dataset(csv)
    assert ds.tracker_noise == lib and ds.noise["position_m"] == 0.76e-3
    assert ds.noise["angle_rad"] == pytest.approx(math.radians(0.15))
    write_dataset(ds, tmp_path / "copy.csv")
    assert load_dataset(tmp_path / "copy.csv").tracker_noise == lib
    meta["noise"] = {"preset": "aurora"}
    js.write_text(json.dumps(meta))
    ds = load_dataset(csv)
    assert ds.tracker_noise == flexjac.TrackerNoise.preset("aurora") and ds.noise["position_m"] == 0.48e-3
    meta["noise"] = {"preset": "aurora", "position_m": 1e-3}
    js.write_text(json.dumps(meta))
    ds = load_dataset(csv)
    assert ds.tracker_noise.position_sd == (1e-3, 1e-3) and ds.noise["position_m"] == 1e-3
    meta["noise"] = {"position_m": 3e-4, "angle_rad": 0.002}
    js.write_text(json.dumps(meta))
    assert load_dataset(csv).tracker_noise == flexjac.TrackerNoise(3e-4, 0.002)
    meta["noise"] = {"preset": "polaris"}
    js.write_text(json.dumps(meta))
    with pytest.raises(flexjac.dataset.DatasetError, match=r"s\.json: key 'noise\.preset'"):
        load_dataset(csv)
    meta.pop("noise")
    js.write_text(json.dumps(meta))
    assert load_dataset(csv).tracker_noise is None
