/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The 3-D pipeline as a vectorizable loop (derive/threed/simd3d.py); see flexjac_threed_batch.h.
 */
#include <math.h>
#include "flexjac_threed_batch.h"
#include "flexjac_threed_decide.h"

/* Without -fopenmp the loops are still correct, but glibc declares its vector math only with
 * __FAST_MATH__ and _OPENMP both defined, so they stay scalar. */
#if defined(_OPENMP) || defined(FLEXJAC_OPENMP_SIMD)
#define FLEXJAC_THREED_SIMD_LOOP _Pragma("omp simd")
#else
#define FLEXJAC_THREED_SIMD_LOOP
#endif
#ifdef __cplusplus
#define FLEXJAC_THREED_RESTRICT __restrict__
#else
#define FLEXJAC_THREED_RESTRICT restrict
#endif

void flexjac_threed_batch(long n, const double *FLEXJAC_THREED_RESTRICT wrist, const double *FLEXJAC_THREED_RESTRICT tip,
              double length, const double *FLEXJAC_THREED_RESTRICT sign_hint, double bending_tol, double *FLEXJAC_THREED_RESTRICT out,
              int *FLEXJAC_THREED_RESTRICT codes) {
    const double L = length, h_x = sign_hint[0], h_y = sign_hint[1], h_z = sign_hint[2];
    long i;
FLEXJAC_THREED_SIMD_LOOP
    for (i = 0; i < n; ++i) {
        const double x_w = wrist[0 * n + i];
        const double y_w = wrist[1 * n + i];
        const double z_w = wrist[2 * n + i];
        const double qx_w = wrist[3 * n + i];
        const double qy_w = wrist[4 * n + i];
        const double qz_w = wrist[5 * n + i];
        const double qw_w = wrist[6 * n + i];
        const double x_t = tip[0 * n + i];
        const double y_t = tip[1 * n + i];
        const double z_t = tip[2 * n + i];
        const double qx_t = tip[3 * n + i];
        const double qy_t = tip[4 * n + i];
        const double qz_t = tip[5 * n + i];
        const double qw_t = tip[6 * n + i];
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
        const double twist_s = -qw_t*qz_w + qw_w*qz_t + qx_t*qy_w - qx_w*qy_t;
        const double twist_c = qw_t*qw_w + qx_t*qx_w + qy_t*qy_w + qz_t*qz_w;
        const double twist_v = 2.0 * atan(twist_s / twist_c);
        const double chord_x = (x_t - x_w);
        const double chord_y = (y_t - y_w);
        const double chord_z = (z_t - z_w);
        const double pl_c2 = (chord_x*chord_x) + (chord_y*chord_y) + (chord_z*chord_z);
        const double pl_ic2 = (1.0/(pl_c2));
        const double pl_a00 = (1.0/3.0)*(chord_x*chord_x)*pl_ic2 + (1.0/3.0)*(tt_x*tt_x) + (1.0/3.0)*(tw_x*tw_x);
        const double pl_a01 = (1.0/3.0)*chord_x*chord_y*pl_ic2 + (1.0/3.0)*tt_x*tt_y + (1.0/3.0)*tw_x*tw_y;
        const double pl_a02 = (1.0/3.0)*chord_x*chord_z*pl_ic2 + (1.0/3.0)*tt_x*tt_z + (1.0/3.0)*tw_x*tw_z;
        const double pl_a11 = (1.0/3.0)*(chord_y*chord_y)*pl_ic2 + (1.0/3.0)*(tt_y*tt_y) + (1.0/3.0)*(tw_y*tw_y);
        const double pl_a12 = (1.0/3.0)*chord_y*chord_z*pl_ic2 + (1.0/3.0)*tt_y*tt_z + (1.0/3.0)*tw_y*tw_z;
        const double pl_a22 = (1.0/3.0)*(chord_z*chord_z)*pl_ic2 + (1.0/3.0)*(tt_z*tt_z) + (1.0/3.0)*(tw_z*tw_z);
        const double pl_P0_00 = (pl_a00*pl_a00) + (pl_a01*pl_a01) + (pl_a02*pl_a02);
        const double pl_P0_01 = pl_a00*pl_a01 + pl_a01*pl_a11 + pl_a02*pl_a12;
        const double pl_P0_02 = pl_a00*pl_a02 + pl_a01*pl_a12 + pl_a02*pl_a22;
        const double pl_P0_11 = (pl_a01*pl_a01) + (pl_a11*pl_a11) + (pl_a12*pl_a12);
        const double pl_P0_12 = pl_a01*pl_a02 + pl_a11*pl_a12 + pl_a12*pl_a22;
        const double pl_P0_22 = (pl_a02*pl_a02) + (pl_a12*pl_a12) + (pl_a22*pl_a22);
        const double pl_P1_00 = (pl_P0_00*pl_P0_00) + (pl_P0_01*pl_P0_01) + (pl_P0_02*pl_P0_02);
        const double pl_P1_01 = pl_P0_00*pl_P0_01 + pl_P0_01*pl_P0_11 + pl_P0_02*pl_P0_12;
        const double pl_P1_02 = pl_P0_00*pl_P0_02 + pl_P0_01*pl_P0_12 + pl_P0_02*pl_P0_22;
        const double pl_P1_11 = (pl_P0_01*pl_P0_01) + (pl_P0_11*pl_P0_11) + (pl_P0_12*pl_P0_12);
        const double pl_P1_12 = pl_P0_01*pl_P0_02 + pl_P0_11*pl_P0_12 + pl_P0_12*pl_P0_22;
        const double pl_P1_22 = (pl_P0_02*pl_P0_02) + (pl_P0_12*pl_P0_12) + (pl_P0_22*pl_P0_22);
        const double pl_P2_00 = (pl_P1_00*pl_P1_00) + (pl_P1_01*pl_P1_01) + (pl_P1_02*pl_P1_02);
        const double pl_P2_01 = pl_P1_00*pl_P1_01 + pl_P1_01*pl_P1_11 + pl_P1_02*pl_P1_12;
        const double pl_P2_02 = pl_P1_00*pl_P1_02 + pl_P1_01*pl_P1_12 + pl_P1_02*pl_P1_22;
        const double pl_P2_11 = (pl_P1_01*pl_P1_01) + (pl_P1_11*pl_P1_11) + (pl_P1_12*pl_P1_12);
        const double pl_P2_12 = pl_P1_01*pl_P1_02 + pl_P1_11*pl_P1_12 + pl_P1_12*pl_P1_22;
        const double pl_P2_22 = (pl_P1_02*pl_P1_02) + (pl_P1_12*pl_P1_12) + (pl_P1_22*pl_P1_22);
        const double pl_P3_00 = (pl_P2_00*pl_P2_00) + (pl_P2_01*pl_P2_01) + (pl_P2_02*pl_P2_02);
        const double pl_P3_01 = pl_P2_00*pl_P2_01 + pl_P2_01*pl_P2_11 + pl_P2_02*pl_P2_12;
        const double pl_P3_02 = pl_P2_00*pl_P2_02 + pl_P2_01*pl_P2_12 + pl_P2_02*pl_P2_22;
        const double pl_P3_11 = (pl_P2_01*pl_P2_01) + (pl_P2_11*pl_P2_11) + (pl_P2_12*pl_P2_12);
        const double pl_P3_12 = pl_P2_01*pl_P2_02 + pl_P2_11*pl_P2_12 + pl_P2_12*pl_P2_22;
        const double pl_P3_22 = (pl_P2_02*pl_P2_02) + (pl_P2_12*pl_P2_12) + (pl_P2_22*pl_P2_22);
        const double pl_P4_00 = (pl_P3_00*pl_P3_00) + (pl_P3_01*pl_P3_01) + (pl_P3_02*pl_P3_02);
        const double pl_P4_01 = pl_P3_00*pl_P3_01 + pl_P3_01*pl_P3_11 + pl_P3_02*pl_P3_12;
        const double pl_P4_02 = pl_P3_00*pl_P3_02 + pl_P3_01*pl_P3_12 + pl_P3_02*pl_P3_22;
        const double pl_P4_11 = (pl_P3_01*pl_P3_01) + (pl_P3_11*pl_P3_11) + (pl_P3_12*pl_P3_12);
        const double pl_P4_12 = pl_P3_01*pl_P3_02 + pl_P3_11*pl_P3_12 + pl_P3_12*pl_P3_22;
        const double pl_P4_22 = (pl_P3_02*pl_P3_02) + (pl_P3_12*pl_P3_12) + (pl_P3_22*pl_P3_22);
        const double pl_v0 = chord_x*pl_P4_00 + chord_y*pl_P4_01 + chord_z*pl_P4_02;
        const double pl_v1 = chord_x*pl_P4_01 + chord_y*pl_P4_11 + chord_z*pl_P4_12;
        const double pl_v2 = chord_x*pl_P4_02 + chord_y*pl_P4_12 + chord_z*pl_P4_22;
        const double pl_nu2 = (pl_v0*pl_v0) + (pl_v1*pl_v1) + (pl_v2*pl_v2);
        const double pl_nu = sqrt(pl_nu2);
        const double pl_u0 = h_y*pl_v2 - h_z*pl_v1;
        const double pl_u1 = -h_x*pl_v2 + h_z*pl_v0;
        const double pl_u2 = h_x*pl_v1 - h_y*pl_v0;
        const double pl_w0 = -pl_u1*pl_v2 + pl_u2*pl_v1;
        const double pl_w1 = pl_u0*pl_v2 - pl_u2*pl_v0;
        const double pl_w2 = -pl_u0*pl_v1 + pl_u1*pl_v0;
        const double pl_K = sqrt((pl_w0*pl_w0) + (pl_w1*pl_w1) + (pl_w2*pl_w2));
        const double pl_pu0 = chord_x*pl_u0 + chord_y*pl_u1 + chord_z*pl_u2;
        const double pl_pu1 = pl_u0*tw_x + pl_u1*tw_y + pl_u2*tw_z;
        const double pl_pu2 = pl_u0*tt_x + pl_u1*tt_y + pl_u2*tt_z;
        const double pl_pw0 = chord_x*pl_w0 + chord_y*pl_w1 + chord_z*pl_w2;
        const double pl_pw1 = pl_w0*tw_x + pl_w1*tw_y + pl_w2*tw_z;
        const double pl_pw2 = pl_w0*tt_x + pl_w1*tt_y + pl_w2*tt_z;
        const double pl_A11 = pl_c2*((pl_pu1*pl_pu1) + (pl_pu2*pl_pu2)) + (pl_pu0*pl_pu0);
        const double pl_A22 = pl_c2*((pl_pw1*pl_pw1) + (pl_pw2*pl_pw2)) + (pl_pw0*pl_pw0);
        const double pl_A12 = pl_c2*(pl_pu1*pl_pw1 + pl_pu2*pl_pw2) + pl_pu0*pl_pw0;
        const double pl_M11 = pl_A11*pl_nu2;
        const double pl_X = -pl_A22 + pl_M11;
        const double pl_Y = 2*pl_A12*pl_nu;
        const double pl_r = sqrt(4*(pl_A12*pl_A12)*pl_nu2 + (pl_X*pl_X));
        const double pl_g = sqrt(2)*sqrt(pl_r*(pl_r + fabs(pl_X)));
        const double pl_lam2 = (1.0/2.0)*pl_A22 + (1.0/2.0)*pl_M11 + (1.0/2.0)*pl_r;
        const double pl_r_s = ((pl_r > 0) ? (
   pl_r
)
: (
   1
));
        const double pl_g_s = ((pl_r > 0) ? (
   pl_g
)
: (
   1
));
        const double pl_lam2_s = ((pl_r > 0) ? (
   pl_lam2
)
: (
   1
));
        const double pl_KR = pl_K*pl_r_s;
        const double pl_GL = pl_g_s*pl_lam2_s;
        const double pl_prod = pl_GL*pl_KR;
        const double pl_q0 = (1.0/(pl_prod));
        const double pl_iKR = pl_GL*pl_q0;
        const double pl_iGL = pl_KR*pl_q0;
        const double pl_inv_K = pl_iKR*pl_r_s;
        const double pl_inv_r = pl_K*pl_iKR;
        const double pl_inv_g = pl_iGL*pl_lam2_s;
        const double pl_inv_lam2 = pl_g_s*pl_iGL;
        const double pl_big = (1.0/2.0)*pl_g*pl_inv_r;
        const double pl_small = pl_Y*pl_inv_g;
        const double pl_cth = ((pl_r > 0) ? (
   ((pl_X >= 0) ? (
      pl_big
   )
   : (
      fabs(pl_small)
   ))
)
: (
   1
));
        const double pl_sth = ((pl_r > 0) ? (
   ((pl_X >= 0) ? (
      pl_small
   )
   : (
      pl_big*((pl_Y < 0) ? (
         -1
      )
      : (
         1
      ))
   ))
)
: (
   0
));
        const double pl_scale = pl_ic2*(pl_inv_K*pl_inv_K);
        const double pl_b0 = pl_inv_K*(pl_cth*pl_w0 - pl_nu*pl_sth*pl_u0);
        const double pl_b1 = pl_inv_K*(pl_cth*pl_w1 - pl_nu*pl_sth*pl_u1);
        const double pl_b2 = pl_inv_K*(pl_cth*pl_w2 - pl_nu*pl_sth*pl_u2);
        const double pl_lam1_v = pl_inv_lam2*pl_nu2*pl_scale*(pl_A11*pl_A22 - (pl_A12*pl_A12));
        const double pl_lam2_v = pl_lam2*pl_scale;
        const double pl_inv_rho = sqrt(pl_ic2);
        const double pl_chat0 = chord_x*pl_inv_rho;
        const double pl_chat1 = chord_y*pl_inv_rho;
        const double pl_chat2 = chord_z*pl_inv_rho;
        const double pl_hint_off = sqrt(1/(pl_nu2*((h_x*h_x) + (h_y*h_y) + (h_z*h_z))))*sqrt((pl_u0*pl_u0) + (pl_u1*pl_u1) + (pl_u2*pl_u2));
        const double lam1_v = pl_lam1_v;
        const double lam2_v = pl_lam2_v;
        const double b_x = pl_b0;
        const double b_y = pl_b1;
        const double b_z = pl_b2;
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
        const double est_iU2 = est_Q1*est_iC;
        const double est_sd = est_Delta*est_iP;
        const double a_v = L*est_U1*est_iD;
        const double c_v = -2*(est_Delta*est_Delta*est_Delta)*est_iP*est_iU1*est_iU2/(L*L);
        const double y_v = (2.0/3.0)*L*est_U1*est_U2*est_iD*est_iP;
        const double inv_a_L = est_Delta*est_iU1;
        const double e_x = est_inv_p*est_p0;
        const double e_y = est_inv_p*est_p1;
        const double e_z = est_inv_p*est_p2;
        const double n_x = est_inv_p*est_m0;
        const double n_y = est_inv_p*est_m1;
        const double n_z = est_inv_p*est_m2;
        const double port_x = a_v*e_x + n_x*y_v + x_w;
        const double port_y = a_v*e_y + n_y*y_v + y_w;
        const double port_z = a_v*e_z + n_z*y_v + z_w;
        const double j_common = est_Delta*est_P*est_iQ1*est_iQ2*est_iU1;
        const double j_ce = 6*j_common*(3*(est_P*est_P)*est_W5 + est_Q2*est_U2);
        const double j_cn = 3*est_P*j_common*(-3*est_Q2 + 4*est_U2*est_W5);
        const double s6_0 = j_ce*n_x;
        const double s6_1 = (b_x*b_x);
        const double s6_2 = j_cn*n_x;
        const double s6_3 = b_x*inv_a_L;
        const double s6_4 = -b_y*s6_3 + n_y*s6_2;
        const double s6_5 = -b_z*s6_3 + n_z*s6_2;
        const double s6_6 = j_ce*n_y;
        const double s6_7 = (b_y*b_y);
        const double s6_8 = b_y*b_z;
        const double s6_9 = -inv_a_L*s6_8 + j_cn*n_y*n_z;
        const double s6_10 = j_ce*n_z;
        const double s6_11 = (b_z*b_z);
        const double s6_12 = port_x - x_w;
        const double s6_13 = L - a_v;
        const double s6_14 = L - 2*a_v;
        const double s6_15 = (1.0/(L));
        const double s6_16 = 2*s6_15;
        const double s6_17 = c_v*y_v;
        const double s6_18 = (1.0/((-s6_13*s6_14*s6_16*s6_17 + 3)));
        const double s6_19 = 6*a_v;
        const double s6_20 = (s6_13*s6_13);
        const double s6_21 = L*(2 + s6_20/(L*L));
        const double s6_22 = (1.0/(a_v));
        const double s6_23 = 3*a_v;
        const double s6_24 = -3*L + s6_21 + s6_23;
        const double s6_25 = 18*c_v*s6_22/((c_v*c_v)*s6_20*(s6_24*s6_24) + 36);
        const double s6_26 = s6_25*(6*L - s6_16*s6_20 - s6_19 - s6_21);
        const double s6_27 = s6_18*s6_26;
        const double s6_28 = -n_x*s6_22;
        const double s6_29 = (a_v*a_v);
        const double s6_30 = (1.0/((s6_29 + (y_v*y_v))));
        const double s6_31 = -s6_13;
        const double s6_32 = s6_16*s6_31;
        const double s6_33 = -s6_14*s6_32;
        const double s6_34 = 3*y_v;
        const double s6_35 = c_v*s6_29;
        const double s6_36 = s6_22*(s6_33*s6_35 + s6_34);
        const double s6_37 = s6_36/(-s6_17*s6_33 + 3);
        const double s6_38 = port_z - z_w;
        const double s6_39 = b_y*s6_38;
        const double s6_40 = port_y - y_w;
        const double s6_41 = b_z*s6_40;
        const double s6_42 = s6_39 - s6_41;
        const double s6_43 = s6_30*(s6_12*s6_37 + s6_42);
        const double s6_44 = s6_28 + s6_43;
        const double s6_45 = b_x*s6_40;
        const double s6_46 = b_y*n_x*s6_22;
        const double s6_47 = s6_18*s6_40;
        const double s6_48 = b_z*s6_12;
        const double s6_49 = -b_x*s6_38 + s6_48;
        const double s6_50 = s6_30*(-s6_36*s6_47 - s6_49);
        const double s6_51 = b_x*s6_50 + s6_46;
        const double s6_52 = b_x*s6_38;
        const double s6_53 = -b_z*n_x*s6_22;
        const double s6_54 = b_y*s6_12;
        const double s6_55 = s6_45 - s6_54;
        const double s6_56 = s6_30*(s6_37*s6_38 + s6_55);
        const double s6_57 = b_x*s6_56 + s6_53;
        const double s6_58 = -b_x*n_y*s6_22;
        const double s6_59 = b_y*s6_43 + s6_58;
        const double s6_60 = n_y*s6_22;
        const double s6_61 = s6_50 + s6_60;
        const double s6_62 = -b_z*n_y*s6_22;
        const double s6_63 = b_y*s6_56 + s6_62;
        const double s6_64 = -b_x*n_z*s6_22;
        const double s6_65 = b_z*s6_43 + s6_64;
        const double s6_66 = b_y*n_z*s6_22;
        const double s6_67 = b_z*s6_50 + s6_66;
        const double s6_68 = -n_z*s6_22;
        const double s6_69 = s6_56 + s6_68;
        const double s6_70 = s6_15*s6_17;
        const double s6_71 = L - s6_23;
        const double s6_72 = -s6_31*s6_71;
        const double s6_73 = s6_22*(s6_15*s6_35*s6_72 + s6_34);
        const double s6_74 = s6_73/(-s6_70*s6_72 + 3);
        const double s6_75 = s6_30*(s6_12*s6_74 + s6_42);
        const double s6_76 = b_x*s6_22;
        const double s6_77 = b_y*s6_76;
        const double s6_78 = (1.0/((-s6_13*s6_70*s6_71 + 3)));
        const double s6_79 = s6_40*s6_78;
        const double s6_80 = s6_30*(-s6_49 - s6_73*s6_79);
        const double s6_81 = b_z*s6_76;
        const double s6_82 = s6_30*(s6_38*s6_74 + s6_55);
        const double s6_83 = s6_22*s6_8;
        const double s6_84 = s6_25*(6*L - s6_13*s6_22*s6_24 + s6_13*s6_32 - s6_19 - s6_21);
        const double s6_85 = s6_78*s6_84;
        const double o_0 = e_x*s6_0 - inv_a_L*s6_1 + j_cn*(n_x*n_x) + 1;
        const double o_1 = e_y*s6_0 + s6_4;
        const double o_2 = e_z*s6_0 + s6_5;
        const double o_3 = e_x*s6_6 + s6_4;
        const double o_4 = e_y*s6_6 - inv_a_L*s6_7 + j_cn*(n_y*n_y) + 1;
        const double o_5 = e_z*s6_6 + s6_9;
        const double o_6 = e_x*s6_10 + s6_5;
        const double o_7 = e_y*s6_10 + s6_9;
        const double o_8 = e_z*s6_10 - inv_a_L*s6_11 + j_cn*(n_z*n_z) + 1;
        const double o_9 = b_x*(-s6_12*s6_27 - s6_44);
        const double o_10 = -s6_27*s6_45 + s6_51;
        const double o_11 = -s6_27*s6_52 - s6_57;
        const double o_12 = -s6_27*s6_54 - s6_59;
        const double o_13 = b_y*(-s6_26*s6_47 + s6_61);
        const double o_14 = -s6_27*s6_39 - s6_63;
        const double o_15 = -s6_27*s6_48 - s6_65;
        const double o_16 = -s6_27*s6_41 + s6_67;
        const double o_17 = b_z*(-s6_27*s6_38 - s6_69);
        const double o_18 = -b_x*s6_44;
        const double o_19 = s6_51;
        const double o_20 = -s6_57;
        const double o_21 = -s6_59;
        const double o_22 = b_y*s6_61;
        const double o_23 = -s6_63;
        const double o_24 = -s6_65;
        const double o_25 = s6_67;
        const double o_26 = -b_z*s6_69;
        const double o_27 = -L*(n_x*s6_75 + s6_1*s6_22) + 1;
        const double o_28 = L*(n_x*s6_80 - s6_77);
        const double o_29 = -L*(n_x*s6_82 + s6_81);
        const double o_30 = -L*(n_y*s6_75 + s6_77);
        const double o_31 = L*(n_y*s6_80 - s6_22*s6_7) + 1;
        const double o_32 = -L*(n_y*s6_82 + s6_83);
        const double o_33 = -L*(n_z*s6_75 + s6_81);
        const double o_34 = L*(n_z*s6_80 - s6_83);
        const double o_35 = -L*(n_z*s6_82 + s6_11*s6_22) + 1;
        const double o_36 = b_x*(-s6_12*s6_85 - s6_28 - s6_75);
        const double o_37 = b_x*s6_80 - s6_45*s6_85 + s6_46;
        const double o_38 = -b_x*s6_82 - s6_52*s6_85 - s6_53;
        const double o_39 = -b_y*s6_75 - s6_54*s6_85 - s6_58;
        const double o_40 = b_y*(s6_60 - s6_79*s6_84 + s6_80);
        const double o_41 = -b_y*s6_82 - s6_39*s6_85 - s6_62;
        const double o_42 = -b_z*s6_75 - s6_48*s6_85 - s6_64;
        const double o_43 = b_z*s6_80 - s6_41*s6_85 + s6_66;
        const double o_44 = b_z*(-s6_38*s6_85 - s6_68 - s6_82);
        const double o_45 = a_v;
        const double o_46 = c_v;
        const double o_47 = port_x;
        const double o_48 = port_y;
        const double o_49 = port_z;
        const double o_50 = b_x;
        const double o_51 = b_y;
        const double o_52 = b_z;
        const double o_53 = e_x;
        const double o_54 = e_y;
        const double o_55 = e_z;
        const double o_56 = n_x;
        const double o_57 = n_y;
        const double o_58 = n_z;
        const double o_59 = lam1_v;
        const double o_60 = lam2_v;
        const double o_61 = twist_v;
        const double o_62 = est_sd;
        const double o_63 = y_v;
        const double o_64 = pl_chat0*tw_x + pl_chat1*tw_y + pl_chat2*tw_z;
        const double o_65 = pl_chat0*tt_x + pl_chat1*tt_y + pl_chat2*tt_z;
        const double o_66 = pl_hint_off;
        out[0 * n + i] = o_0;
        out[1 * n + i] = o_1;
        out[2 * n + i] = o_2;
        out[3 * n + i] = o_3;
        out[4 * n + i] = o_4;
        out[5 * n + i] = o_5;
        out[6 * n + i] = o_6;
        out[7 * n + i] = o_7;
        out[8 * n + i] = o_8;
        out[9 * n + i] = o_9;
        out[10 * n + i] = o_10;
        out[11 * n + i] = o_11;
        out[12 * n + i] = o_12;
        out[13 * n + i] = o_13;
        out[14 * n + i] = o_14;
        out[15 * n + i] = o_15;
        out[16 * n + i] = o_16;
        out[17 * n + i] = o_17;
        out[18 * n + i] = o_18;
        out[19 * n + i] = o_19;
        out[20 * n + i] = o_20;
        out[21 * n + i] = o_21;
        out[22 * n + i] = o_22;
        out[23 * n + i] = o_23;
        out[24 * n + i] = o_24;
        out[25 * n + i] = o_25;
        out[26 * n + i] = o_26;
        out[27 * n + i] = o_27;
        out[28 * n + i] = o_28;
        out[29 * n + i] = o_29;
        out[30 * n + i] = o_30;
        out[31 * n + i] = o_31;
        out[32 * n + i] = o_32;
        out[33 * n + i] = o_33;
        out[34 * n + i] = o_34;
        out[35 * n + i] = o_35;
        out[36 * n + i] = o_36;
        out[37 * n + i] = o_37;
        out[38 * n + i] = o_38;
        out[39 * n + i] = o_39;
        out[40 * n + i] = o_40;
        out[41 * n + i] = o_41;
        out[42 * n + i] = o_42;
        out[43 * n + i] = o_43;
        out[44 * n + i] = o_44;
        out[45 * n + i] = o_45;
        out[46 * n + i] = o_46;
        out[47 * n + i] = o_47;
        out[48 * n + i] = o_48;
        out[49 * n + i] = o_49;
        out[50 * n + i] = o_50;
        out[51 * n + i] = o_51;
        out[52 * n + i] = o_52;
        out[53 * n + i] = o_53;
        out[54 * n + i] = o_54;
        out[55 * n + i] = o_55;
        out[56 * n + i] = o_56;
        out[57 * n + i] = o_57;
        out[58 * n + i] = o_58;
        out[59 * n + i] = o_59;
        out[60 * n + i] = o_60;
        out[61 * n + i] = o_61;
        out[62 * n + i] = o_62;
        out[63 * n + i] = o_63;
        out[64 * n + i] = o_64;
        out[65 * n + i] = o_65;
        out[66 * n + i] = o_66;
        {
            /* certainly the flexion path: every test passes with a margin, else recheck */
            const double j_abs = fabs(o_0) + fabs(o_1) + fabs(o_2) + fabs(o_3) + fabs(o_4) + fabs(o_5) + fabs(o_6) + fabs(o_7) + fabs(o_8);
            /* |q|^2 exactly 1 to rounding; other accepted norms take the checked entry
             * point, which divides the quaternion by its norm */
            const int ok = (fabs(nw - 1.0) < FLEXJAC_THREED_QUATERNION_EXACT_TOL)
                & (fabs(nt - 1.0) < FLEXJAC_THREED_QUATERNION_EXACT_TOL)
                & (chord2 > 1e-12 * L * L)
                & (o_66 > 2.0 * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN)
                & (o_64 > 1e-09) & (o_65 > 1e-09)
                & (o_59 < FLEXJAC_THREED_PLANE_RESIDUAL_MAX * (1.0 - 1e-09))
                /* the plane's shared denominators far from overflow and the subnormals */
                & (fabs(pl_prod) > 1e-150) & (fabs(pl_prod) < 1e150)
                /* the estimate's shared denominators far from overflow and the subnormals */
                & (fabs(est_prod) > 1e-150) & (fabs(est_prod) < 1e150)
                & (fabs(o_62) > bending_tol * (1.0 + 1e-09) + 1e-12)
                & (o_45 > 1e-09 * L) & (o_45 < L * (1.0 - 1e-09))
                /* sum |J_ij| < J_LIMIT: every entry below it */
                & (j_abs < 100000000.0)
                & flexjac_threed_is_finite(j_abs) & flexjac_threed_is_finite(o_9) & flexjac_threed_is_finite(o_10) & flexjac_threed_is_finite(o_11) & flexjac_threed_is_finite(o_12) & flexjac_threed_is_finite(o_13) & flexjac_threed_is_finite(o_14) & flexjac_threed_is_finite(o_15) & flexjac_threed_is_finite(o_16) & flexjac_threed_is_finite(o_17) & flexjac_threed_is_finite(o_18) & flexjac_threed_is_finite(o_19) & flexjac_threed_is_finite(o_20) & flexjac_threed_is_finite(o_21) & flexjac_threed_is_finite(o_22) & flexjac_threed_is_finite(o_23) & flexjac_threed_is_finite(o_24) & flexjac_threed_is_finite(o_25) & flexjac_threed_is_finite(o_26) & flexjac_threed_is_finite(o_27) & flexjac_threed_is_finite(o_28) & flexjac_threed_is_finite(o_29) & flexjac_threed_is_finite(o_30) & flexjac_threed_is_finite(o_31) & flexjac_threed_is_finite(o_32) & flexjac_threed_is_finite(o_33) & flexjac_threed_is_finite(o_34) & flexjac_threed_is_finite(o_35) & flexjac_threed_is_finite(o_36) & flexjac_threed_is_finite(o_37) & flexjac_threed_is_finite(o_38) & flexjac_threed_is_finite(o_39) & flexjac_threed_is_finite(o_40) & flexjac_threed_is_finite(o_41) & flexjac_threed_is_finite(o_42) & flexjac_threed_is_finite(o_43) & flexjac_threed_is_finite(o_44) & flexjac_threed_is_finite(o_45) & flexjac_threed_is_finite(o_46) & flexjac_threed_is_finite(o_47) & flexjac_threed_is_finite(o_48) & flexjac_threed_is_finite(o_49) & flexjac_threed_is_finite(o_50) & flexjac_threed_is_finite(o_51) & flexjac_threed_is_finite(o_52) & flexjac_threed_is_finite(o_53) & flexjac_threed_is_finite(o_54) & flexjac_threed_is_finite(o_55) & flexjac_threed_is_finite(o_56) & flexjac_threed_is_finite(o_57) & flexjac_threed_is_finite(o_58) & flexjac_threed_is_finite(o_59) & flexjac_threed_is_finite(o_60) & flexjac_threed_is_finite(o_61) & flexjac_threed_is_finite(o_62) & flexjac_threed_is_finite(o_63) & flexjac_threed_is_finite(o_64) & flexjac_threed_is_finite(o_65) & flexjac_threed_is_finite(o_66);
            codes[i] = ok ? 0 : FLEXJAC_THREED_BATCH_RECHECK;
        }
    }
}

#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("schedule-insns", "sched-pressure")))
#endif
void flexjac_threed_batch_j(long n, const double *FLEXJAC_THREED_RESTRICT wrist, const double *FLEXJAC_THREED_RESTRICT tip,
              double length, const double *FLEXJAC_THREED_RESTRICT sign_hint, double bending_tol, double *FLEXJAC_THREED_RESTRICT out,
              int *FLEXJAC_THREED_RESTRICT codes) {
    const double L = length, h_x = sign_hint[0], h_y = sign_hint[1], h_z = sign_hint[2];
    long i;
FLEXJAC_THREED_SIMD_LOOP
    for (i = 0; i < n; ++i) {
        const double x_w = wrist[0 * n + i];
        const double y_w = wrist[1 * n + i];
        const double z_w = wrist[2 * n + i];
        const double qx_w = wrist[3 * n + i];
        const double qy_w = wrist[4 * n + i];
        const double qz_w = wrist[5 * n + i];
        const double qw_w = wrist[6 * n + i];
        const double x_t = tip[0 * n + i];
        const double y_t = tip[1 * n + i];
        const double z_t = tip[2 * n + i];
        const double qx_t = tip[3 * n + i];
        const double qy_t = tip[4 * n + i];
        const double qz_t = tip[5 * n + i];
        const double qw_t = tip[6 * n + i];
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
        out[0 * n + i] = o_0;
        out[1 * n + i] = o_1;
        out[2 * n + i] = o_2;
        out[3 * n + i] = o_3;
        out[4 * n + i] = o_4;
        out[5 * n + i] = o_5;
        out[6 * n + i] = o_6;
        out[7 * n + i] = o_7;
        out[8 * n + i] = o_8;
        {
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
            codes[i] = ok ? 0 : FLEXJAC_THREED_BATCH_RECHECK;
        }
    }
}
