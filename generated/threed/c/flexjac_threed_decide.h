/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The 3-D pipeline's decisions (derive/threed/decisions3d.py): path codes, refusals,
 * thresholds, the bend status of a configuration and its path code.  Header-only, no state.
 */
#ifndef FLEXJAC_THREED_DECIDE_H
#define FLEXJAC_THREED_DECIDE_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Path codes: 0-3 a valid Jacobian, 4-11 none. */
enum flexjac_threed_path {
    FLEXJAC_THREED_PATH_FLEXION = 0,
    FLEXJAC_THREED_PATH_HINT_STRAIGHT = 1,
    FLEXJAC_THREED_PATH_HINT_OUTSIDE = 2,
    FLEXJAC_THREED_PATH_HINT_NONFINITE = 3,
    FLEXJAC_THREED_PATH_NO_PORT_STRAIGHT = 4,
    FLEXJAC_THREED_PATH_NO_PORT_OUTSIDE = 5,
    FLEXJAC_THREED_PATH_NO_PORT_NONFINITE = 6,
    FLEXJAC_THREED_PATH_HINT_AT_WRIST = 7,
    FLEXJAC_THREED_PATH_TIP_BEHIND = 8,
    FLEXJAC_THREED_PATH_PLANE_RESIDUAL = 9,
    FLEXJAC_THREED_PATH_TWIST = 10,
    FLEXJAC_THREED_PATH_HINT_LEVER_NONFINITE = 11
};
/* Refusals of bad input (negative; outputs NaN). */
enum flexjac_threed_refusal {
    FLEXJAC_THREED_ERR_NULL_ARGUMENT = -1,
    FLEXJAC_THREED_ERR_BAD_LENGTH = -2,
    FLEXJAC_THREED_ERR_BAD_BENDING_TOL = -3,
    FLEXJAC_THREED_ERR_NONFINITE_INPUT = -4,
    FLEXJAC_THREED_ERR_POSES_COINCIDE = -5,
    FLEXJAC_THREED_ERR_WRIST_QUATERNION = -6,
    FLEXJAC_THREED_ERR_TIP_QUATERNION = -7,
    FLEXJAC_THREED_ERR_HINT_ALONG_SHAFT = -8
};
#define FLEXJAC_THREED_N_PATHS 12
#define FLEXJAC_THREED_NO_HINT_OFFSET 3
#define FLEXJAC_THREED_PLANE_RESIDUAL_MAX 0.0025
#define FLEXJAC_THREED_QUATERNION_NORM_TOL 0.001
#define FLEXJAC_THREED_QUATERNION_EXACT_TOL 1e-14
#define FLEXJAC_THREED_HINT_OFF_SHAFT_MIN 0.001
#define FLEXJAC_THREED_POSES_COINCIDE_REL 1e-12
#define FLEXJAC_THREED_HINT_AT_WRIST_REL 1e-12
#define FLEXJAC_THREED_DEFAULT_BENDING_TOL 1e-09

/* x is neither Inf nor NaN (an integer test that -ffast-math cannot fold away). */
static inline int flexjac_threed_is_finite(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return (u & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;
}
#define flexjac_is_finite flexjac_threed_is_finite

/* Step 1: the bend status (0 bent, 1 straight, 2 outside, 3 J not finite, 8-9 inconsistent;
 * the twist argument is not tested: 10 is retired). */
static inline int flexjac_threed_bend_status(double wrist_tangent_along_chord,
        double tip_tangent_along_chord, double plane_residual, double twist,
        double slope_difference, double port_arc_length, double length, double bending_tol,
        int j_ok) {
    (void)twist; /* kept in the signature for its callers; the twist gate is retired */
    return ((!(((int)(tip_tangent_along_chord > 0)) & ((int)(wrist_tangent_along_chord > 0)) & ((int)(flexjac_is_finite(tip_tangent_along_chord) == 1)) & ((int)(flexjac_is_finite(wrist_tangent_along_chord) == 1)))) ? 8 : ((!(((int)(plane_residual <= 0.0025000000000000001)) & ((int)(flexjac_is_finite(plane_residual) == 1)))) ? 9 : ((!(((int)(flexjac_is_finite(slope_difference) == 1)) & ((int)(bending_tol < fabs(slope_difference))))) ? 1 : ((!(((int)(length > port_arc_length)) & ((int)(port_arc_length > 0)) & ((int)(flexjac_is_finite(port_arc_length) == 1)))) ? 2 : ((j_ok != 1) ? 3 : 0)))));
}

/* Step 2: the path code from the bend status and the caller's port_hint. */
static inline int flexjac_threed_path_code(int bend_status, int has_hint, int hint_at_wrist,
                                           int lever_ok) {
    return ((!(((int)(bend_status == 1)) | ((int)(bend_status == 2)) | ((int)(bend_status == 3)))) ? bend_status : ((has_hint == 0) ? bend_status + 3 : ((hint_at_wrist == 1) ? 7 : ((lever_ok == 0) ? 11 : bend_status))));
}

static inline int flexjac_threed_path_valid(int path_code) {
    return ((((int)(path_code == 0)) | ((int)(path_code == 1)) | ((int)(path_code == 2)) | ((int)(path_code == 3))) ? 1 : 0);
}

/* A sentence for any path code or refusal. */
static inline const char *flexjac_threed_reason(int code) {
    switch (code) {
    case 0: return "flexion model: bending plane, port and force located from the poses";
    case 1: return "straight shaft (|slope difference| <= bending_tol): 3-D lever about port_hint";
    case 2: return "port estimate outside the shaft (a not in (0, L)): 3-D lever about port_hint";
    case 3: return "flexion Jacobian not finite (deflection beyond the model): 3-D lever about port_hint";
    case 4: return "straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint";
    case 5: return "port estimate outside the shaft (a not in (0, L)); pass port_hint";
    case 6: return "flexion Jacobian not finite (deflection beyond the model); pass port_hint";
    case 7: return "port_hint coincides with the wrist: no lever Jacobian";
    case 8: return "a tangent points away from the tip (t . chord <= 0): the tip is behind the wrist along the shaft, the end slopes (eqs. 13-14) are undefined";
    case 9: return "the chord and the tangents disagree with one bending plane (plane residual lam_1 > 0.0025, ~0.05 rad out of plane): beyond what the model absorbs";
    case 10: return "retired, never returned: the relative roll of the sensors (Estimate3D.twist) enters neither J, W nor the estimate, so no row is refused for it";
    case 11: return "lever Jacobian about port_hint not finite (port_hint too far from the wrist)";
    case -1: return "a required pointer argument is NULL";
    case -2: return "length must be a finite number > 0 (m)";
    case -3: return "bending_tol must be a finite number >= 0";
    case -4: return "an input (pose, port_hint, sign_hint) is Inf or NaN";
    case -5: return "wrist and tip closer than 1e-12 of length: the chord is undefined (is length in m?)";
    case -6: return "the wrist quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)";
    case -7: return "the tip quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)";
    case -8: return "sign_hint is zero or along the shaft (sine to the shaft axis < 0.001): it cannot choose the sign of the plane normal";
    default: return "unknown code";
    }
}
#undef flexjac_is_finite

#ifdef __cplusplus
} /* extern "C" */
#endif
#endif
