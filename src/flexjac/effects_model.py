"""Models with the missing effects added: what `flexjac.load_model` returns.

`flexjac diagnose` writes DIR/model.toml; `make regenerate MODEL=DIR/model.toml`
writes DIR/generated/ (the catalogue of derive/models.py, fitted values baked
in); :func:`flexjac.load_model` loads it through the same compiled runtime as the
paper's model.  The API is the paper model's (estimate, flexion_jacobian,
forward, lever_jacobian, motion_error) plus :meth:`EffectModel.predict`, the
tip pose of a dataset row from the world tip force.  With a clamped wrist the
poses cannot locate the port: pass ``port_hint`` (the port position).
``large_deflection`` has no closed form: ``predict`` solves the elastica
(flexjac.elastica_model); the other methods stay small-deflection, with a warning.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from flexjac import _results as R
from flexjac import _validate as V
from flexjac.model import BENDING_TOL, EQ18_TOL, Model


def generated_folder_for(model_toml: Path) -> Path:
    folder = Path(model_toml).parent / "generated"
    if not (folder / "manifest.json").exists():
        raise FileNotFoundError(f"{folder}/manifest.json not found: run `make regenerate "
                                f"MODEL={model_toml}` first")
    return folder


class EffectModel(Model):
    """The paper's model augmented by the effects named in its model.toml."""

    def __init__(self, folder: Path, *, backend: str | None = None):
        super().__init__(folder, backend=backend)
        meta = self.backend.manifest.get("model_meta") or {}
        self.effects: dict = dict(meta.get("effects", {}))
        self.length_m: float = meta.get("length_m")
        self.ei_n_m2: float = meta.get("ei_n_m2")
        self.clamped: bool = bool(meta.get("clamp"))
        if "large_deflection" in self.effects:
            # The elastica has no closed form: only predict() solves it (numerically).
            warnings.warn(f"model {self.name!r} includes large_deflection: predict() solves the "
                          "elastica numerically, but forward, estimate and flexion_jacobian use the "
                          "small-deflection closed forms (with the model's other effects); expect "
                          "their error to grow with the load squared", RuntimeWarning, stacklevel=3)

    def __repr__(self) -> str:
        return (f"<flexjac.EffectModel {self.name!r} effects={self.effects} "
                f"backend={self.backend.kind}>")

    def predict(self, wrist_pose, port_position, tip_force, length=None) -> R.ForwardResult:
        """Recorded tip pose of a dataset row: wrist pose (3,)/(N,3), calibrated port
        (2,)/(N,2), environment force on the tip (2,)/(N,2) N, world frame."""
        length = V.positive_scalar(self.length_m if length is None else length, "length")
        wrist, batched = V.rows(wrist_pose, "wrist_pose", 3)
        port, _ = V.rows(port_position, "port_position", 2)
        force, _ = V.rows(tip_force, "tip_force", 2)
        n = max(len(wrist), len(port), len(force))
        if "large_deflection" in self.effects:
            from flexjac import elastica_model

            return elastica_model.predict(self, wrist, port, force, length, batched)
        out = self.backend.evaluate("predict", [wrist, port, force, np.array([[length]])], n)
        return _forward_result(out[:, [0, 1, 2]], out[:, 3], out[:, 4], out[:, 5], out[:, 6],
                               length, batched)

    def forward(self, wrist_pose, port_position, length, *, port_force_over_ei=None,
                tip_force_over_ei=None, allow_invalid=False) -> R.ForwardResult:
        """Fixed port and F_p/EI (nominal EI): the tip pose.  wrist_pose is (x, y, theta)
        (theta used only with a clamped wrist).  For a tip force use :meth:`predict`."""
        if tip_force_over_ei is not None or port_force_over_ei is None:
            raise ValueError("an effect model's forward takes port_force_over_ei; for a tip force "
                             "use predict(wrist_pose, port_position, tip_force)")
        length = V.positive_scalar(length, "length")
        wrist, batched = V.rows(wrist_pose, "wrist_pose", 3)
        port, _ = V.rows(port_position, "port_position", 2)
        n = max(len(wrist), len(port))
        force = V.per_row(port_force_over_ei, "port_force_over_ei", n)
        out = self.backend.evaluate("forward_port_force", [wrist, port, force, np.array([[length]])], n)
        res = _forward_result(out[:, :3], out[:, 3], out[:, 4], force[:, 0], out[:, 5], length, batched)
        if not allow_invalid and not np.all(res.valid):
            i = int(np.argmax(~np.atleast_1d(res.valid)))
            raise ValueError(f"forward: configuration {i}: {np.atleast_1d(res.reason)[i]}")
        return res

    def estimate(self, wrist_pose, tip_pose, length, *, port_hint=None,
                 bending_tol=BENDING_TOL) -> R.Estimate:
        if not self.clamped:
            return super().estimate(wrist_pose, tip_pose, length, bending_tol=bending_tol)
        if port_hint is None:
            raise ValueError("this model has a clamped wrist: the poses cannot locate the port; "
                             "pass port_hint")
        wrist, batched = V.rows(wrist_pose, "wrist_pose", 3)
        tip, _ = V.rows(tip_pose, "tip_pose", 3)
        port, _ = V.rows(port_hint, "port_hint", 2)
        length = V.positive_scalar(length, "length")
        out = self.backend.evaluate("estimate", [wrist, tip, np.array([[length]]), port], len(wrist))
        return self._estimate_from(out, length, -1.0, batched)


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
