/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The C API of the 3-D model (derive/threed/emit3d.py): status-returning entry points.
 * Re-entrant, no allocation, no mutable static state; every symbol prefixed flexjac_threed_.
 *
 * Units SI, world frame.  Pose: double[7] = {x, y, z, qx, qy, qz, qw}: position (m) and the
 *   unit quaternion, scalar last (scipy as_quat / ROS), rotating the sensor frame into the
 *   world, the sensor's +z along the shaft tangent from the wrist toward the tip.  A quaternion
 *   whose norm is within FLEXJAC_THREED_QUATERNION_NORM_TOL of 1 (a tracker's 4-decimal or
 *   float32 output) is divided by its norm; beyond it the pose is refused.
 * out: double[FLEXJAC_THREED_N_OUT] = five row-major 3x3 blocks then the estimate:
 *   J          d p_tip[i] / d p_wrist[j]  (F_p/EI held, port fixed: the paper's reading)
 *   W          tip angular velocity (world, rad/m) per unit wrist velocity along world j (exact)
 *   W_REG      the same, registration only (the paper's "only the registration changes")
 *   J_TIP_HELD, W_TIP_HELD: the same with F_t/EI held (the planar Fig. 6 reading)
 *   estimate (offset FLEXJAC_THREED_OUT_ESTIMATE):
 *   [ 0] port_arc_length (m, a: wrist to port along the shaft (eq. 12))
 *   [ 1] port_force_over_ei (1/m^2, F_p/EI (eq. 11); > 0 pushes the port along -in_plane_normal)
 *   [ 2] port_x (m, world (eq. 8))
 *   [ 3] port_y (m, world)
 *   [ 4] port_z (m, world)
 *   [ 5] plane_normal_x (1, b: unit normal of the bending plane, b . sign_hint >= 0)
 *   [ 6] plane_normal_y (1)
 *   [ 7] plane_normal_z (1)
 *   [ 8] chord_direction_x (1, e: unit chord wrist -> tip, in the plane)
 *   [ 9] chord_direction_y (1)
 *   [10] chord_direction_z (1)
 *   [11] in_plane_normal_x (1, n = b x e: the deflection direction)
 *   [12] in_plane_normal_y (1)
 *   [13] in_plane_normal_z (1)
 *   [14] plane_residual (1, lam_1: sum of squared out-of-plane sines (0 noise-free))
 *   [15] plane_definition (1, lam_2: how well the plane is defined, ~ (bending angle)^2)
 *   [16] twist (rad, about the tip tangent (0 for a torsion-free shaft))
 *   [17] slope_difference (1, y_m'(L) - y_m'(0): the bending the poses show)
 *   [18] port_deflection (m, y_m(a), eq. (10))
 *   [19] wrist_tangent_along_chord (1, t_w . chord direction (<= 0: tip behind))
 *   [20] tip_tangent_along_chord (1, t_t . chord direction (<= 0: tip behind))
 *   [21] hint_off_shaft (1, sine between the sign hint and the shaft axis)
 * port_hint: NULL or the port [3] (m, world): where the poses cannot locate the port
 *   (straight shaft, ...), the 3-D lever about it (codes 1-3; J, W are eq. 17 in 3-D).
 * sign_hint: NULL (world +z; +x where +z is along the shaft) or a direction [3] choosing the
 *   sign of the plane normal (b . sign_hint >= 0): only b and F_p/EI depend on it.
 *
 * Return value: the path code (flexjac_threed_decide.h). 0-3: the blocks are usable;
 * 4-11: the five blocks are NaN (the estimate is kept for diagnosis):
 *    0 FLEXJAC_THREED_PATH_FLEXION: flexion model: bending plane, port and force located from the poses
 *    1 FLEXJAC_THREED_PATH_HINT_STRAIGHT: straight shaft (|slope difference| <= bending_tol): 3-D lever about port_hint
 *    2 FLEXJAC_THREED_PATH_HINT_OUTSIDE: port estimate outside the shaft (a not in (0, L)): 3-D lever about port_hint
 *    3 FLEXJAC_THREED_PATH_HINT_NONFINITE: flexion Jacobian not finite (deflection beyond the model): 3-D lever about port_hint
 *    4 FLEXJAC_THREED_PATH_NO_PORT_STRAIGHT: straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint
 *    5 FLEXJAC_THREED_PATH_NO_PORT_OUTSIDE: port estimate outside the shaft (a not in (0, L)); pass port_hint
 *    6 FLEXJAC_THREED_PATH_NO_PORT_NONFINITE: flexion Jacobian not finite (deflection beyond the model); pass port_hint
 *    7 FLEXJAC_THREED_PATH_HINT_AT_WRIST: port_hint coincides with the wrist: no lever Jacobian
 *    8 FLEXJAC_THREED_PATH_TIP_BEHIND: a tangent points away from the tip (t . chord <= 0): the tip is behind the wrist along the shaft, the end slopes (eqs. 13-14) are undefined
 *    9 FLEXJAC_THREED_PATH_PLANE_RESIDUAL: the chord and the tangents disagree with one bending plane (plane residual lam_1 > 0.0025, ~0.05 rad out of plane): beyond what the model absorbs
 *   10 FLEXJAC_THREED_PATH_TWIST: retired, never returned: the relative roll of the sensors (Estimate3D.twist) enters neither J, W nor the estimate, so no row is refused for it
 *   11 FLEXJAC_THREED_PATH_HINT_LEVER_NONFINITE: lever Jacobian about port_hint not finite (port_hint too far from the wrist)
 * Negative: the input is refused (every output NaN):
 *  -1 FLEXJAC_THREED_ERR_NULL_ARGUMENT: a required pointer argument is NULL
 *  -2 FLEXJAC_THREED_ERR_BAD_LENGTH: length must be a finite number > 0 (m)
 *  -3 FLEXJAC_THREED_ERR_BAD_BENDING_TOL: bending_tol must be a finite number >= 0
 *  -4 FLEXJAC_THREED_ERR_NONFINITE_INPUT: an input (pose, port_hint, sign_hint) is Inf or NaN
 *  -5 FLEXJAC_THREED_ERR_POSES_COINCIDE: wrist and tip closer than 1e-12 of length: the chord is undefined (is length in m?)
 *  -6 FLEXJAC_THREED_ERR_WRIST_QUATERNION: the wrist quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)
 *  -7 FLEXJAC_THREED_ERR_TIP_QUATERNION: the tip quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)
 *  -8 FLEXJAC_THREED_ERR_HINT_ALONG_SHAFT: sign_hint is zero or along the shaft (sine to the shaft axis < 0.001): it cannot choose the sign of the plane normal
 */
#ifndef FLEXJAC_THREED_API_H_INCLUDED
#define FLEXJAC_THREED_API_H_INCLUDED

#include "flexjac_threed.h"
#include "flexjac_threed_decide.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef FLEXJAC_VERSION_MAJOR /* flexjac's release (pyproject.toml), in every API header */
#define FLEXJAC_VERSION_MAJOR 0
#define FLEXJAC_VERSION_MINOR 1
#define FLEXJAC_VERSION_PATCH 0
#define FLEXJAC_VERSION_STRING "0.1.0"
/* one number for comparisons: 10000 * major + 100 * minor + patch */
#define FLEXJAC_VERSION (FLEXJAC_VERSION_MAJOR * 10000 + FLEXJAC_VERSION_MINOR * 100 + FLEXJAC_VERSION_PATCH)
#endif

#define FLEXJAC_THREED_N_OUT 67
#define FLEXJAC_THREED_N_ESTIMATE 22
#define FLEXJAC_THREED_OUT_J 0
#define FLEXJAC_THREED_OUT_W 9
#define FLEXJAC_THREED_OUT_W_REG 18
#define FLEXJAC_THREED_OUT_J_TIP_HELD 27
#define FLEXJAC_THREED_OUT_W_TIP_HELD 36
#define FLEXJAC_THREED_OUT_ESTIMATE 45
enum flexjac_threed_estimate_index {
    FLEXJAC_THREED_EST_PORT_ARC_LENGTH = 0,
    FLEXJAC_THREED_EST_PORT_FORCE_OVER_EI = 1,
    FLEXJAC_THREED_EST_PORT_X = 2,
    FLEXJAC_THREED_EST_PORT_Y = 3,
    FLEXJAC_THREED_EST_PORT_Z = 4,
    FLEXJAC_THREED_EST_PLANE_NORMAL_X = 5,
    FLEXJAC_THREED_EST_PLANE_NORMAL_Y = 6,
    FLEXJAC_THREED_EST_PLANE_NORMAL_Z = 7,
    FLEXJAC_THREED_EST_CHORD_DIRECTION_X = 8,
    FLEXJAC_THREED_EST_CHORD_DIRECTION_Y = 9,
    FLEXJAC_THREED_EST_CHORD_DIRECTION_Z = 10,
    FLEXJAC_THREED_EST_IN_PLANE_NORMAL_X = 11,
    FLEXJAC_THREED_EST_IN_PLANE_NORMAL_Y = 12,
    FLEXJAC_THREED_EST_IN_PLANE_NORMAL_Z = 13,
    FLEXJAC_THREED_EST_PLANE_RESIDUAL = 14,
    FLEXJAC_THREED_EST_PLANE_DEFINITION = 15,
    FLEXJAC_THREED_EST_TWIST = 16,
    FLEXJAC_THREED_EST_SLOPE_DIFFERENCE = 17,
    FLEXJAC_THREED_EST_PORT_DEFLECTION = 18,
    FLEXJAC_THREED_EST_WRIST_TANGENT_ALONG_CHORD = 19,
    FLEXJAC_THREED_EST_TIP_TANGENT_ALONG_CHORD = 20,
    FLEXJAC_THREED_EST_HINT_OFF_SHAFT = 21,
};

/* The 3-D pipeline on one configuration; returns the path code or a refusal. */
int flexjac_threed_flexion_jacobian(const double wrist[7], const double tip[7], double length,
                                    const double *port_hint, const double *sign_hint,
                                    double bending_tol, double *out);

/* J only (F_p/EI held, no port_hint, sign_hint NULL): the same path code as
 * flexjac_threed_flexion_jacobian, J[9] row-major (NaN where the code is not 0-3).  Evaluates
 * only what J and the decisions need: first the SIMD J loop's row (the plane by certified
 * repeated squaring, every decision tested with a relative margin of 1e-9), then the
 * pipeline_jacobian function and the decisions; any row that is not the flexion path is
 * answered by flexjac_threed_flexion_jacobian itself.  J agrees with that function's to
 * rounding (~5e-13 on the bench's rows), not bit for bit. */
int flexjac_threed_jacobian(const double wrist[7], const double tip[7], double length,
                            double bending_tol, double J[9]);

/* The same over n configurations (wrist, tip: n x 7 row-major; out: n x N_OUT; codes: n).
 * port_hint: NULL or 3 doubles per row at hint_stride doubles apart (0: one hint for all). */
void flexjac_threed_flexion_jacobian_batch(long n, const double *wrist, const double *tip,
                                           double length, const double *port_hint,
                                           long hint_stride, const double *sign_hint,
                                           double bending_tol, double *out, int *codes);

/* A sentence for any code the functions above return. */
const char *flexjac_threed_status_reason(int code);

/* Metadata: output width, estimate width, number of path codes. */
int flexjac_threed_n_out(void);
int flexjac_threed_n_estimate(void);
int flexjac_threed_n_paths(void);

#ifdef __cplusplus
} /* extern "C" */
#endif
#endif /* FLEXJAC_THREED_API_H_INCLUDED */
