"""The 3-D functions that take the port as given instead of recovering it from poses: the
forward model (:func:`forward_3d`, eq. 18 in the bending plane its load direction defines) and
the rigid lever (:func:`lever_jacobian_3d`, eq. 17 in 3-D), over generated/threed's functions
through the compiled binding.  Re-exported by :mod:`flexjac.threed`, whose conventions
(world frame, SI, scalar-last quaternions, J[i, j] = d p_tip[i] / d p_wrist[j]) they share.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal, overload

import numpy as np

from flexjac import _threed as _c
from flexjac._runtime import validate as V
from flexjac._runtime.errors import FlexionError
from flexjac.threed import inputs as I
from flexjac.threed.results import ForwardResult3D

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray


_FUNCS = {name: k for k, name in enumerate(_c.functions())}


def _evaluate(symbol: str, inputs: list[np.ndarray], n: int, n_out: int) -> np.ndarray:
    out = np.empty((n, n_out))
    _c.evaluate(_FUNCS[symbol], tuple(inputs), out)
    return out


def forward_3d(wrist_position: ArrayLike, port_position: ArrayLike, load_direction: ArrayLike,
               port_force_over_ei: ArrayLike, length: float, *, wrist_roll: ArrayLike = 0.0,
               held: str = "port") -> ForwardResult3D:
    """The 3-D forward model, port fixed: the wrist and tip poses of the bent shaft.

    Parameters
    ----------
    wrist_position, port_position : array_like, shape (3,) or (N, 3)
        m, world; 0 < |port - wrist| < length.
    load_direction : array_like, shape (3,) or (N, 3)
        Any vector not along the wrist-port line: the tip load's direction (its part normal to
        the chord acts); the bending plane contains it and the wrist-port line.
    port_force_over_ei : float or array_like, shape (N,)
        1/m^2: F_p/EI with held="port" (> 0 deflects the tip along +load_direction); with
        held="tip" the value is read as F_t/EI (F_t L = F_p a).
    length : float
        Shaft length L, m.
    wrist_roll : float or array_like, shape (N,), default 0
        rad, the wrist sensor's roll about the shaft (the mechanics leave it free); the tip frame
        is the wrist frame parallel-transported (torsion-free shaft).
    held : {"port", "tip"}
        Which force the fourth argument is.

    Returns
    -------
    ForwardResult3D
        wrist_pose, tip_pose (7,) or (N, 7); port_arc_length; port_position; both forces.

    Raises
    ------
    ValueError
        Malformed input, the port not strictly between wrist and L, a load along the
        wrist-port line (the plane is undefined).
    FlexionError
        Eq. (18) has no root (the force is too large for the small-deflection model).
    """
    if held not in ("port", "tip"):
        raise ValueError(f"held must be 'port' or 'tip', not {held!r}")
    pw, bw = V.rows(wrist_position, "wrist_position", 3)
    pp, bp = V.rows(port_position, "port_position", 3)
    m, bm = V.rows(load_direction, "load_direction", 3)
    n = I.common_rows({"wrist_position": (pw, bw), "port_position": (pp, bp),
                       "load_direction": (m, bm)}, "forward_3d", one_row_batches=True)
    length = I.positive_scalar(length, "length")
    force = V.per_row(port_force_over_ei, "port_force_over_ei", n)
    roll = V.per_row(wrist_roll, "wrist_roll", n)
    delta = pp - pw
    d = np.linalg.norm(delta, axis=1)
    cross = np.linalg.norm(np.cross(delta, m), axis=1)
    bad = np.flatnonzero(~((d > 0) & (d < length)))
    if bad.size:
        raise ValueError(f"forward_3d: row {bad[0]}: |port_position - wrist_position| = "
                         f"{float(d[bad[0]])!r} m is not in (0, length = {length!r})")
    bad = np.flatnonzero(~(cross > 1e-9 * d * np.linalg.norm(m, axis=1)))
    if bad.size:
        raise ValueError(f"forward_3d: row {bad[0]}: load_direction is zero or along the wrist-port "
                         "line: the bending plane is undefined")
    symbol = "flexjac_threed_forward_port_force" if held == "port" else "flexjac_threed_forward_tip_force"
    out = _evaluate(symbol, [pw, pp, m, force, np.array([[length]]), roll], n, 13)
    bad = np.flatnonzero(~(np.isfinite(out).all(axis=1) & (np.abs(out[:, 12]) < 1e-9)))
    if bad.size:
        raise FlexionError(f"forward_3d: row {bad[0]}: eq. (18) did not converge (force too large "
                           "for the small-deflection model)")
    batched = bw or bp or bm or np.ndim(port_force_over_ei) > 0 or np.ndim(wrist_roll) > 0
    arc = out[:, 11]
    f = force[:, 0]
    fp, ft = (f, f * arc / length) if held == "port" else (f * length / arc, f)
    pwb = np.broadcast_to(pw, (n, 3))
    wrist_pose = np.concatenate([pwb, out[:, 7:11]], axis=1)
    tip_pose = out[:, 0:7].copy()
    pick = (lambda x: x) if batched else (lambda x: x[0])
    return ForwardResult3D(pick(wrist_pose), pick(tip_pose), pick(arc.copy()),
                           pick(np.broadcast_to(pp, (n, 3)).copy()), pick(np.asarray(fp)),
                           pick(np.asarray(ft)))


@overload
def lever_jacobian_3d(wrist_position: ArrayLike, port_position: ArrayLike, length: float, *,
                      orientation: Literal[False] = ...) -> NDArray[np.float64]: ...
@overload
def lever_jacobian_3d(wrist_position: ArrayLike, port_position: ArrayLike, length: float, *,
                      orientation: Literal[True]) -> tuple[NDArray[np.float64], NDArray[np.float64]]: ...
@overload
def lever_jacobian_3d(wrist_position: ArrayLike, port_position: ArrayLike, length: float, *,
                      orientation: bool = ...) -> NDArray[np.float64] | tuple[NDArray[np.float64],
                                                                               NDArray[np.float64]]: ...
def lever_jacobian_3d(wrist_position: ArrayLike, port_position: ArrayLike, length: float, *,
                      orientation: bool = False) -> NDArray[np.float64] | tuple[NDArray[np.float64],
                                                                                 NDArray[np.float64]]:
    """The 3-D lever about the port (eq. 17 in 3-D): a rigid straight shaft through the port.

    Parameters
    ----------
    wrist_position, port_position : array_like, shape (3,) or (N, 3)
        m, world; distinct.
    length : float
        Shaft length L, m.
    orientation : bool, default False
        Also return W.

    Returns
    -------
    J : ndarray, shape (3, 3) or (N, 3, 3)
        I - (L/d)(I - u u^T), u the unit wrist-to-port direction, d the distance.
    W : ndarray, shape (3, 3) or (N, 3, 3)
        -[u]x / d (rad/m): the shaft's angular velocity per unit wrist velocity; with
        ``orientation=True`` only.

    Raises
    ------
    ValueError
        Malformed input, the port at the wrist, or the port so far from the wrist that the
        lever is not a finite number (d**2 overflows), as the planar lever_jacobian refuses it.
    """
    where = "lever_jacobian_3d"
    pw, bw = V.rows(wrist_position, "wrist_position", 3)
    pp, bp = V.rows(port_position, "port_position", 3)
    n = I.common_rows({"wrist_position": (pw, bw), "port_position": (pp, bp)}, where,
                      one_row_batches=True)
    length = I.positive_scalar(length, "length")
    with np.errstate(over="ignore"):  # an overflowing distance is refused below, by name
        d = np.linalg.norm(np.broadcast_to(pp, (n, 3)) - np.broadcast_to(pw, (n, 3)), axis=1)
    bad = np.flatnonzero(~(d > 1e-12 * length))
    if bad.size:
        raise ValueError(f"{where}: row {bad[0]}: port_position coincides with "
                         "wrist_position: no lever")
    out = _evaluate("flexjac_threed_lever_jacobian", [pw, pp, np.array([[length]])], n, 18)
    bad = np.flatnonzero(~np.isfinite(out).all(axis=1))
    if bad.size:  # d**2 overflowed: no number to give
        k = int(bad[0])
        raise ValueError(f"{where}: row {k}: port_position is too far from wrist_position "
                         f"(d = {float(d[k]):.3g} m): the lever Jacobian is not finite")
    J, W = out[:, :9].reshape(-1, 3, 3), out[:, 9:].reshape(-1, 3, 3)
    if not (bw or bp):
        J, W = J[0], W[0]
    return (J, W) if orientation else J
