"""Shared divisions: reciprocals that do not depend on one another computed with one
hardware division (Montgomery's trick), checked against the expressions they compute.

Build time only; used by derive/planar/simd.py for the vector loop, whose bottleneck is the divider.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from . import beam
from .identities import INPUTS, bent_points

#: Every partial product of shared denominators must stay in this range, far from overflow
#: and from the subnormals, where a product would lose digits (the loop flags other rows).
PRODUCT_RANGE = (1e-150, 1e150)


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
            raise ArithmeticError("share_divisions: cyclic program")
        i = min(ready, key=lambda j: nodes[j][3])
        done.add(i)
        order.append(i)
    out = [(nodes[i][0], nodes[i][1], nodes[i][2]) if nodes[i][0] == "def" else ("group", nodes[i][1])
           for i in order]
    return out, sorted(groups.values(), key=lambda g: g.level)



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
    for pt in bent_points(n, seed=3):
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
        raise ArithmeticError(f"the division-sharing rewrite changed a result by {worst:.3g}")
    return worst
