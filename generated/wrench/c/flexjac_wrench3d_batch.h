/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Written by derive/wrench/simd3d.py (SymPy 1.14.0): the 3-D pinned wrench
 * inversion of derive/wrench/threed.py (4 Newton steps on eq. (18) in the bending plane span(p_p - p_w, f)),
 * for -O3 -ffast-math -fopenmp (+ -march per CPU level), -lmvec.
 * status: 0 valid, 1 outside, 2 nonfinite, 3 no_convergence, 4 moment
 *   (the keys of the manifest's model_meta.reasons).
 */
#ifndef FLEXJAC_WRENCH3D_BATCH_H_INCLUDED
#define FLEXJAC_WRENCH3D_BATCH_H_INCLUDED

#if defined(__cplusplus)
#define FLEXJAC_RESTRICT __restrict
#else
#define FLEXJAC_RESTRICT restrict
#endif

/* the status codes are flexjac_wrench_batch.h's FLEXJAC_WRENCH_STATUS_* (the same reasons) */
#define FLEXJAC_WRENCH3D_N_OUT 34

#ifdef __cplusplus
extern "C" {
#endif

int flexjac_wrench3d_pinned_one(const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT wrench,
    const double *FLEXJAC_RESTRICT port, double length, double ei, double sensor, double moment_limit, double *FLEXJAC_RESTRICT out);
void flexjac_wrench3d_pinned_batch(long n, const double *FLEXJAC_RESTRICT wrist, long wrist_stride,
    const double *FLEXJAC_RESTRICT wrench, long wrench_stride, const double *FLEXJAC_RESTRICT port, long port_stride,
    double length, double ei, double sensor, double moment_limit, double *FLEXJAC_RESTRICT out, int *FLEXJAC_RESTRICT status);

typedef int flexjac_wrench3d_pinned_one_fn(const double *FLEXJAC_RESTRICT wrist, const double *FLEXJAC_RESTRICT wrench,
    const double *FLEXJAC_RESTRICT port, double length, double ei, double sensor, double moment_limit, double *FLEXJAC_RESTRICT out);
typedef void flexjac_wrench3d_pinned_batch_fn(long n, const double *FLEXJAC_RESTRICT wrist, long wrist_stride,
    const double *FLEXJAC_RESTRICT wrench, long wrench_stride, const double *FLEXJAC_RESTRICT port, long port_stride,
    double length, double ei, double sensor, double moment_limit, double *FLEXJAC_RESTRICT out, int *FLEXJAC_RESTRICT status);

#ifdef __cplusplus
} /* extern "C" */
#endif
#endif
