"""The wrist force/torque sensor as the measurement: the model without a tip tracker.

From the wrist pose, the wrist wrench (fx_w, fy_w, mz_w: the force and the moment about the
wrist point that the robot applies to the shaft, world frame, N and N m; the dataset contract's
columns), the calibrated port and the nominal EI (derive/wrench/wrench.py, generated/wrench):

- pinned wrist (the paper's model): a and F_p/EI from eq. (18) and the wrist's normal force
  R_w = F_p (L - a)/L, then the tip pose (eqs. 6, 14), the tip force in newtons and J_i (eq. 5,
  port and F_p/EI fixed).  mz_w must be 0 up to its noise: a moment far beyond it is flagged
  (the wrist is clamped, not pinned).  A straight shaft needs no special path: F_p = 0 gives
  the lever Jacobian about the calibrated port.
- clamped wrist (the ``wrist_clamp`` effect): a along the clamp, F_p and F_t from the wrench with
  mz_w as the clamp moment, the tip pose; no J (not derived).

Frames and units: one planar world frame, SI.  Every function takes one configuration or a
batch with a leading axis N.

Two paths give the same numbers (to the last bits: vector math in the batch loop).  The thin
one, for the pinned wrist on float64 arrays and floats: flexjac._wrench_fast
(csrc/flexjac_wrench_ext.c over generated/wrench/c/flexjac_wrench_batch.c, derive/wrench/simd.py),
which flags in the generated C and builds the WrenchEstimate itself.  Everything else (lists,
the clamped wrist, a flagged row, which needs its reason written, bad input, which needs its
error) takes the checked path below (generated/wrench's CasADi C through flexjac._wrench).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import TYPE_CHECKING

import numpy as np

from flexjac._runtime import artifact as _artifact
from flexjac._runtime import validate as V
from flexjac._runtime.errors import FlexionError, reraise_interrupt
from flexjac._runtime.once import on_first_use
from flexjac.planar.eq4 import joint_step
from flexjac.wrench.results import WrenchEstimate, _from_kernel, _one, _rows

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

WRENCH = "wrench"
#: Wrist F/T noise used by default: the force resolution of the ATI Gamma SI-32-2.5, 1/160 N
#: (docs/sensing.md names the source); the moment figure is an assumption (docs/sensing.md).
FORCE_SD_N = 1.0 / 160.0
MOMENT_SD_N_M = 0.5e-3
#: |mz_w| above this many moment_sd contradicts a pinned wrist.
MOMENT_SIGMAS = 5.0
MODELS = ("pinned", "clamped")

@on_first_use
def backend():
    """The generated/wrench artifact through the compiled backend (built on first use)."""
    from flexjac._runtime import backend as _backend

    return _backend.load(_artifact.shipped(WRENCH))


@on_first_use
def _fast():
    """The thin path (flexjac._wrench_fast, csrc/flexjac_wrench_ext.c) where it serves this
    artifact: (pinned_one bound to WrenchEstimate's layout, pinned_batch, the layout), or False
    where it is not built or was built from another generated/wrench (then the checked path
    serves every call)."""
    return _load_fast()


def _none(*args):
    return None


def _thin_first(*args):
    """The first single call: find the thin path, bind it as ``_thin_one``, call it
    (``_none`` where there is none: the checked path then serves every call)."""
    global _thin_one
    fast = _fast()
    _thin_one = fast[0] if fast else _none
    return _thin_one(*args)


#: flexjac._wrench_fast.pinned_one once found (a module global: one lookup per call)
_thin_one = _thin_first


def _load_fast():
    try:
        from flexjac import _wrench_fast
    except ImportError as exc:
        reraise_interrupt(exc)
        return False
    b = backend()
    entry = b.manifest["model_meta"].get("pinned_kernel", {})
    digest = b.manifest["files"].get(entry.get("c_source", ""), None)
    names = tuple(f.name for f in dataclasses.fields(WrenchEstimate))
    if not b.can_call or digest != _wrench_fast.source_hash or names != _wrench_fast.fields:
        return False
    layout = _wrench_fast.layout(WrenchEstimate, names)
    return functools.partial(_wrench_fast.pinned_one, layout), _wrench_fast.pinned_batch, layout


def casadi_function(name: str):
    """A ``casadi.Function`` of generated/wrench with named inputs and outputs (the casadi extra).

    Parameters
    ----------
    name : {"pinned_inversion", "clamped_inversion", "fuse", "information", "fuse_clamped",
            "information_clamped"}
        ``pinned_inversion(wrist_pose 3x1, wrist_wrench 3x1, port_position 2x1, length, ei)`` ->
        ``J`` 2x2 (J[i, j] = d tip_i / d wrist_j), ``port_arc_length``, ``port_force_over_ei``,
        ``port_force``, ..., ``tip_position`` 2x1, ``tip_angle``, ...; the others likewise.

    Returns
    -------
    casadi.Function
        A plain SX function: differentiable in CasADi (``jacobian``, ``Opti``, ``nlpsol``).

    Raises
    ------
    KeyError
        An unknown name (the message lists the known ones).
    MissingExtraError
        CasADi is not installed.
    """
    from flexjac._runtime import backend as _backend

    art = backend().artifact
    api = art.manifest["casadi_api"]
    entries = {e["name"]: e for e in api["functions"]}
    if name not in entries:
        raise KeyError(f"no CasADi function {name!r} in generated/wrench; known: {sorted(entries)}")
    return _backend.load_casadi(art, entries[name]["symbol"], entries[name]["casadi"], api["source"])


def reasons() -> dict:
    """The flag texts, defined in derive/wrench/wrench.py (the artifact's manifest)."""
    return backend().manifest["model_meta"]["reasons"]


def _inputs(wrist_pose, wrist_wrench, port_position, length, ei, where: str):
    if port_position is None:
        raise ValueError(f"{where}: port_position is required: {reasons()['no_port']}")
    wrist, batched = V.rows(wrist_pose, "wrist_pose", 3)
    wr, bw = V.rows(wrist_wrench, "wrist_wrench", 3)
    V.same_rows(wrist, wr, batched, bw, "wrist_pose", "wrist_wrench")
    port, bp = V.rows(port_position, "port_position", 2)
    n = len(wrist)
    if bp and (not batched or len(port) != n):
        raise ValueError(f"port_position has {len(port)} rows but wrist_pose has {n if batched else 0}")
    port = np.ascontiguousarray(np.broadcast_to(port, (n, 2)))
    length = V.positive_scalar(length, "length")
    ei_v = V._number(ei, "ei")
    if not (np.isfinite(ei_v) and ei_v > 0):
        raise ValueError(f"ei must be a finite number > 0 (N m^2), got {ei!r}")
    return wrist, wr, port, length, ei_v, batched


def estimate_from_wrench(wrist_pose: ArrayLike, wrist_wrench: ArrayLike,
                         port_position: ArrayLike | None, length: float, ei: float, *,
                         model: str = "pinned", moment_sd: float = MOMENT_SD_N_M,
                         moment_sigmas: float = MOMENT_SIGMAS) -> WrenchEstimate:
    """The model from the wrist pose, the wrist wrench and the calibrated port (no tip tracker).

    Parameters
    ----------
    wrist_pose : array_like, shape (3,) or (N, 3)
        (x_w, y_w, theta_w), m and rad, world frame.
    wrist_wrench : array_like, shape (3,) or (N, 3)
        (fx_w, fy_w, mz_w): the force (N) and the moment about the wrist point (N m) the robot
        applies to the shaft, world frame.
    port_position : array_like, shape (2,) or (N, 2)
        The calibrated port, m, world frame.  Required: without it the wrench cannot locate
        the port.
    length : float
        Shaft length L, m (> 0).
    ei : float
        Nominal bending stiffness EI, N m^2 (> 0): the wrench gives F_p, the model needs F_p/EI.
    model : {"pinned", "clamped"}, default "pinned"
        The paper's pinned wrist (mz_w a consistency check), or the ``wrist_clamp`` effect
        (mz_w the clamp moment).
    moment_sd : float, default MOMENT_SD_N_M
        The moment noise, N m: a pinned estimate whose |mz_w| exceeds moment_sigmas times it is
        flagged (valid False, reason says why).
    moment_sigmas : float, default 5
        How many moment_sd a pinned |mz_w| may reach before the row is flagged (a finite
        number > 0).

    Returns
    -------
    WrenchEstimate
        With the predicted ``tip_pose`` and ``jacobian``; flagged rows carry ``reason``.

    Raises
    ------
    ValueError
        Malformed input, a missing port_position, length, ei, moment_sd or moment_sigmas not a
        finite number > 0, an unknown model.
    """
    if model == "pinned":  # plain float64 arrays and floats, no flag: no conversion in Python
        est = _thin_one(_NO_REASON, wrist_pose, wrist_wrench, port_position, length, ei,
                        moment_sd, moment_sigmas)
        if est is not None:
            return est
        sigmas = _positive(moment_sigmas, "moment_sigmas", "standard deviations")
        fast = _fast()
        if fast and port_position is not None:
            # lists, other dtypes, layouts and number types as the same float64 C-order arrays
            # and floats the thin path takes: the same kernel, so the same bits as for those
            wrist_pose = V.as_array(wrist_pose, "wrist_pose")
            wrist_wrench = V.as_array(wrist_wrench, "wrist_wrench")
            port_position = V.as_array(port_position, "port_position")
            length, ei = _positive(length, "length", "m"), _positive(ei, "ei", "N m^2")
            sd = _positive(moment_sd, "moment_sd", "N m")
            if wrist_pose.ndim == 1:
                est = _thin_one(_NO_REASON, wrist_pose, wrist_wrench, port_position, length, ei,
                                sd, sigmas)
                if est is not None:
                    return est
            elif wrist_pose.ndim == 2:
                out = fast[1](wrist_pose, wrist_wrench, port_position, length, ei, sigmas * sd)
                if out is not None:
                    return _from_kernel(out, sd, sigmas, backend().manifest["model_meta"])
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, not {model!r}")
    moment_sigmas = _positive(moment_sigmas, "moment_sigmas", "standard deviations")
    b = backend()
    name = "pinned_inversion" if model == "pinned" else "clamped_inversion"
    if not b.can_call:  # the CasADi backend: checked and converted here
        wrist, wr, port, length, ei_v, batched = _inputs(wrist_pose, wrist_wrench, port_position,
                                                         length, ei, "estimate_from_wrench")
        sd = _positive(moment_sd, "moment_sd", "N m")
        n = len(wrist)
        out = b.evaluate(name, [wrist, wr, port, np.array([[length]]), np.array([[ei_v]])], n)
        return _rows(model, out, wrist, wr, port, length, sd, moment_sigmas, batched, b)
    if port_position is None:
        raise ValueError(f"estimate_from_wrench: port_position is required: {reasons()['no_port']}")
    length = _positive(length, "length", "m")
    ei_v = _positive(ei, "ei", "N m^2")
    sd = _positive(moment_sd, "moment_sd", "N m")
    # real numbers as float64 arrays here (ragged lists, bools, complex named as in every path);
    # shapes and finiteness are checked by the binding (its errors name the input)
    wrist_pose = V.as_array(wrist_pose, "wrist_pose")
    wrist_wrench = V.as_array(wrist_wrench, "wrist_wrench")
    port_position = V.as_array(port_position, "port_position")
    out, batched = b.call(name, (wrist_pose, wrist_wrench, port_position, length, ei_v))
    if not batched:
        return _one(model, out[0], wrist_pose, wrist_wrench, port_position, length, sd,
                    moment_sigmas, b)
    wrist, wr, port = V.as_array(wrist_pose, "wrist_pose"), V.as_array(wrist_wrench, "wrist_wrench"), \
        V.as_array(port_position, "port_position")
    if wrist.ndim != wr.ndim:
        V.same_rows(wrist, wr, wrist.ndim == 2, wr.ndim == 2, "wrist_pose", "wrist_wrench")
    if port.ndim == 2 and wrist.ndim != 2:
        raise ValueError(f"port_position has {len(port)} rows but wrist_pose has 0")
    n = len(out)
    return _rows(model, out, np.broadcast_to(wrist, (n, 3)), np.broadcast_to(wr, (n, 3)),
                 np.broadcast_to(port, (n, 2)), length, sd, moment_sigmas, True, b)


_NO_REASON = np.str_("")


def _c_entry():
    """estimate_from_wrench as the C entry of flexjac._wrench_fast (flexjac._runtime.entry: the common
    pinned call without entering the Python function; bench row 10) where the thin path serves
    the shipped artifact, else the Python function (its first call then says why not)."""
    from flexjac._runtime.errors import ArtifactError, BuildError, MissingExtraError, StaleBuildError

    try:
        fast = _fast()
    except (ArtifactError, BuildError, StaleBuildError, MissingExtraError):
        return _estimate_from_wrench
    if not fast:
        return _estimate_from_wrench
    from flexjac import _wrench_fast
    from flexjac._runtime.entry import c_entry

    return c_entry(_wrench_fast.public, _estimate_from_wrench, 0, __name__,
                   extra=(fast[2], _NO_REASON, MOMENT_SIGMAS), tol="moment_sd")


_estimate_from_wrench = estimate_from_wrench
if not TYPE_CHECKING:  # type checkers see the Python function, with its hints
    estimate_from_wrench = _c_entry()


def _positive(x, name: str, unit: str) -> float:
    """A finite number > 0 (a plain float is taken without numpy)."""
    if type(x) is float and 0.0 < x < math.inf:
        return x
    value = V._number(x, name)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0 ({unit}), got {x!r}")
    return value


def flexion_jacobian_from_wrench(wrist_pose, wrist_wrench, port_position, length: float,
                                 ei: float, **kw) -> np.ndarray:
    """J_i (eq. 5, port and F_p/EI fixed) from the wrench estimate; (2, 2) or (N, 2, 2).

    Raises
    ------
    FlexionError
        A flagged configuration (its reason in the message).
    ValueError
        Malformed input, as :func:`estimate_from_wrench`.
    """
    est = estimate_from_wrench(wrist_pose, wrist_wrench, port_position, length, ei, **kw)
    _raise_flagged(est)
    return est.jacobian


def _raise_flagged(est: WrenchEstimate) -> None:
    valid = np.atleast_1d(est.valid)
    if not valid.all():
        i = int(np.argmax(~valid))
        raise FlexionError(f"configuration {i}: {np.atleast_1d(est.reason)[i]}")


def controller_step(wrist_pose, wrist_wrench, port_position, target_position, length: float,
                    ei: float, *, tip_position=None, robot_jacobian=None, **kw) -> np.ndarray:
    """Eq. (4) with the wrench as the measurement: (J_i J_r)^-1 (p_desired - p_t).

    J_i from :func:`estimate_from_wrench`; p_t the tip it predicts, or ``tip_position`` where
    a tracker still sees the tip.

    Parameters
    ----------
    wrist_pose, wrist_wrench, port_position, length, ei
        As :func:`estimate_from_wrench`.
    target_position : array_like, shape (2,) or (N, 2)
        p_desired, m, world.
    tip_position : array_like, shape (2,) or (N, 2), optional
        A measured tip position, m (default: the predicted tip).
    robot_jacobian : array_like, shape (2, 2) or (N, 2, 2), optional
        J_r (default: the identity, a Cartesian wrist).

    Returns
    -------
    ndarray, shape (2,) or (N, 2)

    Raises
    ------
    FlexionError
        A flagged estimate, or J_i J_r singular.
    ValueError
        Malformed input.
    """
    est = estimate_from_wrench(wrist_pose, wrist_wrench, port_position, length, ei, **kw)
    _raise_flagged(est)
    batched = np.ndim(est.valid) == 1
    J = est.jacobian if batched else est.jacobian[None]
    n = len(J)
    target, bt = V.rows(target_position, "target_position", 2)
    if bt != batched or len(target) != n:
        raise ValueError(f"target_position: expected {'(N, 2)' if batched else '(2,)'} with N = {n}")
    tip = np.atleast_2d(est.tip_pose)[:, :2]
    if tip_position is not None:
        tip, _ = V.rows(tip_position, "tip_position", 2)
        tip = np.broadcast_to(tip, (n, 2))
    step = joint_step(J, target - tip, robot_jacobian, backend().artifact.decide.STEP_SINGULAR_REL)
    return step if batched else step[0]


def wrist_wrench_of(chord_angle, port_arc_length, port_force_over_ei, length: float, ei: float,
                    tip_force_axial=0.0) -> np.ndarray:
    """The wrench a pinned-wrist shaft puts on the sensor (for simulation): (N, 3) or (3,).

    R_w n - f_ax t with R_w = EI c (L - a)/L and n, t the chord frame; mz_w = 0.
    """
    ph = np.asarray(chord_angle, float)
    a = np.asarray(port_arc_length, float)
    c = np.asarray(port_force_over_ei, float)
    R = ei * c * (length - a) / length
    fa = np.asarray(tip_force_axial, float)
    fxy = np.stack([-np.sin(ph) * R - np.cos(ph) * fa, np.cos(ph) * R - np.sin(ph) * fa], axis=-1)
    return np.concatenate([fxy, np.zeros(fxy.shape[:-1] + (1,))], axis=-1)
