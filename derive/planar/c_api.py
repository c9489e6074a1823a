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
implementation.
"""

from __future__ import annotations

from derive.planar import decisions
from derive.planar.functions import ESTIMATE_OUT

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
    guard = f"{prefix.upper()}API_H_INCLUDED"
    refusals = "\n".join(f"    FLEXJAC_ERR_{r.const} = {r.code}," for r in decisions.REFUSALS)
    est = "\n".join(f" *   estimate[{k}] {n} ({EST_UNITS[n]})" for k, n in enumerate(ESTIMATE_OUT))
    est_enum = "\n".join(f"    FLEXJAC_EST_{n.upper()} = {k}," for k, n in enumerate(ESTIMATE_OUT))
    codes = "\n".join(f" *   {p.code} FLEXJAC_PATH_{p.const}: {p.reason}" for p in decisions.PATHS)
    errs = "\n".join(f" *  {r.code} FLEXJAC_ERR_{r.const}: {r.reason}" for r in decisions.REFUSALS)
    hint = ("port_hint: the port position [2] (m, world), required: this model (clamped wrist)\n"
            " *   cannot locate the port from the poses (NULL: FLEXJAC_PATH_NEEDS_PORT); bending_tol\n"
            " *   is not used." if clamped else
            "port_hint: NULL or the port position [2] (m, world): where the poses cannot\n"
            " *   locate the port (straight shaft, ...), the lever Jacobian about it (codes 1-3).")
    return f"""/* {stamp}
 * The C API of this model (derive/emit_c_api.py): status-returning entry points.
 * Re-entrant, no allocation, no static state; every symbol prefixed {prefix}.
 *
 * Units: SI. Positions m, angles rad, length L m, port_force_over_ei 1/m^2.
 * Pose: double[3] = {{x, y, theta}} in the world frame; theta is the angle of the
 *   shaft's tangent (the direction from wrist to tip) at that end.
 * J: double[4], row-major 2x2: J[2*i + j] = d tip_i / d wrist_j, i, j in (x, y);
 *   J[0] = dx_t/dx_w, J[1] = dx_t/dy_w, J[2] = dy_t/dx_w, J[3] = dy_t/dy_w.
 * The estimate, double[7] (NULL if not wanted):
{est}
 * {hint}
 *
 * Return value: the path code (flexjac_decide.h, the same codes as Python's
 * FlexionInfo.path_code). 0-3: J is usable; 4-9: J is NaN:
{codes}
 * Negative: the input is refused (outputs are NaN):
{errs}
 */
#ifndef {guard}
#define {guard}

#include "{stem}.h"
#include "flexjac_decide.h"

#ifdef __cplusplus
extern "C" {{
#endif

#ifndef FLEXJAC_API_COMMON_DEFINED /* shared by every model's API header */
#define FLEXJAC_API_COMMON_DEFINED
enum flexjac_refusal {{
{refusals}
}};
#define FLEXJAC_N_ESTIMATE {len(ESTIMATE_OUT)}
enum flexjac_estimate_index {{
{est_enum}
}};
/* The default bending_tol (flexjac.BENDING_TOL in Python). */
#define FLEXJAC_DEFAULT_BENDING_TOL {decisions.DEFAULT_BENDING_TOL!r}
#define FLEXJAC_POSES_COINCIDE_REL {decisions.POSES_COINCIDE_REL!r}
#define FLEXJAC_STEP_SINGULAR_REL {decisions.STEP_SINGULAR_REL!r}
#endif

/* The flexion Jacobian J of the tip position with respect to the wrist position (the
 * paper's pipeline, eqs. 8-14 then eq. 5) and the estimate; returns the path code. */
int {prefix}pipeline(const double wrist[3], const double tip[3], double length,
                     const double *port_hint, double bending_tol, double J[4],
                     double *estimate);

/* Eq. (4), one controller step: step = (J_i J_r)^-1 (target - tip[0:2]), the wrist
 * increment (m; joint increment with robot_jacobian). robot_jacobian: NULL (J_r = I) or
 * J_r = d p_wrist / d q, row-major [4]. J: NULL or J_i [4] out. Returns the path code
 * (0-3: step is set) or FLEXJAC_ERR_STEP_SINGULAR or another refusal (step is NaN). */
int {prefix}step(const double wrist[3], const double tip[3], const double target[2],
                 double length, const double *port_hint, double bending_tol,
                 const double *robot_jacobian, double step[2], double *J);

/* A sentence for any code the functions above return. */
const char *{prefix}status_reason(int code);

#ifdef __cplusplus
}} /* extern "C" */
#endif
#endif /* {guard} */
"""


def _source(stamp: str, prefix: str, clamped: bool) -> str:
    p = prefix
    reasons = "\n".join(f"    case FLEXJAC_ERR_{r.const}: return \"{r.reason}\";"
                        for r in decisions.REFUSALS)
    if clamped:
        body = f"""    (void)bending_tol;
    if (!port_hint) return flexjac_api_refuse(FLEXJAC_PATH_NEEDS_PORT, J, est);
    {{
        const casadi_real *arg[4] = {{wrist, tip, &length, port_hint}};
        {p}flexion_jacobian(arg, res, 0, 0, 0);
    }}
    memcpy(est, out + 4, 7 * sizeof(double));
    /* the port is given: only "outside" and "not finite" can stop the flexion model */
    status = flexjac_bend_status(1.0 /* bent by assumption */, out[4], length,
                                 flexjac_api_finite(out, 4), 0.0, 0.0, 0.0);
    if (status == 0) {{
        memcpy(J, out, 4 * sizeof(double));
        return FLEXJAC_PATH_FLEXION;
    }}
    flexjac_api_nan(J, 4);
    return flexjac_path_code(status, 0, 0, 0);"""
    else:
        body = f"""    {{
        const casadi_real *arg[3] = {{wrist, tip, &length}};
        {p}flexion_jacobian(arg, res, 0, 0, 0);
    }}
    memcpy(est, out + 4, 7 * sizeof(double));
    status = flexjac_bend_status(out[10], out[4], length, flexjac_api_finite(out, 4),
                                 bending_tol, 0.0, 0.0);
    if (status == 0) {{
        memcpy(J, out, 4 * sizeof(double));
        return FLEXJAC_PATH_FLEXION;
    }}
    if (port_hint) {{
        at_wrist = hypot(port_hint[0] - wrist[0], port_hint[1] - wrist[1])
                   <= FLEXJAC_HINT_AT_WRIST_REL * length;
        if (!at_wrist) {{
            const casadi_real *larg[3] = {{wrist, port_hint, &length}};
            casadi_real *lres[1] = {{J}};
            {p}lever_jacobian(larg, lres, 0, 0, 0);
            lever_ok = flexjac_api_finite(J, 4);
        }}
    }}
    code = flexjac_path_code(status, port_hint != NULL, at_wrist, lever_ok);
    if (!flexjac_path_valid(code)) flexjac_api_nan(J, 4);
    return code;"""
    locals_ = "    int status;" if clamped else "    int status, code, at_wrist = 0, lever_ok = 0;"
    return f"""/* {stamp}
 * The C API of this model (derive/emit_c_api.py); see flexjac_api.h.
 */
#include <math.h>
#include <string.h>

#include "flexjac_api.h"

static int flexjac_api_finite(const double *x, int n) {{
    int ok = 1, k;
    for (k = 0; k < n; ++k) ok &= flexjac_is_finite(x[k]);
    return ok;
}}

static void flexjac_api_nan(double *x, int n) {{
    int k;
    if (x)
        for (k = 0; k < n; ++k) x[k] = NAN;
}}

static int flexjac_api_refuse(int code, double *J, double *est) {{
    flexjac_api_nan(J, 4);
    flexjac_api_nan(est, 7);
    return code;
}}

int {p}pipeline(const double wrist[3], const double tip[3], double length,
                const double *port_hint, double bending_tol, double J[4], double *estimate) {{
    double out[11], scratch[7];
    double *est = estimate ? estimate : scratch;
    casadi_real *res[1] = {{out}};
{locals_}
    if (!wrist || !tip || !J) return flexjac_api_refuse(FLEXJAC_ERR_NULL_ARGUMENT, J, estimate);
    if (!(length > 0.0) || !flexjac_is_finite(length))
        return flexjac_api_refuse(FLEXJAC_ERR_BAD_LENGTH, J, estimate);
    if (!(bending_tol >= 0.0) || !flexjac_is_finite(bending_tol))
        return flexjac_api_refuse(FLEXJAC_ERR_BAD_BENDING_TOL, J, estimate);
    if (!flexjac_api_finite(wrist, 3) || !flexjac_api_finite(tip, 3) ||
        (port_hint && !flexjac_api_finite(port_hint, 2)))
        return flexjac_api_refuse(FLEXJAC_ERR_NONFINITE_INPUT, J, estimate);
    if (hypot(tip[0] - wrist[0], tip[1] - wrist[1]) <= FLEXJAC_POSES_COINCIDE_REL * length)
        return flexjac_api_refuse(FLEXJAC_ERR_POSES_COINCIDE, J, estimate);
{body}
}}

int {p}step(const double wrist[3], const double tip[3], const double target[2],
            double length, const double *port_hint, double bending_tol,
            const double *robot_jacobian, double step[2], double *J) {{
    double Ji[4], M[4], det, scale, ex, ey;
    double *j = J ? J : Ji;
    const double *r = robot_jacobian;
    int code;
    if (!step || !target) {{
        flexjac_api_nan(step, 2);
        return flexjac_api_refuse(FLEXJAC_ERR_NULL_ARGUMENT, J, NULL);
    }}
    step[0] = step[1] = NAN;
    code = {p}pipeline(wrist, tip, length, port_hint, bending_tol, j, NULL);
    if (!flexjac_path_valid(code)) return code;
    if (!flexjac_api_finite(target, 2) || (r && !flexjac_api_finite(r, 4)))
        return flexjac_api_refuse(FLEXJAC_ERR_NONFINITE_INPUT, J, NULL);
    if (r) {{
        M[0] = j[0] * r[0] + j[1] * r[2]; M[1] = j[0] * r[1] + j[1] * r[3];
        M[2] = j[2] * r[0] + j[3] * r[2]; M[3] = j[2] * r[1] + j[3] * r[3];
    }} else {{
        memcpy(M, j, sizeof M);
    }}
    det = M[0] * M[3] - M[1] * M[2];
    scale = M[0] * M[0] + M[1] * M[1] + M[2] * M[2] + M[3] * M[3];
    if (!(fabs(det) > FLEXJAC_STEP_SINGULAR_REL * scale) || !flexjac_is_finite(det))
        return FLEXJAC_ERR_STEP_SINGULAR;
    ex = target[0] - tip[0];
    ey = target[1] - tip[1];            /* p_desired - p_t */
    step[0] = (M[3] * ex - M[1] * ey) / det;  /* eq. (4) */
    step[1] = (-M[2] * ex + M[0] * ey) / det;
    return code;
}}

const char *{p}status_reason(int code) {{
    switch (code) {{
{reasons}
    default: return flexjac_path_reason(code);
    }}
}}
"""


def _hpp(stamp: str, prefix: str) -> str:
    ns = prefix.rstrip("_")
    guard = f"{prefix.upper()}HPP_INCLUDED"
    paths = "\n".join(f"    {_camel(p.const)} = {p.code},  // {p.reason}" for p in decisions.PATHS)
    refusals = "\n".join(f"    {_camel(r.const)} = {r.code},  // {r.reason}"
                         for r in decisions.REFUSALS)
    fields = ", ".join(ESTIMATE_OUT)
    return f"""// {stamp}
// Header-only C++17 wrapper of flexjac_api.h (derive/emit_c_api.py): std::array in and
// out, the path codes as enum class Path, refusals as enum class Refusal. Same units,
// pose order and layouts as flexjac_api.h (SI; pose {{x, y, theta}}; J row-major,
// J[2*i + j] = d tip_i / d wrist_j; estimate: {fields}).
#ifndef {guard}
#define {guard}

#include <array>
#include <optional>

#include "flexjac_api.h"

namespace {ns} {{

using Pose = std::array<double, 3>;
using Point = std::array<double, 2>;
using Matrix2 = std::array<double, 4>;  // row-major

enum class Path : int {{
{paths}
}};

enum class Refusal : int {{
{refusals}
}};

inline constexpr double default_bending_tol = FLEXJAC_DEFAULT_BENDING_TOL;

struct Result {{
    Matrix2 J{{}};
    std::array<double, FLEXJAC_N_ESTIMATE> estimate{{}};
    int status = FLEXJAC_ERR_NULL_ARGUMENT;  // a path code (>= 0) or a refusal (< 0)
    bool ok() const {{ return flexjac_path_valid(status) != 0; }}
    bool refused() const {{ return status < 0; }}
    Path path() const {{ return static_cast<Path>(status); }}  // meaningful when !refused()
    const char *reason() const {{ return {prefix}status_reason(status); }}
}};

struct Step {{
    Point step{{}};
    Matrix2 J{{}};
    int status = FLEXJAC_ERR_NULL_ARGUMENT;
    bool ok() const {{ return flexjac_path_valid(status) != 0; }}
    const char *reason() const {{ return {prefix}status_reason(status); }}
}};

inline Result flexion_jacobian(const Pose &wrist, const Pose &tip, double length,
                               const std::optional<Point> &port_hint = std::nullopt,
                               double bending_tol = default_bending_tol) {{
    Result r;
    r.status = {prefix}pipeline(wrist.data(), tip.data(), length,
                                port_hint ? port_hint->data() : nullptr, bending_tol,
                                r.J.data(), r.estimate.data());
    return r;
}}

inline Step controller_step(const Pose &wrist, const Pose &tip, const Point &target,
                            double length, const std::optional<Point> &port_hint = std::nullopt,
                            const std::optional<Matrix2> &robot_jacobian = std::nullopt,
                            double bending_tol = default_bending_tol) {{
    Step s;
    s.status = {prefix}step(wrist.data(), tip.data(), target.data(), length,
                            port_hint ? port_hint->data() : nullptr, bending_tol,
                            robot_jacobian ? robot_jacobian->data() : nullptr, s.step.data(),
                            s.J.data());
    return s;
}}

}}  // namespace {ns}
#endif  // {guard}
"""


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
