"""flexjac diagnose on sessions with hidden effects (issue 5, "what it must show").

Promises checked, on data the truth simulator (an independent elastica) makes, with the
shaft length, stiffness, port location, force range and sensor noise drawn at random
(tests/support/diagnose_sessions.py):

- each effect of the contract hidden alone, moving the tip by a few noise sigmas, is
  named first;
- with two or three effects hidden, all are named with the defaults (no cap on the number
  of effects: the search goes on while one clears the threshold; issue 11, item 3); a
  further ``large_deflection`` may follow (the simulator is an elastica);
- once the named effects are added, the held-out RMS of tip position and of tip angle
  are each within 1.15x of what the true generating model (the simulator with the true
  parameters, fed the same noisy recorded inputs) leaves on the same rows, and within
  1.3x of the reported noise floor; the gap shrink is printed.
"""

from __future__ import annotations

import pytest

from flexjac.diagnose import diagnose
from tests.support import diagnose_sessions as D
from tests.support.diagnose_cases import PAIRS, SINGLE, THREES, named_all, session_with


def check_gap(rep, session, capsys):
    """The after-RMS against the true model and the floor; the table is printed."""
    truth = D.truth_rms(session, rep.test)
    after, floor = rep.summary["gap"]["after"], rep.summary["noise_floor"]
    before = rep.summary["gap"]["before"]
    for key in ("tip_position_rms_m", "tip_angle_rms_rad"):
        assert after[key] <= 1.15 * truth[key], (key, after[key] / truth[key])
        assert after[key] <= 1.3 * floor[key], (key, after[key] / floor[key])
    gap = {k: max(v[key] / floor[key] for key in floor) for k, v in (("before", before), ("after", after))}
    assert gap["before"] > 1.3 > gap["after"]
    # the gap-shrink table: one model per prefix of the named order, each refitted, from the
    # paper model (the gap before) to the final one (the gap after)
    models, named = rep.summary["models"], rep.named_effects
    assert [m["effects"] for m in models] == [named[:k] for k in range(len(named) + 1)]
    assert [m["added"] for m in models] == [None, *named]
    for key in ("tip_position_rms_m", "tip_angle_rms_rad"):
        assert models[0][key] == before[key] and models[-1][key] == after[key]
    print(rep.table())
    out = capsys.readouterr().out
    for name in rep.named_effects:
        assert name in out
    assert f"{before['tip_position_rms_m'] * 1e3:.4f}" in out
    assert f"{after['tip_position_rms_m'] * 1e3:.4f}" in out


@pytest.mark.parametrize("effect", SINGLE)
def test_an_effect_hidden_alone_is_named_first(effect, tmp_path, capsys):
    """Hidden alone at 2.5-4 sigmas, the effect is named first (a second effect may follow:
    the truth is an elastica, and the loads a clamp needs to show make its departure
    visible); the corrected model then leaves what the true model leaves."""
    cfg = session_with((effect,), 100 + SINGLE.index(effect))
    csv_path, session = D.write(cfg, tmp_path)
    rep = diagnose(csv_path, progress=None)
    assert rep.named_effects and rep.named_effects[0] == effect, rep.table()
    check_gap(rep, session, capsys)


@pytest.mark.parametrize("pair", PAIRS, ids=["+".join(p) for p in PAIRS])
def test_two_hidden_effects_are_both_named(pair, tmp_path, capsys):
    """Two effects hidden at 2.5-4 sigmas each: both are named first and the gap closes;
    the verdict is ``explained``."""
    cfg = session_with(pair, 200 + PAIRS.index(pair))
    csv_path, session = D.write(cfg, tmp_path)
    rep = diagnose(csv_path, progress=None)
    assert named_all(rep, pair), rep.table()
    assert rep.summary["verdict"]["verdict"] == "explained", rep.table()
    check_gap(rep, session, capsys)


@pytest.mark.parametrize("three", THREES, ids=["+".join(t) for t in THREES])
def test_three_hidden_effects_are_named_with_the_defaults(three, tmp_path, capsys):
    """Three effects hidden at once (the issue's tip_angle_bias, stiffness_scale,
    port_compliance): all three are named with the default options (no --max-effects), the
    gap closes and the verdict is ``explained``."""
    cfg = session_with(three, 250 + THREES.index(three))
    csv_path, session = D.write(cfg, tmp_path)
    rep = diagnose(csv_path, progress=None)
    assert named_all(rep, three), rep.table()
    assert rep.summary["verdict"]["verdict"] == "explained", rep.table()
    check_gap(rep, session, capsys)
