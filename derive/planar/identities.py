"""Exact trig identities that take transcendental calls out of the paper's pipeline.

Build time only.  :func:`apply_identities` rewrites ``tan(theta - atan2(Y, X))`` and sin/cos
of sums of atan/atan2 terms (eqs. 7-8 and 13-14 then need no angle); :func:`rewrite_checked`
applies them and checks the rewritten expressions against the ORIGINAL ones in 40-digit
arithmetic on random bent configurations (:func:`check_identities`), refusing a difference
above :data:`IDENTITY_TOL`.
"""

from __future__ import annotations

import math
import random

import sympy as sp

from . import beam, inversion

#: The pipeline's inputs in argument order (symbol names of the C loops).
INPUTS = (("xw", inversion.x_w), ("yw", inversion.y_w), ("thw", inversion.theta_w),
          ("xt", inversion.x_t), ("yt", inversion.y_t), ("tht", inversion.theta_t))

IDENTITIES = (
    "tan(theta - atan2(Y, X)) = (X tan(theta) - Y) / (X + Y tan(theta))",
    "sin/cos(sum of atan, atan2 terms) expanded by the addition theorems "
    "(sin(atan2(Y, X)) = Y/sqrt(X^2 + Y^2), cos(atan(u)) = 1/sqrt(1 + u^2), ...)",
)
IDENTITY_TOL = 1e-25


def _tan_rule(expr: sp.Expr) -> sp.Expr:
    """tan(theta - atan2(Y, X)) -> (X tan(theta) - Y) / (X + Y tan(theta)), else unchanged."""
    arg = expr.args[0]
    hits = [t for t in sp.Add.make_args(arg)
            if t.is_Mul and len(t.args) == 2 and t.args[0] == -1 and isinstance(t.args[1], sp.atan2)]
    if len(hits) != 1:
        return expr
    Y, X = hits[0].args[1].args
    t = sp.tan(arg + hits[0].args[1])
    return (X * t - Y) / (X + Y * t)


def _is_angle_sum(arg: sp.Expr) -> bool:
    """arg is a sum of +-atan / +-atan2 terms (at least one), nothing else."""
    terms = sp.Add.make_args(arg)
    def angle(t):
        t = -t if t.could_extract_minus_sign() else t
        return isinstance(t, (sp.atan, sp.atan2))
    return all(angle(t) for t in terms)


def apply_identities(expr: sp.Expr) -> sp.Expr:
    """The rewrites of :data:`IDENTITIES` (exact wherever both sides are defined)."""
    expr = expr.replace(lambda e: isinstance(e, sp.tan), _tan_rule)
    return expr.replace(lambda e: isinstance(e, (sp.sin, sp.cos)) and _is_angle_sum(e.args[0]),
                        lambda e: sp.expand_trig(e))


def bent_points(n: int, seed: int = 11) -> list[dict]:
    """Endpoint poses of random bent shafts (eqs. 1-2 in model space, rotated and shifted)."""
    rng = random.Random(seed)
    a, c, L = beam.a, beam.c, beam.L
    s0f = sp.lambdify((a, c, L), beam.wrist_slope(a, c, L))
    sLf = sp.lambdify((a, c, L), beam.tip_slope(a, c, L))
    pts = []
    for _ in range(n):
        Lv = rng.uniform(0.2, 0.6)
        av = rng.uniform(0.15, 0.85) * Lv
        cv = rng.choice([-1, 1]) * rng.uniform(0.5, 10.0)
        phi = rng.uniform(-3.1, 3.1)
        xw, yw = rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)
        s0, sL = s0f(av, cv, Lv), sLf(av, cv, Lv)
        pts.append({inversion.x_w: xw, inversion.y_w: yw, inversion.theta_w: phi + math.atan(s0),
                    inversion.x_t: xw + Lv * math.cos(phi), inversion.y_t: yw + Lv * math.sin(phi),
                    inversion.theta_t: phi + math.atan(sL), L: Lv})
    return pts


def check_identities(original: list[sp.Expr], rewritten: list[sp.Expr], n: int = 24) -> float:
    """Largest |rewritten - original| / max(|original|, 1) at n bent points, 40 digits."""
    import mpmath

    syms = [s for _, s in INPUTS] + [beam.L]
    f0 = sp.lambdify(syms, original, modules="mpmath", cse=True)
    f1 = sp.lambdify(syms, rewritten, modules="mpmath", cse=True)
    worst = 0.0
    with mpmath.workdps(40):
        for pt in bent_points(n):
            args = [mpmath.mpf(pt[s]) for s in syms]
            for u, v in zip(f0(*args), f1(*args)):
                worst = max(worst, float(abs(u - v) / max(abs(u), 1)))
    if not worst <= IDENTITY_TOL:
        raise ArithmeticError(f"rewritten pipeline differs from the derivation by {worst:.3g}")
    return worst



def rewrite_checked(exprs: list[sp.Expr]) -> tuple[list[sp.Expr], float]:
    """(rewritten expressions, largest relative difference from ``exprs``), checked."""
    new = [apply_identities(e) for e in exprs]
    return new, check_identities(exprs, new)
