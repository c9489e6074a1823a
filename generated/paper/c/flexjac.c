/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Symbol prefix: flexjac_   (written with CasADi 3.8.2)
 * ABI: int NAME(const double** arg, double** res, long long* iw, double* w, int mem);
 *   arg[i] -> input vector i, res[0] -> the single output vector (row-major
 *   for matrices); iw/w are caller-owned work (sizes NAME_SZ_IW/NAME_SZ_W,
 *   0 for every function here); no allocation, no mutable static state.
 *   Path codes and the status logic of the pipeline: flexjac_decide.h.
 * Derivatives for casadi.external (named fwd1_NAME, adj1_NAME as it expects):
 *   fwd1_NAME(inputs, out, input seeds) -> forward derivative of out;
 *   adj1_NAME(inputs, out, seed of out) -> one adjoint per input; for the
 *   functions whose name ends in estimate, flexion_jacobian, forward_port_force, lever_jacobian.
 * Functions (operations = CasADi instructions):
 *   flexjac_estimate(wrist_pose[3], tip_pose[3], length[1]) -> [port_arc_length, port_force_over_ei, port_deflection, port_x, port_y, chord_angle, slope_difference]
 *     Model parameters from the endpoint poses, eqs. (8)-(14).  (70 operations)
 *   flexjac_flexion_jacobian(wrist_pose[3], tip_pose[3], length[1]) -> [J11, J12, J21, J22, port_arc_length, port_force_over_ei, port_deflection, port_x, port_y, chord_angle, slope_difference]
 *     The paper's pipeline: eqs. (8)-(14) then J_i, eq. (5), F_p/EI fixed. Outputs J row-major, then the estimate.  (173 operations)
 *   flexjac_flexion_jacobian_fixed_port_force(wrist_position[2], port_position[2], port_arc_length[1], force_over_ei[1], length[1]) -> [J11, J12, J21, J22]
 *     J_i at a known a, port and F_p/EI fixed (a must satisfy eq. 18).  (123 operations)
 *   flexjac_flexion_jacobian_fixed_tip_force(wrist_position[2], port_position[2], port_arc_length[1], force_over_ei[1], length[1]) -> [J11, J12, J21, J22]
 *     J_i at a known a, port and F_t/EI fixed (a must satisfy eq. 18).  (107 operations)
 *   flexjac_lever_jacobian(wrist_position[2], port_position[2], length[1]) -> [J11, J12, J21, J22]
 *     Rigid lever about the port, eq. (17) in eq. (5).  (30 operations)
 *   flexjac_forward_port_force(wrist_position[2], port_position[2], force_over_ei[1], length[1]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, residual_eq18]
 *     Fixed port, F_p/EI given: eq. (18) by Newton, then (6), (7).  (338 operations)
 *   flexjac_forward_tip_force(wrist_position[2], port_position[2], force_over_ei[1], length[1]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, residual_eq18]
 *     Fixed port, F_t/EI given (F_t L = F_p a): eq. (18), then (6), (7).  (273 operations)
 *   flexjac_motion_error(j_true[4], j_est[4]) -> [motion_error, det_j_est]
 *     ||I - J Jhat^-1||_2 and det(Jhat), eqs. (15)-(16).  (63 operations)
 *   flexjac_beam_shape(x_m[1], port_arc_length[1], port_force_over_ei[1], length[1]) -> [deflection, slope]
 *     y_m(x_m) and y_m'(x_m), eqs. (1)-(3).  (45 operations)
 *   flexjac_predict_pinned(wrist_pose[3], port_position[2], tip_force[2], ei[1], length[1], params[4]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, port_force_over_ei, residual]
 *     Tip pose of a dataset row, pinned wrist, every linear effect of the dataset contract as an input (params = q, beta, kappa, 1/k).  (1352 operations)
 *   flexjac_predict_clamped(wrist_pose[3], port_position[2], tip_force[2], ei[1], length[1], params[4]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, port_force_over_ei, residual]
 *     As predict_pinned, with the wrist clamped at the recorded theta_w.  (723 operations)
 *   flexjac_appendix_corrected(wrist_position[2], port_position[2], port_arc_length[1], force_over_ei[1], length[1]) -> [J11, J12, J21, J22]
 *     The appendix Jacobian in its corrected reading (for checks).  (101 operations)
 */
#ifdef __cplusplus
extern "C" {
#endif

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) flexjac__ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f14 CASADI_PREFIX(f14)
#define casadi_f15 CASADI_PREFIX(f15)
#define casadi_f16 CASADI_PREFIX(f16)
#define casadi_f17 CASADI_PREFIX(f17)
#define casadi_f18 CASADI_PREFIX(f18)
#define casadi_f19 CASADI_PREFIX(f19)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void flexjac__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int flexjac__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int flexjac__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {3, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {7, 1, 1};
static const casadi_int casadi_s3[3] = {11, 1, 1};
static const casadi_int casadi_s4[3] = {2, 1, 1};
static const casadi_int casadi_s5[3] = {4, 1, 1};
static const casadi_int casadi_s6[3] = {6, 1, 1};
static const casadi_int casadi_s7[4] = {7, 1, 0, 0};
static const casadi_int casadi_s8[4] = {11, 1, 0, 0};
static const casadi_int casadi_s9[4] = {4, 1, 0, 0};
static const casadi_int casadi_s10[4] = {6, 1, 0, 0};

/* flexjac_estimate:(wrist_pose[3],tip_pose[3],length)->(out[7]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[1]? arg[1][2] : 0;
  a02=arg[1]? arg[1][1] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a02=(a02-a03);
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[0]? arg[0][0] : 0;
  a04=(a04-a05);
  a06=atan2(a02,a04);
  a01=(a01-a06);
  a01=tan(a01);
  a07=arg[0]? arg[0][2] : 0;
  a07=(a07-a06);
  a07=tan(a07);
  a08=(a01-a07);
  a09=(a00/a08);
  a10=(2.*a01);
  a10=(a10+a07);
  a09=(a09*a10);
  if (res[0]!=0) res[0][0]=a09;
  a11=(1./a00);
  a09=(a09-a00);
  a11=(a11/a09);
  a11=(a11/a10);
  a11=(a11*a08);
  a12=-2.;
  a12=(a12*a01);
  a07=(2.*a07);
  a12=(a12+a07);
  a11=(a11*a12);
  if (res[0]!=0) res[0][1]=a11;
  a11=-3.3333333333333331e-01;
  a07=(a11/a08);
  a07=(a07*a09);
  a07=(a07*a12);
  a07=(a07*a10);
  if (res[0]!=0) res[0][2]=a07;
  a07=casadi_sq(a04);
  a01=casadi_sq(a02);
  a07=(a07+a01);
  a07=sqrt(a07);
  a01=(a00/a07);
  a01=(a01/a08);
  a01=(a01*a04);
  a01=(a01*a10);
  a05=(a05+a01);
  a01=3.3333333333333331e-01;
  a01=(a01/a07);
  a01=(a01/a08);
  a01=(a01*a02);
  a01=(a01*a09);
  a01=(a01*a12);
  a01=(a01*a10);
  a05=(a05+a01);
  if (res[0]!=0) res[0][3]=a05;
  a00=(a00/a07);
  a00=(a00/a08);
  a00=(a00*a02);
  a00=(a00*a10);
  a03=(a03+a00);
  a11=(a11/a07);
  a11=(a11/a08);
  a11=(a11*a04);
  a11=(a11*a09);
  a11=(a11*a12);
  a11=(a11*a10);
  a03=(a03+a11);
  if (res[0]!=0) res[0][4]=a03;
  if (res[0]!=0) res[0][5]=a06;
  if (res[0]!=0) res[0][6]=a08;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_estimate_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_estimate_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_estimate_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_estimate_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_estimate_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_estimate_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_estimate_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_estimate_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "tip_pose";
    case 2: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_estimate_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_estimate_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_estimate_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_estimate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_estimate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_flexion_jacobian:(wrist_pose[3],tip_pose[3],length)->(out[11]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=1.;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[1]? arg[1][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a04=(a02-a03);
  a05=casadi_sq(a04);
  a06=arg[1]? arg[1][1] : 0;
  a07=arg[0]? arg[0][1] : 0;
  a08=(a06-a07);
  a09=casadi_sq(a08);
  a05=(a05+a09);
  a05=sqrt(a05);
  a09=(a01/a05);
  a09=(a09*a08);
  a10=(a01/a05);
  a11=(a07-a06);
  a12=arg[1]? arg[1][2] : 0;
  a12=tan(a12);
  a13=(a04*a12);
  a11=(a11+a13);
  a13=(a02-a03);
  a12=(a08*a12);
  a13=(a13+a12);
  a12=(a11/a13);
  a06=(a07-a06);
  a14=arg[0]? arg[0][2] : 0;
  a14=tan(a14);
  a15=(a04*a14);
  a06=(a06+a15);
  a02=(a02-a03);
  a14=(a08*a14);
  a02=(a02+a14);
  a14=(a06/a02);
  a12=(a12-a14);
  a10=(a10/a12);
  a10=(a10*a08);
  a14=(a06/a02);
  a15=2.;
  a16=(a15/a13);
  a16=(a16*a11);
  a14=(a14+a16);
  a10=(a10*a14);
  a16=-3.3333333333333331e-01;
  a17=(a16/a05);
  a17=(a17/a12);
  a17=(a17*a04);
  a18=(a01/a12);
  a18=(a18*a14);
  a19=(a18-a01);
  a17=(a17*a19);
  a17=(a17*a14);
  a20=-2.;
  a13=(a20/a13);
  a13=(a13*a11);
  a15=(a15/a02);
  a15=(a15*a06);
  a13=(a13+a15);
  a17=(a17*a13);
  a15=(a10+a17);
  a06=casadi_sq(a01);
  a02=casadi_sq(a12);
  a06=(a06/a02);
  a11=casadi_sq(a14);
  a06=(a06*a11);
  a21=1.1111111111111110e-01;
  a22=casadi_sq(a19);
  a21=(a21*a22);
  a21=(a21/a02);
  a21=(a21*a11);
  a11=casadi_sq(a13);
  a21=(a21*a11);
  a06=(a06+a21);
  a21=(a15/a06);
  a11=(a16/a12);
  a11=(a11*a19);
  a11=(a11*a14);
  a11=(a11*a13);
  a02=-6.6666666666666663e-01;
  a02=(a02/a01);
  a02=(a02*a19);
  a02=(a02*a13);
  a22=(a16/a19);
  a22=(a22/a12);
  a20=(a20*a01);
  a23=(2.*a01);
  a23=(a23/a12);
  a23=(a23*a14);
  a20=(a20+a23);
  a22=(a22*a20);
  a22=(a22*a14);
  a22=(a22*a13);
  a02=(a02+a22);
  a11=(a11*a02);
  a11=(a18+a11);
  a11=(1./a11);
  a22=(a11/a06);
  a20=(a01/a12);
  a20=(a20*a14);
  a20=(a20*a02);
  a02=3.3333333333333331e-01;
  a23=(a02/a12);
  a23=(a23*a19);
  a23=(a23*a14);
  a23=(a23*a13);
  a20=(a20+a23);
  a22=(a22*a20);
  a23=(a01/a05);
  a23=(a23/a12);
  a23=(a23*a04);
  a23=(a23*a14);
  a02=(a02/a05);
  a02=(a02/a12);
  a02=(a02*a08);
  a02=(a02*a19);
  a02=(a02*a14);
  a02=(a02*a13);
  a24=(a23+a02);
  a22=(a22*a24);
  a21=(a21+a22);
  a09=(a09*a21);
  a09=(a00-a09);
  if (res[0]!=0) res[0][0]=a09;
  a09=(a01/a05);
  a09=(a09*a08);
  a22=(a16/a05);
  a22=(a22/a12);
  a22=(a22*a08);
  a22=(a22*a19);
  a22=(a22*a14);
  a22=(a22*a13);
  a24=(a01/a05);
  a24=(a24/a12);
  a24=(a24*a04);
  a24=(a24*a14);
  a22=(a22-a24);
  a22=(a22/a06);
  a11=(a11/a06);
  a11=(a11*a20);
  a11=(a11*a15);
  a22=(a22+a11);
  a09=(a09*a22);
  a09=(-a09);
  if (res[0]!=0) res[0][1]=a09;
  a09=(a01/a05);
  a09=(a09*a04);
  a09=(a09*a21);
  if (res[0]!=0) res[0][2]=a09;
  a05=(a01/a05);
  a05=(a05*a04);
  a05=(a05*a22);
  a00=(a00+a05);
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a18;
  a01=(1./a01);
  a01=(a01/a19);
  a01=(a01/a14);
  a01=(a01*a12);
  a01=(a01*a13);
  if (res[0]!=0) res[0][5]=a01;
  a16=(a16/a12);
  a16=(a16*a19);
  a16=(a16*a14);
  a16=(a16*a13);
  if (res[0]!=0) res[0][6]=a16;
  a03=(a03+a23);
  a03=(a03+a02);
  if (res[0]!=0) res[0][7]=a03;
  a07=(a07+a10);
  a07=(a07+a17);
  if (res[0]!=0) res[0][8]=a07;
  a08=atan2(a08,a04);
  if (res[0]!=0) res[0][9]=a08;
  if (res[0]!=0) res[0][10]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_flexion_jacobian_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_flexion_jacobian_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_flexion_jacobian_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_flexion_jacobian_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "tip_pose";
    case 2: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_flexion_jacobian_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_flexion_jacobian_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_flexion_jacobian_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_flexion_jacobian_fixed_port_force:(wrist_position[2],port_position[2],port_arc_length,force_over_ei,length)->(out[4]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=1.;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[0]? arg[0][1] : 0;
  a03=arg[1]? arg[1][1] : 0;
  a04=(a02-a03);
  a05=arg[1]? arg[1][0] : 0;
  a06=arg[0]? arg[0][0] : 0;
  a07=(a05-a06);
  a08=casadi_sq(a07);
  a03=(a03-a02);
  a02=casadi_sq(a03);
  a08=(a08+a02);
  a02=(a04/a08);
  a09=arg[2]? arg[2][0] : 0;
  a10=casadi_sq(a09);
  a11=1.1111111111111110e-01;
  a12=arg[3]? arg[3][0] : 0;
  a13=casadi_sq(a12);
  a11=(a11*a13);
  a14=casadi_sq(a01);
  a11=(a11/a14);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a11=(a11*a15);
  a16=(a09-a01);
  a17=casadi_sq(a16);
  a17=casadi_sq(a17);
  a11=(a11*a17);
  a11=(a10+a11);
  a18=(a09/a11);
  a19=-1.3333333333333333e+00;
  a20=(a19*a12);
  a20=(a20*a09);
  a20=(a20/a01);
  a21=casadi_sq(a16);
  a20=(a20*a21);
  a22=(2.*a09);
  a23=4.4444444444444442e-01;
  a24=(a23*a13);
  a24=(a24/a14);
  a25=casadi_sq(a09);
  a25=(a09*a25);
  a24=(a24*a25);
  a24=(a24*a17);
  a22=(a22+a24);
  a23=(a23*a13);
  a23=(a23/a14);
  a23=(a23*a15);
  a15=casadi_sq(a16);
  a15=(a16*a15);
  a23=(a23*a15);
  a22=(a22+a23);
  a20=(a20/a22);
  a06=(a06-a05);
  a20=(a20*a06);
  a05=(a19*a12);
  a05=(a05/a01);
  a05=(a05*a10);
  a05=(a05/a22);
  a05=(a05*a06);
  a05=(a05*a16);
  a20=(a20+a05);
  a18=(a18*a20);
  a02=(a02+a18);
  a18=6.6666666666666663e-01;
  a20=(a18*a12);
  a20=(a20/a01);
  a20=(a20*a10);
  a20=(a20*a21);
  a20=(a20/a11);
  a20=(a20/a22);
  a20=(a20*a06);
  a02=(a02+a20);
  a20=(a01*a02);
  a06=3.3333333333333331e-01;
  a06=(a06*a12);
  a06=(a06*a09);
  a06=(a06/a01);
  a06=(a06*a21);
  a06=atan(a06);
  a03=atan2(a03,a07);
  a06=(a06+a03);
  a03=sin(a06);
  a20=(a20*a03);
  a20=(a00+a20);
  if (res[0]!=0) res[0][0]=a20;
  a07=(a07/a08);
  a08=(a09/a11);
  a20=(a19*a12);
  a20=(a20*a09);
  a20=(a20/a01);
  a20=(a20*a21);
  a20=(a20/a22);
  a20=(a20*a04);
  a19=(a19*a12);
  a19=(a19/a01);
  a19=(a19*a10);
  a19=(a19/a22);
  a19=(a19*a04);
  a19=(a19*a16);
  a20=(a20+a19);
  a08=(a08*a20);
  a07=(a07+a08);
  a18=(a18*a12);
  a18=(a18/a01);
  a18=(a18*a10);
  a18=(a18*a21);
  a18=(a18/a11);
  a18=(a18/a22);
  a18=(a18*a04);
  a07=(a07+a18);
  a18=(a01*a07);
  a18=(a18*a03);
  if (res[0]!=0) res[0][1]=a18;
  a02=(a01*a02);
  a06=cos(a06);
  a02=(a02*a06);
  a02=(-a02);
  if (res[0]!=0) res[0][2]=a02;
  a01=(a01*a07);
  a01=(a01*a06);
  a00=(a00-a01);
  if (res[0]!=0) res[0][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_port_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_fixed_port_force_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_fixed_port_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_fixed_port_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_flexion_jacobian_fixed_port_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_flexion_jacobian_fixed_port_force_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_flexion_jacobian_fixed_port_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_flexion_jacobian_fixed_port_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "port_arc_length";
    case 3: return "force_over_ei";
    case 4: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_flexion_jacobian_fixed_port_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_flexion_jacobian_fixed_port_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_flexion_jacobian_fixed_port_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_flexion_jacobian_fixed_tip_force:(wrist_position[2],port_position[2],port_arc_length,force_over_ei,length)->(out[4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=1.;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[0]? arg[0][1] : 0;
  a03=arg[1]? arg[1][1] : 0;
  a04=(a02-a03);
  a05=arg[1]? arg[1][0] : 0;
  a06=arg[0]? arg[0][0] : 0;
  a07=(a05-a06);
  a08=casadi_sq(a07);
  a03=(a03-a02);
  a02=casadi_sq(a03);
  a08=(a08+a02);
  a02=(a04/a08);
  a09=arg[2]? arg[2][0] : 0;
  a10=casadi_sq(a09);
  a11=1.1111111111111110e-01;
  a12=arg[3]? arg[3][0] : 0;
  a13=casadi_sq(a12);
  a11=(a11*a13);
  a11=(a11*a10);
  a14=(a09-a01);
  a15=casadi_sq(a14);
  a15=casadi_sq(a15);
  a11=(a11*a15);
  a11=(a10+a11);
  a16=(a09/a11);
  a17=-6.6666666666666663e-01;
  a18=(a17*a12);
  a19=casadi_sq(a14);
  a18=(a18*a19);
  a20=(2.*a09);
  a21=2.2222222222222221e-01;
  a21=(a21*a09);
  a21=(a21*a13);
  a21=(a21*a15);
  a20=(a20+a21);
  a21=4.4444444444444442e-01;
  a21=(a21*a13);
  a21=(a21*a10);
  a10=casadi_sq(a14);
  a10=(a14*a10);
  a21=(a21*a10);
  a20=(a20+a21);
  a18=(a18/a20);
  a06=(a06-a05);
  a18=(a18*a06);
  a05=-1.3333333333333333e+00;
  a21=(a05*a12);
  a21=(a21*a09);
  a21=(a21/a20);
  a21=(a21*a06);
  a21=(a21*a14);
  a18=(a18+a21);
  a16=(a16*a18);
  a02=(a02+a16);
  a16=6.6666666666666663e-01;
  a18=(a16*a12);
  a18=(a18*a09);
  a18=(a18*a19);
  a18=(a18/a11);
  a18=(a18/a20);
  a18=(a18*a06);
  a02=(a02+a18);
  a18=(a01*a02);
  a06=3.3333333333333331e-01;
  a06=(a06*a12);
  a06=(a06*a19);
  a06=atan(a06);
  a03=atan2(a03,a07);
  a06=(a06+a03);
  a03=sin(a06);
  a18=(a18*a03);
  a18=(a00+a18);
  if (res[0]!=0) res[0][0]=a18;
  a07=(a07/a08);
  a08=(a09/a11);
  a17=(a17*a12);
  a17=(a17*a19);
  a17=(a17/a20);
  a17=(a17*a04);
  a05=(a05*a12);
  a05=(a05*a09);
  a05=(a05/a20);
  a05=(a05*a04);
  a05=(a05*a14);
  a17=(a17+a05);
  a08=(a08*a17);
  a07=(a07+a08);
  a16=(a16*a12);
  a16=(a16*a09);
  a16=(a16*a19);
  a16=(a16/a11);
  a16=(a16/a20);
  a16=(a16*a04);
  a07=(a07+a16);
  a16=(a01*a07);
  a16=(a16*a03);
  if (res[0]!=0) res[0][1]=a16;
  a02=(a01*a02);
  a06=cos(a06);
  a02=(a02*a06);
  a02=(-a02);
  if (res[0]!=0) res[0][2]=a02;
  a01=(a01*a07);
  a01=(a01*a06);
  a00=(a00-a01);
  if (res[0]!=0) res[0][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_tip_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_tip_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_fixed_tip_force_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_fixed_tip_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_flexion_jacobian_fixed_tip_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_flexion_jacobian_fixed_tip_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_flexion_jacobian_fixed_tip_force_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_flexion_jacobian_fixed_tip_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_flexion_jacobian_fixed_tip_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "port_arc_length";
    case 3: return "force_over_ei";
    case 4: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_flexion_jacobian_fixed_tip_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_flexion_jacobian_fixed_tip_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_flexion_jacobian_fixed_tip_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_tip_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_flexion_jacobian_fixed_tip_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_lever_jacobian:(wrist_position[2],port_position[2],length)->(out[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=1.;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[1]? arg[1][0] : 0;
  a3=arg[0]? arg[0][0] : 0;
  a2=(a2-a3);
  a3=casadi_sq(a2);
  a4=arg[1]? arg[1][1] : 0;
  a5=arg[0]? arg[0][1] : 0;
  a4=(a4-a5);
  a5=casadi_sq(a4);
  a6=(a3+a5);
  a7=sqrt(a6);
  a7=(a1/a7);
  a8=(a0-a7);
  a3=(a1*a3);
  a9=-1.5000000000000000e+00;
  a6=pow(a6,a9);
  a3=(a3*a6);
  a8=(a8+a3);
  if (res[0]!=0) res[0][0]=a8;
  a8=(a1*a6);
  a8=(a8*a2);
  a8=(a8*a4);
  if (res[0]!=0) res[0][1]=a8;
  if (res[0]!=0) res[0][2]=a8;
  a0=(a0-a7);
  a1=(a1*a5);
  a1=(a1*a6);
  a0=(a0+a1);
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_lever_jacobian_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_lever_jacobian_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_lever_jacobian_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_lever_jacobian_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_lever_jacobian_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_lever_jacobian_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_lever_jacobian_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_lever_jacobian_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_lever_jacobian_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_lever_jacobian_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_lever_jacobian_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_forward_port_force:(wrist_position[2],port_position[2],force_over_ei,length)->(out[6]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[3]? arg[3][0] : 0;
  a02=3.3333333333333331e-01;
  a03=arg[2]? arg[2][0] : 0;
  a02=(a02*a03);
  a04=2.5000000000000000e-01;
  a05=arg[1]? arg[1][0] : 0;
  a06=(a05-a00);
  a06=casadi_sq(a06);
  a07=arg[1]? arg[1][1] : 0;
  a08=arg[0]? arg[0][1] : 0;
  a09=(a07-a08);
  a09=casadi_sq(a09);
  a06=(a06+a09);
  a04=(a04*a06);
  a09=-1.1111111111111110e-01;
  a10=casadi_sq(a06);
  a09=(a09*a10);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a10=casadi_sq(a01);
  a09=(a09/a10);
  a10=sqrt(a06);
  a10=(a10-a01);
  a10=casadi_sq(a10);
  a10=casadi_sq(a10);
  a09=(a09*a10);
  a09=(a06+a09);
  a04=casadi_fmax(a04,a09);
  a09=sqrt(a04);
  a10=(a04-a06);
  a11=1.1111111111111110e-01;
  a12=casadi_sq(a03);
  a13=(a11*a12);
  a14=casadi_sq(a01);
  a13=(a13/a14);
  a15=casadi_sq(a04);
  a13=(a13*a15);
  a16=(a09-a01);
  a17=casadi_sq(a16);
  a17=casadi_sq(a17);
  a13=(a13*a17);
  a10=(a10+a13);
  a13=(2.*a09);
  a18=4.4444444444444442e-01;
  a19=(a18*a12);
  a19=(a19/a14);
  a04=(a09*a04);
  a19=(a19*a04);
  a19=(a19*a17);
  a13=(a13+a19);
  a12=(a18*a12);
  a12=(a12/a14);
  a12=(a12*a15);
  a15=casadi_sq(a16);
  a16=(a16*a15);
  a12=(a12*a16);
  a13=(a13+a12);
  a10=(a10/a13);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a13=casadi_sq(a03);
  a12=(a11*a13);
  a16=casadi_sq(a01);
  a12=(a12/a16);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a12=(a12*a15);
  a14=(a09-a01);
  a19=casadi_sq(a14);
  a19=casadi_sq(a19);
  a12=(a12*a19);
  a10=(a10+a12);
  a12=(2.*a09);
  a17=(a18*a13);
  a17=(a17/a16);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a17=(a17*a04);
  a17=(a17*a19);
  a12=(a12+a17);
  a13=(a18*a13);
  a13=(a13/a16);
  a13=(a13*a15);
  a15=casadi_sq(a14);
  a14=(a14*a15);
  a13=(a13*a14);
  a12=(a12+a13);
  a10=(a10/a12);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a12=casadi_sq(a03);
  a13=(a11*a12);
  a14=casadi_sq(a01);
  a13=(a13/a14);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a13=(a13*a15);
  a16=(a09-a01);
  a17=casadi_sq(a16);
  a17=casadi_sq(a17);
  a13=(a13*a17);
  a10=(a10+a13);
  a13=(2.*a09);
  a19=(a18*a12);
  a19=(a19/a14);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a19=(a19*a04);
  a19=(a19*a17);
  a13=(a13+a19);
  a12=(a18*a12);
  a12=(a12/a14);
  a12=(a12*a15);
  a15=casadi_sq(a16);
  a16=(a16*a15);
  a12=(a12*a16);
  a13=(a13+a12);
  a10=(a10/a13);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a13=casadi_sq(a03);
  a12=(a11*a13);
  a16=casadi_sq(a01);
  a12=(a12/a16);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a12=(a12*a15);
  a14=(a09-a01);
  a19=casadi_sq(a14);
  a19=casadi_sq(a19);
  a12=(a12*a19);
  a10=(a10+a12);
  a12=(2.*a09);
  a17=(a18*a13);
  a17=(a17/a16);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a17=(a17*a04);
  a17=(a17*a19);
  a12=(a12+a17);
  a13=(a18*a13);
  a13=(a13/a16);
  a13=(a13*a15);
  a15=casadi_sq(a14);
  a14=(a14*a15);
  a13=(a13*a14);
  a12=(a12+a13);
  a10=(a10/a12);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a12=casadi_sq(a03);
  a13=(a11*a12);
  a14=casadi_sq(a01);
  a13=(a13/a14);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a13=(a13*a15);
  a16=(a09-a01);
  a17=casadi_sq(a16);
  a17=casadi_sq(a17);
  a13=(a13*a17);
  a10=(a10+a13);
  a13=(2.*a09);
  a19=(a18*a12);
  a19=(a19/a14);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a19=(a19*a04);
  a19=(a19*a17);
  a13=(a13+a19);
  a12=(a18*a12);
  a12=(a12/a14);
  a12=(a12*a15);
  a15=casadi_sq(a16);
  a16=(a16*a15);
  a12=(a12*a16);
  a13=(a13+a12);
  a10=(a10/a13);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a13=casadi_sq(a03);
  a12=(a11*a13);
  a16=casadi_sq(a01);
  a12=(a12/a16);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a12=(a12*a15);
  a14=(a09-a01);
  a19=casadi_sq(a14);
  a19=casadi_sq(a19);
  a12=(a12*a19);
  a10=(a10+a12);
  a12=(2.*a09);
  a17=(a18*a13);
  a17=(a17/a16);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a17=(a17*a04);
  a17=(a17*a19);
  a12=(a12+a17);
  a13=(a18*a13);
  a13=(a13/a16);
  a13=(a13*a15);
  a15=casadi_sq(a14);
  a14=(a14*a15);
  a13=(a13*a14);
  a12=(a12+a13);
  a10=(a10/a12);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a12=casadi_sq(a03);
  a13=(a11*a12);
  a14=casadi_sq(a01);
  a13=(a13/a14);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a13=(a13*a15);
  a16=(a09-a01);
  a17=casadi_sq(a16);
  a17=casadi_sq(a17);
  a13=(a13*a17);
  a10=(a10+a13);
  a13=(2.*a09);
  a19=(a18*a12);
  a19=(a19/a14);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a19=(a19*a04);
  a19=(a19*a17);
  a13=(a13+a19);
  a12=(a18*a12);
  a12=(a12/a14);
  a12=(a12*a15);
  a15=casadi_sq(a16);
  a16=(a16*a15);
  a12=(a12*a16);
  a13=(a13+a12);
  a10=(a10/a13);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a10=(a10-a06);
  a13=casadi_sq(a03);
  a12=(a11*a13);
  a16=casadi_sq(a01);
  a12=(a12/a16);
  a15=casadi_sq(a09);
  a15=casadi_sq(a15);
  a12=(a12*a15);
  a14=(a09-a01);
  a19=casadi_sq(a14);
  a19=casadi_sq(a19);
  a12=(a12*a19);
  a10=(a10+a12);
  a12=(2.*a09);
  a17=(a18*a13);
  a17=(a17/a16);
  a04=casadi_sq(a09);
  a04=(a09*a04);
  a17=(a17*a04);
  a17=(a17*a19);
  a12=(a12+a17);
  a18=(a18*a13);
  a18=(a18/a16);
  a18=(a18*a15);
  a15=casadi_sq(a14);
  a14=(a14*a15);
  a18=(a18*a14);
  a12=(a12+a18);
  a10=(a10/a12);
  a09=(a09-a10);
  a02=(a02*a09);
  a02=(a02/a01);
  a10=(a09-a01);
  a12=casadi_sq(a10);
  a02=(a02*a12);
  a02=atan(a02);
  a07=(a07-a08);
  a05=(a05-a00);
  a07=atan2(a07,a05);
  a05=(a02+a07);
  a12=cos(a05);
  a12=(a01*a12);
  a00=(a00+a12);
  if (res[0]!=0) res[0][0]=a00;
  a05=sin(a05);
  a05=(a01*a05);
  a08=(a08+a05);
  if (res[0]!=0) res[0][1]=a08;
  a08=1.6666666666666666e-01;
  a05=(a08*a03);
  a00=3.;
  a12=(a01-a09);
  a18=casadi_sq(a12);
  a00=(a00*a18);
  a14=-2.;
  a15=casadi_sq(a01);
  a18=(a18/a15);
  a14=(a14-a18);
  a14=(a01*a14);
  a14=(a14*a12);
  a00=(a00+a14);
  a05=(a05*a00);
  a05=atan(a05);
  a05=(a02-a05);
  a05=(a05+a07);
  if (res[0]!=0) res[0][2]=a05;
  a08=(a08*a03);
  a08=(a08*a01);
  a01=1.;
  a01=(a01-a18);
  a08=(a08*a01);
  a08=(a08*a12);
  a08=atan(a08);
  a02=(a02-a08);
  a02=(a02+a07);
  if (res[0]!=0) res[0][3]=a02;
  if (res[0]!=0) res[0][4]=a09;
  a02=casadi_sq(a09);
  a02=(a02-a06);
  a03=casadi_sq(a03);
  a11=(a11*a03);
  a11=(a11/a15);
  a09=casadi_sq(a09);
  a09=casadi_sq(a09);
  a11=(a11*a09);
  a10=casadi_sq(a10);
  a10=casadi_sq(a10);
  a11=(a11*a10);
  a02=(a02+a11);
  a02=(a02/a06);
  if (res[0]!=0) res[0][5]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_forward_port_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_forward_port_force_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_forward_port_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_forward_port_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_forward_port_force_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_forward_port_force_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_forward_port_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_forward_port_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "force_over_ei";
    case 3: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_forward_port_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_forward_port_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_forward_port_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_forward_tip_force:(wrist_position[2],port_position[2],force_over_ei,length)->(out[6]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[3]? arg[3][0] : 0;
  a02=3.3333333333333331e-01;
  a03=arg[2]? arg[2][0] : 0;
  a02=(a02*a03);
  a04=2.5000000000000000e-01;
  a05=arg[1]? arg[1][0] : 0;
  a06=(a05-a00);
  a06=casadi_sq(a06);
  a07=arg[1]? arg[1][1] : 0;
  a08=arg[0]? arg[0][1] : 0;
  a09=(a07-a08);
  a09=casadi_sq(a09);
  a06=(a06+a09);
  a04=(a04*a06);
  a09=-1.1111111111111110e-01;
  a09=(a09*a06);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a10=sqrt(a06);
  a10=(a10-a01);
  a10=casadi_sq(a10);
  a10=casadi_sq(a10);
  a09=(a09*a10);
  a09=(a06+a09);
  a04=casadi_fmax(a04,a09);
  a09=sqrt(a04);
  a10=(a04-a06);
  a11=1.1111111111111110e-01;
  a12=casadi_sq(a03);
  a13=(a11*a12);
  a13=(a13*a04);
  a14=(a09-a01);
  a15=casadi_sq(a14);
  a15=casadi_sq(a15);
  a13=(a13*a15);
  a10=(a10+a13);
  a13=(2.*a09);
  a16=2.2222222222222221e-01;
  a17=(a16*a09);
  a17=(a17*a12);
  a17=(a17*a15);
  a13=(a13+a17);
  a17=4.4444444444444442e-01;
  a12=(a17*a12);
  a12=(a12*a04);
  a04=casadi_sq(a14);
  a14=(a14*a04);
  a12=(a12*a14);
  a13=(a13+a12);
  a10=(a10/a13);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a13=(a10-a06);
  a12=casadi_sq(a03);
  a14=(a11*a12);
  a14=(a14*a10);
  a04=(a09-a01);
  a15=casadi_sq(a04);
  a15=casadi_sq(a15);
  a14=(a14*a15);
  a13=(a13+a14);
  a14=(2.*a09);
  a18=(a16*a09);
  a18=(a18*a12);
  a18=(a18*a15);
  a14=(a14+a18);
  a12=(a17*a12);
  a12=(a12*a10);
  a10=casadi_sq(a04);
  a04=(a04*a10);
  a12=(a12*a04);
  a14=(a14+a12);
  a13=(a13/a14);
  a09=(a09-a13);
  a13=casadi_sq(a09);
  a14=(a13-a06);
  a12=casadi_sq(a03);
  a04=(a11*a12);
  a04=(a04*a13);
  a10=(a09-a01);
  a18=casadi_sq(a10);
  a18=casadi_sq(a18);
  a04=(a04*a18);
  a14=(a14+a04);
  a04=(2.*a09);
  a15=(a16*a09);
  a15=(a15*a12);
  a15=(a15*a18);
  a04=(a04+a15);
  a12=(a17*a12);
  a12=(a12*a13);
  a13=casadi_sq(a10);
  a10=(a10*a13);
  a12=(a12*a10);
  a04=(a04+a12);
  a14=(a14/a04);
  a09=(a09-a14);
  a14=casadi_sq(a09);
  a04=(a14-a06);
  a12=casadi_sq(a03);
  a10=(a11*a12);
  a10=(a10*a14);
  a13=(a09-a01);
  a15=casadi_sq(a13);
  a15=casadi_sq(a15);
  a10=(a10*a15);
  a04=(a04+a10);
  a10=(2.*a09);
  a18=(a16*a09);
  a18=(a18*a12);
  a18=(a18*a15);
  a10=(a10+a18);
  a12=(a17*a12);
  a12=(a12*a14);
  a14=casadi_sq(a13);
  a13=(a13*a14);
  a12=(a12*a13);
  a10=(a10+a12);
  a04=(a04/a10);
  a09=(a09-a04);
  a04=casadi_sq(a09);
  a10=(a04-a06);
  a12=casadi_sq(a03);
  a13=(a11*a12);
  a13=(a13*a04);
  a14=(a09-a01);
  a18=casadi_sq(a14);
  a18=casadi_sq(a18);
  a13=(a13*a18);
  a10=(a10+a13);
  a13=(2.*a09);
  a15=(a16*a09);
  a15=(a15*a12);
  a15=(a15*a18);
  a13=(a13+a15);
  a12=(a17*a12);
  a12=(a12*a04);
  a04=casadi_sq(a14);
  a14=(a14*a04);
  a12=(a12*a14);
  a13=(a13+a12);
  a10=(a10/a13);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a13=(a10-a06);
  a12=casadi_sq(a03);
  a14=(a11*a12);
  a14=(a14*a10);
  a04=(a09-a01);
  a15=casadi_sq(a04);
  a15=casadi_sq(a15);
  a14=(a14*a15);
  a13=(a13+a14);
  a14=(2.*a09);
  a18=(a16*a09);
  a18=(a18*a12);
  a18=(a18*a15);
  a14=(a14+a18);
  a12=(a17*a12);
  a12=(a12*a10);
  a10=casadi_sq(a04);
  a04=(a04*a10);
  a12=(a12*a04);
  a14=(a14+a12);
  a13=(a13/a14);
  a09=(a09-a13);
  a13=casadi_sq(a09);
  a14=(a13-a06);
  a12=casadi_sq(a03);
  a04=(a11*a12);
  a04=(a04*a13);
  a10=(a09-a01);
  a18=casadi_sq(a10);
  a18=casadi_sq(a18);
  a04=(a04*a18);
  a14=(a14+a04);
  a04=(2.*a09);
  a15=(a16*a09);
  a15=(a15*a12);
  a15=(a15*a18);
  a04=(a04+a15);
  a12=(a17*a12);
  a12=(a12*a13);
  a13=casadi_sq(a10);
  a10=(a10*a13);
  a12=(a12*a10);
  a04=(a04+a12);
  a14=(a14/a04);
  a09=(a09-a14);
  a14=casadi_sq(a09);
  a04=(a14-a06);
  a12=casadi_sq(a03);
  a10=(a11*a12);
  a10=(a10*a14);
  a13=(a09-a01);
  a15=casadi_sq(a13);
  a15=casadi_sq(a15);
  a10=(a10*a15);
  a04=(a04+a10);
  a10=(2.*a09);
  a16=(a16*a09);
  a16=(a16*a12);
  a16=(a16*a15);
  a10=(a10+a16);
  a17=(a17*a12);
  a17=(a17*a14);
  a14=casadi_sq(a13);
  a13=(a13*a14);
  a17=(a17*a13);
  a10=(a10+a17);
  a04=(a04/a10);
  a09=(a09-a04);
  a04=(a09-a01);
  a10=casadi_sq(a04);
  a02=(a02*a10);
  a02=atan(a02);
  a07=(a07-a08);
  a05=(a05-a00);
  a07=atan2(a07,a05);
  a05=(a02+a07);
  a10=cos(a05);
  a10=(a01*a10);
  a00=(a00+a10);
  if (res[0]!=0) res[0][0]=a00;
  a05=sin(a05);
  a05=(a01*a05);
  a08=(a08+a05);
  if (res[0]!=0) res[0][1]=a08;
  a08=1.6666666666666666e-01;
  a05=(a08*a03);
  a05=(a05*a01);
  a05=(a05/a09);
  a00=3.;
  a10=(a01-a09);
  a17=casadi_sq(a10);
  a00=(a00*a17);
  a13=-2.;
  a14=casadi_sq(a01);
  a17=(a17/a14);
  a13=(a13-a17);
  a13=(a01*a13);
  a13=(a13*a10);
  a00=(a00+a13);
  a05=(a05*a00);
  a05=atan(a05);
  a05=(a02-a05);
  a05=(a05+a07);
  if (res[0]!=0) res[0][2]=a05;
  a08=(a08*a03);
  a01=casadi_sq(a01);
  a08=(a08*a01);
  a08=(a08/a09);
  a01=1.;
  a01=(a01-a17);
  a08=(a08*a01);
  a08=(a08*a10);
  a08=atan(a08);
  a02=(a02-a08);
  a02=(a02+a07);
  if (res[0]!=0) res[0][3]=a02;
  if (res[0]!=0) res[0][4]=a09;
  a09=casadi_sq(a09);
  a02=(a09-a06);
  a03=casadi_sq(a03);
  a11=(a11*a03);
  a11=(a11*a09);
  a04=casadi_sq(a04);
  a04=casadi_sq(a04);
  a11=(a11*a04);
  a02=(a02+a11);
  a02=(a02/a06);
  if (res[0]!=0) res[0][5]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_forward_tip_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_forward_tip_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_forward_tip_force_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_forward_tip_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_forward_tip_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_forward_tip_force_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_forward_tip_force_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_forward_tip_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_forward_tip_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "force_over_ei";
    case 3: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_forward_tip_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_forward_tip_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_forward_tip_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_forward_tip_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_forward_tip_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_motion_error:(j_true[4],j_est[4])->(out[2]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=5.0000000000000000e-01;
  a01=arg[1]? arg[1][0] : 0;
  a02=arg[0]? arg[0][1] : 0;
  a03=(a01*a02);
  a04=arg[1]? arg[1][3] : 0;
  a05=(a01*a04);
  a06=arg[1]? arg[1][1] : 0;
  a07=arg[1]? arg[1][2] : 0;
  a08=(a06*a07);
  a05=(a05-a08);
  a03=(a03/a05);
  a08=arg[0]? arg[0][3] : 0;
  a09=(a07*a08);
  a09=(a09/a05);
  a03=(a03+a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=(a06*a10);
  a11=(a11/a05);
  a03=(a03-a11);
  a11=arg[0]? arg[0][2] : 0;
  a12=(a04*a11);
  a12=(a12/a05);
  a03=(a03-a12);
  a03=casadi_sq(a03);
  a13=2.;
  a14=(a06*a11);
  a14=(a14/a05);
  a13=(a13+a14);
  a07=(a07*a02);
  a07=(a07/a05);
  a13=(a13+a07);
  a14=(a01*a08);
  a14=(a14/a05);
  a13=(a13-a14);
  a04=(a04*a10);
  a04=(a04/a05);
  a13=(a13-a04);
  a13=casadi_sq(a13);
  a03=(a03+a13);
  a03=sqrt(a03);
  a03=(a00*a03);
  a08=(a01*a08);
  a08=(a08/a05);
  a08=(a08+a07);
  a11=(a06*a11);
  a11=(a11/a05);
  a08=(a08-a11);
  a08=(a08-a04);
  a08=casadi_sq(a08);
  a06=(a06*a10);
  a06=(a06/a05);
  a06=(a06+a09);
  a01=(a01*a02);
  a01=(a01/a05);
  a06=(a06-a01);
  a06=(a06-a12);
  a06=casadi_sq(a06);
  a08=(a08+a06);
  a08=sqrt(a08);
  a00=(a00*a08);
  a03=(a03+a00);
  if (res[0]!=0) res[0][0]=a03;
  if (res[0]!=0) res[0][1]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_motion_error(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_motion_error_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_motion_error_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_motion_error_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_motion_error_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_motion_error_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_motion_error_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_motion_error_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_motion_error_name_in(casadi_int i) {
  switch (i) {
    case 0: return "j_true";
    case 1: return "j_est";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_motion_error_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_motion_error_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_motion_error_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_motion_error_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_motion_error_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_beam_shape:(x_m,port_arc_length,port_force_over_ei,length)->(out[2]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=-1.6666666666666666e-01;
  a01=arg[2]? arg[2][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[3]? arg[3][0] : 0;
  a05=(a03*a04);
  a06=arg[1]? arg[1][0] : 0;
  a07=(a04-a06);
  a05=(a05*a07);
  a08=1.;
  a09=casadi_sq(a03);
  a10=casadi_sq(a04);
  a11=(a09/a10);
  a11=(a08-a11);
  a12=casadi_sq(a07);
  a12=(a12/a10);
  a11=(a11-a12);
  a05=(a05*a11);
  a11=0.;
  a13=(a06-a03);
  a11=(a11<=a13);
  a13=(!a11);
  a03=(a03-a06);
  a06=casadi_sq(a03);
  a06=(a03*a06);
  a13=(a13?a06:0);
  a05=(a05+a13);
  a02=(a02*a05);
  if (res[0]!=0) res[0][0]=a02;
  a00=(a00*a01);
  a11=(!a11);
  a01=3.;
  a03=casadi_sq(a03);
  a01=(a01*a03);
  a11=(a11?a01:0);
  a04=(a04*a07);
  a08=(a08-a12);
  a12=-3.;
  a12=(a12*a09);
  a12=(a12/a10);
  a08=(a08+a12);
  a04=(a04*a08);
  a11=(a11+a04);
  a00=(a00*a11);
  if (res[0]!=0) res[0][1]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_beam_shape(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_beam_shape_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_beam_shape_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_beam_shape_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_beam_shape_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_beam_shape_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_beam_shape_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_beam_shape_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_beam_shape_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x_m";
    case 1: return "port_arc_length";
    case 2: return "port_force_over_ei";
    case 3: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_beam_shape_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_beam_shape_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_beam_shape_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_beam_shape_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_beam_shape_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_predict_pinned:(wrist_pose[3],port_position[2],tip_force[2],ei,length,params[4])->(out[7]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[1]? arg[1][1] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a04=(a02-a03);
  a05=arg[1]? arg[1][0] : 0;
  a06=(a05-a00);
  a07=atan2(a04,a06);
  a08=cos(a07);
  a09=arg[5]? arg[5][3] : 0;
  a10=arg[5]? arg[5][2] : 0;
  a11=arg[3]? arg[3][0] : 0;
  a11=(a10*a11);
  a09=(a09*a11);
  a12=arg[2]? arg[2][1] : 0;
  a12=(a12/a11);
  a13=(a12*a08);
  a14=arg[2]? arg[2][0] : 0;
  a14=(a14/a11);
  a15=sin(a07);
  a16=(a14*a15);
  a13=(a13-a16);
  a13=(a13*a01);
  a16=arg[5]? arg[5][0] : 0;
  a16=(a16/a11);
  a11=cos(a07);
  a11=(a16*a11);
  a17=casadi_sq(a01);
  a18=(a11*a17);
  a19=2.;
  a18=(a18/a19);
  a13=(a13-a18);
  a06=casadi_sq(a06);
  a04=casadi_sq(a04);
  a06=(a06+a04);
  a04=sqrt(a06);
  a13=(a13/a04);
  a18=(a13/a04);
  a20=(a09*a18);
  a21=(a08*a20);
  a22=(a08*a21);
  a20=(a15*a20);
  a23=(a15*a20);
  a22=(a22+a23);
  a23=-1.6666666666666666e-01;
  a24=(a23*a13);
  a25=1.;
  a26=casadi_sq(a01);
  a27=(a06/a26);
  a27=(a25-a27);
  a28=(a01-a04);
  a29=casadi_sq(a28);
  a29=(a29/a26);
  a27=(a27-a29);
  a29=(a28*a01);
  a30=(a04*a01);
  a29=(a29-a30);
  a29=(a27*a29);
  a30=(a30*a28);
  a28=(2.*a28);
  a28=(a28/a26);
  a31=(2.*a04);
  a32=(a31/a26);
  a28=(a28-a32);
  a28=(a30*a28);
  a29=(a29+a28);
  a29=(a24*a29);
  a30=(a30*a27);
  a18=(a23*a18);
  a18=(a30*a18);
  a29=(a29-a18);
  a18=(a04*a06);
  a27=casadi_sq(a01);
  a27=(a01*a27);
  a18=(a18+a27);
  a28=-2.;
  a32=(a28*a01);
  a33=(a32*a06);
  a18=(a18+a33);
  a33=4.1666666666666664e-02;
  a11=(a33*a11);
  a34=(a18*a11);
  a11=(a11*a04);
  a35=(2.*a04);
  a35=(a04*a35);
  a06=(a06+a35);
  a31=(a32*a31);
  a06=(a06+a31);
  a06=(a11*a06);
  a34=(a34+a06);
  a29=(a29-a34);
  a22=(a22+a29);
  a29=cos(a07);
  a20=(a29*a20);
  a34=sin(a07);
  a21=(a34*a21);
  a20=(a20-a21);
  a21=-1.;
  a20=(a20+a21);
  a06=5.0000000000000000e-01;
  a31=sin(a07);
  a31=(a16*a31);
  a35=(a17*a31);
  a35=(a06*a35);
  a36=sin(a07);
  a37=(a12*a36);
  a38=cos(a07);
  a39=(a14*a38);
  a37=(a37+a39);
  a37=(a01*a37);
  a35=(a35-a37);
  a35=(a35/a04);
  a37=(a09*a35);
  a39=(a08*a37);
  a13=(a13*a09);
  a40=(a13*a36);
  a39=(a39-a40);
  a40=(a08*a39);
  a41=(a13*a08);
  a41=(a02+a41);
  a41=(a41-a03);
  a36=(a41*a36);
  a40=(a40-a36);
  a36=(a13*a15);
  a36=(a05-a36);
  a36=(a36-a00);
  a42=(a36*a38);
  a37=(a15*a37);
  a13=(a13*a38);
  a37=(a37+a13);
  a13=(a15*a37);
  a42=(a42-a13);
  a40=(a40-a42);
  a35=(a23*a35);
  a35=(a30*a35);
  a31=(a33*a31);
  a31=(a04*a31);
  a31=(a18*a31);
  a35=(a35+a31);
  a40=(a40-a35);
  a35=(a20*a40);
  a39=(a34*a39);
  a31=cos(a07);
  a31=(a41*a31);
  a39=(a39+a31);
  a37=(a29*a37);
  a31=sin(a07);
  a31=(a36*a31);
  a37=(a37+a31);
  a39=(a39-a37);
  a37=(a39*a22);
  a35=(a35+a37);
  a22=(a22/a35);
  a29=(a36*a29);
  a34=(a41*a34);
  a29=(a29+a34);
  a29=(a29-a04);
  a22=(a22*a29);
  a20=(a20/a35);
  a41=(a41*a08);
  a36=(a36*a15);
  a41=(a41-a36);
  a24=(a24*a30);
  a11=(a11*a18);
  a24=(a24-a11);
  a41=(a41-a24);
  a20=(a20*a41);
  a22=(a22+a20);
  a07=(a07-a22);
  a22=cos(a07);
  a20=(a12*a22);
  a24=sin(a07);
  a11=(a14*a24);
  a20=(a20-a11);
  a20=(a20*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a18=(a11*a17);
  a18=(a18/a19);
  a20=(a20-a18);
  a40=(a40/a35);
  a40=(a40*a29);
  a39=(a39/a35);
  a39=(a39*a41);
  a40=(a40-a39);
  a40=(a04-a40);
  a20=(a20/a40);
  a39=(a20/a40);
  a41=(a09*a39);
  a35=(a22*a41);
  a29=(a22*a35);
  a41=(a24*a41);
  a18=(a24*a41);
  a29=(a29+a18);
  a18=(a23*a20);
  a30=casadi_sq(a40);
  a36=(a30/a26);
  a36=(a25-a36);
  a15=(a01-a40);
  a08=casadi_sq(a15);
  a08=(a08/a26);
  a36=(a36-a08);
  a08=(a15*a01);
  a34=(a40*a01);
  a08=(a08-a34);
  a08=(a36*a08);
  a34=(a34*a15);
  a15=(2.*a15);
  a15=(a15/a26);
  a37=(2.*a40);
  a31=(a37/a26);
  a15=(a15-a31);
  a15=(a34*a15);
  a08=(a08+a15);
  a08=(a18*a08);
  a34=(a34*a36);
  a39=(a23*a39);
  a39=(a34*a39);
  a08=(a08-a39);
  a39=casadi_sq(a40);
  a36=(a40*a39);
  a36=(a36+a27);
  a30=(a32*a30);
  a36=(a36+a30);
  a11=(a33*a11);
  a30=(a36*a11);
  a11=(a11*a40);
  a15=(2.*a40);
  a15=(a40*a15);
  a39=(a39+a15);
  a37=(a32*a37);
  a39=(a39+a37);
  a39=(a11*a39);
  a30=(a30+a39);
  a08=(a08-a30);
  a29=(a29+a08);
  a08=cos(a07);
  a41=(a08*a41);
  a30=sin(a07);
  a35=(a30*a35);
  a41=(a41-a35);
  a41=(a41+a21);
  a35=sin(a07);
  a35=(a16*a35);
  a39=(a17*a35);
  a39=(a06*a39);
  a37=sin(a07);
  a15=(a12*a37);
  a31=cos(a07);
  a42=(a14*a31);
  a15=(a15+a42);
  a15=(a01*a15);
  a39=(a39-a15);
  a39=(a39/a40);
  a15=(a09*a39);
  a42=(a22*a15);
  a20=(a20*a09);
  a13=(a20*a37);
  a42=(a42-a13);
  a13=(a22*a42);
  a38=(a20*a22);
  a38=(a02+a38);
  a38=(a38-a03);
  a37=(a38*a37);
  a13=(a13-a37);
  a37=(a20*a24);
  a37=(a05-a37);
  a37=(a37-a00);
  a43=(a37*a31);
  a15=(a24*a15);
  a20=(a20*a31);
  a15=(a15+a20);
  a20=(a24*a15);
  a43=(a43-a20);
  a13=(a13-a43);
  a39=(a23*a39);
  a39=(a34*a39);
  a35=(a33*a35);
  a35=(a40*a35);
  a35=(a36*a35);
  a39=(a39+a35);
  a13=(a13-a39);
  a39=(a41*a13);
  a42=(a30*a42);
  a35=cos(a07);
  a35=(a38*a35);
  a42=(a42+a35);
  a15=(a08*a15);
  a35=sin(a07);
  a35=(a37*a35);
  a15=(a15+a35);
  a42=(a42-a15);
  a15=(a42*a29);
  a39=(a39+a15);
  a29=(a29/a39);
  a08=(a37*a08);
  a30=(a38*a30);
  a08=(a08+a30);
  a08=(a08-a40);
  a29=(a29*a08);
  a41=(a41/a39);
  a38=(a38*a22);
  a37=(a37*a24);
  a38=(a38-a37);
  a18=(a18*a34);
  a11=(a11*a36);
  a18=(a18-a11);
  a38=(a38-a18);
  a41=(a41*a38);
  a29=(a29+a41);
  a07=(a07-a29);
  a29=cos(a07);
  a41=(a12*a29);
  a18=sin(a07);
  a11=(a14*a18);
  a41=(a41-a11);
  a41=(a41*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a36=(a11*a17);
  a36=(a36/a19);
  a41=(a41-a36);
  a13=(a13/a39);
  a13=(a13*a08);
  a42=(a42/a39);
  a42=(a42*a38);
  a13=(a13-a42);
  a40=(a40-a13);
  a41=(a41/a40);
  a13=(a41/a40);
  a42=(a09*a13);
  a38=(a29*a42);
  a39=(a29*a38);
  a42=(a18*a42);
  a08=(a18*a42);
  a39=(a39+a08);
  a08=(a23*a41);
  a36=casadi_sq(a40);
  a34=(a36/a26);
  a34=(a25-a34);
  a37=(a01-a40);
  a24=casadi_sq(a37);
  a24=(a24/a26);
  a34=(a34-a24);
  a24=(a37*a01);
  a22=(a40*a01);
  a24=(a24-a22);
  a24=(a34*a24);
  a22=(a22*a37);
  a37=(2.*a37);
  a37=(a37/a26);
  a30=(2.*a40);
  a15=(a30/a26);
  a37=(a37-a15);
  a37=(a22*a37);
  a24=(a24+a37);
  a24=(a08*a24);
  a22=(a22*a34);
  a13=(a23*a13);
  a13=(a22*a13);
  a24=(a24-a13);
  a13=casadi_sq(a40);
  a34=(a40*a13);
  a34=(a34+a27);
  a36=(a32*a36);
  a34=(a34+a36);
  a11=(a33*a11);
  a36=(a34*a11);
  a11=(a11*a40);
  a37=(2.*a40);
  a37=(a40*a37);
  a13=(a13+a37);
  a30=(a32*a30);
  a13=(a13+a30);
  a13=(a11*a13);
  a36=(a36+a13);
  a24=(a24-a36);
  a39=(a39+a24);
  a24=cos(a07);
  a42=(a24*a42);
  a36=sin(a07);
  a38=(a36*a38);
  a42=(a42-a38);
  a42=(a42+a21);
  a38=sin(a07);
  a38=(a16*a38);
  a13=(a17*a38);
  a13=(a06*a13);
  a30=sin(a07);
  a37=(a12*a30);
  a15=cos(a07);
  a35=(a14*a15);
  a37=(a37+a35);
  a37=(a01*a37);
  a13=(a13-a37);
  a13=(a13/a40);
  a37=(a09*a13);
  a35=(a29*a37);
  a41=(a41*a09);
  a43=(a41*a30);
  a35=(a35-a43);
  a43=(a29*a35);
  a20=(a41*a29);
  a20=(a02+a20);
  a20=(a20-a03);
  a30=(a20*a30);
  a43=(a43-a30);
  a30=(a41*a18);
  a30=(a05-a30);
  a30=(a30-a00);
  a31=(a30*a15);
  a37=(a18*a37);
  a41=(a41*a15);
  a37=(a37+a41);
  a41=(a18*a37);
  a31=(a31-a41);
  a43=(a43-a31);
  a13=(a23*a13);
  a13=(a22*a13);
  a38=(a33*a38);
  a38=(a40*a38);
  a38=(a34*a38);
  a13=(a13+a38);
  a43=(a43-a13);
  a13=(a42*a43);
  a35=(a36*a35);
  a38=cos(a07);
  a38=(a20*a38);
  a35=(a35+a38);
  a37=(a24*a37);
  a38=sin(a07);
  a38=(a30*a38);
  a37=(a37+a38);
  a35=(a35-a37);
  a37=(a35*a39);
  a13=(a13+a37);
  a39=(a39/a13);
  a24=(a30*a24);
  a36=(a20*a36);
  a24=(a24+a36);
  a24=(a24-a40);
  a39=(a39*a24);
  a42=(a42/a13);
  a20=(a20*a29);
  a30=(a30*a18);
  a20=(a20-a30);
  a08=(a08*a22);
  a11=(a11*a34);
  a08=(a08-a11);
  a20=(a20-a08);
  a42=(a42*a20);
  a39=(a39+a42);
  a07=(a07-a39);
  a39=cos(a07);
  a42=(a12*a39);
  a08=sin(a07);
  a11=(a14*a08);
  a42=(a42-a11);
  a42=(a42*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a34=(a11*a17);
  a34=(a34/a19);
  a42=(a42-a34);
  a43=(a43/a13);
  a43=(a43*a24);
  a35=(a35/a13);
  a35=(a35*a20);
  a43=(a43-a35);
  a40=(a40-a43);
  a42=(a42/a40);
  a43=(a42/a40);
  a35=(a09*a43);
  a20=(a39*a35);
  a13=(a39*a20);
  a35=(a08*a35);
  a24=(a08*a35);
  a13=(a13+a24);
  a24=(a23*a42);
  a34=casadi_sq(a40);
  a22=(a34/a26);
  a22=(a25-a22);
  a30=(a01-a40);
  a18=casadi_sq(a30);
  a18=(a18/a26);
  a22=(a22-a18);
  a18=(a30*a01);
  a29=(a40*a01);
  a18=(a18-a29);
  a18=(a22*a18);
  a29=(a29*a30);
  a30=(2.*a30);
  a30=(a30/a26);
  a36=(2.*a40);
  a37=(a36/a26);
  a30=(a30-a37);
  a30=(a29*a30);
  a18=(a18+a30);
  a18=(a24*a18);
  a29=(a29*a22);
  a43=(a23*a43);
  a43=(a29*a43);
  a18=(a18-a43);
  a43=casadi_sq(a40);
  a22=(a40*a43);
  a22=(a22+a27);
  a34=(a32*a34);
  a22=(a22+a34);
  a11=(a33*a11);
  a34=(a22*a11);
  a11=(a11*a40);
  a30=(2.*a40);
  a30=(a40*a30);
  a43=(a43+a30);
  a36=(a32*a36);
  a43=(a43+a36);
  a43=(a11*a43);
  a34=(a34+a43);
  a18=(a18-a34);
  a13=(a13+a18);
  a18=cos(a07);
  a35=(a18*a35);
  a34=sin(a07);
  a20=(a34*a20);
  a35=(a35-a20);
  a35=(a35+a21);
  a20=sin(a07);
  a20=(a16*a20);
  a43=(a17*a20);
  a43=(a06*a43);
  a36=sin(a07);
  a30=(a12*a36);
  a37=cos(a07);
  a38=(a14*a37);
  a30=(a30+a38);
  a30=(a01*a30);
  a43=(a43-a30);
  a43=(a43/a40);
  a30=(a09*a43);
  a38=(a39*a30);
  a42=(a42*a09);
  a31=(a42*a36);
  a38=(a38-a31);
  a31=(a39*a38);
  a41=(a42*a39);
  a41=(a02+a41);
  a41=(a41-a03);
  a36=(a41*a36);
  a31=(a31-a36);
  a36=(a42*a08);
  a36=(a05-a36);
  a36=(a36-a00);
  a15=(a36*a37);
  a30=(a08*a30);
  a42=(a42*a37);
  a30=(a30+a42);
  a42=(a08*a30);
  a15=(a15-a42);
  a31=(a31-a15);
  a43=(a23*a43);
  a43=(a29*a43);
  a20=(a33*a20);
  a20=(a40*a20);
  a20=(a22*a20);
  a43=(a43+a20);
  a31=(a31-a43);
  a43=(a35*a31);
  a38=(a34*a38);
  a20=cos(a07);
  a20=(a41*a20);
  a38=(a38+a20);
  a30=(a18*a30);
  a20=sin(a07);
  a20=(a36*a20);
  a30=(a30+a20);
  a38=(a38-a30);
  a30=(a38*a13);
  a43=(a43+a30);
  a13=(a13/a43);
  a18=(a36*a18);
  a34=(a41*a34);
  a18=(a18+a34);
  a18=(a18-a40);
  a13=(a13*a18);
  a35=(a35/a43);
  a41=(a41*a39);
  a36=(a36*a08);
  a41=(a41-a36);
  a24=(a24*a29);
  a11=(a11*a22);
  a24=(a24-a11);
  a41=(a41-a24);
  a35=(a35*a41);
  a13=(a13+a35);
  a07=(a07-a13);
  a13=cos(a07);
  a35=(a12*a13);
  a24=sin(a07);
  a11=(a14*a24);
  a35=(a35-a11);
  a35=(a35*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a22=(a11*a17);
  a22=(a22/a19);
  a35=(a35-a22);
  a31=(a31/a43);
  a31=(a31*a18);
  a38=(a38/a43);
  a38=(a38*a41);
  a31=(a31-a38);
  a40=(a40-a31);
  a35=(a35/a40);
  a31=(a35/a40);
  a38=(a09*a31);
  a41=(a13*a38);
  a43=(a13*a41);
  a38=(a24*a38);
  a18=(a24*a38);
  a43=(a43+a18);
  a18=(a23*a35);
  a22=casadi_sq(a40);
  a29=(a22/a26);
  a29=(a25-a29);
  a36=(a01-a40);
  a08=casadi_sq(a36);
  a08=(a08/a26);
  a29=(a29-a08);
  a08=(a36*a01);
  a39=(a40*a01);
  a08=(a08-a39);
  a08=(a29*a08);
  a39=(a39*a36);
  a36=(2.*a36);
  a36=(a36/a26);
  a34=(2.*a40);
  a30=(a34/a26);
  a36=(a36-a30);
  a36=(a39*a36);
  a08=(a08+a36);
  a08=(a18*a08);
  a39=(a39*a29);
  a31=(a23*a31);
  a31=(a39*a31);
  a08=(a08-a31);
  a31=casadi_sq(a40);
  a29=(a40*a31);
  a29=(a29+a27);
  a22=(a32*a22);
  a29=(a29+a22);
  a11=(a33*a11);
  a22=(a29*a11);
  a11=(a11*a40);
  a36=(2.*a40);
  a36=(a40*a36);
  a31=(a31+a36);
  a34=(a32*a34);
  a31=(a31+a34);
  a31=(a11*a31);
  a22=(a22+a31);
  a08=(a08-a22);
  a43=(a43+a08);
  a08=cos(a07);
  a38=(a08*a38);
  a22=sin(a07);
  a41=(a22*a41);
  a38=(a38-a41);
  a38=(a38+a21);
  a41=sin(a07);
  a41=(a16*a41);
  a31=(a17*a41);
  a31=(a06*a31);
  a34=sin(a07);
  a36=(a12*a34);
  a30=cos(a07);
  a20=(a14*a30);
  a36=(a36+a20);
  a36=(a01*a36);
  a31=(a31-a36);
  a31=(a31/a40);
  a36=(a09*a31);
  a20=(a13*a36);
  a35=(a35*a09);
  a15=(a35*a34);
  a20=(a20-a15);
  a15=(a13*a20);
  a42=(a35*a13);
  a42=(a02+a42);
  a42=(a42-a03);
  a34=(a42*a34);
  a15=(a15-a34);
  a34=(a35*a24);
  a34=(a05-a34);
  a34=(a34-a00);
  a37=(a34*a30);
  a36=(a24*a36);
  a35=(a35*a30);
  a36=(a36+a35);
  a35=(a24*a36);
  a37=(a37-a35);
  a15=(a15-a37);
  a31=(a23*a31);
  a31=(a39*a31);
  a41=(a33*a41);
  a41=(a40*a41);
  a41=(a29*a41);
  a31=(a31+a41);
  a15=(a15-a31);
  a31=(a38*a15);
  a20=(a22*a20);
  a41=cos(a07);
  a41=(a42*a41);
  a20=(a20+a41);
  a36=(a08*a36);
  a41=sin(a07);
  a41=(a34*a41);
  a36=(a36+a41);
  a20=(a20-a36);
  a36=(a20*a43);
  a31=(a31+a36);
  a43=(a43/a31);
  a08=(a34*a08);
  a22=(a42*a22);
  a08=(a08+a22);
  a08=(a08-a40);
  a43=(a43*a08);
  a38=(a38/a31);
  a42=(a42*a13);
  a34=(a34*a24);
  a42=(a42-a34);
  a18=(a18*a39);
  a11=(a11*a29);
  a18=(a18-a11);
  a42=(a42-a18);
  a38=(a38*a42);
  a43=(a43+a38);
  a07=(a07-a43);
  a43=cos(a07);
  a38=(a12*a43);
  a18=sin(a07);
  a11=(a14*a18);
  a38=(a38-a11);
  a38=(a38*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a29=(a11*a17);
  a29=(a29/a19);
  a38=(a38-a29);
  a15=(a15/a31);
  a15=(a15*a08);
  a20=(a20/a31);
  a20=(a20*a42);
  a15=(a15-a20);
  a40=(a40-a15);
  a38=(a38/a40);
  a15=(a38/a40);
  a20=(a09*a15);
  a42=(a43*a20);
  a31=(a43*a42);
  a20=(a18*a20);
  a08=(a18*a20);
  a31=(a31+a08);
  a08=(a23*a38);
  a29=casadi_sq(a40);
  a39=(a29/a26);
  a39=(a25-a39);
  a34=(a01-a40);
  a24=casadi_sq(a34);
  a24=(a24/a26);
  a39=(a39-a24);
  a24=(a34*a01);
  a13=(a40*a01);
  a24=(a24-a13);
  a24=(a39*a24);
  a13=(a13*a34);
  a34=(2.*a34);
  a34=(a34/a26);
  a22=(2.*a40);
  a36=(a22/a26);
  a34=(a34-a36);
  a34=(a13*a34);
  a24=(a24+a34);
  a24=(a08*a24);
  a13=(a13*a39);
  a15=(a23*a15);
  a15=(a13*a15);
  a24=(a24-a15);
  a15=casadi_sq(a40);
  a39=(a40*a15);
  a39=(a39+a27);
  a29=(a32*a29);
  a39=(a39+a29);
  a11=(a33*a11);
  a29=(a39*a11);
  a11=(a11*a40);
  a34=(2.*a40);
  a34=(a40*a34);
  a15=(a15+a34);
  a22=(a32*a22);
  a15=(a15+a22);
  a15=(a11*a15);
  a29=(a29+a15);
  a24=(a24-a29);
  a31=(a31+a24);
  a24=cos(a07);
  a20=(a24*a20);
  a29=sin(a07);
  a42=(a29*a42);
  a20=(a20-a42);
  a20=(a20+a21);
  a42=sin(a07);
  a42=(a16*a42);
  a15=(a17*a42);
  a15=(a06*a15);
  a22=sin(a07);
  a34=(a12*a22);
  a36=cos(a07);
  a41=(a14*a36);
  a34=(a34+a41);
  a34=(a01*a34);
  a15=(a15-a34);
  a15=(a15/a40);
  a34=(a09*a15);
  a41=(a43*a34);
  a38=(a38*a09);
  a37=(a38*a22);
  a41=(a41-a37);
  a37=(a43*a41);
  a35=(a38*a43);
  a35=(a02+a35);
  a35=(a35-a03);
  a22=(a35*a22);
  a37=(a37-a22);
  a22=(a38*a18);
  a22=(a05-a22);
  a22=(a22-a00);
  a30=(a22*a36);
  a34=(a18*a34);
  a38=(a38*a36);
  a34=(a34+a38);
  a38=(a18*a34);
  a30=(a30-a38);
  a37=(a37-a30);
  a15=(a23*a15);
  a15=(a13*a15);
  a42=(a33*a42);
  a42=(a40*a42);
  a42=(a39*a42);
  a15=(a15+a42);
  a37=(a37-a15);
  a15=(a20*a37);
  a41=(a29*a41);
  a42=cos(a07);
  a42=(a35*a42);
  a41=(a41+a42);
  a34=(a24*a34);
  a42=sin(a07);
  a42=(a22*a42);
  a34=(a34+a42);
  a41=(a41-a34);
  a34=(a41*a31);
  a15=(a15+a34);
  a31=(a31/a15);
  a24=(a22*a24);
  a29=(a35*a29);
  a24=(a24+a29);
  a24=(a24-a40);
  a31=(a31*a24);
  a20=(a20/a15);
  a35=(a35*a43);
  a22=(a22*a18);
  a35=(a35-a22);
  a08=(a08*a13);
  a11=(a11*a39);
  a08=(a08-a11);
  a35=(a35-a08);
  a20=(a20*a35);
  a31=(a31+a20);
  a07=(a07-a31);
  a31=cos(a07);
  a20=(a12*a31);
  a08=sin(a07);
  a11=(a14*a08);
  a20=(a20-a11);
  a20=(a20*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a39=(a11*a17);
  a39=(a39/a19);
  a20=(a20-a39);
  a37=(a37/a15);
  a37=(a37*a24);
  a41=(a41/a15);
  a41=(a41*a35);
  a37=(a37-a41);
  a40=(a40-a37);
  a20=(a20/a40);
  a37=(a20/a40);
  a41=(a09*a37);
  a35=(a31*a41);
  a15=(a31*a35);
  a41=(a08*a41);
  a24=(a08*a41);
  a15=(a15+a24);
  a24=(a23*a20);
  a39=casadi_sq(a40);
  a13=(a39/a26);
  a13=(a25-a13);
  a22=(a01-a40);
  a18=casadi_sq(a22);
  a18=(a18/a26);
  a13=(a13-a18);
  a18=(a22*a01);
  a43=(a40*a01);
  a18=(a18-a43);
  a18=(a13*a18);
  a43=(a43*a22);
  a22=(2.*a22);
  a22=(a22/a26);
  a29=(2.*a40);
  a34=(a29/a26);
  a22=(a22-a34);
  a22=(a43*a22);
  a18=(a18+a22);
  a18=(a24*a18);
  a43=(a43*a13);
  a37=(a23*a37);
  a37=(a43*a37);
  a18=(a18-a37);
  a37=casadi_sq(a40);
  a13=(a40*a37);
  a13=(a13+a27);
  a39=(a32*a39);
  a13=(a13+a39);
  a11=(a33*a11);
  a39=(a13*a11);
  a11=(a11*a40);
  a22=(2.*a40);
  a22=(a40*a22);
  a37=(a37+a22);
  a29=(a32*a29);
  a37=(a37+a29);
  a37=(a11*a37);
  a39=(a39+a37);
  a18=(a18-a39);
  a15=(a15+a18);
  a18=cos(a07);
  a41=(a18*a41);
  a39=sin(a07);
  a35=(a39*a35);
  a41=(a41-a35);
  a41=(a41+a21);
  a35=sin(a07);
  a35=(a16*a35);
  a37=(a17*a35);
  a37=(a06*a37);
  a29=sin(a07);
  a22=(a12*a29);
  a34=cos(a07);
  a42=(a14*a34);
  a22=(a22+a42);
  a22=(a01*a22);
  a37=(a37-a22);
  a37=(a37/a40);
  a22=(a09*a37);
  a42=(a31*a22);
  a20=(a20*a09);
  a30=(a20*a29);
  a42=(a42-a30);
  a30=(a31*a42);
  a38=(a20*a31);
  a38=(a02+a38);
  a38=(a38-a03);
  a29=(a38*a29);
  a30=(a30-a29);
  a29=(a20*a08);
  a29=(a05-a29);
  a29=(a29-a00);
  a36=(a29*a34);
  a22=(a08*a22);
  a20=(a20*a34);
  a22=(a22+a20);
  a20=(a08*a22);
  a36=(a36-a20);
  a30=(a30-a36);
  a37=(a23*a37);
  a37=(a43*a37);
  a35=(a33*a35);
  a35=(a40*a35);
  a35=(a13*a35);
  a37=(a37+a35);
  a30=(a30-a37);
  a37=(a41*a30);
  a42=(a39*a42);
  a35=cos(a07);
  a35=(a38*a35);
  a42=(a42+a35);
  a22=(a18*a22);
  a35=sin(a07);
  a35=(a29*a35);
  a22=(a22+a35);
  a42=(a42-a22);
  a22=(a42*a15);
  a37=(a37+a22);
  a15=(a15/a37);
  a18=(a29*a18);
  a39=(a38*a39);
  a18=(a18+a39);
  a18=(a18-a40);
  a15=(a15*a18);
  a41=(a41/a37);
  a38=(a38*a31);
  a29=(a29*a08);
  a38=(a38-a29);
  a24=(a24*a43);
  a11=(a11*a13);
  a24=(a24-a11);
  a38=(a38-a24);
  a41=(a41*a38);
  a15=(a15+a41);
  a07=(a07-a15);
  a15=cos(a07);
  a41=(a12*a15);
  a24=sin(a07);
  a11=(a14*a24);
  a41=(a41-a11);
  a41=(a41*a01);
  a11=cos(a07);
  a11=(a16*a11);
  a13=(a11*a17);
  a13=(a13/a19);
  a41=(a41-a13);
  a30=(a30/a37);
  a30=(a30*a18);
  a42=(a42/a37);
  a42=(a42*a38);
  a30=(a30-a42);
  a40=(a40-a30);
  a41=(a41/a40);
  a30=(a41/a40);
  a42=(a09*a30);
  a38=(a15*a42);
  a37=(a15*a38);
  a42=(a24*a42);
  a18=(a24*a42);
  a37=(a37+a18);
  a18=(a23*a41);
  a13=casadi_sq(a40);
  a43=(a13/a26);
  a43=(a25-a43);
  a29=(a01-a40);
  a08=casadi_sq(a29);
  a08=(a08/a26);
  a43=(a43-a08);
  a08=(a29*a01);
  a31=(a40*a01);
  a08=(a08-a31);
  a08=(a43*a08);
  a31=(a31*a29);
  a29=(2.*a29);
  a29=(a29/a26);
  a39=(2.*a40);
  a22=(a39/a26);
  a29=(a29-a22);
  a29=(a31*a29);
  a08=(a08+a29);
  a08=(a18*a08);
  a31=(a31*a43);
  a30=(a23*a30);
  a30=(a31*a30);
  a08=(a08-a30);
  a30=casadi_sq(a40);
  a43=(a40*a30);
  a43=(a43+a27);
  a13=(a32*a13);
  a43=(a43+a13);
  a11=(a33*a11);
  a13=(a43*a11);
  a11=(a11*a40);
  a29=(2.*a40);
  a29=(a40*a29);
  a30=(a30+a29);
  a39=(a32*a39);
  a30=(a30+a39);
  a30=(a11*a30);
  a13=(a13+a30);
  a08=(a08-a13);
  a37=(a37+a08);
  a08=cos(a07);
  a42=(a08*a42);
  a13=sin(a07);
  a38=(a13*a38);
  a42=(a42-a38);
  a42=(a42+a21);
  a21=sin(a07);
  a21=(a16*a21);
  a38=(a17*a21);
  a06=(a06*a38);
  a38=sin(a07);
  a30=(a12*a38);
  a39=cos(a07);
  a29=(a14*a39);
  a30=(a30+a29);
  a30=(a01*a30);
  a06=(a06-a30);
  a06=(a06/a40);
  a30=(a09*a06);
  a29=(a15*a30);
  a41=(a41*a09);
  a22=(a41*a38);
  a29=(a29-a22);
  a22=(a15*a29);
  a35=(a41*a15);
  a35=(a02+a35);
  a35=(a35-a03);
  a38=(a35*a38);
  a22=(a22-a38);
  a38=(a41*a24);
  a38=(a05-a38);
  a38=(a38-a00);
  a36=(a38*a39);
  a30=(a24*a30);
  a41=(a41*a39);
  a30=(a30+a41);
  a41=(a24*a30);
  a36=(a36-a41);
  a22=(a22-a36);
  a06=(a23*a06);
  a06=(a31*a06);
  a21=(a33*a21);
  a21=(a40*a21);
  a21=(a43*a21);
  a06=(a06+a21);
  a22=(a22-a06);
  a06=(a42*a22);
  a29=(a13*a29);
  a21=cos(a07);
  a21=(a35*a21);
  a29=(a29+a21);
  a30=(a08*a30);
  a21=sin(a07);
  a21=(a38*a21);
  a30=(a30+a21);
  a29=(a29-a30);
  a30=(a29*a37);
  a06=(a06+a30);
  a37=(a37/a06);
  a08=(a38*a08);
  a13=(a35*a13);
  a08=(a08+a13);
  a08=(a08-a40);
  a37=(a37*a08);
  a42=(a42/a06);
  a35=(a35*a15);
  a38=(a38*a24);
  a35=(a35-a38);
  a18=(a18*a31);
  a11=(a11*a43);
  a18=(a18-a11);
  a35=(a35-a18);
  a42=(a42*a35);
  a37=(a37+a42);
  a07=(a07-a37);
  a37=cos(a07);
  a37=(a12*a37);
  a42=sin(a07);
  a42=(a14*a42);
  a37=(a37-a42);
  a37=(a37*a01);
  a42=cos(a07);
  a42=(a16*a42);
  a18=casadi_sq(a01);
  a18=(a42*a18);
  a18=(a18/a19);
  a37=(a37-a18);
  a22=(a22/a06);
  a22=(a22*a08);
  a29=(a29/a06);
  a29=(a29*a35);
  a22=(a22-a29);
  a40=(a40-a22);
  a37=(a37/a40);
  a22=(a23*a37);
  a29=0.;
  a35=(a40-a01);
  a35=(a29<=a35);
  a35=(!a35);
  a06=(a01-a40);
  a08=casadi_sq(a06);
  a06=(a06*a08);
  a35=(a35?a06:0);
  a06=casadi_sq(a01);
  a08=(a01-a40);
  a06=(a06*a08);
  a08=casadi_sq(a08);
  a18=casadi_sq(a01);
  a08=(a08/a18);
  a06=(a06*a08);
  a35=(a35-a06);
  a22=(a22*a35);
  a35=(a33*a42);
  a35=(a35*a01);
  a06=casadi_sq(a01);
  a06=(a01*a06);
  a08=casadi_sq(a01);
  a08=(a01*a08);
  a06=(a06+a08);
  a08=(a28*a01);
  a18=casadi_sq(a01);
  a08=(a08*a18);
  a06=(a06+a08);
  a35=(a35*a06);
  a22=(a22-a35);
  a22=atan2(a22,a01);
  a22=(a07+a22);
  a35=cos(a22);
  a35=(a01*a35);
  a35=(a00+a35);
  if (res[0]!=0) res[0][0]=a35;
  a22=sin(a22);
  a22=(a01*a22);
  a22=(a03+a22);
  if (res[0]!=0) res[0][1]=a22;
  a22=(a23*a37);
  a35=casadi_sq(a01);
  a06=(a28*a35);
  a06=(a06/a01);
  a08=(a01-a40);
  a06=(a06*a08);
  a18=(a01*a08);
  a08=casadi_sq(a08);
  a11=casadi_sq(a01);
  a08=(a08/a11);
  a18=(a18*a08);
  a06=(a06-a18);
  a18=(a40-a01);
  a18=(a29<=a18);
  a18=(!a18);
  a08=3.;
  a11=(a01-a40);
  a11=casadi_sq(a11);
  a11=(a08*a11);
  a18=(a18?a11:0);
  a06=(a06+a18);
  a22=(a22*a06);
  a06=(a33*a42);
  a18=casadi_sq(a01);
  a18=(a01*a18);
  a11=casadi_sq(a01);
  a11=(a01*a11);
  a18=(a18+a11);
  a28=(a28*a01);
  a28=(a28*a35);
  a18=(a18+a28);
  a06=(a06*a18);
  a22=(a22-a06);
  a06=(a33*a42);
  a06=(a06*a01);
  a35=(a08*a35);
  a18=-4.;
  a18=(a18*a01);
  a18=(a18*a01);
  a35=(a35+a18);
  a06=(a06*a35);
  a22=(a22-a06);
  a22=atan(a22);
  a22=(a07+a22);
  a06=arg[5]? arg[5][1] : 0;
  a22=(a22+a06);
  if (res[0]!=0) res[0][2]=a22;
  a22=(a23*a37);
  a06=(a01-a40);
  a35=(a01*a06);
  a06=casadi_sq(a06);
  a18=casadi_sq(a01);
  a06=(a06/a18);
  a06=(a25-a06);
  a35=(a35*a06);
  a06=(a29<=a40);
  a06=(!a06);
  a18=casadi_sq(a40);
  a08=(a08*a18);
  a06=(a06?a08:0);
  a35=(a35+a06);
  a22=(a22*a35);
  a42=(a33*a42);
  a35=casadi_sq(a01);
  a35=(a01*a35);
  a42=(a42*a35);
  a22=(a22-a42);
  a22=atan(a22);
  a22=(a07+a22);
  if (res[0]!=0) res[0][3]=a22;
  if (res[0]!=0) res[0][4]=a40;
  a37=(a37*a10);
  if (res[0]!=0) res[0][5]=a37;
  a37=cos(a07);
  a12=(a12*a37);
  a10=sin(a07);
  a14=(a14*a10);
  a12=(a12-a14);
  a12=(a12*a01);
  a14=cos(a07);
  a16=(a16*a14);
  a17=(a16*a17);
  a17=(a17/a19);
  a12=(a12-a17);
  a12=(a12/a40);
  a09=(a12*a09);
  a17=(a09*a10);
  a05=(a05-a17);
  a05=(a05-a00);
  a00=cos(a07);
  a00=(a05*a00);
  a09=(a09*a37);
  a02=(a02+a09);
  a02=(a02-a03);
  a07=sin(a07);
  a07=(a02*a07);
  a00=(a00+a07);
  a00=(a00-a40);
  a00=casadi_fabs(a00);
  a29=casadi_fmax(a29,a00);
  a02=(a02*a37);
  a05=(a05*a10);
  a02=(a02-a05);
  a23=(a23*a12);
  a12=(a40*a01);
  a01=(a01-a40);
  a12=(a12*a01);
  a05=casadi_sq(a40);
  a10=(a05/a26);
  a25=(a25-a10);
  a01=casadi_sq(a01);
  a01=(a01/a26);
  a25=(a25-a01);
  a12=(a12*a25);
  a23=(a23*a12);
  a33=(a33*a16);
  a33=(a33*a40);
  a16=casadi_sq(a40);
  a40=(a40*a16);
  a40=(a40+a27);
  a32=(a32*a05);
  a40=(a40+a32);
  a33=(a33*a40);
  a23=(a23-a33);
  a02=(a02-a23);
  a02=casadi_fabs(a02);
  a29=casadi_fmax(a29,a02);
  a29=(a29/a04);
  if (res[0]!=0) res[0][6]=a29;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_predict_pinned(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_predict_pinned_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_predict_pinned_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_predict_pinned_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_predict_pinned_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_predict_pinned_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_predict_pinned_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_predict_pinned_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_predict_pinned_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "port_position";
    case 2: return "tip_force";
    case 3: return "ei";
    case 4: return "length";
    case 5: return "params";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_predict_pinned_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_predict_pinned_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s4;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_predict_pinned_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_predict_pinned_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_predict_pinned_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_predict_clamped:(wrist_pose[3],port_position[2],tip_force[2],ei,length,params[4])->(out[7]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[0]? arg[0][2] : 0;
  a03=arg[1]? arg[1][0] : 0;
  a04=(a03-a00);
  a05=cos(a02);
  a05=(a04*a05);
  a06=arg[1]? arg[1][1] : 0;
  a07=arg[0]? arg[0][1] : 0;
  a08=(a06-a07);
  a09=sin(a02);
  a09=(a08*a09);
  a05=(a05+a09);
  a09=cos(a02);
  a10=arg[5]? arg[5][3] : 0;
  a11=arg[5]? arg[5][2] : 0;
  a12=arg[3]? arg[3][0] : 0;
  a12=(a11*a12);
  a10=(a10*a12);
  a13=(a09*a10);
  a14=(a09*a13);
  a15=sin(a02);
  a16=(a15*a10);
  a17=(a15*a16);
  a14=(a14+a17);
  a17=3.;
  a18=(a17*a05);
  a18=(a18-a05);
  a19=-1.6666666666666666e-01;
  a20=casadi_sq(a05);
  a21=(a19*a20);
  a18=(a18*a21);
  a18=(a14-a18);
  a21=sin(a02);
  a13=(a21*a13);
  a22=cos(a02);
  a16=(a22*a16);
  a13=(a13-a16);
  a16=(a17*a01);
  a23=(a16-a05);
  a24=1.6666666666666666e-01;
  a25=arg[2]? arg[2][1] : 0;
  a25=(a25/a12);
  a26=(a25*a09);
  a27=arg[2]? arg[2][0] : 0;
  a27=(a27/a12);
  a28=(a27*a15);
  a26=(a26-a28);
  a26=(a24*a26);
  a28=(2.*a05);
  a29=(a26*a28);
  a29=(a23*a29);
  a30=(a26*a20);
  a29=(a29-a30);
  a31=6.;
  a32=casadi_sq(a01);
  a32=(a31*a32);
  a33=(a20+a32);
  a34=-4.;
  a35=(a34*a05);
  a35=(a35*a01);
  a33=(a33+a35);
  a35=4.1666666666666664e-02;
  a36=arg[5]? arg[5][0] : 0;
  a36=(a36/a12);
  a12=cos(a02);
  a12=(a36*a12);
  a12=(a35*a12);
  a37=(a12*a28);
  a37=(a33*a37);
  a20=(a12*a20);
  a38=(a34*a01);
  a28=(a28+a38);
  a28=(a20*a28);
  a37=(a37+a28);
  a29=(a29-a37);
  a37=(a13*a29);
  a37=(a37-a18);
  a18=(a18/a37);
  a28=(a03-a00);
  a39=(a28*a22);
  a40=(a06-a07);
  a41=(a40*a21);
  a39=(a39+a41);
  a39=(a39-a05);
  a18=(a18*a39);
  a41=(a13/a37);
  a40=(a40*a09);
  a28=(a28*a15);
  a40=(a40-a28);
  a30=(a30*a23);
  a20=(a20*a33);
  a30=(a30-a20);
  a40=(a40-a30);
  a41=(a41*a40);
  a18=(a18-a41);
  a05=(a05-a18);
  a18=(a17*a05);
  a18=(a18-a05);
  a41=casadi_sq(a05);
  a30=(a19*a41);
  a30=(a18*a30);
  a30=(a14-a30);
  a29=(a29/a37);
  a29=(a29*a39);
  a39=-1.;
  a37=(a39/a37);
  a37=(a37*a40);
  a29=(a29+a37);
  a37=(a19*a29);
  a40=(a37*a41);
  a20=(-a40);
  a20=(2.*a20);
  a33=(2.*a05);
  a37=(a37*a33);
  a37=(a18*a37);
  a20=(a20-a37);
  a37=(a16-a05);
  a23=(a26*a33);
  a23=(a37*a23);
  a28=(a26*a41);
  a23=(a23-a28);
  a20=(a20+a23);
  a23=(a41+a32);
  a42=(a34*a05);
  a42=(a42*a01);
  a23=(a23+a42);
  a42=(a12*a33);
  a42=(a23*a42);
  a41=(a12*a41);
  a33=(a33+a38);
  a33=(a41*a33);
  a42=(a42+a33);
  a20=(a20-a42);
  a42=(a13*a20);
  a42=(a42-a30);
  a30=(a30/a42);
  a33=(a29*a10);
  a43=(a33*a15);
  a43=(a03+a43);
  a43=(a43-a00);
  a44=(a43*a22);
  a33=(a33*a09);
  a33=(a06-a33);
  a33=(a33-a07);
  a45=(a33*a21);
  a44=(a44+a45);
  a44=(a44-a05);
  a30=(a30*a44);
  a45=(a13/a42);
  a33=(a33*a09);
  a43=(a43*a15);
  a33=(a33-a43);
  a28=(a28*a37);
  a40=(a40*a18);
  a28=(a28-a40);
  a41=(a41*a23);
  a28=(a28-a41);
  a33=(a33-a28);
  a45=(a45*a33);
  a30=(a30-a45);
  a05=(a05-a30);
  a30=(a17*a05);
  a30=(a30-a05);
  a45=casadi_sq(a05);
  a28=(a19*a45);
  a28=(a30*a28);
  a28=(a14-a28);
  a20=(a20/a42);
  a20=(a20*a44);
  a42=(a39/a42);
  a42=(a42*a33);
  a20=(a20+a42);
  a29=(a29+a20);
  a20=(a19*a29);
  a42=(a20*a45);
  a33=(-a42);
  a33=(2.*a33);
  a44=(2.*a05);
  a20=(a20*a44);
  a20=(a30*a20);
  a33=(a33-a20);
  a20=(a16-a05);
  a41=(a26*a44);
  a41=(a20*a41);
  a23=(a26*a45);
  a41=(a41-a23);
  a33=(a33+a41);
  a41=(a45+a32);
  a40=(a34*a05);
  a40=(a40*a01);
  a41=(a41+a40);
  a40=(a12*a44);
  a40=(a41*a40);
  a45=(a12*a45);
  a44=(a44+a38);
  a44=(a45*a44);
  a40=(a40+a44);
  a33=(a33-a40);
  a40=(a13*a33);
  a40=(a40-a28);
  a28=(a28/a40);
  a44=(a29*a10);
  a18=(a44*a15);
  a18=(a03+a18);
  a18=(a18-a00);
  a37=(a18*a22);
  a44=(a44*a09);
  a44=(a06-a44);
  a44=(a44-a07);
  a43=(a44*a21);
  a37=(a37+a43);
  a37=(a37-a05);
  a28=(a28*a37);
  a43=(a13/a40);
  a44=(a44*a09);
  a18=(a18*a15);
  a44=(a44-a18);
  a23=(a23*a20);
  a42=(a42*a30);
  a23=(a23-a42);
  a45=(a45*a41);
  a23=(a23-a45);
  a44=(a44-a23);
  a43=(a43*a44);
  a28=(a28-a43);
  a05=(a05-a28);
  a28=(a17*a05);
  a28=(a28-a05);
  a43=casadi_sq(a05);
  a23=(a19*a43);
  a23=(a28*a23);
  a23=(a14-a23);
  a33=(a33/a40);
  a33=(a33*a37);
  a40=(a39/a40);
  a40=(a40*a44);
  a33=(a33+a40);
  a29=(a29+a33);
  a33=(a19*a29);
  a40=(a33*a43);
  a44=(-a40);
  a44=(2.*a44);
  a37=(2.*a05);
  a33=(a33*a37);
  a33=(a28*a33);
  a44=(a44-a33);
  a33=(a16-a05);
  a45=(a26*a37);
  a45=(a33*a45);
  a41=(a26*a43);
  a45=(a45-a41);
  a44=(a44+a45);
  a45=(a43+a32);
  a42=(a34*a05);
  a42=(a42*a01);
  a45=(a45+a42);
  a42=(a12*a37);
  a42=(a45*a42);
  a43=(a12*a43);
  a37=(a37+a38);
  a37=(a43*a37);
  a42=(a42+a37);
  a44=(a44-a42);
  a42=(a13*a44);
  a42=(a42-a23);
  a23=(a23/a42);
  a37=(a29*a10);
  a30=(a37*a15);
  a30=(a03+a30);
  a30=(a30-a00);
  a20=(a30*a22);
  a37=(a37*a09);
  a37=(a06-a37);
  a37=(a37-a07);
  a18=(a37*a21);
  a20=(a20+a18);
  a20=(a20-a05);
  a23=(a23*a20);
  a18=(a13/a42);
  a37=(a37*a09);
  a30=(a30*a15);
  a37=(a37-a30);
  a41=(a41*a33);
  a40=(a40*a28);
  a41=(a41-a40);
  a43=(a43*a45);
  a41=(a41-a43);
  a37=(a37-a41);
  a18=(a18*a37);
  a23=(a23-a18);
  a05=(a05-a23);
  a23=(a17*a05);
  a23=(a23-a05);
  a18=casadi_sq(a05);
  a41=(a19*a18);
  a41=(a23*a41);
  a41=(a14-a41);
  a44=(a44/a42);
  a44=(a44*a20);
  a42=(a39/a42);
  a42=(a42*a37);
  a44=(a44+a42);
  a29=(a29+a44);
  a44=(a19*a29);
  a42=(a44*a18);
  a37=(-a42);
  a37=(2.*a37);
  a20=(2.*a05);
  a44=(a44*a20);
  a44=(a23*a44);
  a37=(a37-a44);
  a44=(a16-a05);
  a43=(a26*a20);
  a43=(a44*a43);
  a45=(a26*a18);
  a43=(a43-a45);
  a37=(a37+a43);
  a43=(a18+a32);
  a40=(a34*a05);
  a40=(a40*a01);
  a43=(a43+a40);
  a40=(a12*a20);
  a40=(a43*a40);
  a18=(a12*a18);
  a20=(a20+a38);
  a20=(a18*a20);
  a40=(a40+a20);
  a37=(a37-a40);
  a40=(a13*a37);
  a40=(a40-a41);
  a41=(a41/a40);
  a20=(a29*a10);
  a28=(a20*a15);
  a28=(a03+a28);
  a28=(a28-a00);
  a33=(a28*a22);
  a20=(a20*a09);
  a20=(a06-a20);
  a20=(a20-a07);
  a30=(a20*a21);
  a33=(a33+a30);
  a33=(a33-a05);
  a41=(a41*a33);
  a30=(a13/a40);
  a20=(a20*a09);
  a28=(a28*a15);
  a20=(a20-a28);
  a45=(a45*a44);
  a42=(a42*a23);
  a45=(a45-a42);
  a18=(a18*a43);
  a45=(a45-a18);
  a20=(a20-a45);
  a30=(a30*a20);
  a41=(a41-a30);
  a05=(a05-a41);
  a41=(a17*a05);
  a41=(a41-a05);
  a30=casadi_sq(a05);
  a45=(a19*a30);
  a45=(a41*a45);
  a45=(a14-a45);
  a37=(a37/a40);
  a37=(a37*a33);
  a40=(a39/a40);
  a40=(a40*a20);
  a37=(a37+a40);
  a29=(a29+a37);
  a37=(a19*a29);
  a40=(a37*a30);
  a20=(-a40);
  a20=(2.*a20);
  a33=(2.*a05);
  a37=(a37*a33);
  a37=(a41*a37);
  a20=(a20-a37);
  a37=(a16-a05);
  a18=(a26*a33);
  a18=(a37*a18);
  a43=(a26*a30);
  a18=(a18-a43);
  a20=(a20+a18);
  a18=(a30+a32);
  a42=(a34*a05);
  a42=(a42*a01);
  a18=(a18+a42);
  a42=(a12*a33);
  a42=(a18*a42);
  a30=(a12*a30);
  a33=(a33+a38);
  a33=(a30*a33);
  a42=(a42+a33);
  a20=(a20-a42);
  a42=(a13*a20);
  a42=(a42-a45);
  a45=(a45/a42);
  a33=(a29*a10);
  a23=(a33*a15);
  a23=(a03+a23);
  a23=(a23-a00);
  a44=(a23*a22);
  a33=(a33*a09);
  a33=(a06-a33);
  a33=(a33-a07);
  a28=(a33*a21);
  a44=(a44+a28);
  a44=(a44-a05);
  a45=(a45*a44);
  a28=(a13/a42);
  a33=(a33*a09);
  a23=(a23*a15);
  a33=(a33-a23);
  a43=(a43*a37);
  a40=(a40*a41);
  a43=(a43-a40);
  a30=(a30*a18);
  a43=(a43-a30);
  a33=(a33-a43);
  a28=(a28*a33);
  a45=(a45-a28);
  a05=(a05-a45);
  a45=(a17*a05);
  a45=(a45-a05);
  a28=casadi_sq(a05);
  a43=(a19*a28);
  a43=(a45*a43);
  a43=(a14-a43);
  a20=(a20/a42);
  a20=(a20*a44);
  a42=(a39/a42);
  a42=(a42*a33);
  a20=(a20+a42);
  a29=(a29+a20);
  a20=(a19*a29);
  a42=(a20*a28);
  a33=(-a42);
  a33=(2.*a33);
  a44=(2.*a05);
  a20=(a20*a44);
  a20=(a45*a20);
  a33=(a33-a20);
  a20=(a16-a05);
  a30=(a26*a44);
  a30=(a20*a30);
  a18=(a26*a28);
  a30=(a30-a18);
  a33=(a33+a30);
  a30=(a28+a32);
  a40=(a34*a05);
  a40=(a40*a01);
  a30=(a30+a40);
  a40=(a12*a44);
  a40=(a30*a40);
  a28=(a12*a28);
  a44=(a44+a38);
  a44=(a28*a44);
  a40=(a40+a44);
  a33=(a33-a40);
  a40=(a13*a33);
  a40=(a40-a43);
  a43=(a43/a40);
  a44=(a29*a10);
  a41=(a44*a15);
  a41=(a03+a41);
  a41=(a41-a00);
  a37=(a41*a22);
  a44=(a44*a09);
  a44=(a06-a44);
  a44=(a44-a07);
  a23=(a44*a21);
  a37=(a37+a23);
  a37=(a37-a05);
  a43=(a43*a37);
  a23=(a13/a40);
  a44=(a44*a09);
  a41=(a41*a15);
  a44=(a44-a41);
  a18=(a18*a20);
  a42=(a42*a45);
  a18=(a18-a42);
  a28=(a28*a30);
  a18=(a18-a28);
  a44=(a44-a18);
  a23=(a23*a44);
  a43=(a43-a23);
  a05=(a05-a43);
  a43=(a17*a05);
  a43=(a43-a05);
  a23=casadi_sq(a05);
  a18=(a19*a23);
  a18=(a43*a18);
  a14=(a14-a18);
  a33=(a33/a40);
  a33=(a33*a37);
  a40=(a39/a40);
  a40=(a40*a44);
  a33=(a33+a40);
  a29=(a29+a33);
  a33=(a19*a29);
  a40=(a33*a23);
  a44=(-a40);
  a44=(2.*a44);
  a37=(2.*a05);
  a33=(a33*a37);
  a33=(a43*a33);
  a44=(a44-a33);
  a33=(a16-a05);
  a18=(a26*a37);
  a18=(a33*a18);
  a28=(a26*a23);
  a18=(a18-a28);
  a44=(a44+a18);
  a18=(a23+a32);
  a30=(a34*a05);
  a30=(a30*a01);
  a18=(a18+a30);
  a30=(a12*a37);
  a30=(a18*a30);
  a23=(a12*a23);
  a37=(a37+a38);
  a37=(a23*a37);
  a30=(a30+a37);
  a44=(a44-a30);
  a30=(a13*a44);
  a30=(a30-a14);
  a14=(a14/a30);
  a37=(a29*a10);
  a38=(a37*a15);
  a38=(a03+a38);
  a38=(a38-a00);
  a42=(a38*a22);
  a37=(a37*a09);
  a37=(a06-a37);
  a37=(a37-a07);
  a45=(a37*a21);
  a42=(a42+a45);
  a42=(a42-a05);
  a14=(a14*a42);
  a13=(a13/a30);
  a37=(a37*a09);
  a38=(a38*a15);
  a37=(a37-a38);
  a28=(a28*a33);
  a40=(a40*a43);
  a28=(a28-a40);
  a23=(a23*a18);
  a28=(a28-a23);
  a37=(a37-a28);
  a13=(a13*a37);
  a14=(a14-a13);
  a05=(a05-a14);
  a14=(a01<=a05);
  a13=cos(a02);
  a25=(a25*a13);
  a13=sin(a02);
  a27=(a27*a13);
  a25=(a25-a27);
  a27=(a24*a25);
  a13=casadi_sq(a01);
  a27=(a27*a13);
  a28=(a17*a01);
  a28=(a28-a01);
  a27=(a27*a28);
  a44=(a44/a30);
  a44=(a44*a42);
  a39=(a39/a30);
  a39=(a39*a37);
  a44=(a44+a39);
  a29=(a29+a44);
  a44=(a19*a29);
  a44=(a44*a13);
  a39=(a17*a05);
  a39=(a39-a01);
  a44=(a44*a39);
  a44=(a27-a44);
  a39=cos(a02);
  a36=(a36*a39);
  a39=(a35*a36);
  a39=(a39*a13);
  a37=casadi_sq(a01);
  a37=(a31*a37);
  a13=(a13+a37);
  a37=(a34*a01);
  a37=(a37*a01);
  a13=(a13+a37);
  a39=(a39*a13);
  a44=(a44-a39);
  a44=(a14?a44:0);
  a14=(!a14);
  a13=(a19*a29);
  a37=casadi_sq(a05);
  a13=(a13*a37);
  a37=(a17*a01);
  a37=(a37-a05);
  a13=(a13*a37);
  a27=(a27-a13);
  a27=(a27-a39);
  a14=(a14?a27:0);
  a44=(a44+a14);
  a44=atan2(a44,a01);
  a44=(a02+a44);
  a14=cos(a44);
  a14=(a01*a14);
  a14=(a00+a14);
  if (res[0]!=0) res[0][0]=a14;
  a44=sin(a44);
  a44=(a01*a44);
  a44=(a07+a44);
  if (res[0]!=0) res[0][1]=a44;
  a44=(a01<=a05);
  a14=(a19*a25);
  a27=casadi_sq(a01);
  a14=(a14*a27);
  a24=(a24*a29);
  a24=(a24*a27);
  a24=(a14-a24);
  a39=-3.3333333333333331e-01;
  a39=(a39*a29);
  a39=(a39*a01);
  a13=(a17*a05);
  a13=(a13-a01);
  a39=(a39*a13);
  a24=(a24-a39);
  a39=3.3333333333333331e-01;
  a39=(a39*a25);
  a39=(a39*a01);
  a25=(a17*a01);
  a25=(a25-a01);
  a39=(a39*a25);
  a24=(a24+a39);
  a25=8.3333333333333329e-02;
  a25=(a25*a36);
  a25=(a25*a01);
  a13=casadi_sq(a01);
  a31=(a31*a13);
  a31=(a27+a31);
  a13=(a34*a01);
  a13=(a13*a01);
  a31=(a31+a13);
  a25=(a25*a31);
  a24=(a24-a25);
  a35=(a35*a36);
  a35=(a35*a27);
  a27=(a34*a01);
  a36=(2.*a01);
  a27=(a27+a36);
  a35=(a35*a27);
  a24=(a24-a35);
  a24=(a44?a24:0);
  a44=(!a44);
  a27=-5.0000000000000000e-01;
  a36=(a27*a29);
  a31=casadi_sq(a05);
  a36=(a36*a31);
  a14=(a14-a36);
  a14=(a14+a39);
  a14=(a14-a25);
  a14=(a14-a35);
  a44=(a44?a14:0);
  a24=(a24+a44);
  a24=atan(a24);
  a24=(a02+a24);
  a44=arg[5]? arg[5][1] : 0;
  a24=(a24+a44);
  if (res[0]!=0) res[0][2]=a24;
  a24=0.;
  a44=(a24<=a05);
  a44=(!a44);
  a27=(a27*a29);
  a14=casadi_sq(a05);
  a27=(a27*a14);
  a27=(-a27);
  a44=(a44?a27:0);
  a44=atan(a44);
  a02=(a02+a44);
  if (res[0]!=0) res[0][3]=a02;
  if (res[0]!=0) res[0][4]=a05;
  a11=(a29*a11);
  a11=(-a11);
  if (res[0]!=0) res[0][5]=a11;
  a10=(a29*a10);
  a11=(a10*a15);
  a03=(a03+a11);
  a03=(a03-a00);
  a22=(a03*a22);
  a10=(a10*a09);
  a06=(a06-a10);
  a06=(a06-a07);
  a21=(a06*a21);
  a22=(a22+a21);
  a22=(a22-a05);
  a22=casadi_fabs(a22);
  a24=casadi_fmax(a24,a22);
  a06=(a06*a09);
  a03=(a03*a15);
  a06=(a06-a03);
  a03=casadi_sq(a05);
  a26=(a26*a03);
  a16=(a16-a05);
  a26=(a26*a16);
  a19=(a19*a29);
  a19=(a19*a03);
  a17=(a17*a05);
  a17=(a17-a05);
  a19=(a19*a17);
  a26=(a26-a19);
  a12=(a12*a03);
  a03=(a03+a32);
  a34=(a34*a05);
  a34=(a34*a01);
  a03=(a03+a34);
  a12=(a12*a03);
  a26=(a26-a12);
  a06=(a06-a26);
  a06=casadi_fabs(a06);
  a24=casadi_fmax(a24,a06);
  a04=casadi_sq(a04);
  a08=casadi_sq(a08);
  a04=(a04+a08);
  a04=sqrt(a04);
  a24=(a24/a04);
  if (res[0]!=0) res[0][6]=a24;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_predict_clamped(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_predict_clamped_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_predict_clamped_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_predict_clamped_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_predict_clamped_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_predict_clamped_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_predict_clamped_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_predict_clamped_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_predict_clamped_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "port_position";
    case 2: return "tip_force";
    case 3: return "ei";
    case 4: return "length";
    case 5: return "params";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_predict_clamped_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_predict_clamped_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s4;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_predict_clamped_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_predict_clamped_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_predict_clamped_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* flexjac_appendix_corrected:(wrist_position[2],port_position[2],port_arc_length,force_over_ei,length)->(out[4]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=1.;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[1]? arg[1][1] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a04=(a02-a03);
  a05=arg[1]? arg[1][0] : 0;
  a06=arg[0]? arg[0][0] : 0;
  a07=(a05-a06);
  a08=casadi_sq(a07);
  a09=casadi_sq(a04);
  a08=(a08+a09);
  a09=(a04/a08);
  a10=arg[2]? arg[2][0] : 0;
  a11=casadi_sq(a10);
  a12=1.1111111111111110e-01;
  a13=arg[3]? arg[3][0] : 0;
  a14=casadi_sq(a13);
  a12=(a12*a14);
  a15=casadi_sq(a01);
  a12=(a12/a15);
  a15=casadi_sq(a10);
  a15=casadi_sq(a15);
  a12=(a12*a15);
  a16=(a10-a01);
  a17=casadi_sq(a16);
  a17=casadi_sq(a17);
  a12=(a12*a17);
  a12=(a11+a12);
  a18=(a10/a12);
  a19=3.;
  a19=(a19*a01);
  a19=(a19*a11);
  a19=(a19*a16);
  a20=6.6666666666666663e-01;
  a20=(a20*a14);
  a20=(a20/a01);
  a20=(a20*a15);
  a20=(a20*a17);
  a17=(2.*a10);
  a17=(a17-a01);
  a20=(a20*a17);
  a19=(a19+a20);
  a18=(a18/a19);
  a18=(a18*a07);
  a20=casadi_sq(a10);
  a20=(a10*a20);
  a20=(a13*a20);
  a16=casadi_sq(a16);
  a20=(a20*a16);
  a11=(a13*a11);
  a11=(a11*a16);
  a11=(a11*a17);
  a20=(a20+a11);
  a18=(a18*a20);
  a09=(a09-a18);
  a09=(a01*a09);
  a18=3.3333333333333331e-01;
  a18=(a18*a13);
  a18=(a18*a10);
  a18=(a18/a01);
  a18=(a18*a16);
  a18=atan(a18);
  a16=atan2(a04,a07);
  a18=(a18+a16);
  a16=sin(a18);
  a09=(a09*a16);
  a09=(a00-a09);
  if (res[0]!=0) res[0][0]=a09;
  a06=(a06-a05);
  a06=(a06/a08);
  a05=(a10/a12);
  a05=(a05/a19);
  a05=(a05*a04);
  a05=(a05*a20);
  a06=(a06-a05);
  a06=(a01*a06);
  a06=(a06*a16);
  a06=(-a06);
  if (res[0]!=0) res[0][1]=a06;
  a03=(a03-a02);
  a03=(a03/a08);
  a02=(a10/a12);
  a02=(a02/a19);
  a02=(a02*a07);
  a02=(a02*a20);
  a03=(a03+a02);
  a03=(a01*a03);
  a18=cos(a18);
  a03=(a03*a18);
  a03=(-a03);
  if (res[0]!=0) res[0][2]=a03;
  a07=(a07/a08);
  a10=(a10/a12);
  a10=(a10/a19);
  a10=(a10*a04);
  a10=(a10*a20);
  a07=(a07+a10);
  a01=(a01*a07);
  a01=(a01*a18);
  a00=(a00-a01);
  if (res[0]!=0) res[0][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_appendix_corrected(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int flexjac_appendix_corrected_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void flexjac_appendix_corrected_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void flexjac_appendix_corrected_incref(void) {
}

CASADI_SYMBOL_EXPORT void flexjac_appendix_corrected_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int flexjac_appendix_corrected_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int flexjac_appendix_corrected_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real flexjac_appendix_corrected_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_appendix_corrected_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "port_arc_length";
    case 3: return "force_over_ei";
    case 4: return "length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* flexjac_appendix_corrected_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_appendix_corrected_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* flexjac_appendix_corrected_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int flexjac_appendix_corrected_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int flexjac_appendix_corrected_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* fwd1_flexjac_estimate:(wrist_pose[3],tip_pose[3],length,out_out[7x1,0nz],fwd_wrist_pose[3],fwd_tip_pose[3],fwd_length)->(fwd_out[7]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  a00=arg[1]? arg[1][2] : 0;
  a01=arg[1]? arg[1][1] : 0;
  a02=arg[0]? arg[0][1] : 0;
  a01=(a01-a02);
  a02=arg[1]? arg[1][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a02=(a02-a03);
  a03=atan2(a01,a02);
  a00=(a00-a03);
  a04=tan(a00);
  a05=(2.*a04);
  a06=arg[0]? arg[0][2] : 0;
  a06=(a06-a03);
  a03=tan(a06);
  a05=(a05+a03);
  a07=arg[6]? arg[6][0] : 0;
  a08=(a04-a03);
  a09=(a07/a08);
  a10=arg[2]? arg[2][0] : 0;
  a11=(a10/a08);
  a12=(a11/a08);
  a13=arg[5]? arg[5][2] : 0;
  a14=casadi_sq(a01);
  a15=casadi_sq(a02);
  a14=(a14+a15);
  a15=(a02/a14);
  a16=arg[5]? arg[5][1] : 0;
  a17=arg[4]? arg[4][1] : 0;
  a16=(a16-a17);
  a15=(a15*a16);
  a14=(a01/a14);
  a18=arg[5]? arg[5][0] : 0;
  a19=arg[4]? arg[4][0] : 0;
  a18=(a18-a19);
  a14=(a14*a18);
  a15=(a15-a14);
  a13=(a13-a15);
  a00=cos(a00);
  a00=casadi_sq(a00);
  a13=(a13/a00);
  a00=arg[4]? arg[4][2] : 0;
  a00=(a00-a15);
  a06=cos(a06);
  a06=casadi_sq(a06);
  a00=(a00/a06);
  a06=(a13-a00);
  a12=(a12*a06);
  a09=(a09-a12);
  a09=(a05*a09);
  a12=(2.*a13);
  a12=(a12+a00);
  a14=(a11*a12);
  a09=(a09+a14);
  if (res[0]!=0) res[0][0]=a09;
  a14=-2.;
  a04=(a14*a04);
  a03=(2.*a03);
  a04=(a04+a03);
  a03=(1./a10);
  a11=(a11*a05);
  a11=(a11-a10);
  a20=(a03/a11);
  a21=(a20/a05);
  a22=(a21*a06);
  a03=(a03/a10);
  a03=(a03*a07);
  a03=(a03/a11);
  a20=(a20/a11);
  a09=(a09-a07);
  a20=(a20*a09);
  a03=(a03+a20);
  a03=(a03/a05);
  a20=(a21/a05);
  a20=(a20*a12);
  a03=(a03+a20);
  a03=(a08*a03);
  a22=(a22-a03);
  a22=(a04*a22);
  a21=(a21*a08);
  a14=(a14*a13);
  a00=(2.*a00);
  a14=(a14+a00);
  a21=(a21*a14);
  a22=(a22+a21);
  if (res[0]!=0) res[0][1]=a22;
  a22=-3.3333333333333331e-01;
  a21=(a22/a08);
  a00=(a21*a09);
  a13=(a21/a08);
  a13=(a13*a06);
  a13=(a11*a13);
  a00=(a00-a13);
  a00=(a04*a00);
  a21=(a21*a11);
  a13=(a21*a14);
  a00=(a00+a13);
  a00=(a05*a00);
  a21=(a21*a04);
  a21=(a21*a12);
  a00=(a00+a21);
  if (res[0]!=0) res[0][2]=a00;
  a00=casadi_sq(a02);
  a21=casadi_sq(a01);
  a00=(a00+a21);
  a00=sqrt(a00);
  a21=(a07/a00);
  a13=(a10/a00);
  a03=(a13/a00);
  a20=(2.*a02);
  a20=(a20*a18);
  a23=(2.*a01);
  a23=(a23*a16);
  a20=(a20+a23);
  a23=(2.*a00);
  a20=(a20/a23);
  a03=(a03*a20);
  a21=(a21-a03);
  a21=(a21/a08);
  a13=(a13/a08);
  a03=(a13/a08);
  a03=(a03*a06);
  a21=(a21-a03);
  a21=(a02*a21);
  a03=(a13*a18);
  a21=(a21+a03);
  a21=(a05*a21);
  a13=(a13*a02);
  a13=(a13*a12);
  a21=(a21+a13);
  a19=(a19+a21);
  a21=3.3333333333333331e-01;
  a21=(a21/a00);
  a13=(a21/a08);
  a03=(a13*a16);
  a21=(a21/a00);
  a21=(a21*a20);
  a21=(a21/a08);
  a23=(a13/a08);
  a23=(a23*a06);
  a21=(a21+a23);
  a21=(a01*a21);
  a03=(a03-a21);
  a03=(a11*a03);
  a13=(a13*a01);
  a21=(a13*a09);
  a03=(a03+a21);
  a03=(a04*a03);
  a13=(a13*a11);
  a21=(a13*a14);
  a03=(a03+a21);
  a03=(a05*a03);
  a13=(a13*a04);
  a13=(a13*a12);
  a03=(a03+a13);
  a19=(a19+a03);
  if (res[0]!=0) res[0][3]=a19;
  a07=(a07/a00);
  a10=(a10/a00);
  a19=(a10/a00);
  a19=(a19*a20);
  a07=(a07-a19);
  a07=(a07/a08);
  a10=(a10/a08);
  a19=(a10/a08);
  a19=(a19*a06);
  a07=(a07-a19);
  a07=(a01*a07);
  a16=(a10*a16);
  a07=(a07+a16);
  a07=(a05*a07);
  a10=(a10*a01);
  a10=(a10*a12);
  a07=(a07+a10);
  a17=(a17+a07);
  a22=(a22/a00);
  a07=(a22/a08);
  a18=(a07*a18);
  a22=(a22/a00);
  a22=(a22*a20);
  a22=(a22/a08);
  a08=(a07/a08);
  a08=(a08*a06);
  a22=(a22+a08);
  a22=(a02*a22);
  a18=(a18-a22);
  a18=(a11*a18);
  a07=(a07*a02);
  a09=(a07*a09);
  a18=(a18+a09);
  a18=(a04*a18);
  a07=(a07*a11);
  a14=(a07*a14);
  a18=(a18+a14);
  a05=(a05*a18);
  a07=(a07*a04);
  a07=(a07*a12);
  a05=(a05+a07);
  a17=(a17+a05);
  if (res[0]!=0) res[0][4]=a17;
  if (res[0]!=0) res[0][5]=a15;
  if (res[0]!=0) res[0][6]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_estimate_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_estimate_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_estimate_incref(void) {
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_estimate_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_estimate_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_estimate_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real fwd1_flexjac_estimate_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_estimate_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "tip_pose";
    case 2: return "length";
    case 3: return "out_out";
    case 4: return "fwd_wrist_pose";
    case 5: return "fwd_tip_pose";
    case 6: return "fwd_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_estimate_name_out(casadi_int i) {
  switch (i) {
    case 0: return "fwd_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_estimate_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s7;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_estimate_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_estimate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_estimate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* adj1_flexjac_estimate:(wrist_pose[3],tip_pose[3],length,out_out[7x1,0nz],adj_out[7])->(adj_wrist_pose[3],adj_tip_pose[3],adj_length) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  a00=arg[4]? arg[4][3] : 0;
  a01=-3.3333333333333331e-01;
  a02=arg[1]? arg[1][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a02=(a02-a03);
  a03=casadi_sq(a02);
  a04=arg[1]? arg[1][1] : 0;
  a05=arg[0]? arg[0][1] : 0;
  a04=(a04-a05);
  a05=casadi_sq(a04);
  a03=(a03+a05);
  a03=sqrt(a03);
  a05=(a01/a03);
  a06=arg[1]? arg[1][2] : 0;
  a07=atan2(a04,a02);
  a06=(a06-a07);
  a08=tan(a06);
  a09=arg[0]? arg[0][2] : 0;
  a09=(a09-a07);
  a07=tan(a09);
  a10=(a08-a07);
  a11=(a05/a10);
  a12=arg[2]? arg[2][0] : 0;
  a13=(a12/a10);
  a14=(2.*a08);
  a14=(a14+a07);
  a15=(a13*a14);
  a15=(a15-a12);
  a16=-2.;
  a08=(a16*a08);
  a07=(2.*a07);
  a08=(a08+a07);
  a07=arg[4]? arg[4][4] : 0;
  a17=(a14*a07);
  a18=(a08*a17);
  a19=(a15*a18);
  a20=(a11*a19);
  a21=(a12/a03);
  a22=(a21/a10);
  a23=(a14*a00);
  a24=(a22*a23);
  a20=(a20+a24);
  a24=(2.*a02);
  a05=(a05/a03);
  a19=(a02*a19);
  a25=(a19/a10);
  a05=(a05*a25);
  a25=(a12/a03);
  a26=(a25/a03);
  a27=(a14*a07);
  a28=(a04*a27);
  a29=(a28/a10);
  a26=(a26*a29);
  a05=(a05+a26);
  a26=3.3333333333333331e-01;
  a26=(a26/a03);
  a30=(a26/a03);
  a31=(a14*a00);
  a32=(a08*a31);
  a33=(a15*a32);
  a34=(a04*a33);
  a35=(a34/a10);
  a30=(a30*a35);
  a05=(a05+a30);
  a21=(a21/a03);
  a23=(a02*a23);
  a30=(a23/a10);
  a21=(a21*a30);
  a05=(a05+a21);
  a21=(2.*a03);
  a05=(a05/a21);
  a24=(a24*a05);
  a20=(a20-a24);
  a24=casadi_sq(a04);
  a21=casadi_sq(a02);
  a24=(a24+a21);
  a21=(a04/a24);
  a35=arg[4]? arg[4][5] : 0;
  a36=(a11*a02);
  a37=(a36*a15);
  a17=(a37*a17);
  a26=(a26/a10);
  a38=(a26*a04);
  a39=(a38*a15);
  a31=(a39*a31);
  a17=(a17+a31);
  a01=(a01/a10);
  a31=(a01*a15);
  a40=arg[4]? arg[4][2] : 0;
  a41=(a14*a40);
  a42=(a31*a41);
  a17=(a17+a42);
  a42=(1./a12);
  a43=(a42/a15);
  a44=(a43/a14);
  a45=(a44*a10);
  a46=arg[4]? arg[4][1] : 0;
  a45=(a45*a46);
  a17=(a17+a45);
  a45=(2.*a17);
  a37=(a37*a08);
  a37=(a37*a07);
  a25=(a25/a10);
  a47=(a25*a04);
  a47=(a47*a07);
  a37=(a37+a47);
  a39=(a39*a08);
  a39=(a39*a00);
  a37=(a37+a39);
  a39=(a22*a02);
  a39=(a39*a00);
  a37=(a37+a39);
  a31=(a31*a08);
  a31=(a31*a40);
  a37=(a37+a31);
  a31=(a44/a14);
  a46=(a08*a46);
  a40=(a10*a46);
  a31=(a31*a40);
  a37=(a37-a31);
  a36=(a36*a18);
  a38=(a38*a32);
  a36=(a36+a38);
  a08=(a08*a41);
  a41=(a01*a08);
  a36=(a36+a41);
  a43=(a43/a15);
  a40=(a40/a14);
  a43=(a43*a40);
  a36=(a36-a43);
  a43=arg[4]? arg[4][0] : 0;
  a43=(a36+a43);
  a41=(a13*a43);
  a37=(a37+a41);
  a45=(a45+a37);
  a41=arg[4]? arg[4][6] : 0;
  a11=(a11/a10);
  a11=(a11*a19);
  a41=(a41-a11);
  a11=(a25/a10);
  a11=(a11*a28);
  a41=(a41-a11);
  a11=(a26/a10);
  a11=(a11*a34);
  a41=(a41-a11);
  a22=(a22/a10);
  a22=(a22*a23);
  a41=(a41-a22);
  a01=(a01/a10);
  a08=(a15*a08);
  a01=(a01*a08);
  a41=(a41-a01);
  a44=(a44*a46);
  a41=(a41+a44);
  a13=(a13/a10);
  a14=(a14*a43);
  a13=(a13*a14);
  a41=(a41-a13);
  a45=(a45-a41);
  a09=cos(a09);
  a09=casadi_sq(a09);
  a45=(a45/a09);
  a35=(a35-a45);
  a16=(a16*a17);
  a37=(2.*a37);
  a16=(a16+a37);
  a16=(a16+a41);
  a06=cos(a06);
  a06=casadi_sq(a06);
  a16=(a16/a06);
  a35=(a35-a16);
  a21=(a21*a35);
  a20=(a20-a21);
  a00=(a00-a20);
  if (res[0]!=0) res[0][0]=a00;
  a25=(a25*a27);
  a26=(a26*a33);
  a25=(a25+a26);
  a04=(2.*a04);
  a04=(a04*a05);
  a25=(a25-a04);
  a02=(a02/a24);
  a02=(a02*a35);
  a25=(a25+a02);
  a07=(a07-a25);
  if (res[0]!=0) res[0][1]=a07;
  if (res[0]!=0) res[0][2]=a45;
  if (res[1]!=0) res[1][0]=a20;
  if (res[1]!=0) res[1][1]=a25;
  if (res[1]!=0) res[1][2]=a16;
  a29=(a29/a03);
  a30=(a30/a03);
  a29=(a29+a30);
  a29=(a29-a36);
  a42=(a42/a12);
  a40=(a40/a15);
  a42=(a42*a40);
  a29=(a29-a42);
  a14=(a14/a10);
  a29=(a29+a14);
  if (res[2]!=0) res[2][0]=a29;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_estimate_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_estimate_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_estimate_incref(void) {
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_estimate_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_estimate_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_estimate_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real adj1_flexjac_estimate_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_estimate_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "tip_pose";
    case 2: return "length";
    case 3: return "out_out";
    case 4: return "adj_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_estimate_name_out(casadi_int i) {
  switch (i) {
    case 0: return "adj_wrist_pose";
    case 1: return "adj_tip_pose";
    case 2: return "adj_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_estimate_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_estimate_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_estimate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_estimate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* fwd1_flexjac_flexion_jacobian:(wrist_pose[3],tip_pose[3],length,out_out[11x1,0nz],fwd_wrist_pose[3],fwd_tip_pose[3],fwd_length)->(fwd_out[11]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=(a01-a02);
  a04=casadi_sq(a03);
  a05=arg[1]? arg[1][1] : 0;
  a06=arg[0]? arg[0][1] : 0;
  a07=(a05-a06);
  a08=casadi_sq(a07);
  a04=(a04+a08);
  a04=sqrt(a04);
  a08=(a00/a04);
  a09=(a06-a05);
  a10=arg[1]? arg[1][2] : 0;
  a11=tan(a10);
  a12=(a03*a11);
  a09=(a09+a12);
  a12=(a01-a02);
  a13=(a07*a11);
  a12=(a12+a13);
  a13=(a09/a12);
  a06=(a06-a05);
  a05=arg[0]? arg[0][2] : 0;
  a14=tan(a05);
  a15=(a03*a14);
  a06=(a06+a15);
  a01=(a01-a02);
  a02=(a07*a14);
  a01=(a01+a02);
  a02=(a06/a01);
  a15=(a13-a02);
  a16=(a08/a15);
  a17=(a16*a07);
  a18=(a06/a01);
  a19=2.;
  a20=(a19/a12);
  a21=(a20*a09);
  a21=(a18+a21);
  a22=(a17*a21);
  a23=-3.3333333333333331e-01;
  a24=(a23/a04);
  a25=(a24/a15);
  a26=(a25*a03);
  a27=(a00/a15);
  a28=(a27*a21);
  a29=(a28-a00);
  a30=(a26*a29);
  a31=(a30*a21);
  a32=-2.;
  a33=(a32/a12);
  a34=(a33*a09);
  a19=(a19/a01);
  a35=(a19*a06);
  a34=(a34+a35);
  a35=(a31*a34);
  a22=(a22+a35);
  a35=casadi_sq(a00);
  a36=casadi_sq(a15);
  a35=(a35/a36);
  a37=casadi_sq(a21);
  a38=(a35*a37);
  a39=1.1111111111111110e-01;
  a40=casadi_sq(a29);
  a40=(a39*a40);
  a40=(a40/a36);
  a41=(a40*a37);
  a42=casadi_sq(a34);
  a43=(a41*a42);
  a38=(a38+a43);
  a43=(a22/a38);
  a44=(a23/a15);
  a45=(a44*a29);
  a46=(a45*a21);
  a47=(a46*a34);
  a48=-6.6666666666666663e-01;
  a48=(a48/a00);
  a49=(a48*a29);
  a50=(a49*a34);
  a51=(a23/a29);
  a52=(a51/a15);
  a53=(a32*a00);
  a54=(2.*a00);
  a54=(a54/a15);
  a55=(a54*a21);
  a53=(a53+a55);
  a55=(a52*a53);
  a56=(a55*a21);
  a57=(a56*a34);
  a50=(a50+a57);
  a57=(a47*a50);
  a28=(a28+a57);
  a57=(1./a28);
  a58=(a57/a38);
  a59=(a00/a15);
  a60=(a59*a21);
  a61=(a60*a50);
  a62=3.3333333333333331e-01;
  a63=(a62/a15);
  a64=(a63*a29);
  a65=(a64*a21);
  a66=(a65*a34);
  a61=(a61+a66);
  a66=(a58*a61);
  a67=(a00/a04);
  a68=(a67/a15);
  a69=(a68*a03);
  a70=(a69*a21);
  a62=(a62/a04);
  a71=(a62/a15);
  a72=(a71*a07);
  a73=(a72*a29);
  a74=(a73*a21);
  a75=(a74*a34);
  a70=(a70+a75);
  a75=(a66*a70);
  a75=(a43+a75);
  a76=arg[6]? arg[6][0] : 0;
  a77=(a76/a04);
  a78=(a00/a04);
  a79=(a78/a04);
  a80=(2.*a03);
  a81=arg[5]? arg[5][0] : 0;
  a82=arg[4]? arg[4][0] : 0;
  a83=(a81-a82);
  a80=(a80*a83);
  a84=(2.*a07);
  a85=arg[5]? arg[5][1] : 0;
  a86=arg[4]? arg[4][1] : 0;
  a87=(a85-a86);
  a84=(a84*a87);
  a80=(a80+a84);
  a84=(2.*a04);
  a80=(a80/a84);
  a79=(a79*a80);
  a77=(a77-a79);
  a77=(a07*a77);
  a79=(a78*a87);
  a77=(a77+a79);
  a77=(a75*a77);
  a78=(a78*a07);
  a79=(a76/a04);
  a08=(a08/a04);
  a08=(a08*a80);
  a79=(a79-a08);
  a79=(a79/a15);
  a08=(a16/a15);
  a84=(a86-a85);
  a88=(a11*a83);
  a89=arg[5]? arg[5][2] : 0;
  a10=cos(a10);
  a10=casadi_sq(a10);
  a89=(a89/a10);
  a10=(a03*a89);
  a88=(a88+a10);
  a84=(a84+a88);
  a88=(a84/a12);
  a13=(a13/a12);
  a10=(a81-a82);
  a11=(a11*a87);
  a89=(a07*a89);
  a11=(a11+a89);
  a10=(a10+a11);
  a13=(a13*a10);
  a88=(a88-a13);
  a85=(a86-a85);
  a13=(a14*a83);
  a11=arg[4]? arg[4][2] : 0;
  a05=cos(a05);
  a05=casadi_sq(a05);
  a11=(a11/a05);
  a05=(a03*a11);
  a13=(a13+a05);
  a85=(a85+a13);
  a13=(a85/a01);
  a02=(a02/a01);
  a81=(a81-a82);
  a14=(a14*a87);
  a11=(a07*a11);
  a14=(a14+a11);
  a81=(a81+a14);
  a02=(a02*a81);
  a13=(a13-a02);
  a88=(a88-a13);
  a08=(a08*a88);
  a79=(a79-a08);
  a79=(a07*a79);
  a16=(a16*a87);
  a79=(a79+a16);
  a79=(a21*a79);
  a16=(a85/a01);
  a18=(a18/a01);
  a18=(a18*a81);
  a16=(a16-a18);
  a18=(a20*a84);
  a20=(a20/a12);
  a20=(a20*a10);
  a20=(a09*a20);
  a18=(a18-a20);
  a16=(a16+a18);
  a17=(a17*a16);
  a79=(a79+a17);
  a17=(a25*a83);
  a24=(a24/a04);
  a24=(a24*a80);
  a24=(a24/a15);
  a25=(a25/a15);
  a25=(a25*a88);
  a24=(a24+a25);
  a24=(a03*a24);
  a17=(a17-a24);
  a17=(a29*a17);
  a24=(a76/a15);
  a25=(a27/a15);
  a25=(a25*a88);
  a24=(a24-a25);
  a24=(a21*a24);
  a27=(a27*a16);
  a24=(a24+a27);
  a27=(a24-a76);
  a26=(a26*a27);
  a17=(a17+a26);
  a17=(a21*a17);
  a30=(a30*a16);
  a17=(a17+a30);
  a17=(a34*a17);
  a84=(a33*a84);
  a33=(a33/a12);
  a33=(a33*a10);
  a09=(a09*a33);
  a84=(a84-a09);
  a85=(a19*a85);
  a19=(a19/a01);
  a19=(a19*a81);
  a06=(a06*a19);
  a85=(a85-a06);
  a84=(a84+a85);
  a31=(a31*a84);
  a17=(a17+a31);
  a31=(a79+a17);
  a85=(a31/a38);
  a43=(a43/a38);
  a06=(2.*a00);
  a06=(a06*a76);
  a06=(a06/a36);
  a19=(a35/a36);
  a81=(2.*a15);
  a81=(a81*a88);
  a19=(a19*a81);
  a06=(a06-a19);
  a06=(a37*a06);
  a19=(2.*a21);
  a19=(a19*a16);
  a35=(a35*a19);
  a06=(a06+a35);
  a35=(2.*a29);
  a35=(a35*a27);
  a39=(a39*a35);
  a39=(a39/a36);
  a36=(a40/a36);
  a36=(a36*a81);
  a39=(a39-a36);
  a37=(a37*a39);
  a40=(a40*a19);
  a37=(a37+a40);
  a42=(a42*a37);
  a37=(2.*a34);
  a37=(a37*a84);
  a41=(a41*a37);
  a42=(a42+a41);
  a06=(a06+a42);
  a43=(a43*a06);
  a85=(a85-a43);
  a43=(a76/a15);
  a42=(a59/a15);
  a42=(a42*a88);
  a43=(a43-a42);
  a43=(a21*a43);
  a59=(a59*a16);
  a43=(a43+a59);
  a43=(a50*a43);
  a59=(a48*a27);
  a48=(a48/a00);
  a48=(a48*a76);
  a48=(a29*a48);
  a59=(a59-a48);
  a59=(a34*a59);
  a49=(a49*a84);
  a59=(a59+a49);
  a32=(a32*a76);
  a49=(2.*a76);
  a49=(a49/a15);
  a48=(a54/a15);
  a48=(a48*a88);
  a49=(a49-a48);
  a49=(a21*a49);
  a54=(a54*a16);
  a49=(a49+a54);
  a32=(a32+a49);
  a32=(a52*a32);
  a51=(a51/a29);
  a51=(a51*a27);
  a51=(a51/a15);
  a52=(a52/a15);
  a52=(a52*a88);
  a51=(a51+a52);
  a53=(a53*a51);
  a32=(a32-a53);
  a32=(a21*a32);
  a55=(a55*a16);
  a32=(a32+a55);
  a32=(a34*a32);
  a56=(a56*a84);
  a32=(a32+a56);
  a59=(a59+a32);
  a60=(a60*a59);
  a43=(a43+a60);
  a60=(a63*a27);
  a63=(a63/a15);
  a63=(a63*a88);
  a63=(a29*a63);
  a60=(a60-a63);
  a60=(a21*a60);
  a64=(a64*a16);
  a60=(a60+a64);
  a60=(a34*a60);
  a65=(a65*a84);
  a60=(a60+a65);
  a43=(a43+a60);
  a60=(a58*a43);
  a28=(a57/a28);
  a65=(a44*a27);
  a44=(a44/a15);
  a44=(a44*a88);
  a44=(a29*a44);
  a65=(a65-a44);
  a65=(a21*a65);
  a45=(a45*a16);
  a65=(a65+a45);
  a65=(a34*a65);
  a46=(a46*a84);
  a65=(a65+a46);
  a50=(a50*a65);
  a47=(a47*a59);
  a50=(a50+a47);
  a50=(a24+a50);
  a28=(a28*a50);
  a50=(a28/a38);
  a58=(a58/a38);
  a58=(a58*a06);
  a50=(a50+a58);
  a50=(a61*a50);
  a60=(a60-a50);
  a70=(a70*a60);
  a60=(a76/a04);
  a67=(a67/a04);
  a67=(a67*a80);
  a60=(a60-a67);
  a60=(a60/a15);
  a67=(a68/a15);
  a67=(a67*a88);
  a60=(a60-a67);
  a60=(a03*a60);
  a68=(a68*a83);
  a60=(a60+a68);
  a60=(a21*a60);
  a69=(a69*a16);
  a60=(a60+a69);
  a69=(a71*a87);
  a62=(a62/a04);
  a62=(a62*a80);
  a62=(a62/a15);
  a71=(a71/a15);
  a71=(a71*a88);
  a62=(a62+a71);
  a62=(a07*a62);
  a69=(a69-a62);
  a69=(a29*a69);
  a72=(a72*a27);
  a69=(a69+a72);
  a69=(a21*a69);
  a73=(a73*a16);
  a69=(a69+a73);
  a69=(a34*a69);
  a74=(a74*a84);
  a69=(a69+a74);
  a74=(a60+a69);
  a66=(a66*a74);
  a70=(a70+a66);
  a85=(a85+a70);
  a78=(a78*a85);
  a77=(a77+a78);
  a77=(-a77);
  if (res[0]!=0) res[0][0]=a77;
  a77=(a23/a04);
  a78=(a77/a15);
  a70=(a78*a07);
  a66=(a70*a29);
  a74=(a66*a21);
  a73=(a74*a34);
  a72=(a00/a04);
  a62=(a72/a15);
  a71=(a62*a03);
  a68=(a71*a21);
  a73=(a73-a68);
  a73=(a73/a38);
  a57=(a57/a38);
  a68=(a57*a61);
  a67=(a68*a22);
  a67=(a73+a67);
  a50=(a76/a04);
  a58=(a00/a04);
  a47=(a58/a04);
  a47=(a47*a80);
  a50=(a50-a47);
  a50=(a07*a50);
  a47=(a58*a87);
  a50=(a50+a47);
  a50=(a67*a50);
  a58=(a58*a07);
  a47=(a78*a87);
  a77=(a77/a04);
  a77=(a77*a80);
  a77=(a77/a15);
  a78=(a78/a15);
  a78=(a78*a88);
  a77=(a77+a78);
  a77=(a07*a77);
  a47=(a47-a77);
  a47=(a29*a47);
  a70=(a70*a27);
  a47=(a47+a70);
  a47=(a21*a47);
  a66=(a66*a16);
  a47=(a47+a66);
  a47=(a34*a47);
  a74=(a74*a84);
  a47=(a47+a74);
  a74=(a76/a04);
  a72=(a72/a04);
  a72=(a72*a80);
  a74=(a74-a72);
  a74=(a74/a15);
  a72=(a62/a15);
  a72=(a72*a88);
  a74=(a74-a72);
  a74=(a03*a74);
  a62=(a62*a83);
  a74=(a74+a62);
  a74=(a21*a74);
  a71=(a71*a16);
  a74=(a74+a71);
  a47=(a47-a74);
  a47=(a47/a38);
  a73=(a73/a38);
  a73=(a73*a06);
  a47=(a47-a73);
  a43=(a57*a43);
  a28=(a28/a38);
  a57=(a57/a38);
  a57=(a57*a06);
  a28=(a28+a57);
  a61=(a61*a28);
  a43=(a43-a61);
  a22=(a22*a43);
  a68=(a68*a31);
  a22=(a22+a68);
  a47=(a47+a22);
  a58=(a58*a47);
  a50=(a50+a58);
  a50=(-a50);
  if (res[0]!=0) res[0][1]=a50;
  a50=(a76/a04);
  a58=(a00/a04);
  a22=(a58/a04);
  a22=(a22*a80);
  a50=(a50-a22);
  a50=(a03*a50);
  a22=(a58*a83);
  a50=(a50+a22);
  a75=(a75*a50);
  a58=(a58*a03);
  a58=(a58*a85);
  a75=(a75+a58);
  if (res[0]!=0) res[0][2]=a75;
  a75=(a76/a04);
  a58=(a00/a04);
  a04=(a58/a04);
  a04=(a04*a80);
  a75=(a75-a04);
  a75=(a03*a75);
  a04=(a58*a83);
  a75=(a75+a04);
  a67=(a67*a75);
  a58=(a58*a03);
  a58=(a58*a47);
  a67=(a67+a58);
  if (res[0]!=0) res[0][3]=a67;
  if (res[0]!=0) res[0][4]=a24;
  a24=(1./a00);
  a67=(a24/a29);
  a58=(a67/a21);
  a47=(a58*a88);
  a24=(a24/a00);
  a24=(a24*a76);
  a24=(a24/a29);
  a67=(a67/a29);
  a67=(a67*a27);
  a24=(a24+a67);
  a24=(a24/a21);
  a67=(a58/a21);
  a67=(a67*a16);
  a24=(a24+a67);
  a24=(a15*a24);
  a47=(a47-a24);
  a47=(a34*a47);
  a58=(a58*a15);
  a58=(a58*a84);
  a47=(a47+a58);
  if (res[0]!=0) res[0][5]=a47;
  a23=(a23/a15);
  a27=(a23*a27);
  a15=(a23/a15);
  a15=(a15*a88);
  a15=(a29*a15);
  a27=(a27-a15);
  a27=(a21*a27);
  a23=(a23*a29);
  a16=(a23*a16);
  a27=(a27+a16);
  a34=(a34*a27);
  a23=(a23*a21);
  a23=(a23*a84);
  a34=(a34+a23);
  if (res[0]!=0) res[0][6]=a34;
  a82=(a82+a60);
  a82=(a82+a69);
  if (res[0]!=0) res[0][7]=a82;
  a86=(a86+a79);
  a86=(a86+a17);
  if (res[0]!=0) res[0][8]=a86;
  a86=casadi_sq(a07);
  a17=casadi_sq(a03);
  a86=(a86+a17);
  a03=(a03/a86);
  a03=(a03*a87);
  a07=(a07/a86);
  a07=(a07*a83);
  a03=(a03-a07);
  if (res[0]!=0) res[0][9]=a03;
  if (res[0]!=0) res[0][10]=a88;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_flexion_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f14(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_flexion_jacobian_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_flexion_jacobian_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_flexion_jacobian_incref(void) {
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_flexion_jacobian_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_flexion_jacobian_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_flexion_jacobian_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real fwd1_flexjac_flexion_jacobian_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_flexion_jacobian_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "tip_pose";
    case 2: return "length";
    case 3: return "out_out";
    case 4: return "fwd_wrist_pose";
    case 5: return "fwd_tip_pose";
    case 6: return "fwd_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_flexion_jacobian_name_out(casadi_int i) {
  switch (i) {
    case 0: return "fwd_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_flexion_jacobian_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s8;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_flexion_jacobian_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_flexion_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_flexion_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* adj1_flexjac_flexion_jacobian:(wrist_pose[3],tip_pose[3],length,out_out[11x1,0nz],adj_out[11])->(adj_wrist_pose[3],adj_tip_pose[3],adj_length) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130;
  a000=arg[4]? arg[4][7] : 0;
  a001=arg[0]? arg[0][1] : 0;
  a002=arg[1]? arg[1][1] : 0;
  a003=(a001-a002);
  a004=arg[1]? arg[1][0] : 0;
  a005=arg[0]? arg[0][0] : 0;
  a006=(a004-a005);
  a007=arg[0]? arg[0][2] : 0;
  a008=tan(a007);
  a009=(a006*a008);
  a003=(a003+a009);
  a009=(a004-a005);
  a010=(a002-a001);
  a011=(a010*a008);
  a009=(a009+a011);
  a011=(a003/a009);
  a012=(a011/a009);
  a013=arg[4]? arg[4][10] : 0;
  a014=-3.3333333333333331e-01;
  a001=(a001-a002);
  a002=arg[1]? arg[1][2] : 0;
  a015=tan(a002);
  a016=(a006*a015);
  a001=(a001+a016);
  a004=(a004-a005);
  a005=(a010*a015);
  a004=(a004+a005);
  a005=(a001/a004);
  a011=(a005-a011);
  a016=(a014/a011);
  a017=(a016/a011);
  a018=arg[2]? arg[2][0] : 0;
  a019=(a018/a011);
  a020=(a003/a009);
  a021=2.;
  a022=(a021/a004);
  a023=(a022*a001);
  a023=(a020+a023);
  a024=(a019*a023);
  a025=(a024-a018);
  a026=-2.;
  a027=(a026/a004);
  a028=(a027*a001);
  a021=(a021/a009);
  a029=(a021*a003);
  a028=(a028+a029);
  a029=arg[4]? arg[4][6] : 0;
  a030=(a028*a029);
  a031=(a023*a030);
  a032=(a025*a031);
  a017=(a017*a032);
  a013=(a013-a017);
  a017=(1./a018);
  a032=(a017/a025);
  a033=(a032/a023);
  a034=arg[4]? arg[4][5] : 0;
  a035=(a028*a034);
  a036=(a033*a035);
  a013=(a013+a036);
  a036=casadi_sq(a006);
  a037=casadi_sq(a010);
  a036=(a036+a037);
  a036=sqrt(a036);
  a037=(a018/a036);
  a038=(a037/a011);
  a039=(a038/a011);
  a040=(a018/a036);
  a041=(a040*a006);
  a042=arg[4]? arg[4][3] : 0;
  a041=(a041*a042);
  a043=(a018/a036);
  a044=(a043*a010);
  a045=arg[4]? arg[4][1] : 0;
  a044=(a044*a045);
  a041=(a041-a044);
  a044=casadi_sq(a018);
  a046=casadi_sq(a011);
  a044=(a044/a046);
  a047=casadi_sq(a023);
  a048=(a044*a047);
  a049=1.1111111111111110e-01;
  a050=casadi_sq(a025);
  a050=(a049*a050);
  a050=(a050/a046);
  a051=(a050*a047);
  a052=casadi_sq(a028);
  a053=(a051*a052);
  a048=(a048+a053);
  a053=(a041/a048);
  a054=(a023*a053);
  a055=(a006*a054);
  a039=(a039*a055);
  a013=(a013+a039);
  a039=(a014/a036);
  a056=(a039/a011);
  a057=(a056/a011);
  a058=(a028*a053);
  a059=(a023*a058);
  a060=(a025*a059);
  a061=(a010*a060);
  a057=(a057*a061);
  a013=(a013-a057);
  a057=3.3333333333333331e-01;
  a062=(a057/a036);
  a063=(a062/a011);
  a064=(a063/a011);
  a065=(a014/a011);
  a066=(a065*a025);
  a067=(a066*a023);
  a068=(a067*a028);
  a069=-6.6666666666666663e-01;
  a069=(a069/a018);
  a070=(a069*a025);
  a071=(a070*a028);
  a072=(a014/a025);
  a073=(a072/a011);
  a074=(a026*a018);
  a075=(2.*a018);
  a075=(a075/a011);
  a076=(a075*a023);
  a074=(a074+a076);
  a076=(a073*a074);
  a077=(a076*a023);
  a078=(a077*a028);
  a071=(a071+a078);
  a078=(a068*a071);
  a024=(a024+a078);
  a078=(1./a024);
  a079=(a078/a048);
  a080=(a018/a011);
  a081=(a080*a023);
  a082=(a081*a071);
  a057=(a057/a011);
  a083=(a057*a025);
  a084=(a083*a023);
  a085=(a084*a028);
  a082=(a082+a085);
  a085=(a079*a082);
  a086=(a018/a036);
  a087=(a086*a006);
  a088=arg[4]? arg[4][2] : 0;
  a087=(a087*a088);
  a089=(a018/a036);
  a090=(a089*a010);
  a091=arg[4]? arg[4][0] : 0;
  a090=(a090*a091);
  a087=(a087-a090);
  a090=(a085*a087);
  a092=(a000+a090);
  a093=(a028*a092);
  a094=(a023*a093);
  a095=(a025*a094);
  a096=(a010*a095);
  a064=(a064*a096);
  a013=(a013-a064);
  a064=(a018/a036);
  a097=(a064/a011);
  a098=(a097/a011);
  a090=(a000+a090);
  a099=(a023*a090);
  a100=(a006*a099);
  a098=(a098*a100);
  a013=(a013-a098);
  a098=(a057/a011);
  a101=(a078/a048);
  a102=(a018/a036);
  a103=(a102/a011);
  a104=(a103*a010);
  a105=(a104*a023);
  a014=(a014/a036);
  a106=(a014/a011);
  a107=(a106*a006);
  a108=(a107*a025);
  a109=(a108*a023);
  a110=(a109*a028);
  a105=(a105+a110);
  a110=(a105*a041);
  a111=(a101*a110);
  a112=(a097*a006);
  a113=(a112*a023);
  a114=(a063*a010);
  a115=(a114*a025);
  a116=(a115*a023);
  a117=(a116*a028);
  a113=(a113+a117);
  a117=(a113*a087);
  a118=(a079*a117);
  a111=(a111+a118);
  a118=(a028*a111);
  a119=(a023*a118);
  a120=(a025*a119);
  a098=(a098*a120);
  a013=(a013-a098);
  a098=(a080/a011);
  a120=(a071*a111);
  a121=(a023*a120);
  a098=(a098*a121);
  a013=(a013-a098);
  a098=(a075/a011);
  a081=(a081*a111);
  a078=(a078/a024);
  a110=(a082*a110);
  a024=(a110/a048);
  a117=(a082*a117);
  a122=(a117/a048);
  a024=(a024+a122);
  a078=(a078*a024);
  a068=(a068*a078);
  a081=(a081-a068);
  a068=(a028*a081);
  a024=(a023*a068);
  a122=(a073*a024);
  a123=(a023*a122);
  a098=(a098*a123);
  a013=(a013-a098);
  a073=(a073/a011);
  a074=(a074*a024);
  a073=(a073*a074);
  a013=(a013-a073);
  a073=(a065/a011);
  a071=(a071*a078);
  a024=(a028*a071);
  a098=(a023*a024);
  a124=(a025*a098);
  a073=(a073*a124);
  a013=(a013+a073);
  a073=(2.*a011);
  a124=(a050/a046);
  a125=(a101/a048);
  a125=(a125*a110);
  a110=(a056*a010);
  a126=(a110*a025);
  a127=(a126*a023);
  a128=(a127*a028);
  a129=(a038*a006);
  a130=(a129*a023);
  a128=(a128-a130);
  a128=(a128/a048);
  a130=(a128/a048);
  a130=(a130*a041);
  a125=(a125+a130);
  a079=(a079/a048);
  a079=(a079*a117);
  a125=(a125+a079);
  a079=(a105/a048);
  a117=(a079/a048);
  a117=(a117*a087);
  a125=(a125+a117);
  a052=(a052*a125);
  a117=(a047*a052);
  a124=(a124*a117);
  a130=(a044/a046);
  a047=(a047*a125);
  a130=(a130*a047);
  a124=(a124+a130);
  a073=(a073*a124);
  a013=(a013+a073);
  a073=(a019/a011);
  a124=arg[4]? arg[4][4] : 0;
  a124=(a124-a078);
  a031=(a016*a031);
  a032=(a032/a025);
  a035=(a011*a035);
  a078=(a035/a023);
  a032=(a032*a078);
  a031=(a031-a032);
  a110=(a110*a059);
  a031=(a031+a110);
  a114=(a114*a094);
  a031=(a031+a114);
  a057=(a057*a119);
  a031=(a031+a057);
  a072=(a072/a025);
  a074=(a074/a011);
  a072=(a072*a074);
  a031=(a031-a072);
  a072=(a028*a081);
  a074=(a069*a072);
  a031=(a031+a074);
  a065=(a065*a098);
  a031=(a031-a065);
  a065=(2.*a025);
  a117=(a117/a046);
  a049=(a049*a117);
  a065=(a065*a049);
  a031=(a031-a065);
  a065=arg[4]? arg[4][8] : 0;
  a101=(a101*a082);
  a041=(a101*a041);
  a087=(a087/a048);
  a041=(a041+a087);
  a087=(a065+a041);
  a048=(a028*a087);
  a082=(a023*a048);
  a107=(a107*a082);
  a031=(a031+a107);
  a124=(a124+a031);
  a107=(a023*a124);
  a073=(a073*a107);
  a013=(a013-a073);
  a073=(a106/a011);
  a082=(a025*a082);
  a049=(a006*a082);
  a073=(a073*a049);
  a013=(a013-a073);
  a073=(a103/a011);
  a041=(a065+a041);
  a117=(a023*a041);
  a098=(a010*a117);
  a073=(a073*a098);
  a013=(a013-a073);
  a012=(a012*a013);
  a073=(a021/a009);
  a016=(a016*a025);
  a074=(a016*a023);
  a074=(a074*a029);
  a029=(a033*a011);
  a029=(a029*a034);
  a074=(a074+a029);
  a127=(a127*a053);
  a074=(a074+a127);
  a116=(a116*a092);
  a074=(a074+a116);
  a084=(a084*a111);
  a074=(a074+a084);
  a077=(a077*a081);
  a074=(a074+a077);
  a070=(a070*a081);
  a074=(a074+a070);
  a067=(a067*a071);
  a074=(a074-a067);
  a028=(2.*a028);
  a051=(a051*a125);
  a028=(a028*a051);
  a074=(a074-a028);
  a109=(a109*a087);
  a074=(a074+a109);
  a003=(a003*a074);
  a073=(a073*a003);
  a020=(a020/a009);
  a016=(a016*a030);
  a033=(a033/a023);
  a033=(a033*a035);
  a016=(a016-a033);
  a129=(a129*a053);
  a016=(a016-a129);
  a126=(a126*a058);
  a016=(a016+a126);
  a115=(a115*a093);
  a016=(a016+a115);
  a112=(a112*a090);
  a016=(a016+a112);
  a083=(a083*a118);
  a016=(a016+a083);
  a080=(a080*a120);
  a016=(a016+a080);
  a076=(a076*a068);
  a016=(a016+a076);
  a075=(a075*a122);
  a016=(a016+a075);
  a066=(a066*a024);
  a016=(a016-a066);
  a023=(2.*a023);
  a050=(a050*a052);
  a044=(a044*a125);
  a050=(a050+a044);
  a023=(a023*a050);
  a016=(a016-a023);
  a108=(a108*a048);
  a016=(a016+a108);
  a019=(a019*a124);
  a016=(a016+a019);
  a104=(a104*a041);
  a016=(a016+a104);
  a020=(a020*a016);
  a073=(a073+a020);
  a012=(a012-a073);
  a000=(a000-a012);
  a073=(a027/a004);
  a020=(a001*a074);
  a073=(a073*a020);
  a020=(a022/a004);
  a001=(a001*a016);
  a020=(a020*a001);
  a073=(a073+a020);
  a005=(a005/a004);
  a005=(a005*a013);
  a073=(a073+a005);
  a000=(a000+a073);
  a101=(a101*a105);
  a128=(a128+a101);
  a042=(a128*a042);
  a101=(a040*a042);
  a105=casadi_sq(a010);
  a005=casadi_sq(a006);
  a105=(a105+a005);
  a005=(a010/a105);
  a020=arg[4]? arg[4][9] : 0;
  a005=(a005*a020);
  a101=(a101-a005);
  a085=(a085*a113);
  a079=(a079+a085);
  a088=(a079*a088);
  a085=(a086*a088);
  a101=(a101+a085);
  a038=(a038*a054);
  a101=(a101-a038);
  a097=(a097*a099);
  a101=(a101+a097);
  a106=(a106*a082);
  a101=(a101+a106);
  a021=(a021*a074);
  a106=(a016/a009);
  a021=(a021+a106);
  a009=(a013/a009);
  a021=(a021-a009);
  a009=(a008*a021);
  a101=(a101+a009);
  a027=(a027*a074);
  a022=(a022*a016);
  a027=(a027+a022);
  a013=(a013/a004);
  a027=(a027+a013);
  a013=(a015*a027);
  a101=(a101+a013);
  a013=(2.*a006);
  a037=(a037/a036);
  a055=(a055/a011);
  a037=(a037*a055);
  a040=(a040/a036);
  a042=(a006*a042);
  a040=(a040*a042);
  a086=(a086/a036);
  a088=(a006*a088);
  a086=(a086*a088);
  a040=(a040+a086);
  a037=(a037-a040);
  a039=(a039/a036);
  a061=(a061/a011);
  a039=(a039*a061);
  a037=(a037-a039);
  a039=(a043/a036);
  a128=(a128*a045);
  a045=(a010*a128);
  a039=(a039*a045);
  a037=(a037+a039);
  a062=(a062/a036);
  a096=(a096/a011);
  a062=(a062*a096);
  a037=(a037-a062);
  a064=(a064/a036);
  a100=(a100/a011);
  a064=(a064*a100);
  a037=(a037-a064);
  a014=(a014/a036);
  a049=(a049/a011);
  a014=(a014*a049);
  a037=(a037-a014);
  a102=(a102/a036);
  a098=(a098/a011);
  a102=(a102*a098);
  a037=(a037-a102);
  a102=(a089/a036);
  a079=(a079*a091);
  a091=(a010*a079);
  a102=(a102*a091);
  a037=(a037+a102);
  a102=(2.*a036);
  a037=(a037/a102);
  a013=(a013*a037);
  a101=(a101+a013);
  a000=(a000-a101);
  if (res[0]!=0) res[0][0]=a000;
  a065=(a065+a021);
  a065=(a065+a027);
  a105=(a006/a105);
  a105=(a105*a020);
  a056=(a056*a060);
  a105=(a105+a056);
  a043=(a043*a128);
  a105=(a105-a043);
  a063=(a063*a095);
  a105=(a105+a063);
  a103=(a103*a117);
  a105=(a105+a103);
  a008=(a008*a012);
  a105=(a105+a008);
  a015=(a015*a073);
  a105=(a105-a015);
  a089=(a089*a079);
  a105=(a105-a089);
  a089=(2.*a010);
  a089=(a089*a037);
  a105=(a105+a089);
  a065=(a065-a105);
  if (res[0]!=0) res[0][1]=a065;
  a065=(a010*a012);
  a089=(a006*a021);
  a065=(a065+a089);
  a007=cos(a007);
  a007=casadi_sq(a007);
  a065=(a065/a007);
  if (res[0]!=0) res[0][2]=a065;
  a012=(a012-a073);
  a012=(a012+a101);
  if (res[1]!=0) res[1][0]=a012;
  a021=(a021+a027);
  a105=(a105-a021);
  if (res[1]!=0) res[1][1]=a105;
  a006=(a006*a027);
  a010=(a010*a073);
  a006=(a006-a010);
  a002=cos(a002);
  a002=casadi_sq(a002);
  a006=(a006/a002);
  if (res[1]!=0) res[1][2]=a006;
  a042=(a042/a036);
  a017=(a017/a018);
  a078=(a078/a025);
  a017=(a017*a078);
  a042=(a042-a017);
  a088=(a088/a036);
  a042=(a042+a088);
  a055=(a055/a036);
  a042=(a042-a055);
  a045=(a045/a036);
  a042=(a042-a045);
  a100=(a100/a036);
  a042=(a042+a100);
  a121=(a121/a011);
  a042=(a042+a121);
  a123=(a123/a011);
  a123=(2.*a123);
  a042=(a042+a123);
  a026=(a026*a122);
  a042=(a042+a026);
  a069=(a069/a018);
  a025=(a025*a072);
  a069=(a069*a025);
  a042=(a042-a069);
  a018=(2.*a018);
  a047=(a047/a046);
  a018=(a018*a047);
  a042=(a042-a018);
  a042=(a042-a031);
  a107=(a107/a011);
  a042=(a042+a107);
  a098=(a098/a036);
  a042=(a042+a098);
  a091=(a091/a036);
  a042=(a042-a091);
  if (res[2]!=0) res[2][0]=a042;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_flexion_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f15(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_flexion_jacobian_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_flexion_jacobian_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_flexion_jacobian_incref(void) {
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_flexion_jacobian_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_flexion_jacobian_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_flexion_jacobian_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real adj1_flexjac_flexion_jacobian_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_flexion_jacobian_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_pose";
    case 1: return "tip_pose";
    case 2: return "length";
    case 3: return "out_out";
    case 4: return "adj_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_flexion_jacobian_name_out(casadi_int i) {
  switch (i) {
    case 0: return "adj_wrist_pose";
    case 1: return "adj_tip_pose";
    case 2: return "adj_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_flexion_jacobian_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s8;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_flexion_jacobian_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_flexion_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_flexion_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* fwd1_flexjac_lever_jacobian:(wrist_position[2],port_position[2],length,out_out[4x1,0nz],fwd_wrist_position[2],fwd_port_position[2],fwd_length)->(fwd_out[4]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=arg[1]? arg[1][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a00=(a00-a01);
  a01=casadi_sq(a00);
  a02=arg[1]? arg[1][1] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a02=(a02-a03);
  a03=casadi_sq(a02);
  a04=(a01+a03);
  a05=-1.5000000000000000e+00;
  a06=pow(a04,a05);
  a07=arg[6]? arg[6][0] : 0;
  a08=(a01*a07);
  a09=arg[2]? arg[2][0] : 0;
  a10=(2.*a00);
  a11=arg[5]? arg[5][0] : 0;
  a12=arg[4]? arg[4][0] : 0;
  a11=(a11-a12);
  a10=(a10*a11);
  a12=(a09*a10);
  a08=(a08+a12);
  a08=(a06*a08);
  a01=(a09*a01);
  a12=-2.5000000000000000e+00;
  a12=pow(a04,a12);
  a05=(a05*a12);
  a12=(2.*a02);
  a13=arg[5]? arg[5][1] : 0;
  a14=arg[4]? arg[4][1] : 0;
  a13=(a13-a14);
  a12=(a12*a13);
  a10=(a10+a12);
  a05=(a05*a10);
  a01=(a01*a05);
  a08=(a08+a01);
  a04=sqrt(a04);
  a01=(a07/a04);
  a14=(a09/a04);
  a14=(a14/a04);
  a04=(2.*a04);
  a10=(a10/a04);
  a14=(a14*a10);
  a01=(a01-a14);
  a08=(a08-a01);
  if (res[0]!=0) res[0][0]=a08;
  a08=(a06*a07);
  a14=(a09*a05);
  a08=(a08+a14);
  a08=(a00*a08);
  a14=(a09*a06);
  a11=(a14*a11);
  a08=(a08+a11);
  a02=(a02*a08);
  a14=(a14*a00);
  a14=(a14*a13);
  a02=(a02+a14);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a02;
  a07=(a03*a07);
  a12=(a09*a12);
  a07=(a07+a12);
  a06=(a06*a07);
  a09=(a09*a03);
  a09=(a09*a05);
  a06=(a06+a09);
  a06=(a06-a01);
  if (res[0]!=0) res[0][3]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f16(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_lever_jacobian_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_lever_jacobian_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_lever_jacobian_incref(void) {
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_lever_jacobian_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_lever_jacobian_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_lever_jacobian_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real fwd1_flexjac_lever_jacobian_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_lever_jacobian_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "length";
    case 3: return "out_out";
    case 4: return "fwd_wrist_position";
    case 5: return "fwd_port_position";
    case 6: return "fwd_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_lever_jacobian_name_out(casadi_int i) {
  switch (i) {
    case 0: return "fwd_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_lever_jacobian_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s9;
    case 4: return casadi_s4;
    case 5: return casadi_s4;
    case 6: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_lever_jacobian_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* adj1_flexjac_lever_jacobian:(wrist_position[2],port_position[2],length,out_out[4x1,0nz],adj_out[4])->(adj_wrist_position[2],adj_port_position[2],adj_length) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a01=(a01-a02);
  a02=casadi_sq(a01);
  a03=arg[1]? arg[1][1] : 0;
  a04=arg[0]? arg[0][1] : 0;
  a03=(a03-a04);
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a06=-1.5000000000000000e+00;
  a07=pow(a05,a06);
  a08=(a00*a07);
  a09=arg[4]? arg[4][2] : 0;
  a10=arg[4]? arg[4][1] : 0;
  a09=(a09+a10);
  a10=(a03*a09);
  a11=(a08*a10);
  a12=(2.*a01);
  a13=arg[4]? arg[4][0] : 0;
  a14=(a07*a13);
  a15=(a00*a14);
  a16=-2.5000000000000000e+00;
  a16=pow(a05,a16);
  a06=(a06*a16);
  a16=(a00*a04);
  a17=arg[4]? arg[4][3] : 0;
  a16=(a16*a17);
  a10=(a01*a10);
  a18=(a00*a10);
  a16=(a16+a18);
  a18=(a00*a02);
  a18=(a18*a13);
  a16=(a16+a18);
  a06=(a06*a16);
  a05=sqrt(a05);
  a16=(a00/a05);
  a16=(a16/a05);
  a13=(a17+a13);
  a16=(a16*a13);
  a18=(2.*a05);
  a16=(a16/a18);
  a06=(a06+a16);
  a15=(a15+a06);
  a12=(a12*a15);
  a11=(a11+a12);
  a12=(-a11);
  if (res[0]!=0) res[0][0]=a12;
  a08=(a08*a01);
  a08=(a08*a09);
  a03=(2.*a03);
  a17=(a07*a17);
  a00=(a00*a17);
  a00=(a00+a06);
  a03=(a03*a00);
  a08=(a08+a03);
  a03=(-a08);
  if (res[0]!=0) res[0][1]=a03;
  if (res[1]!=0) res[1][0]=a11;
  if (res[1]!=0) res[1][1]=a08;
  a04=(a04*a17);
  a07=(a07*a10);
  a04=(a04+a07);
  a02=(a02*a14);
  a04=(a04+a02);
  a13=(a13/a05);
  a04=(a04-a13);
  if (res[2]!=0) res[2][0]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f17(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_lever_jacobian_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_lever_jacobian_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_lever_jacobian_incref(void) {
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_lever_jacobian_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_lever_jacobian_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_lever_jacobian_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real adj1_flexjac_lever_jacobian_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_lever_jacobian_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "length";
    case 3: return "out_out";
    case 4: return "adj_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_lever_jacobian_name_out(casadi_int i) {
  switch (i) {
    case 0: return "adj_wrist_position";
    case 1: return "adj_port_position";
    case 2: return "adj_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_lever_jacobian_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s9;
    case 4: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_lever_jacobian_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* fwd1_flexjac_forward_port_force:(wrist_position[2],port_position[2],force_over_ei,length,out_out[6x1,0nz],fwd_wrist_position[2],fwd_port_position[2],fwd_force_over_ei,fwd_length)->(fwd_out[6]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189;
  a000=arg[5]? arg[5][0] : 0;
  a001=3.3333333333333331e-01;
  a002=arg[2]? arg[2][0] : 0;
  a003=(a001*a002);
  a004=2.5000000000000000e-01;
  a005=arg[1]? arg[1][0] : 0;
  a006=arg[0]? arg[0][0] : 0;
  a007=(a005-a006);
  a008=casadi_sq(a007);
  a009=arg[1]? arg[1][1] : 0;
  a010=arg[0]? arg[0][1] : 0;
  a011=(a009-a010);
  a012=casadi_sq(a011);
  a008=(a008+a012);
  a012=(a004*a008);
  a013=-1.1111111111111110e-01;
  a014=casadi_sq(a008);
  a014=(a013*a014);
  a015=casadi_sq(a002);
  a016=(a014*a015);
  a017=arg[3]? arg[3][0] : 0;
  a018=casadi_sq(a017);
  a016=(a016/a018);
  a019=sqrt(a008);
  a020=(a019-a017);
  a021=casadi_sq(a020);
  a022=casadi_sq(a021);
  a023=(a016*a022);
  a023=(a008+a023);
  a024=casadi_fmax(a012,a023);
  a025=sqrt(a024);
  a026=(a024-a008);
  a027=1.1111111111111110e-01;
  a028=casadi_sq(a002);
  a029=(a027*a028);
  a030=casadi_sq(a017);
  a029=(a029/a030);
  a031=casadi_sq(a024);
  a032=(a029*a031);
  a033=(a025-a017);
  a034=casadi_sq(a033);
  a035=casadi_sq(a034);
  a036=(a032*a035);
  a026=(a026+a036);
  a036=(2.*a025);
  a037=4.4444444444444442e-01;
  a038=(a037*a028);
  a038=(a038/a030);
  a039=(a025*a024);
  a040=(a038*a039);
  a041=(a040*a035);
  a036=(a036+a041);
  a028=(a037*a028);
  a028=(a028/a030);
  a041=(a028*a031);
  a042=casadi_sq(a033);
  a043=(a033*a042);
  a044=(a041*a043);
  a036=(a036+a044);
  a026=(a026/a036);
  a044=(a025-a026);
  a045=casadi_sq(a044);
  a045=(a045-a008);
  a046=casadi_sq(a002);
  a047=(a027*a046);
  a048=casadi_sq(a017);
  a047=(a047/a048);
  a049=casadi_sq(a044);
  a050=casadi_sq(a049);
  a051=(a047*a050);
  a052=(a044-a017);
  a053=casadi_sq(a052);
  a054=casadi_sq(a053);
  a055=(a051*a054);
  a045=(a045+a055);
  a055=(2.*a044);
  a056=(a037*a046);
  a056=(a056/a048);
  a057=casadi_sq(a044);
  a058=(a044*a057);
  a059=(a056*a058);
  a060=(a059*a054);
  a055=(a055+a060);
  a046=(a037*a046);
  a046=(a046/a048);
  a060=(a046*a050);
  a061=casadi_sq(a052);
  a062=(a052*a061);
  a063=(a060*a062);
  a055=(a055+a063);
  a045=(a045/a055);
  a063=(a044-a045);
  a064=casadi_sq(a063);
  a064=(a064-a008);
  a065=casadi_sq(a002);
  a066=(a027*a065);
  a067=casadi_sq(a017);
  a066=(a066/a067);
  a068=casadi_sq(a063);
  a069=casadi_sq(a068);
  a070=(a066*a069);
  a071=(a063-a017);
  a072=casadi_sq(a071);
  a073=casadi_sq(a072);
  a074=(a070*a073);
  a064=(a064+a074);
  a074=(2.*a063);
  a075=(a037*a065);
  a075=(a075/a067);
  a076=casadi_sq(a063);
  a077=(a063*a076);
  a078=(a075*a077);
  a079=(a078*a073);
  a074=(a074+a079);
  a065=(a037*a065);
  a065=(a065/a067);
  a079=(a065*a069);
  a080=casadi_sq(a071);
  a081=(a071*a080);
  a082=(a079*a081);
  a074=(a074+a082);
  a064=(a064/a074);
  a082=(a063-a064);
  a083=casadi_sq(a082);
  a083=(a083-a008);
  a084=casadi_sq(a002);
  a085=(a027*a084);
  a086=casadi_sq(a017);
  a085=(a085/a086);
  a087=casadi_sq(a082);
  a088=casadi_sq(a087);
  a089=(a085*a088);
  a090=(a082-a017);
  a091=casadi_sq(a090);
  a092=casadi_sq(a091);
  a093=(a089*a092);
  a083=(a083+a093);
  a093=(2.*a082);
  a094=(a037*a084);
  a094=(a094/a086);
  a095=casadi_sq(a082);
  a096=(a082*a095);
  a097=(a094*a096);
  a098=(a097*a092);
  a093=(a093+a098);
  a084=(a037*a084);
  a084=(a084/a086);
  a098=(a084*a088);
  a099=casadi_sq(a090);
  a100=(a090*a099);
  a101=(a098*a100);
  a093=(a093+a101);
  a083=(a083/a093);
  a101=(a082-a083);
  a102=casadi_sq(a101);
  a102=(a102-a008);
  a103=casadi_sq(a002);
  a104=(a027*a103);
  a105=casadi_sq(a017);
  a104=(a104/a105);
  a106=casadi_sq(a101);
  a107=casadi_sq(a106);
  a108=(a104*a107);
  a109=(a101-a017);
  a110=casadi_sq(a109);
  a111=casadi_sq(a110);
  a112=(a108*a111);
  a102=(a102+a112);
  a112=(2.*a101);
  a113=(a037*a103);
  a113=(a113/a105);
  a114=casadi_sq(a101);
  a115=(a101*a114);
  a116=(a113*a115);
  a117=(a116*a111);
  a112=(a112+a117);
  a103=(a037*a103);
  a103=(a103/a105);
  a117=(a103*a107);
  a118=casadi_sq(a109);
  a119=(a109*a118);
  a120=(a117*a119);
  a112=(a112+a120);
  a102=(a102/a112);
  a120=(a101-a102);
  a121=casadi_sq(a120);
  a121=(a121-a008);
  a122=casadi_sq(a002);
  a123=(a027*a122);
  a124=casadi_sq(a017);
  a123=(a123/a124);
  a125=casadi_sq(a120);
  a126=casadi_sq(a125);
  a127=(a123*a126);
  a128=(a120-a017);
  a129=casadi_sq(a128);
  a130=casadi_sq(a129);
  a131=(a127*a130);
  a121=(a121+a131);
  a131=(2.*a120);
  a132=(a037*a122);
  a132=(a132/a124);
  a133=casadi_sq(a120);
  a134=(a120*a133);
  a135=(a132*a134);
  a136=(a135*a130);
  a131=(a131+a136);
  a122=(a037*a122);
  a122=(a122/a124);
  a136=(a122*a126);
  a137=casadi_sq(a128);
  a138=(a128*a137);
  a139=(a136*a138);
  a131=(a131+a139);
  a121=(a121/a131);
  a139=(a120-a121);
  a140=casadi_sq(a139);
  a140=(a140-a008);
  a141=casadi_sq(a002);
  a142=(a027*a141);
  a143=casadi_sq(a017);
  a142=(a142/a143);
  a144=casadi_sq(a139);
  a145=casadi_sq(a144);
  a146=(a142*a145);
  a147=(a139-a017);
  a148=casadi_sq(a147);
  a149=casadi_sq(a148);
  a150=(a146*a149);
  a140=(a140+a150);
  a150=(2.*a139);
  a151=(a037*a141);
  a151=(a151/a143);
  a152=casadi_sq(a139);
  a153=(a139*a152);
  a154=(a151*a153);
  a155=(a154*a149);
  a150=(a150+a155);
  a141=(a037*a141);
  a141=(a141/a143);
  a155=(a141*a145);
  a156=casadi_sq(a147);
  a157=(a147*a156);
  a158=(a155*a157);
  a150=(a150+a158);
  a140=(a140/a150);
  a158=(a139-a140);
  a159=casadi_sq(a158);
  a159=(a159-a008);
  a160=casadi_sq(a002);
  a161=(a027*a160);
  a162=casadi_sq(a017);
  a161=(a161/a162);
  a163=casadi_sq(a158);
  a164=casadi_sq(a163);
  a165=(a161*a164);
  a166=(a158-a017);
  a167=casadi_sq(a166);
  a168=casadi_sq(a167);
  a169=(a165*a168);
  a159=(a159+a169);
  a169=(2.*a158);
  a170=(a037*a160);
  a170=(a170/a162);
  a171=casadi_sq(a158);
  a172=(a158*a171);
  a173=(a170*a172);
  a174=(a173*a168);
  a169=(a169+a174);
  a160=(a037*a160);
  a160=(a160/a162);
  a174=(a160*a164);
  a175=casadi_sq(a166);
  a176=(a166*a175);
  a177=(a174*a176);
  a169=(a169+a177);
  a159=(a159/a169);
  a177=(a158-a159);
  a178=(a003*a177);
  a178=(a178/a017);
  a179=(a177-a017);
  a180=casadi_sq(a179);
  a181=(a178*a180);
  a182=atan(a181);
  a009=(a009-a010);
  a005=(a005-a006);
  a006=atan2(a009,a005);
  a182=(a182+a006);
  a006=cos(a182);
  a010=arg[8]? arg[8][0] : 0;
  a006=(a006*a010);
  a183=sin(a182);
  a184=arg[7]? arg[7][0] : 0;
  a001=(a001*a184);
  a001=(a177*a001);
  a185=(a023<=a012);
  a012=(a012<=a023);
  a023=(a185+a012);
  a185=(a185/a023);
  a007=(2.*a007);
  a186=arg[6]? arg[6][0] : 0;
  a187=(a186-a000);
  a007=(a007*a187);
  a011=(2.*a011);
  a187=arg[6]? arg[6][1] : 0;
  a188=arg[5]? arg[5][1] : 0;
  a189=(a187-a188);
  a011=(a011*a189);
  a007=(a007+a011);
  a004=(a004*a007);
  a185=(a185*a004);
  a012=(a012/a023);
  a023=(2.*a008);
  a023=(a023*a007);
  a013=(a013*a023);
  a015=(a015*a013);
  a013=(2.*a002);
  a013=(a013*a184);
  a014=(a014*a013);
  a015=(a015+a014);
  a015=(a015/a018);
  a018=(a016/a018);
  a014=(2.*a017);
  a014=(a014*a010);
  a018=(a018*a014);
  a015=(a015-a018);
  a022=(a022*a015);
  a021=(2.*a021);
  a020=(2.*a020);
  a019=(2.*a019);
  a019=(a007/a019);
  a019=(a019-a010);
  a020=(a020*a019);
  a021=(a021*a020);
  a016=(a016*a021);
  a022=(a022+a016);
  a022=(a007+a022);
  a012=(a012*a022);
  a185=(a185+a012);
  a012=(2.*a025);
  a012=(a185/a012);
  a022=(a185-a007);
  a016=(2.*a002);
  a016=(a016*a184);
  a021=(a027*a016);
  a021=(a021/a030);
  a020=(a029/a030);
  a019=(2.*a017);
  a019=(a019*a010);
  a020=(a020*a019);
  a021=(a021-a020);
  a021=(a031*a021);
  a020=(2.*a024);
  a020=(a020*a185);
  a029=(a029*a020);
  a021=(a021+a029);
  a021=(a035*a021);
  a034=(2.*a034);
  a029=(2.*a033);
  a015=(a012-a010);
  a029=(a029*a015);
  a034=(a034*a029);
  a032=(a032*a034);
  a021=(a021+a032);
  a022=(a022+a021);
  a022=(a022/a036);
  a026=(a026/a036);
  a036=(2.*a012);
  a021=(a037*a016);
  a021=(a021/a030);
  a032=(a038/a030);
  a032=(a032*a019);
  a021=(a021-a032);
  a039=(a039*a021);
  a024=(a024*a012);
  a025=(a025*a185);
  a024=(a024+a025);
  a038=(a038*a024);
  a039=(a039+a038);
  a035=(a035*a039);
  a040=(a040*a034);
  a035=(a035+a040);
  a036=(a036+a035);
  a016=(a037*a016);
  a016=(a016/a030);
  a030=(a028/a030);
  a030=(a030*a019);
  a016=(a016-a030);
  a031=(a031*a016);
  a028=(a028*a020);
  a031=(a031+a028);
  a043=(a043*a031);
  a042=(a042*a015);
  a031=(2.*a033);
  a031=(a031*a015);
  a033=(a033*a031);
  a042=(a042+a033);
  a041=(a041*a042);
  a043=(a043+a041);
  a036=(a036+a043);
  a026=(a026*a036);
  a022=(a022-a026);
  a012=(a012-a022);
  a022=(2.*a044);
  a022=(a022*a012);
  a022=(a022-a007);
  a026=(2.*a002);
  a026=(a026*a184);
  a036=(a027*a026);
  a036=(a036/a048);
  a043=(a047/a048);
  a041=(2.*a017);
  a041=(a041*a010);
  a043=(a043*a041);
  a036=(a036-a043);
  a036=(a050*a036);
  a049=(2.*a049);
  a043=(2.*a044);
  a043=(a043*a012);
  a049=(a049*a043);
  a047=(a047*a049);
  a036=(a036+a047);
  a036=(a054*a036);
  a053=(2.*a053);
  a047=(2.*a052);
  a043=(a012-a010);
  a047=(a047*a043);
  a053=(a053*a047);
  a051=(a051*a053);
  a036=(a036+a051);
  a022=(a022+a036);
  a022=(a022/a055);
  a045=(a045/a055);
  a055=(2.*a012);
  a036=(a037*a026);
  a036=(a036/a048);
  a051=(a056/a048);
  a051=(a051*a041);
  a036=(a036-a051);
  a058=(a058*a036);
  a057=(a057*a012);
  a036=(2.*a044);
  a036=(a036*a012);
  a044=(a044*a036);
  a057=(a057+a044);
  a056=(a056*a057);
  a058=(a058+a056);
  a054=(a054*a058);
  a059=(a059*a053);
  a054=(a054+a059);
  a055=(a055+a054);
  a026=(a037*a026);
  a026=(a026/a048);
  a048=(a046/a048);
  a048=(a048*a041);
  a026=(a026-a048);
  a050=(a050*a026);
  a046=(a046*a049);
  a050=(a050+a046);
  a062=(a062*a050);
  a061=(a061*a043);
  a050=(2.*a052);
  a050=(a050*a043);
  a052=(a052*a050);
  a061=(a061+a052);
  a060=(a060*a061);
  a062=(a062+a060);
  a055=(a055+a062);
  a045=(a045*a055);
  a022=(a022-a045);
  a012=(a012-a022);
  a022=(2.*a063);
  a022=(a022*a012);
  a022=(a022-a007);
  a045=(2.*a002);
  a045=(a045*a184);
  a055=(a027*a045);
  a055=(a055/a067);
  a062=(a066/a067);
  a060=(2.*a017);
  a060=(a060*a010);
  a062=(a062*a060);
  a055=(a055-a062);
  a055=(a069*a055);
  a068=(2.*a068);
  a062=(2.*a063);
  a062=(a062*a012);
  a068=(a068*a062);
  a066=(a066*a068);
  a055=(a055+a066);
  a055=(a073*a055);
  a072=(2.*a072);
  a066=(2.*a071);
  a062=(a012-a010);
  a066=(a066*a062);
  a072=(a072*a066);
  a070=(a070*a072);
  a055=(a055+a070);
  a022=(a022+a055);
  a022=(a022/a074);
  a064=(a064/a074);
  a074=(2.*a012);
  a055=(a037*a045);
  a055=(a055/a067);
  a070=(a075/a067);
  a070=(a070*a060);
  a055=(a055-a070);
  a077=(a077*a055);
  a076=(a076*a012);
  a055=(2.*a063);
  a055=(a055*a012);
  a063=(a063*a055);
  a076=(a076+a063);
  a075=(a075*a076);
  a077=(a077+a075);
  a073=(a073*a077);
  a078=(a078*a072);
  a073=(a073+a078);
  a074=(a074+a073);
  a045=(a037*a045);
  a045=(a045/a067);
  a067=(a065/a067);
  a067=(a067*a060);
  a045=(a045-a067);
  a069=(a069*a045);
  a065=(a065*a068);
  a069=(a069+a065);
  a081=(a081*a069);
  a080=(a080*a062);
  a069=(2.*a071);
  a069=(a069*a062);
  a071=(a071*a069);
  a080=(a080+a071);
  a079=(a079*a080);
  a081=(a081+a079);
  a074=(a074+a081);
  a064=(a064*a074);
  a022=(a022-a064);
  a012=(a012-a022);
  a022=(2.*a082);
  a022=(a022*a012);
  a022=(a022-a007);
  a064=(2.*a002);
  a064=(a064*a184);
  a074=(a027*a064);
  a074=(a074/a086);
  a081=(a085/a086);
  a079=(2.*a017);
  a079=(a079*a010);
  a081=(a081*a079);
  a074=(a074-a081);
  a074=(a088*a074);
  a087=(2.*a087);
  a081=(2.*a082);
  a081=(a081*a012);
  a087=(a087*a081);
  a085=(a085*a087);
  a074=(a074+a085);
  a074=(a092*a074);
  a091=(2.*a091);
  a085=(2.*a090);
  a081=(a012-a010);
  a085=(a085*a081);
  a091=(a091*a085);
  a089=(a089*a091);
  a074=(a074+a089);
  a022=(a022+a074);
  a022=(a022/a093);
  a083=(a083/a093);
  a093=(2.*a012);
  a074=(a037*a064);
  a074=(a074/a086);
  a089=(a094/a086);
  a089=(a089*a079);
  a074=(a074-a089);
  a096=(a096*a074);
  a095=(a095*a012);
  a074=(2.*a082);
  a074=(a074*a012);
  a082=(a082*a074);
  a095=(a095+a082);
  a094=(a094*a095);
  a096=(a096+a094);
  a092=(a092*a096);
  a097=(a097*a091);
  a092=(a092+a097);
  a093=(a093+a092);
  a064=(a037*a064);
  a064=(a064/a086);
  a086=(a084/a086);
  a086=(a086*a079);
  a064=(a064-a086);
  a088=(a088*a064);
  a084=(a084*a087);
  a088=(a088+a084);
  a100=(a100*a088);
  a099=(a099*a081);
  a088=(2.*a090);
  a088=(a088*a081);
  a090=(a090*a088);
  a099=(a099+a090);
  a098=(a098*a099);
  a100=(a100+a098);
  a093=(a093+a100);
  a083=(a083*a093);
  a022=(a022-a083);
  a012=(a012-a022);
  a022=(2.*a101);
  a022=(a022*a012);
  a022=(a022-a007);
  a083=(2.*a002);
  a083=(a083*a184);
  a093=(a027*a083);
  a093=(a093/a105);
  a100=(a104/a105);
  a098=(2.*a017);
  a098=(a098*a010);
  a100=(a100*a098);
  a093=(a093-a100);
  a093=(a107*a093);
  a106=(2.*a106);
  a100=(2.*a101);
  a100=(a100*a012);
  a106=(a106*a100);
  a104=(a104*a106);
  a093=(a093+a104);
  a093=(a111*a093);
  a110=(2.*a110);
  a104=(2.*a109);
  a100=(a012-a010);
  a104=(a104*a100);
  a110=(a110*a104);
  a108=(a108*a110);
  a093=(a093+a108);
  a022=(a022+a093);
  a022=(a022/a112);
  a102=(a102/a112);
  a112=(2.*a012);
  a093=(a037*a083);
  a093=(a093/a105);
  a108=(a113/a105);
  a108=(a108*a098);
  a093=(a093-a108);
  a115=(a115*a093);
  a114=(a114*a012);
  a093=(2.*a101);
  a093=(a093*a012);
  a101=(a101*a093);
  a114=(a114+a101);
  a113=(a113*a114);
  a115=(a115+a113);
  a111=(a111*a115);
  a116=(a116*a110);
  a111=(a111+a116);
  a112=(a112+a111);
  a083=(a037*a083);
  a083=(a083/a105);
  a105=(a103/a105);
  a105=(a105*a098);
  a083=(a083-a105);
  a107=(a107*a083);
  a103=(a103*a106);
  a107=(a107+a103);
  a119=(a119*a107);
  a118=(a118*a100);
  a107=(2.*a109);
  a107=(a107*a100);
  a109=(a109*a107);
  a118=(a118+a109);
  a117=(a117*a118);
  a119=(a119+a117);
  a112=(a112+a119);
  a102=(a102*a112);
  a022=(a022-a102);
  a012=(a012-a022);
  a022=(2.*a120);
  a022=(a022*a012);
  a022=(a022-a007);
  a102=(2.*a002);
  a102=(a102*a184);
  a112=(a027*a102);
  a112=(a112/a124);
  a119=(a123/a124);
  a117=(2.*a017);
  a117=(a117*a010);
  a119=(a119*a117);
  a112=(a112-a119);
  a112=(a126*a112);
  a125=(2.*a125);
  a119=(2.*a120);
  a119=(a119*a012);
  a125=(a125*a119);
  a123=(a123*a125);
  a112=(a112+a123);
  a112=(a130*a112);
  a129=(2.*a129);
  a123=(2.*a128);
  a119=(a012-a010);
  a123=(a123*a119);
  a129=(a129*a123);
  a127=(a127*a129);
  a112=(a112+a127);
  a022=(a022+a112);
  a022=(a022/a131);
  a121=(a121/a131);
  a131=(2.*a012);
  a112=(a037*a102);
  a112=(a112/a124);
  a127=(a132/a124);
  a127=(a127*a117);
  a112=(a112-a127);
  a134=(a134*a112);
  a133=(a133*a012);
  a112=(2.*a120);
  a112=(a112*a012);
  a120=(a120*a112);
  a133=(a133+a120);
  a132=(a132*a133);
  a134=(a134+a132);
  a130=(a130*a134);
  a135=(a135*a129);
  a130=(a130+a135);
  a131=(a131+a130);
  a102=(a037*a102);
  a102=(a102/a124);
  a124=(a122/a124);
  a124=(a124*a117);
  a102=(a102-a124);
  a126=(a126*a102);
  a122=(a122*a125);
  a126=(a126+a122);
  a138=(a138*a126);
  a137=(a137*a119);
  a126=(2.*a128);
  a126=(a126*a119);
  a128=(a128*a126);
  a137=(a137+a128);
  a136=(a136*a137);
  a138=(a138+a136);
  a131=(a131+a138);
  a121=(a121*a131);
  a022=(a022-a121);
  a012=(a012-a022);
  a022=(2.*a139);
  a022=(a022*a012);
  a022=(a022-a007);
  a121=(2.*a002);
  a121=(a121*a184);
  a131=(a027*a121);
  a131=(a131/a143);
  a138=(a142/a143);
  a136=(2.*a017);
  a136=(a136*a010);
  a138=(a138*a136);
  a131=(a131-a138);
  a131=(a145*a131);
  a144=(2.*a144);
  a138=(2.*a139);
  a138=(a138*a012);
  a144=(a144*a138);
  a142=(a142*a144);
  a131=(a131+a142);
  a131=(a149*a131);
  a148=(2.*a148);
  a142=(2.*a147);
  a138=(a012-a010);
  a142=(a142*a138);
  a148=(a148*a142);
  a146=(a146*a148);
  a131=(a131+a146);
  a022=(a022+a131);
  a022=(a022/a150);
  a140=(a140/a150);
  a150=(2.*a012);
  a131=(a037*a121);
  a131=(a131/a143);
  a146=(a151/a143);
  a146=(a146*a136);
  a131=(a131-a146);
  a153=(a153*a131);
  a152=(a152*a012);
  a131=(2.*a139);
  a131=(a131*a012);
  a139=(a139*a131);
  a152=(a152+a139);
  a151=(a151*a152);
  a153=(a153+a151);
  a149=(a149*a153);
  a154=(a154*a148);
  a149=(a149+a154);
  a150=(a150+a149);
  a121=(a037*a121);
  a121=(a121/a143);
  a143=(a141/a143);
  a143=(a143*a136);
  a121=(a121-a143);
  a145=(a145*a121);
  a141=(a141*a144);
  a145=(a145+a141);
  a157=(a157*a145);
  a156=(a156*a138);
  a145=(2.*a147);
  a145=(a145*a138);
  a147=(a147*a145);
  a156=(a156+a147);
  a155=(a155*a156);
  a157=(a157+a155);
  a150=(a150+a157);
  a140=(a140*a150);
  a022=(a022-a140);
  a012=(a012-a022);
  a022=(2.*a158);
  a022=(a022*a012);
  a022=(a022-a007);
  a140=(2.*a002);
  a140=(a140*a184);
  a150=(a027*a140);
  a150=(a150/a162);
  a157=(a161/a162);
  a155=(2.*a017);
  a155=(a155*a010);
  a157=(a157*a155);
  a150=(a150-a157);
  a150=(a164*a150);
  a163=(2.*a163);
  a157=(2.*a158);
  a157=(a157*a012);
  a163=(a163*a157);
  a161=(a161*a163);
  a150=(a150+a161);
  a150=(a168*a150);
  a167=(2.*a167);
  a161=(2.*a166);
  a157=(a012-a010);
  a161=(a161*a157);
  a167=(a167*a161);
  a165=(a165*a167);
  a150=(a150+a165);
  a022=(a022+a150);
  a022=(a022/a169);
  a159=(a159/a169);
  a169=(2.*a012);
  a150=(a037*a140);
  a150=(a150/a162);
  a165=(a170/a162);
  a165=(a165*a155);
  a150=(a150-a165);
  a172=(a172*a150);
  a171=(a171*a012);
  a150=(2.*a158);
  a150=(a150*a012);
  a158=(a158*a150);
  a171=(a171+a158);
  a170=(a170*a171);
  a172=(a172+a170);
  a168=(a168*a172);
  a173=(a173*a167);
  a168=(a168+a173);
  a169=(a169+a168);
  a037=(a037*a140);
  a037=(a037/a162);
  a162=(a160/a162);
  a162=(a162*a155);
  a037=(a037-a162);
  a164=(a164*a037);
  a160=(a160*a163);
  a164=(a164+a160);
  a176=(a176*a164);
  a175=(a175*a157);
  a164=(2.*a166);
  a164=(a164*a157);
  a166=(a166*a164);
  a175=(a175+a166);
  a174=(a174*a175);
  a176=(a176+a174);
  a169=(a169+a176);
  a159=(a159*a169);
  a022=(a022-a159);
  a012=(a012-a022);
  a003=(a003*a012);
  a001=(a001+a003);
  a001=(a001/a017);
  a003=(a178/a017);
  a003=(a003*a010);
  a001=(a001-a003);
  a180=(a180*a001);
  a001=(2.*a179);
  a003=(a012-a010);
  a001=(a001*a003);
  a178=(a178*a001);
  a180=(a180+a178);
  a178=1.;
  a181=casadi_sq(a181);
  a181=(a178+a181);
  a180=(a180/a181);
  a181=casadi_sq(a009);
  a001=casadi_sq(a005);
  a181=(a181+a001);
  a005=(a005/a181);
  a187=(a187-a188);
  a005=(a005*a187);
  a009=(a009/a181);
  a186=(a186-a000);
  a009=(a009*a186);
  a005=(a005-a009);
  a009=(a180+a005);
  a183=(a183*a009);
  a183=(a017*a183);
  a006=(a006-a183);
  a000=(a000+a006);
  if (res[0]!=0) res[0][0]=a000;
  a000=sin(a182);
  a000=(a000*a010);
  a182=cos(a182);
  a182=(a182*a009);
  a182=(a017*a182);
  a000=(a000+a182);
  a188=(a188+a000);
  if (res[0]!=0) res[0][1]=a188;
  a188=3.;
  a000=(a017-a177);
  a182=casadi_sq(a000);
  a009=(a188*a182);
  a006=-2.;
  a183=casadi_sq(a017);
  a182=(a182/a183);
  a006=(a006-a182);
  a186=(a017*a006);
  a181=(a186*a000);
  a009=(a009+a181);
  a181=1.6666666666666666e-01;
  a187=(a181*a184);
  a187=(a009*a187);
  a001=(a181*a002);
  a022=(2.*a000);
  a159=(a010-a012);
  a022=(a022*a159);
  a188=(a188*a022);
  a006=(a006*a010);
  a022=(a022/a183);
  a169=(a182/a183);
  a176=(2.*a017);
  a176=(a176*a010);
  a169=(a169*a176);
  a022=(a022-a169);
  a169=(a017*a022);
  a006=(a006-a169);
  a006=(a000*a006);
  a186=(a186*a159);
  a006=(a006+a186);
  a188=(a188+a006);
  a188=(a001*a188);
  a187=(a187+a188);
  a001=(a001*a009);
  a001=casadi_sq(a001);
  a001=(a178+a001);
  a187=(a187/a001);
  a187=(a180-a187);
  a187=(a187+a005);
  if (res[0]!=0) res[0][2]=a187;
  a182=(a178-a182);
  a187=(a181*a184);
  a187=(a017*a187);
  a181=(a181*a002);
  a010=(a181*a010);
  a187=(a187+a010);
  a187=(a182*a187);
  a181=(a181*a017);
  a022=(a181*a022);
  a187=(a187-a022);
  a187=(a000*a187);
  a181=(a181*a182);
  a159=(a181*a159);
  a187=(a187+a159);
  a181=(a181*a000);
  a181=casadi_sq(a181);
  a178=(a178+a181);
  a187=(a187/a178);
  a180=(a180-a187);
  a180=(a180+a005);
  if (res[0]!=0) res[0][3]=a180;
  if (res[0]!=0) res[0][4]=a012;
  a180=(2.*a177);
  a180=(a180*a012);
  a180=(a180-a007);
  a005=casadi_sq(a179);
  a187=casadi_sq(a005);
  a178=casadi_sq(a177);
  a181=casadi_sq(a178);
  a000=(2.*a002);
  a000=(a000*a184);
  a000=(a027*a000);
  a000=(a000/a183);
  a002=casadi_sq(a002);
  a027=(a027*a002);
  a027=(a027/a183);
  a183=(a027/a183);
  a183=(a183*a176);
  a000=(a000-a183);
  a000=(a181*a000);
  a178=(2.*a178);
  a183=(2.*a177);
  a183=(a183*a012);
  a178=(a178*a183);
  a178=(a027*a178);
  a000=(a000+a178);
  a000=(a187*a000);
  a027=(a027*a181);
  a005=(2.*a005);
  a179=(2.*a179);
  a179=(a179*a003);
  a005=(a005*a179);
  a005=(a027*a005);
  a000=(a000+a005);
  a180=(a180+a000);
  a180=(a180/a008);
  a177=casadi_sq(a177);
  a177=(a177-a008);
  a027=(a027*a187);
  a177=(a177+a027);
  a177=(a177/a008);
  a177=(a177/a008);
  a177=(a177*a007);
  a180=(a180-a177);
  if (res[0]!=0) res[0][5]=a180;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f18(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_forward_port_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_forward_port_force_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_forward_port_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void fwd1_flexjac_forward_port_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_forward_port_force_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int fwd1_flexjac_forward_port_force_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real fwd1_flexjac_forward_port_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_forward_port_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "force_over_ei";
    case 3: return "length";
    case 4: return "out_out";
    case 5: return "fwd_wrist_position";
    case 6: return "fwd_port_position";
    case 7: return "fwd_force_over_ei";
    case 8: return "fwd_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* fwd1_flexjac_forward_port_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "fwd_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_forward_port_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s10;
    case 5: return casadi_s4;
    case 6: return casadi_s4;
    case 7: return casadi_s1;
    case 8: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* fwd1_flexjac_forward_port_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int fwd1_flexjac_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* adj1_flexjac_forward_port_force:(wrist_position[2],port_position[2],force_over_ei,length,out_out[6x1,0nz],adj_out[6])->(adj_wrist_position[2],adj_port_position[2],adj_force_over_ei,adj_length) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206, a207, a208, a209, a210, a211, a212, a213, a214;
  a000=arg[5]? arg[5][0] : 0;
  a001=arg[1]? arg[1][1] : 0;
  a002=arg[0]? arg[0][1] : 0;
  a003=(a001-a002);
  a004=casadi_sq(a003);
  a005=arg[1]? arg[1][0] : 0;
  a006=arg[0]? arg[0][0] : 0;
  a007=(a005-a006);
  a008=casadi_sq(a007);
  a004=(a004+a008);
  a008=(a003/a004);
  a009=arg[5]? arg[5][3] : 0;
  a010=arg[5]? arg[5][2] : 0;
  a011=(a009+a010);
  a012=3.3333333333333331e-01;
  a013=arg[2]? arg[2][0] : 0;
  a014=(a012*a013);
  a015=2.5000000000000000e-01;
  a005=(a005-a006);
  a006=casadi_sq(a005);
  a001=(a001-a002);
  a002=casadi_sq(a001);
  a006=(a006+a002);
  a002=(a015*a006);
  a016=-1.1111111111111110e-01;
  a017=casadi_sq(a006);
  a017=(a016*a017);
  a018=casadi_sq(a013);
  a019=(a017*a018);
  a020=arg[3]? arg[3][0] : 0;
  a021=casadi_sq(a020);
  a019=(a019/a021);
  a022=sqrt(a006);
  a023=(a022-a020);
  a024=casadi_sq(a023);
  a025=casadi_sq(a024);
  a026=(a019*a025);
  a026=(a006+a026);
  a027=casadi_fmax(a002,a026);
  a028=sqrt(a027);
  a029=(a027-a006);
  a030=1.1111111111111110e-01;
  a031=casadi_sq(a013);
  a032=(a030*a031);
  a033=casadi_sq(a020);
  a032=(a032/a033);
  a034=casadi_sq(a027);
  a035=(a032*a034);
  a036=(a028-a020);
  a037=casadi_sq(a036);
  a038=casadi_sq(a037);
  a039=(a035*a038);
  a029=(a029+a039);
  a039=(2.*a028);
  a040=4.4444444444444442e-01;
  a041=(a040*a031);
  a041=(a041/a033);
  a042=(a028*a027);
  a043=(a041*a042);
  a044=(a043*a038);
  a039=(a039+a044);
  a031=(a040*a031);
  a031=(a031/a033);
  a044=(a031*a034);
  a045=casadi_sq(a036);
  a046=(a036*a045);
  a047=(a044*a046);
  a039=(a039+a047);
  a029=(a029/a039);
  a047=(a028-a029);
  a048=casadi_sq(a047);
  a048=(a048-a006);
  a049=casadi_sq(a013);
  a050=(a030*a049);
  a051=casadi_sq(a020);
  a050=(a050/a051);
  a052=casadi_sq(a047);
  a053=casadi_sq(a052);
  a054=(a050*a053);
  a055=(a047-a020);
  a056=casadi_sq(a055);
  a057=casadi_sq(a056);
  a058=(a054*a057);
  a048=(a048+a058);
  a058=(2.*a047);
  a059=(a040*a049);
  a059=(a059/a051);
  a060=casadi_sq(a047);
  a061=(a047*a060);
  a062=(a059*a061);
  a063=(a062*a057);
  a058=(a058+a063);
  a049=(a040*a049);
  a049=(a049/a051);
  a063=(a049*a053);
  a064=casadi_sq(a055);
  a065=(a055*a064);
  a066=(a063*a065);
  a058=(a058+a066);
  a048=(a048/a058);
  a066=(a047-a048);
  a067=casadi_sq(a066);
  a067=(a067-a006);
  a068=casadi_sq(a013);
  a069=(a030*a068);
  a070=casadi_sq(a020);
  a069=(a069/a070);
  a071=casadi_sq(a066);
  a072=casadi_sq(a071);
  a073=(a069*a072);
  a074=(a066-a020);
  a075=casadi_sq(a074);
  a076=casadi_sq(a075);
  a077=(a073*a076);
  a067=(a067+a077);
  a077=(2.*a066);
  a078=(a040*a068);
  a078=(a078/a070);
  a079=casadi_sq(a066);
  a080=(a066*a079);
  a081=(a078*a080);
  a082=(a081*a076);
  a077=(a077+a082);
  a068=(a040*a068);
  a068=(a068/a070);
  a082=(a068*a072);
  a083=casadi_sq(a074);
  a084=(a074*a083);
  a085=(a082*a084);
  a077=(a077+a085);
  a067=(a067/a077);
  a085=(a066-a067);
  a086=casadi_sq(a085);
  a086=(a086-a006);
  a087=casadi_sq(a013);
  a088=(a030*a087);
  a089=casadi_sq(a020);
  a088=(a088/a089);
  a090=casadi_sq(a085);
  a091=casadi_sq(a090);
  a092=(a088*a091);
  a093=(a085-a020);
  a094=casadi_sq(a093);
  a095=casadi_sq(a094);
  a096=(a092*a095);
  a086=(a086+a096);
  a096=(2.*a085);
  a097=(a040*a087);
  a097=(a097/a089);
  a098=casadi_sq(a085);
  a099=(a085*a098);
  a100=(a097*a099);
  a101=(a100*a095);
  a096=(a096+a101);
  a087=(a040*a087);
  a087=(a087/a089);
  a101=(a087*a091);
  a102=casadi_sq(a093);
  a103=(a093*a102);
  a104=(a101*a103);
  a096=(a096+a104);
  a086=(a086/a096);
  a104=(a085-a086);
  a105=casadi_sq(a104);
  a105=(a105-a006);
  a106=casadi_sq(a013);
  a107=(a030*a106);
  a108=casadi_sq(a020);
  a107=(a107/a108);
  a109=casadi_sq(a104);
  a110=casadi_sq(a109);
  a111=(a107*a110);
  a112=(a104-a020);
  a113=casadi_sq(a112);
  a114=casadi_sq(a113);
  a115=(a111*a114);
  a105=(a105+a115);
  a115=(2.*a104);
  a116=(a040*a106);
  a116=(a116/a108);
  a117=casadi_sq(a104);
  a118=(a104*a117);
  a119=(a116*a118);
  a120=(a119*a114);
  a115=(a115+a120);
  a106=(a040*a106);
  a106=(a106/a108);
  a120=(a106*a110);
  a121=casadi_sq(a112);
  a122=(a112*a121);
  a123=(a120*a122);
  a115=(a115+a123);
  a105=(a105/a115);
  a123=(a104-a105);
  a124=casadi_sq(a123);
  a124=(a124-a006);
  a125=casadi_sq(a013);
  a126=(a030*a125);
  a127=casadi_sq(a020);
  a126=(a126/a127);
  a128=casadi_sq(a123);
  a129=casadi_sq(a128);
  a130=(a126*a129);
  a131=(a123-a020);
  a132=casadi_sq(a131);
  a133=casadi_sq(a132);
  a134=(a130*a133);
  a124=(a124+a134);
  a134=(2.*a123);
  a135=(a040*a125);
  a135=(a135/a127);
  a136=casadi_sq(a123);
  a137=(a123*a136);
  a138=(a135*a137);
  a139=(a138*a133);
  a134=(a134+a139);
  a125=(a040*a125);
  a125=(a125/a127);
  a139=(a125*a129);
  a140=casadi_sq(a131);
  a141=(a131*a140);
  a142=(a139*a141);
  a134=(a134+a142);
  a124=(a124/a134);
  a142=(a123-a124);
  a143=casadi_sq(a142);
  a143=(a143-a006);
  a144=casadi_sq(a013);
  a145=(a030*a144);
  a146=casadi_sq(a020);
  a145=(a145/a146);
  a147=casadi_sq(a142);
  a148=casadi_sq(a147);
  a149=(a145*a148);
  a150=(a142-a020);
  a151=casadi_sq(a150);
  a152=casadi_sq(a151);
  a153=(a149*a152);
  a143=(a143+a153);
  a153=(2.*a142);
  a154=(a040*a144);
  a154=(a154/a146);
  a155=casadi_sq(a142);
  a156=(a142*a155);
  a157=(a154*a156);
  a158=(a157*a152);
  a153=(a153+a158);
  a144=(a040*a144);
  a144=(a144/a146);
  a158=(a144*a148);
  a159=casadi_sq(a150);
  a160=(a150*a159);
  a161=(a158*a160);
  a153=(a153+a161);
  a143=(a143/a153);
  a161=(a142-a143);
  a162=casadi_sq(a161);
  a162=(a162-a006);
  a163=casadi_sq(a013);
  a164=(a030*a163);
  a165=casadi_sq(a020);
  a164=(a164/a165);
  a166=casadi_sq(a161);
  a167=casadi_sq(a166);
  a168=(a164*a167);
  a169=(a161-a020);
  a170=casadi_sq(a169);
  a171=casadi_sq(a170);
  a172=(a168*a171);
  a162=(a162+a172);
  a172=(2.*a161);
  a173=(a040*a163);
  a173=(a173/a165);
  a174=casadi_sq(a161);
  a175=(a161*a174);
  a176=(a173*a175);
  a177=(a176*a171);
  a172=(a172+a177);
  a163=(a040*a163);
  a163=(a163/a165);
  a177=(a163*a167);
  a178=casadi_sq(a169);
  a179=(a169*a178);
  a180=(a177*a179);
  a172=(a172+a180);
  a162=(a162/a172);
  a180=(a161-a162);
  a181=(a014*a180);
  a181=(a181/a020);
  a182=(a180-a020);
  a183=casadi_sq(a182);
  a184=(a181*a183);
  a185=atan(a184);
  a003=atan2(a003,a007);
  a185=(a185+a003);
  a003=cos(a185);
  a186=arg[5]? arg[5][1] : 0;
  a187=(a020*a186);
  a003=(a003*a187);
  a187=sin(a185);
  a188=(a020*a000);
  a187=(a187*a188);
  a003=(a003-a187);
  a011=(a011+a003);
  a008=(a008*a011);
  a187=(a000+a008);
  a005=(2.*a005);
  a188=(2.*a180);
  a189=casadi_sq(a180);
  a190=(2.*a189);
  a191=casadi_sq(a013);
  a191=(a030*a191);
  a192=casadi_sq(a020);
  a191=(a191/a192);
  a193=casadi_sq(a182);
  a194=casadi_sq(a193);
  a195=arg[5]? arg[5][5] : 0;
  a196=(a195/a006);
  a197=(a194*a196);
  a198=(a191*a197);
  a190=(a190*a198);
  a188=(a188*a190);
  a190=(2.*a180);
  a190=(a190*a196);
  a188=(a188+a190);
  a190=arg[5]? arg[5][4] : 0;
  a188=(a188+a190);
  a190=(a020-a180);
  a198=(2.*a190);
  a199=1.6666666666666666e-01;
  a200=(a199*a013);
  a201=(a200*a020);
  a202=1.;
  a203=casadi_sq(a190);
  a204=(a203/a192);
  a205=(a202-a204);
  a206=(a201*a205);
  a207=(a206*a190);
  a207=casadi_sq(a207);
  a207=(a202+a207);
  a207=(a009/a207);
  a208=(a190*a207);
  a201=(a201*a208);
  a209=(a199*a013);
  a210=3.;
  a203=(a210*a203);
  a211=-2.;
  a211=(a211-a204);
  a212=(a020*a211);
  a213=(a212*a190);
  a203=(a203+a213);
  a213=(a209*a203);
  a213=casadi_sq(a213);
  a213=(a202+a213);
  a213=(a010/a213);
  a209=(a209*a213);
  a190=(a190*a209);
  a214=(a020*a190);
  a201=(a201+a214);
  a214=(a201/a192);
  a210=(a210*a209);
  a214=(a214-a210);
  a198=(a198*a214);
  a206=(a206*a207);
  a212=(a212*a209);
  a206=(a206+a212);
  a198=(a198-a206);
  a188=(a188-a198);
  a206=(2.*a182);
  a193=(2.*a193);
  a189=casadi_sq(a189);
  a212=(a191*a189);
  a209=(a212*a196);
  a193=(a193*a209);
  a206=(a206*a193);
  a182=(2.*a182);
  a009=(a009+a010);
  a009=(a009+a003);
  a184=casadi_sq(a184);
  a202=(a202+a184);
  a009=(a009/a202);
  a202=(a181*a009);
  a182=(a182*a202);
  a206=(a206+a182);
  a188=(a188+a206);
  a183=(a183*a009);
  a009=(a183/a020);
  a014=(a014*a009);
  a188=(a188+a014);
  a014=(a188/a172);
  a182=casadi_sq(a180);
  a182=(a182-a006);
  a212=(a212*a194);
  a182=(a182+a212);
  a182=(a182/a006);
  a182=(a182/a006);
  a182=(a182*a195);
  a182=(a182+a196);
  a182=(a014-a182);
  a162=(a162/a172);
  a162=(a162*a188);
  a172=(a171*a162);
  a196=(a173*a172);
  a174=(a174*a196);
  a188=(a188+a174);
  a174=(2.*a161);
  a196=(a161*a196);
  a174=(a174*a196);
  a188=(a188+a174);
  a174=(2.*a162);
  a188=(a188+a174);
  a177=(a177*a162);
  a178=(a178*a177);
  a174=(2.*a169);
  a177=(a169*a177);
  a174=(a174*a177);
  a178=(a178+a174);
  a169=(2.*a169);
  a170=(2.*a170);
  a176=(a176*a162);
  a168=(a168*a014);
  a176=(a176-a168);
  a170=(a170*a176);
  a169=(a169*a170);
  a178=(a178+a169);
  a188=(a188+a178);
  a169=(2.*a161);
  a166=(2.*a166);
  a179=(a179*a162);
  a162=(a163*a179);
  a171=(a171*a014);
  a170=(a164*a171);
  a162=(a162-a170);
  a166=(a166*a162);
  a169=(a169*a166);
  a188=(a188+a169);
  a161=(2.*a161);
  a161=(a161*a014);
  a188=(a188-a161);
  a161=(a188/a153);
  a182=(a182+a161);
  a143=(a143/a153);
  a143=(a143*a188);
  a153=(a152*a143);
  a014=(a154*a153);
  a155=(a155*a014);
  a188=(a188+a155);
  a155=(2.*a142);
  a014=(a142*a014);
  a155=(a155*a014);
  a188=(a188+a155);
  a155=(2.*a143);
  a188=(a188+a155);
  a158=(a158*a143);
  a159=(a159*a158);
  a155=(2.*a150);
  a158=(a150*a158);
  a155=(a155*a158);
  a159=(a159+a155);
  a150=(2.*a150);
  a151=(2.*a151);
  a157=(a157*a143);
  a149=(a149*a161);
  a157=(a157-a149);
  a151=(a151*a157);
  a150=(a150*a151);
  a159=(a159+a150);
  a188=(a188+a159);
  a150=(2.*a142);
  a147=(2.*a147);
  a160=(a160*a143);
  a143=(a144*a160);
  a152=(a152*a161);
  a151=(a145*a152);
  a143=(a143-a151);
  a147=(a147*a143);
  a150=(a150*a147);
  a188=(a188+a150);
  a142=(2.*a142);
  a142=(a142*a161);
  a188=(a188-a142);
  a142=(a188/a134);
  a182=(a182+a142);
  a124=(a124/a134);
  a124=(a124*a188);
  a134=(a133*a124);
  a161=(a135*a134);
  a136=(a136*a161);
  a188=(a188+a136);
  a136=(2.*a123);
  a161=(a123*a161);
  a136=(a136*a161);
  a188=(a188+a136);
  a136=(2.*a124);
  a188=(a188+a136);
  a139=(a139*a124);
  a140=(a140*a139);
  a136=(2.*a131);
  a139=(a131*a139);
  a136=(a136*a139);
  a140=(a140+a136);
  a131=(2.*a131);
  a132=(2.*a132);
  a138=(a138*a124);
  a130=(a130*a142);
  a138=(a138-a130);
  a132=(a132*a138);
  a131=(a131*a132);
  a140=(a140+a131);
  a188=(a188+a140);
  a131=(2.*a123);
  a128=(2.*a128);
  a141=(a141*a124);
  a124=(a125*a141);
  a133=(a133*a142);
  a132=(a126*a133);
  a124=(a124-a132);
  a128=(a128*a124);
  a131=(a131*a128);
  a188=(a188+a131);
  a123=(2.*a123);
  a123=(a123*a142);
  a188=(a188-a123);
  a123=(a188/a115);
  a182=(a182+a123);
  a105=(a105/a115);
  a105=(a105*a188);
  a115=(a114*a105);
  a142=(a116*a115);
  a117=(a117*a142);
  a188=(a188+a117);
  a117=(2.*a104);
  a142=(a104*a142);
  a117=(a117*a142);
  a188=(a188+a117);
  a117=(2.*a105);
  a188=(a188+a117);
  a120=(a120*a105);
  a121=(a121*a120);
  a117=(2.*a112);
  a120=(a112*a120);
  a117=(a117*a120);
  a121=(a121+a117);
  a112=(2.*a112);
  a113=(2.*a113);
  a119=(a119*a105);
  a111=(a111*a123);
  a119=(a119-a111);
  a113=(a113*a119);
  a112=(a112*a113);
  a121=(a121+a112);
  a188=(a188+a121);
  a112=(2.*a104);
  a109=(2.*a109);
  a122=(a122*a105);
  a105=(a106*a122);
  a114=(a114*a123);
  a113=(a107*a114);
  a105=(a105-a113);
  a109=(a109*a105);
  a112=(a112*a109);
  a188=(a188+a112);
  a104=(2.*a104);
  a104=(a104*a123);
  a188=(a188-a104);
  a104=(a188/a096);
  a182=(a182+a104);
  a086=(a086/a096);
  a086=(a086*a188);
  a096=(a095*a086);
  a123=(a097*a096);
  a098=(a098*a123);
  a188=(a188+a098);
  a098=(2.*a085);
  a123=(a085*a123);
  a098=(a098*a123);
  a188=(a188+a098);
  a098=(2.*a086);
  a188=(a188+a098);
  a101=(a101*a086);
  a102=(a102*a101);
  a098=(2.*a093);
  a101=(a093*a101);
  a098=(a098*a101);
  a102=(a102+a098);
  a093=(2.*a093);
  a094=(2.*a094);
  a100=(a100*a086);
  a092=(a092*a104);
  a100=(a100-a092);
  a094=(a094*a100);
  a093=(a093*a094);
  a102=(a102+a093);
  a188=(a188+a102);
  a093=(2.*a085);
  a090=(2.*a090);
  a103=(a103*a086);
  a086=(a087*a103);
  a095=(a095*a104);
  a094=(a088*a095);
  a086=(a086-a094);
  a090=(a090*a086);
  a093=(a093*a090);
  a188=(a188+a093);
  a085=(2.*a085);
  a085=(a085*a104);
  a188=(a188-a085);
  a085=(a188/a077);
  a182=(a182+a085);
  a067=(a067/a077);
  a067=(a067*a188);
  a077=(a076*a067);
  a104=(a078*a077);
  a079=(a079*a104);
  a188=(a188+a079);
  a079=(2.*a066);
  a104=(a066*a104);
  a079=(a079*a104);
  a188=(a188+a079);
  a079=(2.*a067);
  a188=(a188+a079);
  a082=(a082*a067);
  a083=(a083*a082);
  a079=(2.*a074);
  a082=(a074*a082);
  a079=(a079*a082);
  a083=(a083+a079);
  a074=(2.*a074);
  a075=(2.*a075);
  a081=(a081*a067);
  a073=(a073*a085);
  a081=(a081-a073);
  a075=(a075*a081);
  a074=(a074*a075);
  a083=(a083+a074);
  a188=(a188+a083);
  a074=(2.*a066);
  a071=(2.*a071);
  a084=(a084*a067);
  a067=(a068*a084);
  a076=(a076*a085);
  a075=(a069*a076);
  a067=(a067-a075);
  a071=(a071*a067);
  a074=(a074*a071);
  a188=(a188+a074);
  a066=(2.*a066);
  a066=(a066*a085);
  a188=(a188-a066);
  a066=(a188/a058);
  a182=(a182+a066);
  a048=(a048/a058);
  a048=(a048*a188);
  a058=(a057*a048);
  a085=(a059*a058);
  a060=(a060*a085);
  a188=(a188+a060);
  a060=(2.*a047);
  a085=(a047*a085);
  a060=(a060*a085);
  a188=(a188+a060);
  a060=(2.*a048);
  a188=(a188+a060);
  a063=(a063*a048);
  a064=(a064*a063);
  a060=(2.*a055);
  a063=(a055*a063);
  a060=(a060*a063);
  a064=(a064+a060);
  a055=(2.*a055);
  a056=(2.*a056);
  a062=(a062*a048);
  a054=(a054*a066);
  a062=(a062-a054);
  a056=(a056*a062);
  a055=(a055*a056);
  a064=(a064+a055);
  a188=(a188+a064);
  a055=(2.*a047);
  a052=(2.*a052);
  a065=(a065*a048);
  a048=(a049*a065);
  a057=(a057*a066);
  a056=(a050*a057);
  a048=(a048-a056);
  a052=(a052*a048);
  a055=(a055*a052);
  a188=(a188+a055);
  a047=(2.*a047);
  a047=(a047*a066);
  a188=(a188-a047);
  a047=(a188/a039);
  a182=(a182+a047);
  a066=(a002<=a026);
  a026=(a026<=a002);
  a002=(a026+a066);
  a066=(a066/a002);
  a029=(a029/a039);
  a029=(a029*a188);
  a039=(a038*a029);
  a055=(a041*a039);
  a052=(a028*a055);
  a048=(2.*a027);
  a046=(a046*a029);
  a056=(a031*a046);
  a038=(a038*a047);
  a062=(a032*a038);
  a056=(a056-a062);
  a048=(a048*a056);
  a052=(a052+a048);
  a052=(a052-a047);
  a027=(a027*a055);
  a188=(a188+a027);
  a027=(2.*a029);
  a188=(a188+a027);
  a044=(a044*a029);
  a045=(a045*a044);
  a027=(2.*a036);
  a044=(a036*a044);
  a027=(a027*a044);
  a045=(a045+a027);
  a036=(2.*a036);
  a037=(2.*a037);
  a043=(a043*a029);
  a035=(a035*a047);
  a043=(a043-a035);
  a037=(a037*a043);
  a036=(a036*a037);
  a045=(a045+a036);
  a188=(a188+a045);
  a028=(2.*a028);
  a188=(a188/a028);
  a052=(a052+a188);
  a066=(a066*a052);
  a182=(a182+a066);
  a023=(2.*a023);
  a024=(2.*a024);
  a188=(a019*a066);
  a024=(a024*a188);
  a023=(a023*a024);
  a022=(2.*a022);
  a022=(a023/a022);
  a182=(a182+a022);
  a006=(2.*a006);
  a025=(a025*a066);
  a066=(a025/a021);
  a018=(a018*a066);
  a016=(a016*a018);
  a006=(a006*a016);
  a182=(a182+a006);
  a026=(a026/a002);
  a026=(a026*a052);
  a015=(a015*a026);
  a182=(a182+a015);
  a005=(a005*a182);
  a187=(a187-a005);
  if (res[0]!=0) res[0][0]=a187;
  a007=(a007/a004);
  a007=(a007*a011);
  a011=(a186-a007);
  a001=(2.*a001);
  a001=(a001*a182);
  a011=(a011-a001);
  if (res[0]!=0) res[0][1]=a011;
  a005=(a005-a008);
  if (res[1]!=0) res[1][0]=a005;
  a007=(a007+a001);
  if (res[1]!=0) res[1][1]=a007;
  a007=(2.*a013);
  a189=(a189*a197);
  a197=(a189/a192);
  a197=(a030*a197);
  a007=(a007*a197);
  a205=(a205*a208);
  a208=(a020*a205);
  a208=(a199*a208);
  a007=(a007-a208);
  a203=(a203*a213);
  a199=(a199*a203);
  a007=(a007-a199);
  a199=(2.*a013);
  a179=(a167*a179);
  a203=(a179/a165);
  a203=(a040*a203);
  a175=(a175*a172);
  a172=(a175/a165);
  a172=(a040*a172);
  a203=(a203+a172);
  a167=(a167*a171);
  a171=(a167/a165);
  a171=(a030*a171);
  a203=(a203-a171);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a160=(a148*a160);
  a203=(a160/a146);
  a203=(a040*a203);
  a156=(a156*a153);
  a153=(a156/a146);
  a153=(a040*a153);
  a203=(a203+a153);
  a148=(a148*a152);
  a152=(a148/a146);
  a152=(a030*a152);
  a203=(a203-a152);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a141=(a129*a141);
  a203=(a141/a127);
  a203=(a040*a203);
  a137=(a137*a134);
  a134=(a137/a127);
  a134=(a040*a134);
  a203=(a203+a134);
  a129=(a129*a133);
  a133=(a129/a127);
  a133=(a030*a133);
  a203=(a203-a133);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a122=(a110*a122);
  a203=(a122/a108);
  a203=(a040*a203);
  a118=(a118*a115);
  a115=(a118/a108);
  a115=(a040*a115);
  a203=(a203+a115);
  a110=(a110*a114);
  a114=(a110/a108);
  a114=(a030*a114);
  a203=(a203-a114);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a103=(a091*a103);
  a203=(a103/a089);
  a203=(a040*a203);
  a099=(a099*a096);
  a096=(a099/a089);
  a096=(a040*a096);
  a203=(a203+a096);
  a091=(a091*a095);
  a095=(a091/a089);
  a095=(a030*a095);
  a203=(a203-a095);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a084=(a072*a084);
  a203=(a084/a070);
  a203=(a040*a203);
  a080=(a080*a077);
  a077=(a080/a070);
  a077=(a040*a077);
  a203=(a203+a077);
  a072=(a072*a076);
  a076=(a072/a070);
  a076=(a030*a076);
  a203=(a203-a076);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a065=(a053*a065);
  a203=(a065/a051);
  a203=(a040*a203);
  a061=(a061*a058);
  a058=(a061/a051);
  a058=(a040*a058);
  a203=(a203+a058);
  a053=(a053*a057);
  a057=(a053/a051);
  a057=(a030*a057);
  a203=(a203-a057);
  a199=(a199*a203);
  a007=(a007+a199);
  a199=(2.*a013);
  a046=(a034*a046);
  a203=(a046/a033);
  a203=(a040*a203);
  a042=(a042*a039);
  a039=(a042/a033);
  a040=(a040*a039);
  a203=(a203+a040);
  a034=(a034*a038);
  a038=(a034/a033);
  a030=(a030*a038);
  a203=(a203-a030);
  a199=(a199*a203);
  a007=(a007+a199);
  a013=(2.*a013);
  a017=(a017*a066);
  a013=(a013*a017);
  a007=(a007+a013);
  a180=(a180*a009);
  a012=(a012*a180);
  a007=(a007+a012);
  if (res[2]!=0) res[2][0]=a007;
  a200=(a200*a205);
  a211=(a211*a190);
  a200=(a200+a211);
  a211=(2.*a020);
  a191=(a191/a192);
  a191=(a191*a189);
  a204=(a204/a192);
  a204=(a204*a201);
  a191=(a191+a204);
  a211=(a211*a191);
  a200=(a200+a211);
  a198=(a198-a200);
  a200=sin(a185);
  a200=(a200*a186);
  a198=(a198+a200);
  a185=cos(a185);
  a185=(a185*a000);
  a198=(a198+a185);
  a198=(a198-a206);
  a181=(a181/a020);
  a181=(a181*a183);
  a198=(a198-a181);
  a198=(a198-a178);
  a178=(2.*a020);
  a164=(a164/a165);
  a164=(a164*a167);
  a163=(a163/a165);
  a163=(a163*a179);
  a173=(a173/a165);
  a173=(a173*a175);
  a163=(a163+a173);
  a164=(a164-a163);
  a178=(a178*a164);
  a198=(a198+a178);
  a198=(a198-a159);
  a159=(2.*a020);
  a145=(a145/a146);
  a145=(a145*a148);
  a144=(a144/a146);
  a144=(a144*a160);
  a154=(a154/a146);
  a154=(a154*a156);
  a144=(a144+a154);
  a145=(a145-a144);
  a159=(a159*a145);
  a198=(a198+a159);
  a198=(a198-a140);
  a140=(2.*a020);
  a126=(a126/a127);
  a126=(a126*a129);
  a125=(a125/a127);
  a125=(a125*a141);
  a135=(a135/a127);
  a135=(a135*a137);
  a125=(a125+a135);
  a126=(a126-a125);
  a140=(a140*a126);
  a198=(a198+a140);
  a198=(a198-a121);
  a121=(2.*a020);
  a107=(a107/a108);
  a107=(a107*a110);
  a106=(a106/a108);
  a106=(a106*a122);
  a116=(a116/a108);
  a116=(a116*a118);
  a106=(a106+a116);
  a107=(a107-a106);
  a121=(a121*a107);
  a198=(a198+a121);
  a198=(a198-a102);
  a102=(2.*a020);
  a088=(a088/a089);
  a088=(a088*a091);
  a087=(a087/a089);
  a087=(a087*a103);
  a097=(a097/a089);
  a097=(a097*a099);
  a087=(a087+a097);
  a088=(a088-a087);
  a102=(a102*a088);
  a198=(a198+a102);
  a198=(a198-a083);
  a083=(2.*a020);
  a069=(a069/a070);
  a069=(a069*a072);
  a068=(a068/a070);
  a068=(a068*a084);
  a078=(a078/a070);
  a078=(a078*a080);
  a068=(a068+a078);
  a069=(a069-a068);
  a083=(a083*a069);
  a198=(a198+a083);
  a198=(a198-a064);
  a064=(2.*a020);
  a050=(a050/a051);
  a050=(a050*a053);
  a049=(a049/a051);
  a049=(a049*a065);
  a059=(a059/a051);
  a059=(a059*a061);
  a049=(a049+a059);
  a050=(a050-a049);
  a064=(a064*a050);
  a198=(a198+a064);
  a198=(a198-a045);
  a045=(2.*a020);
  a032=(a032/a033);
  a032=(a032*a034);
  a031=(a031/a033);
  a031=(a031*a046);
  a041=(a041/a033);
  a041=(a041*a042);
  a031=(a031+a041);
  a032=(a032-a031);
  a045=(a045*a032);
  a198=(a198+a045);
  a198=(a198-a023);
  a020=(2.*a020);
  a019=(a019/a021);
  a019=(a019*a025);
  a020=(a020*a019);
  a198=(a198-a020);
  if (res[3]!=0) res[3][0]=a198;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)iw; (void)w; (void)mem;
  return casadi_f19(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_forward_port_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_forward_port_force_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_forward_port_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void adj1_flexjac_forward_port_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_forward_port_force_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int adj1_flexjac_forward_port_force_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real adj1_flexjac_forward_port_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_forward_port_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "wrist_position";
    case 1: return "port_position";
    case 2: return "force_over_ei";
    case 3: return "length";
    case 4: return "out_out";
    case 5: return "adj_out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* adj1_flexjac_forward_port_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "adj_wrist_position";
    case 1: return "adj_port_position";
    case 2: return "adj_force_over_ei";
    case 3: return "adj_length";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_forward_port_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s10;
    case 5: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* adj1_flexjac_forward_port_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int adj1_flexjac_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif
