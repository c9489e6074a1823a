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
implementation.
"""

from __future__ import annotations

from derive.threed import decisions as D
from derive.threed import simd as simd3d
from derive.threed.functions import ESTIMATE_OUT, JACOBIAN_DECISION, PIPELINE_BLOCKS, PIPELINE_OUT

API_H, API_C = "c/flexjac_threed_api.h", "c/flexjac_threed_api.c"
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
    guard = "FLEXJAC_THREED_API_H_INCLUDED"
    est = "\n".join(f" *   [{k:2d}] {n} ({EST_UNITS[n]})" for k, n in enumerate(ESTIMATE_OUT))
    est_enum = "\n".join(f"    FLEXJAC_THREED_EST_{n.upper()} = {k}," for k, n in enumerate(ESTIMATE_OUT))
    offs = "\n".join(f"#define FLEXJAC_THREED_OUT_{n} {k}" for n, k in _offsets())
    codes = "\n".join(f" *   {p.code:2d} FLEXJAC_THREED_PATH_{p.const}: {p.reason}" for p in D.PATHS)
    errs = "\n".join(f" *  {r.code} FLEXJAC_THREED_ERR_{r.const}: {r.reason}" for r in D.REFUSALS)
    return f"""/* {stamp}
 * The C API of the 3-D model (derive/threed/emit3d.py): status-returning entry points.
 * Re-entrant, no allocation, no mutable static state; every symbol prefixed flexjac_threed_.
 *
 * Units SI, world frame.  Pose: double[7] = {{x, y, z, qx, qy, qz, qw}}: position (m) and the
 *   unit quaternion, scalar last (scipy as_quat / ROS), rotating the sensor frame into the
 *   world, the sensor's +z along the shaft tangent from the wrist toward the tip.
 * out: double[FLEXJAC_THREED_N_OUT] = five row-major 3x3 blocks then the estimate:
 *   J          d p_tip[i] / d p_wrist[j]  (F_p/EI held, port fixed: the paper's reading)
 *   W          tip angular velocity (world, rad/m) per unit wrist velocity along world j (exact)
 *   W_REG      the same, registration only (the paper's "only the registration changes")
 *   J_TIP_HELD, W_TIP_HELD: the same with F_t/EI held (the planar Fig. 6 reading)
 *   estimate (offset FLEXJAC_THREED_OUT_ESTIMATE):
{est}
 * port_hint: NULL or the port [3] (m, world): where the poses cannot locate the port
 *   (straight shaft, ...), the 3-D lever about it (codes 1-3; J, W are eq. 17 in 3-D).
 * sign_hint: NULL (world +z; +x where +z is along the shaft) or a direction [3] choosing the
 *   sign of the plane normal (b . sign_hint >= 0): only b and F_p/EI depend on it.
 *
 * Return value: the path code (flexjac_threed_decide.h). 0-3: the blocks are usable;
 * 4-11: the five blocks are NaN (the estimate is kept for diagnosis):
{codes}
 * Negative: the input is refused (every output NaN):
{errs}
 */
#ifndef {guard}
#define {guard}

#include "flexjac_threed.h"
#include "flexjac_threed_decide.h"

#ifdef __cplusplus
extern "C" {{
#endif

#define FLEXJAC_THREED_N_OUT {len(PIPELINE_OUT)}
#define FLEXJAC_THREED_N_ESTIMATE {len(ESTIMATE_OUT)}
{offs}
enum flexjac_threed_estimate_index {{
{est_enum}
}};

/* The 3-D pipeline on one configuration; returns the path code or a refusal. */
int flexjac_threed_flexion_jacobian(const double wrist[7], const double tip[7], double length,
                                    const double *port_hint, const double *sign_hint,
                                    double bending_tol, double *out);

/* J only (F_p/EI held, no port_hint, sign_hint NULL): the same path code as
 * flexjac_threed_flexion_jacobian, J[9] row-major (NaN where the code is not 0-3).  Evaluates
 * only what J and the decisions need: first the SIMD J loop's row (the plane by certified
 * repeated squaring, every decision tested with a relative margin of 1e-9), then the
 * pipeline_jacobian function and the decisions; any row that is not the flexion path is
 * answered by flexjac_threed_flexion_jacobian itself.  J agrees with that function's to
 * rounding (~5e-13 on the bench's rows), not bit for bit. */
int flexjac_threed_jacobian(const double wrist[7], const double tip[7], double length,
                            double bending_tol, double J[9]);

/* The same over n configurations (wrist, tip: n x 7 row-major; out: n x N_OUT; codes: n).
 * port_hint: NULL or 3 doubles per row at hint_stride doubles apart (0: one hint for all). */
void flexjac_threed_flexion_jacobian_batch(long n, const double *wrist, const double *tip,
                                           double length, const double *port_hint,
                                           long hint_stride, const double *sign_hint,
                                           double bending_tol, double *out, int *codes);

/* A sentence for any code the functions above return. */
const char *flexjac_threed_status_reason(int code);

/* Metadata: output width, estimate width, number of path codes. */
int flexjac_threed_n_out(void);
int flexjac_threed_n_estimate(void);
int flexjac_threed_n_paths(void);

#ifdef __cplusplus
}} /* extern "C" */
#endif
#endif /* {guard} */
"""


def source(stamp: str) -> str:
    est = "FLEXJAC_THREED_OUT_ESTIMATE"
    return f"""/* {stamp}
 * The C API of the 3-D model (derive/threed/emit3d.py); see flexjac_threed_api.h.
 */
#include <math.h>
#include <string.h>

#include "flexjac_threed_api.h"

#define E3(k) (out[{est} + FLEXJAC_THREED_EST_##k])

static int flexjac_threed_finite_n(const double *x, int n) {{
    int ok = 1, k;
    for (k = 0; k < n; ++k) ok &= flexjac_threed_is_finite(x[k]);
    return ok;
}}

static void flexjac_threed_nan(double *x, int n) {{
    int k;
    for (k = 0; k < n; ++k) x[k] = NAN;
}}

static int flexjac_threed_refuse(int code, double *out) {{
    if (out) flexjac_threed_nan(out, FLEXJAC_THREED_N_OUT);
    return code;
}}

/* |q| within FLEXJAC_THREED_QUATERNION_NORM_TOL of 1, tested on |q|^2 against the squared
 * bounds (1 -+ tol)^2 (no square
 * root: the check sits in front of every evaluation); NaN fails. */
static int flexjac_threed_unit(const double *q) {{
    const double lo = {(1 - D.QUATERNION_NORM_TOL) ** 2!r}, hi = {(1 + D.QUATERNION_NORM_TOL) ** 2!r};
    double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    return n2 >= lo && n2 <= hi;
}}

/* 0, or the refusal of these inputs (checked in the order of the table). */
static int flexjac_threed_check(const double *wrist, const double *tip, double length,
                                const double *port_hint, const double *sign_hint,
                                double bending_tol) {{
    double dx, dy, dz;
    if (!wrist || !tip) return FLEXJAC_THREED_ERR_NULL_ARGUMENT;
    if (!(flexjac_threed_is_finite(length) && length > 0.0)) return FLEXJAC_THREED_ERR_BAD_LENGTH;
    if (!(flexjac_threed_is_finite(bending_tol) && bending_tol >= 0.0))
        return FLEXJAC_THREED_ERR_BAD_BENDING_TOL;
    if (!flexjac_threed_finite_n(wrist, 7) || !flexjac_threed_finite_n(tip, 7) ||
        (port_hint && !flexjac_threed_finite_n(port_hint, 3)) ||
        (sign_hint && !flexjac_threed_finite_n(sign_hint, 3)))
        return FLEXJAC_THREED_ERR_NONFINITE_INPUT;
    dx = tip[0] - wrist[0], dy = tip[1] - wrist[1], dz = tip[2] - wrist[2];
    if (!(dx * dx + dy * dy + dz * dz > (FLEXJAC_THREED_POSES_COINCIDE_REL * length) *
                                        (FLEXJAC_THREED_POSES_COINCIDE_REL * length)))
        return FLEXJAC_THREED_ERR_POSES_COINCIDE;
    if (!flexjac_threed_unit(wrist + 3)) return FLEXJAC_THREED_ERR_WRIST_QUATERNION;
    if (!flexjac_threed_unit(tip + 3)) return FLEXJAC_THREED_ERR_TIP_QUATERNION;
    return 0;
}}

int flexjac_threed_flexion_jacobian(const double wrist[7], const double tip[7], double length,
                                    const double *port_hint, const double *sign_hint,
                                    double bending_tol, double *out) {{
    static const double up[3] = {{0.0, 0.0, 1.0}}, side[3] = {{1.0, 0.0, 0.0}};
    const casadi_real *arg[4];
    casadi_real *res[1];
    double lever[18], dx, dy, dz;
    int status, code, at_wrist = 0, lever_ok = 0, k;
    if (!out) return FLEXJAC_THREED_ERR_NULL_ARGUMENT;
    code = flexjac_threed_check(wrist, tip, length, port_hint, sign_hint, bending_tol);
    if (code) return flexjac_threed_refuse(code, out);
    arg[0] = wrist, arg[1] = tip, arg[2] = &length, arg[3] = sign_hint ? sign_hint : up;
    res[0] = out;
    flexjac_threed_pipeline(arg, res, 0, 0, 0);
    if (!(E3(HINT_OFF_SHAFT) >= FLEXJAC_THREED_HINT_OFF_SHAFT_MIN)) {{
        if (sign_hint) return flexjac_threed_refuse(FLEXJAC_THREED_ERR_HINT_ALONG_SHAFT, out);
        arg[3] = side; /* the default hint along the shaft: +x decides the sign instead */
        flexjac_threed_pipeline(arg, res, 0, 0, 0);
    }}
    status = flexjac_threed_bend_status(E3(WRIST_TANGENT_ALONG_CHORD), E3(TIP_TANGENT_ALONG_CHORD),
                                        E3(PLANE_RESIDUAL), E3(TWIST), E3(SLOPE_DIFFERENCE),
                                        E3(PORT_ARC_LENGTH), length, bending_tol,
                                        flexjac_threed_finite_n(out, {est}));
    if (status == FLEXJAC_THREED_PATH_FLEXION) return status;
    if (port_hint && status >= 1 && status <= 3) {{
        dx = port_hint[0] - wrist[0], dy = port_hint[1] - wrist[1], dz = port_hint[2] - wrist[2];
        at_wrist = sqrt(dx * dx + dy * dy + dz * dz) <= FLEXJAC_THREED_HINT_AT_WRIST_REL * length;
        if (!at_wrist) {{
            const casadi_real *larg[3] = {{wrist, port_hint, &length}};
            casadi_real *lres[1] = {{lever}};
            flexjac_threed_lever_jacobian(larg, lres, 0, 0, 0);
            lever_ok = flexjac_threed_finite_n(lever, 18);
        }}
    }}
    code = flexjac_threed_path_code(status, port_hint != NULL, at_wrist, lever_ok);
    if (!flexjac_threed_path_valid(code)) {{
        flexjac_threed_nan(out, {est});
        return code;
    }}
    /* the lever about port_hint: every reading's J and W (at zero force they coincide) */
    for (k = 0; k < 9; ++k) {{
        out[FLEXJAC_THREED_OUT_J + k] = out[FLEXJAC_THREED_OUT_J_TIP_HELD + k] = lever[k];
        out[FLEXJAC_THREED_OUT_W + k] = out[FLEXJAC_THREED_OUT_W_REG + k] =
            out[FLEXJAC_THREED_OUT_W_TIP_HELD + k] = lever[9 + k];
    }}
    return code;
}}

/* The SIMD J loop's row (derive/threed/simd3d.py: the certified plane of plane_power.py, J with
 * one shared division, every decision tested with a margin): 1 with J where it is certainly the
 * flexion path's, else 0. */
{simd3d.row_function(CERTAIN)}
int flexjac_threed_jacobian(const double wrist[7], const double tip[7], double length,
                            double bending_tol, double J[9]) {{
    static const double up[3] = {{0.0, 0.0, 1.0}};
    const casadi_real *arg[4];
    casadi_real *res[1];
    double o[{9 + len(JACOBIAN_DECISION)}], full[FLEXJAC_THREED_N_OUT];
    int code, k;
    if (!J) return FLEXJAC_THREED_ERR_NULL_ARGUMENT;
    code = flexjac_threed_check(wrist, tip, length, NULL, NULL, bending_tol);
    if (code) {{
        flexjac_threed_nan(J, 9);
        return code;
    }}
    /* the common case, 0.77x the time (measured): certainly the flexion path (the J loop's row) */
    if ({CERTAIN}(wrist, tip, length, bending_tol, J)) return FLEXJAC_THREED_PATH_FLEXION;
    arg[0] = wrist, arg[1] = tip, arg[2] = &length, arg[3] = up;
    res[0] = o;
    flexjac_threed_pipeline_jacobian(arg, res, 0, 0, 0);
    if (o[{9 + JACOBIAN_DECISION.index("hint_off_shaft")}] >= FLEXJAC_THREED_HINT_OFF_SHAFT_MIN &&
        flexjac_threed_bend_status(o[{9 + JACOBIAN_DECISION.index("wrist_tangent_along_chord")}],
                                   o[{9 + JACOBIAN_DECISION.index("tip_tangent_along_chord")}],
                                   o[{9 + JACOBIAN_DECISION.index("plane_residual")}],
                                   o[{9 + JACOBIAN_DECISION.index("twist")}],
                                   o[{9 + JACOBIAN_DECISION.index("slope_difference")}],
                                   o[{9 + JACOBIAN_DECISION.index("port_arc_length")}], length,
                                   bending_tol, flexjac_threed_finite_n(o, 9)) == 0) {{
        memcpy(J, o, 9 * sizeof(double));
        return FLEXJAC_THREED_PATH_FLEXION;
    }}
    code = flexjac_threed_flexion_jacobian(wrist, tip, length, NULL, NULL, bending_tol, full);
    for (k = 0; k < 9; ++k) J[k] = full[FLEXJAC_THREED_OUT_J + k];
    return code;
}}

void flexjac_threed_flexion_jacobian_batch(long n, const double *wrist, const double *tip,
                                           double length, const double *port_hint,
                                           long hint_stride, const double *sign_hint,
                                           double bending_tol, double *out, int *codes) {{
    long i;
    for (i = 0; i < n; ++i)
        codes[i] = flexjac_threed_flexion_jacobian(wrist + 7 * i, tip + 7 * i, length,
                                                   port_hint ? port_hint + hint_stride * i : NULL,
                                                   sign_hint, bending_tol,
                                                   out + (long)FLEXJAC_THREED_N_OUT * i);
}}

const char *flexjac_threed_status_reason(int code) {{
    return flexjac_threed_reason(code);
}}

int flexjac_threed_n_out(void) {{ return FLEXJAC_THREED_N_OUT; }}
int flexjac_threed_n_estimate(void) {{ return FLEXJAC_THREED_N_ESTIMATE; }}
int flexjac_threed_n_paths(void) {{ return FLEXJAC_THREED_N_PATHS; }}
"""


def files(stamp: str) -> dict[str, str]:
    return {API_H: header(stamp), API_C: source(stamp)}
