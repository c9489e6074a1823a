"""What diagnose does with effects it found when the verdict is `unexplained`
(diagnose/session.py, docs/diagnose.md): they are named only if they remove at least
MIN_SHARE of the paper model's excess over the noise and leave at most MAX_LEFT of the noise
variance as excess; otherwise they are reported as `partial, not named` and the model falls
back to the paper's.  The verdict and the share are forced here (the search itself is real: a
session hiding a stiffness change, which it finds), so each side of the rule is run."""

from __future__ import annotations

from dataclasses import replace

import pytest

from flexjac.diagnose import diagnose
from flexjac.diagnose import verdict as V
from tests.support import diagnose_sessions as D


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    cfg = D.random_config(11, n_samples=150)
    cfg = replace(cfg, effects={"stiffness_scale": D.calibrate(cfg, "stiffness_scale", 6.0)})
    csv_path, _ = D.write(cfg, tmp_path_factory.mktemp("partial"))
    return csv_path


def _forced(monkeypatch, share, left):
    judge = V.judge

    def unexplained(*args, **kw):
        v = judge(*args, **kw)
        return {**v, "verdict": "unexplained", "excess_left": left}

    monkeypatch.setattr(V, "judge", unexplained)
    monkeypatch.setattr(V, "share_of_excess", lambda *a, **k: share)


def test_unexplained_but_most_of_the_excess_removed_keeps_the_names(session, monkeypatch):
    _forced(monkeypatch, share=V.MIN_SHARE, left=V.MAX_LEFT)  # both at their bounds: kept
    rep = diagnose(session, progress=None, plots=False, draws=200)
    assert "stiffness_scale" in rep.named_effects and list(rep.final.effects) == rep.named_effects
    verdict = rep.summary["verdict"]
    assert verdict["partial"] is None and verdict["share_of_excess"] == V.MIN_SHARE


@pytest.mark.parametrize("share, left", [(0.49, 0.1), (0.9, 0.26)])
def test_unexplained_with_too_little_removed_or_too_much_left_withholds_them(session, monkeypatch,
                                                                             share, left):
    _forced(monkeypatch, share=share, left=left)
    rep = diagnose(session, progress=None, plots=False, draws=200)
    assert rep.named_effects == [] and rep.final.effects == ()
    partial = rep.summary["verdict"]["partial"]
    assert "stiffness_scale" in partial["effects"] and partial["share_of_excess"] == share
    assert partial["excess_left"] == left and "stiffness_scale" in partial["values"]
