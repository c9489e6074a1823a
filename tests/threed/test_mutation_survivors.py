"""Survivors of `make mutation-sample` in threed/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np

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
