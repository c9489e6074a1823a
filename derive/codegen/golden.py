"""Golden vectors: inputs and reference outputs of every generated function, shipped with
the artifact so that tests and `make bench` can check any backend with numpy alone.

A function with SymPy expressions is evaluated from those expressions (before any
rewrite) in 30-digit arithmetic (mpmath); one built numerically (the unrolled Newton
solves of eq. 18 and the effect equilibria) from its CasADi graph in float64, and says so.
Each physics package chooses the inputs (derive/planar/golden.py, derive/threed/artifact.py).
"""

from __future__ import annotations

import json

import casadi as ca
import mpmath
import numpy as np
import sympy as sp

DIGITS = 30


def reference(spec, func: ca.Function, inputs: list[list[float]]) -> tuple[list[str], str]:
    if spec.exprs is not None:
        syms = [s for _, ss in spec.inputs for s in ss]
        f = sp.lambdify(syms, spec.exprs, modules="mpmath")
        with mpmath.workdps(DIGITS + 10):
            vals = f(*[mpmath.mpf(x) for v in inputs for x in v])
            return [mpmath.nstr(mpmath.mpf(v), DIGITS, min_fixed=0, max_fixed=0) for v in vals], \
                f"sympy expressions, mpmath {DIGITS} digits"
    out = np.asarray(func(*[ca.DM(v) for v in inputs])).ravel()
    return [repr(float(v)) for v in out], "casadi graph, float64"


def json_text(vecs: dict) -> str:
    return json.dumps(vecs, indent=None, separators=(",", ":"), sort_keys=True) + "\n"
