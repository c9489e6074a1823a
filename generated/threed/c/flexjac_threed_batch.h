/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The 3-D pipeline as a structure-of-rows loop that gcc vectorizes with libmvec
 * (derive/threed/simd3d.py).  Build: -O3 -ffast-math -fopenmp, link -lmvec.
 *
 * Structure of arrays: wrist[k * n + i], tip[k * n + i] is coordinate k (x, y, z, qx, qy, qz,
 * qw; unit quaternion scalar last) of row i; sign_hint: [3], not along any shaft (the caller
 * rechecks rows where it is); flexjac_threed_batch: out[k * n + i] is output k of row i, k < 67
 * (flexjac_threed_api.h's layout); flexjac_threed_batch_j: the same for the J block only (k < 9), its
 * plane by the certified repeated squaring of derive/threed/plane_power.py (the sign hint's
 * distance from the shaft tested through the plane normal: |h x v3| >= |b.h|).
 * codes[i]: 0 for a row whose
 * out is the flexion path's answer, FLEXJAC_THREED_BATCH_RECHECK for a row the caller must
 * re-evaluate with flexjac_threed_flexion_jacobian (the checked path decides its code).
 * No allocation, no state.
 */
#ifndef FLEXJAC_THREED_BATCH_H
#define FLEXJAC_THREED_BATCH_H
#define FLEXJAC_THREED_BATCH_RECHECK 100
#ifdef __cplusplus
extern "C" {
#endif
void flexjac_threed_batch(long n, const double *wrist, const double *tip, double length,
              const double *sign_hint, double bending_tol, double *out, int *codes);
void flexjac_threed_batch_j(long n, const double *wrist, const double *tip, double length,
                const double *sign_hint, double bending_tol, double *out, int *codes);
#ifdef __cplusplus
}
#endif
#endif
