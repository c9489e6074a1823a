"""What every model's decisions share: the path table's row, the ``is_finite`` test, the C and
numpy printers of the status logic, and the table's JSON and switch-case forms.

Each model defines its own paths, refusals, thresholds and logic (derive/planar/decisions.py,
derive/threed/decisions.py) as SymPy expressions; these printers turn them into its
``..._decide.h`` (from a template in derive/codegen/templates/) and its ``decide.py``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter


@dataclass(frozen=True)
class Path:
    code: int
    const: str  # C / Python constant name
    name: str  # FlexionInfo.path
    valid: bool  # a usable Jacobian
    reason: str


class is_finite(sp.Function):  # noqa: N801  (printed as a call in each language)
    """1 where the argument is neither Inf nor NaN."""


class CPrinter(C99CodePrinter):
    def _print_is_finite(self, expr):
        return f"flexjac_is_finite({self._print(expr.args[0])})"

    def _print_Piecewise(self, expr):  # nested ternaries, evaluated branch-free by the caller
        *pieces, (last, _) = expr.args
        out = self._print(last)
        for value, cond in reversed(pieces):
            out = f"(({self._print(cond)}) ? {self._print(value)} : {out})"
        return out

    def _print_Abs(self, expr):
        return f"fabs({self._print(expr.args[0])})"

    def _print_And(self, expr):  # & not &&: no branches in the vector loop; (int): clang's
        return " & ".join(f"((int)({self._print(x)}))" for x in expr.args)  # -Wbitwise-instead-of-logical

    def _print_Or(self, expr):
        return " | ".join(f"((int)({self._print(x)}))" for x in expr.args)


class PyPrinter(NumPyPrinter):
    def _print_is_finite(self, expr):
        return f"numpy.isfinite({self._print(expr.args[0])})"

    def _print_And(self, expr):  # elementwise, broadcasting scalars and arrays
        return " & ".join(f"({self._print(x)})" for x in expr.args)

    def _print_Or(self, expr):
        return " | ".join(f"({self._print(x)})" for x in expr.args)

    def _print_Piecewise(self, expr):  # nested where: broadcasts scalars and arrays alike
        *pieces, (last, _) = expr.args
        out = self._print(last)
        for value, cond in reversed(pieces):
            out = f"numpy.where({self._print(cond)}, {self._print(value)}, {out})"
        return out


def table(paths) -> list[dict]:
    """The path table as JSON-ready rows (the manifest's "paths")."""
    return [{"code": p.code, "const": p.const, "name": p.name, "valid": p.valid, "reason": p.reason}
            for p in paths]



def enum(rows, prefix: str) -> str:
    """The entries of a C enum, ``PREFIXCONST = CODE`` (no trailing comma, C89)."""
    return ",\n".join(f"    {prefix}{r.const} = {r.code}" for r in rows)


def cases(rows, field: str = "reason") -> str:
    """``case CODE: return "FIELD";`` lines of a C switch, one per row."""
    return "\n".join(f"    case {r.code}: return \"{getattr(r, field)}\";" for r in rows)


def path_rows(paths) -> str:
    """The PATHS tuple's rows of decide.py."""
    return "\n".join(f"    ({x.code}, {x.const!r}, {x.name!r}, {x.valid!r}, {x.reason!r}),"
                     for x in paths)


def path_constants(paths) -> str:
    return "\n".join(f"{x.const} = {x.code}" for x in paths)
