"""What a user would otherwise write, for the same work: endpoint poses in, J_i out.

Every single-call implementation takes the wrist and tip poses as float64 (3,)
arrays and the length, and returns J_i as a float64 (2, 2) array, as
:func:`flexjac.flexion_jacobian` does.  Every batch implementation takes (N, 3)
arrays and returns (N, 2, 2).

- ``math_single``: the paper's formulas in plain Python ``math``: eqs. (9), (13),
  (14), (12), (11), (10), (8), then the appendix Jacobian in its corrected reading
  (docs/appendix-check.md: equal to the derivation to 6e-16).
- ``numpy_batch``: the same formulas vectorized with numpy over the batch.
- ``casadi_single`` / ``casadi_map``: the CasADi Function of the derived expressions
  (generated/casadi/flexjac_flexion_jacobian.casadi), called from Python, and its
  ``map`` over the batch.
- ``lambdify_single``: ``sympy.lambdify`` of the derived J (numpy backend, with
  ``cse=True``, which is faster than the default), called once per configuration.
- ``math_controller_step``: eq. (4) with J_r = I in plain Python on ``math_single``.
"""

from __future__ import annotations

import math

import numpy as np


def _math_J(xw, yw, thw, xt, yt, tht, L):
    """The paper's formulas for one configuration, floats in, four floats out."""
    phi = math.atan2(yt - yw, xt - xw)  # eq. (9)
    s0 = math.tan(thw - phi)  # eq. (13)
    sL = math.tan(tht - phi)  # eq. (14)
    a = L * (2 * sL + s0) / (sL - s0)  # eq. (12)
    c = 2 * (s0 - sL) / (a * (a - L))  # eq. (11), F_p/EI
    ya = -c * a * a * (a - L) ** 2 / (3 * L)  # eq. (10)
    cp, sp = math.cos(phi), math.sin(phi)
    dX = cp * a - sp * ya  # eq. (8): x_p - x_w
    dY = sp * a + cp * ya  # eq. (8): y_p - y_w
    Lm2 = dX * dX + dY * dY
    gamma = math.atan(ya / a)
    psi = math.atan2(dY, dX)
    t1 = 3 * L * ya
    t2 = (2 * a - L) * t1
    ratio = a * (t2 + a * t1) / ((3 * L * a * a * (a - L) + 2 * t2 * ya) * (a * a + ya * ya))
    s, co = math.sin(gamma - psi), math.cos(gamma - psi)  # appendix, phi read as psi
    return (1 + L * s * (dY / Lm2 + dX * ratio), L * s * (-dX / Lm2 + dY * ratio),
            -L * co * (-dY / Lm2 - dX * ratio), 1 - L * co * (dX / Lm2 - dY * ratio))


def math_single(wrist, tip, length):
    """Plain Python ``math``: (3,) arrays in, (2, 2) array out."""
    j11, j12, j21, j22 = _math_J(*wrist.tolist(), *tip.tolist(), length)
    return np.array([[j11, j12], [j21, j22]])


def math_controller_step(wrist, tip, target, length):
    """Eq. (4), J_r = I, in plain Python: J_i^-1 (p_desired - p_t) as a (2,) array."""
    j11, j12, j21, j22 = _math_J(*wrist.tolist(), *tip.tolist(), length)
    ex, ey = target[0] - tip[0], target[1] - tip[1]
    det = j11 * j22 - j12 * j21
    return np.array([(j22 * ex - j12 * ey) / det, (-j21 * ex + j11 * ey) / det])


def numpy_batch(wrist, tip, length):
    """The same formulas vectorized with numpy: (N, 3) arrays in, (N, 2, 2) out."""
    L = length
    xw, yw, thw = wrist[:, 0], wrist[:, 1], wrist[:, 2]
    xt, yt, tht = tip[:, 0], tip[:, 1], tip[:, 2]
    phi = np.arctan2(yt - yw, xt - xw)  # eq. (9)
    s0 = np.tan(thw - phi)  # eq. (13)
    sL = np.tan(tht - phi)  # eq. (14)
    a = L * (2 * sL + s0) / (sL - s0)  # eq. (12)
    c = 2 * (s0 - sL) / (a * (a - L))  # eq. (11)
    ya = -c * a * a * (a - L) ** 2 / (3 * L)  # eq. (10)
    cp, sp = np.cos(phi), np.sin(phi)
    dX = cp * a - sp * ya  # eq. (8)
    dY = sp * a + cp * ya
    Lm2 = dX * dX + dY * dY
    gamma = np.arctan(ya / a)
    psi = np.arctan2(dY, dX)
    t1 = 3 * L * ya
    t2 = (2 * a - L) * t1
    ratio = a * (t2 + a * t1) / ((3 * L * a * a * (a - L) + 2 * t2 * ya) * (a * a + ya * ya))
    s, co = np.sin(gamma - psi), np.cos(gamma - psi)
    out = np.empty((len(wrist), 2, 2))
    out[:, 0, 0] = 1 + L * s * (dY / Lm2 + dX * ratio)
    out[:, 0, 1] = L * s * (-dX / Lm2 + dY * ratio)
    out[:, 1, 0] = -L * co * (-dY / Lm2 - dX * ratio)
    out[:, 1, 1] = 1 - L * co * (dX / Lm2 - dY * ratio)
    return out


class CasadiBaseline:
    """The CasADi Function of the derived pipeline (generated/casadi/...), from Python."""

    def __init__(self, function):
        self.f = function
        self._maps: dict = {}

    def single(self, wrist, tip, length):
        """One call: (3,) arrays in, (2, 2) array out."""
        out = self.f(wrist, tip, length)
        return np.asarray(out)[:4, 0].reshape(2, 2)

    def prepare_map(self, n: int):
        """Build the n-wide map once (not timed)."""
        if n not in self._maps:
            self._maps[n] = self.f.map(n)
        return self._maps[n]

    def map(self, wrist, tip, length):
        """``Function.map`` over the batch: (N, 3) arrays in, (N, 2, 2) out."""
        fm = self.prepare_map(len(wrist))
        out = np.asarray(fm(wrist.T, tip.T, length))
        return np.ascontiguousarray(out[:4].T).reshape(-1, 2, 2)


class LambdifyBaseline:
    """``sympy.lambdify`` of the derived J_i (numpy backend), one configuration per call.
    Needs derive/ and SymPy (a source checkout): ``available`` says whether they are here."""

    def __init__(self):
        from benchmarks.workload import import_derive

        found = import_derive()
        self.available = found is not None
        if not self.available:
            return
        import sympy as sp

        beam, functions, inversion = found
        symbols = [inversion.x_w, inversion.y_w, inversion.theta_w, inversion.x_t,
                   inversion.y_t, inversion.theta_t, beam.L]
        self.f = sp.lambdify(symbols, functions._pipeline_exprs()[:4], "numpy", cse=True)

    def single(self, wrist, tip, length):
        """(3,) arrays in, (2, 2) array out."""
        return np.array(self.f(*wrist.tolist(), *tip.tolist(), length)).reshape(2, 2)
