"""The rigid lever controller's port estimate: the intersection of shaft rays.

Section IV.A: "Without direct measurement, the port position, p_p, is
estimated over successive controller cycles.  The port position is chosen as
the intersection point of rays drawn along the instrument shaft as measured
by wrist sensors."  Each cycle contributes one line: it passes through the
measured wrist position p_i (m, world frame) along the measured shaft angle
theta_i (rad, world frame, the wrist tangent).  With more than two lines, or
noisy ones, there is no common point; the estimate is the point that
minimises the sum of squared perpendicular distances to the lines,

    p_hat = argmin_p sum_i |(I - u_i u_i^T)(p - p_i)|^2,   u_i = (cos theta_i, sin theta_i),

i.e. the solution of the 2x2 normal equations A p = b with
A = sum_i (I - u_i u_i^T) and b = sum_i (I - u_i u_i^T) p_i.

Degenerate geometry is *not* an exception: with fewer than ``min_rays`` rays,
or rays parallel within ``parallel_tol``, the result has ``valid`` false, a
NaN ``port_position`` and a ``reason`` (a controller accumulating rays cycle
by cycle meets these cases routinely at start-up).  Malformed input (wrong
shapes, non-finite numbers, a bad tolerance) raises ValueError.

numpy only: this module is part of the runtime.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike  # numpy is imported here anyway

from flexjac._runtime import validate as V

#: Default smallest angular spread of the rays (rad) below which they count as parallel.
PARALLEL_TOL = 1e-6


@dataclass(frozen=True)
class RayIntersection:
    """Least-squares intersection of shaft rays.

    port_position: (2,) estimated port, m, world frame (NaN where not valid).
    residual_rms: RMS perpendicular distance of the estimate from the rays, m
        (NaN where not valid); 0 when the rays meet in one point.
    angular_spread: 2 arcsin(sqrt(lambda_min)) of the normalised normal matrix
        A/n, rad; for two rays it is their angle (folded into [0, pi/2]), and
        it is 0 for parallel rays.  The estimate's sensitivity to ray noise
        grows like 1/angular_spread.
    condition_number: lambda_max / lambda_min of A (inf for parallel rays).
    n_rays: number of rays used.
    valid: the rays determine a point (enough rays, spread above tolerance).
    reason: why not ("" where valid).
    """

    port_position: np.ndarray
    residual_rms: float
    angular_spread: float
    condition_number: float
    n_rays: int
    valid: bool
    reason: str


def port_from_rays(points: ArrayLike, angles: ArrayLike, *, min_rays: int = 2,
                   parallel_tol: float = PARALLEL_TOL) -> RayIntersection:
    """Least-squares intersection of the lines through ``points`` along ``angles``.

    Parameters
    ----------
    points : array_like, shape (N, 2)
        Points on the rays (the measured wrist positions), m, world frame.
    angles : array_like, shape (N,)
        Ray directions (the measured shaft angles at the wrist), rad, world frame; a line,
        so theta and theta + pi are the same ray.
    min_rays : int, default 2
        Fewest rays accepted (>= 2).
    parallel_tol : float, default PARALLEL_TOL
        Smallest angular spread (rad, see :class:`RayIntersection`) accepted; below it the
        rays are parallel and the point is undetermined.

    Returns
    -------
    RayIntersection
        Degenerate geometry (too few rays, parallel rays) gives ``valid=False`` and a
        ``reason``, never an exception.

    Raises
    ------
    ValueError
        Malformed input: shapes, non-finite values, input that is not real numbers (text,
        bool, complex, datetime), min_rays not an integer >= 2, a tolerance that is not a
        finite number >= 0; each names the argument.
    """
    # real numbers only (text, bools, complex values, datetimes refused by name, never cast)
    pts = V.as_array(points, "points")
    ang = V.as_array(angles, "angles")
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"points: expected shape (N, 2), got {pts.shape}")
    if ang.shape != (len(pts),):
        raise ValueError(f"angles: expected shape ({len(pts)},) to match points, got {ang.shape}")
    for arr, name in ((pts, "points"), (ang, "angles")):
        if not np.isfinite(arr).all():
            raise ValueError(f"{name} must be finite: non-finite value at row "
                             f"{int(np.argmax(~np.isfinite(arr.reshape(len(arr), -1)).all(axis=1)))}")
    min_rays = V.integer(min_rays, "min_rays", 2)
    if not (V.is_real_number(parallel_tol) and np.isfinite(float(parallel_tol))
            and float(parallel_tol) >= 0):
        raise ValueError(f"parallel_tol must be a finite angle >= 0 (rad), got {parallel_tol!r}")
    parallel_tol = float(parallel_tol)
    n = len(pts)
    nan2 = np.full(2, np.nan)
    if n < min_rays:
        return RayIntersection(nan2, np.nan, np.nan, np.nan, n, False,
                               f"too few rays: {n} < min_rays = {int(min_rays)}")
    u = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    proj = np.eye(2)[None] - u[:, :, None] * u[:, None, :]  # I - u u^T per ray
    A = proj.sum(axis=0)
    b = np.einsum("nij,nj->i", proj, pts)
    lam = np.linalg.eigvalsh(A / n)  # ascending; trace(A/n) = 1
    lam_min = float(np.clip(lam[0], 0.0, 0.5))
    spread = 2.0 * float(np.arcsin(np.sqrt(lam_min)))
    cond = float(lam[1] / lam_min) if lam_min > 0 else np.inf
    if not spread > parallel_tol:
        return RayIntersection(nan2, np.nan, spread, cond, n, False,
                               f"rays parallel within tolerance: angular spread {spread:.3g} rad "
                               f"<= parallel_tol = {parallel_tol:.3g} rad")
    port = np.linalg.solve(A, b)
    perp = np.einsum("nij,nj->ni", proj, port[None] - pts)
    rms = float(np.sqrt((perp**2).sum(axis=1).mean()))
    return RayIntersection(port, rms, spread, cond, n, True, "")
