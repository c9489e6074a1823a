"""Exact, checked rewrites of the 3-D plane fit without transcendental calls (for the generated C).

derive/threed/inversion3d.py derives the plane by Viete's trigonometric root (acos, cos) for the
largest eigenvalue of the scatter S and an atan2 / sin / cos for the 2x2 eigenvector.  These five
calls dominate the generated pipeline's time (in the SIMD loop most of all), so the generated code
evaluates the same quantities algebraically; the golden vectors stay the derivation's own forms.

1. lam_3 by Newton on the characteristic polynomial p(lam) = det(S - lam I) = -lam^3 + t lam^2 -
   m lam + d (t = tr S, m the sum of the principal 2x2 minors, d = det S), from lam = t - m/t:
   with sigma = lam_1 + lam_2, m = lam_1 lam_2 + lam_3 sigma, so the start errs by about
   sigma^2/3 (from above: p is concave to the right of its largest root and the iterates
   decrease monotonically); Newton then squares the error times ~0.67 per step: from
   sigma <= 0.1 (slope differences up to ~0.3 rad) below 1e-20 after three steps
   (:data:`NEWTON_STEPS`), and still 1e-14 from sigma = 0.3, far beyond the small-deflection
   model.  A serial chain of divisions: each step is latency a single evaluation waits for.
2. (cos th, sin th) of th = atan2(Y, X)/2 by the half-angle formulas, X = s_uu - s_ww,
   Y = 2 s_uw, r = sqrt(X^2 + Y^2): for X >= 0, cos th = sqrt((r + X)/(2 r)), sin th =
   Y/(2 r cos th); for X < 0, sin th = sign(Y) sqrt((r - X)/(2 r)), cos th = Y/(2 r sin th)
   (each branch divides by a number >= sqrt(r/2)); r = 0 gives th = 0 as atan2(0, 0) does.

:func:`check` compares both with the derived forms on bent, nearly straight and th ~ +-pi/2
configurations (float64, relative 1e-12).
"""

from __future__ import annotations

import functools
import random

import sympy as sp

from derive.proof import require
from derive.threed import inversion3d

NEWTON_STEPS = 3
LAM = sp.Symbol("lambda_k", real=True)


#: The characteristic polynomial's coefficients of S, computed once for all steps.
COEFFS = sp.symbols("char_trace char_minors char_det", real=True)


@functools.cache
def newton_step() -> tuple[list[sp.Expr], sp.Expr]:
    """([tr S, sum of principal 2x2 minors, det S] in the symbols S_UNIQUE, the Newton update of
    lam = LAM in the symbols COEFFS); the initial lam is :func:`newton_start`."""
    S = inversion3d.S_SYM
    minors = (S[0, 0] * S[1, 1] - S[0, 1] ** 2 + S[0, 0] * S[2, 2] - S[0, 2] ** 2
              + S[1, 1] * S[2, 2] - S[1, 2] ** 2)
    t, m, d = COEFFS
    p = ((-LAM + t) * LAM - m) * LAM + d  # det(S - lam I), Horner
    dp = (-3 * LAM + 2 * t) * LAM - m
    return [S.trace(), minors, inversion3d.det3(S)], LAM - p / dp


def newton_start() -> sp.Expr:
    """The first lam_3, t - m/t, in the symbols COEFFS (see the module docstring)."""
    t, m, _ = COEFFS
    return t - m / t


def twist(q_w: sp.Matrix, q_t: sp.Matrix, tw: sp.Matrix, tt: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """(s, c) with twist = atan2(s, c): the tip sensor's x axis against the wrist's x axis carried
    to the tip by the shortest arc from t_w to t_t (Rodrigues: R x = x + v x x + v x (v x x)/(1 +
    t_w . t_t), v = t_w x t_t), about t_t.  Vectors, not quaternions: no sign to reconcile, and
    about half the operations of inversion3d.twist, which it equals."""
    def x_axis(q):
        x, y, z, w = q
        return sp.Matrix([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)])

    xw, xt = x_axis(q_w), x_axis(q_t)
    v = tw.cross(tt)
    vx = v.cross(xw)
    carried = xw + vx + v.cross(vx) / (1 + tw.dot(tt))
    return carried.cross(xt).dot(tt), carried.dot(xt)


def plane_normal(u: list[sp.Matrix], v3: sp.Matrix, hint: sp.Matrix) -> tuple[tuple, sp.Matrix]:
    """inversion3d.plane_normal without atan2, sin and cos (the half-angle formulas), and with
    the in-plane axes left unnormalized: u1 = h x v3 and w = v3 x u1 both have the length k =
    |h x v3|, the projections scale by k, the 2x2 scatter by k^2, and (cos th, sin th) are ratios
    of its entries, so only b (1/k) and lam_1, lam_2 (1/k^2) need the length: off the chain of
    dependent operations that a single evaluation waits for."""
    u1 = hint.cross(v3)
    w = v3.cross(u1)
    inv_k2 = 1 / u1.dot(u1)
    pu, pw = [v.dot(u1) for v in u], [v.dot(w) for v in u]
    s_uu = sum(x * x for x in pu)  # k^2 times inversion3d's
    s_ww = sum(x * x for x in pw)
    s_uw = sum(x * y for x, y in zip(pu, pw))
    X, Y = s_uu - s_ww, 2 * s_uw
    r = sp.sqrt(X**2 + Y**2)
    lam2 = (s_uu + s_ww + r) / 2
    lam1 = (s_uu * s_ww - s_uw**2) / lam2
    c_pos = sp.sqrt((r + X) / (2 * r))
    root_neg = sp.sqrt((r - X) / (2 * r))
    s_neg = sp.Piecewise((-root_neg, Y < 0), (root_neg, True))  # atan2(+-0, X < 0) = +-pi
    # only <, >, >= conditions: what the CasADi translation and the C printer both take
    cth = sp.Piecewise((sp.Piecewise((c_pos, X >= 0), (Y / (2 * r * s_neg), True)), r > 0), (1, True))
    sth = sp.Piecewise((sp.Piecewise((Y / (2 * r * c_pos), X >= 0), (s_neg, True)), r > 0), (0, True))
    return (lam1 * inv_k2, lam2 * inv_k2), (-sth * u1 + cth * w) * sp.sqrt(inv_k2)


def check() -> list[str]:
    import numpy as np

    S6 = inversion3d.S_UNIQUE
    coeffs, step = newton_step()
    f_coeffs = sp.lambdify(S6, coeffs)
    f_step = sp.lambdify([LAM, *COEFFS], step)
    f_viete = sp.lambdify(S6, inversion3d.symmetric_eigenvalues(inversion3d.S_SYM)[2])
    args = list(inversion3d.C_HAT) + list(inversion3d.T_W) + list(inversion3d.T_T) + list(inversion3d.V3) \
        + list(inversion3d.HINT)
    u = [inversion3d.C_HAT, inversion3d.T_W, inversion3d.T_T]
    f_old = sp.lambdify(args, [*inversion3d.plane_normal(u, inversion3d.V3, inversion3d.HINT)[0],
                               *inversion3d.plane_normal(u, inversion3d.V3, inversion3d.HINT)[1]])
    new = plane_normal(u, inversion3d.V3, inversion3d.HINT)
    f_new = sp.lambdify(args, [*new[0], *new[1]])
    rng = random.Random(77)
    worst_l, worst_b = 0.0, 0.0
    for k in range(60):
        spread = [0.15, 0.05, 1e-4, 1e-7][k % 4]  # bending beyond the model's range at 0.15
        base = np.array([rng.gauss(0, 1) for _ in range(3)])
        base /= np.linalg.norm(base)
        vecs = []
        for _ in range(3):
            v = base + spread * np.array([rng.gauss(0, 1) for _ in range(3)])
            vecs.append(v / np.linalg.norm(v))
        S = sum(np.outer(v, v) for v in vecs)
        s6 = [S[0, 0], S[0, 1], S[0, 2], S[1, 1], S[1, 2], S[2, 2]]
        cf = f_coeffs(*s6)
        lam = cf[0] - cf[1] / cf[0]
        for _ in range(NEWTON_STEPS):
            lam = f_step(lam, *cf)
        worst_l = max(worst_l, abs(lam - f_viete(*s6)) / 3)
        v3 = np.linalg.eigh(S)[1][:, 2]
        hint = [rng.gauss(0, 1) for _ in range(3)]
        a = np.array(f_old(*vecs[0], *vecs[1], *vecs[2], *v3, *hint), dtype=float)
        b = np.array(f_new(*vecs[0], *vecs[1], *vecs[2], *v3, *hint), dtype=float)
        scale = np.maximum(np.abs(a), [spread**2, spread**2, 1, 1, 1])
        # the plane of three directions within `spread` of each other is only defined to about
        # rounding / spread (either form): compared within that conditioning
        allowed = max(1e-12, 1e-15 / spread)
        worst_b = max(worst_b, float(np.max(np.abs(a - b) / scale)) / allowed)
    require(worst_l < 1e-14, f"Newton's lam_3 equals Viete's: {worst_l}")
    worst_t = _check_twist()
    require(worst_b < 1, f"half-angle plane normal equals the atan2 form: {worst_b}")
    return [f"generated plane fit: lam_3 by {NEWTON_STEPS} Newton steps equals Viete's root (max rel. "
            f"difference {worst_l:.1e}), the half-angle normal equals the atan2 form (to {worst_b:.2f} of "
            "max(1e-12, 1e-15/spread), the plane's own conditioning; 60 random spreads 0.15 to 1e-7 rad)",
            f"generated twist: the x axes carried by the shortest arc equal inversion3d.twist (max "
            f"difference {worst_t:.1e} rad, 40 random pose pairs, either quaternion sign)"]


def _check_twist() -> float:
    import numpy as np

    inv = inversion3d.invert()
    syms = list(inversion3d.Q_W) + list(inversion3d.Q_T)
    s, c = twist(inversion3d.Q_W, inversion3d.Q_T, inv.wrist_tangent, inv.tip_tangent)
    f_new = sp.lambdify(syms, [s, c])
    f_old = sp.lambdify(syms, inv.twist)
    rng = np.random.default_rng(78)
    worst = 0.0
    for k in range(40):
        qw = rng.normal(size=4)
        qw /= np.linalg.norm(qw)
        dq = np.r_[rng.normal(size=3) * 0.2, 1.0]  # a tip frame within ~0.4 rad of the wrist's
        dq /= np.linalg.norm(dq)
        x1, y1, z1, w1 = dq
        x2, y2, z2, w2 = qw
        qt = np.array([w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                       w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2])
        qt *= (-1) ** k  # the sensors' signs are their own
        sn, cn = f_new(*qw, *qt)
        worst = max(worst, abs(np.arctan2(sn, cn) - f_old(*qw, *qt)))
    require(worst < 1e-12, f"the generated twist equals inversion3d.twist: {worst}")
    return worst
