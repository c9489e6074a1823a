"""The methods of :class:`flexjac.Model` that take the port as given instead of recovering it
from poses: the forward model of eq. (18) and its fixed-port Jacobian, the rigid lever
(eq. 17 in 5) and the motion error (eqs. 15-16).  A mixin: each needs only the model's
``_eval`` (a generated function over rows) and ``decide`` (the generated decisions).

Frames and units as in flexjac.planar.model: one fixed planar world frame, SI; J[i, j] = d tip_i /
d wrist_j.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from flexjac._runtime import validate as V
from flexjac.planar import results as R

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

#: Largest accepted |residual of eq. (18)| / d^2 after the Newton steps.
EQ18_TOL = 1e-10


class PortGivenMethods:
    """forward, fixed_port_jacobian, lever_jacobian, motion_error (see :class:`flexjac.Model`)."""

    if TYPE_CHECKING:  # what the mixin needs of the model (flexjac.planar.model.Model has them)
        decide: Any

        def _eval(self, name: str, inputs: list[np.ndarray], n: int) -> np.ndarray: ...

    # -- forward model ---------------------------------------------------------
    def forward(self, wrist_position: ArrayLike, port_position: ArrayLike, length: float, *,
                port_force_over_ei: ArrayLike | None = None,
                tip_force_over_ei: ArrayLike | None = None,
                allow_invalid: bool = False) -> R.ForwardResult:
        """Tip pose, wrist angle and a for a fixed port and a given force, eq. (18).

        Parameters
        ----------
        wrist_position, port_position : array_like, shape (2,) or (N, 2)
            m, world frame.
        length : float
            Shaft length L, m (> 0).
        port_force_over_ei, tip_force_over_ei : float or array_like, shape (N,)
            Exactly one of them: F_p/EI or F_t/EI, 1/m^2 (F_t L = F_p a).
        allow_invalid : bool, default False
            Return NaN rows flagged in ``valid``/``reason`` instead of raising.

        Returns
        -------
        ForwardResult
            tip_pose (m, rad), wrist_angle (rad), port_arc_length a (m),
            port_force_over_ei (1/m^2), valid and reason, per configuration.

        Raises
        ------
        ValueError
            Not exactly one force; malformed input; without allow_invalid, a
            configuration whose eq. (18) has no root in (0, L) (the wrist farther from the
            port than L, or the port at the wrist) or does not converge.
        """
        if (port_force_over_ei is None) == (tip_force_over_ei is None):
            raise ValueError("give exactly one of port_force_over_ei and tip_force_over_ei")
        wrist, batched = V.rows(wrist_position, "wrist_position", 2)
        port, batched_p = V.rows(port_position, "port_position", 2)
        n = max(len(wrist), len(port))
        for arr, name in ((wrist, "wrist_position"), (port, "port_position")):
            if len(arr) not in (1, n):
                raise ValueError(f"{name} has {len(arr)} rows, expected {n} or 1")
        batched = batched or batched_p
        length = V.positive_scalar(length, "length")
        held = "port" if port_force_over_ei is not None else "tip"
        force_name = f"{held}_force_over_ei"
        given = V.as_array(port_force_over_ei if held == "port" else tip_force_over_ei, force_name)
        force = V.per_row(given, force_name, n if batched or given.ndim else 1)
        n = max(n, len(force))
        out = self._eval(f"forward_{held}_force", [wrist, port, force,
                                                              np.array([[length]])], n)
        a, resid = out[:, 4], out[:, 5]
        d = np.hypot(*(np.broadcast_to(port, (n, 2)) - np.broadcast_to(wrist, (n, 2))).T)
        reason = np.full(n, "", dtype=object)
        reason[~(d > self.decide.HINT_AT_WRIST_REL * length)] = "port coincides with the wrist (d = 0)"
        reason[(reason == "") & ~(d < length)] = "wrist farther from the port than the shaft is long"
        reason[(reason == "") & ~((a > 0) & (a < length))] = "eq. (18) has no root in (0, L)"
        reason[(reason == "") & ~(np.abs(resid) <= EQ18_TOL)] = (
            "eq. (18) did not converge (deflection too large for the small-deflection model)")
        valid = reason == ""
        out[~valid] = np.nan
        if not valid.all() and not allow_invalid:
            i = int(np.argmax(~valid))
            raise ValueError(f"forward: configuration {i}: {reason[i]}")
        c_port = force[:, 0] * (1.0 if held == "port" else length / np.where(valid, a, np.nan))
        c_port = np.broadcast_to(c_port, (n,)).copy()
        c_port[~valid] = np.nan
        s = (lambda x: x) if batched else (lambda x: x[0])
        return R.ForwardResult(s(out[:, :3].copy()), s(out[:, 3].copy()), s(a.copy()), s(c_port),
                               s(valid), s(reason.astype(str)))

    def fixed_port_jacobian(self, wrist_position: ArrayLike, port_position: ArrayLike,
                            port_arc_length: ArrayLike, length: float, *,
                            port_force_over_ei: ArrayLike | None = None,
                            tip_force_over_ei: ArrayLike | None = None) -> np.ndarray:
        """J_i with the port and the given force held fixed, at a known a (eq. 18 root).

        Parameters
        ----------
        wrist_position, port_position : array_like, shape (2,) or (N, 2)
            m, world frame.
        port_arc_length : float or array_like, shape (N,)
            a, m, in (0, L): the root of eq. (18) for this configuration (:meth:`forward`
            gives it).
        length : float
            Shaft length L, m (> 0).
        port_force_over_ei, tip_force_over_ei : float or array_like, shape (N,)
            Exactly one of them, 1/m^2: the force the plant holds as the wrist moves.

        Returns
        -------
        ndarray, shape (2, 2) or (N, 2, 2)
            J[i, j] = d tip_i / d wrist_j.

        Raises
        ------
        ValueError
            Not exactly one force, malformed input, a port_arc_length outside (0, L), or a J
            that is not finite (a within rounding of 0).
        """
        if (port_force_over_ei is None) == (tip_force_over_ei is None):
            raise ValueError("give exactly one of port_force_over_ei and tip_force_over_ei")
        held = "port" if port_force_over_ei is not None else "tip"
        wrist, batched = V.rows(wrist_position, "wrist_position", 2)
        port, bp = V.rows(port_position, "port_position", 2)
        n = max(len(wrist), len(port))
        port_arc_length = V.as_array(port_arc_length, "port_arc_length")
        batched = batched or bp or port_arc_length.ndim > 0
        if batched:
            n = max(n, port_arc_length.size)
        length = V.positive_scalar(length, "length")
        a = V.per_row(port_arc_length, "port_arc_length", n)
        outside = ~((a[:, 0] > 0) & (a[:, 0] < length))
        if outside.any():
            i = int(np.argmax(outside))
            raise ValueError(f"port_arc_length: {a[i, 0]!r} m at row {i} is not in (0, L) = (0, "
                             f"{length!r}) m: the port lies between the wrist and the tip")
        force = V.per_row(port_force_over_ei if held == "port" else tip_force_over_ei,
                          f"{held}_force_over_ei", n)
        J = self._eval(f"flexion_jacobian_fixed_{held}_force",
                                  [wrist, port, a, force, np.array([[length]])], n).reshape(n, 2, 2)
        bad = ~np.isfinite(J).all(axis=(1, 2))
        if bad.any():  # a within rounding of 0 (1/a overflows) or a load beyond the model
            i = int(np.argmax(bad))
            raise ValueError(f"fixed_port_jacobian: J is not finite at row {i} (port_arc_length = "
                             f"{a[i, 0]!r} m, {held}_force_over_ei = {force[i, 0]!r} 1/m^2): no "
                             "number to give")
        return J if batched else J[0]

    # -- lever and metric -----------------------------------------------------
    def lever_jacobian(self, wrist_position: ArrayLike, port_position: ArrayLike,
                       length: float) -> np.ndarray:
        """Rigid lever J = I - (L/d)(I - u u^T) about the port, eq. (17) in (5).

        Parameters
        ----------
        wrist_position, port_position : array_like, shape (2,) or (N, 2)
            m, world frame; d is their distance, u the unit vector between them.
        length : float
            Shaft length L, m (> 0).

        Returns
        -------
        ndarray, shape (2, 2) or (N, 2, 2)

        Raises
        ------
        ValueError
            The port coincides with the wrist (d = 0), the result is not finite (d**2
            overflows), or malformed input.
        """
        wrist, batched = V.rows(wrist_position, "wrist_position", 2)
        port, bp = V.rows(port_position, "port_position", 2)
        n = max(len(wrist), len(port))
        length = V.positive_scalar(length, "length")
        d = np.hypot(*(np.broadcast_to(port, (n, 2)) - np.broadcast_to(wrist, (n, 2))).T)
        apart = d > self.decide.HINT_AT_WRIST_REL * length
        if not apart.all():
            raise ValueError(f"lever_jacobian: port coincides with the wrist at row "
                             f"{int(np.argmax(~apart))}: the lever is undefined")
        J = self._eval("lever_jacobian", [wrist, port, np.array([[length]])], n)
        bad = ~np.isfinite(J).all(axis=1)
        if bad.any():  # d**2 overflowed: no number to give
            raise ValueError(f"lever_jacobian: port_position is too far from wrist_position at row "
                             f"{int(np.argmax(bad))} (d = {d[int(np.argmax(bad))]:.3g} m): the lever "
                             "Jacobian is not finite")
        J = J.reshape(n, 2, 2)
        return J if (batched or bp) else J[0]

    def motion_error(self, j_true: ArrayLike, j_est: ArrayLike) -> np.ndarray | float:
        """||I - J Jhat^-1||_2, eqs. (15)-(16): < 1 means every commanded step shrinks the error.

        Parameters
        ----------
        j_true, j_est : array_like, shape (2, 2) or (N, 2, 2)
            The true Jacobian J and the one the controller uses, Jhat (they broadcast).

        Returns
        -------
        float or ndarray, shape (N,)
            The motion error; +inf where j_est is singular (|det| <= 1e-14 |j_est|_F^2),
            which commands unbounded motion.

        Raises
        ------
        ValueError
            Shapes other than (2, 2) or (N, 2, 2), counts that do not broadcast, or
            non-finite entries.
        """
        jt = V.as_array(j_true, "j_true")
        je = V.as_array(j_est, "j_est")
        batched = jt.ndim == 3 or je.ndim == 3
        if jt.shape[-2:] != (2, 2) or je.shape[-2:] != (2, 2) or jt.ndim > 3 or je.ndim > 3:
            raise ValueError(f"motion_error: j_true and j_est must be (2, 2) or (N, 2, 2), got "
                             f"j_true {jt.shape} and j_est {je.shape}")
        jt2, je2 = jt.reshape(-1, 4), je.reshape(-1, 4)
        for arr, name in ((jt2, "j_true"), (je2, "j_est")):
            if not np.isfinite(arr).all():
                raise ValueError(f"motion_error: {name} has non-finite entries at row "
                                 f"{int(np.argmax(~np.isfinite(arr).all(axis=1)))}")
        n = max(len(jt2), len(je2))
        if len(jt2) not in (1, n) or len(je2) not in (1, n):
            raise ValueError(f"motion_error: j_true has {len(jt2)} matrices and j_est {len(je2)}: they do "
                             "not broadcast")
        out = self._eval("motion_error", [np.ascontiguousarray(jt2),
                                                     np.ascontiguousarray(je2)], n)
        err, det = out[:, 0], out[:, 1]
        scale = np.broadcast_to((je2**2).sum(axis=1), (n,))
        err = np.where(np.abs(det) <= self.decide.STEP_SINGULAR_REL * scale, np.inf, err)
        return err if batched else float(err[0])
