"""Fit a candidate's parameters on the training rows: weighted least squares.

The scoring likelihood (flexjac.diagnose.noise.Scoring: the effective residual
r_tip - k r_w and its covariance C_i) is held at the start point, so the training
negative log-likelihood is sum_i |W_i r_eff,i(u)|^2 / 2 with W_i = chol(C_i)^-1,
a nonlinear least-squares problem in the fit coordinates u
(flexjac.diagnose.candidates) of every parametric effect of the candidate: the
new effect's parameter and, jointly, those already in the model (an effect
named first was fitted while the second was still missing).  Solved by
scipy's trust-region reflective method (bounds: kappa in [e^-3, e^3], 1/k >= 0)
with a forward-difference Jacobian of the generated (or elastica) predictions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from .candidates import BOUNDS, Candidate, Evaluator
from .noise import Scoring

#: ftol of a fit whose predictions come from the elastica's Newton solve (scaled residual
#: 1e-12): its numerical noise moves the training cost by ~1e-11 of itself (measured, 400
#: rows: 1211.36698474 +- 1e-8 over the last 13 of 21 evaluations), so a relative ftol of
#: 1e-12 only chases that noise; the compiled linear models keep 1e-12
ELASTICA_FTOL = 1e-10


@dataclass(frozen=True)
class Fitted:
    """A candidate with fitted coordinates and its prediction on all rows.

    prediction, residual (N, 4): tip pose and wrist angle (flexjac.diagnose.candidates), the
    residual recorded - predicted; valid (N,): rows with an equilibrium.
    """

    model: Candidate
    prediction: np.ndarray
    residual: np.ndarray
    valid: np.ndarray


def evaluate(ev: Evaluator, model: Candidate) -> Fitted:
    pred, valid = ev.predict(model)
    return Fitted(model, pred, ev.residual_of(pred), valid)


def fit_candidate(ev: Evaluator, model: Candidate, train: np.ndarray, score: Scoring) -> Fitted:
    """Minimise sum over ``train`` of |W_i r_eff,i|^2 over ``model``'s fit coordinates, from
    their present values, ``score`` the scoring likelihood (only ``train`` rows used)."""
    names = model.parametric
    if not names:
        return evaluate(ev, model)
    Wt, kt = score.W[train], score.k[train]
    cache: dict = {}

    def prediction(u):
        key = tuple(np.round(u, 15))
        if cache.get("key") != key:
            cache["key"], cache["pred"] = key, ev.predict(model.with_coords(u))[0]
        return cache["pred"]

    def fun(u):
        r = ev.residual_of(prediction(u))[train]
        return np.einsum("nij,nj->ni", Wt, r[:, :3] - kt * r[:, 3:4]).ravel()

    def jac(u):
        G = ev.jacobian(model.with_coords(u), base=prediction(u))[train]
        G = G[:, :3] - kt[:, :, None] * G[:, 3:4]
        return -np.einsum("nij,njp->nip", Wt, G).reshape(-1, len(names))

    lo = np.array([BOUNDS[n][0] for n in names])
    hi = np.array([BOUNDS[n][1] for n in names])
    u0 = np.clip([model.coords[n] for n in names], lo, hi)
    ftol = ELASTICA_FTOL if ev.solves_elastica(model) else 1e-12
    sol = least_squares(fun, u0, jac=jac, bounds=(lo, hi), method="trf", x_scale="jac",
                        xtol=1e-12, ftol=ftol, gtol=1e-12, max_nfev=60)
    return evaluate(ev, model.with_coords(sol.x))
