"""The models `flexjac diagnose` compares: the paper's model plus a set of effects.

A :class:`Candidate` model is the paper's model (a pinned, simply supported
small-deflection beam through a rigid port, eqs. 1, 6, 7, 18) plus effects
from the dataset contract, each with at most one parameter.  Parameters are
fitted in dimensionless *fit coordinates* so that one finite-difference step
and one trust region suit every geometry:

========================  ==================  =========================  ======
effect                    fit coordinate u    contract value              unit
========================  ==================  =========================  ======
``distributed_load``      q L^3 / EI          q = u EI / L^3              N/m
``tip_angle_bias``        beta                beta = u                    rad
``stiffness_scale``       log kappa           kappa = exp(u)              -
``port_compliance``       (1/k) EI / L^3      k = EI / (u L^3)            N/m
``tip_sensor_offset``     d / L               d = u L                     m
``stream_lag``            tau / dt            tau = u dt                  s
``wrist_angle_scale``     epsilon             epsilon = u                 -
========================  ==================  =========================  ======

(u = 0 is the neutral value of each: the paper's model.)  dt is the median
sample interval of the ``t`` column; without one tau is in samples (dt = 1).
Bounds: d in [0, L/2), |tau| <= 5 dt, |epsilon| < 0.5.  ``wrist_clamp`` and
``large_deflection`` have no parameter.  Predictions come from the generated,
compiled ``pinned_predict`` / ``clamped_predict`` of the shipped parametric
catalogue (derive/effects/models.py: every per-row effect's parameter is an input), or
from :mod:`flexjac.effects.elastica` when ``large_deflection`` is in the set;
``stream_lag`` moves their inputs (:mod:`flexjac.effects.stream_lag`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from flexjac.effects import elastica as elastica_model
from flexjac.effects import stream_lag
from flexjac.planar.model import EQ18_TOL

#: The contract's effects that diagnose may name (shared/spec/dataset.md), in report order.
#: Lists, not tuples: effects a user adds (flexjac.diagnose.user_effects) join them while
#: a diagnosis with ``--effects`` runs, and leave after.
CANDIDATES = ["distributed_load", "wrist_clamp", "tip_angle_bias", "stiffness_scale",
              "port_compliance", "large_deflection", "tip_sensor_offset", "stream_lag",
              "wrist_angle_scale"]
#: Effects of the wrist force/torque sensor's reading: no pose depends on them, so the search
#: never fits them; the wrench section (wrench_check) names them (derive's WRENCH_ONLY).
WRENCH_EFFECTS = ["wrench_scale"]
PARAMETRIC = ["distributed_load", "tip_angle_bias", "stiffness_scale", "port_compliance",
              "tip_sensor_offset", "stream_lag", "wrist_angle_scale"]
UNITS = {"distributed_load": "N/m", "tip_angle_bias": "rad", "stiffness_scale": "-",
         "port_compliance": "N/m", "tip_sensor_offset": "m", "stream_lag": "s",
         "wrist_angle_scale": "-", "wrench_scale": "-"}
#: (lower, upper) bound of each fit coordinate: kappa in [e^-3, e^3], 1/k >= 0, d in
#: [0, L/2), |tau| <= 5 sample intervals, |epsilon| < 0.5 (kept inside the open bounds
#: of model.toml)
BOUNDS = {"distributed_load": (-np.inf, np.inf), "tip_angle_bias": (-math.pi, math.pi),
          "stiffness_scale": (-3.0, 3.0), "port_compliance": (0.0, np.inf),
          "tip_sensor_offset": (0.0, 0.499), "stream_lag": (-5.0, 5.0),
          "wrist_angle_scale": (-0.499, 0.499)}
#: The fit coordinate of stream_lag when the rows have no time column: samples.
LAG_UNIT_WITHOUT_T = "samples"


@dataclass
class UserCatalogue:
    """The user effects of a diagnosis (flexjac.diagnose.user_effects): the artifact folder
    whose pinned_/clamped_predict take their values after the catalogue's six parameters,
    their names in that order and each one's value per unit of its fit coordinate,
    scale(L m, EI N m^2)."""

    folder: object
    names: list
    scales: dict


#: The user effects of the diagnosis running, or None (set by user_effects.registered).
USER: UserCatalogue | None = None
#: sensitivities kept per Evaluator (of the models last asked for; the oldest dropped first)
_MEMO = 64
_VALID_RESIDUAL = 1e3 * EQ18_TOL  # the generated Newton's |residual| / d accepted (as EffectModel)


def _kept(memo: dict, key, compute):
    """memo[key], computed once; the oldest entry goes when the memo holds _MEMO (bounded)."""
    if key not in memo:
        if len(memo) >= _MEMO:
            memo.pop(next(iter(memo)))
        memo[key] = compute()
    return memo[key]


@dataclass(frozen=True)
class Rows:
    """Dataset rows as model inputs (SI, world frame).

    wrist (N, 3) recorded (x_w, y_w, theta_w); port (N, 2) calibrated;
    force (N, 2) environment force on the tip, N; tip (N, 3) recorded tip pose;
    length m; ei nominal EI, N m^2; t (N,) the time column, s, or None (rows in
    time order, one sample apart).
    """

    wrist: np.ndarray
    port: np.ndarray
    force: np.ndarray
    tip: np.ndarray
    length: float
    ei: float
    t: np.ndarray | None = None

    @classmethod
    def from_dataset(cls, ds) -> Rows:
        def stack(*cols):
            return np.ascontiguousarray(np.stack(cols, axis=1), dtype=float)

        t = getattr(ds, "t", None)
        return cls(stack(ds.x_w, ds.y_w, ds.theta_w), stack(ds.x_p, ds.y_p), stack(ds.fx_t, ds.fy_t),
                   stack(ds.x_t, ds.y_t, ds.theta_t), float(ds.length_m), float(ds.ei_n_m2),
                   None if t is None else np.asarray(t, dtype=float))

    @cached_property  # every prediction asks (~4000 times in a long search)
    def sample_interval(self) -> float:
        """dt: the median of the positive steps of ``t`` (s); 1 (a sample) without ``t``."""
        if self.t is None:
            return 1.0
        steps = np.diff(self.t)
        steps = steps[steps > 0]
        return float(np.median(steps)) if steps.size else 1.0

    def __len__(self) -> int:
        return len(self.wrist)

    @property
    def load_scale(self) -> float:
        """EI / L^3, N/m: converts the fit coordinates of q and 1/k."""
        return self.ei / self.length**3


@dataclass(frozen=True)
class Candidate:
    """The paper's model plus ``effects`` (in the order they were named).

    coords: fit coordinate of each parametric effect present (see the module table).
    """

    effects: tuple[str, ...] = ()
    coords: dict[str, float] = field(default_factory=dict)

    def with_effect(self, name: str) -> Candidate:
        """This model plus ``name`` at its neutral value."""
        if name in self.effects or name not in CANDIDATES:
            raise ValueError(f"cannot add {name!r} to {self.effects}")
        coords = dict(self.coords)
        if name in PARAMETRIC:
            coords[name] = 0.0
        return Candidate(self.effects + (name,), coords)

    def with_coords(self, values) -> Candidate:
        return replace(self, coords=dict(zip(self.parametric, map(float, values), strict=True)))

    @property
    def parametric(self) -> tuple[str, ...]:
        return tuple(e for e in self.effects if e in PARAMETRIC)

    @property
    def clamped(self) -> bool:
        return "wrist_clamp" in self.effects

    @property
    def large(self) -> bool:
        return "large_deflection" in self.effects

    def value(self, name: str, load_scale: float, length: float = 1.0,
              sample_interval: float = 1.0) -> float:
        """The contract's parameter of effect ``name`` (q N/m, beta rad, kappa, k N/m, d m,
        tau s (samples without a time column), epsilon); ``length`` L m and
        ``sample_interval`` dt convert d and tau (:class:`Rows`)."""
        u = self.coords[name]
        if name == "distributed_load":
            return u * load_scale
        if name == "stiffness_scale":
            return math.exp(u)
        if name == "port_compliance":
            return math.inf if u <= 0 else load_scale / u
        if name == "tip_sensor_offset":
            return u * length
        if name == "stream_lag":
            return u * sample_interval
        if USER is not None and name in USER.scales:
            return u * USER.scales[name](length, load_scale * length**3)
        return u

    def backend_params(self, load_scale: float, length: float = 1.0) -> np.ndarray:
        """(q N/m, beta rad, kappa, 1/k m/N, d m, epsilon) of the catalogue's predict
        functions (derive/effects/models.py)."""
        c = self.coords
        user = [] if USER is None else [c.get(n, 0.0) * USER.scales[n](length, load_scale * length**3)
                                        for n in USER.names]
        return np.array([[c.get("distributed_load", 0.0) * load_scale, c.get("tip_angle_bias", 0.0),
                          math.exp(c.get("stiffness_scale", 0.0)),
                          c.get("port_compliance", 0.0) / load_scale,
                          c.get("tip_sensor_offset", 0.0) * length,
                          c.get("wrist_angle_scale", 0.0), *user]])

    def lag(self, sample_interval: float = 1.0) -> float:
        """tau in the unit of the rows' time axis (s, or samples without ``t``)."""
        return self.coords.get("stream_lag", 0.0) * sample_interval

    def describe(self, load_scale: float, length: float = 1.0,
                 sample_interval: float = 1.0) -> dict[str, float | None]:
        """{effect: contract value or None} (model.toml's [[effects]])."""
        return {e: (self.value(e, load_scale, length, sample_interval) if e in PARAMETRIC else None)
                for e in self.effects}


class Evaluator:
    """Predicts dataset rows for any :class:`Candidate` (all rows at once): the recorded tip
    pose and the wrist angle, (N, 4), with residuals, parameter Jacobians and wrist
    sensitivities by forward differences.

    The compiled generated functions are cheap per row; the elastica (large_deflection) is a
    Newton solve per row, far dearer, so it is warm-started from its last solution.
    """

    def __init__(self, rows: Rows):
        from flexjac._runtime import artifact as _artifact
        from flexjac._runtime import backend as _backend

        self.rows = rows
        self.backend = _backend.load(_artifact.shipped(_artifact.CATALOGUE) if USER is None
                                     else USER.folder)
        self._warm: dict[tuple[bool, str], np.ndarray] = {}
        self._sensitivities: dict = {}
        self._unlagged_memo: dict = {}
        self._lagged_memo: dict = {}
        self._recorded = np.c_[rows.tip, rows.wrist[:, 2]]  # what residual_of subtracts from
        self.evaluations = 0

    def predict(self, model: Candidate, wrist: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(prediction (N, 4), valid (N,)): the recorded tip pose (x_t, y_t, theta_t) and the
        wrist angle theta_w (a pinned wrist predicts it; a clamped one holds the recorded value).

        Rows where the model has no equilibrium (valid False) get the rigid-lever
        pose instead (tip at L along the wrist-to-port line), so residuals stay finite.
        ``wrist`` replaces the recorded wrist pose (for sensitivities).
        """
        r = self.rows
        recorded = wrist is None
        wrist = r.wrist if wrist is None else np.ascontiguousarray(wrist)
        self.evaluations += 1
        tau = model.lag(r.sample_interval)
        if tau == 0:
            return self._predict_rows(model, wrist, r.port, r.force, "now", recorded)
        # stream_lag: the tip pose from the configuration at t - tau, the wrist angle (its own
        # stream, not late) from the row's own
        pred_lag, valid_lag = self._predict_rows(model, *self._lagged(wrist, tau, recorded), "lag",
                                                 recorded)
        pred_now, valid_now = self._unlagged(model, wrist, recorded)
        return stream_lag.combine(pred_lag, pred_now), valid_lag & valid_now

    def _lagged(self, wrist, tau: float, recorded: bool):
        """stream_lag.lagged_inputs of the rows (kept per tau for the recorded wrist: a fit
        asks for the same tau in every Jacobian column but tau's own)."""
        r = self.rows
        if not recorded:
            return stream_lag.lagged_inputs(wrist, r.port, r.force, r.t, tau)
        return _kept(self._lagged_memo, tau,
                     lambda: stream_lag.lagged_inputs(wrist, r.port, r.force, r.t, tau))

    def _unlagged(self, model: Candidate, wrist, recorded: bool) -> tuple[np.ndarray, np.ndarray]:
        """The prediction at the rows' own inputs, which tau does not change: kept for the
        recorded wrist (a fit's Jacobian column of tau, and its steps in tau alone, solve
        only the lagged configuration)."""
        r = self.rows
        if not recorded:
            return self._predict_rows(model, wrist, r.port, r.force, "now", recorded)
        key = (model.effects, tuple(sorted((k, v) for k, v in model.coords.items()
                                           if k != "stream_lag")))
        pred, valid = _kept(self._unlagged_memo, key,
                            lambda: self._predict_rows(model, wrist, r.port, r.force, "now", True))
        return pred.copy(), valid.copy()

    def _predict_rows(self, model: Candidate, wrist, port, force, kind: str = "now",
                      recorded: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`predict` of the per-row effects for the inputs given.  The elastica starts
        from its last converged solution for inputs of the same ``kind`` ("now": the rows'
        own, "lag": lagged ones) and wrist; solutions with a perturbed wrist (``recorded``
        False) are not kept as starts."""
        r = self.rows
        p = model.backend_params(r.load_scale, r.length)
        if model.large:
            key = (model.clamped, kind)
            warm = self._warm.get(key)
            if warm is None:
                warm = self._warm.get((model.clamped, "lag" if kind == "now" else "now"))
            sol = elastica_model.solve(wrist, port, force, length=r.length, ei=r.ei, q=p[0, 0],
                                       beta=p[0, 1], kappa=p[0, 2], compliance=p[0, 3],
                                       clamp=model.clamped, initial=warm, offset=p[0, 4],
                                       epsilon=p[0, 5])
            if sol.converged.all() and (recorded or warm is None):
                self._warm[key] = sol.unknowns
            pred, valid = np.c_[sol.tip_pose, sol.wrist_angle], sol.converged.copy()
        else:
            name = "clamped_predict" if model.clamped else "pinned_predict"
            out = self.backend.evaluate(name, [wrist, port, force, np.array([[r.length]]),
                                               np.array([[r.ei]]), p], len(r))
            a, resid = out[:, 4], out[:, 6]
            valid = (np.isfinite(out[:, :4]).all(axis=1) & (a > 0) & (a < r.length)
                     & (np.abs(resid) < _VALID_RESIDUAL))
            pred = out[:, :4].copy()
        if model.clamped:
            pred[:, 3] = wrist[:, 2]  # the recorded reading is reproduced (wrist_angle_scale too)
        bad = ~valid
        if bad.any():
            direction = np.arctan2(port[bad, 1] - wrist[bad, 1], port[bad, 0] - wrist[bad, 0])
            pred[bad] = np.stack([wrist[bad, 0] + r.length * np.cos(direction),
                                  wrist[bad, 1] + r.length * np.sin(direction), direction,
                                  wrist[bad, 2] if model.clamped else direction], axis=1)
        return pred, valid

    def solves_elastica(self, model: Candidate) -> bool:
        """Whether ``model``'s predictions come from the elastica's Newton solve (their
        numerical noise is its tolerance's, flexjac.diagnose.fit)."""
        return model.large

    def residual(self, model: Candidate) -> tuple[np.ndarray, np.ndarray]:
        """(recorded - predicted (N, 4): tip pose and wrist angle, angles wrapped; valid (N,))."""
        pred, valid = self.predict(model)
        return self.residual_of(pred), valid

    def residual_of(self, prediction: np.ndarray) -> np.ndarray:
        return wrap_residual(self._recorded - prediction)

    def jacobian(self, model: Candidate, base: np.ndarray | None = None, step: float = 1e-6) -> np.ndarray:
        """d prediction / d fit coordinates, (N, 4, p) in the order of ``model.parametric``
        (forward differences; ``base`` the prediction at ``model`` if known)."""
        names = model.parametric
        if base is None:
            base = self.predict(model)[0]
        G = np.empty((len(self.rows), 4, len(names)))
        for j, name in enumerate(names):
            coords = dict(model.coords)
            lo, hi = BOUNDS[name]
            h = step if coords[name] + step <= hi else -step
            coords[name] += h
            G[:, :, j] = wrap_residual(self.predict(replace(model, coords=coords))[0] - base) / h
        return G

    def sensitivity(self, model: Candidate, base: np.ndarray | None = None,
                    ) -> tuple[np.ndarray, np.ndarray | None]:
        """(S = d prediction / d (x_w, y_w) (N, 4, 2), s = d prediction / d theta_w (N, 4) or
        None when the model ignores theta_w), by forward differences of the recorded pose."""
        key = (model.effects, tuple(sorted(model.coords.items())))
        if key in self._sensitivities:  # the search asks again for the models it keeps
            return self._sensitivities[key]
        if base is None:
            base = self.predict(model)[0]
        h = 1e-6 * self.rows.length
        S = np.empty((len(self.rows), 4, 2))
        for j in range(2):
            w = self.rows.wrist.copy()
            w[:, j] += h
            S[:, :, j] = wrap_residual(self.predict(model, w)[0] - base) / h
        s_theta = None
        if model.clamped:
            w = self.rows.wrist.copy()
            w[:, 2] += 1e-6
            s_theta = wrap_residual(self.predict(model, w)[0] - base) / 1e-6
        return _kept(self._sensitivities, key, lambda: (S, s_theta))


def wrap_residual(r: np.ndarray) -> np.ndarray:
    """Pose differences (N, 3 or 4) with the angle columns (2 and 3) wrapped to [-pi, pi)."""
    r = np.array(r, dtype=float)
    r[:, 2:] = (r[:, 2:] + math.pi) % (2 * math.pi) - math.pi
    return r
