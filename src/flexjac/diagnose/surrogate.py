"""A cheap stand-in for the elastica while the search screens candidates.

Once ``large_deflection`` is in the model every candidate of a step, and every swap trial,
is an elastica fit (a Newton solve per row for each prediction, tens of predictions per fit),
and fitting every candidate exactly would spend most of a session's time on candidates that
are not named (docs/diagnose.md, "Speed"; docs/performance.md).  The elastica's departure
from the linear beam changes little when one more small effect is added, so the screen holds
it fixed at the current fit:

    pred_large(model) ~ pred_linear(model without large_deflection) + D_c,
    D_c = pred_large(current_c) - pred_linear(current_c without large_deflection),

current_c the current model (with large_deflection, or with it added: one elastica solve)
with the wrist pinned (c = pinned) or clamped (c = clamped), its coordinates held.  The
compiled linear predictions cost a small fraction of an elastica solve.  The screen only ranks: of the
large-deflection candidates it scores, the first :data:`SCREEN` whose screened evidence
reaches :data:`EXACT_FROM` of the step's threshold (those a step may name) are fitted and
scored again with the elastica itself, so what a step names, and the evidence it reports
for it, come from the exact model (flexjac.diagnose.search).  The bootstrap linearizes
every candidate about the current fit either way; the screen's linearization of a
large-deflection candidate has its exact offset (the departure at the current
coordinates) and the linear beam's Jacobians.
"""

from __future__ import annotations

import numpy as np

from .candidates import Candidate, Evaluator, wrap_residual
from .fit import Fitted

#: how many candidates of a screened step (or swap trials of a screened pass) are refitted
#: with the elastica: the decision takes the best eligible one, the second guards a near tie
SCREEN = 2
#: a screened candidate is refitted exactly when its screened adjusted evidence exceeds this
#: share of the threshold: far below it, it would not be named either way
EXACT_FROM = 0.5


def linear_part(model: Candidate) -> Candidate:
    """``model`` without large_deflection (its coordinates kept)."""
    return Candidate(tuple(e for e in model.effects if e != "large_deflection"), dict(model.coords))


class Corrected(Evaluator):
    """An :class:`Evaluator` whose large-deflection predictions are the linear beam's plus the
    elastica's departure at ``reference`` (the current fitted model, with or without
    large_deflection), held fixed; models without large_deflection are predicted exactly."""

    def __init__(self, ev: Evaluator, reference: Fitted):
        self.rows, self.backend, self._warm = ev.rows, ev.backend, ev._warm
        self._sensitivities: dict = {}  # its own: a screened model's differ from the exact ones
        self._recorded = ev._recorded
        self._exact, self._reference = ev, reference
        self._departure: dict[bool, tuple[np.ndarray, np.ndarray]] = {}

    def departure(self, clamped: bool) -> tuple[np.ndarray, np.ndarray]:
        """(D_c (N, 4), valid (N,)) for a pinned (False) or clamped (True) wrist: at most one
        elastica solve each (none for the reference's own wrist if it has large_deflection)."""
        if clamped not in self._departure:
            ref = self._reference
            linear = linear_part(ref.model)
            if linear.clamped != clamped:
                linear = Candidate(tuple(e for e in linear.effects if e != "wrist_clamp")
                                   if not clamped else linear.effects + ("wrist_clamp",),
                                   dict(linear.coords))
            large = Candidate(linear.effects + ("large_deflection",), dict(linear.coords))
            same = ref.model.clamped == clamped
            if same and ref.model.large:
                p_large, v_large = ref.prediction, ref.valid
            else:
                p_large, v_large = self._exact.predict(large)
            if same and not ref.model.large:
                p_lin, v_lin = ref.prediction, ref.valid
            else:
                p_lin, v_lin = self._exact.predict(linear)
            self._departure[clamped] = (wrap_residual(p_large - p_lin), v_large & v_lin)
        return self._departure[clamped]

    def solves_elastica(self, model: Candidate) -> bool:
        return False  # the departure is held: the compiled linear beam's precision

    def predict(self, model: Candidate, wrist: np.ndarray | None = None):
        if not model.large:
            return self._exact.predict(model, wrist)
        d, valid = self.departure(model.clamped)
        pred, valid_lin = self._exact.predict(linear_part(model), wrist)
        pred = pred + d
        if model.clamped:  # a clamped model reproduces the recorded (or perturbed) wrist angle
            pred[:, 3] = (self.rows.wrist if wrist is None else wrist)[:, 2]
        return pred, valid & valid_lin
