"""The share of the paper model's excess that a withheld explanation removes (diagnose/verdict.py,
share_of_excess): the figure that decides whether effects found under an `unexplained` verdict
are named (>= MIN_SHARE removed) or only reported.

excess = chi^2 - k n_test of the plain held-out residual under one common weight, k = 4 (tip
pose and wrist angle) when neither model clamps the wrist, else 3.  The weight is made the
identity here, so each chi^2 is a sum of squares computed by hand.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from flexjac.diagnose import verdict as V


@pytest.fixture
def identity_weight(monkeypatch):
    """The common weight as the identity of the size the models compare (3 or 4)."""
    def weight(ev, fitted, noise, wrist_angle=False):
        k = 4 if wrist_angle else 3
        return np.broadcast_to(np.eye(k), (len(fitted.residual), k, k))
    monkeypatch.setattr(V, "common_weight", weight)


def fitted(residual, clamped=False):
    return SimpleNamespace(residual=np.asarray(residual, float), model=SimpleNamespace(clamped=clamped))


TEST = np.arange(10)


def residuals(scale, n=10, seed=0):
    """(n, 4) residuals whose sum of squares over the rows is exactly scale^2 * 4 n."""
    r = np.random.default_rng(seed).standard_normal((n, 4))
    return r * scale * np.sqrt(r.size / np.sum(r * r))


def test_a_paper_model_with_no_excess_over_the_noise_leaves_nothing_to_explain(identity_weight):
    """chi^2 <= dof for the paper model: the whole (empty) excess is 'removed', share 1, so the
    effects are not withheld for failing to explain an excess that is not there."""
    paper = fitted(residuals(0.9))  # chi2 = 0.81 * 40 < 40
    assert V.share_of_excess(None, paper, fitted(residuals(2.0, seed=1)), None, TEST) == 1.0
    at_noise = fitted(residuals(1.0))  # chi2 == dof exactly: no excess either
    assert V.share_of_excess(None, at_noise, fitted(residuals(2.0, seed=1)), None, TEST) == 1.0


def test_the_share_is_one_minus_the_excess_left_over_the_excess_before(identity_weight):
    paper, final = fitted(residuals(2.0)), fitted(residuals(1.5, seed=1))
    before, after = 4.0 * 40 - 40, 2.25 * 40 - 40  # chi2 - k n_test, k = 4 (both pinned)
    assert V.share_of_excess(None, paper, final, None, TEST) == pytest.approx(1 - after / before, rel=1e-12)


def test_a_final_model_below_the_noise_removes_the_whole_excess(identity_weight):
    """An excess below zero after the fit is no excess: the share is 1, never above."""
    paper, final = fitted(residuals(2.0)), fitted(residuals(0.5, seed=1))
    assert V.share_of_excess(None, paper, final, None, TEST) == 1.0


def test_a_clamped_model_is_compared_on_the_tip_pose_alone(identity_weight):
    """A clamped wrist holds the wrist angle (its zero residual there is no better fit): k = 3,
    so the wrist-angle column does not enter either chi^2."""
    paper = fitted(residuals(2.0))
    final = fitted(np.column_stack([residuals(1.5, seed=1)[:, :3], np.full(10, 100.0)]), clamped=True)
    p3, f3 = np.sum(paper.residual[:, :3] ** 2), np.sum(final.residual[:, :3] ** 2)
    expect = 1 - (f3 - 30) / (p3 - 30)
    assert V.share_of_excess(None, paper, final, None, TEST) == pytest.approx(expect, rel=1e-12)
