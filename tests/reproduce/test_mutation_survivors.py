"""Survivors of `make mutation-sample` in reproduce/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np

from flexjac.reproduce.noise import convergent_bands


def test_a_value_equal_to_the_threshold_is_not_convergent():
    """convergent_bands promises the intervals where values < threshold (strict): a grid point
    exactly at the threshold, between two above it, is no band; just below it, one is."""
    grid = np.array([0.0, 0.5, 1.0])
    assert convergent_bands(grid, np.array([2.0, 1.0, 2.0])) == []
    bands = convergent_bands(grid, np.array([2.0, np.nextafter(1.0, 0.0), 2.0]))
    assert len(bands) == 1 and bands[0][0] <= 0.5 <= bands[0][1]
