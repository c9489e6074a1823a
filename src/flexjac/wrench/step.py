"""The joint step of eq. (4) from either measurement: the tip tracker (the planar model) or the
wrist force/torque sensor (this feature), as :func:`flexjac.controller_step`.

``controller_step`` is made when its name is first looked up (module ``__getattr__``, PEP
562): the C entry of the paper binding, which answers the common tracker call without
entering Python, or the Python function below.
"""

from __future__ import annotations

import threading
from typing import TYPE_CHECKING

from flexjac._runtime import noise as _noise
from flexjac._runtime.constants import BENDING_TOL
from flexjac.planar import api as planar

if TYPE_CHECKING:
    from numpy import ndarray
    from numpy.typing import ArrayLike

__all__ = ["controller_step"]

_ENTRY_LOCK = threading.Lock()


def controller_step(wrist_pose: ArrayLike, tip_pose: ArrayLike | None, target_position: ArrayLike,
                    length: float, *, robot_jacobian: ArrayLike | None = None,
                    port_hint: ArrayLike | None = None, bending_tol: float = BENDING_TOL,
                    wrist_wrench: ArrayLike | None = None, port_position: ArrayLike | None = None,
                    ei: float | None = None,
                    noise: _noise.TrackerNoise | str | None = None) -> ndarray:
    """Eq. (4): the joint step (J_i J_r)^-1 (p_desired - p_t).

    With ``wrist_wrench`` the measurement is the wrist force/torque sensor instead of the tip
    tracker: J_i from :func:`estimate_from_wrench` (needs ``port_position`` and ``ei``), p_t
    the measured tip if ``tip_pose`` is given, else the tip the wrench predicts.

    Parameters
    ----------
    wrist_pose, tip_pose, target_position, length, robot_jacobian, port_hint, bending_tol
        As in :func:`flexjac.planar.controller_step` (m, rad, world frame); tip_pose may be
        None with a wrench.
    wrist_wrench : array_like, shape (3,) or (N, 3), optional
        (fx_w, fy_w, mz_w), N and N m, world: the wrench as the measurement.
    port_position : array_like, shape (2,) or (N, 2), optional
        The calibrated port, m (required with wrist_wrench).
    ei : float, optional
        Nominal EI, N m^2 (required with wrist_wrench).
    noise : flexjac.TrackerNoise or str, optional
        The tracker's noise (or a preset's name: "liberty", "aurora"), checked here.  The
        result does not depend on it yet: it is the input of the per-call convergence bound
        and the statistical straight test (docs/noise.md).

    Returns
    -------
    ndarray, shape (2,) or (N, 2)
        The joint increment; with J_r = I the wrist position increment, m.

    Raises
    ------
    FlexionError
        J_i cannot be formed (or the wrench estimate is flagged), or J_i J_r is singular.
    ValueError
        Malformed input (shapes, non-finite numbers, input that is not real numbers: text,
        complex, bool, None; length <= 0); a wrench without port_position or ei; a noise
        that is no TrackerNoise or preset name.
    """
    _noise.checked(noise)
    if wrist_wrench is not None:
        from flexjac.wrench import api as wrench

        if ei is None:
            raise ValueError("controller_step: a wrist_wrench needs ei (N m^2): the wrench gives "
                             "F_p, the model F_p/EI")
        return wrench.controller_step(wrist_pose, wrist_wrench, port_position, target_position,
                                      length, ei, robot_jacobian=robot_jacobian,
                                      tip_position=None if tip_pose is None
                                      else _tip_position(tip_pose))
    if tip_pose is None:
        raise ValueError("controller_step: tip_pose is required unless a wrist_wrench is given")
    return planar.controller_step(wrist_pose, tip_pose, target_position, length,
                                  robot_jacobian=robot_jacobian, port_hint=port_hint,
                                  bending_tol=bending_tol)


def _tip_position(tip_pose):
    """The (x, y) of a measured tip pose (3,) / (N, 3), or a position (2,) / (N, 2) as given;
    checked here, so that an error names the argument the caller passed (tip_pose)."""
    from flexjac._runtime import validate as V

    arr = V.as_array(tip_pose, "tip_pose")
    width = 2 if arr.shape[-1:] == (2,) else 3
    rows, batched = V.rows(arr, "tip_pose", width)
    return rows[:, :2] if batched else rows[0, :2]


#: The Python function behind the C entry (what the entry hands back to).
_controller_step = controller_step
if not TYPE_CHECKING:  # type checkers see the Python function, with its hints
    del controller_step  # made on first look-up (__getattr__)


def __getattr__(name: str):
    if name == "controller_step":
        return planar.c_entry_of(_controller_step, 0, __name__, _ENTRY_LOCK, globals())
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
