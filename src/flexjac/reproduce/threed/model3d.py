"""The one door from the 3-D reproduction to the 3-D model (issue 12 item 5).

Every 3-D model evaluation of ``flexjac.reproduce.threed`` goes through these names of the
runtime API (flexjac.threed, docs/model-3d.md): ``flexion_jacobian_3d``, ``orientation_jacobian``,
``estimate_3d``, ``forward_3d``, ``lever_jacobian_3d``.  Poses (7,) / (N, 7) = x, y, z, qx, qy,
qz, qw (unit quaternion scalar last, sensor -> world, sensor +z along the shaft tangent
wrist -> tip); world frame, SI units.  Nothing of the model is computed here.

Workaround (remove when fixed upstream): the runtime's twist (derive/threed/inversion3d.py,
``twist``: 2 atan2(r_v . t_t, r_w)) is +-2 pi when the tip quaternion is the negative of the
one it expects (q and -q are the same rotation), and the row is then refused as twisted
(path code 10).  The forward model itself returns such pairs for some bending planes (chord
along the x-y diagonal, plane rolled 45 deg).  The pose readers below therefore pass the tip
quaternion in the wrist quaternion's hemisphere (q_t . q_w >= 0): the same rotation, so the
same poses.
"""

from __future__ import annotations

import numpy as np

import flexjac
from flexjac import forward_3d, lever_jacobian_3d

__all__ = ["estimate_3d", "flexion_jacobian_3d", "forward_3d", "lever_jacobian_3d",
           "orientation_jacobian"]


def _same_hemisphere(wrist_pose, tip_pose):
    """The tip pose with its quaternion sign flipped where q_t . q_w < 0 (same rotation)."""
    w = np.asarray(wrist_pose, dtype=float)
    t = np.array(tip_pose, dtype=float)  # a copy: never change the caller's array
    if w.shape[-1:] != (7,) or t.shape[-1:] != (7,):
        return t  # malformed: the runtime says what is wrong
    flip = (w[..., 3:] * t[..., 3:]).sum(axis=-1) < 0
    t[..., 3:] = np.where(flip[..., None], -t[..., 3:], t[..., 3:])
    return t


def flexion_jacobian_3d(wrist_pose, tip_pose, length, **options):
    """flexjac.flexion_jacobian_3d (the tip quaternion in the wrist's hemisphere)."""
    return flexjac.flexion_jacobian_3d(wrist_pose, _same_hemisphere(wrist_pose, tip_pose), length,
                                       **options)


def orientation_jacobian(wrist_pose, tip_pose, length, **options):
    """flexjac.orientation_jacobian (the tip quaternion in the wrist's hemisphere)."""
    return flexjac.orientation_jacobian(wrist_pose, _same_hemisphere(wrist_pose, tip_pose), length,
                                        **options)


def estimate_3d(wrist_pose, tip_pose, length, **options):
    """flexjac.estimate_3d (the tip quaternion in the wrist's hemisphere)."""
    return flexjac.estimate_3d(wrist_pose, _same_hemisphere(wrist_pose, tip_pose), length,
                               **options)
