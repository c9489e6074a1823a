"""pytest plugin (`-p covmap`): which test runs which line of src/flexjac/.

Loaded by run.py's `--build-map` with this folder on PYTHONPATH: each process (the pytest-xdist
workers too) starts coverage.py when the plugin is imported, before the conftest files import
flexjac, and names the coverage context after the test about to run, so a line's contexts
are the node ids of the tests that execute it.  The data files go to $FLEXJAC_COVMAP.*; run.py
combines them into the map.  Its own configuration (config_file=False): the project's
[tool.coverage] is `make coverage`'s.
"""

from __future__ import annotations

import os

import coverage
import pytest

_COV = coverage.Coverage(data_file=os.environ["FLEXJAC_COVMAP"], data_suffix=True, config_file=False,
                         source_pkgs=["flexjac"], branch=False)
_COV.start()


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item: pytest.Item) -> None:
    _COV.switch_context(item.nodeid)


def pytest_unconfigure(config: pytest.Config) -> None:
    _COV.stop()
    _COV.save()
