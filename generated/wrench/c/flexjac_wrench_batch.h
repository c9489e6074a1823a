/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Written by derive/wrench_simd.py (SymPy 1.14.0): the pinned wrench inversion
 * of derive/wrench_fast.py (4 Newton steps on eq. (18) from the straight shaft, F_p/EI
 * in closed form), for -O3 -ffast-math -fopenmp (+ -march per CPU level), -lmvec.
 * status: 0 valid, 1 outside, 2 nonfinite, 3 no_convergence, 4 moment
 *   (the keys of the manifest's model_meta.reasons).
 */
#ifndef FLEXJAC_WRENCH_BATCH_H_INCLUDED
#define FLEXJAC_WRENCH_BATCH_H_INCLUDED

#if defined(__cplusplus)
#define FLEXJAC_RESTRICT __restrict
#else
#define FLEXJAC_RESTRICT restrict
#endif

#define FLEXJAC_WRENCH_STATUS_VALID 0
#define FLEXJAC_WRENCH_STATUS_OUTSIDE 1
#define FLEXJAC_WRENCH_STATUS_NONFINITE 2
#define FLEXJAC_WRENCH_STATUS_NO_CONVERGENCE 3
#define FLEXJAC_WRENCH_STATUS_MOMENT 4
#define FLEXJAC_WRENCH_N_OUT 17

#ifdef __cplusplus
extern "C" {
#endif

int flexjac_wrench_pinned_one(const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT wrench,
    const double *FLEXJAC_RESTRICT port, double length, double ei, double moment_limit, double *FLEXJAC_RESTRICT out);
void flexjac_wrench_pinned_batch(long n, const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT wrench,
    const double *FLEXJAC_RESTRICT port, long port_rows, double length, double ei, double moment_limit,
    double *FLEXJAC_RESTRICT J, double *FLEXJAC_RESTRICT port_arc_length, double *FLEXJAC_RESTRICT port_force_over_ei, double *FLEXJAC_RESTRICT port_force, double *FLEXJAC_RESTRICT port_deflection, double *FLEXJAC_RESTRICT chord_angle, double *FLEXJAC_RESTRICT tip_pose, double *FLEXJAC_RESTRICT tip_force, double *FLEXJAC_RESTRICT tip_force_axial, double *FLEXJAC_RESTRICT tip_force_over_ei, double *FLEXJAC_RESTRICT wrist_angle_residual, double *FLEXJAC_RESTRICT clamp_moment, int *FLEXJAC_RESTRICT status);

typedef int flexjac_wrench_pinned_one_fn(const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT wrench,
    const double *FLEXJAC_RESTRICT port, double length, double ei, double moment_limit, double *FLEXJAC_RESTRICT out);
typedef void flexjac_wrench_pinned_batch_fn(long n, const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT wrench,
    const double *FLEXJAC_RESTRICT port, long port_rows, double length, double ei, double moment_limit,
    double *FLEXJAC_RESTRICT J, double *FLEXJAC_RESTRICT port_arc_length, double *FLEXJAC_RESTRICT port_force_over_ei, double *FLEXJAC_RESTRICT port_force, double *FLEXJAC_RESTRICT port_deflection, double *FLEXJAC_RESTRICT chord_angle, double *FLEXJAC_RESTRICT tip_pose, double *FLEXJAC_RESTRICT tip_force, double *FLEXJAC_RESTRICT tip_force_axial, double *FLEXJAC_RESTRICT tip_force_over_ei, double *FLEXJAC_RESTRICT wrist_angle_residual, double *FLEXJAC_RESTRICT clamp_moment, int *FLEXJAC_RESTRICT status);

#ifdef __cplusplus
} /* extern "C" */
#endif
#endif
