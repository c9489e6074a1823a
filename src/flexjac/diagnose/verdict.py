"""The verdict on the whole fit: do the named effects, fitted, leave only sensor noise?

The search (flexjac.diagnose.search) compares candidates with each other and with the
current model; none of that says whether the final model fits.  The verdict does: a
goodness-of-fit test of the final model's held-out residuals against the noise carried
through it (flexjac.diagnose.noise), calibrated like the naming threshold.

Statistic: the held-out chi-square of the final model under its scoring likelihood,

    T = sum_{i in test} r_i^T C_i^-1 r_i      (r_i its effective tip residual, 3 per row),

whose null distribution (the final model right, sensor noise only) comes from the same
parametric bootstrap as the threshold (flexjac.diagnose.select.null_evidence): draws of
the residual from N(0, Sigma_i) on the same rows, the model refitted on the training rows
(so T's null carries the parameter-estimation error), T on the held-out rows.  The test
has a relevance margin m = 0.1: p = (1 + #{(1 + m) T_null >= T}) / (1 + draws), the
p-value of "the residual variance exceeds the propagated noise by more than 10 %";
``unexplained`` when p < alpha (the run's alpha, 0.01 by default), ``explained`` otherwise.
Without the margin, null sessions came out unexplained in 4 of 40 (their held-out
chi2 / dof 1.17-1.27 against a 99 % null quantile of 1.18: the first-order noise model,
the noise estimate and the elastica's residual departure each add a few %); with it, on
data the final model describes, ``unexplained`` appears with probability below alpha.

Stand-ins (flexjac.diagnose.diagnose): when the verdict is unexplained, the named effects
are kept only if they remove at least MIN_SHARE of the paper model's excess over the noise
(:func:`share_of_excess`) and leave at most MAX_LEFT of the noise variance as excess
(``excess_left`` = T / mean(T_null) - 1); else they are reported as ``partial``.

With the noise estimated from the same residuals (no sidecar noise) the statistic cannot
see an excess spread evenly over the rows (the estimate absorbs it); the report says so.

Beside it: per quantity (tip position, tip angle) the held-out RMS, its floor, their
ratio and the excess sqrt(max(RMS^2 - floor^2, 0)) that noise does not explain, and what
the remaining residual follows most (flexjac.diagnose.residuals).
"""

from __future__ import annotations

import math

import numpy as np

from .candidates import Evaluator
from .fit import Fitted
from .noise import Noise
from .search import base_structure, both_predict_wrist_angle, common_weight, model_scoring, tip_chi2
from .select import null_evidence

#: the share of the paper model's held-out excess over the noise the named effects must remove
#: when the verdict is unexplained; below it they may stand in for what the catalogue lacks
MIN_SHARE = 0.5
#: the excess the named effects may leave, as a share of the noise variance (T over its null
#: mean, less 1), when the verdict is unexplained: beyond it their fit is still grossly off,
#: and what they fitted is what the catalogue lacks (an out-of-catalogue lateral load left
#: 60-130 % after distributed_load + stream_lag, which removed 70-90 % of the paper's excess)
MAX_LEFT = 0.25
#: the relevance margin m: unexplained needs T beyond (1 + m) times its null, an excess of
#: the residual variance over the propagated noise of more than 10 % (~5 % in RMS); below,
#: the noise model's own approximations (first-order propagation, the noise estimate, the
#: elastica's departure) are as large (measured: docs/diagnose.md)
MARGIN = 0.1
QUANTITIES = {"tip_position_rms_m": ("position", "m"), "tip_angle_rms_rad": ("angle", "rad")}


def held_out_chi2(ev: Evaluator, fitted: Fitted, noise: Noise, test: np.ndarray) -> float:
    """T: sum over ``test`` of r^T C^-1 r of ``fitted``'s effective residual (its scoring)."""
    score = model_scoring(ev, fitted.model, noise, fitted.prediction)
    z = np.einsum("nij,nj->ni", score.W[test], score.effective(fitted.residual)[test])
    return float(np.sum(z * z))


def share_of_excess(ev: Evaluator, paper: Fitted, final: Fitted, noise: Noise,
                    test: np.ndarray) -> float:
    """1 - excess(final) / excess(paper): the part of the paper model's held-out excess over
    the noise that ``final`` removes; excess = chi2 - k n_test of the plain residual of what
    both predict (tip pose, k = 3; with the wrist angle when neither wrist is clamped, k = 4)
    under the paper model's covariance of it (one weight for both)."""
    both = both_predict_wrist_angle(paper.model, final.model)
    W0 = common_weight(ev, paper, noise, wrist_angle=both)
    dof = (4 if both else 3) * len(test)
    before = tip_chi2(W0, paper.residual, test) - dof
    if before <= 0:
        return 1.0
    return 1.0 - max(tip_chi2(W0, final.residual, test) - dof, 0.0) / before


def null_chi2(ev: Evaluator, fitted: Fitted, noise: Noise, train: np.ndarray, test: np.ndarray,
              draws: int, rng: np.random.Generator) -> np.ndarray:
    """(draws,) null held-out chi-square of ``fitted`` refitted on bootstrap data."""
    base, Sigma = base_structure(ev, fitted, noise)
    return null_evidence(base, Sigma, [], train, test, draws, rng)[1]


def judge(chi2: float, null: np.ndarray, n_test: int, alpha: float, after: dict, floor: dict,
          follows: dict, noise_estimated: bool, margin: float = MARGIN) -> dict:
    """The verdict as the JSON report's ``verdict`` (keys in docs/diagnose.md).

    chi2: T; null: its bootstrap null (draws,); after, floor: held-out RMS and its noise
    floor ({tip_position_rms_m, tip_angle_rms_rad}); follows: residual_correlations.after's
    ``follows``; margin: the relevance margin m (null scaled by 1 + m)."""
    null = (1.0 + margin) * np.asarray(null)
    p = float((1 + np.sum(null >= chi2)) / (1 + len(null)))
    verdict = "unexplained" if p < alpha else "explained"
    excess = {}
    for key, (quantity, unit) in QUANTITIES.items():
        rms, fl = after[key], floor[key]
        excess[quantity] = {"rms": rms, "floor": fl, "ratio": rms / fl if fl > 0 else math.inf,
                            "excess": math.sqrt(max(rms * rms - fl * fl, 0.0)), "unit": unit}
    dof = 3 * n_test
    null_mean = float(np.mean(null) / (1.0 + margin))
    return {"verdict": verdict, "p_value": p, "alpha": alpha, "chi2": chi2, "dof": dof,
            "excess_left": chi2 / null_mean - 1.0 if null_mean > 0 else math.inf,
            "chi2_per_dof": chi2 / dof, "margin": margin,
            "null_mean": null_mean,
            "threshold": float(np.quantile(null, 1.0 - alpha)), "draws": int(len(null)),
            "excess": excess, "follows": follows,
            "noise_estimated": noise_estimated,
            "note": ("noise estimated from the same residuals: an excess spread evenly over "
                     "the rows is absorbed by the estimate" if noise_estimated else None)}


def sentence(v: dict) -> str:
    """One line for the printed report."""
    pos, ang = v["excess"]["position"], v["excess"]["angle"]
    f = v["follows"] or {}
    follows = (f" the remaining residual follows {f['variable']} most ({f['quantity']}, "
               f"Spearman {f['rho']:+.2f})" if f.get("variable") else "")
    head = ("explained: the fitted model (paper + named effects) leaves what sensor noise explains"
            if v["verdict"] == "explained" else
            "NOISE HEAVIER-TAILED THAN DECLARED: the fitted model (paper + named effects) leaves "
            "more than the declared Gaussian noise explains, in a few rows far out, the bulk as "
            "declared" if v["verdict"] == "heavy_tailed" else
            "UNEXPLAINED: the fitted model (paper + named effects) leaves more than sensor noise "
            "explains")
    return (f"verdict: {head} (held-out chi2 {v['chi2']:.0f} / {v['dof']} dof, x{v['chi2_per_dof']:.2f}; "
            f"p = {v['p_value']:.2g} with a {v['margin']:.0%} margin, alpha = {v['alpha']}); "
            f"RMS / floor: position x{pos['ratio']:.2f} (excess {pos['excess'] * 1e3:.3g} mm), "
            f"angle x{ang['ratio']:.2f} (excess {ang['excess'] * 1e3:.3g} mrad)"
            + (";" + follows if follows else "")
            + (f" [{v['note']}]" if v.get("note") else "") + "."
            + (f"\npartial, not named: {', '.join(v['partial']['effects'])} remove "
               f"{v['partial']['share_of_excess']:.0%} of the paper model's excess over the noise "
               f"and leave {v['partial']['excess_left']:.0%} of the noise variance as excess "
               f"(named only with >= {MIN_SHARE:.0%} removed and <= {MAX_LEFT:.0%} left): they "
               "may stand in for what the catalogue lacks; the model written is the paper's."
               if v.get("partial") else ""))
