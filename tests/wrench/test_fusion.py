"""Fusion of any sensor subset (derive/wrench/fusion.py, flexjac.wrench.fusion): exact on noise-free data
for every determining subset, a flag naming what stays free for one that cannot determine
the model, and a first-order covariance (through the generated sensitivities) that matches a
Monte Carlo of the noise to 10 %; the same for the clamped wrist (mz_w the clamp moment)."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac.reproduce.geometry import configurations_at_depths, true_flexion_jacobian
from flexjac.wrench import api as W
from flexjac.wrench.fusion import SensorNoise

EI = 1.15


def _session(depths, rotation=0.25):
    cfg = configurations_at_depths(np.asarray(depths, float), rotation_rad=rotation)
    d = cfg.tip_pose[:, :2] - cfg.wrist_pose[:, :2]
    wrench = W.wrist_wrench_of(np.arctan2(d[:, 1], d[:, 0]), cfg.port_arc_length,
                               cfg.port_force_over_ei, cfg.length, EI, 0.4)
    return cfg, {"wrist_pose": cfg.wrist_pose, "tip_pose": cfg.tip_pose, "wrist_wrench": wrench,
                 "port_position": cfg.port_position}


SUBSETS = [("wrist_pose", "tip_pose"), ("wrist_pose", "wrist_wrench", "port_position"),
           ("wrist_pose", "tip_pose", "wrist_wrench", "port_position"), ("wrist_pose", "port_position"),
           ("tip_pose", "wrist_wrench", "port_position")]


@pytest.mark.parametrize("subset", SUBSETS, ids=["+".join(s) for s in SUBSETS])
def test_fused_estimate_is_exact_on_noise_free_data(subset):
    """Every determining subset recovers the state, J_i (eq. 5) and the tip pose exactly."""
    cfg, meas = _session([0.2, 0.5, 0.8])
    est = flexjac.fuse(cfg.length, EI, **{k: meas[k] for k in subset})
    assert est.determined.all(), est.reason
    assert est.sensors == subset
    np.testing.assert_allclose(est.jacobian, true_flexion_jacobian(cfg), atol=1e-9)
    np.testing.assert_allclose(est.tip_pose, cfg.tip_pose, atol=1e-12)
    np.testing.assert_allclose(est.port_position, cfg.port_position, atol=1e-12)
    np.testing.assert_allclose(est.port_force_over_ei, cfg.port_force_over_ei, rtol=1e-8)


def test_a_subset_that_cannot_determine_the_model_is_flagged():
    """A wrench without a port (or a tip), and the poses of a straight shaft: flagged, NaN,
    with what stays free named; never a silent number."""
    cfg, meas = _session([0.5])
    est = flexjac.fuse(cfg.length, EI, wrist_pose=meas["wrist_pose"], wrist_wrench=meas["wrist_wrench"])
    assert not est.determined[0] and np.isnan(est.jacobian).all()
    assert "cannot determine" in est.reason[0] and "pass port_position" in est.reason[0]
    straight_w = np.array([-0.2, 0.0, 0.0])
    straight_t = np.array([0.155, 0.0, 0.0])
    est = flexjac.fuse(0.355, EI, wrist_pose=straight_w, tip_pose=straight_t)
    assert not est.determined and "port_arc_length" in est.reason and "straight" in est.reason
    # the same straight shaft with the wrench and the port is determined: the lever limit
    est = flexjac.fuse(0.355, EI, wrist_pose=straight_w, wrist_wrench=[0.0, 0.0, 0.0],
                       port_position=[0.0, 0.0])
    assert est.determined
    np.testing.assert_allclose(est.jacobian, flexjac.lever_jacobian([-0.2, 0.0], [0.0, 0.0], 0.355),
                               atol=1e-12)
    with pytest.raises(ValueError, match="at least one"):
        flexjac.fuse(0.355, EI)
    with pytest.raises(ValueError, match="noise.port_position"):
        flexjac.fuse(0.355, EI, wrist_pose=straight_w, port_position=[0.0, 0.0],
                     noise=SensorNoise(port_position=(0.0, 1e-3)))


@pytest.mark.parametrize("subset", SUBSETS[1:3], ids=["wrench+port", "all"])
def test_covariance_matches_a_monte_carlo_of_the_noise(subset):
    """Issue: the fused estimate's covariance (first order, through the generated
    sensitivities) matches a Monte Carlo of Gaussian sensor noise to 10 %: the standard
    deviation of every entry of J_i, of a and of F_p/EI."""
    cfg, meas = _session([0.7])
    noise = SensorNoise(wrist_pose=(0.76e-3, 0.76e-3, 0.0026), tip_pose=(0.76e-3, 0.76e-3, 0.0026),
                        wrist_wrench=(0.02, 0.02, 1e-3), port_position=(1e-3, 1e-3))
    m = 4000
    rng = np.random.default_rng(2)
    noisy = {k: meas[k][0] + rng.normal(size=(m, len(getattr(noise, k)))) * np.asarray(getattr(noise, k))
             for k in subset}
    mc = flexjac.fuse(cfg.length, EI, noise=noise, **noisy)
    assert mc.determined.all()
    ref = flexjac.fuse(cfg.length, EI, noise=noise, **{k: meas[k][0] for k in subset})
    sd_pred = np.sqrt(np.r_[np.diag(ref.jacobian_covariance), ref.covariance[3, 3], ref.covariance[4, 4]])
    samples = np.column_stack([mc.jacobian.reshape(m, 4), mc.port_arc_length, mc.port_force_over_ei])
    sd_mc = samples.std(axis=0, ddof=1)
    keep = sd_pred > 1e-6 * np.abs(samples.mean(axis=0)).max()  # J11 is 1 to within rounding
    np.testing.assert_allclose(sd_mc[keep], sd_pred[keep], rtol=0.10)


def _clamped_rows():
    """Noise-free sensors of clamped shafts (derive/wrench/wrench.py's clamped measurement model: the
    cantilever superposition, mz_w the clamp moment) and their states."""
    sp = pytest.importorskip("sympy")
    from derive.wrench import wrench as WR

    meas, unknowns = WR._measurements(True)
    f = sp.lambdify(unknowns + [WR.L], [meas[k] for k in ("wrist_pose", "tip_pose", "wrist_wrench",
                                                         "port_position")])
    truth = np.array([[0.01, -0.02, 0.4, 0.2, 5.0, 2.0], [0.03, 0.01, -1.0, 0.1, -3.0, 0.5],
                      [-0.02, 0.0, 2.0, 0.3, 2.0, -1.0]])  # x_w, y_w, theta_w, a, F_p/EI, F_t/EI
    rows = [f(*t, 0.3, EI, 0.355) for t in truth]  # axial tip force 0.3 N
    names = ("wrist_pose", "tip_pose", "wrist_wrench", "port_position")
    return truth, {k: np.array([r[i] for r in rows], float) for i, k in enumerate(names)}


@pytest.mark.parametrize("subset", [("wrist_pose", "wrist_wrench", "port_position"),
                                    ("wrist_pose", "tip_pose", "wrist_wrench"),
                                    ("wrist_pose", "tip_pose", "wrist_wrench", "port_position")],
                         ids=["wrench+port", "poses+wrench", "all"])
def test_clamped_fusion_is_exact_on_noise_free_data(subset):
    """The clamped wrist (wrist_clamp, mz_w the clamp moment): every subset the derivation calls
    determined recovers (x_w, y_w, theta_w, a, F_p/EI, F_t/EI), the tip pose, F_p and F_t; J is
    NaN (not derived for the clamped wrist)."""
    truth, meas = _clamped_rows()
    est = flexjac.fuse(0.355, EI, model="clamped", **{k: meas[k] for k in subset})
    assert est.determined.all() and est.model == "clamped", est.reason
    np.testing.assert_allclose(est.state, truth, rtol=0, atol=1e-11)
    np.testing.assert_allclose(est.tip_pose, meas["tip_pose"], atol=1e-12)
    np.testing.assert_allclose(est.port_force, EI * truth[:, 4], rtol=1e-10)
    assert np.isnan(est.jacobian).all()


def test_clamped_fusion_flags_the_poses_alone_and_matches_a_monte_carlo():
    """The endpoint poses cannot determine a clamped wrist (the manifest's rank 5 of 6): flagged
    with the free component named; with wrench and port, the first-order covariance of the
    state and the tip matches a Monte Carlo of 2000 Gaussian draws to 10 %."""
    truth, meas = _clamped_rows()
    est = flexjac.fuse(0.355, EI, model="clamped", wrist_pose=meas["wrist_pose"],
                       tip_pose=meas["tip_pose"])
    assert not est.determined.any() and np.isnan(est.state).all()
    assert all("cannot determine the clamped model" in r and "free" in r for r in est.reason)
    with pytest.raises(ValueError, match="model must be"):
        flexjac.fuse(0.355, EI, model="glued", wrist_pose=meas["wrist_pose"])
    subset = ("wrist_pose", "wrist_wrench", "port_position")
    noise = SensorNoise()
    rng = np.random.default_rng(4)
    one = {k: meas[k][0] for k in subset}
    draws = {k: one[k] + rng.normal(size=(2000, len(one[k]))) * np.asarray(getattr(noise, k))
             for k in subset}
    lin = flexjac.fuse(0.355, EI, model="clamped", **one)
    mc = flexjac.fuse(0.355, EI, model="clamped", **draws)
    assert mc.determined.all()
    np.testing.assert_allclose(mc.state.std(axis=0), np.sqrt(np.diag(lin.covariance)), rtol=0.1)
    np.testing.assert_allclose(mc.tip_pose.std(axis=0), lin.tip_pose_sd, rtol=0.1)
