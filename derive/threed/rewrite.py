"""The twist test without a transcendental call (for the generated C and the SIMD loop).

inversion3d.twist is the angle of the tip sensor's frame about its own tangent relative to the
wrist's, through the frames' quaternions and an atan2; :func:`twist_half` gives it as
2 atan(s/c) of two degree-2 polynomials of the quaternions (the swing-twist decomposition), so the
decisions' test |twist| < T becomes |s| < tan(T/2) |c| in the SIMD loop.  :func:`check` compares
it with inversion3d.twist.  (The plane fit's rewrites live in derive/threed/plane.py,
plane_power.py and staged3d.py.)
"""

from __future__ import annotations

import sympy as sp

from ..proof import require
from . import inversion as inversion3d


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


def check() -> list[str]:
    worst_t = _check_twist()
    return [f"generated twist: the swing-twist 2 atan(q_z/q_w) of q = q_w^-1 q_t equals inversion3d.twist "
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
