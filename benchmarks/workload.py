"""The bench's work: random bent configurations, and the references they are checked on.

Configurations are made in model space by the paper's beam (eqs. 1-2: a port at
arc length a pushing with F_p/EI = c), then rotated by a random chord angle and
shifted: so the poses satisfy the model exactly, and the pipeline's inputs are
what a tracker would report.  The reference needs neither derive/ nor SymPy (which
an installed package does not have): the checked scalar C path on every row, once it
has reproduced the golden vectors shipped with the artifact (30-digit values of the
derived expressions); every method, the paper's formulas written out in numpy and in
plain math included, is then checked against it.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: The ZEUS endoscissors' shaft length (the paper's introduction), m.
LENGTH = 0.355
#: The runtime's default straight-shaft tolerance (flexjac.BENDING_TOL).
BENDING_TOL = 1e-9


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


def import_derive():
    """derive/ and SymPy where a source checkout has them (for the optional lambdify
    baseline), else None."""
    try:
        import sympy  # noqa: F401

        try:
            import derive  # noqa: F401
        except ImportError:
            root = Path(__file__).resolve().parents[1]
            if not (root / "derive" / "planar" / "functions.py").exists():
                return None
            sys.path.insert(0, str(root))
        from derive.planar import beam, functions, inversion
    except ImportError:
        return None
    return beam, functions, inversion


class Reference:
    """J_i references of a workload: ``float64()`` on every row (the model's checked scalar
    path), and ``golden_error(fn)``: the largest relative error of ``fn(wrist, tip, L)`` on
    the artifact's 30-digit golden vectors of the pipeline."""

    def __init__(self, work: Workload, model):
        self.work = work
        self.model = model
        self.golden = model.artifact.golden()["flexion_jacobian"]

    def scalar(self, wrist, tip, length) -> np.ndarray:
        return self.model._fast(wrist, tip, length, None, BENDING_TOL, None, None)

    def float64(self) -> np.ndarray:
        return self.scalar(self.work.wrist, self.work.tip, self.work.length)

    def golden_error(self, fn) -> float:
        w, t, L = self.golden["input_arrays"]
        want = self.golden["output_array"][:, :4].reshape(-1, 2, 2)
        got = np.array([fn(np.ascontiguousarray(w[k]), np.ascontiguousarray(t[k]), float(L[k, 0]))
                        for k in range(len(w))])
        return max_rel_error(got, want)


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
