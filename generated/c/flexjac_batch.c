/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Source hash (sha256 of the derive/ sources): 681807a5d5796e72fa96d3a06830bf699ac10848cb2c3c35b5a00d7263ec79d8
 * Written by derive/simd.py (SymPy 1.14.0): the paper's pipeline, eqs. (8)-(14)
 * then J_i of eq. (5), as structure-of-arrays loops for -O3 -ffast-math -fopenmp
 * -march=native, linked with -lmvec (glibc's vector math).
 * flexjac_batch_flexion_jacobian: 129 operations per configuration (18 add, 20 div, 60 mul, 6 neg, 12 pow, 11 sub, 2 tan),
 *   plus the status; 137 with the estimate (flexjac_batch_flexion_jacobian_info).
 * Identities applied (checked in 40-digit arithmetic, max relative difference 3.0e-38):
 *   tan(theta - atan2(Y, X)) = (X tan(theta) - Y) / (X + Y tan(theta))
 *   sin/cos(sum of atan, atan2 terms) expanded by the addition theorems (sin(atan2(Y, X)) = Y/sqrt(X^2 + Y^2), cos(atan(u)) = 1/sqrt(1 + u^2), ...)
 * status: 0 flexion (J valid); 4 straight shaft, 5 port outside (0, L), 6 J not
 *   finite or |J_ij| >= 1e8: J of such a row is not to be used; a row within rounding
 *   of a threshold is flagged too, so a caller that re-evaluates flagged rows with the
 *   checked scalar path returns exactly that path's codes.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "flexjac_batch.h"

#if !defined(__FAST_MATH__) || !defined(_OPENMP)
/* Still correct, but glibc declares its vector math only with both defined. */
#endif

/* x is neither Inf nor NaN: an integer test of the exponent, which -ffast-math
 * (that assumes finite values) cannot fold away as it may fold isfinite(). */
static inline int fj_finite(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return (u & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;
}

/* J_i row-major and a status code per configuration */
void flexjac_batch_flexion_jacobian(long n, const double *restrict xw, const double *restrict yw, const double *restrict thw, const double *restrict xt, const double *restrict yt, const double *restrict tht,
    double length, double bending_tol, double *restrict j11, double *restrict j12, double *restrict j21, double *restrict j22, int *restrict status) {
    const double L = length;
#pragma omp simd
    for (long i = 0; i < n; ++i) {
        const double x_w = xw[i];
        const double y_w = yw[i];
        const double theta_w = thw[i];
        const double x_t = xt[i];
        const double y_t = yt[i];
        const double theta_t = tht[i];
        const double t0 = x_t - x_w;
        const double t1 = y_t - y_w;
        const double t2 = (1.0/sqrt((t0*t0) + (t1*t1)));
        const double t3 = tan(theta_w);
        const double t4 = -y_t + y_w;
        const double t5 = (t0*t3 + t4)/(t0 + t1*t3);
        const double t6 = tan(theta_t);
        const double t7 = (1.0/((t0 + t1*t6)));
        const double t8 = t0*t6 + t4;
        const double t9 = -t5 + t7*t8;
        const double t10 = (1.0/(t9));
        const double t11 = t7*t8;
        const double t12 = 2*t11;
        const double t13 = t12 + t5;
        const double t14 = t10*t13;
        const double t15 = L*t14;
        const double t16 = t15*t2;
        const double t17 = L*t10*t13 - L;
        const double t18 = -t12 + 2*t5;
        const double t19 = t17*t18;
        const double t20 = t14*t19;
        const double t21 = (1.0/3.0)*t2*t20;
        const double t22 = t0*t16 + t1*t21;
        const double t23 = -t0*t21 + t1*t16;
        const double t24 = (t22*t22) + (t23*t23);
        const double t25 = (1.0/(t24));
        const double t26 = -t23;
        const double t27 = (1.0/(L));
        const double t28 = t19*t27;
        const double t29 = -t22;
        const double t30 = (t18*t18);
        const double t31 = (t13*t13)/(t9*t9);
        const double t32 = (t17*t17)*t30;
        const double t33 = (1.0/(((4.0/9.0)*t14*t27*t32 + 2*t15 + (4.0/9.0)*t17*t30*t31)));
        const double t34 = (4.0/3.0)*t33;
        const double t35 = t29*t34;
        const double t36 = t14*t18;
        const double t37 = (L*L);
        const double t38 = (1.0/9.0)*t32;
        const double t39 = (1.0/((t31*t37 + t31*t38)));
        const double t40 = t15*t39;
        const double t41 = (2.0/3.0)*t20*t33*t39;
        const double t42 = t25*t26 + t29*t41 + t40*(-t28*t35 - t35*t36);
        const double t43 = 1/(sqrt(t24)*sqrt(1 + t38/t37));
        const double t44 = t23*t43;
        const double t45 = t22*t43;
        const double t46 = (1.0/3.0)*t28;
        const double t47 = L*(t44 + t45*t46);
        const double t48 = t26*t34;
        const double t49 = t22*t25 + t26*t41 + t40*(-t28*t48 - t36*t48);
        const double t50 = L*(-t44*t46 + t45);
        const double v_j11 = t42*t47 + 1;
        j11[i] = v_j11;
        const double v_j12 = t47*t49;
        j12[i] = v_j12;
        const double v_j21 = -t42*t50;
        j21[i] = v_j21;
        const double v_j22 = -t49*t50 + 1;
        j22[i] = v_j22;
        const double sd = t9, a = t15, s0 = t5, sL = t11;
        const double grow = 1.0 + s0*s0 + sL*sL;
        const double m_sd = 1e-12*grow, m_a = 1e-12*(L + fabs(a))*grow;
        int st = FLEXJAC_BATCH_FLEXION;
        st = (fj_finite(v_j11) & (fabs(v_j11) < 100000000.0) & fj_finite(v_j12) & (fabs(v_j12) < 100000000.0) & fj_finite(v_j21) & (fabs(v_j21) < 100000000.0) & fj_finite(v_j22) & (fabs(v_j22) < 100000000.0)) ? st : FLEXJAC_BATCH_NO_PORT_NONFINITE;
        st = (fj_finite(a) & fj_finite(m_a) & (a*fabs(sd) > m_a) & ((L - a)*fabs(sd) > m_a)) ? st : FLEXJAC_BATCH_NO_PORT_OUTSIDE;
        st = (fj_finite(sd) & fj_finite(m_sd) & (fabs(sd) > bending_tol + m_sd)) ? st : FLEXJAC_BATCH_NO_PORT_STRAIGHT;
        status[i] = st;
    }
}

/* the same, and the estimate (eqs. 8-14) per configuration */
void flexjac_batch_flexion_jacobian_info(long n, const double *restrict xw, const double *restrict yw, const double *restrict thw, const double *restrict xt, const double *restrict yt, const double *restrict tht,
    double length, double bending_tol, double *restrict j11, double *restrict j12, double *restrict j21, double *restrict j22, double *restrict port_arc_length, double *restrict port_force_over_ei, double *restrict port_deflection, double *restrict port_x, double *restrict port_y, double *restrict chord_angle, double *restrict slope_difference, int *restrict status) {
    const double L = length;
#pragma omp simd
    for (long i = 0; i < n; ++i) {
        const double x_w = xw[i];
        const double y_w = yw[i];
        const double theta_w = thw[i];
        const double x_t = xt[i];
        const double y_t = yt[i];
        const double theta_t = tht[i];
        const double t0 = x_t - x_w;
        const double t1 = y_t - y_w;
        const double t2 = (1.0/sqrt((t0*t0) + (t1*t1)));
        const double t3 = tan(theta_w);
        const double t4 = -y_t + y_w;
        const double t5 = (t0*t3 + t4)/(t0 + t1*t3);
        const double t6 = tan(theta_t);
        const double t7 = (1.0/((t0 + t1*t6)));
        const double t8 = t0*t6 + t4;
        const double t9 = -t5 + t7*t8;
        const double t10 = (1.0/(t9));
        const double t11 = t7*t8;
        const double t12 = 2*t11;
        const double t13 = t12 + t5;
        const double t14 = t10*t13;
        const double t15 = L*t14;
        const double t16 = t15*t2;
        const double t17 = -t12 + 2*t5;
        const double t18 = t14*t17;
        const double t19 = L*t10*t13 - L;
        const double t20 = (1.0/3.0)*t19;
        const double t21 = t18*t20;
        const double t22 = t2*t21;
        const double t23 = t0*t16 + t1*t22;
        const double t24 = -t0*t22 + t1*t16;
        const double t25 = (t23*t23) + (t24*t24);
        const double t26 = (1.0/(t25));
        const double t27 = -t24;
        const double t28 = -t23;
        const double t29 = (t17*t17);
        const double t30 = (t13*t13)/(t9*t9);
        const double t31 = (1.0/(L));
        const double t32 = (t19*t19)*t29;
        const double t33 = (1.0/(((4.0/9.0)*t14*t31*t32 + 2*t15 + (4.0/9.0)*t19*t29*t30)));
        const double t34 = (4.0/3.0)*t33;
        const double t35 = t28*t34;
        const double t36 = t17*t31;
        const double t37 = t19*t36;
        const double t38 = (L*L);
        const double t39 = (1.0/9.0)*t32;
        const double t40 = (1.0/((t30*t38 + t30*t39)));
        const double t41 = t15*t40;
        const double t42 = (2.0/3.0)*t18*t19*t33*t40;
        const double t43 = t26*t27 + t28*t42 + t41*(-t18*t35 - t35*t37);
        const double t44 = 1/(sqrt(t25)*sqrt(1 + t39/t38));
        const double t45 = t24*t44;
        const double t46 = t23*t44;
        const double t47 = t20*t36;
        const double t48 = L*(t45 + t46*t47);
        const double t49 = t27*t34;
        const double t50 = t23*t26 + t27*t42 + t41*(-t18*t49 - t37*t49);
        const double t51 = L*(-t45*t47 + t46);
        const double v_j11 = t43*t48 + 1;
        j11[i] = v_j11;
        const double v_j12 = t48*t50;
        j12[i] = v_j12;
        const double v_j21 = -t43*t51;
        j21[i] = v_j21;
        const double v_j22 = -t50*t51 + 1;
        j22[i] = v_j22;
        const double v_port_arc_length = t15;
        port_arc_length[i] = v_port_arc_length;
        const double v_port_force_over_ei = t36*t9/(t13*t19);
        port_force_over_ei[i] = v_port_force_over_ei;
        const double v_port_deflection = -t21;
        port_deflection[i] = v_port_deflection;
        const double v_port_x = t23 + x_w;
        port_x[i] = v_port_x;
        const double v_port_y = t24 + y_w;
        port_y[i] = v_port_y;
        const double v_chord_angle = atan2(t1, t0);
        chord_angle[i] = v_chord_angle;
        const double v_slope_difference = t9;
        slope_difference[i] = v_slope_difference;
        const double sd = t9, a = t15, s0 = t5, sL = t11;
        const double grow = 1.0 + s0*s0 + sL*sL;
        const double m_sd = 1e-12*grow, m_a = 1e-12*(L + fabs(a))*grow;
        int st = FLEXJAC_BATCH_FLEXION;
        st = (fj_finite(v_j11) & (fabs(v_j11) < 100000000.0) & fj_finite(v_j12) & (fabs(v_j12) < 100000000.0) & fj_finite(v_j21) & (fabs(v_j21) < 100000000.0) & fj_finite(v_j22) & (fabs(v_j22) < 100000000.0)) ? st : FLEXJAC_BATCH_NO_PORT_NONFINITE;
        st = (fj_finite(a) & fj_finite(m_a) & (a*fabs(sd) > m_a) & ((L - a)*fabs(sd) > m_a)) ? st : FLEXJAC_BATCH_NO_PORT_OUTSIDE;
        st = (fj_finite(sd) & fj_finite(m_sd) & (fabs(sd) > bending_tol + m_sd)) ? st : FLEXJAC_BATCH_NO_PORT_STRAIGHT;
        status[i] = st;
    }
}
