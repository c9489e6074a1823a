"""Argument checks both truth rods share (planar :mod:`flexjac_truth.elastica`, 3-D
:mod:`flexjac_truth.elastica3d`); each raises the rod's own error class.  Imports only numpy.
"""

from __future__ import annotations

import numpy as np


def as_col(value: float | np.ndarray, n: int, name: str, error: type[ValueError]) -> np.ndarray:
    """``value`` (scalar or (n,)) as a new finite float array (n,); else raises ``error``."""
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(arr)):
        raise error(f"{name} must be finite")
    return arr


def shaft_columns(length: float | np.ndarray, ei: float | np.ndarray,
                  stiffness_scale: float | np.ndarray, distributed_load: float | np.ndarray,
                  n: int, error: type[ValueError]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(L [m], true stiffness kappa EI [N m^2], q [N/m]), each (n,), with L and kappa EI > 0."""
    length = as_col(length, n, "length", error)
    ei_eff = as_col(ei, n, "ei", error) * as_col(stiffness_scale, n, "stiffness_scale", error)
    q = as_col(distributed_load, n, "distributed_load", error)
    if np.any(length <= 0) or np.any(ei_eff <= 0):
        raise error("length and stiffness_scale * ei must be > 0")
    return length, ei_eff, q


def port_compliance(port_stiffness: float | np.ndarray | None, n: int, error: type[ValueError]) -> np.ndarray:
    """1 / k [m/N] (n,) of a port of stiffness k [N/m] (scalar or (n,)); 0 for a rigid port
    (``port_stiffness`` None or inf)."""
    if port_stiffness is None:
        return np.zeros(n)
    k = np.broadcast_to(np.asarray(port_stiffness, dtype=float), (n,))
    if np.any(~(k > 0)):
        raise error("port_stiffness must be > 0 (or None/inf for a rigid port)")
    return 1.0 / k


def check_reach(dist: np.ndarray, length: np.ndarray, error: type[ValueError]) -> None:
    """Raise ``error`` unless every port lies strictly between the wrist and the shaft's
    length: ``dist`` (n,) the wrist-to-port distances [m], ``length`` (n,) [m]."""
    bad = np.flatnonzero(~((dist > 1e-9 * length) & (dist < length * (1 - 1e-9))))
    if bad.size:
        i = bad[0]
        raise error(
            f"sample {i}: the port is {dist[i]:.6g} m from the wrist; it must lie strictly "
            f"between the wrist and the shaft length L = {length[i]:.6g} m, else the shaft "
            f"cannot pass through it ({bad.size} such sample(s))")
