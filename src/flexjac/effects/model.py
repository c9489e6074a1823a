"""Models with the missing effects added: what :func:`flexjac.load_model` returns.

`flexjac diagnose` writes DIR/model.toml.  :func:`load` evaluates it at once through the
shipped parametric catalogue (every effect of the dataset contract generated once with
its parameters as inputs, for a pinned and a clamped wrist; neutral values give the
paper's model): no compiler, no sympy, nothing regenerated.  `make regenerate
MODEL=DIR/model.toml` writes DIR/generated/, the same model with the fitted values folded
into the generated code (specialized: fewer operations, see docs/diagnose.md for what it
gains); :func:`load` uses that artifact only when asked (``trust=True``: it runs the
folder's code) and its manifest records this very model.toml (docs/security.md).

:class:`EffectModel` is a :class:`~flexjac.planar.model.Model` over either artifact, with the same
method signatures, plus :meth:`EffectModel.predict` (the tip pose of a dataset row from the
world tip force).  With a clamped wrist the poses cannot locate the port: pass
``port_hint`` (the port position).  ``large_deflection`` has no closed form: ``predict``
solves the elastica (flexjac.effects.elastica); the other methods stay small-deflection, with a
warning.
"""

from __future__ import annotations

import hashlib
import warnings
from os import PathLike
from pathlib import Path

import numpy as np

from flexjac._runtime import artifact as _artifact
from flexjac._runtime import validate as V
from flexjac.effects import stream_lag
from flexjac.effects.model_file import (
    ModelFileError,
    ModelToml,
    decode_model_text,
    parse_model_toml,
    read_model_bytes,
)
from flexjac.planar import results as R
from flexjac.planar.model import BENDING_TOL, EQ18_TOL, Model

#: Functions of the parametric catalogue that exist per wrist condition (pinned_/clamped_).
_PER_WRIST = ("estimate", "flexion_jacobian", "forward_port_force", "predict")


def params_of(effects: dict) -> list[float]:
    """(q N/m, beta rad, kappa, compliance 1/k m/N, d m, epsilon), neutral where an effect
    is absent (stream_lag is no parameter of the generated code: flexjac.effects.stream_lag)."""
    k = effects.get("port_compliance")
    return [effects.get("distributed_load") or 0.0, effects.get("tip_angle_bias") or 0.0,
            effects.get("stiffness_scale") or 1.0, 0.0 if not k else 1.0 / k,
            effects.get("tip_sensor_offset") or 0.0, effects.get("wrist_angle_scale") or 0.0]


class EffectModel(Model):
    """The paper's model augmented by the effects named in a model.toml.

    Made by :func:`flexjac.load_model`; the :class:`Model` API plus :meth:`predict`.
    Attributes: ``effects`` (name -> fitted value or None), ``length_m``, ``ei_n_m2``,
    ``clamped`` (a wrist_clamp effect), ``specialized`` (evaluated through the artifact
    generated from this very model.toml, else through the shipped catalogue).
    """

    def __init__(self, spec: ModelToml, folder: Path | None = None, *, backend: str | None = None):
        self.spec = spec
        self.effects: dict = dict(spec.effects)
        self.length_m: float = spec.length_m
        self.ei_n_m2: float = spec.ei_n_m2
        self.clamped: bool = "wrist_clamp" in spec.effects
        self.specialized = folder is not None
        if not self.specialized:
            self._bound = {"ei": np.array([[spec.ei_n_m2]]),
                           "params": np.array([params_of(spec.effects)])}
        super().__init__(folder if folder is not None else _artifact.shipped(_artifact.CATALOGUE),
                         backend=backend)
        if not self.specialized:  # the C pipeline entry points evaluate the unbound layout
            self._fast = self._fast_step = None
        self.name = spec.name
        if "large_deflection" in self.effects:
            # The elastica has no closed form: only predict() solves it (numerically).
            warnings.warn(f"model {self.name!r} includes large_deflection: predict() solves the "
                          "elastica numerically, but forward, estimate and flexion_jacobian use the "
                          "small-deflection closed forms (with the model's other effects); expect "
                          "their error to grow with the load squared", RuntimeWarning, stacklevel=3)
        if "stream_lag" in self.effects:
            warnings.warn(f"model {self.name!r} includes stream_lag: predict() applies it to rows "
                          "of a session in time order (pass t); forward, estimate and "
                          "flexion_jacobian take configurations one by one and do not",
                          RuntimeWarning, stacklevel=3)

    def __repr__(self) -> str:
        kind = "specialized" if self.specialized else "catalogue"
        return (f"<flexjac.EffectModel {self.name!r} effects={self.effects} {kind} "
                f"backend={self.backend.kind}>")

    def _fn(self, name: str) -> str:
        if self.specialized or name not in _PER_WRIST:
            return name
        return f"{'clamped' if self.clamped else 'pinned'}_{name}"

    def predict(self, wrist_pose, port_position, tip_force, length=None, *,
                t=None) -> R.ForwardResult:
        """Recorded tip pose of dataset rows, with the model's effects.

        Parameters
        ----------
        wrist_pose : array_like, shape (3,) or (N, 3)
            (x_w, y_w, theta_w), m and rad, world frame.
        port_position : array_like, shape (2,) or (N, 2)
            The calibrated port, m, world frame.
        tip_force : array_like, shape (2,) or (N, 2)
            (fx_t, fy_t), the force of the environment on the tip, N, world frame.
        length : float, optional
            Shaft length L, m (default: the model.toml's).
        t : array_like, shape (N,), optional
            The rows' times, s, non-decreasing (the dataset's ``t``).  Used only by
            ``stream_lag``, whose rows must then be a session in time order: each tip pose
            comes from the configuration at t - tau, interpolated between the rows
            (flexjac.effects.stream_lag); without ``t``, tau counts samples (rows).

        Returns
        -------
        ForwardResult
            tip_pose as it would be recorded (m, rad), wrist_angle (as the encoder reads
            it), port_arc_length, port_force_over_ei, valid and reason, per row.

        Raises
        ------
        ValueError
            Malformed input (shapes, non-finite numbers, length <= 0, ``t`` not one
            non-decreasing time per row).
        """
        length = V.positive_scalar(self.length_m if length is None else length, "length")
        wrist, batched = V.rows(wrist_pose, "wrist_pose", 3)
        port, _ = V.rows(port_position, "port_position", 2)
        force, _ = V.rows(tip_force, "tip_force", 2)
        n = max(len(wrist), len(port), len(force))
        tau = self.effects.get("stream_lag") or 0.0
        times = None
        if t is not None:
            times = V.as_array(t, "t").reshape(-1)
            if len(times) != n or not np.all(np.isfinite(times)) or np.any(np.diff(times) < 0):
                raise ValueError(f"t: need {n} finite non-decreasing times (s), one per row")
        if tau == 0:
            return self._predict_rows(wrist, port, force, length, batched)
        lagged = self._predict_rows(*stream_lag.lagged_inputs(wrist, port, force, times, tau),
                                    length, True)
        now = self._predict_rows(np.broadcast_to(wrist, (n, 3)), port, force, length, True)
        valid = lagged.valid & now.valid

        def s(x):  # invalid rows are NaN throughout (either configuration may lack one)
            x = np.where(valid[:, None] if x.ndim == 2 else valid, x, np.nan)
            return x if batched else x[0]

        reason = np.where(now.valid, lagged.reason, now.reason)
        return R.ForwardResult(s(lagged.tip_pose), s(now.wrist_angle), s(lagged.port_arc_length),
                               s(lagged.port_force_over_ei), valid if batched else valid[0],
                               reason if batched else reason[0])

    def _predict_rows(self, wrist, port, force, length, batched) -> R.ForwardResult:
        """:meth:`predict` of the per-row effects (generated, or the elastica)."""
        n = max(len(wrist), len(port), len(force))
        if "large_deflection" in self.effects:
            from flexjac.effects import elastica as elastica_model

            return elastica_model.predict(self, wrist, port, force, length, batched)
        out = self._eval("predict", [wrist, port, force, np.array([[length]])], n)
        return _forward_result(out[:, [0, 1, 2]], out[:, 3], out[:, 4], out[:, 5], out[:, 6],
                               length, batched)

    def forward(self, wrist_position, port_position, length, *, port_force_over_ei=None,
                tip_force_over_ei=None, allow_invalid=False) -> R.ForwardResult:
        """The tip pose for a fixed port and F_p/EI (nominal EI), with the model's effects.

        Parameters
        ----------
        wrist_position : array_like, shape (2,), (N, 2), (3,) or (N, 3)
            m, world frame; with the wrist angle (rad) as a third column, which a
            clamped wrist needs.
        port_position : array_like, shape (2,) or (N, 2)
            m, world frame.
        length : float
            Shaft length L, m (> 0).
        port_force_over_ei : float or array_like, shape (N,)
            F_p/EI, 1/m^2 (required).
        tip_force_over_ei : None
            Not taken: with effects a tip force does not fix F_p/EI in closed form; use
            :meth:`predict`.
        allow_invalid : bool, default False
            Return NaN rows flagged in ``valid``/``reason`` instead of raising.

        Returns
        -------
        ForwardResult

        Raises
        ------
        ValueError
            tip_force_over_ei given or port_force_over_ei missing, a clamped wrist without
            its angle, malformed input, or (without allow_invalid) a configuration with no
            equilibrium with the port inside the shaft.
        """
        if tip_force_over_ei is not None or port_force_over_ei is None:
            raise ValueError("tip_force_over_ei: an effect model's forward takes "
                             "port_force_over_ei; for a tip force use predict(wrist_pose, "
                             "port_position, tip_force)")
        length = V.positive_scalar(length, "length")
        arr = V.as_array(wrist_position, "wrist_position")
        width = 3 if arr.ndim >= 1 and arr.shape[-1] == 3 else 2
        if width == 2 and self.clamped:
            raise ValueError("wrist_position: this model has a clamped wrist: give (x, y, theta)")
        wrist, batched = V.rows(wrist_position, "wrist_position", width)
        if width == 2:
            wrist = np.c_[wrist, np.zeros(len(wrist))]  # theta is not used by a pinned wrist
        port, bp = V.rows(port_position, "port_position", 2)
        batched = batched or bp
        n = max(len(wrist), len(port))
        force = V.per_row(port_force_over_ei, "port_force_over_ei", n)
        out = self._eval("forward_port_force", [wrist, port, force, np.array([[length]])], n)
        res = _forward_result(out[:, :3], out[:, 3], out[:, 4], force[:, 0], out[:, 5], length, batched)
        if not allow_invalid and not np.all(res.valid):
            i = int(np.argmax(~np.atleast_1d(res.valid)))
            raise ValueError(f"forward: configuration {i}: {np.atleast_1d(res.reason)[i]}")
        return res

    def estimate(self, wrist_pose, tip_pose, length, *, port_hint=None,
                 bending_tol=BENDING_TOL) -> R.Estimate:
        """Model parameters from the endpoint poses, with the model's effects.

        Parameters
        ----------
        wrist_pose, tip_pose, length
            As in :meth:`Model.estimate`: (x, y, theta) in m and rad, world frame; L in m.
        port_hint : array_like, shape (2,) or (N, 2), optional
            The port, m, world: required for a clamped wrist, whose poses cannot locate
            it; ignored for a pinned wrist.
        bending_tol : float, default BENDING_TOL
            As in :meth:`Model.estimate` (pinned wrist only).

        Returns
        -------
        Estimate

        Raises
        ------
        ValueError
            A clamped wrist without port_hint, or malformed input.
        """
        if not self.clamped:
            return super().estimate(wrist_pose, tip_pose, length, bending_tol=bending_tol)
        if port_hint is None:
            raise ValueError("port_hint: this model has a clamped wrist: the poses cannot locate "
                             "the port; pass port_hint")
        wrist, tip, batched = V.poses(wrist_pose, tip_pose)
        port, _ = V.rows(port_hint, "port_hint", 2)
        length = V.positive_scalar(length, "length")
        out = self._eval("estimate", [wrist, tip, np.array([[length]]), port], len(wrist))
        return self._estimate_from(out, length, 0.0, batched)


def _forward_result(tip, wrist_angle, a, c, resid, length, batched) -> R.ForwardResult:
    reason = np.full(len(a), "", dtype=object)
    reason[~((a > 0) & (a < length))] = "no equilibrium with the port inside the shaft (a not in (0, L))"
    reason[(reason == "") & ~(np.abs(resid) <= 1e3 * EQ18_TOL)] = "the equilibrium did not converge"
    valid = reason == ""
    tip = tip.copy()
    tip[~valid] = np.nan
    s = (lambda x: x) if batched else (lambda x: x[0])
    return R.ForwardResult(s(tip), s(np.where(valid, wrist_angle, np.nan)), s(np.where(valid, a, np.nan)),
                           s(np.where(valid, c, np.nan)), s(valid), s(reason.astype(str)))


def load_model(path: str | PathLike, *, backend: str | None = None,
               trust: bool = False) -> EffectModel:
    """The model of a model.toml that `flexjac diagnose` wrote.

    By default it evaluates through the shipped catalogue of effects and runs no code from
    the model's folder, whatever its generated/ folder or manifest says.  With
    ``trust=True`` it uses the specialized build (`make regenerate MODEL=...` wrote it into
    generated/ beside the model.toml) when that build was generated from this very
    model.toml: its decide.py is imported and its C compiled, after every file's hash is
    checked and every path its manifest names is confined to that folder.  A hash proves
    that the files are those the manifest lists, not who wrote them: pass ``trust=True``
    only for a folder you made or trust as you would a Python package (docs/security.md).

    Parameters
    ----------
    path : path-like
        The model.toml, or the generated/ folder beside it (then its model.toml is read).
    backend : {"compiled", "casadi"}, optional
        As for :class:`Model`.
    trust : bool, default False
        Run the specialized build of the model's folder (its code), see above.  Needed for
        a model that names user effects, which only its specialized build evaluates.

    Returns
    -------
    EffectModel
        The :class:`Model` API plus ``predict``, with the named effects included;
        ``specialized`` says which artifact evaluates it.

    Raises
    ------
    ModelFileError (a ValueError)
        A model.toml that is malformed, names an unknown effect, is not a regular file or
        too large; user effects without ``trust=True`` or without a build of this very
        model.toml; a generated/ folder (given with ``trust=True``) made from another
        model.toml.
    ArtifactError
        With ``trust=True``: a generated folder that does not match its manifest, or whose
        manifest names a path outside it.
    """
    path = Path(path)
    given_folder = path.is_dir()
    toml = path.parent / "model.toml" if given_folder else path
    raw = read_model_bytes(toml)
    spec = parse_model_toml(decode_model_text(raw, toml), toml)
    folder = path if given_folder else path.parent / "generated"
    if trust:
        built = _specialized(folder, hashlib.sha256(raw).hexdigest())
        if built is not None:
            return EffectModel(spec, built, backend=backend)
        if given_folder:
            raise ModelFileError(f"{folder}: was generated from another model.toml than {toml} "
                                 f"(edited since?): regenerate it (flexjac regenerate {toml}), "
                                 "or load the model.toml to evaluate it through the catalogue")
    if spec.user_effects:  # the shipped catalogue holds the contract's effects only
        names = ", ".join(spec.user_effects)
        if not trust:
            raise ModelFileError(
                f"{toml}: names the user effect(s) {names}, which only the model's specialized "
                "build (its generated/ folder) evaluates, and loading that build runs its code: "
                "pass trust=True if you made the folder or trust its author "
                "(docs/security.md)")
        raise ModelFileError(f"{toml}: names the user effect(s) {names}, which the shipped "
                             f"catalogue does not hold, and {folder} is no build of this "
                             f"model.toml: run `flexjac regenerate {toml}` first (it derives "
                             "them into the generated/ folder beside it)")
    return EffectModel(spec, backend=backend)


def _specialized(folder: Path, toml_sha256: str) -> Path | None:
    """``folder`` (resolved) when it holds a build generated from the model.toml of this
    hash, else None; reading the manifest runs nothing (it is JSON)."""
    if not (folder / "manifest.json").is_file():
        return None
    meta = _artifact.read_manifest(folder).get("model_meta") or {}
    if not isinstance(meta, dict) or meta.get("model_toml_sha256") != toml_sha256:
        return None
    return folder.resolve()
