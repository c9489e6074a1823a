"""flexjac: model-based Jacobian correction for flexible instruments through a port.

The paper's model (a simply supported Euler-Bernoulli shaft: wrist, port,
tip) derived in SymPy, generated as C, and evaluated here through a thin
compiled binding.  All functions take one configuration or a batch with a
leading axis N; SI units; one planar world frame.  See :mod:`flexjac.model`.
"""

from __future__ import annotations

import threading as _threading

from flexjac._batch_build import MIN_ROWS as _BATCH_MIN_ROWS
from flexjac._errors import ArtifactError, BuildError, FlexionError, MissingExtraError, StaleBuildError
from flexjac._results import Estimate, FlexionInfo, ForwardResult
from flexjac.model import BENDING_TOL, Model
from flexjac.rays import RayIntersection, port_from_rays

__all__ = [
    "BENDING_TOL", "ArtifactError", "BuildError", "Estimate", "FlexionError", "FlexionInfo",
    "ForwardResult", "MissingExtraError", "Model", "StaleBuildError", "casadi_function",
    "controller_step", "estimate",
    "fixed_port_jacobian", "flexion_jacobian", "forward", "lever_jacobian", "load_model",
    "motion_error", "paper_model", "port_from_rays", "RayIntersection",
]
__version__ = "0.1.0"

_PAPER = None
_PAPER_LOCK = _threading.Lock()


def paper_model() -> Model:
    """The paper's model (the artifact shipped with the package), loaded on first use."""
    global _PAPER
    if _PAPER is None:
        with _PAPER_LOCK:
            if _PAPER is None:
                _PAPER = Model()
    return _PAPER


def load_model(path, *, backend: str | None = None):
    """The model of a model.toml that `flexjac diagnose` wrote (or of the generated/ folder
    `make regenerate MODEL=...` wrote beside it).  Evaluates at once through the shipped
    catalogue of effects; uses the specialized artifact when it was generated from this very
    model.toml.  Returns an EffectModel (the Model API plus ``predict``)."""
    from flexjac import effects_model

    return effects_model.load(path, backend=backend)


def casadi_function(name: str, model=None, *, bending_tol: float = BENDING_TOL):
    """A casadi.Function of ``model`` (default: the paper's) with named inputs and outputs
    (J as 2x2, the estimate by field, a status); see flexjac.casadi_api.casadi_function.
    Needs the casadi extra; imported on first use."""
    from flexjac import casadi_api

    return casadi_api.casadi_function(name, model, bending_tol=bending_tol)


def flexion_jacobian(wrist_pose, tip_pose, length, *, port_hint=None, return_info: bool = False,
                     bending_tol: float = BENDING_TOL):
    """J_i from the endpoint poses (the paper's pipeline); see Model.flexion_jacobian."""
    model = _PAPER or paper_model()
    fast = model._fast
    if fast is not None and not return_info:
        # the C binding answers a single call or a small batch itself, and hands a large
        # batch back (NotImplemented) for the SIMD loop
        J = fast(wrist_pose, tip_pose, length, port_hint, bending_tol, None, None, _BATCH_MIN_ROWS)
        if J is not NotImplemented:
            return J
    return model.flexion_jacobian(wrist_pose, tip_pose, length, port_hint=port_hint,
                                  return_info=return_info, bending_tol=bending_tol)


def controller_step(wrist_pose, tip_pose, target_position, length, *, robot_jacobian=None,
                    port_hint=None, bending_tol=BENDING_TOL):
    """Eq. (4): the joint step (J_i J_r)^-1 (p_desired - p_t); see Model.controller_step."""
    model = _PAPER or paper_model()
    fast = model._fast_step
    if fast is not None:
        return fast(wrist_pose, tip_pose, length, target_position, port_hint, bending_tol,
                    robot_jacobian)
    return model.controller_step(wrist_pose, tip_pose, target_position, length,
                                 robot_jacobian=robot_jacobian, port_hint=port_hint,
                                 bending_tol=bending_tol)


def estimate(wrist_pose, tip_pose, length, *, bending_tol=BENDING_TOL) -> Estimate:
    """Model parameters from the endpoint poses; see Model.estimate."""
    return paper_model().estimate(wrist_pose, tip_pose, length, bending_tol=bending_tol)


def forward(wrist_position, port_position, length, *, port_force_over_ei=None,
            tip_force_over_ei=None, allow_invalid=False) -> ForwardResult:
    """Tip pose for a fixed port and force, eq. (18); see Model.forward."""
    return paper_model().forward(wrist_position, port_position, length,
                                 port_force_over_ei=port_force_over_ei,
                                 tip_force_over_ei=tip_force_over_ei, allow_invalid=allow_invalid)


def fixed_port_jacobian(wrist_position, port_position, port_arc_length, length, *,
                        port_force_over_ei=None, tip_force_over_ei=None):
    """J_i with the port and a force held fixed; see Model.fixed_port_jacobian."""
    return paper_model().fixed_port_jacobian(wrist_position, port_position, port_arc_length,
                                             length, port_force_over_ei=port_force_over_ei,
                                             tip_force_over_ei=tip_force_over_ei)


def lever_jacobian(wrist_position, port_position, length):
    """Rigid-lever Jacobian about the port, eq. (17); see Model.lever_jacobian."""
    return paper_model().lever_jacobian(wrist_position, port_position, length)


def motion_error(j_true, j_est):
    """||I - J Jhat^-1||_2, eqs. (15)-(16); see Model.motion_error."""
    return paper_model().motion_error(j_true, j_est)
