"""Evidence for a candidate effect, and the threshold that evidence must clear.

Evidence of candidate j against the current model m (both fitted on the
training rows) is its held-out log-likelihood gain less a penalty per added
parameter:

    E_j = NLL_test(m) - NLL_test(j) - (p_j / 2) ln n_train,
    NLL_test(x) = sum_{i in test} (r_i^T C_i^-1 r_i + ln det C_i) / 2,

with each model's own scoring likelihood (flexjac.diagnose.noise: r the tip
residual, conditioned on the wrist-angle residual for a pinned wrist; C_i from
the sensor noise carried through that model's sensitivities).  Held-out scoring
already charges a parameter for overfitting the training rows; the BIC-like
penalty (p_j = 1 for q, beta, kappa, k; 0 for wrist_clamp and large_deflection)
is a margin that prefers an effect without a free parameter when both explain
the data equally.

The threshold is calibrated, not picked: a parametric bootstrap under the
current model.  Draw null residuals (tip pose, wrist angle) ~ N(0, Sigma_i) on
the same rows, linearize every candidate about the current fit (its effective
residual = A_i r_i - delta_i - G_i du: G_i the Jacobian in all its fit
coordinates, delta_i the shift of a parameterless effect, A_i how its residual
reads the current one), refit by weighted least squares on the training rows
(keeping 1/k >= 0), score as above, and take the largest E_j over the
candidates per draw.  The threshold is the (1 - alpha) quantile of that
maximum, and at least 0 (an effect that does not improve the penalized
held-out likelihood is never named): on data with no missing effect some
effect is named with probability at most alpha.  Everything is matrix algebra
on whitened residuals; the draws are processed in blocks.

The decision: E_j is the right score when one of the models is right.
When none is, the one that claims more noise wins (a clamped wrist's covariance is
larger than a pinned model's conditional one), and under a gross misfit every
likelihood difference is inflated.  So a candidate is named only if (1) it lowers the
held-out plain tip-pose error under one weight common to all candidates of the step
(the current model's plain tip covariance, flexjac.diagnose.search.tip_chi2), and (2)
its adjusted evidence E'_j = g_j / phi_j - penalty clears the threshold, g_j = gain_j, or
its gain under the common weight when that is below COMMON_SHARE of gain_j (a candidate
gaining by its covariance is credited with what it fits), phi_j =
max(1, chi2_train / dof) of its own training residual under its own scoring likelihood
(:func:`misfit_factor`: 1 when it fits to the noise; under the common weight instead, a
true clamped wrist, whose noise through theta_w that weight does not carry, lost to
stiffness_scale in 1 of 10 sessions).  E'_j <= E_j and (1) only removes
candidates, so the threshold calibrated on E keeps the false-naming rate at most alpha.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .noise import Scoring

DEFAULT_ALPHA = 0.01
DEFAULT_DRAWS = 2000
_BLOCK = 250


@dataclass(frozen=True)
class Structure:
    """A model linearized about the current fit, for the bootstrap (N rows).

    A (N, 3, 4): its effective residual (flexjac.diagnose.noise.Scoring) as a linear map of
    the current model's residual (tip pose, wrist angle); delta (N, 3): minus its offset
    (effective residual = A r - delta - G du); G (N, 3, p): d effective prediction / d fit
    coordinates (all of its parametric effects); score: its scoring likelihood;
    new_parameters: parameters it adds; bounded: column of G whose coordinate must stay
    >= its present value 0 (1/k), or None.
    """

    name: str
    A: np.ndarray
    delta: np.ndarray
    G: np.ndarray
    score: Scoring
    new_parameters: int
    bounded: int | None = None


def penalty(new_parameters: int, n_train: int) -> float:
    """(p / 2) ln n_train, nats."""
    return 0.5 * new_parameters * math.log(max(n_train, 2))


def misfit_factor(chi2_train: float, dof: int) -> float:
    """phi = max(1, chi2 / dof): how much more than the sensor noise a candidate leaves on its
    training rows under its own scoring likelihood (1 when it fits; QAIC's c-hat)."""
    return max(1.0, chi2_train / max(dof, 1))


#: a candidate is credited with its own held-out gain when at least this share of it shows
#: under the step's common weight, else only with what shows (the common-weight gain)
COMMON_SHARE = 0.5


def adjusted_evidence(gain: float, phi: float, pen: float, common_gain: float | None = None) -> float:
    """g / phi - penalty, nats: the held-out gain g counted in units of what the candidate
    still leaves unexplained (quasi-likelihood, as QAIC), less the parameter penalty.  With
    ``common_gain`` D (the fall of the held-out tip error under the step's common weight,
    halved: nats on the same scale): g = gain when D >= COMMON_SHARE gain (the gain is a
    better fit), else g = min(gain, D) (it is mostly the candidate's covariance: a stand-in
    clamp on an out-of-catalogue lateral load gained +1174 nats own, +4 under the common
    weight; a true clamp +1106 own, +695 common, whose theta_w noise the pinned common
    weight lacks).  A loss (g < 0) is not shrunk, so that the adjusted evidence never exceeds
    the evidence."""
    g = gain
    if common_gain is not None and common_gain < COMMON_SHARE * gain:
        g = min(gain, common_gain)
    return min(g, g / phi) - pen


def held_out_nll(effective: np.ndarray, score: Scoring, test: np.ndarray) -> float:
    """sum over ``test`` of (r^T C^-1 r + ln det C) / 2 of effective residuals (N, 3), nats."""
    z = np.einsum("nij,nj->ni", score.W[test], effective[test])
    return 0.5 * float(np.sum(z * z) + np.sum(score.logdet[test]))


def _flat(H: np.ndarray) -> np.ndarray:
    """(n, 3, p) -> (3 n, p), row-major like the residuals' ravel."""
    return H.reshape(H.shape[0] * 3, H.shape[2])


def _solver(H_train: np.ndarray) -> np.ndarray:
    """(p, m): it @ u_train are the least-squares coefficients of design H_train (m, p)."""
    if H_train.shape[1] == 0:
        return np.zeros((0, H_train.shape[0]))
    return np.linalg.pinv(H_train, rcond=1e-10)


def _apply(P: np.ndarray, u: np.ndarray) -> np.ndarray:
    """P @ u for a short-wide P (p, m) and u (m, b), by einsum's own loop: for this shape
    multithreaded OpenBLAS spends far more CPU spinning its threads than one thread takes for
    the product, and more wall time when the cores are busy (docs/performance.md)."""
    return np.einsum("pm,mb->pb", P, u)


def null_evidence(base: Structure, Sigma: np.ndarray, candidates: list[Structure], train: np.ndarray,
                  test: np.ndarray, draws: int, rng: np.random.Generator,
                  ) -> tuple[np.ndarray, np.ndarray]:
    """On null data drawn from the current model ``base`` (residuals (tip pose, wrist angle)
    ~ N(0, Sigma), (N, 4, 4)): the evidence E_j (draws, n_candidates) of each candidate, and
    the held-out chi-square of ``base`` itself refitted on the training rows (draws,): the sum
    over the test rows of r^T C^-1 r under its scoring likelihood (flexjac.diagnose.verdict's
    null distribution; it carries the parameter-estimation error)."""
    n_train = len(train)
    chol = np.linalg.cholesky(Sigma)
    # the draws run along the last axis: every product below is one matmul, rows x draws
    chol_tr, chol_te = chol[train], chol[test]

    def prepare(c: Structure):
        """(M on train, on test (rows, 3, 4) or None: the whitened residual's map of the draw
        xi; d (3 rows, 1): its offset; P^T (p, 3 n_train): the least-squares solver; H
        (3 n_test, p): the whitened design on the test rows)."""
        same = c.A is base.A and c.score is base.score  # the current model's likelihood
        M = None
        if not same:
            WA = np.einsum("nij,njk->nik", c.score.W, c.A)
            M = (WA[train] @ chol_tr, WA[test] @ chol_te)
        d = np.einsum("nij,nj->ni", c.score.W, c.delta)
        H = np.einsum("nij,njp->nip", c.score.W, c.G)
        H_tr = _flat(H[train])
        return (M, (d[train].reshape(-1, 1), d[test].reshape(-1, 1)), _solver(H_tr), H_tr,
                _flat(H[test]))

    _, _, Pm_tr, _, Hm_te = prepare(base)
    WAm = np.einsum("nij,njk->nik", base.score.W, base.A)
    Mm = (WAm[train] @ chol_tr, WAm[test] @ chol_te)
    prepared = []
    for c in candidates:
        M, d, P_tr, H_tr, H_te = prepare(c)
        reduced = None
        if c.bounded is not None:
            keep = [k for k in range(H_tr.shape[1]) if k != c.bounded]
            reduced = (_solver(H_tr[:, keep]), H_te[:, keep])
        const = 0.5 * float(np.sum(c.score.logdet[test]) - np.sum(base.score.logdet[test]))
        prepared.append((M, d, P_tr, H_te, reduced, const + penalty(c.new_parameters, n_train), c))
    out = np.empty((draws, len(candidates)))
    chi2 = np.empty(draws)

    def mapped(M, xi_tr, xi_te, b):
        """(3 n_train, b), (3 n_test, b): M applied to the draws (rows, 4, b)."""
        return (M[0] @ xi_tr).reshape(-1, b), (M[1] @ xi_te).reshape(-1, b)

    for start in range(0, draws, _BLOCK):
        b = min(_BLOCK, draws - start)
        xi = np.moveaxis(rng.standard_normal((b, Sigma.shape[0], 4)), 0, -1)  # (N, 4, b)
        xi_tr, xi_te = np.ascontiguousarray(xi[train]), np.ascontiguousarray(xi[test])
        um_tr, um_te = mapped(Mm, xi_tr, xi_te, b)
        r_m = um_te - Hm_te @ _apply(Pm_tr, um_tr)
        nll_m = 0.5 * np.sum(r_m * r_m, axis=0)
        chi2[start:start + b] = 2.0 * nll_m
        for j, (M, d, P_tr, H_te, reduced, offset, c) in enumerate(prepared):
            u_tr, u_te = (um_tr, um_te) if M is None else mapped(M, xi_tr, xi_te, b)
            u_tr, u_te = u_tr - d[0], u_te - d[1]
            coef = _apply(P_tr, u_tr)
            r_j = u_te - H_te @ coef
            if reduced is not None:
                hit = coef[c.bounded] < 0
                if hit.any():
                    R_tr, R_te = reduced
                    r_j[:, hit] = u_te[:, hit] - R_te @ _apply(R_tr, u_tr[:, hit])
            nll_j = 0.5 * np.sum(r_j * r_j, axis=0)
            out[start:start + b, j] = nll_m - nll_j - offset
    return out, chi2


def calibrated_threshold(null: np.ndarray, alpha: float) -> float:
    """(1 - alpha) quantile of the largest null evidence per draw, nats, and never below 0:
    a named effect must also improve the penalized held-out likelihood."""
    return max(0.0, float(np.quantile(null.max(axis=1), 1.0 - alpha)))
