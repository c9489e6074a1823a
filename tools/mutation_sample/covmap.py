"""pytest plugin (`-p covmap`): which test runs which line of src/flexjac/.

Loaded by run.py's map step with this folder on PYTHONPATH: each process (the pytest-xdist
workers too) starts coverage.py when the plugin is imported, before the conftest files import
flexjac, and names the coverage context after the test about to run, so a line's contexts
are the node ids of the tests that execute it.  A Python child a test starts (the CLI tests,
`python -m derive`) is measured too, under that test's node id: coverage.py's own .pth start
hook reads COVERAGE_PROCESS_CONFIG, which is set per test to this configuration with the test
as its static context.  The data files go to $FLEXJAC_COVMAP.*; run.py combines them.  Its
own configuration (config_file=False): the project's [tool.coverage] is `make coverage`'s.
Each test's duration (setup, call and teardown) goes to $FLEXJAC_COVMAP-durations.<pid>.json:
run.py orders a mutant's tests fastest first and sets its timeout from them.
"""

from __future__ import annotations

import json
import os

import coverage
import pytest

_COV = coverage.Coverage(data_file=os.environ["FLEXJAC_COVMAP"], data_suffix=True, config_file=False,
                         source_pkgs=["flexjac"], branch=False)
_COV.config.parallel = True  # a child's data file gets its own suffix
_COV.start()
_DURATIONS: dict[str, float] = {}


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item: pytest.Item) -> None:
    _COV.switch_context(item.nodeid)
    _COV.config.context = item.nodeid
    os.environ["COVERAGE_PROCESS_CONFIG"] = _COV.config.serialize()


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    _DURATIONS[report.nodeid] = _DURATIONS.get(report.nodeid, 0.0) + report.duration


def pytest_unconfigure(config: pytest.Config) -> None:
    _COV.stop()
    _COV.save()
    if _DURATIONS:
        path = f"{os.environ['FLEXJAC_COVMAP']}-durations.{os.getpid()}.json"
        with open(path, "w", encoding="utf-8") as f:
            json.dump(_DURATIONS, f)
