"""The wrist force/torque sensor as the measurement, and its fusion with the pose trackers."""

from flexjac.wrench.api import (
    FORCE_SD_N,
    MODELS,
    MOMENT_SD_N_M,
    MOMENT_SIGMAS,
    backend,
    casadi_function,
    controller_step,
    estimate_from_wrench,
    flexion_jacobian_from_wrench,
    reasons,
    wrist_wrench_of,
)
from flexjac.wrench.fusion import FusedEstimate, SensorNoise, fuse
from flexjac.wrench.fusion3d import FusedTip3D, SensorNoise3D, fuse_3d
from flexjac.wrench.results import WrenchEstimate
from flexjac.wrench.threed import (
    WrenchEstimate3D,
    estimate_from_wrench_3d,
    flexion_jacobian_from_wrench_3d,
)

__all__ = ["FORCE_SD_N", "MODELS", "MOMENT_SD_N_M", "MOMENT_SIGMAS", "FusedEstimate",
           "FusedTip3D", "SensorNoise", "SensorNoise3D", "WrenchEstimate", "WrenchEstimate3D",
           "backend", "casadi_function", "controller_step", "estimate_from_wrench",
           "estimate_from_wrench_3d", "flexion_jacobian_from_wrench",
           "flexion_jacobian_from_wrench_3d", "fuse", "fuse_3d", "reasons", "wrist_wrench_of"]
