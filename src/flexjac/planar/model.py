"""The public API over one generated model (the paper's, or one augmented by
``flexjac diagnose``): estimate, flexion_jacobian, controller_step here; forward,
fixed_port_jacobian, lever_jacobian, motion_error (the methods that take the port as given)
in flexjac.planar.port_given.

Frames and units: one fixed planar world frame, SI (m, rad, 1/m^2).  Poses
are (x, y, theta) with theta the shaft tangent angle pointing from wrist to
tip.  Jacobians are d p_t / d p_w with p = (x, y): J[i, j] = d tip_i / d wrist_j.
Every function takes one configuration or a batch with a leading axis N.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from flexjac._runtime import backend as _backend
from flexjac._runtime import batch_args as _batch_args
from flexjac._runtime import batch_build as _batch
from flexjac._runtime import noise as _noise
from flexjac._runtime import validate as V
from flexjac._runtime.batch_build import MIN_ROWS as _BATCH_MIN_ROWS
from flexjac._runtime.constants import BENDING_TOL  # noqa: E402  (re-exported)
from flexjac._runtime.constants import ONE_THREAD as _ONE_THREAD
from flexjac._runtime.errors import FlexionError
from flexjac.planar import results as R
from flexjac.planar.eq4 import joint_step
from flexjac.planar.port_given import EQ18_TOL, PortGivenMethods  # noqa: F401  (EQ18_TOL re-exported)

if TYPE_CHECKING:
    from numpy.typing import ArrayLike


def _checked_out(out, wrist_pose, tip_pose, port_hint):
    """wrist_pose as an array (converted once if it is not float64) after checking ``out``
    against the J of the call: (N, 2, 2) for (N, 3) poses, (2, 2) for one pose (poses of another
    shape are left to the pipeline's own error).  ``out`` may not share memory with an input."""
    wrist = _batch.as_rows(wrist_pose, "wrist_pose")
    if wrist.ndim in (1, 2):
        _batch_args.out_array(out, (len(wrist), 2, 2) if wrist.ndim == 2 else (2, 2),
                              "flexion_jacobian", {"wrist_pose": wrist_pose, "tip_pose": tip_pose,
                                                   "port_hint": port_hint})
    return wrist


class Model(PortGivenMethods):
    """A generated model artifact loaded through the fastest available backend.

    Parameters
    ----------
    folder : path-like, optional
        The artifact folder (default: the paper's model shipped with the package).
    backend : {"compiled", "casadi"}, optional
        Which backend evaluates it (default "compiled", or ``$FLEXJAC_BACKEND``).

    Raises
    ------
    ArtifactError
        A file of the artifact is missing or does not match its manifest.
    BuildError
        A regenerated model's C could not be compiled.
    MissingExtraError
        ``backend="casadi"`` without CasADi installed (``pip install 'flexjac[casadi]'``).
    """

    #: Inputs appended to every call of a function that declares them (EffectModel binds
    #: its parameters here); empty for the paper's model.
    _bound: dict = {}
    #: The result type of return_info=True (flexjac.flexion_jacobian builds it from the
    #: binding's info mode without a further call here).
    _info_type = R.FlexionInfo
    #: The tracker's noise this model's calls use where a call gives none (paper_model(noise=)).
    noise: _noise.TrackerNoise | None = None

    def __init__(self, folder: Path | None = None, *, backend: str | None = None):
        self.backend = _backend.load(folder, prefer=backend)
        self.artifact = self.backend.artifact
        self.decide = self.artifact.decide
        self._paths = self.decide.PATHS
        self._fast = self.backend.fast_flexion if self._has_paper_pipeline() else None
        self._fast_step = self.backend.fast_controller_step if self._fast is not None else None
        self.name = self.artifact.name

    def with_noise(self, noise: _noise.TrackerNoise | str | None) -> Model:
        """This model with ``noise`` (a flexjac.TrackerNoise or a preset's name) as the default
        ``noise=`` of its calls: a shallow copy sharing the loaded backend.

        Parameters
        ----------
        noise : TrackerNoise, str or None
            The tracker's noise (docs/noise.md); None: no declared noise.

        Returns
        -------
        Model
            A new Model; ``self`` is unchanged.

        Raises
        ------
        ValueError
            ``noise`` is neither a TrackerNoise, a preset's name nor None.
        """
        import copy

        other = copy.copy(self)
        other.noise = _noise.checked(noise)
        return other

    def _has_paper_pipeline(self) -> bool:
        """The C binding's pipeline entry points evaluate "flexion_jacobian" as the paper
        lays it out (poses and length in, J then the estimate out)."""
        return self.backend.has("flexion_jacobian") and not self._bound

    def __repr__(self) -> str:
        return f"<flexjac.Model {self.name!r} backend={self.backend.kind}>"

    def _fn(self, name: str) -> str:
        return name

    def _eval(self, name: str, inputs: list[np.ndarray], n: int) -> np.ndarray:
        fn = self._fn(name)
        spec = self.backend.spec(fn)
        extra = [self._bound[k] for k, _ in spec["inputs"][len(inputs):]]
        return self.backend.evaluate(fn, inputs + extra, n)

    def _n_pipeline_inputs(self) -> int:
        """Inputs of "flexion_jacobian" the caller gives (the bound parameters not counted)."""
        inputs = self.backend.spec(self._fn("flexion_jacobian"))["inputs"]
        return sum(name not in self._bound for name, _ in inputs)

    # -- the paper's pipeline ------------------------------------------------
    def flexion_jacobian(self, wrist_pose, tip_pose, length, *, port_hint=None,
                         return_info: bool = False, bending_tol: float = BENDING_TOL,
                         workers: int = _ONE_THREAD, out: np.ndarray | None = None,
                         noise: _noise.TrackerNoise | str | None = None
                         ) -> np.ndarray | tuple[np.ndarray, R.FlexionInfo]:
        """J_i = d p_t / d p_w from the measured endpoint poses (the paper's pipeline).

        Parameters
        ----------
        wrist_pose, tip_pose : array_like, shape (3,) or (N, 3)
            (x, y, theta), m and rad, world frame; theta is the shaft tangent pointing
            from the wrist toward the tip.
        length : float
            Shaft length L, m (> 0).
        port_hint : array_like, shape (2,) or (N, 2), optional
            Port position, m, world (calibration or :func:`flexjac.port_from_rays`), used
            only where the poses cannot locate the port: a straight shaft (|slope
            difference| <= bending_tol) or a port estimate outside (0, L).  There the
            result is the lever Jacobian about port_hint, the limit of the flexion
            Jacobian as the bending vanishes.
        return_info : bool, default False
            Also return a :class:`FlexionInfo` (path, reason and port per configuration);
            unresolvable rows are then NaN and flagged instead of raising.
        bending_tol : float, default BENDING_TOL
            |slope difference| at or below which the shaft counts as straight (>= 0).
        workers : int, default 1
            Threads for a batch (as scipy's ``workers``: -1 every CPU this process may run
            on, -2 one fewer).  The SIMD loop splits the rows into contiguous ranges, at least
            8192 rows each (fewer rows, fewer threads); every row's result is the same
            whatever the count.  A single configuration, a small batch and the other backends
            (CasADi, effect models) run on one thread.
        out : ndarray, shape (2, 2) or (N, 2, 2), optional
            A writeable C-contiguous float64 array to receive J (numpy's ``out``), returned in
            its place.  The SIMD loop of a large batch writes into it directly (no new array,
            no first-touch page faults when a buffer is reused); every other path computes J
            as without it and copies it in (the same numbers).  It may not share memory with
            an input; after an error its contents are unspecified.
        noise : flexjac.TrackerNoise or str, optional
            The tracker's noise (or a preset's name: "liberty", "aurora"; default the model's
            own, :meth:`with_noise`), checked here.  J, the path codes and the info do not
            depend on it yet: it is the input of the per-call convergence bound and the
            statistical straight test (docs/noise.md).

        Returns
        -------
        J : ndarray, shape (2, 2) or (N, 2, 2)
            J[i, j] = d tip_i / d wrist_j (``out`` itself when given).
        info : FlexionInfo
            Only with ``return_info=True``: ``(J, info)``.

        Raises
        ------
        FlexionError
            A configuration neither the poses nor port_hint resolve (without return_info).
        ValueError
            Malformed input: shapes, non-finite numbers, length <= 0, negative bending_tol,
            wrist and tip coinciding; a workers that is no thread count; an out of the wrong
            kind (shape, dtype, layout, read-only) or sharing memory with an input; input
            that is not real numbers (text, complex, bool, None).
        """
        # the keywords' checks only when one is given: the common call pays two identity tests
        if noise is not None:
            _noise.checked(noise)
        if out is not None or workers is not _ONE_THREAD:
            workers = _batch_args.workers(workers)
            if out is not None:
                wrist_pose = _checked_out(out, wrist_pose, tip_pose, port_hint)
        fast = self._fast
        if fast is not None and not return_info:
            if _batch.is_large_batch(wrist_pose):
                # float64 arrays go to the loop as they are (it reads column slices of a log in
                # place); anything else is converted once
                J = _batch.flexion(self, _batch.as_rows(wrist_pose, "wrist_pose"),
                                   _batch.as_rows(tip_pose, "tip_pose"), length,
                                   None if port_hint is None else V.as_array(port_hint, "port_hint"),
                                   bending_tol, workers, out)
                if J is not None:
                    return J
            J = fast(wrist_pose, tip_pose, length, port_hint, bending_tol, None, None)
            return J if out is None else _batch_args.into(out, J)
        wrist, tip, batched = V.poses(wrist_pose, tip_pose)
        length = V.positive_scalar(length, "length")
        tol = V.nonnegative_scalar(bending_tol, "bending_tol")
        n = len(wrist)
        hint = None
        if port_hint is not None:
            hint, hb = V.rows(port_hint, "port_hint", 2)
            if hb and (len(hint) != n or not batched):
                raise ValueError(f"port_hint has {len(hint)} rows but the poses have {n if batched else 0}")
            if not hb:
                hint = hint[0]  # one port for every configuration
        codes = np.empty(n, dtype=np.int32)
        J = None
        if fast is not None and batched and n >= _BATCH_MIN_ROWS:  # a large batch: the SIMD loop
            # the pivot port only now (N, 2); the estimate again if FlexionInfo.estimate is read
            port = np.empty((n, 2))
            J = _batch.flexion_into(self, wrist, tip, length, hint, tol, codes, port, workers, out)
            if J is not None:
                if not return_info:
                    return self._raise_unresolved(codes, J, batched)
                return J, self._info_with_port(codes, port, hint, wrist, tip, length, tol)
        est = np.empty((n, 7))
        if J is None and fast is not None:
            arg = (lambda x: x) if batched else (lambda x: x[0])
            J = fast(arg(wrist), arg(tip), length, hint, tol, codes, est).reshape(n, 2, 2)
        elif J is None:
            J = self._flexion_generic(wrist, tip, length, hint, tol, codes, est)
        if not return_info:
            return _batch_args.into(out, self._raise_unresolved(codes, J, batched))
        info = self._info(codes, est, hint, length, tol, batched)
        return _batch_args.into(out, J if batched else J[0]), info

    def _raise_unresolved(self, codes, J, batched):
        bad = np.flatnonzero(~self.decide.path_valid(codes))
        if bad.size:
            raise FlexionError(f"configuration {bad[0]}: {self._paths[codes[bad[0]]][4]}")
        return J if batched else J[0]

    def _with_info(self, r, length, bending_tol):
        """(J, FlexionInfo) from the binding's info-mode tuple r = (J, codes, valid, port,
        estimate, batched): flexjac.flexion_jacobian's return_info=True (its C entry builds the
        same in C, csrc/flexjac_ext.c public_fast); the estimate is made only if it is read."""
        J, codes, valid, port, est, batched = r
        make = (self._estimate_from, est, length, bending_tol, batched)
        return J, self._info_type(codes, valid, port, make, self._paths)

    def _pivot_port(self, codes, port, hint):
        """``port`` (N, 2, the estimate's) made the port each Jacobian pivots about, in place
        (the generated ``pivot`` rule): port_hint where the lever was used, NaN where there
        is no Jacobian."""
        d = self.decide
        pivot = d.pivot(codes)
        uses_hint = pivot == d.PIVOT_HINT
        if hint is not None and uses_hint.any():
            port[uses_hint] = np.broadcast_to(np.atleast_2d(hint), port.shape)[uses_hint]
        port[pivot == d.PIVOT_NONE] = np.nan
        return port

    def _info_with_port(self, codes, port, hint, wrist, tip, length, tol) -> R.FlexionInfo:
        """FlexionInfo of a batch whose estimate is computed only if it is read."""
        return R.FlexionInfo(codes, self.decide.path_valid(codes), self._pivot_port(codes, port, hint),
                             lambda: self.estimate(wrist, tip, length, bending_tol=tol), self._paths)

    def _flexion_generic(self, wrist, tip, length, hint, tol, codes, est):
        """The pipeline through ``evaluate`` (the CasADi backend, effect models), with the
        artifact's own decisions (decide.py, generated from derive/planar/decisions.py)."""
        d = self.decide
        n = len(wrist)
        chord = np.hypot(tip[:, 0] - wrist[:, 0], tip[:, 1] - wrist[:, 1])
        coincide = chord <= d.POSES_COINCIDE_REL * length
        if coincide.any():
            i = int(np.argmax(coincide))
            if chord[i] == 0:
                raise ValueError(f"wrist_pose and tip_pose coincide at row {i}: the chord angle "
                                 "(eq. 9) is undefined")
            raise ValueError(f"wrist_pose and tip_pose are {chord[i]!r} m apart at row {i}, less than "
                             f"1e-12 of length {length!r} m: the chord angle (eq. 9) is undefined "
                             "(is length in m?)")
        ins = [wrist, tip, np.array([[length]])]
        needs_port = self._n_pipeline_inputs() == 4  # clamped wrist: the port is an input
        if needs_port:
            if hint is None:
                codes[:] = d.NEEDS_PORT
                est[:] = np.nan
                return np.full((n, 2, 2), np.nan)
            ins.append(np.ascontiguousarray(np.broadcast_to(np.atleast_2d(hint), (n, 2))))
        out = self._eval("flexion_jacobian", ins, n)
        est[:] = out[:, 4:11]
        J = out[:, :4].copy()
        j_ok = np.isfinite(J).all(axis=1)
        if needs_port:  # the port is given: only "outside" and "not finite" stop the model
            status = d.bend_status(1.0, out[:, 4], length, j_ok, 0.0)
        else:
            status = d.bend_status(out[:, 10], out[:, 4], length, j_ok, tol)
        at_wrist = np.zeros(n, dtype=bool)
        lever_ok = np.zeros(n, dtype=bool)
        need = status != 0
        if hint is not None and need.any():
            h = np.ascontiguousarray(np.broadcast_to(np.atleast_2d(hint), (n, 2)))
            at_wrist = np.hypot(*(h - wrist[:, :2]).T) <= d.HINT_AT_WRIST_REL * length
            use = need & ~at_wrist
            if use.any():
                lever = self._eval("lever_jacobian", [np.ascontiguousarray(wrist[use, :2]),
                                                      np.ascontiguousarray(h[use]),
                                                      np.array([[length]])], int(use.sum()))
                J[use] = lever
                lever_ok[use] = np.isfinite(lever).all(axis=1)
        codes[:] = d.path_code(status, hint is not None, at_wrist, lever_ok)
        J[~d.path_valid(codes)] = np.nan
        return J.reshape(n, 2, 2)

    def _info(self, codes, est, hint, length, tol, batched) -> R.FlexionInfo:
        port = self._pivot_port(codes, est[:, 3:5].copy(), hint)
        s = (lambda x: x) if batched else (lambda x: x[0])
        return R.FlexionInfo(s(codes), s(self.decide.path_valid(codes)), s(port),
                             lambda: self._estimate_from(est, length, tol, batched), self._paths)

    def controller_step(self, wrist_pose: ArrayLike, tip_pose: ArrayLike,
                        target_position: ArrayLike, length: float, *,
                        robot_jacobian: ArrayLike | None = None, port_hint: ArrayLike | None = None,
                        bending_tol: float = BENDING_TOL) -> np.ndarray:
        """The joint increment of the inverse-Jacobian controller, eq. (4).

        Parameters
        ----------
        wrist_pose, tip_pose : array_like, shape (3,) or (N, 3)
            Measured (x, y, theta), m and rad, world frame.
        target_position : array_like, shape (2,) or (N, 2)
            p_desired, m, world frame.
        length : float
            Shaft length L, m (> 0).
        robot_jacobian : array_like, shape (2, 2) or (N, 2, 2), optional
            J_r = d p_w / d theta (default: the identity, a Cartesian wrist).
        port_hint : array_like, shape (2,) or (N, 2), optional
            As in :meth:`flexion_jacobian`.
        bending_tol : float, default BENDING_TOL
            As in :meth:`flexion_jacobian`.

        Returns
        -------
        ndarray, shape (2,) or (N, 2)
            dtheta = (J_i J_r)^-1 (p_desired - p_t); with J_r = I the wrist position
            increment, m.

        Raises
        ------
        FlexionError
            J_i cannot be formed, or J_i J_r is singular (eq. (4) has no step).
        ValueError
            Malformed input (shapes, non-finite numbers, input that is not real numbers:
            text, complex, bool, None; length <= 0).
        """
        fast = self._fast_step
        if fast is not None:
            return fast(wrist_pose, tip_pose, length, target_position, port_hint, bending_tol,
                        robot_jacobian)
        wrist, batched = V.rows(wrist_pose, "wrist_pose", 3)
        tip, batched_t = V.rows(tip_pose, "tip_pose", 3)
        target, batched_g = V.rows(target_position, "target_position", 2)
        V.same_rows(wrist, tip, batched, batched_t, "wrist_pose", "tip_pose")
        V.same_rows(wrist, target, batched, batched_g, "wrist_pose", "target_position")
        J = self.flexion_jacobian(wrist, tip, length, port_hint=port_hint, bending_tol=bending_tol)
        step = joint_step(J, target - tip[:, :2], robot_jacobian, self.decide.STEP_SINGULAR_REL)
        return step if batched else step[0]

    # -- parameter inversion ---------------------------------------------------
    def estimate(self, wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                 port_hint: ArrayLike | None = None,
                 bending_tol: float = BENDING_TOL) -> R.Estimate:
        """Model parameters from the endpoint poses, eqs. (8)-(14).

        Parameters
        ----------
        wrist_pose, tip_pose : array_like, shape (3,) or (N, 3)
            (x, y, theta), m and rad, world frame.
        length : float
            Shaft length L, m (> 0).
        port_hint : array_like, shape (2,) or (N, 2), optional
            Used only by models whose poses cannot locate the port (a clamped wrist,
            :class:`flexjac.effects.model.EffectModel`); the paper's model ignores it.
        bending_tol : float, default BENDING_TOL
            |slope difference| at or below which the poses carry no port information.

        Returns
        -------
        Estimate
            port_arc_length a (m), port_force_over_ei (1/m^2), port_deflection (m),
            port_position (m, world), chord_angle (rad), slope_difference, valid,
            path_code and reason, each per configuration.

        Raises
        ------
        ValueError
            Malformed input (shapes, non-finite numbers, length <= 0, negative
            bending_tol, row counts that differ).
        """
        wrist, tip, batched = V.poses(wrist_pose, tip_pose)
        length = V.positive_scalar(length, "length")
        tol = V.nonnegative_scalar(bending_tol, "bending_tol")
        n = len(wrist)
        if self._fast is not None and batched and n >= _BATCH_MIN_ROWS:
            # the SIMD loop computes the estimate with J (its flagged rows by the checked path)
            est = np.empty((n, 7))
            if _batch.flexion_into(self, wrist, tip, length, None, tol,
                                   np.empty(n, dtype=np.int32), est) is not None:
                return self._estimate_from(est, length, tol, batched)
        out = self._eval("estimate", [wrist, tip, np.array([[length]])], n)
        return self._estimate_from(out, length, tol, batched)

    def _estimate_from(self, out, length, tol, batched) -> R.Estimate:
        """The Estimate of the outputs ``out`` (N, 7) of "estimate", with its path code from
        the artifact's bend status (the Jacobian's finiteness is not part of it: j_ok = 1)."""
        d = self.decide
        a, sd = out[:, 0], out[:, 6]
        s = (lambda x: x) if batched else (lambda x: x[0])

        def code():
            return s(d.path_code(d.bend_status(sd, a, length, 1, tol), False, False, False))

        # views of ``out`` (owned by this result alone): no copy of N x 7 values
        return R.Estimate(s(a), s(out[:, 1]), s(out[:, 2]), s(out[:, 3:5]), s(out[:, 5]), s(sd),
                          code, self._paths)
