"""The 3-D pipeline's decisions, defined once: path codes, refusals, thresholds, status logic.

Printed as ``c/flexjac_threed_decide.h`` (the C API, the SIMD loop, the Python binding) and
``decide.py`` (the runtime names codes and reasons from it), like derive/planar/decisions.py for the
planar pipeline (same printers, same codes 0-7 where the meaning is the same).

Step 1, the **bend status** of the poses (first failing test wins, non-finite fails):

- 8 TIP_BEHIND: t_w . c <= 0 or t_t . c <= 0 (c the chord direction): a tangent points away
  from the tip, the end slopes of eqs. (13)-(14) are undefined;
- 9 PLANE_RESIDUAL: lam_1 > :data:`PLANE_RESIDUAL_MAX` (the poses disagree with any one plane);
- (10 TWIST is retired: the relative roll of the two sensors about their tangents enters
  neither J, W nor the estimate, so a gate on it refused only answers that were right; the
  twist stays an output, ``Estimate3D.twist``, for a caller that wants to see a mounting roll);
- 1 straight (|slope difference| <= bending_tol), 2 port outside (a not in (0, L)),
  3 J not finite, as the planar pipeline;
- 0 bent: the flexion model.

Step 2, the **path code**: 0 -> 0; 1-3 with a port_hint -> the 3-D lever about it (1-3), without
one -> invalid (4-6); a hint at the wrist 7, a lever not finite 11; 8-10 stay invalid whatever
the hint (the poses themselves are inconsistent).

Thresholds.  lam_1 is the sum of the squared out-of-plane sines of the chord and the two
tangents (derive/threed/inversion.py); sensor noise of the dataset contract's order
(angle 0.002 rad, position 3e-4 m over L ~ 0.35 m) gives lam_1 ~ 1e-5.  PLANE_RESIDUAL_MAX =
0.05^2 admits out-of-plane disagreement up to ~0.05 rad (25 times that noise, where the
least-squares plane is still the compromise the model absorbs: the in-plane slopes move only to
second order) and flags rows beyond it, where the tangents are no longer one plane's and the
fitted plane is decided by the disagreement, not by the bending (slopes of the small-deflection
model are themselves ~0.05-0.3 rad).

Quaternions (docs/noise.md, "Quaternions as trackers print them").  A pose's quaternion is
accepted when its norm is within :data:`QUATERNION_NORM_TOL` = 1e-3 of 1 and is then divided by
its norm before use (outside :data:`QUATERNION_EXACT_TOL` on |q|^2 - 1, where it is used as
given, so that float64 unit quaternions keep their bits).  Rounding each component to d
decimals moves the norm by at most sum_i |q_i| 0.5 10^-d <= 10^-d (sum |q_i| <= 2 for a unit
q): 1e-4 at 4 decimals, the ASCII output of common trackers; float32 moves it by about 1.2e-7.
1e-3 is ten times the first and still refuses what is no rotation (a scale, a lost sign, a
column shifted).  A quaternion given scalar first (w, x, y, z) is refused as such by the
runtime (flexjac.threed.inputs.scalar_first) when, read as (w, x, y, z), a sensor's +z is within
:data:`SCALAR_FIRST_ANGLE` of the chord in every row, and as given beyond it in most rows.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import sympy as sp

from ..codegen import decisions as shared
from ..codegen.decisions import Path, is_finite
from ..codegen.template import render
from ..planar import decisions

DEFAULT_BENDING_TOL = decisions.DEFAULT_BENDING_TOL
#: Largest accepted plane residual lam_1 (dimensionless: squared sines).
PLANE_RESIDUAL_MAX = 2.5e-3  # (0.05 rad)^2
#: A quaternion whose norm differs from 1 by more than this is refused; within it, it is
#: divided by its norm (4-decimal rounding: <= 1e-4, float32: ~1.2e-7).
QUATERNION_NORM_TOL = 1e-3
#: | |q|^2 - 1 | below which a quaternion is used as given (float64 unit quaternions: ~1e-15;
#: J then moves by ~1e-12 relative), above it divided by its norm; also the SIMD loop's test, so
#: every row that needs the division takes the checked entry point, which does it.
QUATERNION_EXACT_TOL = 1e-14
#: Angle (rad) between a sensor's +z and the chord beyond which a tangent is "far"; the runtime
#: names a scalar-first quaternion where most rows are far as given, every row near reordered.
#: The model's end slopes are within ~0.35 rad of the chord, noise adds 0.003 rad.
SCALAR_FIRST_ANGLE = 0.5
#: A sign hint within this sine of the shaft axis is refused (b's sign would be undefined);
#: the default hint (+z) falls back to +x there.
HINT_OFF_SHAFT_MIN = 1e-3
POSES_COINCIDE_REL = decisions.POSES_COINCIDE_REL
HINT_AT_WRIST_REL = decisions.HINT_AT_WRIST_REL


PATHS = (
    Path(0, "FLEXION", "flexion", True,
         "flexion model: bending plane, port and force located from the poses"),
    # 1-7 mean what the planar pipeline's mean (the lever about port_hint is the 3-D one)
    *(replace(p, reason=p.reason.replace(": lever about", ": 3-D lever about"))
      for p in decisions.PATHS[1:4]),
    *decisions.PATHS[4:8],
    Path(8, "TIP_BEHIND", "invalid", False,
         "a tangent points away from the tip (t . chord <= 0): the tip is behind the wrist along the "
         "shaft, the end slopes (eqs. 13-14) are undefined"),
    Path(9, "PLANE_RESIDUAL", "invalid", False,
         f"the chord and the tangents disagree with one bending plane (plane residual lam_1 > "
         f"{PLANE_RESIDUAL_MAX!r}, ~0.05 rad out of plane): beyond what the model absorbs"),
    Path(10, "TWIST", "invalid", False,
         "retired, never returned: the relative roll of the sensors (Estimate3D.twist) enters "
         "neither J, W nor the estimate, so no row is refused for it"),
    Path(11, "HINT_LEVER_NONFINITE", "invalid", False,
         "lever Jacobian about port_hint not finite (port_hint too far from the wrist)"),
)
CODES = {p.const: p.code for p in PATHS}
NO_HINT_OFFSET = CODES["NO_PORT_STRAIGHT"] - CODES["HINT_STRAIGHT"]


@dataclass(frozen=True)
class Refusal:
    code: int
    const: str
    argument: str  # the Python argument it names
    reason: str


REFUSALS = (
    Refusal(-1, "NULL_ARGUMENT", "", "a required pointer argument is NULL"),
    Refusal(-2, "BAD_LENGTH", "length", "length must be a finite number > 0 (m)"),
    Refusal(-3, "BAD_BENDING_TOL", "bending_tol", "bending_tol must be a finite number >= 0"),
    Refusal(-4, "NONFINITE_INPUT", "", "an input (pose, port_hint, sign_hint) is Inf or NaN"),
    Refusal(-5, "POSES_COINCIDE", "tip_pose",
            "wrist and tip closer than 1e-12 of length: the chord is undefined (is length in m?)"),
    Refusal(-6, "WRIST_QUATERNION", "wrist_pose",
            f"the wrist quaternion's norm is not 1 within {QUATERNION_NORM_TOL!r} (columns 3-6: "
            "qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)"),
    Refusal(-7, "TIP_QUATERNION", "tip_pose",
            f"the tip quaternion's norm is not 1 within {QUATERNION_NORM_TOL!r} (columns 3-6: "
            "qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)"),
    Refusal(-8, "HINT_ALONG_SHAFT", "sign_hint",
            f"sign_hint is zero or along the shaft (sine to the shaft axis < {HINT_OFF_SHAFT_MIN!r}): "
            "it cannot choose the sign of the plane normal"),
)

# --- the logic, as SymPy expressions ---------------------------------------------------------
sd, a, L, tol = sp.symbols("slope_difference port_arc_length length bending_tol", real=True)
tw_c, tt_c, lam1, twist = sp.symbols("wrist_tangent_along_chord tip_tangent_along_chord "
                                     "plane_residual twist", real=True)
j_ok, has_hint, at_wrist, lever_ok, status = sp.symbols("j_ok has_hint hint_at_wrist lever_ok bend_status")
code_sym = sp.Symbol("path_code", integer=True)
fin = lambda x: sp.Eq(is_finite(x), 1)  # noqa: E731


def bend_status_expr() -> sp.Expr:
    ahead = sp.And(fin(tw_c), fin(tt_c), tw_c > 0, tt_c > 0)
    planar = sp.And(fin(lam1), lam1 <= PLANE_RESIDUAL_MAX)
    bent = sp.And(fin(sd), sp.Abs(sd) > tol)
    inside = sp.And(fin(a), a > 0, a < L)
    return sp.Piecewise((CODES["TIP_BEHIND"], sp.Not(ahead)),
                        (CODES["PLANE_RESIDUAL"], sp.Not(planar)),
                        (CODES["HINT_STRAIGHT"], sp.Not(bent)),
                        (CODES["HINT_OUTSIDE"], sp.Not(inside)),
                        (CODES["HINT_NONFINITE"], sp.Not(sp.Eq(j_ok, 1))),
                        (CODES["FLEXION"], True))


def path_code_expr() -> sp.Expr:
    lever_status = sp.Or(*(sp.Eq(status, k) for k in (1, 2, 3)))
    return sp.Piecewise((status, sp.Not(lever_status)),  # 0 and the inconsistent poses 8-10
                        (status + NO_HINT_OFFSET, sp.Eq(has_hint, 0)),
                        (CODES["HINT_AT_WRIST"], sp.Eq(at_wrist, 1)),
                        (CODES["HINT_LEVER_NONFINITE"], sp.Eq(lever_ok, 0)),
                        (status, True))


def path_valid_expr() -> sp.Expr:
    return sp.Piecewise((1, sp.Or(*(sp.Eq(code_sym, p.code) for p in PATHS if p.valid))), (0, True))


def check() -> list[str]:
    """The printed logic agrees with the table on every case (evaluated through SymPy)."""
    import math

    f_status = sp.lambdify([tw_c, tt_c, lam1, twist, sd, a, L, tol, j_ok], bend_status_expr(),
                           {"is_finite": lambda x: int(math.isfinite(x))})
    f_code = sp.lambdify([status, has_hint, at_wrist, lever_ok], path_code_expr())
    nan = float("nan")
    cases = [((1, 1, 0, 0, 0.1, 0.1, 0.3, 1e-9, 1), 0), ((-0.1, 1, 0, 0, 0.1, 0.1, 0.3, 1e-9, 1), 8),
             ((1, nan, 0, 0, 0.1, 0.1, 0.3, 1e-9, 1), 8), ((1, 1, 0.01, 0, 0.1, 0.1, 0.3, 1e-9, 1), 9),
             ((1, 1, 0, 0.2, 0.1, 0.1, 0.3, 1e-9, 1), 0), ((1, 1, 0, 3.0, 0.1, 0.1, 0.3, 1e-9, 1), 0),
             ((1, 1, 0, nan, 0.1, 0.1, 0.3, 1e-9, 1), 0), ((1, 1, 0, 0, 0.0, 0.1, 0.3, 1e-9, 1), 1),
             ((1, 1, 0, 0, 0.1, 0.4, 0.3, 1e-9, 1), 2), ((1, 1, 0, 0, 0.1, 0.1, 0.3, 1e-9, 0), 3)]
    for args, want in cases:
        if int(f_status(*args)) != want:
            raise ArithmeticError(f"3-D bend status of {args}: {f_status(*args)}, want {want}")
    for s in (0, 1, 2, 3, 8, 9, 10):
        for hint in (0, 1):
            got = int(f_code(s, hint, 0, 1))
            want = s if s in (0, 8, 9, 10) or hint else s + NO_HINT_OFFSET
            if got != want:
                raise ArithmeticError(f"3-D path code of status {s}, hint {hint}: {got}")
    if int(f_code(1, 1, 1, 1)) != 7 or int(f_code(2, 1, 0, 0)) != 11:
        raise ArithmeticError("3-D path code: hint at wrist / lever not finite")
    return ["3-D decisions: bend status and path code agree with their specification on every case"]


def c_header(stamp: str) -> str:
    c = shared.CPrinter()
    return render(
        "threed_decide.h.in", stamp=stamp,
        path_enum=shared.enum(PATHS, "FLEXJAC_THREED_PATH_"),
        refusal_enum=shared.enum(REFUSALS, "FLEXJAC_THREED_ERR_"),
        n_paths=len(PATHS), no_hint_offset=NO_HINT_OFFSET,
        plane_residual_max=repr(PLANE_RESIDUAL_MAX),
        quaternion_norm_tol=repr(QUATERNION_NORM_TOL), quaternion_exact_tol=repr(QUATERNION_EXACT_TOL),
        hint_off_shaft_min=repr(HINT_OFF_SHAFT_MIN),
        poses_coincide_rel=repr(POSES_COINCIDE_REL), hint_at_wrist_rel=repr(HINT_AT_WRIST_REL),
        default_bending_tol=repr(DEFAULT_BENDING_TOL),
        bend_status=c.doprint(bend_status_expr()), path_code=c.doprint(path_code_expr()),
        path_valid=c.doprint(path_valid_expr()),
        reason_cases=shared.cases(PATHS) + "\n" + shared.cases(REFUSALS))


def python_source(stamp: str) -> str:
    p = shared.PyPrinter()
    rows = shared.path_rows(PATHS)
    refs = "\n".join(f"    ({r.code}, {r.const!r}, {r.argument!r}, {r.reason!r}),"
                     for r in REFUSALS)
    consts = shared.path_constants(PATHS)
    return f'''"""{stamp}
The 3-D pipeline's decisions (derive/threed/decisions3d.py) over numpy arrays."""

import numpy

PATHS = (  # code, constant, name, valid, reason
{rows}
)
REFUSALS = (  # code, constant, argument, reason
{refs}
)
{consts}
NO_HINT_OFFSET = {NO_HINT_OFFSET}
PLANE_RESIDUAL_MAX = {PLANE_RESIDUAL_MAX!r}
QUATERNION_NORM_TOL = {QUATERNION_NORM_TOL!r}
QUATERNION_EXACT_TOL = {QUATERNION_EXACT_TOL!r}
SCALAR_FIRST_ANGLE = {SCALAR_FIRST_ANGLE!r}
HINT_OFF_SHAFT_MIN = {HINT_OFF_SHAFT_MIN!r}
POSES_COINCIDE_REL = {POSES_COINCIDE_REL!r}
HINT_AT_WRIST_REL = {HINT_AT_WRIST_REL!r}
DEFAULT_BENDING_TOL = {DEFAULT_BENDING_TOL!r}


def bend_status(wrist_tangent_along_chord, tip_tangent_along_chord, plane_residual, twist,
                slope_difference, port_arc_length, length, bending_tol, j_ok):
    return {p.doprint(bend_status_expr())}


def path_code(bend_status, has_hint, hint_at_wrist, lever_ok):
    return {p.doprint(path_code_expr())}


def path_valid(path_code):
    return {p.doprint(path_valid_expr())}
'''

