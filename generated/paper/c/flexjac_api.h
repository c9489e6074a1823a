/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * The C API of this model (derive/emit_c_api.py): status-returning entry points.
 * Re-entrant, no allocation, no static state; every symbol prefixed flexjac_.
 *
 * Units: SI. Positions m, angles rad, length L m, port_force_over_ei 1/m^2.
 * Pose: double[3] = {x, y, theta} in the world frame; theta is the angle of the
 *   shaft's tangent (the direction from wrist to tip) at that end.
 * J: double[4], row-major 2x2: J[2*i + j] = d tip_i / d wrist_j, i, j in (x, y);
 *   J[0] = dx_t/dx_w, J[1] = dx_t/dy_w, J[2] = dy_t/dx_w, J[3] = dy_t/dy_w.
 * The estimate, double[7] (NULL if not wanted):
 *   estimate[0] port_arc_length (m, a: wrist to port along the shaft)
 *   estimate[1] port_force_over_ei (1/m^2, F_p / EI)
 *   estimate[2] port_deflection (m, y_m(a), eq. (10))
 *   estimate[3] port_x (m, world)
 *   estimate[4] port_y (m, world)
 *   estimate[5] chord_angle (rad, eq. (9))
 *   estimate[6] slope_difference (1, y_m'(L) - y_m'(0): the bending the poses show)
 * port_hint: NULL or the port position [2] (m, world): where the poses cannot
 *   locate the port (straight shaft, ...), the lever Jacobian about it (codes 1-3).
 *
 * Return value: the path code (flexjac_decide.h, the same codes as Python's
 * FlexionInfo.path_code). 0-3: J is usable; 4-9: J is NaN:
 *   0 FLEXJAC_PATH_FLEXION: flexion model: port located from the endpoint poses
 *   1 FLEXJAC_PATH_HINT_STRAIGHT: straight shaft (|slope difference| <= bending_tol): lever about port_hint
 *   2 FLEXJAC_PATH_HINT_OUTSIDE: port estimate outside the shaft (a not in (0, L)): lever about port_hint
 *   3 FLEXJAC_PATH_HINT_NONFINITE: flexion Jacobian not finite (deflection beyond the model): lever about port_hint
 *   4 FLEXJAC_PATH_NO_PORT_STRAIGHT: straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint
 *   5 FLEXJAC_PATH_NO_PORT_OUTSIDE: port estimate outside the shaft (a not in (0, L)); pass port_hint
 *   6 FLEXJAC_PATH_NO_PORT_NONFINITE: flexion Jacobian not finite (deflection beyond the model); pass port_hint
 *   7 FLEXJAC_PATH_HINT_AT_WRIST: port_hint coincides with the wrist: no lever Jacobian
 *   8 FLEXJAC_PATH_NEEDS_PORT: this model (clamped wrist) cannot locate the port from the poses; pass port_hint
 *   9 FLEXJAC_PATH_HINT_LEVER_NONFINITE: lever Jacobian about port_hint not finite (port_hint too far from the wrist)
 * Negative: the input is refused (outputs are NaN):
 *  -1 FLEXJAC_ERR_NULL_ARGUMENT: a required pointer argument is NULL
 *  -2 FLEXJAC_ERR_BAD_LENGTH: length must be a finite number > 0 (m)
 *  -3 FLEXJAC_ERR_BAD_BENDING_TOL: bending_tol must be a finite number >= 0
 *  -4 FLEXJAC_ERR_NONFINITE_INPUT: an input (pose, port_hint, target or robot Jacobian) is Inf or NaN
 *  -5 FLEXJAC_ERR_POSES_COINCIDE: wrist and tip closer than 1e-12 of length: the chord angle (eq. 9) is undefined (is length in m?)
 *  -6 FLEXJAC_ERR_STEP_SINGULAR: J_i J_r is singular: eq. (4) has no step
 */
#ifndef FLEXJAC_API_H_INCLUDED
#define FLEXJAC_API_H_INCLUDED

#include "flexjac.h"
#include "flexjac_decide.h"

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

#ifndef FLEXJAC_API_COMMON_DEFINED /* shared by every model's API header */
#define FLEXJAC_API_COMMON_DEFINED
enum flexjac_refusal {
    FLEXJAC_ERR_NULL_ARGUMENT = -1,
    FLEXJAC_ERR_BAD_LENGTH = -2,
    FLEXJAC_ERR_BAD_BENDING_TOL = -3,
    FLEXJAC_ERR_NONFINITE_INPUT = -4,
    FLEXJAC_ERR_POSES_COINCIDE = -5,
    FLEXJAC_ERR_STEP_SINGULAR = -6,
};
#define FLEXJAC_N_ESTIMATE 7
enum flexjac_estimate_index {
    FLEXJAC_EST_PORT_ARC_LENGTH = 0,
    FLEXJAC_EST_PORT_FORCE_OVER_EI = 1,
    FLEXJAC_EST_PORT_DEFLECTION = 2,
    FLEXJAC_EST_PORT_X = 3,
    FLEXJAC_EST_PORT_Y = 4,
    FLEXJAC_EST_CHORD_ANGLE = 5,
    FLEXJAC_EST_SLOPE_DIFFERENCE = 6,
};
/* The default bending_tol (flexjac.BENDING_TOL in Python). */
#define FLEXJAC_DEFAULT_BENDING_TOL 1e-09
#define FLEXJAC_POSES_COINCIDE_REL 1e-12
#define FLEXJAC_STEP_SINGULAR_REL 1e-14
#endif

/* The flexion Jacobian J of the tip position with respect to the wrist position (the
 * paper's pipeline, eqs. 8-14 then eq. 5) and the estimate; returns the path code. */
int flexjac_pipeline(const double wrist[3], const double tip[3], double length,
                     const double *port_hint, double bending_tol, double J[4],
                     double *estimate);

/* Eq. (4), one controller step: step = (J_i J_r)^-1 (target - tip[0:2]), the wrist
 * increment (m; joint increment with robot_jacobian). robot_jacobian: NULL (J_r = I) or
 * J_r = d p_wrist / d q, row-major [4]. J: NULL or J_i [4] out. Returns the path code
 * (0-3: step is set) or FLEXJAC_ERR_STEP_SINGULAR or another refusal (step is NaN). */
int flexjac_step(const double wrist[3], const double tip[3], const double target[2],
                 double length, const double *port_hint, double bending_tol,
                 const double *robot_jacobian, double step[2], double *J);

/* A sentence for any code the functions above return. */
const char *flexjac_status_reason(int code);

#ifdef __cplusplus
} /* extern "C" */
#endif
#endif /* FLEXJAC_API_H_INCLUDED */
