"""ElasticaPrediction's fields that tests/effects/test_elastica.py leaves unasserted, against
the truth simulator (flexjac_truth.elastica, which never imports the model): the wrist angle
theta(0) (rad, world) at large loads, and the unknowns as a warm start (solving again from
them returns the same solution: they are the solution's own scaled unknowns)."""

from __future__ import annotations

import numpy as np

from flexjac.effects import elastica as elastica_model
from flexjac_truth.elastica import solve_elastica_batch
from tests.effects.test_elastica import random_rows


def test_wrist_angle_and_unknowns_against_the_truth_simulator():
    """Pinned wrist, F L^2 / EI up to 2.5: wrist_angle is the truth's theta_w to 1e-6 rad and
    converged where the truth converged; the same problem started from ``unknowns`` converges
    to the same tip pose (1e-12 m) and the same unknowns, shape (N, 4)."""
    wrist, port, force, length, ei = random_rows(5, 30, 2.5)
    sol = elastica_model.solve(wrist, port, force, length=length, ei=ei)
    truth = solve_elastica_batch(wrist[:, :2], port, force, length=length, ei=ei)
    both = sol.converged & truth.converged
    assert both.mean() > 0.95
    np.testing.assert_allclose(sol.wrist_angle[both], truth.theta_w[both], atol=1e-6)
    assert sol.unknowns.shape == (30, 4)
    again = elastica_model.solve(wrist, port, force, length=length, ei=ei, initial=sol.unknowns)
    ok = sol.converged
    assert again.converged[ok].all()
    np.testing.assert_allclose(again.tip_pose[ok], sol.tip_pose[ok], atol=1e-12)
    np.testing.assert_allclose(again.unknowns[ok], sol.unknowns[ok], atol=1e-10)
