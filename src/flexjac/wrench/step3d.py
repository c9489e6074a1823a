"""Eq. (4) in 3-D from either measurement: the 6-DoF tip tracker (flexjac.threed) or the 6-axis
wrist force/torque sensor (flexjac.wrench.threed), as :func:`flexjac.controller_step_3d` (the 3-D
counterpart of flexjac.wrench.step's planar ``controller_step``).

With ``wrist_wrench`` J_i is the wrench estimate's 3x3 J (derive/wrench/threed.py: port and
F_p/EI held) and p_t the tip it predicts, or the measured tip where ``tip_pose`` is given; the
solve is flexjac.threed.control's (its singular test and robot Jacobian).  Orientation rows need
the orientation Jacobian W, which the wrench estimate does not derive: refused with a wrench.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from flexjac._runtime import noise as _noise
from flexjac._runtime import validate as V
from flexjac.threed import control
from flexjac.wrench import threed as wrench3d

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["controller_step_3d"]


def controller_step_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike | None,
                       target_position: ArrayLike, length: float, *,
                       target_orientation: ArrayLike | None = None, position_weight: float = 1.0,
                       orientation_weight: float = 0.1, orientation_reading: str = "exact",
                       robot_jacobian: ArrayLike | None = None,
                       wrist_wrench: ArrayLike | None = None,
                       port_position: ArrayLike | None = None, ei: float | None = None,
                       wrench_frame: str = "world",
                       noise: _noise.TrackerNoise | str | None = None) -> NDArray[np.float64]:
    """Eq. (4) with the 3x3 flexion Jacobian: the joint step from the 6-DoF poses or the wrench.

    Without ``wrist_wrench``: :func:`flexjac.threed.controller_step_3d` (the measured wrist and
    tip poses).  With it the measurement is the wrist force/torque sensor: J_i from
    :func:`flexjac.estimate_from_wrench_3d` (needs ``port_position`` and ``ei``), p_t the
    measured tip position if ``tip_pose`` is given, else the tip the wrench predicts.

    Parameters
    ----------
    wrist_pose, tip_pose, target_position, length
        As in :func:`flexjac.threed.controller_step_3d` (poses (7,) / (N, 7), m and unit
        quaternions scalar last, world); tip_pose may be None with a wrench, or a tip position
        (3,) / (N, 3).
    target_orientation, position_weight, orientation_weight, orientation_reading
        As in :func:`flexjac.threed.controller_step_3d`; tracker only (refused with a wrench).
    robot_jacobian : array_like, shape (3, k) or (N, 3, k), optional
        J_r = d p_w / d theta (default: the identity); with a wrench k = 3.
    wrist_wrench : array_like, shape (6,) or (N, 6), optional
        (fx, fy, fz, mx, my, mz), N and N m, in ``wrench_frame``: the wrench as the measurement.
    port_position : array_like, shape (3,) or (N, 3), optional
        The calibrated port, m, world (required with wrist_wrench).
    ei : float, optional
        Nominal EI, N m^2 (required with wrist_wrench).
    wrench_frame : {"world", "sensor"}, default "world"
        The wrench's frame (:func:`flexjac.estimate_from_wrench_3d`'s ``frame``).
    noise : flexjac.TrackerNoise, preset name or None
        The tracker's noise, as in :func:`flexjac.threed.controller_step_3d` (checked; the
        step does not depend on it yet).

    Returns
    -------
    ndarray, shape (k,) or (N, k)
        The joint increment dtheta; with J_r = I the wrist position increment, m, world.

    Raises
    ------
    FlexionError
        J_i cannot be formed (or the wrench estimate is flagged), or J_i J_r is singular.
    ValueError
        Malformed input, named by argument; a wrench without port_position or ei, or with a
        target_orientation; tip_pose None without a wrench.
    """
    if wrist_wrench is None:
        if tip_pose is None:
            raise ValueError("controller_step_3d: tip_pose is required unless a wrist_wrench is given")
        return control.controller_step_3d(
            wrist_pose, tip_pose, target_position, length, target_orientation=target_orientation,
            position_weight=position_weight, orientation_weight=orientation_weight,
            orientation_reading=orientation_reading, robot_jacobian=robot_jacobian, noise=noise)
    where = "controller_step_3d"
    _noise.checked(noise)
    if ei is None:
        raise ValueError(f"{where}: a wrist_wrench needs ei (N m^2): the wrench gives F_p, the "
                         "model F_p/EI")
    if target_orientation is not None:
        raise ValueError(f"{where}: target_orientation needs the orientation Jacobian W, which the "
                         "wrench estimate does not give: pass tip poses instead of a wrist_wrench")
    est = wrench3d.estimate_from_wrench_3d(wrist_pose, wrist_wrench, port_position, length, ei,
                                           frame=wrench_frame)
    wrench3d.raise_flagged(est)
    batched = np.ndim(est.valid) == 1
    J = est.jacobian if batched else est.jacobian[None]
    n = len(J)
    target, bt = V.rows(target_position, "target_position", 3)
    if (bt and len(target) != n) or (bt and not batched and n != 1):
        raise ValueError(f"{where}: target_position has {len(target)} rows but the wrench has "
                         f"{n if batched else 1}")
    tip = np.atleast_2d(est.tip_pose)[:, :3]
    if tip_pose is not None:
        arr = V.as_array(tip_pose, "tip_pose")
        width = 3 if arr.shape[-1:] == (3,) else 7
        measured, b_tip = V.rows(arr, "tip_pose", width)
        if b_tip and len(measured) != n:
            raise ValueError(f"{where}: tip_pose has {len(measured)} rows but the wrench has {n}")
        tip = np.broadcast_to(measured[:, :3], (n, 3))
    rhs = np.broadcast_to(target, (n, 3)) - tip
    step = control.joint_step_3d(J, rhs, robot_jacobian)
    return step if (batched or bt) else step[0]
