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
#ifndef FLEXJAC_BATCH_H_INCLUDED
#define FLEXJAC_BATCH_H_INCLUDED

#if defined(__cplusplus)
#define FLEXJAC_RESTRICT __restrict
#else
#define FLEXJAC_RESTRICT restrict
#endif

#include "flexjac_decide.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FLEXJAC_BATCH_FLEXION 0
#define FLEXJAC_BATCH_NO_PORT_STRAIGHT 4
#define FLEXJAC_BATCH_NO_PORT_OUTSIDE 5
#define FLEXJAC_BATCH_NO_PORT_NONFINITE 6
#define FLEXJAC_BATCH_N_ESTIMATE 7

void flexjac_batch_flexion_jacobian(long n, const double *FLEXJAC_RESTRICT xw, const double *FLEXJAC_RESTRICT yw, const double *FLEXJAC_RESTRICT thw, const double *FLEXJAC_RESTRICT xt, const double *FLEXJAC_RESTRICT yt, const double *FLEXJAC_RESTRICT tht,
    double length, double bending_tol, double *FLEXJAC_RESTRICT j11, double *FLEXJAC_RESTRICT j12, double *FLEXJAC_RESTRICT j21, double *FLEXJAC_RESTRICT j22, int *FLEXJAC_RESTRICT status);
void flexjac_batch_flexion_jacobian_info(long n, const double *FLEXJAC_RESTRICT xw, const double *FLEXJAC_RESTRICT yw, const double *FLEXJAC_RESTRICT thw, const double *FLEXJAC_RESTRICT xt, const double *FLEXJAC_RESTRICT yt, const double *FLEXJAC_RESTRICT tht,
    double length, double bending_tol, double *FLEXJAC_RESTRICT j11, double *FLEXJAC_RESTRICT j12, double *FLEXJAC_RESTRICT j21, double *FLEXJAC_RESTRICT j22, double *FLEXJAC_RESTRICT port_arc_length, double *FLEXJAC_RESTRICT port_force_over_ei, double *FLEXJAC_RESTRICT port_deflection, double *FLEXJAC_RESTRICT port_x, double *FLEXJAC_RESTRICT port_y, double *FLEXJAC_RESTRICT chord_angle, double *FLEXJAC_RESTRICT slope_difference, int *FLEXJAC_RESTRICT status);
int flexjac_batch_flexion_jacobian_one(const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT tip, double length,
    double bending_tol, double *FLEXJAC_RESTRICT J);
int flexjac_batch_flexion_jacobian_rows(long n, const double *FLEXJAC_RESTRICT wrist, long wrist_stride,
    const double *FLEXJAC_RESTRICT tip, long tip_stride, double length, double bending_tol,
    double *FLEXJAC_RESTRICT J, int *FLEXJAC_RESTRICT status);

typedef void flexjac_batch_flexion_jacobian_fn(long n, const double *FLEXJAC_RESTRICT xw, const double *FLEXJAC_RESTRICT yw, const double *FLEXJAC_RESTRICT thw, const double *FLEXJAC_RESTRICT xt, const double *FLEXJAC_RESTRICT yt, const double *FLEXJAC_RESTRICT tht,
    double length, double bending_tol, double *FLEXJAC_RESTRICT j11, double *FLEXJAC_RESTRICT j12, double *FLEXJAC_RESTRICT j21, double *FLEXJAC_RESTRICT j22, int *FLEXJAC_RESTRICT status);
typedef void flexjac_batch_flexion_jacobian_info_fn(long n, const double *FLEXJAC_RESTRICT xw, const double *FLEXJAC_RESTRICT yw, const double *FLEXJAC_RESTRICT thw, const double *FLEXJAC_RESTRICT xt, const double *FLEXJAC_RESTRICT yt, const double *FLEXJAC_RESTRICT tht,
    double length, double bending_tol, double *FLEXJAC_RESTRICT j11, double *FLEXJAC_RESTRICT j12, double *FLEXJAC_RESTRICT j21, double *FLEXJAC_RESTRICT j22, double *FLEXJAC_RESTRICT port_arc_length, double *FLEXJAC_RESTRICT port_force_over_ei, double *FLEXJAC_RESTRICT port_deflection, double *FLEXJAC_RESTRICT port_x, double *FLEXJAC_RESTRICT port_y, double *FLEXJAC_RESTRICT chord_angle, double *FLEXJAC_RESTRICT slope_difference, int *FLEXJAC_RESTRICT status);
typedef int flexjac_batch_flexion_jacobian_rows_fn(long n, const double *FLEXJAC_RESTRICT wrist, long wrist_stride,
    const double *FLEXJAC_RESTRICT tip, long tip_stride, double length, double bending_tol,
    double *FLEXJAC_RESTRICT J, int *FLEXJAC_RESTRICT status);

#ifdef __cplusplus
} /* extern "C" */
#endif
#endif
