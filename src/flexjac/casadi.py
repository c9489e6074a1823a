"""CasADi functions of a model, with named inputs and outputs: :func:`casadi_function`.

Needs the ``casadi`` extra (``pip install 'flexjac[casadi]'``); ``import flexjac`` never
imports casadi, this module does on first use.  The functions are generated with the
artifact (derive/planar/casadi_api.py and derive/threed/casadi_api.py: ``casadi/api.py`` and its
serialized cache), so nothing here decides anything: it loads a function and binds the inputs a
model fixes.  The 3-D model's functions (names ending in ``_3d``) come from generated/threed.
"""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING, Any

from flexjac._runtime import artifact as _artifact
from flexjac._runtime import backend as _backend
from flexjac._runtime.once import on_first_use
from flexjac.planar.model import BENDING_TOL

if TYPE_CHECKING:
    import casadi

    from flexjac.planar.model import Model

_CACHE: dict = {}


def _entries(art: _artifact.Artifact) -> tuple[dict, dict]:
    api = art.manifest.get("casadi_api")
    if api is None:
        raise _backend.StaleBuildError(f"{art.folder} carries no named CasADi functions "
                                       "(generated before flexjac had them): regenerate it")
    return api, {e["name"]: e for e in api["functions"]}


@on_first_use
def _threed() -> _artifact.Artifact:
    """generated/threed, every file checked against its manifest."""
    return _artifact.load(_artifact.shipped("threed"))


def names(model: Model | None = None) -> list[str]:
    """The names :func:`casadi_function` accepts for ``model`` (default: the paper's, and the
    3-D model's ``..._3d`` functions)."""
    extra = list(_entries(_threed())[1]) if model is None else []
    return sorted([*_public(_model(model)), *extra])


def _public(model: Any) -> dict:
    """Public name -> manifest entry (an effect model maps estimate to pinned_estimate, ...)."""
    _, entries = _entries(model.artifact)
    out = {}
    for n, e in entries.items():
        public = re.sub(r"^(pinned|clamped)_", "", n)
        if model._fn(public) == n:
            out[public] = e
    return out


def _model(model: Any) -> Any:
    if model is None:
        from flexjac.planar.api import paper_model

        return paper_model()
    return model


def casadi_function(name: str, model: Model | None = None, *,
                    bending_tol: float = BENDING_TOL) -> casadi.Function:
    """A ``casadi.Function`` of ``model`` with named inputs and outputs (needs the casadi extra).

    Parameters
    ----------
    name : str
        The function ("flexion_jacobian", "estimate", "lever_jacobian", "forward_port_force",
        ...; the 3-D model's "flexion_jacobian_3d", "estimate_3d", "lever_jacobian_3d",
        "forward_port_force_3d", "forward_tip_force_3d"; :func:`names` lists them).
    model : Model or EffectModel, optional
        Default: the paper's model (and the 3-D model for the ``_3d`` names, which take no
        model).  An effect model's bound inputs (``ei``, ``params``) become constants.
    bending_tol : float, default BENDING_TOL
        The straight-shaft tolerance of the ``status`` output, bound as a constant (as in
        :func:`flexjac.flexion_jacobian`).

    Returns
    -------
    casadi.Function
        SX function: J as 2x2 (3x3 in 3-D; J[i, j] = d tip_i / d wrist_j), the estimate by
        field, and ``status`` (the path codes of FlexionInfo.path_code, FlexionInfo3D's in 3-D).

    Raises
    ------
    KeyError
        An unknown name (the message lists the known ones), or a ``_3d`` name with a model.
    ValueError
        A bending_tol that is not a finite number >= 0.
    MissingExtraError
        CasADi is not installed: pip install 'flexjac[casadi]'.

    Notes
    -----

    Frames, units and layout as in the Python API (world frame, SI, poses (x, y, theta)):

    * ``flexion_jacobian(wrist_pose 3x1, tip_pose 3x1, length, port_hint 2x1)`` ->
      ``J`` 2x2 with J[i, j] = d tip_i / d wrist_j (the orientation of
      ``flexjac.flexion_jacobian``, not its transpose), ``port_arc_length``,
      ``port_force_over_ei``, ``port_deflection``, ``port_position`` 2x1,
      ``chord_angle``, ``slope_difference``, ``status`` (the path code of
      :class:`flexjac.FlexionInfo`: 0 the flexion model).
    * ``estimate(wrist_pose, tip_pose, length)`` -> the same fields and ``status``;
      ``lever_jacobian(wrist_position 2x1, port_position 2x1, length)`` -> ``J``;
      ``forward_port_force(wrist_position, port_position, force_over_ei, length)`` ->
      ``tip_position`` 2x1, ``tip_angle``, ``wrist_angle``, ``port_arc_length``,
      ``residual_eq18``; the other functions likewise (2x2 matrices as ``J``).

    **The straight shaft.**  With no bending (|slope difference| <= bending_tol) the poses
    cannot locate the port and the flexion Jacobian is a 0/0 limit.  There ``J`` is the
    lever Jacobian about ``port_hint`` (the limit of the flexion Jacobian as the bending
    vanishes) and ``status`` is 1; a port estimate outside the shaft gives status 2 and a
    non-finite flexion Jacobian 3, both with the lever Jacobian too.  So an optimizer that
    steps onto a straight shaft gets a finite J with finite derivatives, never a NaN from
    the branch not taken (CasADi ``if_else`` masks it, derivatives included).  The estimate
    fields themselves are what the poses give: NaN at the straight shaft (status says so).
    Without a usable ``port_hint`` (left out of a keyword call: its default is NaN) the
    status is 4-6 and J is NaN; a hint at the wrist gives 7, a non-finite lever 9.  A
    model with a clamped wrist takes the port as the input ``port_position`` and uses it as
    the hint; its estimated port is the output ``port_position_estimate``.

    **Refused input.**  What the C API refuses gives its refusal code as ``status`` (negative,
    never a path code) and a NaN ``J``, in ``flexion_jacobian`` and ``estimate`` alike (the
    Python API raises ValueError for the same input): a ``length`` that is not a finite
    number > 0 (FLEXJAC_ERR_BAD_LENGTH, -2), a pose number that is Inf or NaN
    (FLEXJAC_ERR_NONFINITE_INPUT, -4), wrist and tip closer than 1e-12 of the length
    (FLEXJAC_ERR_POSES_COINCIDE, -5).  Test ``status >= 0`` before using a result.

    **The 3-D model** (world frame, SI; a pose is (x, y, z, qx, qy, qz, qw), the unit
    quaternion scalar last, sensor -> world, sensor +z along the shaft toward the tip):

    * ``flexion_jacobian_3d(wrist_pose 7x1, tip_pose 7x1, length, port_hint 3x1, sign_hint
      3x1)`` -> ``J`` 3x3 (J[i, j] = d p_tip[i] / d p_wrist[j], port fixed, F_p/EI held, as
      ``flexjac.flexion_jacobian_3d``), ``W`` 3x3 (the tip frame's angular velocity, world,
      per unit wrist velocity along world j, as ``flexjac.orientation_jacobian``),
      ``W_registration``, ``J_tip_held``, ``W_tip_held`` (its other readings), the fields of
      :class:`flexjac.Estimate3D` (``port_position``, ``plane_normal``, ``chord_direction``,
      ``in_plane_normal`` 3x1; the rest scalars) and ``status``: the path code of
      :class:`flexjac.FlexionInfo3D` (0 flexion; 1-3 every 3x3 output is the 3-D lever's J or
      W about ``port_hint``; 4-11 NaN), or the C API's refusal (negative, every output NaN:
      -2 length, -4 a pose number Inf or NaN, -5 coinciding poses, -6/-7 a quaternion whose
      norm is not 1 within 1e-6, -8 a ``sign_hint`` along the shaft).  ``port_hint`` and
      ``sign_hint`` left out (NaN) mean none: the sign hint is then +z, or +x where +z is
      along the shaft, as in the Python API.  Untaken branches are evaluated at a fixed bent
      configuration, so J's derivatives are finite on every valid path.
    * ``estimate_3d(wrist_pose, tip_pose, length, sign_hint)`` -> the same fields, ``status``
      (as :func:`flexjac.estimate_3d`: no port_hint, so a straight shaft is 4).
    * ``lever_jacobian_3d(wrist_position 3x1, port_position 3x1, length)`` -> ``J``, ``W``.
    * ``forward_port_force_3d`` / ``forward_tip_force_3d(wrist_position, port_position,
      load_direction, force_over_ei, length, wrist_roll=0)`` -> ``tip_pose`` 7x1,
      ``wrist_pose`` 7x1, ``port_arc_length``, ``residual_eq18`` (as :func:`flexjac.forward_3d`;
      no refusals: check ``residual_eq18`` when the force may be too large).

    Works on SX and MX arguments, in ``casadi.Opti`` and ``nlpsol``, under ``jacobian`` and
    ``hessian``: the result is a plain SX function.
    """
    if not (isinstance(bending_tol, (int, float)) and math.isfinite(bending_tol) and bending_tol >= 0):
        raise ValueError(f"bending_tol must be a finite number >= 0, got {bending_tol!r}")
    key = (id(model), name, float(bending_tol))
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is model:
        return hit[1]
    if model is None and name.endswith("_3d"):
        art, bound_model, label = _threed(), {}, "the 3-D model"
        api, entries = _entries(art)
        entry = entries.get(name)
    else:
        resolved = _model(model)
        art, bound_model = resolved.artifact, resolved._bound
        api, _ = _entries(art)
        entry = _public(resolved).get(name)
        if entry is None and name.endswith("_3d") and name in _entries(_threed())[1]:
            raise KeyError(f"{name!r} is a function of the 3-D model: call casadi_function({name!r}) "
                           f"without a model ({resolved.name!r} is planar)")
        label = f"model {resolved.name!r}"
    if entry is None:
        raise KeyError(f"no CasADi function {name!r} in {label}; known: {names(model)}")
    f = _bind(art, api, entry, name, bound_model, float(bending_tol))
    _CACHE[key] = (model, f)
    return f


def _bind(art: _artifact.Artifact, api: dict, entry: dict, name: str, bound_model: dict,
          bending_tol: float) -> casadi.Function:
    """The generated function ``entry`` with the model's bound inputs and bending_tol as
    constants; the inputs left free keep their names, order and defaults."""
    ca = _backend._casadi()
    inner = _backend.load_casadi(art, entry["symbol"], entry["casadi"], api["source"])
    bound = {k: ca.DM(v.reshape(-1)) for k, v in bound_model.items()}
    bound["bending_tol"] = ca.DM(bending_tol)
    free = [(n, r, c) for n, r, c in entry["inputs"] if n not in bound]
    syms = {n: ca.SX.sym(n, r, c) for n, r, c in free}
    res = inner.call({**syms, **{k: v for k, v in bound.items() if k in inner.name_in()}})
    out_names = [n for n, _, _ in entry["outputs"]]
    defaults = [float(entry["defaults"].get(n, 0.0)) for n, _, _ in free]
    return ca.Function(name, [syms[n] for n, _, _ in free], [res[n] for n in out_names],
                       [n for n, _, _ in free], out_names, {"default_in": defaults})
