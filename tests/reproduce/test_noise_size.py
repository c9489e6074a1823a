"""The reproduce noise studies perturb the poses by the noise they are configured with: the 3-D
study's rotation offset is exactly the rotation vector it draws (world side, rad), its position
offset the one it draws (m), and over the study's random interior draws (uniform on
[-1, 1]^12 times the half-widths) each axis has the uniform's standard deviation, half-width /
sqrt(3); the planar study's half-widths are the level's (theta in rad, positions L times the
fraction).  A doubled rotation noise fails here, not only in a figure."""

import numpy as np
from scipy.spatial.transform import Rotation

from flexjac.reproduce.noise import LIBERTY
from flexjac.reproduce.threed import noise3d as N
from flexjac.reproduce.threed.geometry3d import configurations_3d


def _recovered(config, offsets):
    """(rotation vectors (K, 12 -> 2 x 3) of q_noisy q^-1, position shifts) of the noisy poses."""
    k = len(offsets)
    w0, t0 = np.repeat(config.wrist_pose[:1], k, 0), np.repeat(config.tip_pose[:1], k, 0)
    w, t = N.noisy_poses(w0, t0, offsets)
    rot = [(Rotation.from_quat(a[:, 3:]) * Rotation.from_quat(b[:, 3:]).inv()).as_rotvec()
           for a, b in ((w, w0), (t, t0))]
    return np.hstack([w[:, :3] - w0[:, :3], rot[0], t[:, :3] - t0[:, :3], rot[1]])


def test_the_3d_study_applies_the_offsets_it_draws_exactly():
    """noisy_poses: the world-side rotation between the noisy and the clean frame is the drawn
    rotation vector (angle and axis), the position shift the drawn offset, on every axis."""
    config = configurations_3d(np.array([0.5]))
    hw = N.half_widths(LIBERTY, config.length)
    u = np.random.default_rng(3).uniform(-1, 1, (200, 12))
    got = _recovered(config, u * hw)
    np.testing.assert_allclose(got, u * hw, atol=1e-15 + 1e-9 * hw.max())


def test_the_3d_study_noise_has_the_uniform_standard_deviation_of_its_level():
    """Over n = 4000 interior draws, the mean square of each recovered axis (rotation about x,
    y, z of both sensors, rad; positions, m) is h^2 / 3 (h the level's half-width: 0.0026 rad
    and 0.0021 L) within 4.5 standard errors of a uniform's mean square (its variance
    4 h^4 / 45 / n; the offsets are uniform, so not chi-square but the same two-sided idea)."""
    config = configurations_3d(np.array([0.5]))
    hw = N.half_widths(LIBERTY, config.length)
    np.testing.assert_allclose(hw, [0.0021 * config.length] * 3 + [0.0026] * 3 + [0.0021 * config.length] * 3
                               + [0.0026] * 3)
    n = 4000
    got = _recovered(config, np.random.default_rng(4).uniform(-1, 1, (n, 12)) * hw)
    z = (np.mean(got**2, axis=0) - hw**2 / 3) / np.sqrt(4 * hw**4 / 45 / n)
    assert np.all(np.abs(z) < 4.5), z


def test_the_planar_study_half_widths_are_the_level():
    """NoiseLevel.half_widths: (x_w, y_w, theta_w, x_t, y_t, theta_t) = (p L, p L, q, p L, p L, q)."""
    L = 0.355
    p, q = LIBERTY.position_over_length * L, LIBERTY.angle_rad
    np.testing.assert_array_equal(LIBERTY.half_widths(L), [p, p, q, p, p, q])
    assert (LIBERTY.position_over_length, LIBERTY.angle_rad) == (0.0021, 0.0026)
