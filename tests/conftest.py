"""Shared fixtures: random bent configurations made by the paper's forward model."""

from __future__ import annotations

import pytest

from tests.support.configurations import bent_configurations


@pytest.fixture(scope="session")
def bent():
    return bent_configurations(2000, seed=1)


