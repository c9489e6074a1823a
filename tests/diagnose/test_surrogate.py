"""The search's screen of large-deflection candidates (flexjac.diagnose.surrogate; issue 11,
speed): the elastica's departure from the linear beam held at the current fit.

Promises checked, on a session loaded into the large-deflection range (the departure a few
noise sigmas, tests/support/diagnose_sessions.py):

- at the current model's own coordinates the screen predicts exactly what the elastica
  does (the departure is taken there), for the current model with large_deflection and for
  the current model plus large_deflection;
- one more small effect added (a tip angle bias of a few noise sigmas, a distributed load),
  the screened prediction stays within 5 % of the elastica's departure of the exact
  prediction, where the linear beam alone misses by the whole departure;
- a model without large_deflection is predicted exactly (the compiled linear beam);
- what the Evaluator keeps across stream_lag models (lagged inputs, unlagged predictions)
  never goes stale.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.diagnose.candidates import Candidate, Evaluator, Rows, wrap_residual
from flexjac.diagnose.fit import evaluate
from flexjac.diagnose.surrogate import Corrected, linear_part
from flexjac_truth.sessions import simulate_session
from tests.support import diagnose_sessions as D


@pytest.fixture(scope="module")
def evaluator():
    cfg = D.load_for(D.random_config(11, n_samples=150), "large_deflection", 4.0)
    r = simulate_session(cfg).recorded
    rows = Rows(np.c_[r["x_w"], r["y_w"], r["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[r["fx_t"], r["fy_t"]], np.c_[r["x_t"], r["y_t"], r["theta_t"]],
                cfg.length_m, cfg.ei_n_m2)
    return Evaluator(rows)


def _size(d: np.ndarray) -> float:
    return float(np.max(np.abs(d[:, :3])))


@pytest.mark.parametrize("reference", [("large_deflection",), ("tip_angle_bias",)])
def test_the_screen_is_exact_at_the_current_coordinates(evaluator, reference):
    """The departure is taken at the current fit: there the screen is the elastica."""
    current = evaluate(evaluator, Candidate(reference, {"tip_angle_bias": 0.002}
                                            if "tip_angle_bias" in reference else {}))
    screen = Corrected(evaluator, current)
    model = current.model if current.model.large else current.model.with_effect("large_deflection")
    exact = evaluator.predict(model)[0]
    assert np.max(np.abs(wrap_residual(screen.predict(model)[0] - exact))) < 1e-12


def test_the_screen_follows_one_more_small_effect(evaluator):
    """large_deflection in the model, a distributed load and a tip angle bias added: the
    screened prediction is within 5 % of the departure of the elastica's; the linear beam
    alone is off by the departure itself."""
    current = evaluate(evaluator, Candidate(("large_deflection",)))
    screen = Corrected(evaluator, current)
    departure = _size(wrap_residual(current.prediction - evaluator.predict(Candidate())[0]))
    assert departure > 0
    model = Candidate(("large_deflection", "distributed_load", "tip_angle_bias"),
                      {"distributed_load": 0.02, "tip_angle_bias": 0.003})
    exact = evaluator.predict(model)[0]
    error = _size(wrap_residual(screen.predict(model)[0] - exact))
    linear = _size(wrap_residual(evaluator.predict(linear_part(model))[0] - exact))
    assert error < 0.05 * departure, (error, departure)
    assert linear > 0.5 * departure


def test_a_linear_model_is_predicted_exactly(evaluator):
    """Models without large_deflection pass through to the compiled linear beam."""
    current = evaluate(evaluator, Candidate(("large_deflection",)))
    model = Candidate(("tip_angle_bias",), {"tip_angle_bias": 0.001})
    assert np.array_equal(Corrected(evaluator, current).predict(model)[0], evaluator.predict(model)[0])


@pytest.mark.parametrize("large", [False, True])
def test_what_the_evaluator_keeps_across_a_lag_never_goes_stale(evaluator, large):
    """The Evaluator keeps, per tau, the lagged inputs and, per coordinates but tau, the
    prediction at the rows' own inputs (a fit's Jacobian column of tau solves only the lagged
    configuration): a sequence of stream_lag models asked of one Evaluator predicts what a
    fresh Evaluator predicts for each (the linear beam to the last bit; the elastica, whose
    Newton starts from its last solution, to well under its tolerance)."""
    effects = ("tip_angle_bias", "stream_lag") + (("large_deflection",) if large else ())
    for beta, tau in ((0.001, 0.4), (0.001, -1.3), (0.002, 0.4), (0.001, 0.4)):
        model = Candidate(effects, {"tip_angle_bias": beta, "stream_lag": tau})
        kept, reference = evaluator.predict(model)[0], Evaluator(evaluator.rows).predict(model)[0]
        if large:
            assert np.max(np.abs(wrap_residual(kept - reference))) < 1e-9
        else:
            assert np.array_equal(kept, reference)
    assert evaluator.solves_elastica(model) == large
    assert not Corrected(evaluator, evaluate(evaluator, Candidate())).solves_elastica(model)
