"""The stepwise search: add the best effect if its evidence clears the threshold, then
check that each earlier choice still holds.

Forward step (:func:`forward_step`): every effect not yet in the model is fitted
(its parameter jointly with those already in) and scored by its held-out evidence
against the current model, its held-out tip error and its misfit factor under the
step's common weight (flexjac.diagnose.select); the bootstrap gives the threshold and
the current model's null held-out chi-square (flexjac.diagnose.verdict).

Large-deflection candidates and swap trials are first fitted with the elastica's departure
held at the current fit (flexjac.diagnose.surrogate); only those that may be named are
fitted again with the elastica.

Swap pass (:func:`swap_pass`): an effect named early was chosen while a later one
was still missing, and may have stood in for it (a clamped wrist loaded into the
large-deflection range first looks like a stiffer shaft: the linear clamped beam
cannot follow the elastica, kappa can, partly).  Once a further effect is named,
each earlier one is replaced in turn by every effect not in the model; a
replacement is kept if it lowers the penalized held-out negative log-likelihood
NLL_test + (p/2) ln n_train and does not raise the held-out tip error under the
common weight.  It keeps its predecessor's place in the order.
"""

from __future__ import annotations

import numpy as np

from .candidates import BOUNDS, CANDIDATES, PARAMETRIC, UNITS, Candidate, Evaluator
from .fit import Fitted, evaluate, fit_candidate
from .noise import Noise, Scoring, joint_covariance, scoring, tip_covariance, whitening
from .select import (
    DEFAULT_ALPHA,
    Structure,
    adjusted_evidence,
    calibrated_threshold,
    held_out_nll,
    misfit_factor,
    null_evidence,
    penalty,
)
from .surrogate import EXACT_FROM, SCREEN, Corrected

#: effects whose fit coordinate is bounded below by its neutral value 0 (1/k >= 0), for the
#: bootstrap's constrained refit
BOUNDED_BELOW = tuple(n for n, (lo, _) in BOUNDS.items() if lo == 0.0)


def rms(residual: np.ndarray, idx: np.ndarray) -> dict:
    """Held-out RMS of tip position (m, Euclidean) and tip angle (rad) over rows ``idx``."""
    r = residual[idx]
    return {"tip_position_rms_m": float(np.sqrt(np.mean(r[:, 0] ** 2 + r[:, 1] ** 2))),
            "tip_angle_rms_rad": float(np.sqrt(np.mean(r[:, 2] ** 2)))}


def model_scoring(ev: Evaluator, model: Candidate, noise: Noise,
                  prediction: np.ndarray | None = None) -> Scoring:
    """The scoring likelihood of ``model`` (its own sensitivities)."""
    return scoring(*ev.sensitivity(model, base=prediction), noise)


def model_tip_covariance(ev: Evaluator, model: Candidate, noise: Noise,
                         prediction: np.ndarray | None = None) -> np.ndarray:
    """(N, 3, 3) covariance of ``model``'s plain tip residual (the noise floor's)."""
    return tip_covariance(*ev.sensitivity(model, base=prediction), noise)


def common_weight(ev: Evaluator, current: Fitted, noise: Noise,
                  wrist_angle: bool = False) -> np.ndarray:
    """Whitening W0 (N, 3, 3) of the current model's plain tip covariance (the floor's), or
    (N, 4, 4) of its joint (tip pose, wrist angle) covariance with ``wrist_angle``: the one
    noise model every candidate of a step is compared under (flexjac.diagnose.select)."""
    S, s = ev.sensitivity(current.model, base=current.prediction)
    C = joint_covariance(S, s, noise)
    return whitening(C if wrist_angle else C[:, :3, :3])[0]


def both_predict_wrist_angle(a: Candidate, b: Candidate) -> bool:
    """A pinned wrist predicts the recorded wrist angle, a clamped one holds it: two pinned
    models are compared on the tip pose and the wrist angle, any other pair on the tip pose
    alone (a clamped model's zero wrist residual is no better fit)."""
    return not (a.clamped or b.clamped)


def tip_chi2(W0: np.ndarray, residual: np.ndarray, idx: np.ndarray) -> float:
    """sum over rows ``idx`` of |W0_i r_i|^2: the plain error of the recorded quantities W0
    covers (tip pose (3), or tip pose and wrist angle (4)) under the common weight."""
    k = W0.shape[-1]
    z = np.einsum("nij,nj->ni", W0[idx], residual[idx, :k])
    return float(np.sum(z * z))


def forward_step(ev: Evaluator, current: Fitted, noise: Noise, train, test, draws: int,
                 rng: np.random.Generator, progress, label: str, alpha: float = DEFAULT_ALPHA,
                 ) -> tuple[list[dict], np.ndarray, np.ndarray]:
    """Fit and score every candidate against ``current``: (scores, null evidence (draws, n),
    null held-out chi-square of ``current`` (draws,)).  Large-deflection candidates are
    screened with the elastica's departure held fixed (flexjac.diagnose.surrogate); those
    that may be named (the first SCREEN, with screened evidence above EXACT_FROM times the
    threshold at level ``alpha``) are scored again exactly; the others keep "screened"."""
    S, s = ev.sensitivity(current.model, base=current.prediction)
    Sigma = joint_covariance(S, s, noise)
    score_m = scoring(S, s, noise)
    A_m = score_m.map_from()
    nll_m = held_out_nll(score_m.effective(current.residual), score_m, test)
    # the common weight: the tip pose, and the wrist angle where both models predict it
    W0 = {False: whitening(Sigma[:, :3, :3])[0]}
    if not current.model.clamped:
        W0[True] = whitening(Sigma)[0]
    common_m = {k: tip_chi2(W, current.residual, test) for k, W in W0.items()}
    base = Structure("current", A_m, np.zeros((len(S), 3)),
                     score_m.effective(ev.jacobian(current.model, base=current.prediction)), score_m, 0)
    ctx = (current, noise, train, test, score_m, A_m, nll_m, W0, common_m)
    remaining = [c for c in CANDIDATES if c not in current.model.effects]
    screen = Corrected(ev, current)
    results = []
    for i, name in enumerate(remaining):
        progress(f"{label}: fitting candidate {i + 1}/{len(remaining)}: {name}")
        results.append(_score_candidate(screen, name, ctx))
        results[-1][1]["screened"] = results[-1][1]["_fitted"].model.large
    progress(f"{label}: bootstrap threshold ({draws} null draws, {len(results)} candidates)")
    null, chi2 = null_evidence(base, Sigma, [r[0] for r in results], train, test, draws, rng)
    refit_from = EXACT_FROM * calibrated_threshold(null, alpha)

    def needs_refit(k: int) -> bool:  # screened, and its evidence near enough to be named
        return results[k][1]["screened"] and results[k][1]["adjusted_evidence"] > refit_from

    order = sorted(range(len(results)), key=lambda k: (not results[k][1]["lowers_tip_error"],
                                                       -results[k][1]["adjusted_evidence"]))
    exact = [k for k in order[:SCREEN] if needs_refit(k)]
    while exact:
        for k in exact:
            progress(f"{label}: refitting {remaining[k]} with the elastica")
            results[k] = (results[k][0],
                          _score_candidate(ev, remaining[k], ctx, results[k][1]["_fitted"].model)[1])
        # the decision's candidate must be an exact one (the refit may reorder them)
        eligible = [k for k in range(len(results)) if results[k][1]["lowers_tip_error"]]
        best = max(eligible or range(len(results)), key=lambda k: results[k][1]["adjusted_evidence"])
        exact = [best] if needs_refit(best) else []
    return [r[1] for r in results], null, chi2


def _score_candidate(ev: Evaluator, name: str, ctx, start: Candidate | None = None,
                     ) -> tuple[Structure, dict]:
    """(the candidate ``name`` linearized for the bootstrap, its score) against the current
    model; ``ctx`` the step's (current, noise, train, test, its scoring, map, held-out NLL,
    common weights, common held-out errors); ``start``: where its fit starts (the screen's
    fit of it), else the current coordinates and the new effect neutral."""
    current, noise, train, test, score_m, A_m, nll_m, W0, common_m = ctx
    cand = current.model.with_effect(name)
    n = len(current.prediction)
    if name in PARAMETRIC:  # at its neutral value the candidate is the current model
        score_j, A_j, delta = score_m, A_m, np.zeros((n, 3))
        G = ev.jacobian(cand, base=current.prediction)
    else:
        pred = ev.predict(cand)[0]
        S_j, s_j = ev.sensitivity(cand, base=pred)
        score_j = scoring(S_j, s_j, noise)
        G = ev.jacobian(cand, base=pred)
        if name == "wrist_clamp":  # pinned -> clamped: r_clamp = r_tip - s r_w - delta0
            held = ev.rows.wrist.copy()
            held[:, 2] = current.prediction[:, 3]  # clamped at the pinned model's wrist angle
            delta = (ev.predict(cand, held)[0] - current.prediction)[:, :3]
            A_j = score_j.map_from()
            A_j[:, :, 3] = -s_j[:, :3]
        else:  # same wrist: r_eff = (r_tip - d_tip) - k (r_w - d_w)
            d4 = current.prediction - pred
            delta = -score_j.effective(d4)
            A_j = score_j.map_from() if not current.model.clamped else A_m
    bounded = cand.parametric.index(name) if name in BOUNDED_BELOW else None
    new = int(name in PARAMETRIC)
    structure = Structure(name, A_j, delta, score_j.effective(G), score_j, new, bounded)
    fitted = fit_candidate(ev, cand if start is None else start, train, score_j)
    gain = nll_m - held_out_nll(score_j.effective(fitted.residual), score_j, test)
    pen = penalty(new, len(train))
    z = np.einsum("nij,nj->ni", score_j.W[train], score_j.effective(fitted.residual)[train])
    phi = misfit_factor(float(np.sum(z * z)), 3 * len(train) - len(cand.parametric))
    both = both_predict_wrist_angle(current.model, cand)
    tip_gain = 0.5 * (common_m[both] - tip_chi2(W0[both], fitted.residual, test))
    value = (fitted.model.value(name, ev.rows.load_scale, ev.rows.length, ev.rows.sample_interval)
             if name in PARAMETRIC else None)
    return structure, {"name": name, "value": value, "unit": UNITS.get(name), "gain": gain,
                       "penalty": pen, "evidence": gain - pen, "misfit_factor": phi,
                       "adjusted_evidence": adjusted_evidence(gain, phi, pen, tip_gain),
                       "tip_error_gain": tip_gain, "lowers_tip_error": bool(tip_gain > 0),
                       **rms(fitted.residual, test), "invalid_rows": int((~fitted.valid).sum()),
                       "screened": False, "_fitted": fitted}


def base_structure(ev: Evaluator, current: Fitted, noise: Noise) -> tuple[Structure, np.ndarray]:
    """(the current model linearized about its fit, its joint covariance Sigma (N, 4, 4)):
    for a bootstrap of the model alone (flexjac.diagnose.verdict)."""
    S, s = ev.sensitivity(current.model, base=current.prediction)
    score = scoring(S, s, noise)
    G = score.effective(ev.jacobian(current.model, base=current.prediction))
    return Structure("current", score.map_from(), np.zeros((len(S), 3)), G, score, 0), \
        joint_covariance(S, s, noise)


def penalized_nll(ev: Evaluator, fitted: Fitted, noise: Noise, train, test) -> float:
    """NLL_test + (p / 2) ln n_train of a fitted model (its scoring likelihood), nats."""
    score = model_scoring(ev, fitted.model, noise, fitted.prediction)
    return (held_out_nll(score.effective(fitted.residual), score, test)
            + penalty(len(fitted.model.parametric), len(train)))


def fit_effects(ev: Evaluator, effects, noise: Noise, train, start: dict | None = None) -> Fitted:
    """The model with ``effects`` (in order) fitted on ``train`` from ``start`` coordinates
    (neutral where absent); its scoring likelihood held at the start point."""
    model = Candidate()
    for e in effects:
        model = model.with_effect(e)
    coords = {k: v for k, v in (start or {}).items() if k in model.coords}
    model = Candidate(model.effects, {**model.coords, **coords})
    return fit_candidate(ev, model, train, model_scoring(ev, model, noise))


def swap_pass(ev: Evaluator, current: Fitted, noise: Noise, train, test, progress,
              label: str) -> tuple[Fitted, dict | None]:
    """Try replacing each effect but the last named by each effect not in the model; returns
    (the best model, {"replaced", "by", "gain_nats"} or None if no replacement helps).  A
    replacement must lower the penalized held-out NLL and must not raise the held-out tip
    error under the common weight (a model cannot come in by claiming more noise)."""
    effects = current.model.effects
    if len(effects) < 2:
        return current, None
    best, best_score = current, penalized_nll(ev, current, noise, train, test)
    W0 = {False: common_weight(ev, current, noise)}
    if not current.model.clamped:
        W0[True] = common_weight(ev, current, noise, wrist_angle=True)
    tip_error = {k: tip_chi2(W, current.residual, test) for k, W in W0.items()}
    start_score, info = best_score, None
    outside = [c for c in CANDIDATES if c not in effects]
    trials = [(i, c) for i in range(len(effects) - 1) for c in outside]
    # trials with large_deflection are screened with its departure held fixed
    # (flexjac.diagnose.surrogate), the SCREEN best that pass checked with the elastica
    screen = Corrected(ev, current)
    passed = []
    for k, (i, c) in enumerate(trials):
        progress(f"{label}: swap check {k + 1}/{len(trials)}: {effects[i]} -> {c}")
        swapped = effects[:i] + (c,) + effects[i + 1:]
        fitted = fit_effects(screen, swapped, noise, train, current.model.coords)
        score = penalized_nll(screen, fitted, noise, train, test)
        both = both_predict_wrist_angle(current.model, fitted.model)
        if score < best_score and tip_chi2(W0[both], fitted.residual, test) <= tip_error[both]:
            passed.append((score, i, c, fitted))
    passed.sort(key=lambda t: t[0])
    for score, i, c, fitted in passed[:SCREEN]:
        if fitted.model.large:
            progress(f"{label}: swap {effects[i]} -> {c}: refitting with the elastica")
            fitted = fit_effects(ev, fitted.model.effects, noise, train, fitted.model.coords)
            score = penalized_nll(ev, fitted, noise, train, test)
            both = both_predict_wrist_angle(current.model, fitted.model)
            if not (score < best_score and tip_chi2(W0[both], fitted.residual, test)
                    <= tip_error[both]):
                continue
        best, best_score = fitted, score
        info = {"replaced": effects[i], "by": c}
        break
    if info is not None:
        info["gain_nats"] = start_score - best_score
        progress(f"{label}: {info['replaced']} replaced by {info['by']} "
                 f"(penalized held-out NLL lower by {info['gain_nats']:.1f} nats)")
    return best, info


def fit_path(ev: Evaluator, final: Fitted, noise: Noise, train,
             known: dict | None = None) -> list[Fitted]:
    """[paper model, + first effect, ..., final]: each prefix of the final order refitted,
    or taken from ``known`` ({effects: Fitted}, the models the search named: a prefix of a
    large-deflection model is an elastica fit)."""
    path = [evaluate(ev, Candidate())]
    effects = final.model.effects
    known = known or {}
    for k in range(1, len(effects)):
        path.append(known.get(effects[:k])
                    or fit_effects(ev, effects[:k], noise, train, final.model.coords))
    if effects:
        path.append(final)
    return path
