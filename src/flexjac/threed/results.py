"""Result types of the 3-D API (flexjac.threed): small frozen dataclasses of arrays."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import NDArray


@dataclass(frozen=True, slots=True)  # slots: the C entry's return_info writes them
class Estimate3D:
    """The 3-D model's parameters from 6-DoF wrist and tip poses (world frame, SI).

    Every field has the leading batch axis of the poses (none for one configuration).

    Attributes
    ----------
    port_arc_length : ndarray, shape () or (N,)
        a, m: wrist to port along the shaft (eq. 12 in the bending plane).
    port_force_over_ei : ndarray, shape () or (N,)
        F_p/EI, 1/m^2 (eq. 11); positive pushes the port along -in_plane_normal.  Its sign
        follows plane_normal's (the sign hint), the Jacobians do not.
    port_position : ndarray, shape (3,) or (N, 3)
        The port, m, world (eq. 8).
    plane_normal : ndarray, shape (3,) or (N, 3)
        b, unit normal of the bending plane (least squares over the chord and both tangents),
        b . sign_hint >= 0.
    chord_direction : ndarray, shape (3,) or (N, 3)
        e, unit chord from wrist to tip, projected into the plane.
    in_plane_normal : ndarray, shape (3,) or (N, 3)
        n = b x e: the direction the tip deflects for a positive tip load.
    plane_residual : ndarray, shape () or (N,)
        lam_1, the sum of the squared out-of-plane sines (0 noise-free).
    plane_definition : ndarray, shape () or (N,)
        lam_2, ~ (bending angle)^2: how well the poses define the plane.
    twist : ndarray, shape () or (N,)
        rad, the tip frame's roll against the wrist frame transported along the shaft (0 for a
        torsion-free shaft).
    slope_difference : ndarray, shape () or (N,)
        y_m'(L) - y_m'(0): the bending the poses show.
    port_deflection : ndarray, shape () or (N,)
        y_m(a), m (eq. 10).
    path_code : ndarray of int, shape () or (N,)
        The run's path code (flexjac.threed.PATHS): estimate_3d takes no port_hint; from
        flexion_jacobian_3d(..., port_hint=..., return_info=True) a lever row reads 1-3.
    valid : ndarray of bool, shape () or (N,)
        True where the flexion model applies (path_code 0).
    """

    port_arc_length: NDArray[np.float64]
    port_force_over_ei: NDArray[np.float64]
    port_position: NDArray[np.float64]
    plane_normal: NDArray[np.float64]
    chord_direction: NDArray[np.float64]
    in_plane_normal: NDArray[np.float64]
    plane_residual: NDArray[np.float64]
    plane_definition: NDArray[np.float64]
    twist: NDArray[np.float64]
    slope_difference: NDArray[np.float64]
    port_deflection: NDArray[np.float64]
    path_code: NDArray[np.int_]
    valid: NDArray[np.bool_]


@dataclass(frozen=True, slots=True)  # slots: the C entry's return_info writes them
class FlexionInfo3D:
    """What :func:`flexjac.threed.flexion_jacobian_3d` did per configuration.

    Attributes
    ----------
    path_code : ndarray of int, shape () or (N,)
        0 flexion model; 1-3 the 3-D lever about port_hint; 4-11 no Jacobian (NaN), the reason
        in :attr:`reasons` (flexjac.threed.PATHS, generated from derive/threed/decisions.py).
    valid : ndarray of bool, shape () or (N,)
        The Jacobian is usable (codes 0-3).
    estimate : Estimate3D
        The estimate from the poses (kept for invalid rows, for diagnosis).  For a batch it is
        computed when first read (from copies of the inputs: changing the caller's arrays after
        the call does not change it), then kept.
    """

    path_code: NDArray[np.int_]
    valid: NDArray[np.bool_]
    # the Estimate3D, or (function, *args) that makes it: replaced by the Estimate3D on first
    # read, which frees the inputs it held (a batch's estimate costs five times its J)
    make_estimate: object = field(repr=False, compare=False)

    @property
    def estimate(self) -> Estimate3D:
        """The estimate from the poses (Estimate3D), made on first read for a batch."""
        make = self.make_estimate
        if type(make) is tuple:
            make = make[0](*make[1:])
            object.__setattr__(self, "make_estimate", make)  # frozen to the caller, not to itself
        return make

    def __repr__(self) -> str:
        return (f"FlexionInfo3D(path_code={self.path_code!r}, valid={self.valid!r}, "
                f"estimate={self.estimate!r})")

    @property
    def reasons(self) -> list[str] | str:
        """The sentence of each path code: looked up per distinct code, not made per row."""
        from flexjac._threed import reason  # the generated C's sentences (flexjac.threed.path_reason)

        codes = np.asarray(self.path_code)
        if codes.ndim == 0:
            return reason(int(codes))
        text = {int(c): reason(int(c)) for c in np.unique(codes)}
        return [text[c] for c in codes.tolist()]


@dataclass(frozen=True)
class ForwardResult3D:
    """The 3-D forward model's output (world frame, SI), leading batch axis where batched.

    Attributes
    ----------
    wrist_pose, tip_pose : ndarray, shape (7,) or (N, 7)
        (x, y, z, qx, qy, qz, qw): position m, unit quaternion scalar last (sensor -> world,
        sensor +z along the shaft tangent toward the tip, qw >= 0).
    port_arc_length : ndarray, shape () or (N,)
        a, m (eq. 18 solved by Newton).
    port_position : ndarray, shape (3,) or (N, 3)
        The (fixed) port, m, as given.
    port_force_over_ei, tip_force_over_ei : ndarray, shape () or (N,)
        F_p/EI and F_t/EI, 1/m^2 (F_t L = F_p a): the held one as given, the other implied.
    """

    wrist_pose: NDArray[np.float64]
    tip_pose: NDArray[np.float64]
    port_arc_length: NDArray[np.float64]
    port_position: NDArray[np.float64]
    port_force_over_ei: NDArray[np.float64]
    tip_force_over_ei: NDArray[np.float64]
