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

3. The same with one division (:func:`plane_normal_shared`, what the C and the SIMD loop use).
4. The twist by the swing-twist decomposition (:func:`twist_half`): two degree-2 polynomials.
5. Stage 3 (e, n, eqs. 8-14) and J: derive/threed/staged3d.py (one shared division).

:func:`check` compares each with the derived forms on bent, nearly straight and th ~ +-pi/2
configurations (float64, relative 1e-12; the plane within its own conditioning).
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


def twist_half(q_w: sp.Matrix, q_t: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """(s, c) with twist = 2 atan(s/c): the z and w components of q = q_w^-1 (x) q_t, the tip
    sensor's frame in the wrist's.  Why: inversion3d's r = q_t q_w^-1 q_arc^-1 (about t_t) gives
    q = (q_w^-1 q_arc q_w)(q_w^-1 r q_w) = q_arc' r'' with r'' = q_arc'^-1 (q_w^-1 r q_w) q_arc'
    about the sensor z axis (the same angle) and q_arc' the shortest arc from z to the tip
    tangent, whose quaternion has no z component: the swing-twist decomposition, in which
    q_z / q_w = r''_z / r''_w.  Degree-2 polynomials (no division, root or tangent); the
    SIMD loop's twist test |twist| < T is |s| < tan(T/2) |c|."""
    xw, yw, zw, ww = q_w
    xt, yt, zt, wt = q_t
    return ww * zt - zw * wt - xw * yt + yw * xt, xw * xt + yw * yt + zw * zt + ww * wt


def plane_normal_shared(u: list[sp.Matrix], v3: sp.Matrix, hint: sp.Matrix):
    """:func:`plane_normal` for the SIMD loop: one division and three roots instead of five and
    five.  With X, Y, r as there and g = sqrt(2 r (r + |X|)): the larger half-angle factor is
    g/(2 r) and the other Y/g, so (cos th, sin th) = (g/(2r), Y/g) for X >= 0 and
    (|Y|/g, sign(Y) g/(2r)) for X < 0 (the branches of :func:`plane_normal`, each dividing by
    the larger factor); 1/k (k = |h x v3|), 1/r, 1/g and 1/lam_2 share one division (q0 =
    1/(k r g lam_2), Montgomery's trick).  Returns (statements, (lam_1, lam_2), b, the product
    to guard)."""
    sym = sp.Symbol
    stmts: list[tuple[sp.Symbol, sp.Expr]] = []

    def let(name, expr):
        s_ = sym(name, real=True)
        stmts.append((s_, expr))
        return s_

    u1 = hint.cross(v3)
    u1 = sp.Matrix([let(f"pn_u{k}", u1[k]) for k in range(3)])
    w = v3.cross(u1)
    w = sp.Matrix([let(f"pn_w{k}", w[k]) for k in range(3)])
    k = let("pn_k", sp.sqrt(u1.dot(u1)))
    pu = [let(f"pn_pu{i}", v.dot(u1)) for i, v in enumerate(u)]
    pw = [let(f"pn_pw{i}", v.dot(w)) for i, v in enumerate(u)]
    s_uu = let("pn_suu", sum(x * x for x in pu))
    s_ww = let("pn_sww", sum(x * x for x in pw))
    s_uw = let("pn_suw", sum(x * y for x, y in zip(pu, pw)))
    X, Y = let("pn_X", s_uu - s_ww), let("pn_Y", 2 * s_uw)
    r = let("pn_r", sp.sqrt(X**2 + Y**2))
    g = let("pn_g", sp.sqrt(2 * r * (r + sp.Abs(X))))
    lam2 = let("pn_lam2", (s_uu + s_ww + r) / 2)  # k^2 times lam_2
    # An exactly straight shaft (chord and tangents one direction: the common case in a servo
    # loop) has s = X = Y = r = g = lam_2 = 0 and any plane through the shaft; r, g and lam_2
    # enter the shared division as 1 there, so 1/k stays 1/k, lam_1 = lam_2 = 0 and b = w/k (a
    # plane through the shaft and the hint): finite, and the decisions see a straight shaft.
    # Where r > 0 the three are themselves: the same numbers as without the guard.
    r_s, g_s, lam2_s = (let(f"pn_{n}_s", sp.Piecewise((v, r > 0), (1, True)))
                        for n, v in (("r", r), ("g", g), ("lam2", lam2)))
    prod = let("pn_prod", k * r_s * g_s * lam2_s)
    q0 = let("pn_q0", 1 / prod)
    inv_k = let("pn_inv_k", q0 * r_s * g_s * lam2_s)
    big = let("pn_big", g * (q0 * k * g_s * lam2_s) / 2)  # g/(2 r)
    small = let("pn_small", Y * (q0 * k * r_s * lam2_s))  # Y/g
    inv_lam2 = q0 * k * r_s * g_s
    sgn = sp.Piecewise((-1, Y < 0), (1, True))
    cth = let("pn_cth", sp.Piecewise((sp.Piecewise((big, X >= 0), (sp.Abs(small), True)), r > 0), (1, True)))
    sth = let("pn_sth", sp.Piecewise((sp.Piecewise((small, X >= 0), (sgn * big, True)), r > 0), (0, True)))
    lam1 = (s_uu * s_ww - s_uw**2) * inv_lam2 * inv_k**2
    b = (-sth * u1 + cth * w) * inv_k
    return stmts, (lam1, lam2 * inv_k**2), b, prod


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
    sh_stmts, sh_lam, sh_b, _ = plane_normal_shared(u, inversion3d.V3, inversion3d.HINT)
    sh_steps = [(s_, sp.lambdify(sorted(e.free_symbols, key=str), e), sorted(e.free_symbols, key=str))
                for s_, e in sh_stmts]
    sh_out = [*sh_lam, *sh_b]
    sh_final = sp.lambdify(sorted(set().union(*[e.free_symbols for e in sh_out]), key=str), sh_out)
    sh_final_args = sorted(set().union(*[e.free_symbols for e in sh_out]), key=str)

    def f_shared(*vals):
        env = dict(zip(args, vals))
        for s_, f, a_ in sh_steps:
            env[s_] = float(f(*[env[x] for x in a_]))
        return sh_final(*[env[x] for x in sh_final_args])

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
        c3 = np.array(f_shared(*vecs[0], *vecs[1], *vecs[2], *v3, *hint), dtype=float)
        worst_b = max(worst_b, float(np.max(np.abs(a - b) / scale)) / allowed,
                      float(np.max(np.abs(a - c3) / scale)) / allowed)
    require(worst_l < 1e-14, f"Newton's lam_3 equals Viete's: {worst_l}")
    worst_t = _check_twist()
    require(worst_b < 1, f"half-angle plane normal equals the atan2 form: {worst_b}")
    return [f"generated plane fit: lam_3 by {NEWTON_STEPS} Newton steps equals Viete's root (max rel. "
            f"difference {worst_l:.1e}), the half-angle normals (plane_normal, and plane_normal_shared "
            f"with one division) equal the atan2 form (to {worst_b:.2f} of "
            "max(1e-12, 1e-15/spread), the plane's own conditioning; 60 random spreads 0.15 to 1e-7 rad)",
            f"generated twist: the swing-twist 2 atan(q_z/q_w) of q = q_w^-1 q_t equals inversion3d.twist "
            f"(max difference {worst_t:.1e} rad, 40 random pose pairs, either quaternion sign)"]



def _check_twist() -> float:
    import numpy as np

    inv = inversion3d.invert()
    syms = list(inversion3d.Q_W) + list(inversion3d.Q_T)
    f_half = sp.lambdify(syms, list(twist_half(inversion3d.Q_W, inversion3d.Q_T)))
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
        sh, ch = f_half(*qw, *qt)
        worst = max(worst, abs(2 * np.arctan(sh / ch) - f_old(*qw, *qt)))
    require(worst < 1e-12, f"the generated twist (swing-twist) equals inversion3d.twist: {worst}")
    return worst
