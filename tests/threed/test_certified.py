"""The certified fast paths of the 3-D J (issue 12, item 3) on noisy poses: the SIMD J loop and
the C API's first try take the bending plane from derive/threed/plane_power.py (repeated
squaring, answered only where a Rayleigh certificate bounds the plane's error by sin 1e-14);
the full loop and the checked path take it from the eigenvalue route (derive/threed/plane.py).
A user promise: with tracker noise, where the squaring converges slowly on some rows, J is the
exact plane's J to rounding, whichever path answered a row."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from benchmarks.threed import configurations


def _noisy(n: int, angle_sd: float, position_sd: float, seed: int):
    """Bench-like bent shafts with Liberty-like tracker noise on every pose: positions + N(0,
    position_sd) m, orientations turned by a random rotation of N(0, angle_sd) rad per axis."""
    wrist, tip, L = configurations(n, seed=seed)
    rng = np.random.default_rng(seed + 1)
    for pose in (wrist, tip):
        pose[:, :3] += rng.normal(0.0, position_sd, (n, 3))
        half = 0.5 * rng.normal(0.0, angle_sd, (n, 3))  # a small rotation as a quaternion
        dq = np.c_[np.sin(np.linalg.norm(half, axis=1, keepdims=True)) * half
                   / np.maximum(np.linalg.norm(half, axis=1, keepdims=True), 1e-300),
                   np.cos(np.linalg.norm(half, axis=1))]
        x1, y1, z1, w1 = dq.T
        x2, y2, z2, w2 = pose[:, 3:].T
        q = np.c_[w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                  w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2]
        pose[:, 3:] = q / np.linalg.norm(q, axis=1, keepdims=True)
    return wrist, tip, L


@pytest.fixture(scope="module")
def noisy():
    # Liberty's figures (docs/reproduction-3d.md), doubled: many rows' squaring converges slowly
    return _noisy(4096, 2 * 2.6e-3, 2 * 0.2e-3, seed=91)


def test_the_j_loops_plane_is_the_exact_planes_on_noisy_poses(noisy):
    """Batch J (the J loop: squaring and certificate) equals J from return_info=True (the full
    loop: the eigenvalue route, or the checked path) on every row both answer, to 1e-10."""
    wrist, tip, L = noisy
    _, info = flexjac.flexion_jacobian_3d(wrist, tip, L, return_info=True)
    ok = info.valid
    assert ok.mean() > 0.8  # the comparison covers most rows (the rest: flagged, e.g. twisted)
    J_fast = flexjac.flexion_jacobian_3d(wrist[ok], tip[ok], L)
    J_exact = flexjac.flexion_jacobian_3d(wrist[ok], tip[ok], L, return_info=True)[0]
    np.testing.assert_allclose(J_fast, J_exact, rtol=1e-10, atol=1e-11)


def test_the_c_apis_first_try_is_the_exact_planes_on_noisy_poses(noisy):
    """The single call (flexjac_threed_jacobian: the J loop's row first) equals the checked
    path's J (return_info=True) on noisy rows, to 1e-10."""
    wrist, tip, L = noisy
    _, info = flexjac.flexion_jacobian_3d(wrist, tip, L, return_info=True)
    rows = np.flatnonzero(info.valid)[:600]
    for k in rows:
        one = flexjac.flexion_jacobian_3d(wrist[k], tip[k], L)
        exact = flexjac.flexion_jacobian_3d(wrist[k], tip[k], L, return_info=True)[0]
        np.testing.assert_allclose(one, exact, rtol=1e-10, atol=1e-11)
