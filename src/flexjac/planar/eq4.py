"""Eq. (4), the joint step, from a flexion Jacobian: one solve for every interface that has
J_i (the pose pipeline of :class:`flexjac.Model`, the wrench inversion of flexjac.wrench)."""

from __future__ import annotations

import numpy as np

from flexjac._runtime import validate as V
from flexjac._runtime.errors import FlexionError


def joint_step(J: np.ndarray, error: np.ndarray, robot_jacobian, singular_rel: float) -> np.ndarray:
    """(J_i J_r)^-1 (p_desired - p_t), (N, 2), eq. (4).

    J (N, 2, 2) the flexion Jacobians; error (N, 2) p_desired - p_t, m; robot_jacobian None
    (J_r = I), (2, 2) or (N, 2, 2); singular_rel: |det| <= this times ||J_i J_r||_F^2 has no
    step (derive/planar/decisions.py STEP_SINGULAR_REL, read from the artifact's decide.py).
    Raises ValueError for a malformed robot_jacobian, FlexionError for a singular J_i J_r.
    """
    n = len(J)
    if robot_jacobian is not None:
        jr = V.as_array(robot_jacobian, "robot_jacobian")
        if jr.shape not in ((2, 2), (n, 2, 2)) or not np.isfinite(jr).all():
            raise ValueError(f"robot_jacobian: expected finite values of shape (2, 2) or (N, 2, 2) "
                             f"with N = {n}, got shape {jr.shape}")
        J = J @ jr
    det = np.linalg.det(J)
    singular = ~(np.abs(det) > singular_rel * (J**2).sum(axis=(1, 2)))
    if singular.any():
        raise FlexionError(f"configuration {int(np.argmax(singular))}: J_i J_r is singular: "
                           "eq. (4) has no step")
    return np.linalg.solve(J, error[..., None])[..., 0]  # eq. (4)
