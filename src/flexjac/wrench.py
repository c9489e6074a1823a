"""The wrist force/torque sensor as the measurement: the model without a tip tracker.

From the wrist pose, the wrist wrench (fx_w, fy_w, mz_w: the force and the moment about the
wrist point that the robot applies to the shaft, world frame, N and N m; the dataset contract's
columns), the calibrated port and the nominal EI (derive/wrench.py, generated/wrench):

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
(csrc/flexjac_wrench_ext.c over generated/wrench/c/flexjac_wrench_batch.c, derive/wrench_simd.py),
which flags in the generated C and builds the WrenchEstimate itself.  Everything else (lists,
the clamped wrist, a flagged row, which needs its reason written, bad input, which needs its
error) takes the checked path below (generated/wrench's CasADi C through flexjac._wrench).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from flexjac import _artifact
from flexjac import _validate as V
from flexjac._eq4 import joint_step
from flexjac._errors import FlexionError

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

_BACKEND = None
_LOCK = threading.Lock()
#: (pinned_one, pinned_batch) of flexjac._wrench_fast once checked against the artifact, or
#: False where it is not built or was built from another generated/wrench (then the checked
#: path below serves every call).
_FAST = None


def backend():
    """The generated/wrench artifact through the compiled backend (built on first use)."""
    global _BACKEND
    if _BACKEND is None:
        with _LOCK:
            if _BACKEND is None:
                from flexjac import _backend

                _BACKEND = _backend.load(_artifact.shipped(WRENCH))
    return _BACKEND


def _fast():
    """The thin path (flexjac._wrench_fast, csrc/flexjac_wrench_ext.c), if it serves this artifact."""
    global _FAST
    if _FAST is None:
        backend()  # takes the lock itself
        with _LOCK:
            if _FAST is None:
                _FAST = _load_fast()
    return _FAST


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
    except ImportError:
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
    from flexjac import _backend

    art = backend().artifact
    api = art.manifest["casadi_api"]
    entries = {e["name"]: e for e in api["functions"]}
    if name not in entries:
        raise KeyError(f"no CasADi function {name!r} in generated/wrench; known: {sorted(entries)}")
    return _backend.load_casadi(art, entries[name]["symbol"], entries[name]["casadi"], api["source"])


def reasons() -> dict:
    """The flag texts, defined in derive/wrench.py (the artifact's manifest)."""
    return backend().manifest["model_meta"]["reasons"]


@dataclass(frozen=True, slots=True)  # slots: flexjac._wrench_fast writes them (a single call)
class WrenchEstimate:
    """The model recovered from the wrist pose, the wrist wrench and the calibrated port.

    port_arc_length: a, m.  port_force_over_ei: F_p/EI, 1/m^2 (eq. 1's sign).  port_force:
    F_p, N (nominal EI).  port_deflection: y_m(a), m (pinned; the clamp frame's y(a) for the
    clamped model).  chord_angle: phi, rad (pinned; theta_w for the clamped model).
    tip_pose: predicted (x_t, y_t, theta_t), m and rad, world; (3,) or (N, 3).  tip_force:
    the force on the tip from the environment, N, world, (2,) or (N, 2) (force balance, its
    axial part included).  tip_force_axial: its component along the chord, N.
    tip_force_over_ei: F_t/EI normal to the shaft, 1/m^2.  clamp_moment: mz_w, N m (the
    clamp's for model "clamped"; the consistency residual for "pinned").
    wrist_angle_residual: predicted minus measured theta_w, rad (pinned: theta_w is not used
    by the inversion, so this checks it).  jacobian: J_i, (2, 2) or (N, 2, 2) (NaN for the
    clamped model and for invalid rows).  valid, reason: per row ("" where valid).
    """

    model: str
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    port_force: np.ndarray
    port_deflection: np.ndarray
    chord_angle: np.ndarray
    tip_pose: np.ndarray
    tip_force: np.ndarray
    tip_force_axial: np.ndarray
    tip_force_over_ei: np.ndarray
    clamp_moment: np.ndarray
    wrist_angle_residual: np.ndarray
    jacobian: np.ndarray
    valid: np.ndarray
    reason: np.ndarray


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

    Returns
    -------
    WrenchEstimate
        With the predicted ``tip_pose`` and ``jacobian``; flagged rows carry ``reason``.

    Raises
    ------
    ValueError
        Malformed input, a missing port_position, length or ei <= 0, an unknown model.
    """
    if model == "pinned":  # plain float64 arrays and floats, no flag: no conversion in Python
        est = _thin_one(_NO_REASON, wrist_pose, wrist_wrench, port_position, length, ei,
                        moment_sd, moment_sigmas)
        if est is not None:
            return est
        fast = _FAST or _fast()
        if fast:
            if np.ndim(wrist_pose) == 2:
                sd = _positive(moment_sd, "moment_sd", "N m")
                out = fast[1](wrist_pose, wrist_wrench, port_position, length, ei,
                              float(moment_sigmas) * sd)
                if out is not None:
                    return _from_kernel(out, sd, moment_sigmas)
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, not {model!r}")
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
    # shapes and finiteness are checked by the binding (its errors name the input)
    out, batched = b.call(name, (wrist_pose, wrist_wrench, port_position, length, ei_v))
    if not batched:
        return _one(model, out[0], wrist_pose, wrist_wrench, port_position, length, sd,
                    moment_sigmas, b)
    wrist, wr, port = np.asarray(wrist_pose, float), np.asarray(wrist_wrench, float), \
        np.asarray(port_position, float)
    if wrist.ndim != wr.ndim:
        V.same_rows(wrist, wr, wrist.ndim == 2, wr.ndim == 2, "wrist_pose", "wrist_wrench")
    if port.ndim == 2 and wrist.ndim != 2:
        raise ValueError(f"port_position has {len(port)} rows but wrist_pose has 0")
    n = len(out)
    return _rows(model, out, np.broadcast_to(wrist, (n, 3)), np.broadcast_to(wr, (n, 3)),
                 np.broadcast_to(port, (n, 2)), length, sd, moment_sigmas, True, b)


_NO_REASON = np.str_("")


def _c_entry():
    """estimate_from_wrench as the C entry of flexjac._wrench_fast (flexjac._entry: the common
    pinned call without entering the Python function; bench row 10) where the thin path serves
    the shipped artifact, else the Python function (its first call then says why not)."""
    from flexjac._errors import ArtifactError, BuildError, MissingExtraError, StaleBuildError

    try:
        fast = _fast()
    except (ArtifactError, BuildError, StaleBuildError, MissingExtraError):
        return _estimate_from_wrench
    if not fast:
        return _estimate_from_wrench
    from flexjac import _wrench_fast
    from flexjac._entry import c_entry

    return c_entry(_wrench_fast.public, _estimate_from_wrench, 0, __name__,
                   extra=(fast[2], _NO_REASON, MOMENT_SIGMAS), tol="moment_sd")


_estimate_from_wrench = estimate_from_wrench
if not TYPE_CHECKING:  # type checkers see the Python function, with its hints
    estimate_from_wrench = _c_entry()


def _from_kernel(out, sd: float, sigmas: float) -> WrenchEstimate:
    """The batch estimate from flexjac._wrench_fast.pinned_batch's arrays (its status per row:
    derive/wrench_simd.py's STATUS, whose keys name derive/wrench.py's REASONS)."""
    J, a, c, fp, ya, ph, tip, f_tip, f_ax, ct, d_th, mz, status = out
    valid = status == 0
    if valid.all():
        reason = np.zeros(len(a), "<U1")
    else:
        meta = backend().manifest["model_meta"]
        text = meta["reasons"]
        table = [""] * (max(meta["pinned_kernel"]["status"].values()) + 1)
        for key, code in meta["pinned_kernel"]["status"].items():
            table[code] = text.get(key, "")
        reason = np.array(table, dtype=object)[status]
        bad_m = np.flatnonzero(status == meta["pinned_kernel"]["status"]["moment"])
        reason[bad_m] = [_moment_reason(text, m, sigmas, sd) for m in mz[bad_m]]
        reason = reason.astype(str)
    return WrenchEstimate("pinned", a, c, fp, ya, ph, tip, f_tip, f_ax, ct, mz, d_th, J, valid,
                          reason)


def _moment_reason(text: dict, mz: float, sigmas: float, sd: float) -> str:
    """The reason of a pinned row flagged for its wrist moment: derive/wrench.py's text and the
    figures behind it (|mz_w| against sigmas x sd, N m)."""
    return f"{text['moment']} (|mz_w| = {abs(mz):.3g} N m > {sigmas:g} x {sd:.3g} N m)"


def _positive(x, name: str, unit: str) -> float:
    """A finite number > 0 (a plain float is taken without numpy)."""
    if type(x) is float and 0.0 < x < math.inf:
        return x
    value = V._number(x, name)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0 ({unit}), got {x!r}")
    return value


def _one(model, o, wrist_pose, wrist_wrench, port_position, length, sd, sigmas, b):
    """The estimate of one configuration from the generated function's output row ``o``:
    the same flags as :func:`_rows`, on Python floats (a single call stays thin)."""
    text = b.manifest["model_meta"]["reasons"]
    row = o.tolist()
    d = math.hypot(float(port_position[0]) - float(wrist_pose[0]),
                   float(port_position[1]) - float(wrist_pose[1]))
    at_wrist = b.artifact.decide.HINT_AT_WRIST_REL * length  # no lever about a port there
    reason = "" if (d > at_wrist and d < length) else text["outside"]
    if not reason and not all(map(math.isfinite, row)):
        reason = text["nonfinite"]
    f64 = np.float64
    if model == "pinned":
        a, c = row[4], row[5]
        tol = b.manifest["model_meta"]["newton_tol"]
        mz = float(wrist_wrench[2])
        if not reason and not (abs(row[16]) <= tol and abs(row[17]) <= tol):
            reason = text["no_convergence"]
        if not reason and not (0.0 < a < length):
            reason = text["outside"]
        if not reason and not abs(mz) <= sigmas * sd:
            reason = _moment_reason(text, mz, sigmas, sd)
        J = o[:4].reshape(2, 2) if not reason else np.full((2, 2), np.nan)
        return WrenchEstimate(model, o[4], o[5], o[6], o[7], o[8], o[9:12], o[12:14], o[14],
                              f64(c * a / length), f64(mz), o[15], J, np.bool_(not reason),
                              np.str_(reason))
    a, ph = row[0], float(wrist_pose[2])
    if not reason and not (0.0 < a < length):
        reason = text["outside"]
    f_ax = row[9] * math.cos(ph) + row[10] * math.sin(ph)
    return WrenchEstimate(model, o[0], o[1], o[3], f64(math.nan), f64(ph), o[6:9], o[9:11],
                          f64(f_ax), o[2], o[5], f64(0.0), np.full((2, 2), np.nan),
                          np.bool_(not reason), np.str_(reason))


def _rows(model, out, wrist, wr, port, length, sd, moment_sigmas, batched, b) -> WrenchEstimate:
    """The estimate of every row from the generated function's output (N, n_out)."""
    n = len(out)
    text = b.manifest["model_meta"]["reasons"]
    # the first flag of each row as a small integer (object arrays of text are slow to test)
    code = np.zeros(n, np.int8)

    def flag(k: int, bad: np.ndarray) -> None:
        code[(code == 0) & bad] = k

    d = np.hypot(*(port - wrist[:, :2]).T)
    flag(1, ~((d > b.artifact.decide.HINT_AT_WRIST_REL * length) & (d < length)))
    with np.errstate(invalid="ignore", divide="ignore"):
        flag(2, ~np.isfinite(out).all(axis=1))
        if model == "pinned":
            J = out[:, :4].reshape(n, 2, 2).copy()
            a, c, fp, ya, ph = (out[:, k] for k in range(4, 9))
            tip = out[:, 9:12]
            f_tip, f_ax, d_th = out[:, 12:14], out[:, 14], out[:, 15]
            tol = b.manifest["model_meta"]["newton_tol"]
            flag(3, ~((np.abs(out[:, 16]) <= tol) & (np.abs(out[:, 17]) <= tol)))
            flag(1, ~((a > 0) & (a < length)))
            ct = c * a / length
            mz = wr[:, 2]
            flag(4, ~(np.abs(mz) <= moment_sigmas * sd))
        else:
            a, c, ct, fp = (out[:, k] for k in range(4))
            mz, tip, f_tip = out[:, 5], out[:, 6:9], out[:, 9:11]
            ya = np.full(n, np.nan)
            ph = wrist[:, 2].copy()
            t = np.column_stack([np.cos(ph), np.sin(ph)])
            f_ax = (f_tip * t).sum(axis=1)
            d_th = np.zeros(n)
            J = np.full((n, 2, 2), np.nan)
            flag(1, ~((a > 0) & (a < length)))
    valid = code == 0
    J[~valid] = np.nan
    reason = np.array(["", text["outside"], text["nonfinite"], text["no_convergence"], ""],
                      dtype=object)[code]
    bad_m = np.flatnonzero(code == 4)
    reason[bad_m] = [_moment_reason(text, m, moment_sigmas, sd) for m in mz[bad_m]]
    s = (lambda x: x) if batched else (lambda x: x[0])
    return WrenchEstimate(model, s(a), s(c), s(fp), s(ya), s(ph), s(np.ascontiguousarray(tip)),
                          s(np.ascontiguousarray(f_tip)), s(f_ax), s(ct), s(mz), s(d_th), s(J),
                          s(valid), s(reason.astype(str)))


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
