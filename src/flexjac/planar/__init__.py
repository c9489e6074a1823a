"""The planar model: the paper's shaft (wrist, port, tip) in one world plane."""

from flexjac.planar.api import (
    controller_step,
    estimate,
    fixed_port_jacobian,
    forward,
    lever_jacobian,
    motion_error,
    paper_model,
)
from flexjac.planar.model import Model
from flexjac.planar.rays import RayIntersection, port_from_rays
from flexjac.planar.results import Estimate, FlexionInfo, ForwardResult

__all__ = ["Estimate", "FlexionInfo", "ForwardResult", "Model", "RayIntersection",
           "controller_step", "estimate", "fixed_port_jacobian", "flexion_jacobian", "forward",
           "lever_jacobian", "motion_error", "paper_model", "port_from_rays"]


def __getattr__(name: str):
    if name != "flexion_jacobian":  # the C entry, made on first look-up
        raise AttributeError(f"module 'flexjac.planar' has no attribute {name!r}")
    from flexjac.planar import api

    return api.flexion_jacobian
