"""Shared fixtures: random bent configurations made by the paper's forward model, and a
flexjac cache folder of the test run's own."""

from __future__ import annotations

import os

import pytest

from tests.support.configurations import bent_configurations


@pytest.fixture(scope="session", autouse=True)
def own_cache_dir(tmp_path_factory):
    """FLEXJAC_CACHE_DIR for this test run: a fresh folder, so that nothing an earlier run
    left in ~/.cache/flexjac (builds, derived user effects) can change a result.  The
    xdist workers of one run share it (their base temp folders have one parent; the cache
    is safe for concurrent users), so a model is compiled once per run, not per worker.  A
    FLEXJAC_CACHE_DIR set by the caller (make test-sanitize) is kept."""
    if os.environ.get("FLEXJAC_CACHE_DIR"):
        yield os.environ["FLEXJAC_CACHE_DIR"]
        return
    base = tmp_path_factory.getbasetemp()
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    folder = (base.parent if worker else base) / "flexjac-cache"
    folder.mkdir(exist_ok=True)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("FLEXJAC_CACHE_DIR", str(folder))
        yield str(folder)


@pytest.fixture(scope="session")
def bent():
    return bent_configurations(2000, seed=1)
