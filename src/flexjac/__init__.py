"""flexjac: model-based Jacobian correction for flexible instruments through a port.

The paper's model (a simply supported Euler-Bernoulli shaft: wrist, port, tip) derived in
SymPy, generated as C, and evaluated here through a thin compiled binding.  All functions take
one configuration or a batch with a leading axis N; SI units; one world frame.

The public names below are re-exported from the feature packages (:mod:`flexjac.planar`,
:mod:`flexjac.threed`, :mod:`flexjac.wrench`, :mod:`flexjac.effects`, :mod:`flexjac.casadi`)
when first used (PEP 562), so that ``import flexjac`` and ``flexjac --help`` load neither numpy
nor the compiled core.
"""

# ruff: noqa: F401  (the TYPE_CHECKING imports below are re-exports for type checkers only)
from __future__ import annotations

from typing import TYPE_CHECKING

from flexjac._runtime.constants import BENDING_TOL, VERSION
from flexjac._runtime.errors import (
    ArtifactError,
    BuildError,
    FlexionError,
    MissingExtraError,
    StaleBuildError,
)

if TYPE_CHECKING:  # what type checkers see; at run time each name loads on first use
    from flexjac._runtime.noise import TrackerNoise
    from flexjac.casadi import casadi_function
    from flexjac.effects.model import EffectModel, load_model
    from flexjac.planar.api import (
        estimate,
        fixed_port_jacobian,
        flexion_jacobian,
        forward,
        lever_jacobian,
        motion_error,
        paper_model,
    )
    from flexjac.planar.model import Model
    from flexjac.planar.rays import RayIntersection, port_from_rays
    from flexjac.planar.results import Estimate, FlexionInfo, ForwardResult
    from flexjac.threed.api import estimate_3d, flexion_jacobian_3d, orientation_jacobian
    from flexjac.threed.port_given import forward_3d, lever_jacobian_3d
    from flexjac.threed.results import Estimate3D, FlexionInfo3D, ForwardResult3D
    from flexjac.wrench.api import estimate_from_wrench
    from flexjac.wrench.fusion import FusedEstimate, SensorNoise, fuse
    from flexjac.wrench.results import WrenchEstimate
    from flexjac.wrench.step import controller_step
    from flexjac.wrench.step3d import controller_step_3d
    from flexjac.wrench.threed import WrenchEstimate3D, estimate_from_wrench_3d

#: Where each public name lives.
_SOURCES = {
    "flexjac.planar.api": ("paper_model", "flexion_jacobian", "estimate", "forward",
                           "fixed_port_jacobian", "lever_jacobian", "motion_error"),
    "flexjac.planar.model": ("Model",),
    "flexjac.planar.results": ("Estimate", "FlexionInfo", "ForwardResult"),
    "flexjac.planar.rays": ("RayIntersection", "port_from_rays"),
    "flexjac.effects.model": ("EffectModel", "load_model"),
    "flexjac.casadi": ("casadi_function",),
    "flexjac.wrench.api": ("estimate_from_wrench",),
    "flexjac.wrench.step": ("controller_step",),
    "flexjac.wrench.results": ("WrenchEstimate",),
    "flexjac.wrench.fusion": ("FusedEstimate", "SensorNoise", "fuse"),
    "flexjac.wrench.threed": ("WrenchEstimate3D", "estimate_from_wrench_3d"),
    "flexjac.threed.api": ("flexion_jacobian_3d", "orientation_jacobian", "estimate_3d"),
    "flexjac.threed.port_given": ("forward_3d", "lever_jacobian_3d"),
    "flexjac.threed.results": ("Estimate3D", "FlexionInfo3D", "ForwardResult3D"),
    "flexjac.wrench.step3d": ("controller_step_3d",),
    "flexjac._runtime.noise": ("TrackerNoise",),
}
_LAZY = {name: module for module, names in _SOURCES.items() for name in names}

__all__ = ["BENDING_TOL", "ArtifactError", "BuildError", "FlexionError", "MissingExtraError",
           "StaleBuildError", *sorted(n for n in _LAZY if n != "EffectModel")]
__version__ = VERSION


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'flexjac' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
