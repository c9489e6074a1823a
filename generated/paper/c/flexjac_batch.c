/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Written by derive/simd.py (SymPy 1.14.0): the paper's pipeline, eqs. (8)-(14)
 * then J_i of eq. (5), as structure-of-arrays loops for -O3 -ffast-math -fopenmp
 * (with -mavx2 -mfma or -mavx512f ... per CPU variant), linked with -lmvec (glibc's
 * vector math).
 * flexjac_batch_flexion_jacobian: 97 floating-point operations per configuration
 *   (23 add, 4 div, 67 mul, 1 sqrt, 2 tan), plus the status; 106 with the estimate (flexjac_batch_flexion_jacobian_info).
 *   Divisions shared (derive/simd.py, share_divisions): the rewritten program agrees with
 *   the expressions to 7.7e-16 (float64, relative).
 * Identities applied (checked in 40-digit arithmetic, max relative difference 3.0e-38):
 *   tan(theta - atan2(Y, X)) = (X tan(theta) - Y) / (X + Y tan(theta))
 *   sin/cos(sum of atan, atan2 terms) expanded by the addition theorems (sin(atan2(Y, X)) = Y/sqrt(X^2 + Y^2), cos(atan(u)) = 1/sqrt(1 + u^2), ...)
 * status: 0 flexion (J valid); 4 straight shaft, 5 port outside (0, L), 6 J not
 *   finite or |J_ij| >= 1e8: J of such a row is not to be used; a row within rounding
 *   of a threshold is flagged too, so a caller that re-evaluates flagged rows with the
 *   checked scalar path returns exactly that path's codes.
 */
#include <math.h>

#include "flexjac_batch.h"

/* Without -fopenmp the loops are still correct, but glibc declares its vector math
 * only with __FAST_MATH__ and _OPENMP both defined, so they stay scalar. */
#if defined(_OPENMP) || defined(FLEXJAC_OPENMP_SIMD)
#define FLEXJAC_SIMD_LOOP _Pragma("omp simd")
#else
#define FLEXJAC_SIMD_LOOP
#endif

/* J_i row-major and a status code per configuration */
void flexjac_batch_flexion_jacobian(long n, const double *FLEXJAC_RESTRICT xw, const double *FLEXJAC_RESTRICT yw, const double *FLEXJAC_RESTRICT thw, const double *FLEXJAC_RESTRICT xt, const double *FLEXJAC_RESTRICT yt, const double *FLEXJAC_RESTRICT tht,
    double length, double bending_tol, double *FLEXJAC_RESTRICT j11, double *FLEXJAC_RESTRICT j12, double *FLEXJAC_RESTRICT j21, double *FLEXJAC_RESTRICT j22, int *FLEXJAC_RESTRICT status) {
    const double L = length;
FLEXJAC_SIMD_LOOP
    for (long i = 0; i < n; ++i) {
        const double x_w = xw[i];
        const double y_w = yw[i];
        const double theta_w = thw[i];
        const double x_t = xt[i];
        const double y_t = yt[i];
        const double theta_t = tht[i];
        int rg = 1; /* every product of shared denominators in range */
        const double t0 = y_t - y_w;
        const double t1 = tan(theta_w);
        const double t2 = x_t - x_w;
        const double t3 = -y_t + y_w;
        const double d0 = t0*t1 + t2;
        const double t5 = tan(theta_t);
        const double d1 = t0*t5 + t2;
        const double t7 = t2*t5 + t3;
        const double d4 = sqrt((t0*t0) + (t2*t2));
        /* 3 reciprocals, one division (level 0) */
        const double p0_0 = d0, p0_1 = p0_0*d1, p0_2 = p0_1*d4;
        rg &= (fabs(p0_0) > 1e-150) & (fabs(p0_0) < 1e+150) & (fabs(p0_1) > 1e-150) & (fabs(p0_1) < 1e+150) & (fabs(p0_2) > 1e-150) & (fabs(p0_2) < 1e+150);
        double q0 = 1.0/p0_2;
        const double r4 = q0*p0_1; q0 *= d4;
        const double r1 = q0*p0_0; q0 *= d1;
        const double r0 = q0;
        const double t4 = r0*(t1*t2 + t3);
        const double t6 = r1;
        const double t8 = -t4 + t6*t7;
        const double t9 = t6*t7;
        const double t10 = 2*t9;
        const double t11 = t10 + t4;
        const double r2 = 1.0/t8;
        const double t12 = (r2*r2)*(t11*t11);
        const double t13 = r2;
        const double t14 = L*t11*t13 - L;
        const double t15 = -t10 + 2*t4;
        const double d3 = (L*L)*t12 + (1.0/9.0)*t12*(t14*t14)*(t15*t15);
        /* 2 reciprocals, one division (level 2) */
        const double p2_0 = d3, p2_1 = p2_0*t14;
        rg &= (fabs(p2_0) > 1e-150) & (fabs(p2_0) < 1e+150) & (fabs(p2_1) > 1e-150) & (fabs(p2_1) < 1e+150);
        double q2 = 1.0/p2_1;
        const double r5 = q2*p2_0; q2 *= t14;
        const double r3 = q2;
        const double t16 = r3;
        const double t17 = r4;
        const double t18 = t11*t13;
        const double t19 = L*t18;
        const double t20 = t17*t19;
        const double t21 = t14*t15;
        const double t22 = (1.0/3.0)*t18;
        const double t23 = t21*t22;
        const double t24 = t17*t23;
        const double t25 = t16*(t0*t20 - t2*t24);
        const double t26 = t0*t24 + t2*t20;
        const double t27 = -r5*t15*t22*(2*L*t11*t13 - 2*L) - 2.0/3.0*t21/L;
        const double d6 = t19 - t23*t27;
        const double r6 = 1.0/d6;
        const double t28 = r6*(t19*t27 + t23);
        const double t29 = t16*t26*t28 + t25;
        const double t30 = L*t17;
        const double t31 = t0*t30;
        const double t32 = -t16*t26 + t25*t28;
        const double t33 = t2*t30;
        const double v_j11 = -t29*t31 + 1;
        const double v_j12 = -t31*t32;
        const double v_j21 = t29*t33;
        const double v_j22 = t32*t33 + 1;
        const double g_sd = t8;
        const double g_a = t19;
        const double g_s0 = t4;
        const double g_sL = t9;
        j11[i] = v_j11;
        j12[i] = v_j12;
        j21[i] = v_j21;
        j22[i] = v_j22;
        const double sd = g_sd, a = g_a, s0 = g_s0, sL = g_sL;
        const double grow = (1.0 + s0*s0 + sL*sL)*(1.0 + fabs(theta_w) + fabs(theta_t));
        const double m_sd = 1e-12*grow, m_a = 1e-12*(L + fabs(a))*grow;
        const int j_ok = rg & flexjac_is_finite(v_j11) & (fabs(v_j11) < 100000000.0) & flexjac_is_finite(v_j12) & (fabs(v_j12) < 100000000.0) & flexjac_is_finite(v_j21) & (fabs(v_j21) < 100000000.0) & flexjac_is_finite(v_j22) & (fabs(v_j22) < 100000000.0);
        const int st = flexjac_path_code(flexjac_bend_status(sd, a, L, j_ok, bending_tol, m_sd, m_a), 0, 0, 0);
        status[i] = st;
    }
}

/* the same, and the estimate (eqs. 8-14) per configuration */
void flexjac_batch_flexion_jacobian_info(long n, const double *FLEXJAC_RESTRICT xw, const double *FLEXJAC_RESTRICT yw, const double *FLEXJAC_RESTRICT thw, const double *FLEXJAC_RESTRICT xt, const double *FLEXJAC_RESTRICT yt, const double *FLEXJAC_RESTRICT tht,
    double length, double bending_tol, double *FLEXJAC_RESTRICT j11, double *FLEXJAC_RESTRICT j12, double *FLEXJAC_RESTRICT j21, double *FLEXJAC_RESTRICT j22, double *FLEXJAC_RESTRICT port_arc_length, double *FLEXJAC_RESTRICT port_force_over_ei, double *FLEXJAC_RESTRICT port_deflection, double *FLEXJAC_RESTRICT port_x, double *FLEXJAC_RESTRICT port_y, double *FLEXJAC_RESTRICT chord_angle, double *FLEXJAC_RESTRICT slope_difference, int *FLEXJAC_RESTRICT status) {
    const double L = length;
FLEXJAC_SIMD_LOOP
    for (long i = 0; i < n; ++i) {
        const double x_w = xw[i];
        const double y_w = yw[i];
        const double theta_w = thw[i];
        const double x_t = xt[i];
        const double y_t = yt[i];
        const double theta_t = tht[i];
        int rg = 1; /* every product of shared denominators in range */
        const double t0 = y_t - y_w;
        const double t1 = tan(theta_w);
        const double t2 = x_t - x_w;
        const double t3 = -y_t + y_w;
        const double d0 = t0*t1 + t2;
        const double t5 = tan(theta_t);
        const double d1 = t0*t5 + t2;
        const double t7 = t2*t5 + t3;
        const double d4 = sqrt((t0*t0) + (t2*t2));
        /* 3 reciprocals, one division (level 0) */
        const double p0_0 = d0, p0_1 = p0_0*d1, p0_2 = p0_1*d4;
        rg &= (fabs(p0_0) > 1e-150) & (fabs(p0_0) < 1e+150) & (fabs(p0_1) > 1e-150) & (fabs(p0_1) < 1e+150) & (fabs(p0_2) > 1e-150) & (fabs(p0_2) < 1e+150);
        double q0 = 1.0/p0_2;
        const double r4 = q0*p0_1; q0 *= d4;
        const double r1 = q0*p0_0; q0 *= d1;
        const double r0 = q0;
        const double t4 = r0*(t1*t2 + t3);
        const double t6 = r1;
        const double t8 = -t4 + t6*t7;
        const double t9 = t6*t7;
        const double t10 = 2*t9;
        const double t11 = t10 + t4;
        /* 2 reciprocals, one division (level 1) */
        const double p1_0 = t8, p1_1 = p1_0*t11;
        rg &= (fabs(p1_0) > 1e-150) & (fabs(p1_0) < 1e+150) & (fabs(p1_1) > 1e-150) & (fabs(p1_1) < 1e+150);
        double q1 = 1.0/p1_1;
        const double r7 = q1*p1_0; q1 *= t11;
        const double r2 = q1;
        const double t12 = (r2*r2)*(t11*t11);
        const double t13 = r2;
        const double t14 = L*t11*t13 - L;
        const double t15 = -t10 + 2*t4;
        const double d3 = (L*L)*t12 + (1.0/9.0)*t12*(t14*t14)*(t15*t15);
        /* 2 reciprocals, one division (level 2) */
        const double p2_0 = d3, p2_1 = p2_0*t14;
        rg &= (fabs(p2_0) > 1e-150) & (fabs(p2_0) < 1e+150) & (fabs(p2_1) > 1e-150) & (fabs(p2_1) < 1e+150);
        double q2 = 1.0/p2_1;
        const double r5 = q2*p2_0; q2 *= t14;
        const double r3 = q2;
        const double t16 = r3;
        const double t17 = r4;
        const double t18 = t11*t13;
        const double t19 = L*t18;
        const double t20 = t17*t19;
        const double t21 = t14*t15;
        const double t22 = (1.0/3.0)*t18;
        const double t23 = t21*t22;
        const double t24 = t17*t23;
        const double t25 = t0*t20 - t2*t24;
        const double t26 = t16*t25;
        const double t27 = t0*t24 + t2*t20;
        const double t28 = (1.0/(L));
        const double t29 = r5*t15;
        const double t30 = -2.0/3.0*t21*t28 - t22*t29*(2*L*t11*t13 - 2*L);
        const double d6 = t19 - t23*t30;
        const double r6 = 1.0/d6;
        const double t31 = r6*(t19*t30 + t23);
        const double t32 = t16*t27*t31 + t26;
        const double t33 = L*t17;
        const double t34 = t0*t33;
        const double t35 = -t16*t27 + t26*t31;
        const double t36 = t2*t33;
        const double v_j11 = -t32*t34 + 1;
        const double v_j12 = -t34*t35;
        const double v_j21 = t32*t36;
        const double v_j22 = t35*t36 + 1;
        const double v_port_arc_length = t19;
        const double v_port_force_over_ei = r7*t28*t29*t8;
        const double v_port_deflection = -t23;
        const double v_port_x = t27 + x_w;
        const double v_port_y = t25 + y_w;
        const double v_chord_angle = atan2(t0, t2);
        const double v_slope_difference = t8;
        const double g_sd = t8;
        const double g_a = t19;
        const double g_s0 = t4;
        const double g_sL = t9;
        j11[i] = v_j11;
        j12[i] = v_j12;
        j21[i] = v_j21;
        j22[i] = v_j22;
        port_arc_length[i] = v_port_arc_length;
        port_force_over_ei[i] = v_port_force_over_ei;
        port_deflection[i] = v_port_deflection;
        port_x[i] = v_port_x;
        port_y[i] = v_port_y;
        chord_angle[i] = v_chord_angle;
        slope_difference[i] = v_slope_difference;
        const double sd = g_sd, a = g_a, s0 = g_s0, sL = g_sL;
        const double grow = (1.0 + s0*s0 + sL*sL)*(1.0 + fabs(theta_w) + fabs(theta_t));
        const double m_sd = 1e-12*grow, m_a = 1e-12*(L + fabs(a))*grow;
        const int j_ok = rg & flexjac_is_finite(v_j11) & (fabs(v_j11) < 100000000.0) & flexjac_is_finite(v_j12) & (fabs(v_j12) < 100000000.0) & flexjac_is_finite(v_j21) & (fabs(v_j21) < 100000000.0) & flexjac_is_finite(v_j22) & (fabs(v_j22) < 100000000.0);
        const int st = flexjac_path_code(flexjac_bend_status(sd, a, L, j_ok, bending_tol, m_sd, m_a), 0, 0, 0);
        status[i] = st;
    }
}

/* J_i row-major of one configuration (wrist[3], tip[3]); returns the status */
int flexjac_batch_flexion_jacobian_one(const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT tip, double length,
    double bending_tol, double *FLEXJAC_RESTRICT J) {
    const double L = length;
    const int rg = 1;
    const double x_w = wrist[0];
    const double y_w = wrist[1];
    const double theta_w = wrist[2];
    const double x_t = tip[0];
    const double y_t = tip[1];
    const double theta_t = tip[2];
    const double t0 = y_t - y_w;
    const double t1 = tan(theta_w);
    const double t2 = x_t - x_w;
    const double t3 = -y_t + y_w;
    const double t4 = (t1*t2 + t3)/(t0*t1 + t2);
    const double t5 = tan(theta_t);
    const double t6 = (1.0/((t0*t5 + t2)));
    const double t7 = t2*t5 + t3;
    const double t8 = -t4 + t6*t7;
    const double t9 = t6*t7;
    const double t10 = 2*t9;
    const double t11 = t10 + t4;
    const double t12 = (t11*t11)/(t8*t8);
    const double t13 = (1.0/(t8));
    const double t14 = L*t11*t13 - L;
    const double t15 = -t10 + 2*t4;
    const double t16 = (1.0/(((L*L)*t12 + (1.0/9.0)*t12*(t14*t14)*(t15*t15))));
    const double t17 = (1.0/sqrt((t0*t0) + (t2*t2)));
    const double t18 = t11*t13;
    const double t19 = L*t18;
    const double t20 = t17*t19;
    const double t21 = t14*t15;
    const double t22 = (1.0/3.0)*t18;
    const double t23 = t21*t22;
    const double t24 = t17*t23;
    const double t25 = t16*(t0*t20 - t2*t24);
    const double t26 = t0*t24 + t2*t20;
    const double t27 = -t15*t22*(2*L*t11*t13 - 2*L)/t14 - 2.0/3.0*t21/L;
    const double t28 = (t19*t27 + t23)/(t19 - t23*t27);
    const double t29 = t16*t26*t28 + t25;
    const double t30 = L*t17;
    const double t31 = t0*t30;
    const double t32 = -t16*t26 + t25*t28;
    const double t33 = t2*t30;
    const double v_j11 = -t29*t31 + 1;
    const double v_j12 = -t31*t32;
    const double v_j21 = t29*t33;
    const double v_j22 = t32*t33 + 1;
    const double g_sd = t8;
    const double g_a = t19;
    const double g_s0 = t4;
    const double g_sL = t9;
    J[0] = v_j11;
    J[1] = v_j12;
    J[2] = v_j21;
    J[3] = v_j22;
    const double sd = g_sd, a = g_a, s0 = g_s0, sL = g_sL;
    const double grow = (1.0 + s0*s0 + sL*sL)*(1.0 + fabs(theta_w) + fabs(theta_t));
    const double m_sd = 1e-12*grow, m_a = 1e-12*(L + fabs(a))*grow;
    const int j_ok = rg & flexjac_is_finite(v_j11) & (fabs(v_j11) < 100000000.0) & flexjac_is_finite(v_j12) & (fabs(v_j12) < 100000000.0) & flexjac_is_finite(v_j21) & (fabs(v_j21) < 100000000.0) & flexjac_is_finite(v_j22) & (fabs(v_j22) < 100000000.0);
    const int st = flexjac_path_code(flexjac_bend_status(sd, a, L, j_ok, bending_tol, m_sd, m_a), 0, 0, 0);
    return st;
}

/* the loop of flexjac_batch_flexion_jacobian on rows: poses wrist[wrist_stride*i + 0..2], tip[tip_stride*i + 0..2], J_i row-major in J[4*i + 0..3], status[i]; returns nonzero (the outputs not to be used) when an input is Inf or NaN or a wrist and its tip coincide */
#if defined(_OPENMP) || defined(FLEXJAC_OPENMP_SIMD)
#define FLEXJAC_SIMD_LOOP_REFUSED _Pragma("omp simd reduction(|:refused)")
#else
#define FLEXJAC_SIMD_LOOP_REFUSED
#endif
int flexjac_batch_flexion_jacobian_rows(long n, const double *FLEXJAC_RESTRICT wrist, long wrist_stride,
    const double *FLEXJAC_RESTRICT tip, long tip_stride, double length, double bending_tol,
    double *FLEXJAC_RESTRICT J, int *FLEXJAC_RESTRICT status) {
    const double L = length;
    const double coincide = 1.000001e-12*L, coincide2 = coincide*coincide;
    int refused = 0;
FLEXJAC_SIMD_LOOP_REFUSED
    for (long i = 0; i < n; ++i) {
        const double x_w = wrist[wrist_stride*i];
        const double y_w = wrist[wrist_stride*i + 1];
        const double theta_w = wrist[wrist_stride*i + 2];
        const double x_t = tip[tip_stride*i];
        const double y_t = tip[tip_stride*i + 1];
        const double theta_t = tip[tip_stride*i + 2];
        const double cx = x_t - x_w, cy = y_t - y_w;
        refused |= !(flexjac_is_finite(x_w) & flexjac_is_finite(y_w) & flexjac_is_finite(theta_w) & flexjac_is_finite(x_t) & flexjac_is_finite(y_t) & flexjac_is_finite(theta_t)) | (cx*cx + cy*cy <= coincide2);
        int rg = 1; /* every product of shared denominators in range */
        const double t0 = y_t - y_w;
        const double t1 = tan(theta_w);
        const double t2 = x_t - x_w;
        const double t3 = -y_t + y_w;
        const double d0 = t0*t1 + t2;
        const double t5 = tan(theta_t);
        const double d1 = t0*t5 + t2;
        const double t7 = t2*t5 + t3;
        const double d4 = sqrt((t0*t0) + (t2*t2));
        /* 3 reciprocals, one division (level 0) */
        const double p0_0 = d0, p0_1 = p0_0*d1, p0_2 = p0_1*d4;
        rg &= (fabs(p0_0) > 1e-150) & (fabs(p0_0) < 1e+150) & (fabs(p0_1) > 1e-150) & (fabs(p0_1) < 1e+150) & (fabs(p0_2) > 1e-150) & (fabs(p0_2) < 1e+150);
        double q0 = 1.0/p0_2;
        const double r4 = q0*p0_1; q0 *= d4;
        const double r1 = q0*p0_0; q0 *= d1;
        const double r0 = q0;
        const double t4 = r0*(t1*t2 + t3);
        const double t6 = r1;
        const double t8 = -t4 + t6*t7;
        const double t9 = t6*t7;
        const double t10 = 2*t9;
        const double t11 = t10 + t4;
        const double r2 = 1.0/t8;
        const double t12 = (r2*r2)*(t11*t11);
        const double t13 = r2;
        const double t14 = L*t11*t13 - L;
        const double t15 = -t10 + 2*t4;
        const double d3 = (L*L)*t12 + (1.0/9.0)*t12*(t14*t14)*(t15*t15);
        /* 2 reciprocals, one division (level 2) */
        const double p2_0 = d3, p2_1 = p2_0*t14;
        rg &= (fabs(p2_0) > 1e-150) & (fabs(p2_0) < 1e+150) & (fabs(p2_1) > 1e-150) & (fabs(p2_1) < 1e+150);
        double q2 = 1.0/p2_1;
        const double r5 = q2*p2_0; q2 *= t14;
        const double r3 = q2;
        const double t16 = r3;
        const double t17 = r4;
        const double t18 = t11*t13;
        const double t19 = L*t18;
        const double t20 = t17*t19;
        const double t21 = t14*t15;
        const double t22 = (1.0/3.0)*t18;
        const double t23 = t21*t22;
        const double t24 = t17*t23;
        const double t25 = t16*(t0*t20 - t2*t24);
        const double t26 = t0*t24 + t2*t20;
        const double t27 = -r5*t15*t22*(2*L*t11*t13 - 2*L) - 2.0/3.0*t21/L;
        const double d6 = t19 - t23*t27;
        const double r6 = 1.0/d6;
        const double t28 = r6*(t19*t27 + t23);
        const double t29 = t16*t26*t28 + t25;
        const double t30 = L*t17;
        const double t31 = t0*t30;
        const double t32 = -t16*t26 + t25*t28;
        const double t33 = t2*t30;
        const double v_j11 = -t29*t31 + 1;
        const double v_j12 = -t31*t32;
        const double v_j21 = t29*t33;
        const double v_j22 = t32*t33 + 1;
        const double g_sd = t8;
        const double g_a = t19;
        const double g_s0 = t4;
        const double g_sL = t9;
        J[4*i + 0] = v_j11;
        J[4*i + 1] = v_j12;
        J[4*i + 2] = v_j21;
        J[4*i + 3] = v_j22;
        const double sd = g_sd, a = g_a, s0 = g_s0, sL = g_sL;
        const double grow = (1.0 + s0*s0 + sL*sL)*(1.0 + fabs(theta_w) + fabs(theta_t));
        const double m_sd = 1e-12*grow, m_a = 1e-12*(L + fabs(a))*grow;
        const int j_ok = rg & flexjac_is_finite(v_j11) & (fabs(v_j11) < 100000000.0) & flexjac_is_finite(v_j12) & (fabs(v_j12) < 100000000.0) & flexjac_is_finite(v_j21) & (fabs(v_j21) < 100000000.0) & flexjac_is_finite(v_j22) & (fabs(v_j22) < 100000000.0);
        const int st = flexjac_path_code(flexjac_bend_status(sd, a, L, j_ok, bending_tol, m_sd, m_a), 0, 0, 0);
        status[i] = st;
    }
    return refused;
}
