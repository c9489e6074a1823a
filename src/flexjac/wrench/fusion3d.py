"""The 6-axis wrist wrench fused with the 6-DoF tip tracker in 3-D: the tip position from both,
weighted by their first-order covariances.

The wrench predicts the tip (flexjac.estimate_from_wrench_3d); the tracker measures it.  Their
errors are independent: the tracker's covariance is sd_t^2 I (per axis), the prediction's is
first order in its inputs' noise,

    S_w = sd_pw^2 J J^T + sd_f^2 G_f G_f^T + sd_p^2 G_p G_p^T,

J = d tip / d p_wrist (the estimate's own 3x3 J), G_f = d tip / d f (world) and G_p =
d tip / d p_port by central differences of the generated inversion (one batch call).  The
fused tip is the minimum-variance combination p = p_w + K (p_t - p_w), K = S_w (S_w + S_t)^-1,
with covariance (I - K) S_w; chi2 = r^T (S_w + S_t)^-1 r, r = p_t - p_w, is chi-square with 3
degrees of freedom where both sensors and the model agree (a disagreement beyond the noise,
e.g. a tracker mounted off the tip, shows as a large chi2).  J is the wrench estimate's (the tracker adds no
information on J at first order here: this is a fusion of the tip position, not of the model
state as the planar :func:`flexjac.fuse` does).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from flexjac._runtime import validate as V
from flexjac.wrench.api import FORCE_SD_N
from flexjac.wrench.threed import estimate_from_wrench_3d

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

#: Central-difference steps: N for the force, m for the port (the estimate is smooth in both).
_STEP_FORCE_N = 1e-5
_STEP_PORT_M = 1e-7


@dataclass(frozen=True)
class SensorNoise3D:
    """Standard deviations per axis (SI): the 6-DoF poses' positions (m; the Liberty's 0.76 mm),
    the wrist force (N; the ATI Gamma's 1/160 N) and the port calibration (m; 1 mm)."""

    position_m: float = 0.76e-3
    force_n: float = FORCE_SD_N
    port_m: float = 1e-3


@dataclass(frozen=True)
class FusedTip3D:
    """The fused tip position per row (leading axis N when the inputs had one), world, SI.

    Attributes
    ----------
    tip_position : ndarray, shape (3,) or (N, 3)
        The minimum-variance combination of the wrench's prediction and the tracker, m.
    covariance : ndarray, shape (3, 3) or (N, 3, 3)
        Its first-order covariance, m^2.
    wrench_tip, wrench_covariance : ndarray
        The wrench's predicted tip (3,) and its covariance S_w (3, 3).
    chi2 : ndarray, shape () or (N,)
        r^T (S_w + S_t)^-1 r with r the tracker's tip minus the prediction: chi-square with 3
        degrees of freedom where the sensors and the model agree.
    jacobian : ndarray, shape (3, 3) or (N, 3, 3)
        The wrench estimate's J (world, port and F_p/EI held; NaN where flagged).
    valid, reason : ndarray
        The wrench estimate's flags.
    """

    tip_position: np.ndarray
    covariance: np.ndarray
    wrench_tip: np.ndarray
    wrench_covariance: np.ndarray
    chi2: np.ndarray
    jacobian: np.ndarray
    valid: np.ndarray
    reason: np.ndarray


def fuse_3d(wrist_pose: ArrayLike, wrist_wrench: ArrayLike, port_position: ArrayLike,
            tip_pose: ArrayLike, length: float, ei: float, *, frame: str = "world",
            noise: SensorNoise3D | None = None) -> FusedTip3D:
    """The tip position from the 6-axis wrist wrench and the 6-DoF tip tracker together.

    Parameters
    ----------
    wrist_pose, wrist_wrench, port_position, length, ei, frame
        As :func:`flexjac.estimate_from_wrench_3d`.
    tip_pose : array_like, shape (7,) or (N, 7)
        The tracked tip pose (its position is used), m, world.
    noise : SensorNoise3D, optional
        The sensors' standard deviations (default: SensorNoise3D()).

    Returns
    -------
    FusedTip3D

    Raises
    ------
    ValueError
        Malformed input, named by argument; a noise that is not a SensorNoise3D of finite
        standard deviations >= 0.
    """
    noise = SensorNoise3D() if noise is None else noise
    if not isinstance(noise, SensorNoise3D):
        raise ValueError(f"noise must be a SensorNoise3D, not {type(noise).__name__}")
    for name in ("position_m", "force_n", "port_m"):
        sd = V.nonnegative_scalar(getattr(noise, name), f"noise.{name}")
        if sd is None:
            raise ValueError(f"noise.{name} must be a finite number >= 0")
    est = estimate_from_wrench_3d(wrist_pose, wrist_wrench, port_position, length, ei, frame=frame)
    batched = np.ndim(est.valid) == 1
    n = len(np.atleast_1d(est.valid))
    wrist = np.broadcast_to(V.rows(wrist_pose, "wrist_pose", 7)[0], (n, 7))
    wrench = np.broadcast_to(V.rows(wrist_wrench, "wrist_wrench", 6)[0], (n, 6))
    port = np.broadcast_to(V.rows(port_position, "port_position", 3)[0], (n, 3))
    tip, bt = V.rows(tip_pose, "tip_pose", 7)
    if bt and len(tip) != n:
        raise ValueError(f"fuse_3d: tip_pose has {len(tip)} rows but the wrench has {n}")
    tip = np.broadcast_to(tip[:, :3], (n, 3))
    # G_f and G_p by central differences: 12 perturbed copies of every row in one batch call
    eye = np.eye(3)
    w_rep = np.tile(wrist, (12, 1))
    f_rep = np.tile(wrench, (12, 1))
    p_rep = np.tile(port, (12, 1))
    for k, (sign, j) in enumerate((s, j) for s in (1.0, -1.0) for j in range(3)):
        f_rep[k * n:(k + 1) * n, :3] += sign * _STEP_FORCE_N * eye[j]
        p_rep[(6 + k) * n:(7 + k) * n] += sign * _STEP_PORT_M * eye[j]
    moved = estimate_from_wrench_3d(np.ascontiguousarray(w_rep), np.ascontiguousarray(f_rep),
                                    np.ascontiguousarray(p_rep), length, ei, frame=frame)
    t = np.asarray(moved.tip_pose)[:, :3].reshape(12, n, 3)
    G_f = np.stack([(t[j] - t[3 + j]) / (2 * _STEP_FORCE_N) for j in range(3)], axis=-1)
    G_p = np.stack([(t[6 + j] - t[9 + j]) / (2 * _STEP_PORT_M) for j in range(3)], axis=-1)
    # the force noise is isotropic (sd^2 I): G_f G_f^T is the same in the sensor's frame
    J = np.atleast_3d(est.jacobian).reshape(n, 3, 3)
    S_w = (noise.position_m**2 * J @ J.transpose(0, 2, 1) + noise.force_n**2 * G_f @ G_f.transpose(0, 2, 1)
           + noise.port_m**2 * G_p @ G_p.transpose(0, 2, 1))
    S_t = noise.position_m**2 * np.eye(3)
    pred = np.atleast_2d(est.tip_pose)[:, :3]
    r = tip - pred
    S = S_w + S_t
    K = np.linalg.solve(S.transpose(0, 2, 1), S_w.transpose(0, 2, 1)).transpose(0, 2, 1)  # S_w S^-1
    fused = pred + np.einsum("nij,nj->ni", K, r)
    P = S_w - K @ S_w
    chi2 = np.einsum("ni,ni->n", r, np.linalg.solve(S, r[..., None])[..., 0])
    s = (lambda x: x) if batched else (lambda x: x[0])
    return FusedTip3D(s(fused), s(P), s(pred), s(S_w), s(chi2), est.jacobian, est.valid, est.reason)
