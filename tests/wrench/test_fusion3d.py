"""The 6-axis wrench fused with the 6-DoF tip tracker (flexjac.wrench.fuse_3d): exact where
both sensors are, the covariance of the fused tip against a Monte Carlo of the sensors' noise
(world frame), smaller than either sensor's alone, and chi2 the 3-dof consistency statistic."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac.wrench import SensorNoise3D, fuse_3d

L, EI = 0.355, 1.15


def _shaft(seed=3):
    """A bent shaft of the generated forward model with the pinned wrench its wrist reads."""
    rng = np.random.default_rng(seed)
    wrist, port = rng.uniform(-0.05, 0.05, 3), np.array([0.12, 0.05, 0.16])
    fw = flexjac.forward_3d(wrist, port, rng.normal(size=3), 4.0, L, wrist_roll=0.3)
    e = flexjac.estimate_3d(fw.wrist_pose, fw.tip_pose, L)
    f = EI * e.port_force_over_ei * (L - e.port_arc_length) / L * e.in_plane_normal
    return fw, np.r_[f, 0.0, 0.0, 0.0], port


def test_noise_free_sensors_fuse_to_the_tip():
    """Both sensors exact: the fused tip is the tip, chi2 ~ 0, J the wrench estimate's."""
    fw, wrench, port = _shaft()
    out = fuse_3d(fw.wrist_pose, wrench, port, fw.tip_pose, L, EI)
    np.testing.assert_allclose(out.tip_position, fw.tip_pose[:3], atol=1e-12)
    np.testing.assert_allclose(out.wrench_tip, fw.tip_pose[:3], atol=1e-12)
    assert out.chi2 < 1e-12 and out.valid
    np.testing.assert_allclose(out.jacobian, flexjac.flexion_jacobian_3d(fw.wrist_pose, fw.tip_pose, L),
                               atol=1e-10)


def test_covariance_matches_a_monte_carlo_of_the_noise():
    """Gaussian noise at SensorNoise3D's figures on the wrist position, the force, the port
    and the tracked tip (3000 draws): the fused tip's scatter equals its covariance (trace
    within 10 %), the prediction's equals wrench_covariance (10 %), the fused trace is below
    both the tracker's (3 sd^2) and the prediction's, and chi2 averages 3 (within 10 %)."""
    fw, wrench, port = _shaft()
    noise = SensorNoise3D()
    rng = np.random.default_rng(9)
    n = 3000
    wp = np.tile(fw.wrist_pose, (n, 1))
    wp[:, :3] += rng.normal(0, noise.position_m, (n, 3))
    wr = wrench + np.c_[rng.normal(0, noise.force_n, (n, 3)), np.zeros((n, 3))]
    pp = port + rng.normal(0, noise.port_m, (n, 3))
    tp = np.tile(fw.tip_pose, (n, 1))
    tp[:, :3] += rng.normal(0, noise.position_m, (n, 3))
    out = fuse_3d(wp, wr, pp, tp, L, EI, noise=noise)
    assert out.valid.all()
    err = out.tip_position - fw.tip_pose[:3]
    assert np.trace(np.cov(err.T)) == pytest.approx(np.trace(out.covariance[0]), rel=0.1)
    pred = out.wrench_tip - fw.tip_pose[:3]
    assert np.trace(np.cov(pred.T)) == pytest.approx(np.trace(out.wrench_covariance[0]), rel=0.1)
    assert np.trace(out.covariance[0]) < min(3 * noise.position_m**2, np.trace(out.wrench_covariance[0]))
    assert out.chi2.mean() == pytest.approx(3.0, rel=0.1)


def test_a_tracker_off_the_tip_shows_in_chi2():
    """A tip tracker mounted 10 mm short of the tip (flexjac_truth's tip_sensor_offset, here on
    the model's shaft): the prediction and the tracker disagree far beyond their noise (chi2
    above the 3-dof 99.9 % quantile, 16.3); the fused tip leans to the better sensor."""
    fw, wrench, port = _shaft()
    e = flexjac.estimate_3d(fw.wrist_pose, fw.tip_pose, L).chord_direction
    off = fw.tip_pose.copy()
    off[:3] -= 0.010 * e
    out = fuse_3d(fw.wrist_pose, wrench, port, off, L, EI)
    assert out.chi2 > 16.3


def test_bad_noise_is_refused_naming_it():
    fw, wrench, port = _shaft()
    with pytest.raises(ValueError, match="noise.force_n"):
        fuse_3d(fw.wrist_pose, wrench, port, fw.tip_pose, L, EI, noise=SensorNoise3D(force_n=-1.0))
    with pytest.raises(ValueError, match="SensorNoise3D"):
        fuse_3d(fw.wrist_pose, wrench, port, fw.tip_pose, L, EI, noise=(1, 2, 3))
    with pytest.raises(ValueError, match="tip_pose"):
        fuse_3d(fw.wrist_pose, wrench, port, fw.tip_pose[:3], L, EI)
