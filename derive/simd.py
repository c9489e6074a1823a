"""The paper's pipeline as a structure-of-arrays C loop that gcc vectorizes.

Build time only, like the rest of ``derive/``.  :func:`write` (called at the
end of :func:`derive.codegen.generate`) writes ``generated/c/flexjac_batch.c``
and ``.h`` and registers them in the manifest under ``"files"`` and
``"batch"``.  The file holds two loops over ``n`` configurations and a function of one::

    void flexjac_batch_flexion_jacobian(long n,
        const double *restrict xw, *yw, *thw, *xt, *yt, *tht,   (one array per coordinate)
        double length, double bending_tol,
        double *restrict j11, *j12, *j21, *j22, int *restrict status);
    void flexjac_batch_flexion_jacobian_info(... the same ..., int *restrict status,
        double *restrict port_arc_length, ... 7 estimate outputs, as derive.functions.ESTIMATE_OUT);
    int flexjac_batch_flexion_jacobian_one(const double *wrist, const double *tip,
        double length, double bending_tol, double *J);      (returns the status)

The one-configuration function is the same program without step 5 below (shared
divisions lengthen the chain of dependent operations, and one configuration's
latency is what a servo loop waits for).

How the expressions are made; every step is checked before a file is written:

1. The same SymPy expressions as the scalar C (``derive.functions._pipeline_exprs``):
   eqs. (8)-(14), then J_i of eq. (5) with the port and F_p/EI fixed.
2. Exact identities that take transcendental calls out of the loop
   (:data:`IDENTITIES`): ``tan(theta - atan2(Y, X)) = (X tan theta - Y) / (X + Y tan theta)``
   (eqs. 13-14 need no chord angle), and sin/cos of a sum of atan/atan2 terms expanded
   by the addition theorems, SymPy evaluating ``sin(atan2(Y, X)) = Y / sqrt(X^2 + Y^2)``
   and the like (eqs. 7-8 need no angle at all).  :func:`check_identities` evaluates
   the rewritten and the original expressions in 40-digit arithmetic on random bent
   configurations and refuses a difference above 1e-25.
3. Common-subexpression elimination (``sympy.cse``) and SymPy's C99 printer, with
   small integer powers printed as products.
4. A ``cos(u)`` whose ``sin(u)`` is also computed is printed as ``sin(u + pi/2)``:
   gcc fuses such a pair into ``sincos``, which has no vector variant in glibc's
   libmvec and keeps the whole loop scalar.  (After step 2 the paper's pipeline
   has no such pair; the rule stays for models that do.)
5. Divisions shared (:func:`share_divisions`): in the vector loop the divider (which
   vdivpd and vsqrtpd share) is the bottleneck, so reciprocals that do not depend on
   one another are computed with one division (Montgomery's trick), and products of
   inverse square roots of non-negative quantities with one square root: 11
   divisions and 3 roots become 3 and 2.  :func:`check_program` evaluates the
   rewritten program against the expressions in float64 before it is printed, and
   the loop flags (status 6) any row whose products of denominators leave
   :data:`PRODUCT_RANGE`, where sharing could lose digits.
6. A branch-free status per element, the path codes of ``flexjac._results``:
   FLEXION = 0 where the fast loop's J is the answer; NO_PORT_STRAIGHT = 4,
   NO_PORT_OUTSIDE = 5, NO_PORT_NONFINITE = 6 otherwise.  Code 0 is given only
   with a margin (:data:`SD_MARGIN`, :data:`A_MARGIN`, :data:`J_LIMIT`): a row
   within rounding of a threshold is flagged, so that the caller, which
   re-evaluates every flagged row with the checked scalar path (and applies the
   port_hint lever there), returns exactly the scalar path's codes.

The loop is meant for ``-O3 -ffast-math -fopenmp -march=native -lmvec``.
-ffast-math lets the compiler assume that no value is NaN or Inf, so the
status uses an integer test of the exponent bits, which that assumption
cannot remove, and the caller validates the inputs before the loop.
"""

from __future__ import annotations

import hashlib
import json
import math
import random
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.c import C99CodePrinter

from derive import beam, functions, inversion

STEM = "flexjac_batch"
KERNEL = "flexjac_batch_flexion_jacobian"
INFO_KERNEL = "flexjac_batch_flexion_jacobian_info"
ONE = "flexjac_batch_flexion_jacobian_one"

#: Input arrays, in argument order, and the SymPy symbol each one carries.
INPUTS = (("xw", inversion.x_w), ("yw", inversion.y_w), ("thw", inversion.theta_w),
          ("xt", inversion.x_t), ("yt", inversion.y_t), ("tht", inversion.theta_t))
J_OUTPUTS = ("j11", "j12", "j21", "j22")
EST_OUTPUTS = tuple(functions.ESTIMATE_OUT)

#: Path codes (src/flexjac/_results.py; tests hold them equal).
FLEXION, NO_PORT_STRAIGHT, NO_PORT_OUTSIDE, NO_PORT_NONFINITE = 0, 4, 5, 6

#: Code 0 needs |slope difference| > bending_tol + SD_MARGIN g, g = (1 + s0^2 + sL^2)
#: (1 + |theta_w| + |theta_t|): a bound, with room, on how far the fast loop's and the
#: scalar path's slopes (computed differently, eqs. 13-14) can differ by rounding.
SD_MARGIN = 1e-12
#: ... and A_MARGIN (L + |a|) g / |slope difference| < a < L - the same.
A_MARGIN = 1e-12
#: ... and every |J_ij| < J_LIMIT (larger entries are re-evaluated by the checked path).
J_LIMIT = 1e8
#: ... and every partial product of shared denominators (:func:`share_divisions`) in this
#: range, far from overflow and from the subnormals, where a product would lose digits.
PRODUCT_RANGE = (1e-150, 1e150)

IDENTITIES = (
    "tan(theta - atan2(Y, X)) = (X tan(theta) - Y) / (X + Y tan(theta))",
    "sin/cos(sum of atan, atan2 terms) expanded by the addition theorems "
    "(sin(atan2(Y, X)) = Y/sqrt(X^2 + Y^2), cos(atan(u)) = 1/sqrt(1 + u^2), ...)",
)
IDENTITY_TOL = 1e-25


class sin_shifted(sp.Function):  # noqa: N801  (printed as a C call)
    """sin(u + pi/2), kept unevaluated so that SymPy does not turn it back into cos(u)."""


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


def _bent_points(n: int, seed: int = 11) -> list[dict]:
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
        for pt in _bent_points(n):
            args = [mpmath.mpf(pt[s]) for s in syms]
            for u, v in zip(f0(*args), f1(*args)):
                worst = max(worst, float(abs(u - v) / max(abs(u), 1)))
    if not worst <= IDENTITY_TOL:
        raise AssertionError(f"rewritten pipeline differs from the derivation by {worst:.3g}")
    return worst


@dataclass
class Kernel:
    """What :func:`build` found: expressions, C text, operation counts."""

    c_text: str
    h_text: str
    operations: dict
    identity_error: float
    n_subexpressions: dict
    program_error: float = 0.0


class _Printer(C99CodePrinter):
    """C99 with x**2 as x*x, x**-1 as 1.0/x, and :class:`sin_shifted`."""

    def _print_Pow(self, expr):
        base, ex = expr.as_base_exp()
        b = self.parenthesize(base, 100)  # always parenthesize the base of a product
        if ex.is_Integer and 1 < ex <= 4:
            return "(" + "*".join([b] * int(ex)) + ")"
        if ex.is_Integer and -4 <= ex <= -1:
            return "(1.0/(" + "*".join([b] * int(-ex)) + "))"
        if ex == sp.S.Half:
            return f"sqrt({self._print(base)})"
        if ex == -sp.S.Half:
            return f"(1.0/sqrt({self._print(base)}))"
        return super()._print_Pow(expr)

    def _print_sin_shifted(self, expr):
        return f"sin(({self._print(expr.args[0])}) + 1.5707963267948966)"


def _unfuse_sincos(exprs: list[sp.Expr]) -> list[sp.Expr]:
    """cos(u) -> sin_shifted(u) wherever sin(u) is computed too (see the module doc, step 4)."""
    sins = set()
    for e in exprs:
        sins |= {f.args[0] for f in e.atoms(sp.sin)}
    return [e.replace(lambda x: isinstance(x, sp.cos) and x.args[0] in sins,
                      lambda x: sin_shifted(x.args[0])) for e in exprs]


def _count(exprs: list[sp.Expr], invariant: frozenset = frozenset()) -> dict:
    """Floating-point operations per element of straight-line code, by kind.

    add (additions and subtractions), mul, div, sqrt, and one entry per function
    called (tan, atan2, ...); negations and multiplications by -1 are free (folded
    into fused multiply-adds), and so are constants.  Integer powers count as
    multiplications, and so are divisions by loop invariants (``invariant``: the compiler
    hoists their reciprocals).  ``total`` is the sum."""
    c: dict[str, int] = {}

    def add(kind: str, k: int = 1) -> None:
        if k > 0:
            c[kind] = c.get(kind, 0) + k

    def visit(e: sp.Expr) -> None:
        if e.is_Atom:
            return
        if e.is_Add:
            add("add", len(e.args) - 1)
        elif e.is_Mul:
            factors = [f for f in e.args if not (f.is_Number and abs(f) == 1)]
            den = [f for f in factors if f.is_Pow and f.exp.is_negative
                   and not f.base.free_symbols <= invariant]
            num = [f for f in factors if f not in den]
            add("mul", len(num) - 1)
            add("div", len(den))  # x / y; a lone 1 / y too
            for f in den:
                add("mul", int(-f.exp) - 1 if f.exp.is_Integer else 0)
                visit(f.base)
                if f.exp == -sp.S.Half:
                    add("sqrt")
            for f in num:
                visit(f)
            return
        elif e.is_Pow:
            b, x = e.args
            if x.is_negative and b.free_symbols <= invariant:
                return  # a hoisted reciprocal of a loop invariant
            if x.is_Integer and x > 1:
                add("mul", int(x) - 1)
            elif x == sp.S.Half:
                add("sqrt")
            elif x.is_Integer and x < 0:
                add("div")
                add("mul", int(-x) - 1)
            elif x == -sp.S.Half:
                add("sqrt")
                add("div")
            else:
                add("pow")
        elif isinstance(e, sp.Function):
            add(type(e).__name__)
        for a in e.args:
            visit(a)

    for e in exprs:
        visit(e)
    c["total"] = sum(c.values())
    return dict(sorted(c.items()))


@dataclass
class _Group:
    """Reciprocals computed together with one division (Montgomery's trick)."""

    level: int
    members: list[tuple[sp.Symbol, sp.Symbol]]  # (denominator d, reciprocal r = 1/d)


def share_divisions(stmts: list[tuple[sp.Symbol, sp.Expr]], invariant: set[sp.Symbol]):
    """Rewrite a straight-line program so that its divisions share a few hardware divisions.

    Every ``x**-k`` (k a positive integer) becomes ``r**k`` and every ``x**(-1/2)`` becomes
    ``r`` with ``d = sqrt(x)``, r = 1/d.  Reciprocals whose denominators do not depend on
    one another (one *level*: a denominator's level is one more than the highest level
    of the reciprocals it needs) are then computed with one division and 3 (k - 1)
    multiplications: p_j = d_1 ... d_j, q = 1/p_k, r_j = q p_(j-1), q = q d_j.  The
    divider is the bottleneck of the vector loop (vdivpd and vsqrtpd share it); this
    turns the pipeline's 11 divisions into 3.  Expressions of ``invariant`` symbols only
    (1/L) are left to the compiler, which hoists them out of the loop.

    Returns (nodes, groups): nodes in a valid order, each ("def", symbol, expr) or
    ("group", _Group); the caller prints them and guards the partial products.
    """
    defined = {sym for sym, _ in stmts}
    recips: dict[tuple[sp.Expr, bool], tuple[sp.Symbol, sp.Symbol]] = {}
    new_defs: dict[sp.Symbol, tuple[sp.Expr, float]] = {}

    def recip(base: sp.Expr, root: bool, at: float) -> sp.Symbol:
        key = (base, root)
        if key not in recips:
            j = len(recips)
            d = base if (base.is_Symbol and base in defined and not root) else sp.Symbol(f"d{j}")
            if d is not base:
                new_defs[d] = (sp.sqrt(base) if root else base, at - 0.5)
            recips[key] = (d, sp.Symbol(f"r{j}"))
        return recips[key][1]

    defs = dict(stmts)

    def nonneg(e: sp.Expr, depth: int = 0) -> bool:
        """Provably >= 0 from its form: sums and products of squares, roots, positive numbers."""
        if depth > 50:
            return False
        if e.is_Number:
            return bool(e >= 0)
        if e.is_Symbol:
            return e in defs and nonneg(defs[e], depth + 1)
        if e.is_Pow:
            b, x = e.args
            return bool((x.is_Integer and x % 2 == 0) or (x.is_Rational and not x.is_Integer
                                                          and x.q == 2) or nonneg(b, depth + 1))
        if e.is_Add or e.is_Mul:
            return all(nonneg(a, depth + 1) for a in e.args)
        return False

    def merge_roots(e: sp.Expr) -> sp.Expr:
        """x**(-1/2) y**(-1/2) -> (x y)**(-1/2) for x, y >= 0: one square root instead of two."""
        roots = [f for f in e.args if f.is_Pow and f.exp == -sp.S.Half and nonneg(f.base)]
        if len(roots) < 2:
            return e
        rest = [f for f in e.args if f not in roots]
        return sp.Mul(*rest, sp.Pow(sp.Mul(*[f.base for f in roots]), -sp.S.Half, evaluate=False))

    def rewrite(e: sp.Expr, at: float) -> sp.Expr:
        if e.is_Atom:
            return e
        if e.is_Mul:
            e = merge_roots(e)
        args = [rewrite(x, at) for x in e.args]
        if e.is_Pow:
            b, x = args
            if x.is_Rational and x < 0 and not b.free_symbols <= invariant:
                if x.is_Integer:
                    return recip(b, False, at) ** int(-x)
                if x == -sp.S.Half:
                    return recip(b, True, at)
        return e.func(*args)

    invariant = set(invariant)
    body = []
    for k, (sym, expr) in enumerate(stmts):
        body.append((sym, rewrite(expr, k)))
        if expr.free_symbols <= invariant:  # e.g. 1/L, L**2: hoisted by the compiler
            invariant.add(sym)
    exprs = {sym: e for sym, e in body}
    exprs.update({d: e for d, (e, _) in new_defs.items()})
    r_of = {r: d for d, r in recips.values()}

    level_memo: dict[sp.Symbol, int] = {}

    def needs(sym: sp.Symbol) -> int:
        """Highest level of the reciprocals ``sym`` depends on, -1 for none."""
        if sym in level_memo:
            return level_memo[sym]
        if sym in r_of:  # a reciprocal: its own level, one more than its denominator needs
            out = 1 + needs(r_of[sym])
        elif sym in exprs:
            out = max([needs(f) for f in exprs[sym].free_symbols] + [-1])
        else:
            out = -1
        level_memo[sym] = out
        return out

    groups: dict[int, _Group] = {}
    for d, r in recips.values():
        lvl = needs(r)
        groups.setdefault(lvl, _Group(lvl, [])).members.append((d, r))

    # schedule: earliest original position first among the nodes whose inputs are ready
    nodes = [("def", sym, e, float(k)) for k, (sym, e) in enumerate(body)]
    nodes += [("def", d, e, at) for d, (e, at) in new_defs.items()]
    first_use = {}
    for k, (_, e) in enumerate(body):
        for f in e.free_symbols:
            first_use.setdefault(f, k)
    for g in groups.values():
        nodes.append(("group", g, None, min(first_use.get(r, 1e9) for _, r in g.members) - 0.25))
    provides = {}
    for i, nd in enumerate(nodes):
        for sym in ([m[1] for m in nd[1].members] if nd[0] == "group" else [nd[1]]):
            provides[sym] = i
    deps = []
    for nd in nodes:
        used = {d for d, _ in nd[1].members} if nd[0] == "group" else nd[2].free_symbols
        deps.append({provides[u] for u in used if u in provides})
    done, order = set(), []
    while len(order) < len(nodes):
        ready = [i for i in range(len(nodes)) if i not in done and deps[i] <= done]
        if not ready:
            raise AssertionError("share_divisions: cyclic program")
        i = min(ready, key=lambda j: nodes[j][3])
        done.add(i)
        order.append(i)
    out = [(nodes[i][0], nodes[i][1], nodes[i][2]) if nodes[i][0] == "def" else ("group", nodes[i][1])
           for i in order]
    return out, sorted(groups.values(), key=lambda g: g.level)


def _print_nodes(nodes, printer: _Printer) -> list[str]:
    """C statements of :func:`share_divisions`' nodes (guards of the products into ``rg``)."""
    lines = []
    for nd in nodes:
        if nd[0] == "def":
            lines.append(f"        const double {nd[1]} = {printer.doprint(nd[2])};")
            continue
        g = nd[1]
        ds = [str(d) for d, _ in g.members]
        rs = [str(r) for _, r in g.members]
        if len(ds) == 1:
            lines.append(f"        const double {rs[0]} = 1.0/{ds[0]};")
            continue
        p = [f"p{g.level}_{j}" for j in range(len(ds))]
        lines.append(f"        /* {len(ds)} reciprocals, one division (level {g.level}) */")
        prods = [f"{p[0]} = {ds[0]}"] + [f"{p[j]} = {p[j - 1]}*{ds[j]}" for j in range(1, len(ds))]
        lines.append("        const double " + ", ".join(prods) + ";")
        lines.append("        rg &= " + " & ".join(
            f"(fabs({x}) > {PRODUCT_RANGE[0]!r}) & (fabs({x}) < {PRODUCT_RANGE[1]!r})" for x in p)
            + ";")
        q = f"q{g.level}"
        lines.append(f"        double {q} = 1.0/{p[-1]};")
        for j in range(len(ds) - 1, 0, -1):
            lines.append(f"        const double {rs[j]} = {q}*{p[j - 1]}; {q} *= {ds[j]};")
        lines.append(f"        const double {rs[0]} = {q};")
    return lines


def check_program(nodes, outputs: list[tuple[sp.Symbol, sp.Expr]], n: int = 8) -> float:
    """Largest relative difference between the rewritten program and the expressions it
    computes (``outputs``: symbol, original expression), at n bent points, in float64."""
    env_syms = [s for _, s in INPUTS] + [beam.L]
    mods = [{"sin_shifted": lambda u: math.sin(u + math.pi / 2)}, "math"]
    compiled = []
    for nd in nodes:
        if nd[0] == "def":
            args = sorted(nd[2].free_symbols, key=str)
            compiled.append(("def", nd[1], args, sp.lambdify(args, nd[2], mods)))
        else:
            compiled.append(("group", nd[1]))
    ref = sp.lambdify(env_syms, [e for _, e in outputs], mods, cse=True)
    worst = 0.0
    for pt in _bent_points(n, seed=3):
        env = {s: float(pt[s]) for s in env_syms}
        for c in compiled:
            if c[0] == "def":
                env[c[1]] = float(c[3](*[env[a] for a in c[2]]))
            else:
                for d, r in c[1].members:
                    env[r] = 1.0 / env[d]
        for (sym, _), want in zip(outputs, ref(*[env[s] for s in env_syms])):
            worst = max(worst, abs(env[sym] - float(want)) / max(abs(float(want)), 1.0))
    if not worst <= 1e-9:
        raise AssertionError(f"the division-sharing rewrite changed a result by {worst:.3g}")
    return worst


def _status_lines(indent: str) -> list[str]:
    """The branch-free status of one element from g_sd, g_a, g_s0, g_sL, rg and v_j.."""
    jv = [f"v_{o}" for o in J_OUTPUTS]
    j_ok = " & ".join(f"fj_finite({v}) & (fabs({v}) < {J_LIMIT!r})" for v in jv)
    return [indent + ln for ln in (
        "const double sd = g_sd, a = g_a, s0 = g_s0, sL = g_sL;",
        "const double grow = (1.0 + s0*s0 + sL*sL)*(1.0 + fabs(theta_w) + fabs(theta_t));",
        f"const double m_sd = {SD_MARGIN!r}*grow, m_a = {A_MARGIN!r}*(L + fabs(a))*grow;",
        "int st = FLEXJAC_BATCH_FLEXION;",
        f"st = (rg & {j_ok}) ? st : FLEXJAC_BATCH_NO_PORT_NONFINITE;",
        "st = (fj_finite(a) & fj_finite(m_a) & (a*fabs(sd) > m_a) & ((L - a)*fabs(sd) > m_a))"
        " ? st : FLEXJAC_BATCH_NO_PORT_OUTSIDE;",
        "st = (fj_finite(sd) & fj_finite(m_sd) & (fabs(sd) > bending_tol + m_sd)) ? st"
        " : FLEXJAC_BATCH_NO_PORT_STRAIGHT;")]


def _program(outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr], share: bool):
    """cse'd straight-line program of the outputs and guards: (nodes, ops, check)."""
    exprs = [e for _, e in outputs] + list(guards.values())
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="none")
    body_exprs = _unfuse_sincos([r for _, r in repl] + list(reduced))
    names = [sp.Symbol(f"v_{o}") for o, _ in outputs] + [sp.Symbol(f"g_{k}") for k in guards]
    stmts = [(s, e) for (s, _), e in zip(repl, body_exprs)] + list(zip(names, body_exprs[len(repl):]))
    if share:
        nodes, groups = share_divisions(stmts, {beam.L})
        check = check_program(nodes, list(zip(names, exprs)))
    else:
        nodes, groups, check = [("def", s, e) for s, e in stmts], [], 0.0
    invariant = {nd[1] for nd in nodes if nd[0] == "def" and nd[2].free_symbols <= {beam.L}}
    ops = _count([nd[2] for nd in nodes if nd[0] == "def" and nd[1] not in invariant],
                 frozenset(invariant | {beam.L}))
    ops["div"] = ops.get("div", 0) + len(groups)  # the shared divisions
    ops["mul"] = ops.get("mul", 0) + sum(3 * (len(g.members) - 1) for g in groups)
    ops.pop("total")
    ops["total"] = sum(ops.values())
    return nodes, ops, check


def _loop(name: str, outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr],
          printer: _Printer, doc: str, share: bool = True) -> tuple[str, str, dict, int, float]:
    """One `#pragma omp simd` loop over the inputs: outputs, then the status of the guards."""
    nodes, ops, check = _program(outputs, guards, share)
    out_params = ", ".join(f"double *restrict {o}" for o, _ in outputs)
    in_params = ", ".join(f"const double *restrict {p}" for p, _ in INPUTS)
    proto = (f"void {name}(long n, {in_params},\n    double length, double bending_tol, "
             f"{out_params}, int *restrict status)")
    lines = [f"/* {doc} */", proto + " {", "    const double L = length;",
             "#pragma omp simd", "    for (long i = 0; i < n; ++i) {"]
    lines += [f"        const double {s.name} = {p}[i];" for p, s in INPUTS]
    lines.append("        int rg = 1; /* every product of shared denominators in range */")
    lines += _print_nodes(nodes, printer)
    lines += [f"        {o}[i] = v_{o};" for o, _ in outputs]
    lines += _status_lines("        ") + ["        status[i] = st;", "    }", "}", ""]
    return "\n".join(lines), proto + ";", ops, len(nodes), check


def _one(name: str, outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr],
         printer: _Printer, doc: str) -> tuple[str, str, dict, int]:
    """The same program for one configuration, without shared divisions (which lengthen the
    chain of dependent operations: one configuration's latency is what a servo loop waits for)."""
    nodes, ops, _ = _program(outputs, guards, share=False)
    proto = (f"int {name}(const double *restrict wrist, const double *restrict tip, double length,"
             "\n    double bending_tol, double *restrict J)")
    lines = [f"/* {doc} */", proto + " {", "    const double L = length;", "    const int rg = 1;"]
    src = ("wrist[0]", "wrist[1]", "wrist[2]", "tip[0]", "tip[1]", "tip[2]")
    lines += [f"    const double {s.name} = {v};" for (_, s), v in zip(INPUTS, src)]
    lines += [ln[4:] for ln in _print_nodes(nodes, printer)]
    lines += [f"    J[{k}] = v_{o};" for k, (o, _) in enumerate(outputs)]
    lines += _status_lines("    ") + ["    return st;", "}", ""]
    return "\n".join(lines), proto + ";", ops, len(nodes)


def build(identities: bool = True, share: bool = True) -> Kernel:
    """Derive, rewrite, check and print both loops (``identities=False``: step 2 skipped;
    ``share=False``: every division its own, step 4 of the module docstring skipped)."""
    exprs = functions._pipeline_exprs()
    inv = inversion.invert()
    slopes = [inv.wrist_slope, inv.tip_slope]
    if identities:
        new = [apply_identities(e) for e in exprs + slopes]
        err = check_identities(exprs + slopes, new)
        exprs, slopes = new[:-2], new[-2:]
    else:
        err = 0.0
    J, est = exprs[:4], exprs[4:]
    guards = {"sd": est[6], "a": est[0], "s0": slopes[0], "sL": slopes[1]}
    printer = _Printer()
    k1, p1, ops1, n1, c1 = _loop(KERNEL, list(zip(J_OUTPUTS, J)), guards, printer,
                                 "J_i row-major and a status code per configuration", share)
    k2, p2, ops2, n2, c2 = _loop(INFO_KERNEL, list(zip(J_OUTPUTS + EST_OUTPUTS, J + est)), guards,
                                 printer, "the same, and the estimate (eqs. 8-14) per configuration",
                                 share)
    k3, p3, ops3, n3 = _one(ONE, list(zip(J_OUTPUTS, J)), guards, printer,
                            "J_i row-major of one configuration (wrist[3], tip[3]); returns the status")
    return Kernel(c_text="\n".join([k1, k2, k3]), h_text="\n".join([p1, p2, p3]),
                  operations={KERNEL: ops1, INFO_KERNEL: ops2, ONE: ops3}, identity_error=err,
                  n_subexpressions={KERNEL: n1, INFO_KERNEL: n2, ONE: n3},
                  program_error=max(c1, c2))


def _banner(stamp: str, src_hash: str, k: Kernel) -> str:
    o = k.operations[KERNEL]
    kinds = ", ".join(f"{v} {n}" for n, v in sorted(o.items()) if n != "total")
    return "\n".join([
        f"/* {stamp}",
        f" * Source hash (sha256 of the derive/ sources): {src_hash}",
        f" * Written by derive/simd.py (SymPy {sp.__version__}): the paper's pipeline, eqs. (8)-(14)",
        " * then J_i of eq. (5), as structure-of-arrays loops for -O3 -ffast-math -fopenmp",
        " * -march=native, linked with -lmvec (glibc's vector math).",
        f" * {KERNEL}: {o['total']} floating-point operations per configuration",
        f" *   ({kinds}), plus the status; {k.operations[INFO_KERNEL]['total']} with the estimate "
        f"({INFO_KERNEL}).",
        " *   Divisions shared (derive/simd.py, share_divisions): the rewritten program agrees with",
        f" *   the expressions to {k.program_error:.1e} (float64, relative).",
        " * Identities applied (checked in 40-digit arithmetic, max relative difference "
        f"{k.identity_error:.1e}):",
        *[f" *   {s}" for s in IDENTITIES],
        " * status: 0 flexion (J valid); 4 straight shaft, 5 port outside (0, L), 6 J not",
        " *   finite or |J_ij| >= 1e8: J of such a row is not to be used; a row within rounding",
        " *   of a threshold is flagged too, so a caller that re-evaluates flagged rows with the",
        " *   checked scalar path returns exactly that path's codes.",
        " */", ""])


def render(src_hash: str, stamp: str, identities: bool = True,
           share: bool = True) -> tuple[str, str, Kernel]:
    """(C source, header, Kernel) as :func:`write` would write them."""
    k = build(identities, share)
    banner = _banner(stamp, src_hash, k)
    guard = "FLEXJAC_BATCH_H_INCLUDED"
    h = (banner + f"#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
         f"#define FLEXJAC_BATCH_FLEXION {FLEXION}\n"
         f"#define FLEXJAC_BATCH_NO_PORT_STRAIGHT {NO_PORT_STRAIGHT}\n"
         f"#define FLEXJAC_BATCH_NO_PORT_OUTSIDE {NO_PORT_OUTSIDE}\n"
         f"#define FLEXJAC_BATCH_NO_PORT_NONFINITE {NO_PORT_NONFINITE}\n"
         f"#define FLEXJAC_BATCH_N_ESTIMATE {len(EST_OUTPUTS)}\n\n"
         + k.h_text.replace("restrict", "FLEXJAC_RESTRICT") + "\n\n"
         "#ifdef __cplusplus\n} /* extern \"C\" */\n#endif\n#endif\n")
    h = h.replace(f"#define {guard}\n", f"#define {guard}\n\n#if defined(__cplusplus)\n"
                  "#define FLEXJAC_RESTRICT __restrict\n#else\n#define FLEXJAC_RESTRICT restrict\n"
                  "#endif\n", 1)
    c = (banner + "#include <math.h>\n#include <stdint.h>\n#include <string.h>\n\n"
         f"#include \"{STEM}.h\"\n\n"
         "#if !defined(__FAST_MATH__) || !defined(_OPENMP)\n"
         "/* Still correct, but glibc declares its vector math only with both defined. */\n"
         "#endif\n\n"
         "/* x is neither Inf nor NaN: an integer test of the exponent, which -ffast-math\n"
         " * (that assumes finite values) cannot fold away as it may fold isfinite(). */\n"
         "static inline int fj_finite(double x) {\n"
         "    uint64_t u;\n    memcpy(&u, &x, sizeof u);\n"
         "    return (u & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;\n}\n\n"
         + k.c_text)
    return c, h, k


def write(out: Path, manifest: dict) -> dict:
    """Write c/flexjac_batch.{c,h} into ``out`` and register them in its manifest.json."""
    if manifest.get("model", "paper") != "paper":
        return manifest  # the batch loop is of the paper's pipeline only
    c, h, k = render(manifest["source_hash"], manifest["stamp"])
    cdir = Path(out) / "c"
    cdir.mkdir(parents=True, exist_ok=True)
    (cdir / f"{STEM}.c").write_text(c)
    (cdir / f"{STEM}.h").write_text(h)
    for ext in ("c", "h"):
        rel = f"c/{STEM}.{ext}"
        manifest["files"][rel] = hashlib.sha256((Path(out) / rel).read_bytes()).hexdigest()
    manifest["files"] = dict(sorted(manifest["files"].items()))
    manifest["batch"] = {
        "c_source": f"c/{STEM}.c", "c_header": f"c/{STEM}.h",
        "symbols": [KERNEL, INFO_KERNEL, ONE],
        "inputs": [p for p, _ in INPUTS] + ["length", "bending_tol"],
        "outputs": list(J_OUTPUTS), "estimate_outputs": list(EST_OUTPUTS),
        "status": {"flexion": FLEXION, "no_port_straight": NO_PORT_STRAIGHT,
                   "no_port_outside": NO_PORT_OUTSIDE, "no_port_nonfinite": NO_PORT_NONFINITE},
        "margins": {"slope_difference": SD_MARGIN, "port_arc_length": A_MARGIN, "j_limit": J_LIMIT},
        "operations": k.operations, "statements": k.n_subexpressions,
        "division_sharing_max_rel_difference": k.program_error,
        "identities": list(IDENTITIES), "identity_max_rel_difference": k.identity_error,
        "flags": "-O3 -ffast-math -fopenmp -march=native; link -lmvec -lm",
    }
    (Path(out) / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    return manifest
