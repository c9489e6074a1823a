"""flexjac: model-based Jacobian correction for flexible instruments through a port.

The paper's model (a simply supported Euler-Bernoulli shaft: wrist, port,
tip) derived in SymPy, generated as C, and evaluated here through a thin
compiled binding.  All functions take one configuration or a batch with a
leading axis N; SI units; one planar world frame.  See :mod:`flexjac.model`.
"""

from __future__ import annotations

import threading as _threading
from typing import TYPE_CHECKING as _TYPE_CHECKING

from flexjac._constants import BATCH_MIN_ROWS as _BATCH_MIN_ROWS
from flexjac._constants import BENDING_TOL
from flexjac._constants import ONE_THREAD as _ONE_THREAD
from flexjac._errors import ArtifactError, BuildError, FlexionError, MissingExtraError, StaleBuildError

if _TYPE_CHECKING:  # annotations only (strings at run time: nothing imported for them)
    from os import PathLike

    import casadi
    from numpy import ndarray
    from numpy.typing import ArrayLike

    from flexjac._results import Estimate, FlexionInfo, ForwardResult
    from flexjac.effects_model import EffectModel
    from flexjac.model import Model

#: Imported on first use (module __getattr__, PEP 562): numpy and the compiled core load
#: when a function is called, not when the CLI builds its parser.
_LAZY = {"Estimate": "flexjac._results", "FlexionInfo": "flexjac._results",
         "ForwardResult": "flexjac._results", "Model": "flexjac.model",
         "RayIntersection": "flexjac.rays", "port_from_rays": "flexjac.rays",
         "WrenchEstimate": "flexjac.wrench", "FusedEstimate": "flexjac.fusion",
         "SensorNoise": "flexjac.fusion", "fuse": "flexjac.fusion",
         "estimate_from_wrench": "flexjac.wrench", "controller_step_3d": "flexjac.control3d",
         **{name: "flexjac.threed" for name in (
             "flexion_jacobian_3d", "orientation_jacobian", "estimate_3d", "forward_3d",
             "lever_jacobian_3d", "Estimate3D", "FlexionInfo3D", "ForwardResult3D")}}


def __getattr__(name: str):
    if name in ("flexion_jacobian", "controller_step"):
        return _c_entry(name)
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'flexjac' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value

__all__ = [
    "BENDING_TOL", "ArtifactError", "BuildError", "Estimate", "FlexionError", "FlexionInfo",
    "ForwardResult", "MissingExtraError", "Model", "StaleBuildError", "casadi_function",
    "controller_step", "estimate",
    "fixed_port_jacobian", "flexion_jacobian", "forward", "lever_jacobian", "load_model",
    "motion_error", "paper_model", "port_from_rays", "RayIntersection",
    "estimate_from_wrench", "fuse", "FusedEstimate", "SensorNoise", "WrenchEstimate",
    "flexion_jacobian_3d", "orientation_jacobian", "estimate_3d", "forward_3d",
    "lever_jacobian_3d", "Estimate3D", "FlexionInfo3D", "ForwardResult3D", "controller_step_3d",
]
__version__ = "0.1.0"

_PAPER = None
_PAPER_LOCK = _threading.Lock()
_ENTRY_LOCK = _threading.Lock()


def paper_model() -> Model:
    """The paper's model (the artifact shipped with the package), loaded on first use.

    Returns
    -------
    Model
        The same object on every call (thread-safe).

    Raises
    ------
    ArtifactError
        The shipped artifact is missing a file or does not match its manifest.
    """
    global _PAPER
    if _PAPER is None:
        with _PAPER_LOCK:
            if _PAPER is None:
                from flexjac.model import Model

                _PAPER = Model()
    return _PAPER


def load_model(path: str | PathLike, *, backend: str | None = None) -> EffectModel:
    """The model of a model.toml that `flexjac diagnose` wrote.

    Evaluates at once through the shipped catalogue of effects; uses the specialized
    artifact when it was generated from this very model.toml.

    Parameters
    ----------
    path : path-like
        The model.toml, or the generated/ folder `make regenerate MODEL=...` wrote beside it.
    backend : {"compiled", "casadi"}, optional
        As for :class:`Model`.

    Returns
    -------
    EffectModel
        The :class:`Model` API plus ``predict``, with the named effects included.

    Raises
    ------
    ValueError
        A model.toml that is malformed or names an unknown effect.
    OSError
        The file cannot be read.
    ArtifactError
        A generated folder that does not match its manifest.
    """
    from flexjac import effects_model

    return effects_model.load(path, backend=backend)


def casadi_function(name: str, model: Model | None = None, *,
                    bending_tol: float = BENDING_TOL) -> casadi.Function:
    """A casadi.Function of a model with named inputs and outputs (needs the casadi extra).

    Parameters
    ----------
    name : str
        The function ("flexion_jacobian", "estimate", "lever_jacobian", "forward_port_force",
        ...; ``flexjac.casadi_api.names(model)`` lists them).
    model : Model or EffectModel, optional
        Default: the paper's model.  An effect model's parameters are bound as constants.
    bending_tol : float, default BENDING_TOL
        The straight-shaft tolerance of the status output.

    Returns
    -------
    casadi.Function
        SX function: J as 2x2 (J[i, j] = d tip_i / d wrist_j), the estimate by field,
        and ``status`` (the path codes of FlexionInfo.path_code).

    Raises
    ------
    KeyError
        An unknown name (the message lists the known ones).
    MissingExtraError
        CasADi is not installed: pip install 'flexjac[casadi]'.
    """
    from flexjac import casadi_api

    return casadi_api.casadi_function(name, model, bending_tol=bending_tol)


def flexion_jacobian(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                     port_hint: ArrayLike | None = None, return_info: bool = False,
                     bending_tol: float = BENDING_TOL, workers: int = _ONE_THREAD,
                     out: ndarray | None = None) -> ndarray | tuple[ndarray, FlexionInfo]:
    """J_i = d p_t / d p_w from the endpoint poses (the paper's pipeline).

    Parameters
    ----------
    wrist_pose, tip_pose : array_like, shape (3,) or (N, 3)
        (x, y, theta), m and rad, world frame.
    length : float
        Shaft length L, m (> 0).
    port_hint : array_like, shape (2,) or (N, 2), optional
        Port position, m, world, used where the poses cannot locate the port (a straight
        shaft, a port estimate outside (0, L)): there J is the lever Jacobian about it.
    return_info : bool, default False
        Also return a :class:`FlexionInfo`; unresolvable rows are NaN and flagged there.
    bending_tol : float, default BENDING_TOL
        |slope difference| at or below which the shaft counts as straight.
    workers : int, default 1
        Threads for a batch (as scipy's ``workers``: -1 every CPU).  The rows are split into
        contiguous ranges, at least 8192 rows each (fewer rows, fewer threads); every row's
        result is the same whatever the count.  A single configuration ignores it.
    out : ndarray, shape (2, 2) or (N, 2, 2), optional
        A writeable C-contiguous float64 array to receive J (numpy's ``out``), returned in its
        place; a large batch is written into it directly (no new array), other calls copy J
        in.  It may not share memory with an input; after an error its contents are
        unspecified.

    Returns
    -------
    J : ndarray, shape (2, 2) or (N, 2, 2)
        J[i, j] = d tip_i / d wrist_j (``out`` itself when given).
    info : FlexionInfo
        Only with ``return_info=True``.

    Raises
    ------
    FlexionError
        A configuration neither the poses nor port_hint resolve (without return_info).
    ValueError
        Malformed input (shapes, non-finite numbers, input that is not real numbers: text,
        complex, bool, None; length <= 0, negative bending_tol), a workers that is no thread
        count, an out of the wrong kind or sharing memory with an input.

    See Also
    --------
    Model.flexion_jacobian : the same for any model.
    """
    model = _PAPER or paper_model()
    fast = model._fast
    # workers and out (any but the defaults) are the model's to check and honour
    if fast is not None and out is None and workers is _ONE_THREAD:
        # the C binding answers a single call or a small batch itself, and hands a large
        # batch back (NotImplemented) for the SIMD loop
        if not return_info:
            J = fast(wrist_pose, tip_pose, length, port_hint, bending_tol, None, None, _BATCH_MIN_ROWS)
            if J is not NotImplemented:
                return J
        else:
            r = fast(wrist_pose, tip_pose, length, port_hint, bending_tol, True, None, _BATCH_MIN_ROWS)
            if r is not NotImplemented:
                return model._with_info(r, length, bending_tol)
    return model.flexion_jacobian(wrist_pose, tip_pose, length, port_hint=port_hint,
                                  return_info=return_info, bending_tol=bending_tol,
                                  workers=workers, out=out)


_flexion_jacobian = flexion_jacobian
if not _TYPE_CHECKING:  # type checkers see the Python function, with its hints
    del flexion_jacobian  # flexjac.flexion_jacobian is made on first look-up (__getattr__)


def _c_entry(name: str):
    """flexjac.flexion_jacobian or flexjac.controller_step, made when the name is first looked
    up: the C entry of the paper model's binding (flexjac._entry: the common call without
    entering the Python function; bench rows 1 and 9), or the Python function where the model
    has no compiled pipeline or does not load (its call then raises what loading raised)."""
    impl = {"flexion_jacobian": _flexion_jacobian, "controller_step": _controller_step}[name]
    try:
        model = paper_model()
    except (ArtifactError, BuildError, StaleBuildError, MissingExtraError):
        return impl
    with _ENTRY_LOCK:  # one entry, whichever thread looks the name up first
        entry = globals().get(name)
        if entry is None:
            public = model.backend.public_entry if model._fast is not None else None
            entry = impl
            if public is not None:
                from flexjac._entry import c_entry

                if name == "flexion_jacobian":  # return_info's FlexionInfo is made in C
                    layout = model.backend.layout(model._info_type)
                    entry = c_entry(public, impl, _BATCH_MIN_ROWS, __name__,
                                    extra=(layout, model._estimate_from, model._paths))
                elif model._fast_step is not None:
                    entry = c_entry(public, impl, 0, __name__)  # block 0: controller_step
            globals()[name] = entry
    return entry


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


def controller_step(wrist_pose: ArrayLike, tip_pose: ArrayLike | None, target_position: ArrayLike,
                    length: float, *, robot_jacobian: ArrayLike | None = None,
                    port_hint: ArrayLike | None = None, bending_tol: float = BENDING_TOL,
                    wrist_wrench: ArrayLike | None = None, port_position: ArrayLike | None = None,
                    ei: float | None = None) -> ndarray:
    """Eq. (4): the joint step (J_i J_r)^-1 (p_desired - p_t).

    With ``wrist_wrench`` the measurement is the wrist force/torque sensor instead of the tip
    tracker: J_i from :func:`estimate_from_wrench` (needs ``port_position`` and ``ei``), p_t
    the measured tip if ``tip_pose`` is given, else the tip the wrench predicts.

    Parameters
    ----------
    wrist_pose, tip_pose : array_like, shape (3,) or (N, 3)
        Measured (x, y, theta), m and rad, world frame (tip_pose may be None with a wrench).
    target_position : array_like, shape (2,) or (N, 2)
        p_desired, m, world frame.
    length : float
        Shaft length L, m (> 0).
    robot_jacobian : array_like, shape (2, 2) or (N, 2, 2), optional
        J_r = d p_w / d theta (default: the identity, a Cartesian wrist).
    port_hint : array_like, shape (2,) or (N, 2), optional
        As in :func:`flexion_jacobian`.
    bending_tol : float, default BENDING_TOL
        As in :func:`flexion_jacobian`.
    wrist_wrench : array_like, shape (3,) or (N, 3), optional
        (fx_w, fy_w, mz_w), N and N m, world: the wrench as the measurement.
    port_position : array_like, shape (2,) or (N, 2), optional
        The calibrated port, m (required with wrist_wrench).
    ei : float, optional
        Nominal EI, N m^2 (required with wrist_wrench).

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
        complex, bool, None; length <= 0); a wrench without port_position or ei.
    """
    if wrist_wrench is not None:
        from flexjac import wrench

        if ei is None:
            raise ValueError("controller_step: a wrist_wrench needs ei (N m^2): the wrench gives "
                             "F_p, the model F_p/EI")
        return wrench.controller_step(wrist_pose, wrist_wrench, port_position, target_position,
                                      length, ei, robot_jacobian=robot_jacobian,
                                      tip_position=None if tip_pose is None
                                      else _tip_position(tip_pose))
    if tip_pose is None:
        raise ValueError("controller_step: tip_pose is required unless a wrist_wrench is given")
    model = _PAPER or paper_model()
    fast = model._fast_step
    if fast is not None:
        return fast(wrist_pose, tip_pose, length, target_position, port_hint, bending_tol,
                    robot_jacobian)
    return model.controller_step(wrist_pose, tip_pose, target_position, length,
                                 robot_jacobian=robot_jacobian, port_hint=port_hint,
                                 bending_tol=bending_tol)


_controller_step = controller_step
if not _TYPE_CHECKING:
    del controller_step  # flexjac.controller_step is made on first look-up (__getattr__)


def _tip_position(tip_pose):
    """The (x, y) of a measured tip pose (3,) / (N, 3), or a position as given."""
    import numpy as np

    arr = np.asarray(tip_pose, dtype=float)
    return arr[..., :2] if arr.shape[-1:] == (3,) else arr


def estimate(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
             bending_tol: float = BENDING_TOL) -> Estimate:
    """Model parameters from the endpoint poses, eqs. (8)-(14).

    Parameters
    ----------
    wrist_pose, tip_pose : array_like, shape (3,) or (N, 3)
        (x, y, theta), m and rad, world frame.
    length : float
        Shaft length L, m (> 0).
    bending_tol : float, default BENDING_TOL
        |slope difference| at or below which the poses carry no port information.

    Returns
    -------
    Estimate
        port_arc_length (m), port_force_over_ei (1/m^2), port_deflection (m),
        port_position (m), chord_angle (rad), slope_difference, valid, path_code, reason.

    Raises
    ------
    ValueError
        Malformed input.
    """
    return paper_model().estimate(wrist_pose, tip_pose, length, bending_tol=bending_tol)


def forward(wrist_position: ArrayLike, port_position: ArrayLike, length: float, *,
            port_force_over_ei: ArrayLike | None = None,
            tip_force_over_ei: ArrayLike | None = None,
            allow_invalid: bool = False) -> ForwardResult:
    """Tip pose for a fixed port and force, eq. (18).

    Parameters
    ----------
    wrist_position, port_position : array_like, shape (2,) or (N, 2)
        m, world frame.
    length : float
        Shaft length L, m (> 0).
    port_force_over_ei, tip_force_over_ei : float or array_like, shape (N,)
        Exactly one of them, F_p/EI or F_t/EI, 1/m^2.
    allow_invalid : bool, default False
        Return NaN rows flagged in ``valid``/``reason`` instead of raising.

    Returns
    -------
    ForwardResult
        tip_pose, wrist_angle, port_arc_length, port_force_over_ei, valid, reason.

    Raises
    ------
    ValueError
        Not exactly one force, malformed input, or (without allow_invalid) a
        configuration whose eq. (18) has no root in (0, L).
    """
    return paper_model().forward(wrist_position, port_position, length,
                                 port_force_over_ei=port_force_over_ei,
                                 tip_force_over_ei=tip_force_over_ei, allow_invalid=allow_invalid)


def fixed_port_jacobian(wrist_position: ArrayLike, port_position: ArrayLike,
                        port_arc_length: ArrayLike, length: float, *,
                        port_force_over_ei: ArrayLike | None = None,
                        tip_force_over_ei: ArrayLike | None = None) -> ndarray:
    """J_i with the port and a force held fixed, at a known a (the root of eq. 18).

    Parameters
    ----------
    wrist_position, port_position : array_like, shape (2,) or (N, 2)
        m, world frame.
    port_arc_length : float or array_like, shape (N,)
        a, m (:func:`forward` gives it).
    length : float
        Shaft length L, m (> 0).
    port_force_over_ei, tip_force_over_ei : float or array_like, shape (N,)
        Exactly one of them, 1/m^2: the force held as the wrist moves.

    Returns
    -------
    ndarray, shape (2, 2) or (N, 2, 2)

    Raises
    ------
    ValueError
        Not exactly one force, or malformed input.
    """
    return paper_model().fixed_port_jacobian(wrist_position, port_position, port_arc_length,
                                             length, port_force_over_ei=port_force_over_ei,
                                             tip_force_over_ei=tip_force_over_ei)


def lever_jacobian(wrist_position: ArrayLike, port_position: ArrayLike, length: float
                   ) -> ndarray:
    """Rigid-lever Jacobian about the port, eq. (17).

    Parameters
    ----------
    wrist_position, port_position : array_like, shape (2,) or (N, 2)
        m, world frame.
    length : float
        Shaft length L, m (> 0).

    Returns
    -------
    ndarray, shape (2, 2) or (N, 2, 2)

    Raises
    ------
    ValueError
        The port coincides with the wrist, the result is not finite, or malformed input.
    """
    return paper_model().lever_jacobian(wrist_position, port_position, length)


def motion_error(j_true: ArrayLike, j_est: ArrayLike) -> float | ndarray:
    """||I - J Jhat^-1||_2, eqs. (15)-(16): < 1 means every commanded step shrinks the error.

    Parameters
    ----------
    j_true, j_est : array_like, shape (2, 2) or (N, 2, 2)
        The true Jacobian and the one the controller uses (they broadcast).

    Returns
    -------
    float or ndarray, shape (N,)
        +inf where j_est is singular.

    Raises
    ------
    ValueError
        Wrong shapes, counts that do not broadcast, or non-finite entries.
    """
    return paper_model().motion_error(j_true, j_est)
