"""The bending plane for the SIMD loop of J: the adjugate scatter by repeated squaring, certified.

The least-squares plane normal b is the scatter's smallest eigenvector (derive/threed/inversion.py).
With U = [c_hat, t_w, t_t], S = U U^T and adj(S) = adj(U)^T adj(U) = sum r_i r_i^T, the scatter of
the three cross products r = (t_w x t_t, t_t x c_hat, c_hat x t_w): its eigenvalues are lam_2 lam_3,
lam_1 lam_3, lam_1 lam_2, so b is its DOMINANT eigenvector, separated by the ratio lam_1 / lam_2
(the plane residual over the bending: ~1e-3 for tracker noise on a bent shaft).  With the chord
unnormalized (c = |c| c_hat, c2 = |c|^2), R = c2 r_1 r_1^T + r_2 r_2^T + r_3 r_3^T (r_2 = t_t x c,
r_3 = c x t_w) is c2 adj(S): no root, no division.  Then

    A = R / tr R (eigenvalues in [0, 1], summing to 1), A^16 by four squarings,
    x = A^16 h, y = A x, b = y / |y|   (b.h > 0: x.h = sum mu^16 (e.h)^2 >= 0),

which leaves the other directions at (lam_1/lam_2)^17 of b's (18 multiply-add levels, one division,
one root, where the eigenvalue route of plane3d.py takes four Newton divisions, five roots and
two more divisions).  The result is certified, not assumed: with mu = x.y / x.x (Rayleigh) and
r = y - mu x, sin angle(x, b) <= |r| / (mu - mu_2) and mu - mu_2 >= 2 mu - 1 (the eigenvalues sum to
1), so ``certified`` holds only where sin angle <= EPSILON, tested without a division as
|z|^2 <= EPSILON^2 (x.x) (2 x.y - x.x)^2 with z = (x.x) y - (x.y) x.  A row that is not certified
(a plane the poses barely define, a hint in the bending plane, a straight shaft: tr R = 0) is
rechecked by the caller's exact path, as any other flagged row.  The rounding of A^16 h leaves
~1e-16 / |b.h| in the other directions, so a hint within ~1e-2 of the shaft axis (where b.h is
that small) is never certified either.  The SIMD loop's plane-residual
test reads lam_1 = b^T S b (the Rayleigh quotient at the minimum: exact to second order in the
angle) as c2 lam_1 = (b.c)^2 + c2 ((b.t_w)^2 + (b.t_t)^2), again without a division.
"""

from __future__ import annotations

import functools

import sympy as sp

from ..proof import require
from . import inversion as inversion3d
from . import plane as plane3d

SQUARINGS = 4
#: The certified bound on sin(angle(b, the least-squares normal)).
EPSILON = 1e-14


@functools.cache
def program():
    """(statements, named) over plane3d.CHORD, inversion3d.T_W, T_T, HINT.  ``named``: b0..b2,
    c2, c2_lam1 (c2 times b^T S b), cert_lhs, cert_rhs, gap (certified: gap > 0 and
    cert_lhs <= cert_rhs), tw_c, tt_c (the tangents dotted with the unnormalized chord)."""
    stmts: list[tuple[sp.Symbol, sp.Expr]] = []

    def let(name, expr):
        s_ = sp.Symbol(name, real=True)
        stmts.append((s_, expr))
        return s_

    ch = sp.Matrix(plane3d.CHORD)
    tw, tt, h = (sp.Matrix(v) for v in (inversion3d.T_W, inversion3d.T_T, inversion3d.HINT))
    c2 = let("pp_c2", ch.dot(ch))
    r = [sp.Matrix([let(f"pp_r{i}{k}", x) for k, x in enumerate(v)])
         for i, v in enumerate((tw.cross(tt), tt.cross(ch), ch.cross(tw)))]
    q = sp.Matrix([let(f"pp_q{k}", c2 * r[0][k]) for k in range(3)])
    idx = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))
    R = {ij: let(f"pp_R{ij[0]}{ij[1]}", q[ij[0]] * r[0][ij[1]] + r[1][ij[0]] * r[1][ij[1]]
                 + r[2][ij[0]] * r[2][ij[1]]) for ij in idx}
    inv_tr = let("pp_inv_tr", 1 / (R[0, 0] + R[1, 1] + R[2, 2]))
    A = {ij: let(f"pp_A{ij[0]}{ij[1]}", R[ij] * inv_tr) for ij in idx}

    def entry(M, i, j):
        return M[(min(i, j), max(i, j))]

    P = A
    for k in range(SQUARINGS):  # A^(2^k)
        P = {ij: let(f"pp_P{k}_{ij[0]}{ij[1]}",
                     sum(entry(P, ij[0], m) * entry(P, m, ij[1]) for m in range(3))) for ij in idx}
    x = [let(f"pp_x{i}", sum(entry(P, i, m) * h[m] for m in range(3))) for i in range(3)]
    y = [let(f"pp_y{i}", sum(entry(A, i, m) * x[m] for m in range(3))) for i in range(3)]
    xx = let("pp_xx", sum(v * v for v in x))
    xy = let("pp_xy", sum(u * v for u, v in zip(x, y)))
    yy = let("pp_yy", sum(v * v for v in y))
    z = [let(f"pp_z{i}", xx * y[i] - xy * x[i]) for i in range(3)]
    gap = let("pp_gap", 2 * xy - xx)  # (x.x) (2 mu - 1)
    cert_lhs = let("pp_cert_lhs", sum(v * v for v in z))
    cert_rhs = let("pp_cert_rhs", EPSILON**2 * xx * gap**2)
    inv_y = let("pp_inv_y", 1 / sp.sqrt(yy))
    b = [let(f"pp_b{i}", y[i] * inv_y) for i in range(3)]
    bv = sp.Matrix(b)
    c2_lam1 = let("pp_c2_lam1", bv.dot(ch) ** 2 + c2 * (bv.dot(tw) ** 2 + bv.dot(tt) ** 2))
    tw_c, tt_c = let("pp_tw_c", tw.dot(ch)), let("pp_tt_c", tt.dot(ch))
    named = {"c2": c2, "c2_lam1": c2_lam1, "cert_lhs": cert_lhs, "cert_rhs": cert_rhs, "gap": gap,
             "tw_c": tw_c, "tt_c": tt_c}
    named.update({f"b{k}": v for k, v in enumerate(b)})
    return stmts, named


def _reference(vecs):
    """(lam_1, its unit eigenvector) of the scatter of the float64 vectors, to 40 digits."""
    import mpmath
    import numpy as np

    with mpmath.workdps(40):
        S = mpmath.matrix(3, 3)
        for v in vecs:
            for i in range(3):
                for j in range(3):
                    S[i, j] += mpmath.mpf(float(v[i])) * mpmath.mpf(float(v[j]))
        E, Q = mpmath.eigsy(S)
        k = min(range(3), key=lambda i: E[i])
        return float(E[k]), np.array([float(Q[i, k]) for i in range(3)])


def check(n: int = 64) -> list[str]:
    """Where certified, b is the least-squares normal (inversion3d's, up to sign: b.h > 0 here)
    within the bound, and lam_1 = b^T S b; rows beyond the certificate's reach (a plane the
    vectors barely define, the hint in the bending plane, a straight shaft) are not certified."""
    import random

    import numpy as np

    stmts, named = program()
    rng = random.Random(93)
    certified, worst = 0, 0.0
    for k in range(n):
        spread, noise = [(0.2, 1e-3), (0.05, 3e-3), (0.02, 1e-4), (1e-3, 1e-3)][k % 4]
        bn = np.array([rng.gauss(0, 1) for _ in range(3)])
        bn /= np.linalg.norm(bn)
        e = np.cross(bn, [rng.gauss(0, 1) for _ in range(3)])
        e /= np.linalg.norm(e)
        nn = np.cross(bn, e)
        vecs = []
        for ang in (0.0, rng.uniform(-spread, spread), rng.uniform(-spread, spread)):
            v = np.cos(ang) * e + np.sin(ang) * nn + noise * np.array([rng.gauss(0, 1) for _ in range(3)])
            vecs.append(v / np.linalg.norm(v))
        hint = np.array([rng.gauss(0, 1) for _ in range(3)])
        env = dict(zip(plane3d.CHORD, rng.uniform(0.1, 1.0) * vecs[0]))
        env.update(zip(inversion3d.T_W, vecs[1]))
        env.update(zip(inversion3d.T_T, vecs[2]))
        env.update(zip(inversion3d.HINT, hint))
        got = plane3d.evaluate(stmts, env)
        lam, want = _reference(vecs)  # 40 digits: float64 eigh's own error is ~1e-16 / lam_2
        want = want * np.sign(want @ hint)
        b = np.array([got[named[f"b{i}"]] for i in range(3)])
        ok = got[named["gap"]] > 0 and got[named["cert_lhs"]] <= got[named["cert_rhs"]]
        if ok:
            certified += 1
            sin = np.linalg.norm(np.cross(b, want))
            lam1 = got[named["c2_lam1"]] / got[named["c2"]]
            # the certificate bounds the iteration; forming R from float64 vectors costs the
            # plane's own conditioning (~1e-16 per unit of angle), as for the exact path
            worst = max(worst, sin / (EPSILON + 1e-15 / spread), abs(lam1 - lam) / 1e-15)
    require(worst < 1, f"plane_power: a certified b is the least-squares normal: {worst}")
    require(certified >= n // 2, f"plane_power: most bent, noisy sets are certified: {certified}/{n}")
    # an exactly straight shaft and a hint in the bending plane are not certified
    for c, h in (((0.0, 0.0, 0.3), (1.0, 0.0, 0.0)), ((0.3, 0.0, 0.0), (0.0, 1.0, 0.0))):
        s_ = 0.0 if c[2] else 0.1  # straight along z; bent in the x-y plane with the hint in it
        env = dict(zip(plane3d.CHORD, c))
        env.update(zip(inversion3d.T_W, (np.cos(s_), np.sin(s_), 0.0) if not c[2] else (0.0, 0.0, 1.0)))
        env.update(zip(inversion3d.T_T, (np.cos(s_), -np.sin(s_), 0.0) if not c[2] else (0.0, 0.0, 1.0)))
        env.update(zip(inversion3d.HINT, h))
        try:
            got = plane3d.evaluate(stmts, env)
            ok = got[named["gap"]] > 0 and got[named["cert_lhs"]] <= got[named["cert_rhs"]]
        except ZeroDivisionError:  # tr R = 0 (in C: inf and NaN, and every test false)
            ok = False
        require(not ok, f"plane_power: not certified for chord {c}, hint {h}")
    return [f"SIMD J loop's plane (adjugate scatter, A^16 by {SQUARINGS} squarings): {certified}/{n} bent "
            f"noisy sets certified (sin angle <= {EPSILON:g}), each within the bound of the least-squares "
            f"normal ({worst:.2f} of EPSILON + 1e-15/spread) with lam_1 = b^T S b; a straight shaft and a "
            "hint in the bending "
            "plane are not certified (the exact path takes them)"]
