"""The 3-D model at run time: bending in any plane, 6-DoF poses, J and the orientation Jacobian.

A thin runtime over the generated artifact ``generated/threed`` (derived in derive/threed,
docs/model-3d.md), through its compiled binding ``flexjac._threed``: one checked C entry point
per configuration, a SIMD loop for batches.  The path codes, refusals and thresholds are the
generated ``decide.py``'s (derive/threed/decisions.py): :data:`PATHS`.

Conventions (every function).  World frame, SI units.  A pose is (x, y, z, qx, qy, qz, qw):
position m and a unit quaternion **scalar last** (scipy ``as_quat``, ROS) rotating the sensor
frame into the world, the sensor's +z along the shaft tangent from the wrist toward the tip
(shared/spec/dataset.md, "3-D sessions"); shape (7,) or (N, 7).  Jacobians: J[i, j] =
d p_tip[i] / d p_wrist[j] (3, 3) or (N, 3, 3), the port fixed; W[i, j] = the tip frame's angular
velocity (world, rad/m) per unit wrist velocity along world axis j.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal, overload

import numpy as np

from flexjac import _threed as _c
from flexjac._runtime import artifact as _artifact
from flexjac._runtime import noise as _noise
from flexjac._runtime import validate as V
from flexjac._runtime.batch_args import into
from flexjac._runtime.constants import BENDING_TOL
from flexjac._runtime.entry import c_entry
from flexjac._runtime.errors import FlexionError, StaleBuildError
from flexjac._runtime.once import on_first_use
from flexjac.threed import inputs as I
from flexjac.threed.port_given import forward_3d, lever_jacobian_3d
from flexjac.threed.results import Estimate3D, FlexionInfo3D, ForwardResult3D

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["Estimate3D", "FlexionInfo3D", "ForwardResult3D", "PATHS", "estimate_3d",
           "flexion_jacobian_3d", "forward_3d", "lever_jacobian_3d", "orientation_jacobian",
           "path_reason"]

_FAST = _c.jacobian


@on_first_use
def _artifact3d():
    """The shipped artifact, every file checked; the binding must be built from it."""
    art = _artifact.load(_artifact.shipped("threed"))
    files = art.manifest["files"]
    for rel, built in (("c/flexjac_threed.c", _c.source_hash), ("c/flexjac_threed_api.c", _c.api_hash),
                       ("c/flexjac_threed_batch.c", _c.batch_hash)):
        if files.get(rel) != built:
            raise StaleBuildError(f"flexjac._threed was built from another {rel} than "
                                  f"{art.folder / rel}: run `make install`")
    return art


def _layout() -> tuple[dict[str, int], int, dict[str, int]]:
    """Where each output block starts in a pipeline row, the row's width, and each estimate
    entry's column: read from the manifest's C API layout (derive/threed/c_api.py), the one
    definition the generated C and its header were printed from."""
    api = _artifact3d().manifest["c_api"]
    start, width = {}, 0
    for name, size in api["blocks"]:
        start[name], width = width, width + size
    if width != _c.n_out or start.get("estimate", -1) + _c.n_estimate != width:
        raise StaleBuildError(f"flexjac._threed returns {_c.n_out} outputs per row, the manifest "
                              f"{width}: run `make install`")
    return start, width, {name: k for k, name in enumerate(api["estimate"])}


# at import: a stale build is an error here, not a wrong number later
_BLOCK, _N_OUT, _EST_COLUMN = _layout()
_J, _W, _W_REG = _BLOCK["J"], _BLOCK["W"], _BLOCK["W_reg"]
_J_TIP, _W_TIP, _EST = _BLOCK["J_tip_held"], _BLOCK["W_tip_held"], _BLOCK["estimate"]


def _decide():
    return _artifact3d().decide


#: (code, constant, name, valid, reason): the generated path table (derive/threed/decisions.py).
PATHS: tuple[tuple[int, str, str, bool, str], ...] = _decide().PATHS


def path_reason(code: int) -> str:
    """The sentence of a path code or refusal (the generated C's)."""
    return _c.reason(int(code))


# --- errors ------------------------------------------------------------------------------------
def _refusal_error(code: int, where: str, wrist, tip, rows: np.ndarray, batched: bool,
                   port_hint=None) -> ValueError:
    """A ValueError for a refused configuration, naming the argument, the first refused row,
    the columns, and how many rows were refused (``rows``: every refused row)."""
    d = _decide()
    row = int(rows[0])
    more = (f" ({rows.size} rows refused; return_info=True answers the others and flags "
            "these)") if rows.size > 1 else ""
    if code == -4:  # not finite: V.rows words it (argument, row, column)
        for arr, name in ((wrist, "wrist_pose"), (tip, "tip_pose"), (port_hint, "port_hint")):
            if arr is not None:
                try:
                    V.rows(arr if batched else arr[0], name, arr.shape[1])
                except ValueError as exc:
                    return ValueError(f"{where}: {exc}{more}")
    argument = next((r[2] for r in d.REFUSALS if r[0] == code), "")
    at = f" row {row}," if batched else ""
    if argument in ("wrist_pose", "tip_pose") and code != -5:
        q = (wrist if argument == "wrist_pose" else tip)[row, 3:]
        return ValueError(f"{where}: {argument}{at} columns 3-6 (qx, qy, qz, qw): the quaternion's "
                          f"norm {float(np.linalg.norm(q))!r} is not 1 within {d.QUATERNION_NORM_TOL!r} "
                          "(within it a quaternion is renormalized: 4-decimal and float32 output are "
                          f"accepted; beyond it the row is no rotation){more}")
    if argument:
        return ValueError(f"{where}: {argument}{at}: {path_reason(code)}{more}")
    return ValueError(f"{where}:{at} {path_reason(code)}{more}")


def _scalar_first(wrist, tip, codes, where: str) -> None:
    """Refuse (ValueError) poses whose quaternions look scalar first: only where some row is
    not on the flexion path (a scalar-first batch has none there), so the common call pays one
    test; the rule is I.scalar_first's, its angle the generated SCALAR_FIRST_ANGLE."""
    if not codes.any():
        return
    argument = I.scalar_first(wrist, tip, codes, float(_decide().SCALAR_FIRST_ANGLE))
    if argument is not None:
        raise ValueError(
            f"{where}: {argument} columns 3-6 look scalar first (qw, qx, qy, qz): read as (qx, qy, "
            f"qz, qw) the sensor's +z is more than {float(_decide().SCALAR_FIRST_ANGLE)!r} rad from "
            "the chord in most rows, reordered it is within that in every row.  flexjac takes quaternions "
            "scalar last (scipy as_quat, ROS): reorder the columns, e.g. pose[..., [0, 1, 2, 4, 5, 6, 3]]")


def _run(wrist_pose, tip_pose, length, port_hint, sign_hint, bending_tol, width, where, workers=1,
         out=None, keep=False, rows_flagged=False):
    """(rows (N, width), codes, batched, inputs); a caller's ``out`` (the 3x3 blocks' shape) is
    checked and, where the J block starts the layout (width 9), filled by the C directly.
    ``inputs`` = (wrist, tip, length, port_hint, sign_hint, bending_tol) as the C read them; with
    ``keep`` and a batch, wrist and tip are copies the C made of them in the same pass (the
    caller's arrays may change after the call).  ``rows_flagged``: a row the C refuses (codes <
    0: not finite, a quaternion beyond the tolerance, ...) is that row's code, NaN outputs,
    not an error (return_info); the call's own arguments are still checked."""
    wrist, tip, batched = I.poses(wrist_pose, tip_pose, where)
    length = I.positive_scalar(length, "length")
    tol = I.nonnegative_scalar(bending_tol, "bending_tol")
    ph = I.hint(port_hint, "port_hint", len(wrist), finite=not rows_flagged)
    sh = I.sign_hint(sign_hint)
    direct = None
    if out is not None:
        I.out_array(out, (len(wrist), 3, 3) if batched else (3, 3), where,
                    {"wrist_pose": wrist_pose, "tip_pose": tip_pose, "port_hint": port_hint,
                     "sign_hint": sign_hint})
        direct = out if width == 9 else None
    copies = np.empty((2, len(wrist), 7)) if keep and batched else None
    out, codes = _c.pipeline(wrist, tip, length, ph, sh, tol, width, workers, direct, copies)
    out = out.reshape(len(wrist), width)
    if rows_flagged and ph is not None:
        # a row's NaN hint is that row's refusal even where the SIMD loop did not read it (the
        # checked entry point refuses it), as the plain call refuses it for the whole batch
        bad = ~np.isfinite(ph).all(axis=1)
        if bad.any():
            bad = np.broadcast_to(bad, codes.shape)
            codes[bad] = next(r[0] for r in _decide().REFUSALS if r[1] == "NONFINITE_INPUT")
            out[bad] = np.nan
    _scalar_first(wrist, tip, codes, where)
    if not rows_flagged:
        _raise_refused(codes, where, wrist, tip, batched, ph)
    if copies is not None:
        wrist, tip = copies
    return out, codes, batched, (wrist, tip, length, ph, sh, tol)


def _raise_refused(codes, where, wrist, tip, batched, ph, first_row=0):
    """The refusal of the first refused row (codes < 0) as a ValueError; ``codes`` are rows
    ``first_row``.. of ``wrist`` and ``tip``."""
    if codes.any():  # the common batch is all 0: one pass instead of a comparison and a pass
        refused = codes < 0
        if refused.any():
            rows = np.flatnonzero(refused) + first_row
            raise _refusal_error(int(codes[rows[0] - first_row]), where, wrist, tip, rows, batched, ph)


#: Estimate3D's fields read from a pipeline row: (field, column of the row, width: 1 a scalar, 3
#: a world vector's x, y, z, adjacent in the layout).  The one table _estimate and the C entry's
#: return_info (csrc/flexjac_threed_ext.c, fast_info) read; path_code and valid follow them.
_EST_FIELDS = tuple(
    (field, _EST + _EST_COLUMN[entry if width == 1 else entry + "_x"], width)
    for field, entry, width in (
        ("port_arc_length", "port_arc_length", 1), ("port_force_over_ei", "port_force_over_ei", 1),
        ("port_position", "port", 3), ("plane_normal", "plane_normal", 3),
        ("chord_direction", "chord_direction", 3), ("in_plane_normal", "in_plane_normal", 3),
        ("plane_residual", "plane_residual", 1), ("plane_definition", "plane_definition", 1),
        ("twist", "twist", 1), ("slope_difference", "slope_difference", 1),
        ("port_deflection", "port_deflection", 1)))


def _estimate(out: np.ndarray, codes: np.ndarray, batched: bool) -> Estimate3D:
    pick = (lambda x: x) if batched else (lambda x: x[0])
    fields = {name: pick(out[:, k:k + 3].copy() if width == 3 else out[:, k].copy())
              for name, k, width in _EST_FIELDS}
    return Estimate3D(**fields, path_code=pick(codes.astype(int)), valid=pick(codes == 0))


#: Rows per pipeline call of a batch's estimate: a multiple of the C's chunk (128 rows), so every
#: row meets the SIMD loop in the same chunk as in one call over the batch (the same bits), and
#: few enough that the (rows, 67) pipeline block stays small (9 MB) beside the estimate itself.
_ESTIMATE_BLOCK = 1 << 14


def _estimate_blocks(inputs, workers: int, where: str, codes=None) -> Estimate3D:
    """A batch's Estimate3D, its fields filled block by block from the full pipeline: never the
    (N, 67) rows at once.  ``codes``: the path codes of the call the estimate belongs to (its
    path_code and valid); None: this run's, its refusals raised."""
    wrist, tip, length, ph, sh, tol = inputs
    n = len(wrist)
    fields = {name: np.empty((n, 3) if width == 3 else n) for name, _, width in _EST_FIELDS}
    run_codes = np.empty(n, np.int32) if codes is None else None
    step = _ESTIMATE_BLOCK * max(1, workers)
    for i0 in range(0, n, step):
        i1 = min(n, i0 + step)
        h = ph if ph is None or len(ph) == 1 else ph[i0:i1]
        out, c = _c.pipeline(wrist[i0:i1], tip[i0:i1], length, h, sh, tol, _N_OUT, workers)
        if run_codes is not None:
            run_codes[i0:i1] = c
        out = out.reshape(i1 - i0, _N_OUT)
        for name, k, width in _EST_FIELDS:
            fields[name][i0:i1] = out[:, k:k + 3] if width == 3 else out[:, k]
        del out  # freed before the next block's rows are made
    if run_codes is not None:  # refused after every block: the error counts every refused row
        _scalar_first(wrist, tip, run_codes, where)
        _raise_refused(run_codes, where, wrist, tip, True, ph)
    codes = run_codes if codes is None else codes
    return Estimate3D(**fields, path_code=codes.astype(int), valid=codes == 0)


def _later_estimate(wrist, tip, length, ph, sh, tol, workers, codes) -> Estimate3D:
    """FlexionInfo3D.estimate of a batch, made when first read (results.FlexionInfo3D)."""
    return _estimate_blocks((wrist, tip, length, ph, sh, tol), workers, "flexion_jacobian_3d", codes)


def _kept(arr, given):
    """``arr`` (the port_hint as the C read it) kept for a later estimate: a copy where it is the
    caller's own array (or a view of it), so that changing that array after the call cannot
    change the estimate; the array itself where the conversion made it."""
    if arr is None or (arr.flags.owndata and arr is not given):
        return arr
    return arr.copy()


def _matrices(out, offset, batched):
    M = out[:, offset:offset + 9].reshape(-1, 3, 3)
    return M if batched else M[0]


def _raise_invalid(codes, batched, where):
    if not codes.any():  # every row the flexion path (code 0): the common case, no table lookup
        return
    d = _decide()
    bad = np.flatnonzero(~d.path_valid(codes).astype(bool))
    if bad.size:
        k = int(bad[0])
        at = f"configuration {k}" if batched else "the configuration"
        more = f" (and {bad.size - 1} more)" if bad.size > 1 else ""
        raise FlexionError(f"{where}: {at}{more}: {path_reason(int(codes[k]))}")


# --- the public API ----------------------------------------------------------------------------
# The Python implementations keep the public names (messages, tracebacks); the public objects
# are their C entries (flexjac._runtime.entry.c_entry, at the end of this section).
# The overloads tell type checkers what return_info returns (typing only).
@overload
def flexion_jacobian_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                        port_hint: ArrayLike | None = ..., sign_hint: ArrayLike | None = ...,
                        return_info: Literal[False] = ..., bending_tol: float = ..., held: str = ...,
                        workers: int = ..., out: np.ndarray | None = ...,
                        noise: _noise.TrackerNoise | str | None = ...) -> NDArray[np.float64]: ...
@overload
def flexion_jacobian_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                        port_hint: ArrayLike | None = ..., sign_hint: ArrayLike | None = ...,
                        return_info: Literal[True], bending_tol: float = ..., held: str = ...,
                        workers: int = ..., out: np.ndarray | None = ...,
                        noise: _noise.TrackerNoise | str | None = ...
                        ) -> tuple[NDArray[np.float64], FlexionInfo3D]: ...
@overload
def flexion_jacobian_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                        port_hint: ArrayLike | None = ..., sign_hint: ArrayLike | None = ...,
                        return_info: bool = ..., bending_tol: float = ..., held: str = ...,
                        workers: int = ..., out: np.ndarray | None = ...,
                        noise: _noise.TrackerNoise | str | None = ...
                        ) -> NDArray[np.float64] | tuple[NDArray[np.float64], FlexionInfo3D]: ...
def flexion_jacobian_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                        port_hint: ArrayLike | None = None, sign_hint: ArrayLike | None = None,
                        return_info: bool = False, bending_tol: float = BENDING_TOL,
                        held: str = "port", workers: int = 1,
                        out: np.ndarray | None = None,
                        noise: _noise.TrackerNoise | str | None = None
                        ) -> NDArray[np.float64] | tuple[NDArray[np.float64], FlexionInfo3D]:
    """J = d p_tip / d p_wrist (3x3, world frame) from 6-DoF wrist and tip poses, port fixed.

    The pipeline of docs/model-3d.md: the bending plane by least squares over the chord and both
    tangents, eqs. (8)-(14) in it, then the closed-form J (section 4), as generated C.

    Parameters
    ----------
    wrist_pose, tip_pose : array_like, shape (7,) or (N, 7)
        (x, y, z, qx, qy, qz, qw): position m, unit quaternion scalar last, sensor -> world,
        sensor +z along the shaft tangent toward the tip.  One of them may be a single pose.
    length : float
        Shaft length L, m (> 0).
    port_hint : array_like, shape (3,) or (N, 3), optional
        The port, m, world: where the poses cannot locate it (straight shaft, port estimate
        outside (0, L), J not finite) J is the 3-D lever about it (eq. 17 in 3-D; path codes 1-3).
    sign_hint : array_like, shape (3,), optional
        World direction choosing the sign of the plane normal (default +z, +x where +z is along
        the shaft).  J does not depend on it; refused (ValueError) along the shaft.
    return_info : bool, default False
        Also return a :class:`FlexionInfo3D`; rows without a Jacobian are NaN and flagged there,
        a refused row (not finite, a quaternion beyond the tolerance, ...) too, with its
        refusal code: no batch fails for one row.  J is the plain call's, bit for bit.
        For a batch, ``info.estimate`` is made when first
        read (the full pipeline, about five times the J loop's cost), from copies of the poses
        taken during the call: the call itself stays within 2x the plain call in time and
        memory (docs/performance.md).
    bending_tol : float, default BENDING_TOL
        |slope difference| at or below which the shaft counts as straight.
    held : {"port", "tip"}, default "port"
        What is held during the wrist motion: F_p/EI (the paper's reading) or F_t/EI.
    workers : int, default 1
        Threads for a batch (as scipy's ``workers``: -1 every CPU).  The rows are split into
        contiguous ranges, at least 8192 rows each (fewer rows, fewer threads); every row's
        result is the same whatever the count.  A single configuration ignores it.  One pose
        and the batch of one give the same bits; a row inside a longer batch meets the SIMD
        loop in another lane and can differ from them in the last bits (within 1e-13 of the
        largest entry).
    out : ndarray, shape (3, 3) or (N, 3, 3), optional
        A writeable C-contiguous float64 array to receive J (numpy's ``out``), returned in its
        place; no new array, so a batch repeated into the same buffer skips the allocation and
        first-touch page faults.  It may not share memory with an input; after an error its
        contents are unspecified.
    noise : flexjac.TrackerNoise or str, optional
        The tracker's noise (or a preset's name: "liberty", "aurora"), checked here.  J,
        the path codes and the info do not depend on it yet: it is the input of the per-call
        convergence bound and the statistical straight test (docs/noise.md).

    Returns
    -------
    J : ndarray, shape (3, 3) or (N, 3, 3)
        J[i, j] = d p_tip[i] / d p_wrist[j], world axes (x, y, z), port and load direction fixed.
    info : FlexionInfo3D
        Only with ``return_info=True``.

    Raises
    ------
    FlexionError
        A configuration with no Jacobian (path codes 4-11), without return_info.
    ValueError
        Malformed input: shapes, length <= 0, bending_tol < 0, a workers that is no thread count,
        an out of the wrong kind or sharing memory with an input, a noise that is no TrackerNoise
        or preset name, quaternions that look scalar first (a batch of two or more, judged by most
        rows: the message says so).  Without return_info also a row's problem (the message names
        the argument, the first such row, its columns and the count): non-finite numbers, a
        quaternion whose norm is not 1 within QUATERNION_NORM_TOL = 1e-3 (within it the quaternion
        is divided by its norm: 4-decimal and float32 output pass), wrist and tip coinciding, a
        sign_hint along the shaft; with return_info each is that row's path code (negative: the
        refusal) and reason, NaN J, the other rows answered.
    """
    workers = I.workers(workers)
    if noise is not None:
        _noise.checked(noise)
    if port_hint is None and sign_hint is None and not return_info and held == "port" and out is None:
        J = _FAST(wrist_pose, tip_pose, length, bending_tol, 0)
        if J.__class__ is np.ndarray:
            return J
    offset = {"port": _J, "tip": _J_TIP}.get(held)
    if offset is None:
        raise ValueError(f"held must be 'port' or 'tip', not {held!r}")
    where = "flexion_jacobian_3d"
    rows, codes, batched, inputs = _run(wrist_pose, tip_pose, length, port_hint, sign_hint,
                                        bending_tol, offset + 9, where, workers, out,
                                        keep=return_info, rows_flagged=return_info)
    J = into(out, _matrices(rows, offset, batched))
    if not return_info:
        _raise_invalid(codes, batched, where)
        return J
    # J is the plain call's (the J loop); a batch's estimate, five times the J loop's cost in the
    # full pipeline, is made when read, from copies of the inputs (docs/performance.md)
    valid = _decide().path_valid(codes).astype(bool)
    if not batched:
        if out is None:  # its own array, as the C entry's answer of the same call
            J = J.copy()
        return J, FlexionInfo3D(int(codes[0]), bool(valid[0]),
                                _estimate(_run(wrist_pose, tip_pose, length, port_hint, sign_hint,
                                               bending_tol, _N_OUT, where, rows_flagged=True)[0],
                                          codes, False))
    wrist, tip, length, ph, sh, tol = inputs
    later = (_later_estimate, wrist, tip, length, _kept(ph, port_hint), sh, tol, workers, codes)
    return J, FlexionInfo3D(codes.astype(int), valid, later)


def orientation_jacobian(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                         reading: str = "exact", port_hint: ArrayLike | None = None,
                         sign_hint: ArrayLike | None = None, bending_tol: float = BENDING_TOL,
                         held: str = "port", workers: int = 1,
                         out: np.ndarray | None = None) -> NDArray[np.float64]:
    """W: the tip frame's angular velocity per unit wrist velocity (3x3, world), port fixed.

    Parameters
    ----------
    wrist_pose, tip_pose, length, port_hint, sign_hint, bending_tol, workers, out
        As in :func:`flexion_jacobian_3d` (``out`` receives W).
    reading : {"exact", "registration"}, default "exact"
        "exact": the forward model differentiated (a follows eq. 18, the tip slope changes);
        "registration": the paper's Discussion, only the registration of the fixed shape turns
        (W_reg, exact for out-of-plane motion and in-plane motion normal to the wrist-port line).
    held : {"port", "tip"}, default "port"
        F_p/EI or F_t/EI held ("registration" exists for "port" only).

    Returns
    -------
    W : ndarray, shape (3, 3) or (N, 3, 3)
        W[i, j] = omega_tip[i] (rad/s, world) per unit wrist velocity (m/s) along world axis j;
        dR_tip/dt = [omega_tip]x R_tip.  On the lever paths, -[u]x / d (u the unit wrist-to-port
        direction, d the distance).

    Raises
    ------
    FlexionError, ValueError
        As :func:`flexion_jacobian_3d`.
    """
    workers = I.workers(workers)
    offsets = {("exact", "port"): _W, ("registration", "port"): _W_REG, ("exact", "tip"): _W_TIP}
    offset = offsets.get((reading, held))
    if offset is None:
        raise ValueError(f"reading must be 'exact' or 'registration' (held='port' only), held 'port' or "
                         f"'tip'; got reading={reading!r}, held={held!r}")
    if port_hint is None and sign_hint is None and out is None:
        W = _FAST(wrist_pose, tip_pose, length, bending_tol, offset)
        if W.__class__ is np.ndarray:
            return W
    where = "orientation_jacobian"
    rows, codes, batched, _ = _run(wrist_pose, tip_pose, length, port_hint, sign_hint, bending_tol,
                                   offset + 9, where, workers, out)
    _raise_invalid(codes, batched, where)
    return into(out, _matrices(rows, offset, batched))


_flexion_jacobian_3d, _orientation_jacobian = flexion_jacobian_3d, orientation_jacobian
if not TYPE_CHECKING:  # type checkers see the Python functions, with their hints
    flexion_jacobian_3d = c_entry(_c.public, _flexion_jacobian_3d, _J, __name__, extra=(
        _c.layout(FlexionInfo3D, ("path_code", "valid", "make_estimate")),
        _c.layout(Estimate3D, tuple(f for f, _, _ in _EST_FIELDS) + ("path_code", "valid")),
        np.array([(k, width) for _, k, width in _EST_FIELDS], np.intc).tobytes()))
    orientation_jacobian = c_entry(_c.public, _orientation_jacobian, _W, __name__)


def estimate_3d(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                sign_hint: ArrayLike | None = None, bending_tol: float = BENDING_TOL,
                workers: int = 1) -> Estimate3D:
    """The bending plane, a, F_p/EI and the port from 6-DoF poses (docs/model-3d.md, section 3).

    Parameters
    ----------
    wrist_pose, tip_pose, length, sign_hint, bending_tol, workers
        As in :func:`flexion_jacobian_3d`.

    Returns
    -------
    Estimate3D
        Arrays with the poses' leading axis; ``path_code`` and ``valid`` say where the flexion
        model applies (the estimate of a straight shaft has no port: NaN or meaningless a).

    Raises
    ------
    ValueError
        As :func:`flexion_jacobian_3d`.
    """
    workers = I.workers(workers)
    wrist, tip, batched = I.poses(wrist_pose, tip_pose, "estimate_3d")
    if not batched:
        out, codes, _, _ = _run(wrist_pose, tip_pose, length, None, sign_hint, bending_tol, _N_OUT,
                                "estimate_3d")
        return _estimate(out, codes, False)
    inputs = (wrist, tip, I.positive_scalar(length, "length"), None, I.sign_hint(sign_hint),
              I.nonnegative_scalar(bending_tol, "bending_tol"))
    return _estimate_blocks(inputs, workers, "estimate_3d")
