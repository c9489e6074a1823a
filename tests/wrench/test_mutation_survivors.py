"""Survivors of `make mutation-sample` in wrench/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.wrench import api as W
from tests.wrench.test_wrench import EI, _session


@pytest.mark.parametrize("rows", [1, 2])
def test_the_wrench_step_refuses_a_target_with_fewer_rows_than_configurations(rows):
    """wrench.controller_step takes one target per configuration, (N, 2): a batch of 3 with
    a target of 1 or 2 rows is refused naming target_position (one target row would otherwise
    be broadcast silently over all three configurations, or fail inside numpy)."""
    cfg, wrench = _session(np.array([0.4, 0.55, 0.7]))
    target = cfg.tip_pose[:rows, :2] + [2e-3, -1e-3]
    with pytest.raises(ValueError, match=r"target_position: expected \(N, 2\) with N = 3"):
        W.controller_step(cfg.wrist_pose, wrench, cfg.port_position, target, cfg.length, EI)
    step = W.controller_step(cfg.wrist_pose, wrench, cfg.port_position,
                             cfg.tip_pose[:, :2] + [2e-3, -1e-3], cfg.length, EI)
    assert step.shape == (3, 2) and np.isfinite(step).all()


@pytest.mark.parametrize("sensor", ["wrist_pose", "tip_pose"])
def test_one_pose_alone_is_flagged_undetermined_not_a_crash(sensor):
    """fuse with a single pose tracker cannot determine the shaft (five states, three
    readings): every row is flagged with its reason and NaN state, never an exception from the
    start the solve would begin at."""
    import flexjac

    cfg, _ = _session(np.array([0.4, 0.7]))
    est = flexjac.fuse(cfg.length, EI, **{sensor: getattr(cfg, sensor)})
    assert not np.asarray(est.determined).any()
    assert all(r for r in est.reason) and np.isnan(est.state).all()


@pytest.mark.parametrize("fraction", [0.0, 0.5])
def test_a_port_within_the_at_wrist_tolerance_is_flagged_and_the_other_rows_answered(fraction):
    """A port closer to the wrist than the decision table's HINT_AT_WRIST_REL L (generated
    decide.py, derive/planar/decisions.py) is at the wrist: no shaft bends about it, so that row
    is flagged with its reason; the batch's other row is answered."""
    import flexjac

    b = W.backend()
    at = fraction * b.artifact.decide.HINT_AT_WRIST_REL * 0.355
    wrist = np.zeros((2, 3))
    port = np.array([[at, 0.0], [0.2, 0.0]])
    wrench = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    est = flexjac.estimate_from_wrench(wrist, wrench, port, 0.355, EI)
    assert est.valid.tolist() == [False, True]
    assert "not between the wrist and the tip" in str(est.reason[0]) and est.reason[1] == ""
