"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
The 3-D pipeline's decisions (derive/threed/decisions3d.py) over numpy arrays."""

import numpy

PATHS = (  # code, constant, name, valid, reason
    (0, 'FLEXION', 'flexion', True, 'flexion model: bending plane, port and force located from the poses'),
    (1, 'HINT_STRAIGHT', 'port_hint', True, 'straight shaft (|slope difference| <= bending_tol): 3-D lever about port_hint'),
    (2, 'HINT_OUTSIDE', 'port_hint', True, 'port estimate outside the shaft (a not in (0, L)): 3-D lever about port_hint'),
    (3, 'HINT_NONFINITE', 'port_hint', True, 'flexion Jacobian not finite (deflection beyond the model): 3-D lever about port_hint'),
    (4, 'NO_PORT_STRAIGHT', 'invalid', False, 'straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint'),
    (5, 'NO_PORT_OUTSIDE', 'invalid', False, 'port estimate outside the shaft (a not in (0, L)); pass port_hint'),
    (6, 'NO_PORT_NONFINITE', 'invalid', False, 'flexion Jacobian not finite (deflection beyond the model); pass port_hint'),
    (7, 'HINT_AT_WRIST', 'invalid', False, 'port_hint coincides with the wrist: no lever Jacobian'),
    (8, 'TIP_BEHIND', 'invalid', False, 'a tangent points away from the tip (t . chord <= 0): the tip is behind the wrist along the shaft, the end slopes (eqs. 13-14) are undefined'),
    (9, 'PLANE_RESIDUAL', 'invalid', False, 'the chord and the tangents disagree with one bending plane (plane residual lam_1 > 0.0025, ~0.05 rad out of plane): beyond what the model absorbs'),
    (10, 'TWIST', 'invalid', False, 'retired, never returned: the relative roll of the sensors (Estimate3D.twist) enters neither J, W nor the estimate, so no row is refused for it'),
    (11, 'HINT_LEVER_NONFINITE', 'invalid', False, 'lever Jacobian about port_hint not finite (port_hint too far from the wrist)'),
)
REFUSALS = (  # code, constant, argument, reason
    (-1, 'NULL_ARGUMENT', '', 'a required pointer argument is NULL'),
    (-2, 'BAD_LENGTH', 'length', 'length must be a finite number > 0 (m)'),
    (-3, 'BAD_BENDING_TOL', 'bending_tol', 'bending_tol must be a finite number >= 0'),
    (-4, 'NONFINITE_INPUT', '', 'an input (pose, port_hint, sign_hint) is Inf or NaN'),
    (-5, 'POSES_COINCIDE', 'tip_pose', 'wrist and tip closer than 1e-12 of length: the chord is undefined (is length in m?)'),
    (-6, 'WRIST_QUATERNION', 'wrist_pose', "the wrist quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)"),
    (-7, 'TIP_QUATERNION', 'tip_pose', "the tip quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)"),
    (-8, 'HINT_ALONG_SHAFT', 'sign_hint', 'sign_hint is zero or along the shaft (sine to the shaft axis < 0.001): it cannot choose the sign of the plane normal'),
)
FLEXION = 0
HINT_STRAIGHT = 1
HINT_OUTSIDE = 2
HINT_NONFINITE = 3
NO_PORT_STRAIGHT = 4
NO_PORT_OUTSIDE = 5
NO_PORT_NONFINITE = 6
HINT_AT_WRIST = 7
TIP_BEHIND = 8
PLANE_RESIDUAL = 9
TWIST = 10
HINT_LEVER_NONFINITE = 11
NO_HINT_OFFSET = 3
PLANE_RESIDUAL_MAX = 0.0025
QUATERNION_NORM_TOL = 0.001
QUATERNION_EXACT_TOL = 1e-14
SCALAR_FIRST_ANGLE = 0.5
HINT_OFF_SHAFT_MIN = 0.001
POSES_COINCIDE_REL = 1e-12
HINT_AT_WRIST_REL = 1e-12
DEFAULT_BENDING_TOL = 1e-09


def bend_status(wrist_tangent_along_chord, tip_tangent_along_chord, plane_residual, twist,
                slope_difference, port_arc_length, length, bending_tol, j_ok):
    return numpy.where(numpy.logical_not((numpy.greater(tip_tangent_along_chord, 0)) & (numpy.greater(wrist_tangent_along_chord, 0)) & (numpy.equal(numpy.isfinite(tip_tangent_along_chord), 1)) & (numpy.equal(numpy.isfinite(wrist_tangent_along_chord), 1))), 8, numpy.where(numpy.logical_not((numpy.less_equal(plane_residual, 0.0025)) & (numpy.equal(numpy.isfinite(plane_residual), 1))), 9, numpy.where(numpy.logical_not((numpy.equal(numpy.isfinite(slope_difference), 1)) & (numpy.less(bending_tol, abs(slope_difference)))), 1, numpy.where(numpy.logical_not((numpy.greater(length, port_arc_length)) & (numpy.greater(port_arc_length, 0)) & (numpy.equal(numpy.isfinite(port_arc_length), 1))), 2, numpy.where(numpy.not_equal(j_ok, 1), 3, 0)))))


def path_code(bend_status, has_hint, hint_at_wrist, lever_ok):
    return numpy.where(numpy.logical_not((numpy.equal(bend_status, 1)) | (numpy.equal(bend_status, 2)) | (numpy.equal(bend_status, 3))), bend_status, numpy.where(numpy.equal(has_hint, 0), bend_status + 3, numpy.where(numpy.equal(hint_at_wrist, 1), 7, numpy.where(numpy.equal(lever_ok, 0), 11, bend_status))))


def path_valid(path_code):
    return numpy.where((numpy.equal(path_code, 0)) | (numpy.equal(path_code, 1)) | (numpy.equal(path_code, 2)) | (numpy.equal(path_code, 3)), 1, 0)
