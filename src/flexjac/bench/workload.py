"""The bench's work: random bent configurations, and the SymPy reference they are checked on.

Configurations are made in model space by the paper's beam (eqs. 1-2: a port at
arc length a pushing with F_p/EI = c), then rotated by a random chord angle and
shifted: so the poses satisfy the model exactly, and the pipeline's inputs are
what a tracker would report.  The reference is the derivation itself
(``derive.functions._pipeline_exprs``), evaluated with mpmath at 30 digits on a
check subset and with SymPy's ``lambdify`` (float64, numpy) on every row; SymPy
and ``derive`` are imported only here, lazily.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: The ZEUS endoscissors' shaft length (the paper's introduction), m.
LENGTH = 0.355


@dataclass
class Workload:
    """wrist, tip: (N, 3) float64 C-contiguous; target: (N, 2) p_desired; length: m."""

    wrist: np.ndarray
    tip: np.ndarray
    target: np.ndarray
    length: float
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray

    def __len__(self) -> int:
        return len(self.wrist)


def bent_configurations(n: int, seed: int = 2026, length: float = LENGTH) -> Workload:
    """n random bent shafts: a/L in [0.15, 0.85], |F_p/EI| in [0.5, 10] 1/m^2, any direction."""
    rng = np.random.default_rng(seed)
    L = length
    a = rng.uniform(0.15, 0.85, n) * L
    c = rng.choice([-1.0, 1.0], n) * rng.uniform(0.5, 10.0, n)
    b = L - a
    s0 = -c / 6 * L * b * (1 - b**2 / L**2)  # eq. (2) at x_m = 0
    sL = -c / 6 * (L * b * (1 - b**2 / L**2 - 3) + 3 * b**2)  # eq. (2) at x_m = L
    phi = rng.uniform(-np.pi, np.pi, n)  # chord angle, eq. (9)
    wrist_xy = rng.uniform(-0.05, 0.05, (n, 2))
    tip_xy = wrist_xy + L * np.c_[np.cos(phi), np.sin(phi)]  # eq. (6), chord = L
    wrist = np.ascontiguousarray(np.c_[wrist_xy, phi + np.arctan(s0)])  # eq. (13)
    tip = np.ascontiguousarray(np.c_[tip_xy, phi + np.arctan(sL)])  # eq. (14)
    target = np.ascontiguousarray(tip_xy + rng.normal(0.0, 0.002, (n, 2)))  # p_desired, eq. (4)
    return Workload(wrist, tip, target, L, a, c)


def _import_derive():
    """derive/ lives at the repository root (build time only): put it on the path."""
    try:
        import derive  # noqa: F401
    except ImportError:
        root = Path(__file__).resolve().parents[3]
        if (root / "derive" / "functions.py").exists():
            sys.path.insert(0, str(root))
    from derive import beam, functions, inversion

    return beam, functions, inversion


class Reference:
    """J_i of the derivation: ``exact(rows)`` in 30 digits, ``float64()`` on every row."""

    def __init__(self, work: Workload):
        import sympy as sp

        beam, functions, inversion = _import_derive()
        self.work = work
        self.symbols = [inversion.x_w, inversion.y_w, inversion.theta_w, inversion.x_t,
                        inversion.y_t, inversion.theta_t, beam.L]
        self.exprs = functions._pipeline_exprs()[:4]  # J row-major
        self._sp = sp

    def _args(self, rows=slice(None)):
        w, t = self.work.wrist[rows], self.work.tip[rows]
        return [w[:, 0], w[:, 1], w[:, 2], t[:, 0], t[:, 1], t[:, 2], self.work.length]

    def float64(self) -> np.ndarray:
        """(N, 2, 2) by ``lambdify(..., "numpy", cse=True)`` of the derived expressions."""
        f = self._sp.lambdify(self.symbols, self.exprs, "numpy", cse=True)
        return np.stack(f(*self._args()), axis=-1).reshape(-1, 2, 2)

    def exact(self, rows: np.ndarray) -> np.ndarray:
        """(len(rows), 2, 2) in 30-digit mpmath arithmetic, rounded to float64."""
        import mpmath

        f = self._sp.lambdify(self.symbols, self.exprs, "mpmath", cse=True)
        out = np.empty((len(rows), 4))
        with mpmath.workdps(30):
            for k, i in enumerate(rows):
                w, t = self.work.wrist[i], self.work.tip[i]
                args = [mpmath.mpf(float(v)) for v in (*w, *t, self.work.length)]
                out[k] = [float(v) for v in f(*args)]
        return out.reshape(-1, 2, 2)


def max_rel_error(actual: np.ndarray, expected: np.ndarray) -> float:
    """max over rows of max|actual - expected| / max|expected| (NaN anywhere counts as inf)."""
    a = np.asarray(actual, dtype=float).reshape(len(expected), -1)
    e = np.asarray(expected, dtype=float).reshape(len(expected), -1)
    scale = np.maximum(np.abs(e).max(axis=1), 1e-300)
    err = np.abs(a - e).max(axis=1) / scale
    if not np.isfinite(err).all():
        return float("inf")
    return float(err.max()) if len(err) else 0.0


def reference_steps(J: np.ndarray, work: Workload, rows) -> np.ndarray:
    """Eq. (4) with J_r = I from the reference J: J^-1 (p_desired - p_t), (len(rows), 2)."""
    e = work.target[rows] - work.tip[rows, :2]
    return np.linalg.solve(J, e[..., None])[..., 0]
