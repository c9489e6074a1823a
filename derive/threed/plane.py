"""The bending plane by least squares as one straight-line program without leading normalizations.

derive/threed/inversion.py defines the plane as the scatter's smallest eigenvector: S = c c^T +
t_w t_w^T + t_t t_t^T of the unit chord and tangents, lam_3 (Viete) and its eigenvector v3 =
unit(adj(S - lam_3 I) c), then the 2x2 problem in the plane normal to v3.  rewrite3d.py removed the
transcendental calls; this program also removes the two normalizations that every later step waited
for (a root and a division each, at the head of the chain):

1. The chord is not normalized, and lam_3 is not needed: v3 is the dominant eigenvector of
   A = S / 3 = (c c^T / c2 + t_w t_w^T + t_t t_t^T) / 3 (c2 = |c|^2, one division that overlaps
   the tangents), separated from the others by lam_2 / lam_3 (~ the bending squared / 3), and
   v = A^32 c (five squarings: fifteen multiply-add levels, where Newton's lam_3 took four
   divisions in a row and the adjugate two more levels) is a multiple nu v3 of the unit
   eigenvector, exact to rounding for lam_2 / lam_3 up to 0.3 (bending of about 1 rad).
2. v is not normalized: with u1 = h x v (length nu k) and w = v x u1 (length K = nu^2 k, k =
   |h x v3|), and the projections of the unnormalized chord and the tangents on u1 and w,
   A11 = (c.u1)^2 + c2 ((t_w.u1)^2 + (t_t.u1)^2), A22 likewise on w, A12 the cross terms, the 2x2
   scatter in the orthonormal frame (u1/(nu k), w/K) is M / (c2 K^2) with
   M = [[nu^2 A11, nu A12], [nu A12, A22]]: X = nu^2 A11 - A22, Y = 2 nu A12, r = sqrt(X^2 +
   4 nu^2 A12^2) and the half-angle formulas give b =
   (-sin th nu u1 + cos th w) / K; lam_2 = (nu^2 A11 + A22 + r)/2 / (c2 K^2) and lam_1 =
   nu^2 (A11 A22 - A12^2) / (lam_2 c2^2 K^4).  nu = |v| enters only as a factor (computed beside
   the cross products, off the chain), and 1/K, 1/r, 1/g and 1/lam_2 share one division (1/c2
   is the first one).

The half-angle formulas: (cos th, sin th) of th = atan2(Y, X)/2 with g = sqrt(2 r (r + |X|)) are
(g/(2r), Y/g) for X >= 0 and (|Y|/g, sign(Y) g/(2r)) for X < 0, each dividing by the larger
factor.  An exactly straight shaft (r = 0: any plane through the shaft) is guarded: r, g and
lam_2 enter the shared division as 1, b = w/K, lam_1 = lam_2 = 0.  :func:`check` compares b,
lam_1, lam_2 and the hint's distance from the shaft with rewrite3d's and inversion3d's forms.
"""

from __future__ import annotations

import functools

import sympy as sp

from ..proof import require
from . import inversion as inversion3d

#: Squarings of S/3 for its largest eigenvector (A^(2^SQUARINGS)).
SQUARINGS = 5
#: The unnormalized chord p_t - p_w (m), the program's input beside T_W, T_T and HINT.
CHORD = sp.symbols("chord_x chord_y chord_z", real=True)


@functools.cache
def program():
    """(statements, named) over CHORD, inversion3d.T_W, T_T and HINT.  ``named``: lam1, lam2
    (the scatter's two smallest eigenvalues, of the unit vectors), b0..b2 (unit plane normal,
    b.h >= 0), chat0..chat2 (the unit chord), hint_off (|h x v3| / |h|), prod (the guarded
    product of the shared division, for the SIMD loop's range test)."""
    stmts: list[tuple[sp.Symbol, sp.Expr]] = []

    def let(name, expr):
        s_ = sp.Symbol(name, real=True)
        stmts.append((s_, expr))
        return s_

    ch = sp.Matrix(CHORD)
    tw, tt, h = (sp.Matrix(v) for v in (inversion3d.T_W, inversion3d.T_T, inversion3d.HINT))
    c2 = let("pl_c2", ch.dot(ch))
    idx = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))
    # v3 by repeated squaring: A = S/3 (the unit vectors' scatter: trace 3 within the quaternion
    # tolerance, so A's eigenvalues lie in [0, 1]); A^32 leaves the other directions at
    # (lam_2/lam_3)^32 of v3's, below rounding for lam_2/lam_3 up to 0.3 (bending of ~1 rad)
    inv_c2 = let("pl_ic2", 1 / c2)
    P = {(i, j): let(f"pl_a{i}{j}", (ch[i] * ch[j] * inv_c2 + tw[i] * tw[j] + tt[i] * tt[j]) / 3)
         for i, j in idx}
    for k in range(SQUARINGS):
        P = {(i, j): let(f"pl_P{k}_{i}{j}", sum(P[min(i, m), max(i, m)] * P[min(m, j), max(m, j)]
                                                for m in range(3))) for i, j in idx}
    v = sp.Matrix([let(f"pl_v{i}", sum(P[min(i, m), max(i, m)] * ch[m] for m in range(3)))
                   for i in range(3)])  # nu v3 (a multiple of v3; its sign does not matter)
    nu2 = let("pl_nu2", v.dot(v))
    nu = let("pl_nu", sp.sqrt(nu2))
    u1 = sp.Matrix([let(f"pl_u{k}", x) for k, x in enumerate(h.cross(v))])
    w = sp.Matrix([let(f"pl_w{k}", x) for k, x in enumerate(v.cross(u1))])
    K = let("pl_K", sp.sqrt(w.dot(w)))
    pu = [let(f"pl_pu{i}", x.dot(u1)) for i, x in enumerate((ch, tw, tt))]
    pw = [let(f"pl_pw{i}", x.dot(w)) for i, x in enumerate((ch, tw, tt))]
    A11 = let("pl_A11", pu[0] ** 2 + c2 * (pu[1] ** 2 + pu[2] ** 2))
    A22 = let("pl_A22", pw[0] ** 2 + c2 * (pw[1] ** 2 + pw[2] ** 2))
    A12 = let("pl_A12", pu[0] * pw[0] + c2 * (pu[1] * pw[1] + pu[2] * pw[2]))
    M11 = let("pl_M11", nu2 * A11)
    X = let("pl_X", M11 - A22)
    Y = let("pl_Y", 2 * nu * A12)
    r = let("pl_r", sp.sqrt(X**2 + 4 * nu2 * A12**2))
    g = let("pl_g", sp.sqrt(2 * r * (r + sp.Abs(X))))
    lam2 = let("pl_lam2", (M11 + A22 + r) / 2)  # c2 K^2 times lam_2
    # the straight shaft's guard: r, g, lam_2 as 1 where r = 0 (below)
    r_s, g_s, lam2_s = (let(f"pl_{n}_s", sp.Piecewise((x, r > 0), (1, True)))
                        for n, x in (("r", r), ("g", g), ("lam2", lam2)))
    KR, GL = let("pl_KR", K * r_s), let("pl_GL", g_s * lam2_s)
    prod = let("pl_prod", KR * GL)  # 1/c2 is the program's first reciprocal (above)
    q0 = let("pl_q0", 1 / prod)
    inv_KR, inv_GL = let("pl_iKR", q0 * GL), let("pl_iGL", q0 * KR)
    inv_K, inv_r = let("pl_inv_K", inv_KR * r_s), let("pl_inv_r", inv_KR * K)
    inv_g, inv_lam2 = let("pl_inv_g", inv_GL * lam2_s), let("pl_inv_lam2", inv_GL * g_s)
    big = let("pl_big", g * inv_r / 2)  # g/(2 r)
    small = let("pl_small", Y * inv_g)  # Y/g
    sgn = sp.Piecewise((-1, Y < 0), (1, True))
    cth = let("pl_cth", sp.Piecewise((sp.Piecewise((big, X >= 0), (sp.Abs(small), True)), r > 0), (1, True)))
    sth = let("pl_sth", sp.Piecewise((sp.Piecewise((small, X >= 0), (sgn * big, True)), r > 0), (0, True)))
    scale = let("pl_scale", inv_K**2 * inv_c2)  # 1/(c2 K^2)
    b = [let(f"pl_b{k}", (-sth * nu * u1[k] + cth * w[k]) * inv_K) for k in range(3)]
    lam1_v = let("pl_lam1_v", nu2 * (A11 * A22 - A12**2) * inv_lam2 * scale)
    lam2_v = let("pl_lam2_v", lam2 * scale)
    inv_rho = let("pl_inv_rho", sp.sqrt(inv_c2))  # 1/|c| from 1/c2: a root, no division
    chat = [let(f"pl_chat{k}", ch[k] * inv_rho) for k in range(3)]
    hint_off = let("pl_hint_off", sp.sqrt(u1.dot(u1) / (nu2 * h.dot(h))))
    named = {"lam1": lam1_v, "lam2": lam2_v, "hint_off": hint_off, "prod": prod}
    named.update({f"b{k}": x for k, x in enumerate(b)})
    named.update({f"chat{k}": x for k, x in enumerate(chat)})
    return stmts, named


def evaluate(stmts, env: dict) -> dict:
    """Run the program in float64 (tests and checks): env maps the input symbols to numbers."""
    import math

    env = dict(env)
    for s_, e_ in stmts:
        args = sorted(e_.free_symbols, key=str)
        env[s_] = float(sp.lambdify(args, e_, [{"sqrt": math.sqrt}, "math"])(*[env[x] for x in args]))
    return env


def check(n: int = 48) -> list[str]:
    """b, lam_1, lam_2, the unit chord and hint_off equal inversion3d's forms (Viete, atan2; unit
    vectors) on bent, nearly straight and strongly bent sets, the chord of any length; an exactly
    straight shaft gives a finite b normal to it and lam_1 = lam_2 = 0."""
    import random

    import numpy as np

    inv = inversion3d.invert()
    stmts, named = program()
    S6, C, TW, TT, V3, H = (list(x) for x in (inversion3d.S_UNIQUE, inversion3d.C_HAT, inversion3d.T_W,
                                               inversion3d.T_T, inversion3d.V3, inversion3d.HINT))
    f_lam3 = sp.lambdify(S6, inv.eigenvalues[2])
    f_v3 = sp.lambdify(S6 + [inversion3d.LAM3] + C, inv.largest_eigenvector)
    f_plane = sp.lambdify(C + TW + TT + V3 + H, [*inv.eigenvalues[:2], inv.normal], cse=True)

    def f_eig(c, t_w, t_t, hint):
        S = sum(np.outer(x, x) for x in (c, t_w, t_t))
        s6 = list(S[[0, 0, 0, 1, 1, 2], [0, 1, 2, 1, 2, 2]])
        v3 = np.array(f_v3(*s6, f_lam3(*s6), *c), dtype=float).reshape(-1)
        l1, l2, b = f_plane(*c, *t_w, *t_t, *v3, *hint)
        return float(l1), float(l2), np.array(b, dtype=float).reshape(-1), v3

    rng = random.Random(91)
    worst = 0.0
    for k in range(n):
        spread = [0.15, 0.05, 1e-3, 1e-6][k % 4]
        base = np.array([rng.gauss(0, 1) for _ in range(3)])
        base /= np.linalg.norm(base)
        vecs = []
        for _ in range(3):
            v = base + spread * np.array([rng.gauss(0, 1) for _ in range(3)])
            vecs.append(v / np.linalg.norm(v))
        hint = np.array([rng.gauss(0, 1) for _ in range(3)])
        rho = rng.uniform(0.05, 2.0)
        env = dict(zip(CHORD, rho * vecs[0]))
        env.update(zip(inversion3d.T_W, vecs[1]))
        env.update(zip(inversion3d.T_T, vecs[2]))
        env.update(zip(inversion3d.HINT, hint))
        got = evaluate(stmts, env)
        lam1, lam2, b, v3 = f_eig(*vecs, hint)
        off = np.linalg.norm(np.cross(hint, v3)) / np.linalg.norm(hint)
        allowed = max(1e-12, 1e-15 / spread)
        gb = np.array([got[named[f"b{i}"]] for i in range(3)])
        errs = [abs(got[named["lam1"]] - lam1) / max(spread**2, 1e-300),
                abs(got[named["lam2"]] - lam2) / max(spread**2, 1e-300),
                float(np.max(np.abs(gb - b))), abs(got[named["hint_off"]] - off),
                float(np.max(np.abs(np.array([got[named[f"chat{i}"]] for i in range(3)]) - vecs[0])))]
        worst = max(worst, max(errs) / allowed)
    require(worst < 1, f"plane3d's plane equals inversion3d's (within its conditioning): {worst}")
    env = dict(zip(CHORD, (0.0, 0.0, 0.3)))
    env.update(zip(inversion3d.T_W, (0.0, 0.0, 1.0)))
    env.update(zip(inversion3d.T_T, (0.0, 0.0, 1.0)))
    env.update(zip(inversion3d.HINT, (1.0, 0.0, 0.0)))
    got = evaluate(stmts, env)
    b = [got[named[f"b{i}"]] for i in range(3)]
    require(all(np.isfinite(b)) and abs(b[2]) == 0 and got[named["lam1"]] == 0 == got[named["lam2"]],
            f"plane3d: an exactly straight shaft has a finite plane through it: {b}")
    return [f"plane3d's plane (unnormalized chord and v3, two divisions) equals inversion3d's Viete/atan2 "
            f"form to {worst:.2f} of max(1e-12, 1e-15/spread) ({n} sets, spreads 0.15 to 1e-6 rad, chords "
            "0.05-2 m); an exactly straight shaft gives a finite b normal to it and lam_1 = lam_2 = 0"]
