"""The C and C++ API of an artifact: status-returning entry points over CasADi's C.

For every model with a pipeline (``flexion_jacobian`` and ``lever_jacobian``: the paper's
and each specialized model.toml), :func:`files` writes

    c/flexjac_api.h, c/flexjac_api.c   PREFIXpipeline (the flexion Jacobian with its path
                                       code), PREFIXstep (eq. 4), PREFIXstatus_reason
    c/flexjac.hpp                      a header-only C++17 wrapper (std::array, enum class)

The decisions are not written here: the path codes and the status logic are
flexjac_decide.h's (derive/planar/decisions.py, PATHS), the refusals of bad input are
derive/planar/decisions.py's REFUSALS, printed into the header.  The Python binding
(src/flexjac/csrc/flexjac_ext.c) calls these functions, so C users and Python run one
implementation.  The fixed C is derive/codegen/templates/planar_api.{h,c}.in (with the
pipeline's tail for a pinned or a clamped wrist) and planar.hpp.in.
"""

from __future__ import annotations

from ..codegen import version
from ..codegen.template import render
from . import decisions
from .functions import ESTIMATE_OUT

API_H, API_C, HPP = "c/flexjac_api.h", "c/flexjac_api.c", "c/flexjac.hpp"
#: Units of the estimate entries (SI).
EST_UNITS = {"port_arc_length": "m, a: wrist to port along the shaft",
             "port_force_over_ei": "1/m^2, F_p / EI", "port_deflection": "m, y_m(a), eq. (10)",
             "port_x": "m, world", "port_y": "m, world", "chord_angle": "rad, eq. (9)",
             "slope_difference": "1, y_m'(L) - y_m'(0): the bending the poses show"}


def has_pipeline(specs) -> bool:
    names = {s.name for s in specs}
    return {"flexion_jacobian", "lever_jacobian"} <= names


def _camel(const: str) -> str:
    return "".join(w.capitalize() for w in const.lower().split("_"))


def _header(stamp: str, prefix: str, stem: str, clamped: bool) -> str:
    hint = ("port_hint: the port position [2] (m, world), required: this model (clamped wrist)\n"
            " *   cannot locate the port from the poses (NULL: FLEXJAC_PATH_NEEDS_PORT); bending_tol\n"
            " *   is not used." if clamped else
            "port_hint: NULL or the port position [2] (m, world): where the poses cannot\n"
            " *   locate the port (straight shaft, ...), the lever Jacobian about it (codes 1-3).")
    return render(
        "planar_api.h.in", stamp=stamp, prefix=prefix, stem=stem, guard=f"{prefix.upper()}API_H_INCLUDED",
        version_defines=version.c_defines(),
        estimate_lines="\n".join(f" *   estimate[{k}] {n} ({EST_UNITS[n]})"
                                  for k, n in enumerate(ESTIMATE_OUT)),
        port_hint_doc=hint,
        path_lines="\n".join(f" *   {p.code} FLEXJAC_PATH_{p.const}: {p.reason}" for p in decisions.PATHS),
        refusal_lines="\n".join(f" *  {r.code} FLEXJAC_ERR_{r.const}: {r.reason}"
                                 for r in decisions.REFUSALS),
        refusal_enum="\n".join(f"    FLEXJAC_ERR_{r.const} = {r.code}," for r in decisions.REFUSALS),
        n_estimate=len(ESTIMATE_OUT),
        estimate_enum="\n".join(f"    FLEXJAC_EST_{n.upper()} = {k}," for k, n in enumerate(ESTIMATE_OUT)),
        default_bending_tol=repr(decisions.DEFAULT_BENDING_TOL),
        poses_coincide_rel=repr(decisions.POSES_COINCIDE_REL),
        step_singular_rel=repr(decisions.STEP_SINGULAR_REL))


def _source(stamp: str, prefix: str, clamped: bool) -> str:
    """The pipeline's tail differs: a clamped wrist's port is an input (no straight-shaft test,
    no lever fallback); a pinned wrist's is located from the poses, with port_hint's lever as
    the fallback (codes 1-3)."""
    body = render("planar_api_clamped.c.in" if clamped else "planar_api_pinned.c.in", prefix=prefix)
    return render(
        "planar_api.c.in", stamp=stamp, prefix=prefix, body=body.removesuffix("\n"),
        locals="    int status;" if clamped else "    int status, code, at_wrist = 0, lever_ok = 0;",
        reason_cases="\n".join(f"    case FLEXJAC_ERR_{r.const}: return \"{r.reason}\";"
                                for r in decisions.REFUSALS))


def _hpp(stamp: str, prefix: str) -> str:
    return render(
        "planar.hpp.in", stamp=stamp, prefix=prefix, namespace=prefix.rstrip("_"),
        guard=f"{prefix.upper()}HPP_INCLUDED", estimate_fields=", ".join(ESTIMATE_OUT),
        path_enum="\n".join(f"    {_camel(p.const)} = {p.code},  // {p.reason}" for p in decisions.PATHS),
        refusal_enum="\n".join(f"    {_camel(r.const)} = {r.code},  // {r.reason}"
                                for r in decisions.REFUSALS))


def files(stamp: str, prefix: str, specs) -> dict[str, str]:
    """The API's files by artifact path ({{}} for a model without a pipeline)."""
    if not has_pipeline(specs):
        return {}
    stem = prefix.rstrip("_") or "flexjac"
    fj = next(s for s in specs if s.name == "flexion_jacobian")
    clamped = len(fj.inputs) == 4
    return {API_H: _header(stamp, prefix, stem, clamped), API_C: _source(stamp, prefix, clamped),
            HPP: _hpp(stamp, prefix)}


def manifest_entry(prefix: str) -> dict:
    """The manifest's "c_api": files, entry points and the refusal codes."""
    return {"header": API_H, "source": API_C, "cpp_header": HPP,
            "symbols": [f"{prefix}pipeline", f"{prefix}step", f"{prefix}status_reason"],
            "refusals": [{"code": r.code, "const": r.const, "reason": r.reason}
                         for r in decisions.REFUSALS]}
