"""Translate SymPy expressions into CasADi SX graphs.

A small tree walk instead of ``lambdify``: it keeps shared subexpressions
shared (one SX node per distinct SymPy node) and maps exactly the
functions the derivation uses, failing loudly on anything else.
"""

from __future__ import annotations

import casadi as ca
import sympy as sp


def square(x):
    return x * x


_UNARY = {
    sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan, sp.atan: ca.atan,
    sp.asin: ca.asin, sp.acos: ca.acos, sp.exp: ca.exp, sp.log: ca.log,
    sp.Abs: ca.fabs, sp.sign: ca.sign, sp.sinh: ca.sinh, sp.cosh: ca.cosh,
}


class Translator:
    def __init__(self, symbols: dict[sp.Symbol, ca.SX]):
        self.cache: dict[sp.Basic, ca.SX] = dict(symbols)

    def __call__(self, expr) -> ca.SX:
        expr = sp.sympify(expr)
        hit = self.cache.get(expr)
        if hit is not None:
            return hit
        out = self._node(expr)
        self.cache[expr] = out
        return out

    def _node(self, e: sp.Basic) -> ca.SX:
        if e.is_Number:
            return ca.SX(float(e))
        if e is sp.pi:
            return ca.SX(float(sp.pi))
        if e.is_Symbol:
            raise KeyError(f"free symbol {e} has no CasADi input")
        args = [self(arg) for arg in e.args] if not isinstance(e, sp.Piecewise) else None
        if e.is_Add:
            total = args[0]
            for arg in args[1:]:
                total = total + arg
            return total
        if e.is_Mul:
            prod = args[0]
            for arg in args[1:]:
                prod = prod * arg
            return prod
        if e.is_Pow:
            base, exp = e.args
            if exp == sp.Rational(1, 2):
                return ca.sqrt(args[0])
            if exp == -sp.Rational(1, 2):
                return 1 / ca.sqrt(args[0])
            if exp.is_Integer:
                n = int(exp)
                if n == -1:
                    return 1 / args[0]
                if n == 2:
                    return square(args[0])
                if 0 < n:
                    return ca.constpow(args[0], n)
                return 1 / ca.constpow(args[0], -n)
            return ca.power(args[0], args[1])
        if isinstance(e, sp.atan2):
            return ca.atan2(args[0], args[1])
        if isinstance(e, (sp.Max, sp.Min)):
            fold = ca.fmax if isinstance(e, sp.Max) else ca.fmin
            out = args[0]
            for arg in args[1:]:
                out = fold(out, arg)
            return out
        if isinstance(e, sp.Piecewise):
            *pieces, (last, cond) = e.args
            if cond is not sp.true:
                raise ValueError("Piecewise without a default branch")
            out = self(last)
            for value, cond in reversed(pieces):
                out = ca.if_else(self(cond), self(value), out)
            return out
        if isinstance(e, sp.core.relational.Relational):
            lhs, rhs = args
            return {"<=": lhs <= rhs, "<": lhs < rhs, ">=": lhs >= rhs, ">": lhs > rhs}[e.rel_op]
        fn = _UNARY.get(type(e))
        if fn is not None:
            return fn(args[0])
        raise NotImplementedError(f"no CasADi translation for {type(e).__name__}: {e}")
