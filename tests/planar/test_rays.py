"""The rigid lever controller's port estimate: least-squares intersection of shaft rays."""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.planar.rays import port_from_rays


def _rays_through(port, distances, angles):
    """Points at the given distances from ``port`` back along rays of the given angles."""
    u = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return np.asarray(port) - np.asarray(distances)[:, None] * u


def test_recovers_exact_intersection_without_noise():
    """Sec. IV.A: the port is "the intersection point of rays drawn along the instrument
    shaft"; noise-free rays through one point must give that point exactly."""
    rng = np.random.default_rng(1)
    port = np.array([0.012, -0.034])
    for n in (2, 3, 7):
        angles = rng.uniform(-np.pi, np.pi, n)
        pts = _rays_through(port, rng.uniform(0.05, 0.3, n), angles)
        est = port_from_rays(pts, angles)
        assert est.valid and est.reason == ""
        np.testing.assert_allclose(est.port_position, port, atol=1e-14)
        assert est.residual_rms < 1e-14
        assert est.n_rays == n


def test_direction_is_a_line_not_a_ray():
    """A shaft ray is a line: theta and theta + pi give the same estimate."""
    port = np.array([0.1, 0.2])
    angles = np.array([0.1, 0.4, -0.3])
    pts = _rays_through(port, [0.2, 0.25, 0.3], angles)
    a = port_from_rays(pts, angles)
    b = port_from_rays(pts, angles + np.array([np.pi, 0.0, -np.pi]))
    np.testing.assert_allclose(a.port_position, b.port_position, atol=1e-14)


def test_two_ray_spread_is_their_angle():
    """The reported angular spread (the conditioning of the intersection) is the angle
    between two rays, folded into [0, pi/2]."""
    for delta in (0.01, 0.3, 1.2, np.pi - 0.3):
        est = port_from_rays(np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([0.2, 0.2 + delta]))
        assert est.angular_spread == pytest.approx(min(delta, np.pi - delta), rel=1e-9)


def test_noise_error_matches_linear_propagation():
    """With shaft-angle noise sigma the estimate's RMS error must match first-order
    propagation: each line moves by rho_i dtheta_i at the port (rho_i its distance), so
    cov = sigma^2 A^-1 (sum rho_i^2 n_i n_i^T) A^-1 with A = sum n_i n_i^T."""
    rng = np.random.default_rng(2)
    port = np.array([0.0, 0.0])
    angles = np.linspace(-0.1, 0.1, 6)  # a pivot of +-0.1 rad, as in Fig. 6's estimate
    rho = np.full(6, 0.3)
    pts = _rays_through(port, rho, angles)
    sigma = 1e-3
    normals = np.stack([-np.sin(angles), np.cos(angles)], axis=1)
    A = normals.T @ normals
    B = (normals * rho[:, None] ** 2).T @ normals
    cov = sigma**2 * np.linalg.inv(A) @ B @ np.linalg.inv(A)
    predicted_rms = np.sqrt(np.trace(cov))
    errors = []
    for _ in range(600):
        est = port_from_rays(pts, angles + rng.normal(0, sigma, 6))
        errors.append(est.port_position - port)
    errors = np.array(errors)
    rms = np.sqrt((errors**2).sum(axis=1).mean())
    assert rms == pytest.approx(predicted_rms, rel=0.12)
    # and the error is dominated by the poorly conditioned direction (along the shaft)
    assert np.sqrt((errors[:, 0] ** 2).mean()) > 5 * np.sqrt((errors[:, 1] ** 2).mean())


def test_too_few_rays_is_invalid_not_an_error():
    """Degenerate geometry returns valid False (a controller starts with one ray)."""
    one = port_from_rays(np.array([[0.0, 0.0]]), np.array([0.3]))
    assert not one.valid and "too few rays" in one.reason
    assert np.isnan(one.port_position).all()
    two = port_from_rays(np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([0.3, 1.0]), min_rays=3)
    assert not two.valid and "min_rays = 3" in two.reason
    empty = port_from_rays(np.zeros((0, 2)), np.zeros(0))
    assert not empty.valid


def test_parallel_rays_are_invalid():
    """All rays parallel (within parallel_tol) determine no point: valid False."""
    pts = np.array([[0.0, 0.0], [0.0, 1.0], [0.0, 2.0]])
    exact = port_from_rays(pts, np.array([0.5, 0.5, 0.5 + np.pi]))
    assert not exact.valid and "parallel" in exact.reason and exact.angular_spread < 1e-7
    nearly = port_from_rays(pts, np.array([0.5, 0.5 + 1e-4, 0.5]), parallel_tol=1e-3)
    assert not nearly.valid
    enough = port_from_rays(pts, np.array([0.5, 0.5 + 1e-2, 0.5]), parallel_tol=1e-3)
    assert enough.valid and np.isfinite(enough.port_position).all()


@pytest.mark.parametrize("points, angles, kw, names", [
    (np.zeros((3, 3)), np.zeros(3), {}, r"points: expected shape \(N, 2\)"),
    (np.zeros((3, 2)), np.zeros(2), {}, r"angles: expected shape \(3,\)"),
    (np.array([[0.0, np.nan], [1.0, 0.0]]), np.zeros(2), {}, "must be finite"),
    (np.zeros((3, 2)), np.zeros(3), {"min_rays": 1}, "min_rays must be an integer >= 2"),
    (np.zeros((3, 2)), np.zeros(3), {"parallel_tol": -1.0}, "parallel_tol must be a finite angle >= 0"),
    (np.zeros((3, 2)), np.zeros(3), {"parallel_tol": np.nan}, "parallel_tol must be a finite angle >= 0"),
])
def test_malformed_input_raises_naming_the_argument(points, angles, kw, names):
    """Malformed input (shapes, non-finite values, bad options: min_rays < 2, a negative or NaN
    parallel_tol) is a ValueError whose message names the argument at fault (the module's
    promise), not whatever numpy raises further down."""
    with pytest.raises(ValueError, match=names):
        port_from_rays(points, angles, **kw)
