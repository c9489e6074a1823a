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
