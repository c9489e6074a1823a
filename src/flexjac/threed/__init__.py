"""The 3-D model: bending in any plane, 6-DoF poses, J and the orientation Jacobian."""

from flexjac.threed.api import (
    PATHS,
    estimate_3d,
    flexion_jacobian_3d,
    orientation_jacobian,
    path_reason,
)
from flexjac.threed.control import controller_step_3d
from flexjac.threed.port_given import forward_3d, lever_jacobian_3d
from flexjac.threed.results import Estimate3D, FlexionInfo3D, ForwardResult3D

__all__ = ["PATHS", "Estimate3D", "FlexionInfo3D", "ForwardResult3D", "controller_step_3d",
           "estimate_3d", "flexion_jacobian_3d", "forward_3d", "lever_jacobian_3d",
           "orientation_jacobian", "path_reason"]
