"""Survivors of `make mutation-sample` in threed/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac.reproduce.threed.geometry3d import configurations_3d


def test_orientation_jacobian_writes_into_out_when_given():
    """orientation_jacobian(..., out=buf) receives W in ``buf`` and returns it, as the plain call
    returns W: the fast path without hints must not skip ``out``."""
    cfg = configurations_3d(np.array([0.6]))
    w, t = cfg.wrist_pose[0], cfg.tip_pose[0]
    want = flexjac.orientation_jacobian(w, t, cfg.length)
    buf = np.full_like(want, np.nan)
    got = flexjac.orientation_jacobian(w, t, cfg.length, out=buf)
    assert got is buf
    np.testing.assert_array_equal(buf, want)


def test_a_refusal_in_a_later_block_of_a_three_worker_batch_names_its_own_row():
    """estimate_3d works through a batch in blocks of 2^14 rows per worker; a refused row in a
    later block is named by its index in the whole batch (the block's first row plus its
    index in the block), with 3 workers too, where the blocks start at 49152."""
    cfg = configurations_3d(np.array([0.6]))
    n, bad = 2 * 3 * (1 << 14) + 5, 3 * (1 << 14) + 20000
    wrist, tip = np.repeat(cfg.wrist_pose, n, axis=0), np.repeat(cfg.tip_pose, n, axis=0)
    tip[bad, 3:] *= 1.5
    with pytest.raises(ValueError, match=rf"tip_pose row {bad},"):
        flexjac.estimate_3d(wrist, tip, cfg.length, workers=3)
