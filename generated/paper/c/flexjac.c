/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Symbol prefix: flexjac_   (written with CasADi 3.8.2)
 * ABI: int NAME(const double** arg, double** res, long long* iw, double* w, int mem);
 *   arg[i] -> input vector i, res[0] -> the single output vector (row-major
 *   for matrices); iw/w are caller-owned work (sizes NAME_SZ_IW/NAME_SZ_W,
 *   0 for every function here); no allocation, no mutable static state.
 *   Path codes and the status logic of the pipeline: flexjac_decide.h.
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
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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


#ifdef __cplusplus
} /* extern "C" */
#endif
