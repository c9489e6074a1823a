/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The 3-D pipeline as a vectorizable loop (derive/threed/simd3d.py); see flexjac_threed_batch.h.
 */
#include <math.h>
#include "flexjac_threed_batch.h"
#include "flexjac_threed_decide.h"

void flexjac_threed_batch(long n, const double *restrict wrist, const double *restrict tip, double length,
              const double *restrict sign_hint, double bending_tol, double *restrict out,
              int *restrict codes) {
    const double L = length, h_x = sign_hint[0], h_y = sign_hint[1], h_z = sign_hint[2];
    long i;
#pragma omp simd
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
        const double s1_0 = qw_w*qy_w;
        const double s1_1 = qx_w*qz_w;
        const double s1_2 = s1_0 + s1_1;
        const double s1_3 = qw_w*qx_w - qy_w*qz_w;
        const double s1_4 = -s1_3;
        const double s1_5 = 2*(qy_w*qy_w) - 1;
        const double s1_6 = 2*(qx_w*qx_w) + s1_5;
        const double s1_7 = -s1_6;
        const double s1_8 = qw_t*qy_t;
        const double s1_9 = qx_t*qz_t;
        const double s1_10 = s1_8 + s1_9;
        const double s1_11 = qw_t*qx_t - qy_t*qz_t;
        const double s1_12 = -s1_11;
        const double s1_13 = 2*(qy_t*qy_t) - 1;
        const double s1_14 = 2*(qx_t*qx_t) + s1_13;
        const double s1_15 = -s1_14;
        const double s1_16 = x_t - x_w;
        const double s1_17 = (s1_16*s1_16);
        const double s1_18 = y_t - y_w;
        const double s1_19 = (s1_18*s1_18);
        const double s1_20 = z_t - z_w;
        const double s1_21 = (s1_20*s1_20);
        const double s1_22 = s1_17 + s1_19 + s1_21;
        const double s1_23 = pow(s1_22, -1.0/2.0);
        const double s1_24 = (1.0/s1_22);
        const double s1_25 = 4*s1_10;
        const double s1_26 = 4*s1_3;
        const double s1_27 = 2*s1_14;
        const double s1_28 = 2*s1_6;
        const double s1_29 = s1_8 - s1_9;
        const double s1_30 = -qx_w*qz_w + s1_0;
        const double s1_31 = s1_12*s1_7 - s1_15*s1_4;
        const double s1_32 = s1_30*s1_31;
        const double s1_33 = 2*(qz_w*qz_w) + s1_5;
        const double s1_34 = -s1_10*s1_3 + s1_11*s1_2;
        const double s1_35 = -s1_34;
        const double s1_36 = s1_33*s1_35;
        const double s1_37 = qw_w*qz_w + qx_w*qy_w;
        const double s1_38 = 2*s1_37;
        const double s1_39 = s1_10*s1_6 - s1_14*s1_2;
        const double s1_40 = -s1_39;
        const double s1_41 = s1_30*s1_40;
        const double s1_42 = s1_35*s1_38 + s1_41;
        const double s1_43 = 4*s1_42;
        const double s1_44 = s1_31*s1_38;
        const double s1_45 = -s1_33*s1_40 + s1_44;
        const double s1_46 = s1_2*s1_25 + 1;
        const double s1_47 = (1.0/(s1_11*s1_26 + s1_14*s1_6 + s1_46));
        const double s1_48 = 2*s1_47;
        const double s1_49 = -2*s1_32 - 2*s1_36 + s1_37 + s1_48*(-s1_31*s1_45 - s1_35*s1_43);
        const double s1_50 = qw_t*qz_t + qx_t*qy_t;
        const double s1_51 = -s1_33;
        const double s1_52 = -s1_10*s1_4 + s1_12*s1_2;
        const double s1_53 = -s1_30;
        const double s1_54 = -s1_31;
        const double s1_55 = -s1_51*s1_52 + s1_53*s1_54;
        const double s1_56 = 4*s1_47;
        const double s1_57 = -s1_0 + s1_1 + s1_33*s1_40 - s1_44 + s1_56*(s1_31*s1_55 + s1_40*s1_42);
        const double s1_58 = s1_10*s1_7 - s1_15*s1_2;
        const double s1_59 = -4*s1_52*s1_55 - s1_58*(s1_38*s1_54 - s1_51*s1_58);
        const double s1_60 = 8*s1_37;
        const double s1_61 = s1_33 + s1_52*s1_60 - 4*s1_53*s1_58 + 4*s1_59/(4*s1_12*s1_4 + s1_15*s1_7 + s1_46);
        const double s1_62 = 2*(qz_t*qz_t) + s1_13;
        const double s1_63 = s1_11*s1_6 - s1_14*s1_3;
        const double tw_x = 2*s1_2;
        const double tw_y = 2*s1_4;
        const double tw_z = s1_7;
        const double tt_x = 2*s1_10;
        const double tt_y = 2*s1_12;
        const double tt_z = s1_15;
        const double chat_x = s1_16*s1_23;
        const double chat_y = s1_18*s1_23;
        const double chat_z = s1_20*s1_23;
        const double S_00 = 4*(s1_10*s1_10) + s1_17*s1_24 + 4*(s1_2*s1_2);
        const double S_01 = -s1_11*s1_25 + s1_16*s1_18*s1_24 - s1_2*s1_26;
        const double S_02 = -s1_10*s1_27 + s1_16*s1_20*s1_24 - s1_2*s1_28;
        const double S_11 = 4*(s1_11*s1_11) + s1_19*s1_24 + 4*(s1_3*s1_3);
        const double S_12 = s1_11*s1_27 + s1_18*s1_20*s1_24 + s1_28*s1_3;
        const double S_22 = (s1_14*s1_14) + s1_21*s1_24 + (s1_6*s1_6);
        const double twist_s = 4*s1_11*(s1_29*s1_61 + s1_57*s1_62) + 2*s1_14*(-s1_49*s1_62 + s1_50*s1_61) - 2*s1_25*(s1_29*s1_49 + s1_50*s1_57);
        const double twist_c = -4*s1_29*(-s1_30 - s1_33*s1_39 - s1_38*s1_63 + 4*s1_47*(-s1_39*s1_42 + s1_63*(s1_32 + s1_36))) + 4*s1_50*(-2*s1_30*s1_63 + 2*s1_33*s1_34 + s1_37 + s1_48*(s1_34*s1_43 - s1_45*s1_63)) + s1_62*(s1_33 + s1_35*s1_60 + 4*s1_41 + s1_56*s1_59);
        const double twist_v = atan2(twist_s, twist_c);
        const double s2i_0 = S_11*S_22 - (S_12*S_12);
        const double char_trace = S_00 + S_11 + S_22;
        const double char_minors = S_00*S_11 + S_00*S_22 - (S_01*S_01) - (S_02*S_02) + s2i_0;
        const double char_det = S_00*s2i_0 - S_01*(S_01*S_22 - S_02*S_12) + S_02*(S_01*S_12 - S_02*S_11);
        const double lambda_k_0 = -char_minors/char_trace + char_trace;
        const double lambda_k_1 = lambda_k_0 + (char_det - lambda_k_0*(char_minors - lambda_k_0*(char_trace - lambda_k_0)))/(char_minors - lambda_k_0*(2*char_trace - 3*lambda_k_0));
        const double lambda_k_2 = lambda_k_1 + (char_det - lambda_k_1*(char_minors - lambda_k_1*(char_trace - lambda_k_1)))/(char_minors - lambda_k_1*(2*char_trace - 3*lambda_k_1));
        const double lambda_k_3 = lambda_k_2 + (char_det - lambda_k_2*(char_minors - lambda_k_2*(char_trace - lambda_k_2)))/(char_minors - lambda_k_2*(2*char_trace - 3*lambda_k_2));
        const double lambda_3 = lambda_k_3;
        const double s3_0 = -lambda_3;
        const double s3_1 = S_22 + s3_0;
        const double s3_2 = S_01*s3_1 - S_02*S_12;
        const double s3_3 = S_11 + s3_0;
        const double s3_4 = S_01*S_12 - S_02*s3_3;
        const double s3_5 = chat_x*((S_12*S_12) - s3_1*s3_3) + chat_y*s3_2 - chat_z*s3_4;
        const double s3_6 = S_00 + s3_0;
        const double s3_7 = S_01*S_02 - S_12*s3_6;
        const double s3_8 = chat_x*s3_4 + chat_y*s3_7 - chat_z*((S_01*S_01) - s3_3*s3_6);
        const double s3_9 = chat_x*s3_2 + chat_y*((S_02*S_02) - s3_1*s3_6) - chat_z*s3_7;
        const double s3_10 = pow((s3_5*s3_5) + (s3_8*s3_8) + (s3_9*s3_9), -1.0/2.0);
        const double v3_x = -s3_10*s3_5;
        const double v3_y = -s3_10*s3_9;
        const double v3_z = s3_10*s3_8;
        const double s4_0 = h_x*v3_y - h_y*v3_x;
        const double s4_1 = h_x*v3_z - h_z*v3_x;
        const double s4_2 = h_y*v3_z - h_z*v3_y;
        const double s4_3 = (s4_0*s4_0) + (s4_1*s4_1) + (s4_2*s4_2);
        const double s4_4 = (1.0/s4_3);
        const double s4_5 = chat_x*s4_2 - chat_y*s4_1 + chat_z*s4_0;
        const double s4_6 = s4_1*v3_x + s4_2*v3_y;
        const double s4_7 = s4_0*v3_y + s4_1*v3_z;
        const double s4_8 = s4_0*v3_x - s4_2*v3_z;
        const double s4_9 = chat_x*s4_7 - chat_y*s4_8 - chat_z*s4_6;
        const double s4_10 = s4_0*tt_z - s4_1*tt_y + s4_2*tt_x;
        const double s4_11 = -s4_6*tt_z + s4_7*tt_x - s4_8*tt_y;
        const double s4_12 = s4_0*tw_z - s4_1*tw_y + s4_2*tw_x;
        const double s4_13 = -s4_6*tw_z + s4_7*tw_x - s4_8*tw_y;
        const double s4_14 = s4_10*s4_11 + s4_12*s4_13 + s4_5*s4_9;
        const double s4_15 = (s4_14*s4_14);
        const double s4_16 = (s4_5*s4_5);
        const double s4_17 = (s4_10*s4_10);
        const double s4_18 = (s4_12*s4_12);
        const double s4_19 = s4_16 + s4_17 + s4_18;
        const double s4_20 = (s4_9*s4_9);
        const double s4_21 = (s4_11*s4_11);
        const double s4_22 = (s4_13*s4_13);
        const double s4_23 = s4_20 + s4_21 + s4_22;
        const double s4_24 = s4_19 - s4_20 - s4_21 - s4_22;
        const double s4_25 = sqrt(4*s4_15 + (s4_24*s4_24));
        const double s4_26 = s4_23 + s4_25;
        const double s4_27 = s4_19 + s4_26;
        const double s4_28 = pow(s4_3, -1.0/2.0);
        const double s4_29 = M_SQRT2;
        const double s4_30 = (1.0/s4_25);
        const double s4_31 = sqrt(s4_30*(s4_24 + s4_25));
        const double s4_32 = s4_14*s4_30;
        const double s4_33 = s4_24 >= 0;
        const double s4_34 = sqrt(s4_30*(-s4_16 - s4_17 - s4_18 + s4_26));
        const double s4_35 = (1.0/2.0)*s4_29;
        const double s4_36 = s4_34*s4_35;
        const double s4_37 = s4_14 < 0;
        const double s4_38 = s4_25 > 0;
        const double s4_39 = ((s4_38) ? (
   ((s4_33) ? (
      s4_29*s4_32/s4_31
   )
   : (
      ((s4_37) ? (
         -s4_36
      )
      : (
         s4_36
      ))
   ))
)
: (
   0
));
        const double s4_40 = s4_29/s4_34;
        const double s4_41 = ((s4_38) ? (
   ((s4_33) ? (
      s4_31*s4_35
   )
   : (
      s4_32*((s4_37) ? (
         -s4_40
      )
      : (
         s4_40
      ))
   ))
)
: (
   1
));
        const double lam1_v = -2*s4_4*(s4_15 - s4_19*s4_23)/s4_27;
        const double lam2_v = (1.0/2.0)*s4_27*s4_4;
        const double b_x = -s4_28*(s4_2*s4_39 - s4_41*s4_7);
        const double b_y = -s4_28*(-s4_1*s4_39 + s4_41*s4_8);
        const double b_z = -s4_28*(s4_0*s4_39 + s4_41*s4_6);
        const double s5_0 = b_x*chat_x + b_y*chat_y + b_z*chat_z;
        const double s5_1 = b_x*s5_0 - chat_x;
        const double s5_2 = b_y*s5_0 - chat_y;
        const double s5_3 = b_z*s5_0 - chat_z;
        const double s5_4 = sqrt((s5_1*s5_1) + (s5_2*s5_2) + (s5_3*s5_3));
        const double s5_5 = (1.0/s5_4);
        const double s5_6 = s5_1*s5_5;
        const double s5_7 = s5_2*s5_5;
        const double s5_8 = s5_3*s5_5;
        const double s5_9 = b_y*s5_3 - b_z*s5_2;
        const double s5_10 = -s5_5*s5_9;
        const double s5_11 = b_x*s5_3 - b_z*s5_1;
        const double s5_12 = b_x*s5_2 - b_y*s5_1;
        const double s5_13 = -s5_12*s5_5;
        const double s5_14 = (1.0/(s5_1*tw_x + s5_2*tw_y + s5_3*tw_z));
        const double s5_15 = -s5_11;
        const double s5_16 = s5_14*(s5_12*tw_z + s5_15*tw_y + s5_9*tw_x);
        const double s5_17 = (1.0/(s5_1*tt_x + s5_2*tt_y + s5_3*tt_z));
        const double s5_18 = s5_12*tt_z + s5_15*tt_y + s5_9*tt_x;
        const double s5_19 = s5_17*s5_18;
        const double s5_20 = s5_16 + 2*s5_19;
        const double s5_21 = -s5_16 + s5_17*s5_18;
        const double s5_22 = L*s5_20/s5_21;
        const double s5_23 = -s5_1;
        const double s5_24 = -s5_2;
        const double s5_25 = -s5_3;
        const double s5_26 = b_x*s5_25 - b_z*s5_23;
        const double s5_27 = s5_26/sqrt((s5_23*s5_23) + (s5_24*s5_24) + (s5_25*s5_25));
        const double s5_28 = s5_14*(s5_10*tw_x + s5_13*tw_z - s5_27*tw_y);
        const double s5_29 = s5_17*(s5_10*tt_x + s5_13*tt_z - s5_27*tt_y);
        const double s5_30 = s5_28 - s5_29;
        const double s5_31 = (s5_28 + 2*s5_29)/s5_30;
        const double s5_32 = s5_31 + 1;
        const double s5_33 = s5_30*s5_4;
        const double s5_34 = (2.0/3.0)*s5_22*s5_32;
        const double s5_35 = L*s5_31;
        const double s5_36 = b_y*s5_25 - b_z*s5_24;
        const double s5_37 = -s5_26;
        const double s5_38 = b_x*s5_24 - b_y*s5_23;
        const double s5_39 = (s5_36*tw_x + s5_37*tw_y + s5_38*tw_z)/(s5_23*tw_x + s5_24*tw_y + s5_25*tw_z);
        const double s5_40 = (1.0/(s5_23*tt_x + s5_24*tt_y + s5_25*tt_z));
        const double s5_41 = s5_36*tt_x + s5_37*tt_y + s5_38*tt_z;
        const double s5_42 = -s5_39 + s5_40*s5_41;
        const double s5_43 = (2.0/3.0)*s5_35*s5_42*(1 - (s5_39 + 2*s5_40*s5_41)/s5_42);
        const double e_x = -s5_6;
        const double e_y = -s5_7;
        const double e_z = -s5_8;
        const double n_x = s5_10;
        const double n_y = s5_11*s5_5;
        const double n_z = s5_13;
        const double s0_v = s5_16;
        const double sL_v = s5_19;
        const double a_v = s5_22;
        const double c_v = 2*s5_21*s5_33/((L*L)*s5_20*s5_32);
        const double y_v = -s5_33*s5_34;
        const double port_x = s5_10*s5_43 + s5_35*s5_6 + x_w;
        const double port_y = s5_15*s5_30*s5_34 - s5_22*s5_7 + y_w;
        const double port_z = s5_13*s5_43 + s5_35*s5_8 + z_w;
        const double s6_0 = (1.0/a_v);
        const double s6_1 = (b_x*b_x)*s6_0;
        const double s6_2 = (a_v*a_v);
        const double s6_3 = (1.0/(s6_2 + (y_v*y_v)));
        const double s6_4 = port_x - x_w;
        const double s6_5 = c_v*y_v;
        const double s6_6 = L - 2*a_v;
        const double s6_7 = L - a_v;
        const double s6_8 = -s6_7;
        const double s6_9 = (1.0/L);
        const double s6_10 = 2*s6_9;
        const double s6_11 = s6_10*s6_8;
        const double s6_12 = -s6_11*s6_6;
        const double s6_13 = 3*y_v;
        const double s6_14 = c_v*s6_2;
        const double s6_15 = s6_0*(s6_12*s6_14 + s6_13);
        const double s6_16 = s6_15/(-s6_12*s6_5 + 3);
        const double s6_17 = port_z - z_w;
        const double s6_18 = b_y*s6_17;
        const double s6_19 = port_y - y_w;
        const double s6_20 = b_z*s6_19;
        const double s6_21 = s6_18 - s6_20;
        const double s6_22 = s6_3*(s6_16*s6_4 + s6_21);
        const double s6_23 = b_x*s6_0;
        const double s6_24 = b_y*s6_23;
        const double s6_25 = -s6_24;
        const double s6_26 = (1.0/(-s6_10*s6_5*s6_6*s6_7 + 3));
        const double s6_27 = s6_19*s6_26;
        const double s6_28 = b_z*s6_4;
        const double s6_29 = -b_x*s6_17 + s6_28;
        const double s6_30 = s6_3*(-s6_15*s6_27 - s6_29);
        const double s6_31 = b_z*s6_23;
        const double s6_32 = b_x*s6_19;
        const double s6_33 = b_y*s6_4;
        const double s6_34 = s6_32 - s6_33;
        const double s6_35 = s6_3*(s6_16*s6_17 + s6_34);
        const double s6_36 = -(b_y*b_y)*s6_0;
        const double s6_37 = b_y*b_z*s6_0;
        const double s6_38 = -s6_37;
        const double s6_39 = (b_z*b_z)*s6_0;
        const double s6_40 = 6*a_v;
        const double s6_41 = (s6_7*s6_7);
        const double s6_42 = L*(2 + s6_41/(L*L));
        const double s6_43 = 3*a_v;
        const double s6_44 = -3*L + s6_42 + s6_43;
        const double s6_45 = 18*c_v*s6_0/((c_v*c_v)*s6_41*(s6_44*s6_44) + 36);
        const double s6_46 = s6_45*(6*L - s6_10*s6_41 - s6_40 - s6_42);
        const double s6_47 = s6_26*s6_46;
        const double s6_48 = -n_x*s6_0;
        const double s6_49 = s6_22 + s6_48;
        const double s6_50 = b_y*n_x*s6_0;
        const double s6_51 = b_x*s6_30 + s6_50;
        const double s6_52 = b_x*s6_17;
        const double s6_53 = -b_z*n_x*s6_0;
        const double s6_54 = b_x*s6_35 + s6_53;
        const double s6_55 = -b_x*n_y*s6_0;
        const double s6_56 = b_y*s6_22 + s6_55;
        const double s6_57 = n_y*s6_0;
        const double s6_58 = s6_30 + s6_57;
        const double s6_59 = -b_z*n_y*s6_0;
        const double s6_60 = b_y*s6_35 + s6_59;
        const double s6_61 = -b_x*n_z*s6_0;
        const double s6_62 = b_z*s6_22 + s6_61;
        const double s6_63 = b_y*n_z*s6_0;
        const double s6_64 = b_z*s6_30 + s6_63;
        const double s6_65 = -n_z*s6_0;
        const double s6_66 = s6_35 + s6_65;
        const double s6_67 = s6_5*s6_9;
        const double s6_68 = L - s6_43;
        const double s6_69 = -s6_68*s6_8;
        const double s6_70 = s6_0*(s6_13 + s6_14*s6_69*s6_9);
        const double s6_71 = s6_70/(-s6_67*s6_69 + 3);
        const double s6_72 = s6_3*(s6_21 + s6_4*s6_71);
        const double s6_73 = (1.0/(-s6_67*s6_68*s6_7 + 3));
        const double s6_74 = s6_19*s6_73;
        const double s6_75 = s6_3*(-s6_29 - s6_70*s6_74);
        const double s6_76 = s6_3*(s6_17*s6_71 + s6_34);
        const double s6_77 = s6_45*(6*L - s6_0*s6_44*s6_7 + s6_11*s6_7 - s6_40 - s6_42);
        const double s6_78 = s6_73*s6_77;
        const double o_0 = -L*(n_x*s6_22 + s6_1) + 1;
        const double o_1 = L*(n_x*s6_30 + s6_25);
        const double o_2 = -L*(n_x*s6_35 + s6_31);
        const double o_3 = -L*(n_y*s6_22 + s6_24);
        const double o_4 = L*(n_y*s6_30 + s6_36) + 1;
        const double o_5 = -L*(n_y*s6_35 + s6_37);
        const double o_6 = -L*(n_z*s6_22 + s6_31);
        const double o_7 = L*(n_z*s6_30 + s6_38);
        const double o_8 = -L*(n_z*s6_35 + s6_39) + 1;
        const double o_9 = b_x*(-s6_4*s6_47 - s6_49);
        const double o_10 = -s6_32*s6_47 + s6_51;
        const double o_11 = -s6_47*s6_52 - s6_54;
        const double o_12 = -s6_33*s6_47 - s6_56;
        const double o_13 = b_y*(-s6_27*s6_46 + s6_58);
        const double o_14 = -s6_18*s6_47 - s6_60;
        const double o_15 = -s6_28*s6_47 - s6_62;
        const double o_16 = -s6_20*s6_47 + s6_64;
        const double o_17 = b_z*(-s6_17*s6_47 - s6_66);
        const double o_18 = -b_x*s6_49;
        const double o_19 = s6_51;
        const double o_20 = -s6_54;
        const double o_21 = -s6_56;
        const double o_22 = b_y*s6_58;
        const double o_23 = -s6_60;
        const double o_24 = -s6_62;
        const double o_25 = s6_64;
        const double o_26 = -b_z*s6_66;
        const double o_27 = -L*(n_x*s6_72 + s6_1) + 1;
        const double o_28 = L*(n_x*s6_75 + s6_25);
        const double o_29 = -L*(n_x*s6_76 + s6_31);
        const double o_30 = -L*(n_y*s6_72 + s6_24);
        const double o_31 = L*(n_y*s6_75 + s6_36) + 1;
        const double o_32 = -L*(n_y*s6_76 + s6_37);
        const double o_33 = -L*(n_z*s6_72 + s6_31);
        const double o_34 = L*(n_z*s6_75 + s6_38);
        const double o_35 = -L*(n_z*s6_76 + s6_39) + 1;
        const double o_36 = b_x*(-s6_4*s6_78 - s6_48 - s6_72);
        const double o_37 = b_x*s6_75 - s6_32*s6_78 + s6_50;
        const double o_38 = -b_x*s6_76 - s6_52*s6_78 - s6_53;
        const double o_39 = -b_y*s6_72 - s6_33*s6_78 - s6_55;
        const double o_40 = b_y*(s6_57 - s6_74*s6_77 + s6_75);
        const double o_41 = -b_y*s6_76 - s6_18*s6_78 - s6_59;
        const double o_42 = -b_z*s6_72 - s6_28*s6_78 - s6_61;
        const double o_43 = b_z*s6_75 - s6_20*s6_78 + s6_63;
        const double o_44 = b_z*(-s6_17*s6_78 - s6_65 - s6_76);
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
        const double o_62 = -s0_v + sL_v;
        const double o_63 = y_v;
        const double o_64 = chat_x*tw_x + chat_y*tw_y + chat_z*tw_z;
        const double o_65 = chat_x*tt_x + chat_y*tt_y + chat_z*tt_z;
        const double o_66 = sqrt(((h_x*v3_y - h_y*v3_x)*(h_x*v3_y - h_y*v3_x)) + ((h_x*v3_z - h_z*v3_x)*(h_x*v3_z - h_z*v3_x)) + ((h_y*v3_z - h_z*v3_y)*(h_y*v3_z - h_z*v3_y)))/sqrt((h_x*h_x) + (h_y*h_y) + (h_z*h_z));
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
            const int ok = (fabs(nw - 1.0) < FLEXJAC_THREED_QUATERNION_NORM_TOL)
                & (fabs(nt - 1.0) < FLEXJAC_THREED_QUATERNION_NORM_TOL)
                & (chord2 > 1e-12 * L * L)
                & (o_66 > 2.0 * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN)
                & (o_64 > 1e-09) & (o_65 > 1e-09)
                & (o_59 < FLEXJAC_THREED_PLANE_RESIDUAL_MAX * (1.0 - 1e-09))
                /* |twist| = |atan2(s, c)| < T  <=>  c > 0 and |s| < tan(T) c */
                & (twist_c > 0.0) & (fabs(twist_s) < 0.050041708325497085 * twist_c)
                & (fabs(o_62) > bending_tol * (1.0 + 1e-09) + 1e-12)
                & (o_45 > 1e-09 * L) & (o_45 < L * (1.0 - 1e-09))
                & (fabs(o_0) < 100000000.0) & (fabs(o_1) < 100000000.0) & (fabs(o_2) < 100000000.0) & (fabs(o_3) < 100000000.0) & (fabs(o_4) < 100000000.0) & (fabs(o_5) < 100000000.0) & (fabs(o_6) < 100000000.0) & (fabs(o_7) < 100000000.0) & (fabs(o_8) < 100000000.0)
                & flexjac_threed_is_finite(o_0) & flexjac_threed_is_finite(o_1) & flexjac_threed_is_finite(o_2) & flexjac_threed_is_finite(o_3) & flexjac_threed_is_finite(o_4) & flexjac_threed_is_finite(o_5) & flexjac_threed_is_finite(o_6) & flexjac_threed_is_finite(o_7) & flexjac_threed_is_finite(o_8) & flexjac_threed_is_finite(o_9) & flexjac_threed_is_finite(o_10) & flexjac_threed_is_finite(o_11) & flexjac_threed_is_finite(o_12) & flexjac_threed_is_finite(o_13) & flexjac_threed_is_finite(o_14) & flexjac_threed_is_finite(o_15) & flexjac_threed_is_finite(o_16) & flexjac_threed_is_finite(o_17) & flexjac_threed_is_finite(o_18) & flexjac_threed_is_finite(o_19) & flexjac_threed_is_finite(o_20) & flexjac_threed_is_finite(o_21) & flexjac_threed_is_finite(o_22) & flexjac_threed_is_finite(o_23) & flexjac_threed_is_finite(o_24) & flexjac_threed_is_finite(o_25) & flexjac_threed_is_finite(o_26) & flexjac_threed_is_finite(o_27) & flexjac_threed_is_finite(o_28) & flexjac_threed_is_finite(o_29) & flexjac_threed_is_finite(o_30) & flexjac_threed_is_finite(o_31) & flexjac_threed_is_finite(o_32) & flexjac_threed_is_finite(o_33) & flexjac_threed_is_finite(o_34) & flexjac_threed_is_finite(o_35) & flexjac_threed_is_finite(o_36) & flexjac_threed_is_finite(o_37) & flexjac_threed_is_finite(o_38) & flexjac_threed_is_finite(o_39) & flexjac_threed_is_finite(o_40) & flexjac_threed_is_finite(o_41) & flexjac_threed_is_finite(o_42) & flexjac_threed_is_finite(o_43) & flexjac_threed_is_finite(o_44) & flexjac_threed_is_finite(o_45) & flexjac_threed_is_finite(o_46) & flexjac_threed_is_finite(o_47) & flexjac_threed_is_finite(o_48) & flexjac_threed_is_finite(o_49) & flexjac_threed_is_finite(o_50) & flexjac_threed_is_finite(o_51) & flexjac_threed_is_finite(o_52) & flexjac_threed_is_finite(o_53) & flexjac_threed_is_finite(o_54) & flexjac_threed_is_finite(o_55) & flexjac_threed_is_finite(o_56) & flexjac_threed_is_finite(o_57) & flexjac_threed_is_finite(o_58) & flexjac_threed_is_finite(o_59) & flexjac_threed_is_finite(o_60) & flexjac_threed_is_finite(o_61) & flexjac_threed_is_finite(o_62) & flexjac_threed_is_finite(o_63) & flexjac_threed_is_finite(o_64) & flexjac_threed_is_finite(o_65) & flexjac_threed_is_finite(o_66);
            codes[i] = ok ? 0 : FLEXJAC_THREED_BATCH_RECHECK;
        }
    }
}

void flexjac_threed_batch_j(long n, const double *restrict wrist, const double *restrict tip, double length,
              const double *restrict sign_hint, double bending_tol, double *restrict out,
              int *restrict codes) {
    const double L = length, h_x = sign_hint[0], h_y = sign_hint[1], h_z = sign_hint[2];
    long i;
#pragma omp simd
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
        const double s1_0 = qw_w*qy_w;
        const double s1_1 = qx_w*qz_w;
        const double s1_2 = s1_0 + s1_1;
        const double s1_3 = qw_w*qx_w - qy_w*qz_w;
        const double s1_4 = -s1_3;
        const double s1_5 = 2*(qy_w*qy_w) - 1;
        const double s1_6 = 2*(qx_w*qx_w) + s1_5;
        const double s1_7 = -s1_6;
        const double s1_8 = qw_t*qy_t;
        const double s1_9 = qx_t*qz_t;
        const double s1_10 = s1_8 + s1_9;
        const double s1_11 = qw_t*qx_t - qy_t*qz_t;
        const double s1_12 = -s1_11;
        const double s1_13 = 2*(qy_t*qy_t) - 1;
        const double s1_14 = 2*(qx_t*qx_t) + s1_13;
        const double s1_15 = -s1_14;
        const double s1_16 = x_t - x_w;
        const double s1_17 = (s1_16*s1_16);
        const double s1_18 = y_t - y_w;
        const double s1_19 = (s1_18*s1_18);
        const double s1_20 = z_t - z_w;
        const double s1_21 = (s1_20*s1_20);
        const double s1_22 = s1_17 + s1_19 + s1_21;
        const double s1_23 = pow(s1_22, -1.0/2.0);
        const double s1_24 = (1.0/s1_22);
        const double s1_25 = 4*s1_10;
        const double s1_26 = 4*s1_3;
        const double s1_27 = 2*s1_14;
        const double s1_28 = 2*s1_6;
        const double s1_29 = s1_8 - s1_9;
        const double s1_30 = -qx_w*qz_w + s1_0;
        const double s1_31 = s1_12*s1_7 - s1_15*s1_4;
        const double s1_32 = s1_30*s1_31;
        const double s1_33 = 2*(qz_w*qz_w) + s1_5;
        const double s1_34 = -s1_10*s1_3 + s1_11*s1_2;
        const double s1_35 = -s1_34;
        const double s1_36 = s1_33*s1_35;
        const double s1_37 = qw_w*qz_w + qx_w*qy_w;
        const double s1_38 = 2*s1_37;
        const double s1_39 = s1_10*s1_6 - s1_14*s1_2;
        const double s1_40 = -s1_39;
        const double s1_41 = s1_30*s1_40;
        const double s1_42 = s1_35*s1_38 + s1_41;
        const double s1_43 = 4*s1_42;
        const double s1_44 = s1_31*s1_38;
        const double s1_45 = -s1_33*s1_40 + s1_44;
        const double s1_46 = s1_2*s1_25 + 1;
        const double s1_47 = (1.0/(s1_11*s1_26 + s1_14*s1_6 + s1_46));
        const double s1_48 = 2*s1_47;
        const double s1_49 = -2*s1_32 - 2*s1_36 + s1_37 + s1_48*(-s1_31*s1_45 - s1_35*s1_43);
        const double s1_50 = qw_t*qz_t + qx_t*qy_t;
        const double s1_51 = -s1_33;
        const double s1_52 = -s1_10*s1_4 + s1_12*s1_2;
        const double s1_53 = -s1_30;
        const double s1_54 = -s1_31;
        const double s1_55 = -s1_51*s1_52 + s1_53*s1_54;
        const double s1_56 = 4*s1_47;
        const double s1_57 = -s1_0 + s1_1 + s1_33*s1_40 - s1_44 + s1_56*(s1_31*s1_55 + s1_40*s1_42);
        const double s1_58 = s1_10*s1_7 - s1_15*s1_2;
        const double s1_59 = -4*s1_52*s1_55 - s1_58*(s1_38*s1_54 - s1_51*s1_58);
        const double s1_60 = 8*s1_37;
        const double s1_61 = s1_33 + s1_52*s1_60 - 4*s1_53*s1_58 + 4*s1_59/(4*s1_12*s1_4 + s1_15*s1_7 + s1_46);
        const double s1_62 = 2*(qz_t*qz_t) + s1_13;
        const double s1_63 = s1_11*s1_6 - s1_14*s1_3;
        const double tw_x = 2*s1_2;
        const double tw_y = 2*s1_4;
        const double tw_z = s1_7;
        const double tt_x = 2*s1_10;
        const double tt_y = 2*s1_12;
        const double tt_z = s1_15;
        const double chat_x = s1_16*s1_23;
        const double chat_y = s1_18*s1_23;
        const double chat_z = s1_20*s1_23;
        const double S_00 = 4*(s1_10*s1_10) + s1_17*s1_24 + 4*(s1_2*s1_2);
        const double S_01 = -s1_11*s1_25 + s1_16*s1_18*s1_24 - s1_2*s1_26;
        const double S_02 = -s1_10*s1_27 + s1_16*s1_20*s1_24 - s1_2*s1_28;
        const double S_11 = 4*(s1_11*s1_11) + s1_19*s1_24 + 4*(s1_3*s1_3);
        const double S_12 = s1_11*s1_27 + s1_18*s1_20*s1_24 + s1_28*s1_3;
        const double S_22 = (s1_14*s1_14) + s1_21*s1_24 + (s1_6*s1_6);
        const double twist_s = 4*s1_11*(s1_29*s1_61 + s1_57*s1_62) + 2*s1_14*(-s1_49*s1_62 + s1_50*s1_61) - 2*s1_25*(s1_29*s1_49 + s1_50*s1_57);
        const double twist_c = -4*s1_29*(-s1_30 - s1_33*s1_39 - s1_38*s1_63 + 4*s1_47*(-s1_39*s1_42 + s1_63*(s1_32 + s1_36))) + 4*s1_50*(-2*s1_30*s1_63 + 2*s1_33*s1_34 + s1_37 + s1_48*(s1_34*s1_43 - s1_45*s1_63)) + s1_62*(s1_33 + s1_35*s1_60 + 4*s1_41 + s1_56*s1_59);
        const double twist_v = atan2(twist_s, twist_c);
        const double s2i_0 = S_11*S_22 - (S_12*S_12);
        const double char_trace = S_00 + S_11 + S_22;
        const double char_minors = S_00*S_11 + S_00*S_22 - (S_01*S_01) - (S_02*S_02) + s2i_0;
        const double char_det = S_00*s2i_0 - S_01*(S_01*S_22 - S_02*S_12) + S_02*(S_01*S_12 - S_02*S_11);
        const double lambda_k_0 = -char_minors/char_trace + char_trace;
        const double lambda_k_1 = lambda_k_0 + (char_det - lambda_k_0*(char_minors - lambda_k_0*(char_trace - lambda_k_0)))/(char_minors - lambda_k_0*(2*char_trace - 3*lambda_k_0));
        const double lambda_k_2 = lambda_k_1 + (char_det - lambda_k_1*(char_minors - lambda_k_1*(char_trace - lambda_k_1)))/(char_minors - lambda_k_1*(2*char_trace - 3*lambda_k_1));
        const double lambda_k_3 = lambda_k_2 + (char_det - lambda_k_2*(char_minors - lambda_k_2*(char_trace - lambda_k_2)))/(char_minors - lambda_k_2*(2*char_trace - 3*lambda_k_2));
        const double lambda_3 = lambda_k_3;
        const double s3_0 = -lambda_3;
        const double s3_1 = S_22 + s3_0;
        const double s3_2 = S_01*s3_1 - S_02*S_12;
        const double s3_3 = S_11 + s3_0;
        const double s3_4 = S_01*S_12 - S_02*s3_3;
        const double s3_5 = chat_x*((S_12*S_12) - s3_1*s3_3) + chat_y*s3_2 - chat_z*s3_4;
        const double s3_6 = S_00 + s3_0;
        const double s3_7 = S_01*S_02 - S_12*s3_6;
        const double s3_8 = chat_x*s3_4 + chat_y*s3_7 - chat_z*((S_01*S_01) - s3_3*s3_6);
        const double s3_9 = chat_x*s3_2 + chat_y*((S_02*S_02) - s3_1*s3_6) - chat_z*s3_7;
        const double s3_10 = pow((s3_5*s3_5) + (s3_8*s3_8) + (s3_9*s3_9), -1.0/2.0);
        const double v3_x = -s3_10*s3_5;
        const double v3_y = -s3_10*s3_9;
        const double v3_z = s3_10*s3_8;
        const double s4_0 = h_x*v3_y - h_y*v3_x;
        const double s4_1 = h_x*v3_z - h_z*v3_x;
        const double s4_2 = h_y*v3_z - h_z*v3_y;
        const double s4_3 = (s4_0*s4_0) + (s4_1*s4_1) + (s4_2*s4_2);
        const double s4_4 = (1.0/s4_3);
        const double s4_5 = chat_x*s4_2 - chat_y*s4_1 + chat_z*s4_0;
        const double s4_6 = s4_1*v3_x + s4_2*v3_y;
        const double s4_7 = s4_0*v3_y + s4_1*v3_z;
        const double s4_8 = s4_0*v3_x - s4_2*v3_z;
        const double s4_9 = chat_x*s4_7 - chat_y*s4_8 - chat_z*s4_6;
        const double s4_10 = s4_0*tt_z - s4_1*tt_y + s4_2*tt_x;
        const double s4_11 = -s4_6*tt_z + s4_7*tt_x - s4_8*tt_y;
        const double s4_12 = s4_0*tw_z - s4_1*tw_y + s4_2*tw_x;
        const double s4_13 = -s4_6*tw_z + s4_7*tw_x - s4_8*tw_y;
        const double s4_14 = s4_10*s4_11 + s4_12*s4_13 + s4_5*s4_9;
        const double s4_15 = (s4_14*s4_14);
        const double s4_16 = (s4_5*s4_5);
        const double s4_17 = (s4_10*s4_10);
        const double s4_18 = (s4_12*s4_12);
        const double s4_19 = s4_16 + s4_17 + s4_18;
        const double s4_20 = (s4_9*s4_9);
        const double s4_21 = (s4_11*s4_11);
        const double s4_22 = (s4_13*s4_13);
        const double s4_23 = s4_20 + s4_21 + s4_22;
        const double s4_24 = s4_19 - s4_20 - s4_21 - s4_22;
        const double s4_25 = sqrt(4*s4_15 + (s4_24*s4_24));
        const double s4_26 = s4_23 + s4_25;
        const double s4_27 = s4_19 + s4_26;
        const double s4_28 = pow(s4_3, -1.0/2.0);
        const double s4_29 = M_SQRT2;
        const double s4_30 = (1.0/s4_25);
        const double s4_31 = sqrt(s4_30*(s4_24 + s4_25));
        const double s4_32 = s4_14*s4_30;
        const double s4_33 = s4_24 >= 0;
        const double s4_34 = sqrt(s4_30*(-s4_16 - s4_17 - s4_18 + s4_26));
        const double s4_35 = (1.0/2.0)*s4_29;
        const double s4_36 = s4_34*s4_35;
        const double s4_37 = s4_14 < 0;
        const double s4_38 = s4_25 > 0;
        const double s4_39 = ((s4_38) ? (
   ((s4_33) ? (
      s4_29*s4_32/s4_31
   )
   : (
      ((s4_37) ? (
         -s4_36
      )
      : (
         s4_36
      ))
   ))
)
: (
   0
));
        const double s4_40 = s4_29/s4_34;
        const double s4_41 = ((s4_38) ? (
   ((s4_33) ? (
      s4_31*s4_35
   )
   : (
      s4_32*((s4_37) ? (
         -s4_40
      )
      : (
         s4_40
      ))
   ))
)
: (
   1
));
        const double lam1_v = -2*s4_4*(s4_15 - s4_19*s4_23)/s4_27;
        const double lam2_v = (1.0/2.0)*s4_27*s4_4;
        const double b_x = -s4_28*(s4_2*s4_39 - s4_41*s4_7);
        const double b_y = -s4_28*(-s4_1*s4_39 + s4_41*s4_8);
        const double b_z = -s4_28*(s4_0*s4_39 + s4_41*s4_6);
        const double s5_0 = b_x*chat_x + b_y*chat_y + b_z*chat_z;
        const double s5_1 = b_x*s5_0 - chat_x;
        const double s5_2 = b_y*s5_0 - chat_y;
        const double s5_3 = b_z*s5_0 - chat_z;
        const double s5_4 = sqrt((s5_1*s5_1) + (s5_2*s5_2) + (s5_3*s5_3));
        const double s5_5 = (1.0/s5_4);
        const double s5_6 = s5_1*s5_5;
        const double s5_7 = s5_2*s5_5;
        const double s5_8 = s5_3*s5_5;
        const double s5_9 = b_y*s5_3 - b_z*s5_2;
        const double s5_10 = -s5_5*s5_9;
        const double s5_11 = b_x*s5_3 - b_z*s5_1;
        const double s5_12 = b_x*s5_2 - b_y*s5_1;
        const double s5_13 = -s5_12*s5_5;
        const double s5_14 = (1.0/(s5_1*tw_x + s5_2*tw_y + s5_3*tw_z));
        const double s5_15 = -s5_11;
        const double s5_16 = s5_14*(s5_12*tw_z + s5_15*tw_y + s5_9*tw_x);
        const double s5_17 = (1.0/(s5_1*tt_x + s5_2*tt_y + s5_3*tt_z));
        const double s5_18 = s5_12*tt_z + s5_15*tt_y + s5_9*tt_x;
        const double s5_19 = s5_17*s5_18;
        const double s5_20 = s5_16 + 2*s5_19;
        const double s5_21 = -s5_16 + s5_17*s5_18;
        const double s5_22 = L*s5_20/s5_21;
        const double s5_23 = -s5_1;
        const double s5_24 = -s5_2;
        const double s5_25 = -s5_3;
        const double s5_26 = b_x*s5_25 - b_z*s5_23;
        const double s5_27 = s5_26/sqrt((s5_23*s5_23) + (s5_24*s5_24) + (s5_25*s5_25));
        const double s5_28 = s5_14*(s5_10*tw_x + s5_13*tw_z - s5_27*tw_y);
        const double s5_29 = s5_17*(s5_10*tt_x + s5_13*tt_z - s5_27*tt_y);
        const double s5_30 = s5_28 - s5_29;
        const double s5_31 = (s5_28 + 2*s5_29)/s5_30;
        const double s5_32 = s5_31 + 1;
        const double s5_33 = s5_30*s5_4;
        const double s5_34 = (2.0/3.0)*s5_22*s5_32;
        const double s5_35 = L*s5_31;
        const double s5_36 = b_y*s5_25 - b_z*s5_24;
        const double s5_37 = -s5_26;
        const double s5_38 = b_x*s5_24 - b_y*s5_23;
        const double s5_39 = (s5_36*tw_x + s5_37*tw_y + s5_38*tw_z)/(s5_23*tw_x + s5_24*tw_y + s5_25*tw_z);
        const double s5_40 = (1.0/(s5_23*tt_x + s5_24*tt_y + s5_25*tt_z));
        const double s5_41 = s5_36*tt_x + s5_37*tt_y + s5_38*tt_z;
        const double s5_42 = -s5_39 + s5_40*s5_41;
        const double s5_43 = (2.0/3.0)*s5_35*s5_42*(1 - (s5_39 + 2*s5_40*s5_41)/s5_42);
        const double e_x = -s5_6;
        const double e_y = -s5_7;
        const double e_z = -s5_8;
        const double n_x = s5_10;
        const double n_y = s5_11*s5_5;
        const double n_z = s5_13;
        const double s0_v = s5_16;
        const double sL_v = s5_19;
        const double a_v = s5_22;
        const double c_v = 2*s5_21*s5_33/((L*L)*s5_20*s5_32);
        const double y_v = -s5_33*s5_34;
        const double port_x = s5_10*s5_43 + s5_35*s5_6 + x_w;
        const double port_y = s5_15*s5_30*s5_34 - s5_22*s5_7 + y_w;
        const double port_z = s5_13*s5_43 + s5_35*s5_8 + z_w;
        const double s6_0 = (1.0/a_v);
        const double s6_1 = (b_x*b_x)*s6_0;
        const double s6_2 = (a_v*a_v);
        const double s6_3 = (1.0/(s6_2 + (y_v*y_v)));
        const double s6_4 = port_x - x_w;
        const double s6_5 = c_v*y_v;
        const double s6_6 = L - 2*a_v;
        const double s6_7 = L - a_v;
        const double s6_8 = -s6_7;
        const double s6_9 = (1.0/L);
        const double s6_10 = 2*s6_9;
        const double s6_11 = s6_10*s6_8;
        const double s6_12 = -s6_11*s6_6;
        const double s6_13 = 3*y_v;
        const double s6_14 = c_v*s6_2;
        const double s6_15 = s6_0*(s6_12*s6_14 + s6_13);
        const double s6_16 = s6_15/(-s6_12*s6_5 + 3);
        const double s6_17 = port_z - z_w;
        const double s6_18 = b_y*s6_17;
        const double s6_19 = port_y - y_w;
        const double s6_20 = b_z*s6_19;
        const double s6_21 = s6_18 - s6_20;
        const double s6_22 = s6_3*(s6_16*s6_4 + s6_21);
        const double s6_23 = b_x*s6_0;
        const double s6_24 = b_y*s6_23;
        const double s6_25 = -s6_24;
        const double s6_26 = (1.0/(-s6_10*s6_5*s6_6*s6_7 + 3));
        const double s6_27 = s6_19*s6_26;
        const double s6_28 = b_z*s6_4;
        const double s6_29 = -b_x*s6_17 + s6_28;
        const double s6_30 = s6_3*(-s6_15*s6_27 - s6_29);
        const double s6_31 = b_z*s6_23;
        const double s6_32 = b_x*s6_19;
        const double s6_33 = b_y*s6_4;
        const double s6_34 = s6_32 - s6_33;
        const double s6_35 = s6_3*(s6_16*s6_17 + s6_34);
        const double s6_36 = -(b_y*b_y)*s6_0;
        const double s6_37 = b_y*b_z*s6_0;
        const double s6_38 = -s6_37;
        const double s6_39 = (b_z*b_z)*s6_0;
        const double s6_40 = 6*a_v;
        const double s6_41 = (s6_7*s6_7);
        const double s6_42 = L*(2 + s6_41/(L*L));
        const double s6_43 = 3*a_v;
        const double s6_44 = -3*L + s6_42 + s6_43;
        const double s6_45 = 18*c_v*s6_0/((c_v*c_v)*s6_41*(s6_44*s6_44) + 36);
        const double s6_46 = s6_45*(6*L - s6_10*s6_41 - s6_40 - s6_42);
        const double s6_47 = s6_26*s6_46;
        const double s6_48 = -n_x*s6_0;
        const double s6_49 = s6_22 + s6_48;
        const double s6_50 = b_y*n_x*s6_0;
        const double s6_51 = b_x*s6_30 + s6_50;
        const double s6_52 = b_x*s6_17;
        const double s6_53 = -b_z*n_x*s6_0;
        const double s6_54 = b_x*s6_35 + s6_53;
        const double s6_55 = -b_x*n_y*s6_0;
        const double s6_56 = b_y*s6_22 + s6_55;
        const double s6_57 = n_y*s6_0;
        const double s6_58 = s6_30 + s6_57;
        const double s6_59 = -b_z*n_y*s6_0;
        const double s6_60 = b_y*s6_35 + s6_59;
        const double s6_61 = -b_x*n_z*s6_0;
        const double s6_62 = b_z*s6_22 + s6_61;
        const double s6_63 = b_y*n_z*s6_0;
        const double s6_64 = b_z*s6_30 + s6_63;
        const double s6_65 = -n_z*s6_0;
        const double s6_66 = s6_35 + s6_65;
        const double s6_67 = s6_5*s6_9;
        const double s6_68 = L - s6_43;
        const double s6_69 = -s6_68*s6_8;
        const double s6_70 = s6_0*(s6_13 + s6_14*s6_69*s6_9);
        const double s6_71 = s6_70/(-s6_67*s6_69 + 3);
        const double s6_72 = s6_3*(s6_21 + s6_4*s6_71);
        const double s6_73 = (1.0/(-s6_67*s6_68*s6_7 + 3));
        const double s6_74 = s6_19*s6_73;
        const double s6_75 = s6_3*(-s6_29 - s6_70*s6_74);
        const double s6_76 = s6_3*(s6_17*s6_71 + s6_34);
        const double s6_77 = s6_45*(6*L - s6_0*s6_44*s6_7 + s6_11*s6_7 - s6_40 - s6_42);
        const double s6_78 = s6_73*s6_77;
        const double o_0 = -L*(n_x*s6_22 + s6_1) + 1;
        const double o_1 = L*(n_x*s6_30 + s6_25);
        const double o_2 = -L*(n_x*s6_35 + s6_31);
        const double o_3 = -L*(n_y*s6_22 + s6_24);
        const double o_4 = L*(n_y*s6_30 + s6_36) + 1;
        const double o_5 = -L*(n_y*s6_35 + s6_37);
        const double o_6 = -L*(n_z*s6_22 + s6_31);
        const double o_7 = L*(n_z*s6_30 + s6_38);
        const double o_8 = -L*(n_z*s6_35 + s6_39) + 1;
        const double o_9 = b_x*(-s6_4*s6_47 - s6_49);
        const double o_10 = -s6_32*s6_47 + s6_51;
        const double o_11 = -s6_47*s6_52 - s6_54;
        const double o_12 = -s6_33*s6_47 - s6_56;
        const double o_13 = b_y*(-s6_27*s6_46 + s6_58);
        const double o_14 = -s6_18*s6_47 - s6_60;
        const double o_15 = -s6_28*s6_47 - s6_62;
        const double o_16 = -s6_20*s6_47 + s6_64;
        const double o_17 = b_z*(-s6_17*s6_47 - s6_66);
        const double o_18 = -b_x*s6_49;
        const double o_19 = s6_51;
        const double o_20 = -s6_54;
        const double o_21 = -s6_56;
        const double o_22 = b_y*s6_58;
        const double o_23 = -s6_60;
        const double o_24 = -s6_62;
        const double o_25 = s6_64;
        const double o_26 = -b_z*s6_66;
        const double o_27 = -L*(n_x*s6_72 + s6_1) + 1;
        const double o_28 = L*(n_x*s6_75 + s6_25);
        const double o_29 = -L*(n_x*s6_76 + s6_31);
        const double o_30 = -L*(n_y*s6_72 + s6_24);
        const double o_31 = L*(n_y*s6_75 + s6_36) + 1;
        const double o_32 = -L*(n_y*s6_76 + s6_37);
        const double o_33 = -L*(n_z*s6_72 + s6_31);
        const double o_34 = L*(n_z*s6_75 + s6_38);
        const double o_35 = -L*(n_z*s6_76 + s6_39) + 1;
        const double o_36 = b_x*(-s6_4*s6_78 - s6_48 - s6_72);
        const double o_37 = b_x*s6_75 - s6_32*s6_78 + s6_50;
        const double o_38 = -b_x*s6_76 - s6_52*s6_78 - s6_53;
        const double o_39 = -b_y*s6_72 - s6_33*s6_78 - s6_55;
        const double o_40 = b_y*(s6_57 - s6_74*s6_77 + s6_75);
        const double o_41 = -b_y*s6_76 - s6_18*s6_78 - s6_59;
        const double o_42 = -b_z*s6_72 - s6_28*s6_78 - s6_61;
        const double o_43 = b_z*s6_75 - s6_20*s6_78 + s6_63;
        const double o_44 = b_z*(-s6_17*s6_78 - s6_65 - s6_76);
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
        const double o_62 = -s0_v + sL_v;
        const double o_63 = y_v;
        const double o_64 = chat_x*tw_x + chat_y*tw_y + chat_z*tw_z;
        const double o_65 = chat_x*tt_x + chat_y*tt_y + chat_z*tt_z;
        const double o_66 = sqrt(((h_x*v3_y - h_y*v3_x)*(h_x*v3_y - h_y*v3_x)) + ((h_x*v3_z - h_z*v3_x)*(h_x*v3_z - h_z*v3_x)) + ((h_y*v3_z - h_z*v3_y)*(h_y*v3_z - h_z*v3_y)))/sqrt((h_x*h_x) + (h_y*h_y) + (h_z*h_z));
        out[0 * n + i] = o_0;
        out[1 * n + i] = o_1;
        out[2 * n + i] = o_2;
        out[3 * n + i] = o_3;
        out[4 * n + i] = o_4;
        out[5 * n + i] = o_5;
        out[6 * n + i] = o_6;
        out[7 * n + i] = o_7;
        out[8 * n + i] = o_8;
        (void)o_9;
        (void)o_10;
        (void)o_11;
        (void)o_12;
        (void)o_13;
        (void)o_14;
        (void)o_15;
        (void)o_16;
        (void)o_17;
        (void)o_18;
        (void)o_19;
        (void)o_20;
        (void)o_21;
        (void)o_22;
        (void)o_23;
        (void)o_24;
        (void)o_25;
        (void)o_26;
        (void)o_27;
        (void)o_28;
        (void)o_29;
        (void)o_30;
        (void)o_31;
        (void)o_32;
        (void)o_33;
        (void)o_34;
        (void)o_35;
        (void)o_36;
        (void)o_37;
        (void)o_38;
        (void)o_39;
        (void)o_40;
        (void)o_41;
        (void)o_42;
        (void)o_43;
        (void)o_44;
        (void)o_45;
        (void)o_46;
        (void)o_47;
        (void)o_48;
        (void)o_49;
        (void)o_50;
        (void)o_51;
        (void)o_52;
        (void)o_53;
        (void)o_54;
        (void)o_55;
        (void)o_56;
        (void)o_57;
        (void)o_58;
        (void)o_59;
        (void)o_60;
        (void)o_61;
        (void)o_62;
        (void)o_63;
        (void)o_64;
        (void)o_65;
        (void)o_66;
        {
            /* certainly the flexion path: every test passes with a margin, else recheck */
            const int ok = (fabs(nw - 1.0) < FLEXJAC_THREED_QUATERNION_NORM_TOL)
                & (fabs(nt - 1.0) < FLEXJAC_THREED_QUATERNION_NORM_TOL)
                & (chord2 > 1e-12 * L * L)
                & (o_66 > 2.0 * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN)
                & (o_64 > 1e-09) & (o_65 > 1e-09)
                & (o_59 < FLEXJAC_THREED_PLANE_RESIDUAL_MAX * (1.0 - 1e-09))
                /* |twist| = |atan2(s, c)| < T  <=>  c > 0 and |s| < tan(T) c */
                & (twist_c > 0.0) & (fabs(twist_s) < 0.050041708325497085 * twist_c)
                & (fabs(o_62) > bending_tol * (1.0 + 1e-09) + 1e-12)
                & (o_45 > 1e-09 * L) & (o_45 < L * (1.0 - 1e-09))
                & (fabs(o_0) < 100000000.0) & (fabs(o_1) < 100000000.0) & (fabs(o_2) < 100000000.0) & (fabs(o_3) < 100000000.0) & (fabs(o_4) < 100000000.0) & (fabs(o_5) < 100000000.0) & (fabs(o_6) < 100000000.0) & (fabs(o_7) < 100000000.0) & (fabs(o_8) < 100000000.0)
                & flexjac_threed_is_finite(o_0) & flexjac_threed_is_finite(o_1) & flexjac_threed_is_finite(o_2) & flexjac_threed_is_finite(o_3) & flexjac_threed_is_finite(o_4) & flexjac_threed_is_finite(o_5) & flexjac_threed_is_finite(o_6) & flexjac_threed_is_finite(o_7) & flexjac_threed_is_finite(o_8);
            codes[i] = ok ? 0 : FLEXJAC_THREED_BATCH_RECHECK;
        }
    }
}
