"""The C API of the 3-D artifact: status-returning entry points over CasADi's C.

:func:`files` writes ``c/flexjac_threed_api.h`` and ``c/flexjac_threed_api.c``:

    int flexjac_threed_flexion_jacobian(wrist[7], tip[7], length, port_hint, sign_hint,
                                        bending_tol, out[FLEXJAC_THREED_N_OUT]);
    void flexjac_threed_flexion_jacobian_batch(n, wrist, tip, length, port_hint, hint_stride,
                                               sign_hint, bending_tol, out, codes);
    const char *flexjac_threed_status_reason(int code);
    int flexjac_threed_n_out(void);  ... metadata queries

The decisions are flexjac_threed_decide.h's (derive/threed/decisions.py); the Python binding
(src/flexjac/csrc/flexjac_threed_ext.c) calls these functions, so C users and Python run one
implementation.  The fixed C is derive/codegen/templates/threed_api.{h,c}.in; ``c/flexjac_threed.hpp``
(derive/codegen/templates/threed.hpp.in) is the header-only C++17 wrapper, flexjac::threed, with
Eigen overloads where Eigen is included.
"""

from __future__ import annotations

from ..codegen import version
from ..codegen.template import render
from . import decisions as D
from . import simd as simd3d
from .functions import ESTIMATE_OUT, JACOBIAN_DECISION, PIPELINE_BLOCKS, PIPELINE_OUT

API_H, API_C, HPP = "c/flexjac_threed_api.h", "c/flexjac_threed_api.c", "c/flexjac_threed.hpp"
CERTAIN = "flexjac_threed_certain_jacobian"  # the J entry point's first try (static)
EST_UNITS = {
    "port_arc_length": "m, a: wrist to port along the shaft (eq. 12)",
    "port_force_over_ei": "1/m^2, F_p/EI (eq. 11); > 0 pushes the port along -in_plane_normal",
    "port_x": "m, world (eq. 8)", "port_y": "m, world", "port_z": "m, world",
    "plane_normal_x": "1, b: unit normal of the bending plane, b . sign_hint >= 0",
    "plane_normal_y": "1", "plane_normal_z": "1",
    "chord_direction_x": "1, e: unit chord wrist -> tip, in the plane", "chord_direction_y": "1",
    "chord_direction_z": "1",
    "in_plane_normal_x": "1, n = b x e: the deflection direction", "in_plane_normal_y": "1",
    "in_plane_normal_z": "1",
    "plane_residual": "1, lam_1: sum of squared out-of-plane sines (0 noise-free)",
    "plane_definition": "1, lam_2: how well the plane is defined, ~ (bending angle)^2",
    "twist": "rad, about the tip tangent (0 for a torsion-free shaft)",
    "slope_difference": "1, y_m'(L) - y_m'(0): the bending the poses show",
    "port_deflection": "m, y_m(a), eq. (10)",
    "wrist_tangent_along_chord": "1, t_w . chord direction (<= 0: tip behind)",
    "tip_tangent_along_chord": "1, t_t . chord direction (<= 0: tip behind)",
    "hint_off_shaft": "1, sine between the sign hint and the shaft axis",
}


def _offsets() -> list[tuple[str, int]]:
    out, k = [], 0
    for name, width in PIPELINE_BLOCKS:
        out.append((name.upper(), k))
        k += width
    return out


def header(stamp: str) -> str:
    return render(
        "threed_api.h.in", stamp=stamp, guard="FLEXJAC_THREED_API_H_INCLUDED",
        estimate_lines="\n".join(f" *   [{k:2d}] {n} ({EST_UNITS[n]})" for k, n in enumerate(ESTIMATE_OUT)),
        path_lines="\n".join(f" *   {p.code:2d} FLEXJAC_THREED_PATH_{p.const}: {p.reason}" for p in D.PATHS),
        refusal_lines="\n".join(f" *  {r.code} FLEXJAC_THREED_ERR_{r.const}: {r.reason}" for r in D.REFUSALS),
        n_out=len(PIPELINE_OUT), n_estimate=len(ESTIMATE_OUT), version_defines=version.c_defines(),
        offset_defines="\n".join(f"#define FLEXJAC_THREED_OUT_{n} {k}" for n, k in _offsets()),
        estimate_enum="\n".join(f"    FLEXJAC_THREED_EST_{n.upper()} = {k},"
                                 for k, n in enumerate(ESTIMATE_OUT)))


def source(stamp: str) -> str:
    """The squared bounds of |q| and the offsets of pipeline_jacobian's decision outputs are
    computed here; the J entry's first try is the SIMD loop's row (derive/threed/simd.py)."""
    offsets = {f"o_{k}": 9 + JACOBIAN_DECISION.index(k)
               for k in ("hint_off_shaft", "wrist_tangent_along_chord", "tip_tangent_along_chord",
                         "plane_residual", "twist", "slope_difference", "port_arc_length")}
    return render(
        "threed_api.c.in", stamp=stamp, certain=CERTAIN, certain_function=simd3d.row_function(CERTAIN),
        unit_lo=repr((1 - D.QUATERNION_NORM_TOL) ** 2), unit_hi=repr((1 + D.QUATERNION_NORM_TOL) ** 2),
        n_jacobian_out=9 + len(JACOBIAN_DECISION), **offsets)


def _camel(const: str) -> str:
    return "".join(w.capitalize() for w in const.lower().split("_"))


def hpp(stamp: str) -> str:
    """The C++ wrapper; its Estimate has Estimate3D's fields (derive/threed/casadi_api.FIELDS)."""
    from .casadi_api import FIELDS

    members, copies = [], []
    for field, first, width in FIELDS:
        unit = EST_UNITS[first].split(",")[0]
        if width == 1:
            members.append(f"    double {field} = 0.0;  // {unit}")
            copies.append(f"        r.{field} = e[FLEXJAC_THREED_EST_{first.upper()}];")
        else:
            members.append(f"    Vector3 {field}{{}};  // {unit}, world")
            stem = first[:-2].upper()
            xyz = ", ".join(f"e[FLEXJAC_THREED_EST_{stem}_{c}]" for c in "XYZ")
            copies.append(f"        r.{field} = {{{xyz}}};")
    return render(
        "threed.hpp.in", stamp=stamp, guard="FLEXJAC_THREED_HPP_INCLUDED",
        path_enum="\n".join(f"    {_camel(p.const)} = {p.code},  // {p.reason}" for p in D.PATHS),
        refusal_enum="\n".join(f"    {_camel(r.const)} = {r.code},  // {r.reason}" for r in D.REFUSALS),
        estimate_members="\n".join(members), estimate_copy="\n".join(copies))


def files(stamp: str) -> dict[str, str]:
    return {API_H: header(stamp), API_C: source(stamp), HPP: hpp(stamp)}
