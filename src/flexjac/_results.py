"""Small result types of the public API.  Arrays carry a leading batch axis N
exactly when the inputs did."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Path codes of flexion_jacobian, shared with csrc/flexjac_ext.c (a test holds them equal).
FLEXION, HINT_STRAIGHT, HINT_OUTSIDE, HINT_NONFINITE = 0, 1, 2, 3
NO_PORT_STRAIGHT, NO_PORT_OUTSIDE, NO_PORT_NONFINITE, HINT_AT_WRIST, NEEDS_PORT = 4, 5, 6, 7, 8
PATH_NAMES = ("flexion", "port_hint", "port_hint", "port_hint", "invalid", "invalid", "invalid",
              "invalid", "invalid")
PATH_REASONS = (
    "flexion model: port located from the endpoint poses",
    "straight shaft (|slope difference| <= bending_tol): lever about port_hint",
    "port estimate outside the shaft (a not in (0, L)): lever about port_hint",
    "flexion Jacobian not finite (deflection beyond the model): lever about port_hint",
    "straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint",
    "port estimate outside the shaft (a not in (0, L)); pass port_hint",
    "flexion Jacobian not finite (deflection beyond the model); pass port_hint",
    "port_hint coincides with the wrist: no lever Jacobian",
    "this model (clamped wrist) cannot locate the port from the poses; pass port_hint",
)


def _maybe_scalar(x: np.ndarray, batched: bool):
    return x if batched else x[0]


@dataclass(frozen=True)
class Estimate:
    """Flexion-model parameters recovered from the endpoint poses, eqs. (8)-(14).

    port_arc_length: a, m from the wrist along the shaft, eq. (12).
    port_force_over_ei: F_p/EI, 1/m^2, eq. (11); positive deflects to -y_m (eq. 1).
    port_deflection: y_m(a), m, eq. (10).
    port_position: (x_p, y_p), m, world frame, eq. (8); shape (2,) or (N, 2).
    chord_angle: phi, rad, world frame, the wrist-to-tip direction, eq. (9).
    slope_difference: y_m'(L) - y_m'(0), the bending the poses show.
    valid: the poses locate the port (bending above tolerance, 0 < a < L).
    reason: why not, per configuration ("" where valid).
    """

    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    port_deflection: np.ndarray
    port_position: np.ndarray
    chord_angle: np.ndarray
    slope_difference: np.ndarray
    valid: np.ndarray
    reason: object


@dataclass(frozen=True)
class FlexionInfo:
    """Which path flexion_jacobian took per configuration, and why.

    path: "flexion" (port from the poses), "port_hint" (lever about the
    caller's port_hint) or "invalid" (Jacobian is NaN); path_code the int code.
    valid: path != "invalid".  reason: human-readable text.
    port_position: the port the Jacobian pivots about (NaN if invalid), m, world.
    estimate: the full :class:`Estimate` from the poses.
    """

    path: object
    path_code: np.ndarray
    valid: np.ndarray
    reason: object
    port_position: np.ndarray
    estimate: Estimate


@dataclass(frozen=True)
class ForwardResult:
    """Poses the flexion model predicts for a fixed port and force, eqs. (6), (7), (18).

    tip_pose: (x_t, y_t, theta_t), m and rad, world frame; (3,) or (N, 3).
    wrist_angle: theta_w, rad, world frame.
    port_arc_length: a, m, the physical root of eq. (18).
    port_force_over_ei: F_p/EI, 1/m^2 (equal to the input, or (F_t/EI) L / a).
    valid, reason: whether eq. (18) has its root in (0, L) and converged.
    """

    tip_pose: np.ndarray
    wrist_angle: np.ndarray
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    valid: np.ndarray
    reason: object
