"""The one door from the 3-D reproduction to the 3-D model.

Every 3-D model evaluation of ``flexjac.reproduce.threed`` goes through these names of the
runtime API (flexjac.threed, docs/model-3d.md): ``flexion_jacobian_3d``, ``orientation_jacobian``,
``estimate_3d``, ``forward_3d``, ``lever_jacobian_3d``.  Poses (7,) / (N, 7) = x, y, z, qx, qy,
qz, qw (unit quaternion scalar last, sensor -> world, sensor +z along the shaft tangent
wrist -> tip); world frame, SI units.  Nothing of the model is computed here.
"""

from __future__ import annotations

from flexjac.threed import (
                            estimate_3d,
                            flexion_jacobian_3d,
                            forward_3d,
                            lever_jacobian_3d,
                            orientation_jacobian,
)

__all__ = ["estimate_3d", "flexion_jacobian_3d", "forward_3d", "lever_jacobian_3d",
           "orientation_jacobian"]
