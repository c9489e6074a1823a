"""Small result types of the public API.  Arrays carry a leading batch axis N
exactly when the inputs did."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np


def _lookup(table: tuple, codes) -> object:
    """Text per code, looked up on demand (the results carry small integer codes only)."""
    names = np.asarray(table)
    codes = np.asarray(codes)
    return str(names[codes]) if codes.ndim == 0 else names[codes]


def _given(value):
    """``value`` itself: a picklable () -> value (functools.partial of this) for a result whose
    lazy field was decided before it was pickled."""
    return value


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
    path_code: the path code a flexion Jacobian without port_hint takes (0 where valid).
    reason: why not, per configuration ("" where valid); looked up from path_code.
    (path_code, valid and reason are decided on first access.)
    """

    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray
    port_deflection: np.ndarray
    port_position: np.ndarray
    chord_angle: np.ndarray
    slope_difference: np.ndarray
    make_path_code: object = field(repr=False, compare=False)  # () -> path codes, on demand
    paths: tuple = field(repr=False, compare=False, default=())

    @functools.cached_property
    def path_code(self):
        return self.make_path_code()

    def __reduce__(self):
        # the lazy path code (a closure over the model) decided now: the pickle holds numbers
        # only, so a result crosses processes (multiprocessing.Pool.map) as the 3-D ones do
        return (type(self), (self.port_arc_length, self.port_force_over_ei, self.port_deflection,
                             self.port_position, self.chord_angle, self.slope_difference,
                             functools.partial(_given, self.path_code), tuple(self.paths)))

    @property
    def valid(self):
        return self.path_code == 0

    @property
    def reason(self):
        return _lookup(("",) + tuple(p[4] for p in self.paths[1:]), self.path_code)


@dataclass(slots=True)
class FlexionInfo:
    """Which path flexion_jacobian took per configuration, and why.

    path_code: the int code (the model artifact's path table, derive/planar/decisions.py).
    path: "flexion" (port from the poses), "port_hint" (lever about the caller's
    port_hint) or "invalid" (Jacobian is NaN); looked up from path_code on access.
    valid: path != "invalid".  reason: human-readable text, looked up likewise.
    port_position: the port the Jacobian pivots about (NaN if invalid), m, world.
    estimate: the full :class:`Estimate` from the poses (built on first access).
    """
    # make_estimate: a () -> Estimate callable, or a (function, *args) tuple called the
    # same way; a tuple, because building one per return_info call is cheaper than a partial

    path_code: np.ndarray
    valid: np.ndarray
    port_position: np.ndarray
    make_estimate: object = field(repr=False, compare=False)  # () -> Estimate, or (fn, *args)
    paths: tuple = field(repr=False, compare=False, default=())
    _estimate: object = field(repr=False, compare=False, default=None)

    @property
    def path(self):
        return _lookup(tuple(p[2] for p in self.paths), self.path_code)

    @property
    def reason(self):
        return _lookup(tuple(p[4] for p in self.paths), self.path_code)

    def __reduce__(self):
        # the lazy estimate (a callable over the model and its compiled binding) built now
        return (type(self), (self.path_code, self.valid, self.port_position,
                             functools.partial(_given, self.estimate), tuple(self.paths)))

    @property
    def estimate(self) -> Estimate:
        """Built on first access (slots, not a frozen dataclass: a frozen one sets each field through
        object.__setattr__, a cost every return_info call would pay)."""
        if self._estimate is None:
            make = self.make_estimate
            self._estimate = make[0](*make[1:]) if type(make) is tuple else make()
        return self._estimate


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


def __getattr__(name: str):
    """Path codes by name (FLEXION, NO_PORT_STRAIGHT, ...), PATH_NAMES and PATH_REASONS: read
    from the paper artifact's generated decisions (derive/planar/decisions.py), never kept here."""
    from flexjac._runtime import artifact as _artifact

    decide = _artifact.load(_artifact.shipped(_artifact.PAPER)).decide
    if name == "PATH_NAMES":
        return tuple(p[2] for p in decide.PATHS)
    if name == "PATH_REASONS":
        return tuple(p[4] for p in decide.PATHS)
    if name.isupper() and hasattr(decide, name):
        return getattr(decide, name)
    raise AttributeError(f"module 'flexjac.planar.results' has no attribute {name!r}")
