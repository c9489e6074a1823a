"""What a generated function is: its name, inputs, outputs and how to build it.

Every function takes flat double vectors and returns one flat vector, so the C ABI is the
same for all of them (CasADi's: ``arg``/``res`` pointer arrays, caller-owned ``iw``/``w``
work, no allocation, no mutable static state).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import sympy as sp

from .to_casadi import Translator

#: The first line of every generated file.
STAMP = "GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`."


@dataclass
class Spec:
    name: str  # without the file prefix
    doc: str
    inputs: list[tuple[str, list[sp.Symbol]]]
    outputs: list[str]  # names of the entries of the single output vector
    exprs: list[sp.Expr] | None = None  # SymPy reference (None: built numerically)
    builder: object = None  # callable(dict[str, SX]) -> list[SX], when exprs is None
    extra: dict = field(default_factory=dict)

    def casadi(self, prefix: str) -> ca.Function:
        sx_in = [ca.SX.sym(name, len(syms)) for name, syms in self.inputs]
        if self.exprs is not None:
            mapping = {s: sx[i] for (_, syms), sx in zip(self.inputs, sx_in) for i, s in enumerate(syms)}
            tr = Translator(mapping)
            out = [tr(e) for e in self.exprs]
        else:
            named = {name: sx for (name, _), sx in zip(self.inputs, sx_in)}
            out = self.builder(named)
        return ca.Function(prefix + self.name, sx_in, [ca.vertcat(*out)],
                           [n for n, _ in self.inputs], ["out"])


def sized_inputs(inputs):
    """(name, width) pairs as Spec inputs (placeholder symbols: numeric builders use the width)."""
    return [(name, [sp.Dummy() for _ in range(width)]) for name, width in inputs]
