"""Eq. (4) in 3-D: the wrist step from the tip's position error, optionally its orientation error.

    theta_d = theta + (J_i J_r)^-1 (p_desired - p_t)                                    (4)

with the 3x3 flexion Jacobian J_i = d p_tip / d p_wrist of the 6-DoF poses
(:func:`flexjac.flexion_jacobian_3d`, docs/model-3d.md section 4).  With orientation rows the
step is the least-squares solution of the stacked 6-row system

    [w_p J_i; w_o W] J_r dtheta = [w_p (p_desired - p_t); w_o rotvec(R_desired R_t^T)]

with W the orientation Jacobian (:func:`flexjac.orientation_jacobian`: the tip frame's angular
velocity, world, per unit wrist velocity).  Three wrist translations cannot set six tip
coordinates, so the weights w_p (1/m) and w_o (1/rad) say how metres trade against radians.
World frame, SI units; poses (7,) / (N, 7) = x, y, z, qx, qy, qz, qw (unit quaternion scalar
last, sensor -> world, sensor +z along the shaft tangent from the wrist to the tip).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from flexjac._runtime import noise as _noise
from flexjac._runtime import quaternion as Q
from flexjac._runtime import validate as V
from flexjac._runtime.errors import FlexionError
from flexjac.threed import inputs as I


def _singular_rel() -> float:
    """sigma_min / sigma_max of J_i J_r (or of the weighted stack) at or below which eq. (4) has
    no step: the planar pipeline's STEP_SINGULAR_REL (derive/planar/decisions.py; its |det| / ||J||_F^2
    is ~ sigma_min / sigma_max for 2x2), read from the paper model's generated decisions."""
    from flexjac.planar.api import paper_model

    return float(paper_model().decide.STEP_SINGULAR_REL)


def _model():
    """The 3-D Jacobians of the runtime (flexjac.threed, generated from derive/threed)."""
    from flexjac.threed import api

    return api.flexion_jacobian_3d, api.orientation_jacobian


def _model_decide():
    from flexjac.threed import api

    return api._decide()


def _common_rows(named: dict[str, np.ndarray], n: int | None = None) -> int:
    """The common row count N (the largest, unless given); a single row broadcasts to it.  Rows
    that differ otherwise are refused in the planar controller's words (_validate.same_rows)."""
    if n is None:  # an empty batch makes the count 0 (a single row broadcasts to none)
        counts = [len(a) for a in named.values()]
        n = 0 if 0 in counts else max(counts)
    longest = next(k for k, a in named.items() if len(a) == n)
    for name, arr in named.items():
        if len(arr) not in (1, n):
            raise ValueError(f"{name} has {len(arr)} rows but {longest} has {n}")
    return n


def controller_step_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike, target_position: ArrayLike,
                       length: float, *, target_orientation: ArrayLike | None = None,
                       position_weight: float = 1.0, orientation_weight: float = 0.1,
                       orientation_reading: str = "exact",
                       robot_jacobian: ArrayLike | None = None,
                       noise: _noise.TrackerNoise | str | None = None) -> NDArray[np.float64]:
    """Eq. (4) with the 3x3 flexion Jacobian: the joint step from the measured 6-DoF poses.

    Parameters
    ----------
    wrist_pose, tip_pose : array_like, shape (7,) or (N, 7)
        Measured poses: position (m) and unit quaternion (x, y, z, w), sensor -> world.
    target_position : array_like, shape (3,) or (N, 3)
        p_desired, m, world frame.
    length : float
        Shaft length L, m (> 0).
    target_orientation : array_like, shape (4,) or (N, 4), optional
        The desired tip frame (unit quaternion, scalar last, sensor -> world).  Given, the
        three orientation rows [w_o W] are stacked under [w_p J_i] and the step is their
        least-squares (minimum-norm) solution; the error is rotvec(R_desired R_t^T), rad, world.
    position_weight, orientation_weight : float
        w_p (1/m) and w_o (1/rad), > 0 (used only with target_orientation).  Default 1 and 0.1:
        1 mrad of tip orientation error counts as 0.1 mm.
    orientation_reading : {"exact", "registration"}
        W of :func:`flexjac.orientation_jacobian`: the exact one, or the paper's
        registration-only reading.
    robot_jacobian : array_like, shape (3, k) or (N, 3, k), optional
        J_r = d p_w / d theta (default: the identity, a Cartesian wrist, k = 3).  Without
        orientation rows J_i J_r must be square (k = 3).
    noise : flexjac.TrackerNoise or str, optional
        The tracker's noise (or a preset's name: "liberty", "aurora"), checked here.  The
        result does not depend on it yet: it is the input of the per-call convergence bound
        and the statistical straight test (docs/noise.md).

    Returns
    -------
    ndarray, shape (k,) or (N, k)
        The joint increment dtheta; with J_r = I the wrist position increment, m, world.

    Raises
    ------
    FlexionError
        J_i (or W) cannot be formed from the poses, or the system is singular (eq. (4) has no
        step): sigma_min <= STEP_SINGULAR_REL sigma_max.
    ValueError
        Malformed input, named by argument (row and column for the arrays, as in the planar
        :func:`flexjac.controller_step`): input that is not real numbers, shapes, non-finite
        numbers, a non-unit target quaternion, length <= 0, weights <= 0, robot_jacobian of
        the wrong shape, a noise that is no TrackerNoise or preset name.
    """
    _noise.checked(noise)
    wrist, batched = V.rows(wrist_pose, "wrist_pose", 7)
    tip, batched_t = V.rows(tip_pose, "tip_pose", 7)
    target, batched_g = V.rows(target_position, "target_position", 3)
    given = {"wrist_pose": wrist, "tip_pose": tip, "target_position": target}
    n = _common_rows(given)
    wrist, tip, target = (np.broadcast_to(a, (n, a.shape[1])) for a in (wrist, tip, target))
    batched = batched or batched_t or batched_g
    length = I.positive_scalar(length, "length")
    # checked whether or not target_orientation reads them: a wrong argument is wrong either way
    weights = {"position_weight": I.positive_number(position_weight, "position_weight", "1/m"),
               "orientation_weight": I.positive_number(orientation_weight, "orientation_weight",
                                                       "1/rad")}
    if orientation_reading not in ("exact", "registration"):
        raise ValueError("orientation_reading must be 'exact' or 'registration', not "
                         f"{orientation_reading!r}")
    jac, orient = _model()
    # one configuration as (7,) poses: the runtime's single-call path in C, not a batch of one
    w_in, t_in = (wrist[0], tip[0]) if n == 1 else (wrist, tip)
    J = np.asarray(jac(w_in, t_in, length)).reshape(n, 3, 3)
    A, rhs = J, target - tip[:, :3]
    if target_orientation is not None:
        q_d, batched_q = V.rows(target_orientation, "target_orientation", 4)
        # the poses' tolerance (renormalized within it), from the generated decisions
        tol = float(_model_decide().QUATERNION_NORM_TOL)
        norm = np.linalg.norm(q_d, axis=1)
        bad = ~(np.abs(norm - 1) <= tol)
        if bad.any():
            raise ValueError(f"target_orientation: row {int(np.argmax(bad))} is not a unit "
                             f"quaternion (norm 1 within {tol!r})")
        q_d = q_d / norm[:, None]
        _common_rows({**given, "target_orientation": q_d}, n)
        batched = batched or batched_q
        W = np.asarray(orient(w_in, t_in, length, reading=orientation_reading)).reshape(n, 3, 3)
        rot_err = Q.to_rotvec(Q.multiply(np.broadcast_to(q_d, (n, 4)), Q.inverse(tip[:, 3:])))
        w_p, w_o = weights["position_weight"], weights["orientation_weight"]
        A = np.concatenate([w_p * J, w_o * W], axis=1)
        rhs = np.concatenate([w_p * rhs, w_o * rot_err], axis=1)
    # J and W are finite here: both raise FlexionError for every row without a Jacobian
    step = joint_step_3d(A, rhs, robot_jacobian, square=target_orientation is None)
    return step if batched else step[0]


def joint_step_3d(A: np.ndarray, rhs: np.ndarray, robot_jacobian: ArrayLike | None,
                  square: bool = True) -> np.ndarray:
    """Eq. (4)'s solve: (A J_r)^-1 rhs, or its least-squares solution for stacked rows, (N, k).

    A (N, m, 3): J_i (m = 3) or the weighted stack [w_p J_i; w_o W] (m = 6), finite, world;
    rhs (N, m); robot_jacobian None (J_r = I), (3, k) or (N, 3, k).  ``square``: A J_r must be
    square (k = 3, no orientation rows).  The one solve of :func:`controller_step_3d` and of
    the wrench's (flexjac.wrench.step3d).  Raises ValueError for a malformed robot_jacobian,
    FlexionError where sigma_min <= STEP_SINGULAR_REL sigma_max.
    """
    n = len(A)
    if robot_jacobian is not None:
        jr = V.as_array(robot_jacobian, "robot_jacobian")
        if jr.ndim not in (2, 3) or jr.shape[-2] != 3 or (jr.ndim == 3 and len(jr) != n) \
                or not np.isfinite(jr).all():
            raise ValueError(f"robot_jacobian: expected finite values of shape (3, k) or "
                             f"(N, 3, k) with N = {n}, got shape {jr.shape}")
        A = A @ jr
    if square and A.shape[2] != 3:
        raise ValueError(f"robot_jacobian: without orientation rows J_i J_r must be square "
                         f"(k = 3), got k = {A.shape[2]}")
    u, s, vt = np.linalg.svd(A, full_matrices=False)  # one factorisation: the test and the solve
    singular = ~(s[:, -1] > _singular_rel() * s[:, 0])
    if singular.any():
        raise FlexionError(f"configuration {int(np.argmax(singular))}: J_i J_r is singular: "
                           "eq. (4) has no step")
    # eq. (4): A^-1 rhs, or its least-squares solution with orientation rows
    return np.einsum("nji,nj->ni", vt, np.einsum("nji,nj->ni", u, rhs) / s)
