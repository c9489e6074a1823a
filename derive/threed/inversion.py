"""Model parameters from 6-DoF wrist and tip poses: the bending plane, then eqs. (8)-(14) in it.

Inputs (world frame): the wrist and tip positions p_w, p_t (m) and unit quaternions q_w, q_t
(x, y, z, w: scalar last, sensor -> world, sensor +z along the shaft tangent from the wrist
toward the tip; docs/dataset-format.md, "3-D sessions"), the shaft length L, and a hint h for
the sign of the plane normal (world +z by default; only the signs of b and F_p/EI depend on it).

1. Tangents: t = R(q) z, the third column of the rotation matrix.
2. The bending plane.  Noise-free, the chord direction c_hat = (p_t - p_w)/|p_t - p_w| and both
   tangents lie in it (derive/threed/beam.py).  The poses over-determine it; all three are used: the
   unit normal b minimizes (b.c_hat)^2 + (b.t_w)^2 + (b.t_t)^2, i.e. b is the eigenvector of the
   smallest eigenvalue lam_1 of the scatter S = c_hat c_hat^T + t_w t_w^T + t_t t_t^T.  Closed form
   (:func:`plane_normal`): the well-separated largest eigenpair (lam_3 ~ 3) by Viete, then the 2x2
   eigenproblem of the small components normal to it (an atan2, no branch; b.h >= 0 built in).
   lam_1 (sum of squared out-of-plane sines) measures how much the poses disagree with one plane;
   lam_2 how well the plane is defined: lam_2 ~ (bending angles)^2, so lam_2 -> lam_1 -> 0 for a
   straight shaft, where the plane is undefined (but the Jacobian's limit is not,
   derive/threed/jacobian.py).
3. In the plane: e = the chord projected and normalized, n = b x e, the end slopes
   y_m'(0) = (t_w.n)/(t_w.e) and y_m'(L) = (t_t.n)/(t_t.e) (eqs. 13-14: the tangent of the
   tangent's angle from the chord, measured in the plane), then a (12), F_p/EI (11), y_m(a) (10)
   and the port p_w + a e + y_m(a) n (8).  Noise-free this is the planar inversion exactly.
4. Twist: the model is torsion-free (q_t = q_rel (x) q_w, derive/threed/forward.py); the residual
   rotation q_t (x) q_w^-1 (x) q_arc^-1 (q_arc the shortest arc from t_w to t_t) is a rotation
   about t_t whose angle is the measured twist, 0 for poses the model can explain.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from ..planar import beam, inversion
from ..proof import require
from . import forward as forward3d

L = beam.L
P_W = sp.Matrix(sp.symbols("x_w y_w z_w", real=True))
P_T = sp.Matrix(sp.symbols("x_t y_t z_t", real=True))
Q_W = sp.Matrix(sp.symbols("qx_w qy_w qz_w qw_w", real=True))
Q_T = sp.Matrix(sp.symbols("qx_t qy_t qz_t qw_t", real=True))
HINT = sp.Matrix(sp.symbols("h_x h_y h_z", real=True))


# Intermediate symbols: the inversion is a composition of three small stages (one nested
# expression would be too large to print or lambdify).
C_HAT = sp.Matrix(sp.symbols("chat_x chat_y chat_z", real=True))
T_W = sp.Matrix(sp.symbols("tw_x tw_y tw_z", real=True))
T_T = sp.Matrix(sp.symbols("tt_x tt_y tt_z", real=True))
B_SYM = sp.Matrix(sp.symbols("b_x b_y b_z", real=True))


@dataclass(frozen=True)
class Inversion3D:
    # stage 1, of the poses: tangents, chord direction, scatter S
    wrist_tangent: sp.Matrix
    tip_tangent: sp.Matrix
    chord_direction: sp.Matrix  # c_hat
    scatter: sp.Matrix  # S
    twist: sp.Expr  # rad, about the tip tangent
    # stage 2, of C_HAT, T_W, T_T and HINT: the plane
    eigenvalues: tuple  # (lam_1, lam_2) of C_HAT, T_W, T_T, V3, HINT; lam_3 of S_SYM
    largest_eigenvector: sp.Matrix  # v3, of S_SYM, LAM3, C_HAT
    normal: sp.Matrix  # b
    # stage 3, of P_W, C_HAT, T_W, T_T, B_SYM, L: the planar inversion in the plane
    chord: sp.Matrix  # e
    deflection_direction: sp.Matrix  # n = b x e
    wrist_slope: sp.Expr  # eq. (13)
    tip_slope: sp.Expr  # eq. (14)
    port_arc_length: sp.Expr  # a, eq. (12)
    port_force_over_ei: sp.Expr  # F_p/EI, eq. (11), sign relative to n
    port_deflection: sp.Expr  # y_m(a), eq. (10)
    port: sp.Matrix  # eq. (8)


def tangent(q: sp.Matrix) -> sp.Matrix:
    """The sensor's +z axis in the world: the third column of R(q), q scalar last."""
    x, y, z, w = q
    return sp.Matrix([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])


def det3(A: sp.Matrix) -> sp.Expr:
    """Determinant by the rule of Sarrus (no simplification: SymPy's det() of large entries is slow)."""
    return (A[0, 0] * (A[1, 1] * A[2, 2] - A[1, 2] * A[2, 1])
            - A[0, 1] * (A[1, 0] * A[2, 2] - A[1, 2] * A[2, 0])
            + A[0, 2] * (A[1, 0] * A[2, 1] - A[1, 1] * A[2, 0]))


def adjugate3(A: sp.Matrix) -> sp.Matrix:
    """The adjugate (transposed cofactors), entry by entry."""
    cof = lambda i, j: (A[(i + 1) % 3, (j + 1) % 3] * A[(i + 2) % 3, (j + 2) % 3]  # noqa: E731
                        - A[(i + 1) % 3, (j + 2) % 3] * A[(i + 2) % 3, (j + 1) % 3])
    return sp.Matrix(3, 3, lambda i, j: cof(j, i))


def symmetric_eigenvalues(S: sp.Matrix) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Eigenvalues of a symmetric 3x3 matrix, ascending (Viete; the argument of acos clamped)."""
    q = S.trace() / 3
    p1 = S[0, 1] ** 2 + S[0, 2] ** 2 + S[1, 2] ** 2
    p2 = sum((S[i, i] - q) ** 2 for i in range(3)) + 2 * p1
    p = sp.sqrt(p2 / 6)
    B = (S - q * sp.eye(3)) / p
    r = sp.Max(-1, sp.Min(1, det3(B) / 2))
    phi = sp.acos(r) / 3
    lam3 = q + 2 * p * sp.cos(phi)
    lam1 = q + 2 * p * sp.cos(phi + 2 * sp.pi / 3)
    return lam1, 3 * q - lam1 - lam3, lam3


S_SYM = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"S_{min(i, j)}{max(i, j)}", real=True))
S_UNIQUE = [S_SYM[i, j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
LAM3 = sp.Symbol("lambda_3", real=True)
V3 = sp.Matrix(sp.symbols("v3_x v3_y v3_z", real=True))


def largest_eigenpair() -> tuple[sp.Expr, sp.Matrix]:
    """(lam_3 of S_SYM by Viete, its eigenvector adj(S - LAM3 I) C_HAT / |..|, of LAM3)."""
    lam3 = symmetric_eigenvalues(S_SYM)[2]
    return lam3, forward3d.unit(adjugate3(S_SYM - LAM3 * sp.eye(3)) * C_HAT)


def plane_normal(u: list[sp.Matrix], v3: sp.Matrix, hint: sp.Matrix) -> tuple[tuple, sp.Matrix]:
    """((lam_1, lam_2), b): the least-squares plane normal of the unit vectors ``u``.

    Well-conditioned closed form.  lam_3 (well separated: about 3 for a nearly straight
    shaft) and its eigenvector v3 come from :func:`largest_eigenpair`; in the plane
    normal to v3, spanned by u1 = (h x v3)/|h x v3| and w = v3 x u1, the 2x2 scatter of the
    small components (u1.u_i, w.u_i) (computed directly, not from S: S's entries would lose the
    ~(bending angle)^2 eigenvalues to rounding) has the eigenvalues lam_1 <= lam_2, and its
    largest eigenvector at the angle th = atan2(2 s_uw, s_uu - s_ww)/2.  b = -sin(th) u1 + cos(th) w
    then has b.h = cos(th) |h x v3| >= 0 with no branch.  Equal to the smallest eigenvector of
    S = sum u_i u_i^T (tests/threed/test_inversion.py); h must not be along the shaft.
    """
    u1 = forward3d.unit(hint.cross(v3))
    w = v3.cross(u1)
    pu, pw = [v.dot(u1) for v in u], [v.dot(w) for v in u]
    s_uu = sum(x * x for x in pu)
    s_ww = sum(x * x for x in pw)
    s_uw = sum(x * y for x, y in zip(pu, pw))
    th = sp.atan2(2 * s_uw, s_uu - s_ww) / 2
    root = sp.sqrt((s_uu - s_ww) ** 2 + 4 * s_uw**2)
    lam2 = (s_uu + s_ww + root) / 2
    lam1 = (s_uu * s_ww - s_uw**2) / lam2
    return (lam1, lam2), -sp.sin(th) * u1 + sp.cos(th) * w


def invert() -> Inversion3D:
    tw, tt = tangent(Q_W), tangent(Q_T)
    chord = P_T - P_W
    c_hat = chord / sp.sqrt(chord.dot(chord))  # eq. (9) in 3-D: the chord direction
    S = c_hat * c_hat.T + tw * tw.T + tt * tt.T
    lam3, v3 = largest_eigenpair()
    (lam1, lam2), b = plane_normal([C_HAT, T_W, T_T], V3, HINT)
    e = forward3d.unit(C_HAT - C_HAT.dot(B_SYM) * B_SYM)
    n = B_SYM.cross(e)
    s0 = T_W.dot(n) / T_W.dot(e)  # eq. (13)
    sL = T_T.dot(n) / T_T.dot(e)  # eq. (14)
    a = inversion.port_arc_length(s0, sL, L)  # eq. (12)
    c = inversion.port_force_over_ei(s0, sL, a, L)  # eq. (11)
    y = beam.port_deflection(a, c, L)  # eq. (10)
    port = P_W + a * e + y * n  # eq. (8)
    return Inversion3D(tw, tt, c_hat, S, twist(tw, tt), (lam1, lam2, lam3), v3, b, e, n, s0, sL,
                       a, c, y, port)


def twist_parts(tw: sp.Matrix, tt: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """(s, c) of r = q_t (x) q_w^-1 (x) q_arc^-1: s = r_vec . t_t, c = r_w (r is about t_t)."""
    qw_inv = sp.Matrix([-Q_W[0], -Q_W[1], -Q_W[2], Q_W[3]])
    v = tw.cross(tt)
    arc = sp.Matrix([v[0], v[1], v[2], 1 + tw.dot(tt)])
    arc_inv = sp.Matrix([-arc[0], -arc[1], -arc[2], arc[3]]) / sp.sqrt(arc.dot(arc))
    r = forward3d.quaternion_product(forward3d.quaternion_product(Q_T, qw_inv), arc_inv)
    return sp.Matrix(r[:3]).dot(tt), r[3]


def twist(tw: sp.Matrix, tt: sp.Matrix) -> sp.Expr:
    """Angle of q_t (x) q_w^-1 (x) q_arc^-1 about t_t, in (-pi, pi) (0 for a torsion-free shaft).

    2 atan(s/c), not 2 atan2(s, c): q and -q are one rotation, and the quaternions' signs are
    the sensors' (independent at the two ends), so the angle must not see them (atan2 would
    give 2 pi for r = -1)."""
    s, c = twist_parts(tw, tt)
    return 2 * sp.atan(s / c)


STAGE3 = ("chord", "deflection_direction", "wrist_slope", "tip_slope", "port_arc_length",
          "port_force_over_ei", "port_deflection", "port")


@functools.cache
def numeric(exact: bool = False):
    """Float function (p_w, q_w, p_t, q_t, L, hint=(0, 0, 1)) -> dict (one configuration per call).
    ``exact``: each stage in mpmath, rounded once (derive/exact.py: the golden vectors); else numpy."""
    import numpy as np

    from .. import exact as exact_eval

    lam = exact_eval.lambdify if exact else sp.lambdify
    inv = invert()
    f1 = lam(list(P_W) + list(Q_W) + list(P_T) + list(Q_T),
                     [inv.wrist_tangent, inv.tip_tangent, inv.chord_direction, inv.scatter, inv.twist])
    f2a = lam(S_UNIQUE, inv.eigenvalues[2])
    f2b = lam(S_UNIQUE + [LAM3] + list(C_HAT), inv.largest_eigenvector)
    f2 = lam(list(C_HAT) + list(T_W) + list(T_T) + list(V3) + list(HINT),
                     [*inv.eigenvalues[:2], inv.normal], cse=True)
    f3 = lam(list(P_W) + list(C_HAT) + list(T_W) + list(T_T) + list(B_SYM) + [L],
                     [getattr(inv, k) for k in STAGE3])
    vec = lambda v: np.array(v, dtype=float).reshape(-1)  # noqa: E731

    def evaluate(pw, qw, pt, qt, length, hint=(0.0, 0.0, 1.0)):
        tw, tt, ch, S, tw_angle = f1(*pw, *qw, *pt, *qt)
        S = np.array(S, dtype=float)
        s6 = S[[0, 0, 0, 1, 1, 2], [0, 1, 2, 1, 2, 2]]
        l3 = f2a(*s6)
        v3 = f2b(*s6, l3, *vec(ch))
        l1, l2, b = f2(*vec(ch), *vec(tw), *vec(tt), *vec(v3), *hint)
        out = f3(*pw, *vec(ch), *vec(tw), *vec(tt), *vec(b), length)
        res = {k: (vec(v) if np.size(v) == 3 else float(v)) for k, v in zip(STAGE3, out)}
        res.update(wrist_tangent=vec(tw), tip_tangent=vec(tt), chord_direction=vec(ch),
                   scatter=S, twist=float(tw_angle),
                   eigenvalues=np.array([l1, l2, l3], dtype=float), normal=vec(b))
        return res

    return evaluate


def check() -> list[str]:
    """Noise-free poses of the 3-D forward model give back the plane, a, F_p/EI and the port;
    in the world x-y plane the result is derive/planar/inversion.py's."""
    import math
    import random

    import numpy as np

    rng = random.Random(1212)
    f_fw, f_inv = forward3d.numeric("port"), numeric()
    worst = 0.0
    for _ in range(20):
        (pw, pp, _, force, length, arc, _), o, qw, qt, hint = forward3d.sampled_poses(rng, f_fw)
        r = f_inv(pw, qw, o["tip"], qt, length, hint)
        sign = 1.0 if o["normal"] @ np.asarray(hint) > 0 else -1.0
        errs = [r["normal"] - sign * o["normal"], r["port"] - np.asarray(pp),
                [(r["port_arc_length"] - arc) / length, (r["port_force_over_ei"] - sign * force) / force,
                 r["eigenvalues"][0], r["twist"]]]
        worst = max(worst, max(np.abs(np.asarray(x, dtype=float)).max() for x in errs))
    require(worst < 1e-9, f"3-D inversion recovers the forward model's parameters: {worst}")
    facts = [f"3-D inversion: noise-free poses of the 3-D forward model give back b (sign by the hint), a, "
             f"F_p/EI, the port, zero plane residual and zero twist (max error {worst:.1e}, "
             "20 configurations)"]
    planar = inversion.invert()
    f_pl = sp.lambdify([inversion.x_w, inversion.y_w, inversion.theta_w, inversion.x_t, inversion.y_t,
                        inversion.theta_t, L], [planar.port_arc_length, planar.port_force_over_ei,
                                                planar.port_x, planar.port_y])
    worst = 0.0
    for _ in range(10):
        thw, tht, phi = rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-3, 3)
        pw, length = [rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0.0], rng.uniform(0.2, 0.6)
        pt = [pw[0] + length * math.cos(phi), pw[1] + length * math.sin(phi), 0.0]

        def q_of(theta):  # sensor x = world z... any frame with +z along (cos, sin, 0)
            Rm = [[0.0, -math.sin(theta), math.cos(theta)], [0.0, math.cos(theta), math.sin(theta)],
                  [-1.0, 0.0, 0.0]]
            return forward3d._quaternion_from_matrix(Rm)

        r = f_inv(pw, q_of(phi + thw), pt, q_of(phi + tht), length)
        want = f_pl(pw[0], pw[1], phi + thw, pt[0], pt[1], phi + tht, length)
        got = [r["port_arc_length"], r["port_force_over_ei"], r["port"][0], r["port"][1]]
        worst = max(worst, max(abs(g - w) / max(1.0, abs(w)) for g, w in zip(got, want)), abs(r["port"][2]))
    require(worst < 1e-9, f"3-D inversion reduces to the planar one: {worst}")
    facts.append(f"3-D inversion of poses in the world x-y plane (hint +z) equals eqs. (8)-(14) of "
                 f"derive/inversion.py (max rel. difference {worst:.1e})")
    return facts
