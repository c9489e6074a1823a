"""The 6-axis wrist force/torque sensor in 3-D: the model without a tip tracker.

From the 6-DoF wrist pose, the wrist wrench (fx, fy, fz, mx, my, mz: the force, N, and the
moment about the wrist point, N m, that the robot applies to the shaft), the calibrated port
and the nominal EI (derive/wrench/threed.py, generated/wrench/c/flexjac_wrench3d_batch.c):
the bending plane span(p_p - p_w, f), a and F_p/EI by the planar wrench inversion in it
(eq. 18 and the wrist's normal force R_w = F_p (L - a)/L), then the tip pose (eq. 6; its frame
the wrist sensor's frame parallel-transported along the torsion-free shaft), the tip force and
J = d p_tip / d p_wrist (3x3, world, port and F_p/EI held).  The pinned wrist carries no
moment: a wrist moment far beyond its noise is flagged.  A straight shaft needs no special
path: f normal to nothing gives the 3-D lever about the calibrated port.

Frames: poses in the world (the dataset contract: unit quaternions scalar last, sensor ->
world, sensor +z along the shaft toward the tip).  The wrench in the world frame
(``frame="world"``, the dataset contract's 3-D wrench columns) or in the wrist sensor's frame
(``frame="sensor"``: as a wrist F/T sensor reads it, f_world = R(q_w) f; its origin is the
wrist point).  SI units.  One configuration, or a batch with a leading axis N.

The computation is generated C only (flexjac._wrench3d, csrc/flexjac_wrench3d_ext.c, the SIMD
loop and its one-row function); this module checks the inputs it refuses and writes the flags'
reasons (derive/wrench/wrench.py's, from the artifact's manifest).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from flexjac._runtime import validate as V
from flexjac._runtime.errors import BuildError, FlexionError, StaleBuildError, reraise_interrupt
from flexjac._runtime.once import on_first_use
from flexjac.wrench.api import MOMENT_SD_N_M, MOMENT_SIGMAS, backend

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

#: The wrench's frame: the world's, or the wrist sensor's (the kernel's 0/1 ``sensor`` input).
FRAMES = {"world": 0.0, "sensor": 1.0}
#: The dataset contract's unit quaternion: norm 1 within this (flexjac.dataset.threed).
QUATERNION_NORM_TOL = 1e-6
#: Columns of the kernel's output row (derive/wrench/threed.py's KERNEL_OUT), checked at load.
_J, _A, _C, _FP, _YA, _TIP, _FT, _FAX, _N, _B, _M, _RES = (
    slice(0, 9), 9, 10, 11, 12, slice(13, 20), slice(20, 23), 23, slice(24, 27), slice(27, 30),
    slice(30, 33), 33)


@dataclass(frozen=True, slots=True)  # slots: flexjac._wrench3d writes them (a single call)
class WrenchEstimate3D:
    """The 3-D model recovered from the wrist pose, the 6-axis wrist wrench and the port.

    Every field has the leading batch axis of the inputs (none for one configuration).
    World frame, SI units, whatever the wrench's frame was.

    Attributes
    ----------
    model : str
        "pinned" (the paper's spherical wrist pin).
    port_arc_length : ndarray, shape () or (N,)
        a, m: wrist to port along the shaft (eq. 18 in the bending plane).
    port_force_over_ei : ndarray, shape () or (N,)
        F_p/EI >= 0, 1/m^2: the port pushes the shaft along -in_plane_normal.
    port_force : ndarray, shape () or (N,)
        F_p, N (nominal EI).
    port_deflection : ndarray, shape () or (N,)
        y_m(a), m (eq. 10; <= 0 along in_plane_normal).
    tip_pose : ndarray, shape (7,) or (N, 7)
        Predicted (x, y, z, qx, qy, qz, qw): the tip p_w + L e (eq. 6) and its frame, the
        wrist sensor's measured frame parallel-transported along the shaft (unit, scalar last).
    tip_force : ndarray, shape (3,) or (N, 3)
        The force on the tip from the environment, N (force balance, its axial part included).
    tip_force_axial : ndarray, shape () or (N,)
        Its component along the chord e, N.
    in_plane_normal : ndarray, shape (3,) or (N, 3)
        n, the unit deflection direction in the bending plane (the transverse wrist force's
        direction); 0 for a shaft the wrench shows straight (no plane).
    plane_normal : ndarray, shape (3,) or (N, 3)
        b = e x n, the bending plane's unit normal (0 where n is).
    wrist_moment : ndarray, shape (3,) or (N, 3)
        The measured wrist moment in the world frame, N m (0 for a pinned wrist: a check).
    wrist_tangent_residual : ndarray, shape () or (N,)
        rad >= 0: the angle between the measured wrist tangent (the sensor's +z) and the
        model's (eq. 13 in the bending plane).  The inversion does not use the wrist
        orientation but for the tip frame's roll, so this checks it.
    jacobian : ndarray, shape (3, 3) or (N, 3, 3)
        J[i, j] = d p_tip[i] / d p_wrist[j], world, port and F_p/EI held (NaN for flagged
        rows).
    valid : ndarray of bool, shape () or (N,)
    reason : ndarray of str, shape () or (N,)
        Why a row is flagged ("" where valid).
    """

    model: str
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    port_force: np.ndarray
    port_deflection: np.ndarray
    tip_pose: np.ndarray
    tip_force: np.ndarray
    tip_force_axial: np.ndarray
    in_plane_normal: np.ndarray
    plane_normal: np.ndarray
    wrist_moment: np.ndarray
    wrist_tangent_residual: np.ndarray
    jacobian: np.ndarray
    valid: np.ndarray
    reason: np.ndarray


@on_first_use
def _kernel():
    """(flexjac._wrench3d, WrenchEstimate3D's layout): the binding, checked against the shipped
    generated/wrench (its kernel's file hash, its output columns, the result's fields)."""
    try:
        from flexjac import _wrench3d
    except ImportError as exc:
        reraise_interrupt(exc)
        raise BuildError("flexjac._wrench3d (the 3-D wrench inversion) is not built: it needs gcc "
                         f"and libmvec at install time (`make install`): {exc}") from None
    meta = backend().manifest["model_meta"].get("pinned_kernel_3d", {})
    digest = backend().manifest["files"].get(meta.get("c_source", ""))
    names = tuple(f.name for f in WrenchEstimate3D.__dataclass_fields__.values())
    if digest != _wrench3d.source_hash or _wrench3d.n_out != len(meta.get("outputs", ())) \
            or names != _wrench3d.fields:
        raise StaleBuildError("flexjac._wrench3d was built from another generated/wrench: run "
                              "`make install`")
    return _wrench3d, _wrench3d.layout(WrenchEstimate3D, names), meta


_NO_REASON = np.str_("")


def _positive(x, name: str, unit: str) -> float:
    if type(x) is float and 0.0 < x < math.inf:
        return x
    value = V._number(x, name)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0 ({unit}), got {x!r}")
    return value


def _sensor(frame) -> float:
    flag = FRAMES.get(frame) if isinstance(frame, str) else None
    if flag is None:
        raise ValueError(f"frame must be 'world' or 'sensor' (the wrench's frame), not {frame!r}")
    return flag


def _checked(wrist_pose, wrist_wrench, port_position, where: str):
    """The inputs as C-contiguous float64 rows, refused with a ValueError naming the argument."""
    if port_position is None:
        why = backend().manifest["model_meta"]["reasons"]["no_port"]
        raise ValueError(f"{where}: port_position is required: {why}")
    wrist, bw = V.rows(wrist_pose, "wrist_pose", 7)
    wr, bf = V.rows(wrist_wrench, "wrist_wrench", 6)
    port, bp = V.rows(port_position, "port_position", 3)
    counts = [(k, len(arr)) for k, arr, b in (("wrist_pose", wrist, bw), ("wrist_wrench", wr, bf),
                                               ("port_position", port, bp)) if b]
    for name, count in counts[1:]:
        if count != counts[0][1]:
            raise ValueError(f"{where}: {counts[0][0]} has {counts[0][1]} rows but {name} has {count}")
    n = counts[0][1] if counts else 1
    norm = np.linalg.norm(wrist[:, 3:], axis=1)
    bad = np.flatnonzero(~(np.abs(norm - 1.0) <= QUATERNION_NORM_TOL))
    if bad.size:
        at = f" row {bad[0]}," if bw else ""
        raise ValueError(f"{where}: wrist_pose{at} columns 3-6 (qx, qy, qz, qw): the quaternion's "
                         f"norm {float(norm[bad[0]])!r} is not 1 within {QUATERNION_NORM_TOL!r} "
                         "(unit quaternions, scalar last, are the dataset contract)")
    wrist = np.ascontiguousarray(np.broadcast_to(wrist, (n, 7)))
    wr = np.ascontiguousarray(np.broadcast_to(wr, (n, 6)))
    port = port[0] if not bp else port
    return wrist, wr, port, bool(bw or bf or bp)


def _reasons(status: np.ndarray, moment: np.ndarray, sd: float, sigmas: float, meta: dict) -> np.ndarray:
    text = backend().manifest["model_meta"]["reasons"]
    table = [""] * (max(meta["status"].values()) + 1)
    for key, code in meta["status"].items():
        table[code] = text.get(key, "") if key != "valid" else ""
    reason = np.array(table, dtype=object)[status]
    for k in np.flatnonzero(status == meta["status"]["moment"]):
        reason[k] = (f"{text['moment']} (|m_w| = {float(np.linalg.norm(moment[k])):.3g} N m > "
                     f"{sigmas:g} x {sd:.3g} N m)")
    return reason.astype(str)


def _from_rows(out: np.ndarray, status: np.ndarray, sd: float, sigmas: float, meta: dict,
               batched: bool) -> WrenchEstimate3D:
    """The estimate from the kernel's rows (N, K) and statuses."""
    valid = status == 0
    reason = np.zeros(len(out), "<U1") if valid.all() else _reasons(status, out[:, _M], sd, sigmas, meta)
    J = out[:, _J].reshape(-1, 3, 3)
    if not valid.all():
        J = J.copy()
        J[~valid] = np.nan
    s = (lambda x: x) if batched else (lambda x: x[0])
    return WrenchEstimate3D("pinned", s(out[:, _A]), s(out[:, _C]), s(out[:, _FP]), s(out[:, _YA]),
                            s(out[:, _TIP]), s(out[:, _FT]), s(out[:, _FAX]), s(out[:, _N]),
                            s(out[:, _B]), s(out[:, _M]), s(out[:, _RES]), s(J), s(valid), s(reason))


def estimate_from_wrench_3d(wrist_pose: ArrayLike, wrist_wrench: ArrayLike,
                            port_position: ArrayLike | None, length: float, ei: float, *,
                            frame: str = "world", moment_sd: float = MOMENT_SD_N_M,
                            moment_sigmas: float = MOMENT_SIGMAS) -> WrenchEstimate3D:
    """The 3-D model from the 6-DoF wrist pose, the 6-axis wrist wrench and the calibrated port.

    Parameters
    ----------
    wrist_pose : array_like, shape (7,) or (N, 7)
        (x, y, z, qx, qy, qz, qw): position m, unit quaternion scalar last, sensor -> world,
        sensor +z along the shaft toward the tip.
    wrist_wrench : array_like, shape (6,) or (N, 6)
        (fx, fy, fz, mx, my, mz): the force (N) and the moment about the wrist point (N m) the
        robot applies to the shaft, in ``frame``.
    port_position : array_like, shape (3,) or (N, 3)
        The calibrated port, m, world.  Required: without it the wrench cannot locate the port.
    length : float
        Shaft length L, m (> 0).
    ei : float
        Nominal bending stiffness EI, N m^2 (> 0): the wrench gives F_p, the model F_p/EI.
    frame : {"world", "sensor"}, default "world"
        The wrench's frame: the world's (the dataset contract's columns) or the wrist sensor's
        (f_world = R(q_w) f, m likewise; the sensor's origin is the wrist point).
    moment_sd : float, default MOMENT_SD_N_M
        The moment noise per axis, N m: a row whose |m_w| exceeds moment_sigmas times it is
        flagged (the wrist transmits a moment: it is not pinned).
    moment_sigmas : float, default 5
        How many moment_sd |m_w| may reach (> 0).

    Returns
    -------
    WrenchEstimate3D
        The predicted tip pose, J (3x3), the loads; flagged rows carry ``reason`` (NaN J).

    Raises
    ------
    ValueError
        Malformed input, named by argument (shapes, non-finite numbers, row counts, a wrist
        quaternion whose norm is not 1 within 1e-6), a missing port_position, length, ei,
        moment_sd or moment_sigmas not a finite number > 0, an unknown frame.
    BuildError
        flexjac._wrench3d is not built.
    """
    sensor = _sensor(frame)
    ext, layout, meta = _kernel()
    if type(wrist_pose) is np.ndarray and wrist_pose.ndim == 1:  # the thin path (its None: flagged)
        est = ext.pinned_one(layout, _NO_REASON, wrist_pose, wrist_wrench, port_position, length,
                             ei, sensor, moment_sd, moment_sigmas)
        if est is not None:
            return est
    where = "estimate_from_wrench_3d"
    length = _positive(length, "length", "m")
    ei = _positive(ei, "ei", "N m^2")
    sd = _positive(moment_sd, "moment_sd", "N m")
    sigmas = _positive(moment_sigmas, "moment_sigmas", "standard deviations")
    res = None
    if type(wrist_pose) is np.ndarray and wrist_pose.ndim == 2:
        res = ext.pinned_batch(wrist_pose, wrist_wrench, port_position, length, ei, sensor, sigmas * sd)
        batched = True
    if res is None:
        wrist, wr, port, batched = _checked(wrist_pose, wrist_wrench, port_position, where)
        if not batched:  # the one-row function, as for float64 arrays: the same bits
            est = ext.pinned_one(layout, _NO_REASON, wrist[0], wr[0], port, length, ei, sensor, sd,
                                 sigmas)
            if est is not None:
                return est
        res = ext.pinned_batch(wrist, wr, port, length, ei, sensor, sigmas * sd) if len(wrist) \
            else (np.empty((0, ext.n_out)), np.empty(0, np.int32))  # an empty batch
    out, status = res
    return _from_rows(out, status, sd, sigmas, meta, batched)


def _c_entry():
    """estimate_from_wrench_3d as the C entry of flexjac._wrench3d (flexjac._runtime.entry: the
    common call without entering the Python function; bench row 15), or the Python function
    where the binding is not built or is stale (its first call then says why)."""
    from flexjac._runtime.errors import ArtifactError, MissingExtraError

    try:
        ext, layout, _ = _kernel()
    except (ArtifactError, BuildError, StaleBuildError, MissingExtraError):
        return _estimate_from_wrench_3d
    from flexjac._runtime.entry import c_entry

    return c_entry(ext.public, _estimate_from_wrench_3d, 0, __name__,
                   extra=(layout, _NO_REASON, MOMENT_SIGMAS), tol="moment_sd")


_estimate_from_wrench_3d = estimate_from_wrench_3d
if not TYPE_CHECKING:  # type checkers see the Python function, with its hints
    estimate_from_wrench_3d = _c_entry()


def flexion_jacobian_from_wrench_3d(wrist_pose: ArrayLike, wrist_wrench: ArrayLike,
                                    port_position: ArrayLike | None, length: float, ei: float,
                                    **kw) -> np.ndarray:
    """J = d p_tip / d p_wrist (3x3 or (N, 3, 3), world, port and F_p/EI held) from the wrench.

    Raises
    ------
    FlexionError
        A flagged configuration (its reason in the message).
    ValueError
        Malformed input, as :func:`estimate_from_wrench_3d`.
    """
    est = estimate_from_wrench_3d(wrist_pose, wrist_wrench, port_position, length, ei, **kw)
    raise_flagged(est)
    return est.jacobian


def raise_flagged(est) -> None:
    """A FlexionError naming the first flagged row of ``est`` and its reason."""
    valid = np.atleast_1d(est.valid)
    if not valid.all():
        i = int(np.argmax(~valid))
        raise FlexionError(f"configuration {i}: {np.atleast_1d(est.reason)[i]}")
