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

/* |q| within FLEXJAC_THREED_QUATERNION_NORM_TOL of 1, tested on |q|^2 against the squared
 * bounds (1 -+ tol)^2 (no square
 * root: the check sits in front of every evaluation); NaN fails. */
static int flexjac_threed_unit(const double *q) {
    const double lo = 0.998001, hi = 1.0020009999999997;
    double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    return n2 >= lo && n2 <= hi;
}

/* pose with its quaternion divided by its norm, into unit[7]; as given where |q|^2 is 1 within
 * FLEXJAC_THREED_QUATERNION_EXACT_TOL (float64 unit quaternions keep their bits, and the SIMD
 * loop, which takes only those, agrees with this entry point).  A quaternion rounded by a
 * tracker's output (4 decimals, float32) is accepted by flexjac_threed_unit and made unit here:
 * the formulas of the pipeline read a rotation only from a unit quaternion. */
static const double *flexjac_threed_unit_pose(const double *pose, double unit[7]) {
    double n2 = pose[3] * pose[3] + pose[4] * pose[4] + pose[5] * pose[5] + pose[6] * pose[6], s;
    int k;
    if (fabs(n2 - 1.0) < FLEXJAC_THREED_QUATERNION_EXACT_TOL) return pose;
    s = 1.0 / sqrt(n2);
    for (k = 0; k < 3; ++k) unit[k] = pose[k];
    for (k = 3; k < 7; ++k) unit[k] = pose[k] * s;
    return unit;
}

/* 0, or the refusal of these inputs (checked in the order of the table). */
static int flexjac_threed_check(const double *wrist, const double *tip, double length,
                                const double *port_hint, const double *sign_hint,
                                double bending_tol) {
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
}

int flexjac_threed_flexion_jacobian(const double wrist[7], const double tip[7], double length,
                                    const double *port_hint, const double *sign_hint,
                                    double bending_tol, double *out) {
    static const double up[3] = {0.0, 0.0, 1.0}, side[3] = {1.0, 0.0, 0.0};
    const casadi_real *arg[4];
    casadi_real *res[1];
    double lever[18], dx, dy, dz, wrist_unit[7], tip_unit[7];
    int status, code, at_wrist = 0, lever_ok = 0, k;
    if (!out) return FLEXJAC_THREED_ERR_NULL_ARGUMENT;
    code = flexjac_threed_check(wrist, tip, length, port_hint, sign_hint, bending_tol);
    if (code) return flexjac_threed_refuse(code, out);
    wrist = flexjac_threed_unit_pose(wrist, wrist_unit);
    tip = flexjac_threed_unit_pose(tip, tip_unit);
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

/* The SIMD J loop's row (derive/threed/simd3d.py: the certified plane of plane_power.py, J with
 * one shared division, every decision tested with a margin): 1 with J where it is certainly the
 * flexion path's, else 0. */
static int flexjac_threed_certain_jacobian(const double *wrist, const double *tip, double length,
                              double bending_tol, double J[9]) {
    const double L = length, h_x = 0.0, h_y = 0.0, h_z = 1.0;
    const double x_w = wrist[0];
    const double y_w = wrist[1];
    const double z_w = wrist[2];
    const double qx_w = wrist[3];
    const double qy_w = wrist[4];
    const double qz_w = wrist[5];
    const double qw_w = wrist[6];
    const double x_t = tip[0];
    const double y_t = tip[1];
    const double z_t = tip[2];
    const double qx_t = tip[3];
    const double qy_t = tip[4];
    const double qz_t = tip[5];
    const double qw_t = tip[6];
    const double nw = qx_w * qx_w + qy_w * qy_w + qz_w * qz_w + qw_w * qw_w;
    const double nt = qx_t * qx_t + qy_t * qy_t + qz_t * qz_t + qw_t * qw_t;
    const double chord2 = (x_t - x_w) * (x_t - x_w) + (y_t - y_w) * (y_t - y_w)
                          + (z_t - z_w) * (z_t - z_w);
    const double tw_x = 2*(qw_w*qy_w + qx_w*qz_w);
    const double tw_y = 2*(-qw_w*qx_w + qy_w*qz_w);
    const double tw_z = -2*(qx_w*qx_w) - 2*(qy_w*qy_w) + 1;
    const double tt_x = 2*(qw_t*qy_t + qx_t*qz_t);
    const double tt_y = 2*(-qw_t*qx_t + qy_t*qz_t);
    const double tt_z = -2*(qx_t*qx_t) - 2*(qy_t*qy_t) + 1;
    const double chord_x = (x_t - x_w);
    const double chord_y = (y_t - y_w);
    const double chord_z = (z_t - z_w);
    const double pp_c2 = (chord_x*chord_x) + (chord_y*chord_y) + (chord_z*chord_z);
    const double pp_r00 = -tt_y*tw_z + tt_z*tw_y;
    const double pp_r01 = tt_x*tw_z - tt_z*tw_x;
    const double pp_r02 = -tt_x*tw_y + tt_y*tw_x;
    const double pp_r10 = -chord_y*tt_z + chord_z*tt_y;
    const double pp_r11 = chord_x*tt_z - chord_z*tt_x;
    const double pp_r12 = -chord_x*tt_y + chord_y*tt_x;
    const double pp_r20 = chord_y*tw_z - chord_z*tw_y;
    const double pp_r21 = -chord_x*tw_z + chord_z*tw_x;
    const double pp_r22 = chord_x*tw_y - chord_y*tw_x;
    const double pp_q0 = pp_c2*pp_r00;
    const double pp_q1 = pp_c2*pp_r01;
    const double pp_q2 = pp_c2*pp_r02;
    const double pp_R00 = pp_q0*pp_r00 + (pp_r10*pp_r10) + (pp_r20*pp_r20);
    const double pp_R01 = pp_q0*pp_r01 + pp_r10*pp_r11 + pp_r20*pp_r21;
    const double pp_R02 = pp_q0*pp_r02 + pp_r10*pp_r12 + pp_r20*pp_r22;
    const double pp_R11 = pp_q1*pp_r01 + (pp_r11*pp_r11) + (pp_r21*pp_r21);
    const double pp_R12 = pp_q1*pp_r02 + pp_r11*pp_r12 + pp_r21*pp_r22;
    const double pp_R22 = pp_q2*pp_r02 + (pp_r12*pp_r12) + (pp_r22*pp_r22);
    const double pp_inv_tr = (1.0/((pp_R00 + pp_R11 + pp_R22)));
    const double pp_A00 = pp_R00*pp_inv_tr;
    const double pp_A01 = pp_R01*pp_inv_tr;
    const double pp_A02 = pp_R02*pp_inv_tr;
    const double pp_A11 = pp_R11*pp_inv_tr;
    const double pp_A12 = pp_R12*pp_inv_tr;
    const double pp_A22 = pp_R22*pp_inv_tr;
    const double pp_P0_00 = (pp_A00*pp_A00) + (pp_A01*pp_A01) + (pp_A02*pp_A02);
    const double pp_P0_01 = pp_A00*pp_A01 + pp_A01*pp_A11 + pp_A02*pp_A12;
    const double pp_P0_02 = pp_A00*pp_A02 + pp_A01*pp_A12 + pp_A02*pp_A22;
    const double pp_P0_11 = (pp_A01*pp_A01) + (pp_A11*pp_A11) + (pp_A12*pp_A12);
    const double pp_P0_12 = pp_A01*pp_A02 + pp_A11*pp_A12 + pp_A12*pp_A22;
    const double pp_P0_22 = (pp_A02*pp_A02) + (pp_A12*pp_A12) + (pp_A22*pp_A22);
    const double pp_P1_00 = (pp_P0_00*pp_P0_00) + (pp_P0_01*pp_P0_01) + (pp_P0_02*pp_P0_02);
    const double pp_P1_01 = pp_P0_00*pp_P0_01 + pp_P0_01*pp_P0_11 + pp_P0_02*pp_P0_12;
    const double pp_P1_02 = pp_P0_00*pp_P0_02 + pp_P0_01*pp_P0_12 + pp_P0_02*pp_P0_22;
    const double pp_P1_11 = (pp_P0_01*pp_P0_01) + (pp_P0_11*pp_P0_11) + (pp_P0_12*pp_P0_12);
    const double pp_P1_12 = pp_P0_01*pp_P0_02 + pp_P0_11*pp_P0_12 + pp_P0_12*pp_P0_22;
    const double pp_P1_22 = (pp_P0_02*pp_P0_02) + (pp_P0_12*pp_P0_12) + (pp_P0_22*pp_P0_22);
    const double pp_P2_00 = (pp_P1_00*pp_P1_00) + (pp_P1_01*pp_P1_01) + (pp_P1_02*pp_P1_02);
    const double pp_P2_01 = pp_P1_00*pp_P1_01 + pp_P1_01*pp_P1_11 + pp_P1_02*pp_P1_12;
    const double pp_P2_02 = pp_P1_00*pp_P1_02 + pp_P1_01*pp_P1_12 + pp_P1_02*pp_P1_22;
    const double pp_P2_11 = (pp_P1_01*pp_P1_01) + (pp_P1_11*pp_P1_11) + (pp_P1_12*pp_P1_12);
    const double pp_P2_12 = pp_P1_01*pp_P1_02 + pp_P1_11*pp_P1_12 + pp_P1_12*pp_P1_22;
    const double pp_P2_22 = (pp_P1_02*pp_P1_02) + (pp_P1_12*pp_P1_12) + (pp_P1_22*pp_P1_22);
    const double pp_P3_00 = (pp_P2_00*pp_P2_00) + (pp_P2_01*pp_P2_01) + (pp_P2_02*pp_P2_02);
    const double pp_P3_01 = pp_P2_00*pp_P2_01 + pp_P2_01*pp_P2_11 + pp_P2_02*pp_P2_12;
    const double pp_P3_02 = pp_P2_00*pp_P2_02 + pp_P2_01*pp_P2_12 + pp_P2_02*pp_P2_22;
    const double pp_P3_11 = (pp_P2_01*pp_P2_01) + (pp_P2_11*pp_P2_11) + (pp_P2_12*pp_P2_12);
    const double pp_P3_12 = pp_P2_01*pp_P2_02 + pp_P2_11*pp_P2_12 + pp_P2_12*pp_P2_22;
    const double pp_P3_22 = (pp_P2_02*pp_P2_02) + (pp_P2_12*pp_P2_12) + (pp_P2_22*pp_P2_22);
    const double pp_x0 = h_x*pp_P3_00 + h_y*pp_P3_01 + h_z*pp_P3_02;
    const double pp_x1 = h_x*pp_P3_01 + h_y*pp_P3_11 + h_z*pp_P3_12;
    const double pp_x2 = h_x*pp_P3_02 + h_y*pp_P3_12 + h_z*pp_P3_22;
    const double pp_y0 = pp_A00*pp_x0 + pp_A01*pp_x1 + pp_A02*pp_x2;
    const double pp_y1 = pp_A01*pp_x0 + pp_A11*pp_x1 + pp_A12*pp_x2;
    const double pp_y2 = pp_A02*pp_x0 + pp_A12*pp_x1 + pp_A22*pp_x2;
    const double pp_xx = (pp_x0*pp_x0) + (pp_x1*pp_x1) + (pp_x2*pp_x2);
    const double pp_xy = pp_x0*pp_y0 + pp_x1*pp_y1 + pp_x2*pp_y2;
    const double pp_yy = (pp_y0*pp_y0) + (pp_y1*pp_y1) + (pp_y2*pp_y2);
    const double pp_z0 = -pp_x0*pp_xy + pp_xx*pp_y0;
    const double pp_z1 = -pp_x1*pp_xy + pp_xx*pp_y1;
    const double pp_z2 = -pp_x2*pp_xy + pp_xx*pp_y2;
    const double pp_gap = -pp_xx + 2*pp_xy;
    const double pp_cert_lhs = (pp_z0*pp_z0) + (pp_z1*pp_z1) + (pp_z2*pp_z2);
    const double pp_cert_rhs = 9.9999999999999997e-29*(pp_gap*pp_gap)*pp_xx;
    const double pp_inv_y = (1.0/sqrt(pp_yy));
    const double pp_b0 = pp_inv_y*pp_y0;
    const double pp_b1 = pp_inv_y*pp_y1;
    const double pp_b2 = pp_inv_y*pp_y2;
    const double pp_c2_lam1 = pp_c2*(((pp_b0*tt_x + pp_b1*tt_y + pp_b2*tt_z)*(pp_b0*tt_x + pp_b1*tt_y + pp_b2*tt_z)) + ((pp_b0*tw_x + pp_b1*tw_y + pp_b2*tw_z)*(pp_b0*tw_x + pp_b1*tw_y + pp_b2*tw_z))) + ((chord_x*pp_b0 + chord_y*pp_b1 + chord_z*pp_b2)*(chord_x*pp_b0 + chord_y*pp_b1 + chord_z*pp_b2));
    const double pp_tw_c = chord_x*tw_x + chord_y*tw_y + chord_z*tw_z;
    const double pp_tt_c = chord_x*tt_x + chord_y*tt_y + chord_z*tt_z;
    const double b_x = pp_b0;
    const double b_y = pp_b1;
    const double b_z = pp_b2;
    const double est_beta = b_x*chord_x + b_y*chord_y + b_z*chord_z;
    const double est_p0 = -b_x*est_beta + chord_x;
    const double est_p1 = -b_y*est_beta + chord_y;
    const double est_p2 = -b_z*est_beta + chord_z;
    const double est_m0 = b_y*est_p2 - b_z*est_p1;
    const double est_m1 = -b_x*est_p2 + b_z*est_p0;
    const double est_m2 = b_x*est_p1 - b_y*est_p0;
    const double est_D0 = est_p0*tw_x + est_p1*tw_y + est_p2*tw_z;
    const double est_N0 = est_m0*tw_x + est_m1*tw_y + est_m2*tw_z;
    const double est_DL = est_p0*tt_x + est_p1*tt_y + est_p2*tt_z;
    const double est_NL = est_m0*tt_x + est_m1*tt_y + est_m2*tt_z;
    const double est_root_p = sqrt((est_p0*est_p0) + (est_p1*est_p1) + (est_p2*est_p2));
    const double est_x0 = est_DL*est_N0;
    const double est_xL = est_D0*est_NL;
    const double est_P = est_D0*est_DL;
    const double est_Delta = -est_x0 + est_xL;
    const double est_U1 = est_x0 + 2*est_xL;
    const double est_U2 = 2*est_x0 + est_xL;
    const double est_V = est_x0 + est_xL;
    const double est_W5 = 4*est_x0 + 5*est_xL;
    const double est_Q1 = 9*(est_P*est_P) + 4*(est_U2*est_U2);
    const double est_Q2 = 3*(est_P*est_P) + 8*est_U2*est_V;
    const double est_A = est_Delta*est_root_p;
    const double est_B = est_P*est_U1;
    const double est_C = est_Q1*est_U2;
    const double est_AB = est_A*est_B;
    const double est_CQ = est_C*est_Q2;
    const double est_prod = est_AB*est_CQ;
    const double est_q = (1.0/(est_prod));
    const double est_iAB = est_CQ*est_q;
    const double est_iCQ = est_AB*est_q;
    const double est_iA = est_B*est_iAB;
    const double est_iB = est_A*est_iAB;
    const double est_iC = est_Q2*est_iCQ;
    const double est_iQ2 = est_C*est_iCQ;
    const double est_inv_p = est_Delta*est_iA;
    const double est_iP = est_U1*est_iB;
    const double est_iQ1 = est_U2*est_iC;
    const double est_iD = est_iA*est_root_p;
    const double est_iU1 = est_P*est_iB;
    const double est_sd = est_Delta*est_iP;
    const double a_v = L*est_U1*est_iD;
    const double inv_a_L = est_Delta*est_iU1;
    const double e_x = est_inv_p*est_p0;
    const double e_y = est_inv_p*est_p1;
    const double e_z = est_inv_p*est_p2;
    const double n_x = est_inv_p*est_m0;
    const double n_y = est_inv_p*est_m1;
    const double n_z = est_inv_p*est_m2;
    const double j_common = est_Delta*est_P*est_iQ1*est_iQ2*est_iU1;
    const double j_ce = 6*j_common*(3*(est_P*est_P)*est_W5 + est_Q2*est_U2);
    const double j_cn = 3*est_P*j_common*(-3*est_Q2 + 4*est_U2*est_W5);
    const double s6_0 = j_ce*n_x;
    const double s6_1 = j_cn*n_x;
    const double s6_2 = b_x*inv_a_L;
    const double s6_3 = -b_y*s6_2 + n_y*s6_1;
    const double s6_4 = -b_z*s6_2 + n_z*s6_1;
    const double s6_5 = j_ce*n_y;
    const double s6_6 = -b_y*b_z*inv_a_L + j_cn*n_y*n_z;
    const double s6_7 = j_ce*n_z;
    const double o_0 = -(b_x*b_x)*inv_a_L + e_x*s6_0 + j_cn*(n_x*n_x) + 1;
    const double o_1 = e_y*s6_0 + s6_3;
    const double o_2 = e_z*s6_0 + s6_4;
    const double o_3 = e_x*s6_5 + s6_3;
    const double o_4 = -(b_y*b_y)*inv_a_L + e_y*s6_5 + j_cn*(n_y*n_y) + 1;
    const double o_5 = e_z*s6_5 + s6_6;
    const double o_6 = e_x*s6_7 + s6_4;
    const double o_7 = e_y*s6_7 + s6_6;
    const double o_8 = -(b_z*b_z)*inv_a_L + e_z*s6_7 + j_cn*(n_z*n_z) + 1;
    /* certainly the flexion path: every test passes with a margin, else recheck */
    const double j_abs = fabs(o_0) + fabs(o_1) + fabs(o_2) + fabs(o_3) + fabs(o_4) + fabs(o_5) + fabs(o_6) + fabs(o_7) + fabs(o_8);
    /* |q|^2 exactly 1 to rounding; other accepted norms take the checked entry
     * point, which divides the quaternion by its norm */
    const int ok = (fabs(nw - 1.0) < FLEXJAC_THREED_QUATERNION_EXACT_TOL)
        & (fabs(nt - 1.0) < FLEXJAC_THREED_QUATERNION_EXACT_TOL)
        & (chord2 > 1e-12 * L * L)
        /* the sign hint off the shaft: |h x v3| >= |b.h| (b normal to v3) */
        & ((pp_b0 * h_x + pp_b1 * h_y + pp_b2 * h_z) * (pp_b0 * h_x + pp_b1 * h_y + pp_b2 * h_z) > 4.0 * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN * (h_x * h_x + h_y * h_y + h_z * h_z))
        /* the plane certified (plane_power: sin angle <= 1e-14) */
        & (pp_gap > 0.0) & (pp_cert_lhs <= pp_cert_rhs)
        /* t.c_hat > margin, on the unnormalized chord */
        & (pp_tw_c > 0.0) & (pp_tw_c * pp_tw_c > 1e-18 * pp_c2)
        & (pp_tt_c > 0.0) & (pp_tt_c * pp_tt_c > 1e-18 * pp_c2)
        /* lam_1 = b^T S b below the plane residual's limit, times c2 */
        & (pp_c2_lam1 < FLEXJAC_THREED_PLANE_RESIDUAL_MAX * (1.0 - 1e-09) * pp_c2)
        /* the estimate's shared denominators far from overflow and the subnormals */
        & (fabs(est_prod) > 1e-150) & (fabs(est_prod) < 1e150)
        & (fabs(est_sd) > bending_tol * (1.0 + 1e-09) + 1e-12)
        & (a_v > 1e-09 * L) & (a_v < L * (1.0 - 1e-09))
        /* sum |J_ij| < J_LIMIT: every entry below it */
        & (j_abs < 100000000.0)
        & flexjac_threed_is_finite(j_abs);
    if (!ok) return 0;
    J[0] = o_0;
    J[1] = o_1;
    J[2] = o_2;
    J[3] = o_3;
    J[4] = o_4;
    J[5] = o_5;
    J[6] = o_6;
    J[7] = o_7;
    J[8] = o_8;
    return 1;
}

int flexjac_threed_jacobian(const double wrist[7], const double tip[7], double length,
                            double bending_tol, double J[9]) {
    static const double up[3] = {0.0, 0.0, 1.0};
    const casadi_real *arg[4];
    casadi_real *res[1];
    double o[16], full[FLEXJAC_THREED_N_OUT], wrist_unit[7], tip_unit[7];
    int code, k;
    if (!J) return FLEXJAC_THREED_ERR_NULL_ARGUMENT;
    code = flexjac_threed_check(wrist, tip, length, NULL, NULL, bending_tol);
    if (code) {
        flexjac_threed_nan(J, 9);
        return code;
    }
    wrist = flexjac_threed_unit_pose(wrist, wrist_unit);
    tip = flexjac_threed_unit_pose(tip, tip_unit);
    /* the common case, 0.77x the time (measured): certainly the flexion path (the J loop's row) */
    if (flexjac_threed_certain_jacobian(wrist, tip, length, bending_tol, J)) return FLEXJAC_THREED_PATH_FLEXION;
    arg[0] = wrist, arg[1] = tip, arg[2] = &length, arg[3] = up;
    res[0] = o;
    flexjac_threed_pipeline_jacobian(arg, res, 0, 0, 0);
    if (o[15] >= FLEXJAC_THREED_HINT_OFF_SHAFT_MIN &&
        flexjac_threed_bend_status(o[13],
                                   o[14],
                                   o[11],
                                   o[12],
                                   o[10],
                                   o[9], length,
                                   bending_tol, flexjac_threed_finite_n(o, 9)) == 0) {
        memcpy(J, o, 9 * sizeof(double));
        return FLEXJAC_THREED_PATH_FLEXION;
    }
    code = flexjac_threed_flexion_jacobian(wrist, tip, length, NULL, NULL, bending_tol, full);
    for (k = 0; k < 9; ++k) J[k] = full[FLEXJAC_THREED_OUT_J + k];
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
