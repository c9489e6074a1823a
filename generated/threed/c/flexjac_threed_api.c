/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The C API of the 3-D model (derive/threed/emit3d.py); see flexjac_threed_api.h.
 */
#include <math.h>
#include <string.h>

#include "flexjac_threed_api.h"

#define E3(k) (out[FLEXJAC_THREED_OUT_ESTIMATE + FLEXJAC_THREED_EST_##k])

static int flexjac_threed_finite_n(const double *x, int n) {
    int ok = 1, k;
    for (k = 0; k < n; ++k) ok &= flexjac_threed_is_finite(x[k]);
    return ok;
}

static void flexjac_threed_nan(double *x, int n) {
    int k;
    for (k = 0; k < n; ++k) x[k] = NAN;
}

static int flexjac_threed_refuse(int code, double *out) {
    if (out) flexjac_threed_nan(out, FLEXJAC_THREED_N_OUT);
    return code;
}

static int flexjac_threed_unit(const double *q) {
    double norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return fabs(norm - 1.0) <= FLEXJAC_THREED_QUATERNION_NORM_TOL;
}

int flexjac_threed_flexion_jacobian(const double wrist[7], const double tip[7], double length,
                                    const double *port_hint, const double *sign_hint,
                                    double bending_tol, double *out) {
    static const double up[3] = {0.0, 0.0, 1.0}, side[3] = {1.0, 0.0, 0.0};
    const casadi_real *arg[4];
    casadi_real *res[1];
    double lever[18], dx, dy, dz;
    int status, code, at_wrist = 0, lever_ok = 0, k;
    if (!wrist || !tip || !out) return flexjac_threed_refuse(FLEXJAC_THREED_ERR_NULL_ARGUMENT, out);
    if (!(flexjac_threed_is_finite(length) && length > 0.0))
        return flexjac_threed_refuse(FLEXJAC_THREED_ERR_BAD_LENGTH, out);
    if (!(flexjac_threed_is_finite(bending_tol) && bending_tol >= 0.0))
        return flexjac_threed_refuse(FLEXJAC_THREED_ERR_BAD_BENDING_TOL, out);
    if (!flexjac_threed_finite_n(wrist, 7) || !flexjac_threed_finite_n(tip, 7) ||
        (port_hint && !flexjac_threed_finite_n(port_hint, 3)) ||
        (sign_hint && !flexjac_threed_finite_n(sign_hint, 3)))
        return flexjac_threed_refuse(FLEXJAC_THREED_ERR_NONFINITE_INPUT, out);
    dx = tip[0] - wrist[0], dy = tip[1] - wrist[1], dz = tip[2] - wrist[2];
    if (!(sqrt(dx * dx + dy * dy + dz * dz) > FLEXJAC_THREED_POSES_COINCIDE_REL * length))
        return flexjac_threed_refuse(FLEXJAC_THREED_ERR_POSES_COINCIDE, out);
    if (!flexjac_threed_unit(wrist + 3))
        return flexjac_threed_refuse(FLEXJAC_THREED_ERR_WRIST_QUATERNION, out);
    if (!flexjac_threed_unit(tip + 3))
        return flexjac_threed_refuse(FLEXJAC_THREED_ERR_TIP_QUATERNION, out);
    arg[0] = wrist, arg[1] = tip, arg[2] = &length, arg[3] = sign_hint ? sign_hint : up;
    res[0] = out;
    flexjac_threed_pipeline(arg, res, 0, 0, 0);
    if (!(E3(HINT_OFF_SHAFT) >= FLEXJAC_THREED_HINT_OFF_SHAFT_MIN)) {
        if (sign_hint) return flexjac_threed_refuse(FLEXJAC_THREED_ERR_HINT_ALONG_SHAFT, out);
        arg[3] = side; /* the default hint along the shaft: +x decides the sign instead */
        flexjac_threed_pipeline(arg, res, 0, 0, 0);
    }
    status = flexjac_threed_bend_status(E3(WRIST_TANGENT_ALONG_CHORD), E3(TIP_TANGENT_ALONG_CHORD),
                                        E3(PLANE_RESIDUAL), E3(TWIST), E3(SLOPE_DIFFERENCE),
                                        E3(PORT_ARC_LENGTH), length, bending_tol,
                                        flexjac_threed_finite_n(out, FLEXJAC_THREED_OUT_ESTIMATE));
    if (status == FLEXJAC_THREED_PATH_FLEXION) return status;
    if (port_hint && status >= 1 && status <= 3) {
        dx = port_hint[0] - wrist[0], dy = port_hint[1] - wrist[1], dz = port_hint[2] - wrist[2];
        at_wrist = sqrt(dx * dx + dy * dy + dz * dz) <= FLEXJAC_THREED_HINT_AT_WRIST_REL * length;
        if (!at_wrist) {
            const casadi_real *larg[3] = {wrist, port_hint, &length};
            casadi_real *lres[1] = {lever};
            flexjac_threed_lever_jacobian(larg, lres, 0, 0, 0);
            lever_ok = flexjac_threed_finite_n(lever, 18);
        }
    }
    code = flexjac_threed_path_code(status, port_hint != NULL, at_wrist, lever_ok);
    if (!flexjac_threed_path_valid(code)) {
        flexjac_threed_nan(out, FLEXJAC_THREED_OUT_ESTIMATE);
        return code;
    }
    /* the lever about port_hint: every reading's J and W (at zero force they coincide) */
    for (k = 0; k < 9; ++k) {
        out[FLEXJAC_THREED_OUT_J + k] = out[FLEXJAC_THREED_OUT_J_TIP_HELD + k] = lever[k];
        out[FLEXJAC_THREED_OUT_W + k] = out[FLEXJAC_THREED_OUT_W_REG + k] =
            out[FLEXJAC_THREED_OUT_W_TIP_HELD + k] = lever[9 + k];
    }
    return code;
}

void flexjac_threed_flexion_jacobian_batch(long n, const double *wrist, const double *tip,
                                           double length, const double *port_hint,
                                           long hint_stride, const double *sign_hint,
                                           double bending_tol, double *out, int *codes) {
    long i;
    for (i = 0; i < n; ++i)
        codes[i] = flexjac_threed_flexion_jacobian(wrist + 7 * i, tip + 7 * i, length,
                                                   port_hint ? port_hint + hint_stride * i : NULL,
                                                   sign_hint, bending_tol,
                                                   out + (long)FLEXJAC_THREED_N_OUT * i);
}

const char *flexjac_threed_status_reason(int code) {
    return flexjac_threed_reason(code);
}

int flexjac_threed_n_out(void) { return FLEXJAC_THREED_N_OUT; }
int flexjac_threed_n_estimate(void) { return FLEXJAC_THREED_N_ESTIMATE; }
int flexjac_threed_n_paths(void) { return FLEXJAC_THREED_N_PATHS; }
