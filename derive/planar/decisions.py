"""The decisions of the pipeline, defined once: path codes, their names and reasons, and
the status logic that picks a path for each configuration.

Everything a runtime needs to decide which Jacobian a configuration gets is here and
nowhere else: :func:`c_header` prints it as ``flexjac_decide.h`` (used by the scalar
binding, the SIMD loop and C users), :func:`python_source` as ``decide.py`` (used by the
CasADi backend and to name codes in Python), and PATHS as JSON for the manifest (derive/codegen/decisions.py).

The logic, in two steps:

1. **Bend status** of the poses: 0 the flexion model applies; 1 the shaft is straight
   (|slope difference| <= bending_tol: the poses carry no information about the port);
   2 the port estimate lies outside the shaft (a not in (0, L)); 3 the flexion Jacobian is
   not finite.  The first failing test wins, in that order.  Non-finite inputs to a test
   fail it.  ``margin_sd`` and ``margin_a`` widen the thresholds (0 for the checked scalar
   path; the SIMD loop flags rows within rounding of a threshold, see derive/planar/simd.py).
2. **Path code** from the bend status and the caller's ``port_hint``: bent -> 0; else
   with a usable hint the lever Jacobian about it (codes 1-3, the bend status), without
   one the row is invalid (codes 4-6, status + 3); a hint at the wrist (7) or whose lever
   is not finite (9) is invalid too; a model that cannot locate the port at all (clamped
   wrist) without a hint is 8.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..codegen import decisions as shared
from ..codegen.decisions import Path, is_finite
from ..codegen.template import render

PATHS = (
    Path(0, "FLEXION", "flexion", True, "flexion model: port located from the endpoint poses"),
    Path(1, "HINT_STRAIGHT", "port_hint", True,
         "straight shaft (|slope difference| <= bending_tol): lever about port_hint"),
    Path(2, "HINT_OUTSIDE", "port_hint", True,
         "port estimate outside the shaft (a not in (0, L)): lever about port_hint"),
    Path(3, "HINT_NONFINITE", "port_hint", True,
         "flexion Jacobian not finite (deflection beyond the model): lever about port_hint"),
    Path(4, "NO_PORT_STRAIGHT", "invalid", False,
         "straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; "
         "pass port_hint"),
    Path(5, "NO_PORT_OUTSIDE", "invalid", False,
         "port estimate outside the shaft (a not in (0, L)); pass port_hint"),
    Path(6, "NO_PORT_NONFINITE", "invalid", False,
         "flexion Jacobian not finite (deflection beyond the model); pass port_hint"),
    Path(7, "HINT_AT_WRIST", "invalid", False, "port_hint coincides with the wrist: no lever Jacobian"),
    Path(8, "NEEDS_PORT", "invalid", False,
         "this model (clamped wrist) cannot locate the port from the poses; pass port_hint"),
    Path(9, "HINT_LEVER_NONFINITE", "invalid", False,
         "lever Jacobian about port_hint not finite (port_hint too far from the wrist)"),
)
CODES = {p.const: p.code for p in PATHS}
#: Bend statuses (step 1) are the codes 0-3; without a hint a status s becomes s + this.
NO_HINT_OFFSET = CODES["NO_PORT_STRAIGHT"] - CODES["HINT_STRAIGHT"]
#: A port_hint closer to the wrist than this times L gives no lever (code 7).
HINT_AT_WRIST_REL = 1e-12

# --- the logic, as SymPy expressions (printed into each language below) ------------------
sd, a, L, tol, m_sd, m_a = sp.symbols("slope_difference port_arc_length length bending_tol "
                                      "margin_sd margin_a", real=True)
ABS_SD = sp.Symbol("abs_slope_difference", nonnegative=True)
j_ok, has_hint, at_wrist, lever_ok, status = sp.symbols("j_ok has_hint hint_at_wrist lever_ok "
                                                        "bend_status")


path_code_symbol = sp.Symbol("path_code", integer=True)
#: The port a path's Jacobian pivots about (FlexionInfo.port_position): the estimate's
#: (the flexion model), the caller's port_hint (the lever paths) or none (no Jacobian).
PIVOT_ESTIMATE, PIVOT_HINT, PIVOT_NONE = 0, 1, 2


def bend_status_expr() -> sp.Expr:
    """Step 1 (see the module docstring)."""
    fin = lambda x: sp.Eq(is_finite(x), 1)  # noqa: E731
    straight_ok = sp.And(fin(sd), fin(m_sd), sp.Abs(sd) > tol + m_sd)
    inside_ok = sp.And(fin(a), fin(m_a), a * sp.Abs(sd) > m_a, (L - a) * sp.Abs(sd) > m_a)
    return sp.Piecewise((CODES["HINT_STRAIGHT"], sp.Not(straight_ok)),
                        (CODES["HINT_OUTSIDE"], sp.Not(inside_ok)),
                        (CODES["HINT_NONFINITE"], sp.Not(sp.Eq(j_ok, 1))),
                        (CODES["FLEXION"], True))


def path_code_expr() -> sp.Expr:
    """Step 2 (see the module docstring)."""
    return sp.Piecewise((CODES["FLEXION"], sp.Eq(status, 0)),
                        (status + NO_HINT_OFFSET, sp.Eq(has_hint, 0)),
                        (CODES["HINT_AT_WRIST"], sp.Eq(at_wrist, 1)),
                        (CODES["HINT_LEVER_NONFINITE"], sp.Eq(lever_ok, 0)),
                        (status, True))


def _any_code(codes) -> sp.Basic:
    return sp.Or(*(sp.Eq(path_code_symbol, c) for c in codes))


def path_valid_expr() -> sp.Expr:
    """1 where the path gives a usable Jacobian (the table's ``valid``), else 0."""
    return sp.Piecewise((1, _any_code(p.code for p in PATHS if p.valid)), (0, True))


def pivot_expr() -> sp.Expr:
    """PIVOT_ESTIMATE, PIVOT_HINT or PIVOT_NONE of a path code (from the table)."""
    return sp.Piecewise((PIVOT_ESTIMATE, sp.Eq(path_code_symbol, CODES["FLEXION"])),
                        (PIVOT_HINT, _any_code(p.code for p in PATHS if p.name == "port_hint")),
                        (PIVOT_NONE, True))


def check() -> list[str]:
    """The logic does what the docstring says, on every combination of its tests."""
    facts = []
    bend = sp.lambdify((sd, a, L, j_ok, tol, m_sd, m_a), bend_status_expr(),
                       {"is_finite": lambda x: int(bool(sp.Float(x).is_finite))})
    cases = {(0.0, 0.1, 1): 1, (1e-3, 0.1, 1): 0, (1e-3, -0.1, 1): 2, (1e-3, 1.1, 1): 2,
             (1e-3, 0.1, 0): 3, (float("nan"), 0.1, 1): 1, (1e-3, float("nan"), 1): 2}
    for (s, av, j), want in cases.items():
        got = int(bend(s, av, 1.0, j, 1e-9, 0.0, 0.0))
        if got != want:
            raise ArithmeticError(f"bend status of sd={s}, a={av}, j_ok={j}: {got}, expected {want}")
    code = sp.lambdify((status, has_hint, at_wrist, lever_ok), path_code_expr())
    for s in range(4):
        for h in (0, 1):
            for w in (0, 1):
                for lv in (0, 1):
                    got = int(code(s, h, w, lv))
                    want = (0 if s == 0 else s + NO_HINT_OFFSET if not h else 7 if w else
                            9 if not lv else s)
                    if got != want:
                        raise ArithmeticError(f"path code of {(s, h, w, lv)}: {got}, expected {want}")
                    if PATHS[got].valid != (got <= 3):
                        raise ArithmeticError(f"path {got}: valid flag inconsistent")
    valid = sp.lambdify((path_code_symbol,), path_valid_expr())
    pivot = sp.lambdify((path_code_symbol,), pivot_expr())
    for p in PATHS:
        want = (PIVOT_ESTIMATE if p.name == "flexion" else PIVOT_HINT if p.name == "port_hint"
                else PIVOT_NONE)
        if bool(valid(p.code)) != p.valid or int(pivot(p.code)) != want or (want == PIVOT_NONE) == p.valid:
            raise ArithmeticError(f"path {p.code}: valid / pivot disagree with the table")
    refuse = sp.lambdify((L, poses_finite, chord), refusal_expr(),
                         {"is_finite": lambda x: int(bool(sp.Float(x).is_finite))})
    nan, inf = float("nan"), float("inf")
    for args, want in (((1.0, 1, 0.5), 0), ((5e-324, 1, 0.5), 0), ((0.0, 1, 0.5), -2),
                       ((-1.0, 1, 0.5), -2), ((nan, 1, 0.5), -2), ((inf, 1, 0.5), -2),
                       ((-1.0, 0, 0.0), -2), ((1.0, 0, 0.5), -4), ((1.0, 0, nan), -4),
                       ((1.0, 1, 0.0), -5), ((1.0, 1, 1e-13), -5), ((1.0, 1, 1e-11), 0)):
        if int(refuse(*args)) != want:
            raise ArithmeticError(f"refusal of (length, poses_finite, chord) = {args}: "
                                  f"{int(refuse(*args))}, expected {want}")
    facts.append("decisions: bend status and path code agree with their specification on every case")
    return facts


def c_header(stamp: str) -> str:
    """flexjac_decide.h: the codes, the two steps as inline functions, names and reasons."""
    c = shared.CPrinter()
    return render(
        "planar_decide.h.in", stamp=stamp,
        path_enum=shared.enum(PATHS, "FLEXJAC_PATH_"),
        n_paths=len(PATHS), no_hint_offset=NO_HINT_OFFSET, hint_at_wrist_rel=repr(HINT_AT_WRIST_REL),
        pivot_estimate=PIVOT_ESTIMATE, pivot_hint=PIVOT_HINT, pivot_none=PIVOT_NONE,
        bend_status=c.doprint(bend_status_expr()), path_code=c.doprint(path_code_expr()),
        path_valid=c.doprint(path_valid_expr()), pivot=c.doprint(pivot_expr()),
        reason_cases=shared.cases(PATHS), name_cases=shared.cases(PATHS, "name"))


def python_source(stamp: str) -> str:
    """decide.py: the same two steps over numpy arrays, and the path table."""
    p = shared.PyPrinter()
    rows, consts = shared.path_rows(PATHS), shared.path_constants(PATHS)
    return f'''"""{stamp}
The pipeline's decisions (derive/decisions.py) over numpy arrays."""

import numpy

PATHS = (  # code, constant, name, valid, reason
{rows}
)
{consts}
NO_HINT_OFFSET = {NO_HINT_OFFSET}
HINT_AT_WRIST_REL = {HINT_AT_WRIST_REL!r}
PIVOT_ESTIMATE, PIVOT_HINT, PIVOT_NONE = {PIVOT_ESTIMATE}, {PIVOT_HINT}, {PIVOT_NONE}
#: wrist and tip closer than this times L: refused (the chord angle, eq. 9, is undefined)
POSES_COINCIDE_REL = {POSES_COINCIDE_REL!r}
#: |det(J_i J_r)| <= this times ||J_i J_r||_F^2: eq. (4) has no step
STEP_SINGULAR_REL = {STEP_SINGULAR_REL!r}


def bend_status(slope_difference, port_arc_length, length, j_ok, bending_tol, margin_sd=0.0,
                margin_a=0.0):
    """0 bent, 1 straight, 2 port outside (0, L), 3 J not finite; elementwise."""
    with numpy.errstate(invalid="ignore", over="ignore"):
        abs_slope_difference = numpy.abs(slope_difference)  # once, not per test
        return numpy.asarray({p.doprint(bend_status_expr().xreplace({sp.Abs(sd): ABS_SD}))},
                             dtype=numpy.int32)


def path_code(bend_status, has_hint, hint_at_wrist, lever_ok):
    """The path code from the bend status and the caller's port_hint; elementwise."""
    return numpy.asarray({p.doprint(path_code_expr())}, dtype=numpy.int32)


def path_valid(path_code):
    """True where the path code gives a usable Jacobian; elementwise."""
    return numpy.asarray({p.doprint(path_valid_expr())}, dtype=bool)


def pivot(path_code):
    """PIVOT_ESTIMATE, PIVOT_HINT or PIVOT_NONE: the port each Jacobian pivots about."""
    return numpy.asarray({p.doprint(pivot_expr())}, dtype=numpy.int32)
'''



# --- refusals of the C API (derive/planar/c_api.py): bad input as a negative status ---------
@dataclass(frozen=True)
class Refusal:
    code: int
    const: str  # FLEXJAC_ERR_<const> in C
    reason: str


#: What the C entry points refuse (the Python API raises ValueError naming the argument for
#: the same inputs, and FlexionError for STEP_SINGULAR).  Negative, so that no code of
#: PATHS is ever taken for one; checked in this order.
REFUSALS = (
    Refusal(-1, "NULL_ARGUMENT", "a required pointer argument is NULL"),
    Refusal(-2, "BAD_LENGTH", "length must be a finite number > 0 (m)"),
    Refusal(-3, "BAD_BENDING_TOL", "bending_tol must be a finite number >= 0"),
    Refusal(-4, "NONFINITE_INPUT", "an input (pose, port_hint, target or robot Jacobian) is Inf or NaN"),
    Refusal(-5, "POSES_COINCIDE",
            "wrist and tip closer than 1e-12 of length: the chord angle (eq. 9) is undefined "
            "(is length in m?)"),
    Refusal(-6, "STEP_SINGULAR", "J_i J_r is singular: eq. (4) has no step"),
)
REFUSAL_CODES = {r.const: r.code for r in REFUSALS}


#: Inputs of :func:`refusal_expr` besides length: 1 where the six pose numbers are finite, and
#: the wrist-tip distance (m).
poses_finite, chord = sp.symbols("poses_finite chord", real=True)


def refusal_expr() -> sp.Expr:
    """The C API's refusal of its pose arguments, in its order, for the interfaces that cannot
    raise (the ``status`` output of the named CasADi functions, derive/planar/casadi_api.py):
    BAD_LENGTH where ``length`` is not a finite number > 0, NONFINITE_INPUT where a pose number
    is Inf or NaN, POSES_COINCIDE where wrist and tip are within POSES_COINCIDE_REL * length;
    else 0.  (A NaN port_hint is no refusal there: it means "no hint", codes 4-6.)"""
    length_ok = sp.And(sp.Eq(is_finite(L), 1), L > 0)
    return sp.Piecewise((REFUSAL_CODES["BAD_LENGTH"], sp.Not(length_ok)),
                        (REFUSAL_CODES["NONFINITE_INPUT"], sp.Not(sp.Eq(poses_finite, 1))),
                        (REFUSAL_CODES["POSES_COINCIDE"], sp.Not(chord > POSES_COINCIDE_REL * L)),
                        (0, True))


#: Wrist and tip closer than this times L: refused (POSES_COINCIDE).
POSES_COINCIDE_REL = 1e-12
#: |det(J_i J_r)| <= this times ||J_i J_r||_F^2: no step (STEP_SINGULAR).
STEP_SINGULAR_REL = 1e-14
#: The default bending_tol of every interface (flexjac.BENDING_TOL in Python).
DEFAULT_BENDING_TOL = 1e-9
