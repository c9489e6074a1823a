"""Floating-point operation counts of straight-line SymPy programs (for the C banners)."""

from __future__ import annotations

import sympy as sp


def count(exprs: list[sp.Expr], invariant: frozenset = frozenset()) -> dict:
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

