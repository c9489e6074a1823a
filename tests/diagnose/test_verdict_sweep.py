"""The verdict's 40-seed calibration (issue 11, item 1), slow: run only with
FLEXJAC_DIAGNOSE_SWEEPS=1 (``make test`` skips it; ~15 min on 2 cores).  The same sweeps,
with the rates printed, are tools/measure/diagnose_verdict.py (figures in docs/diagnose.md).

Promises checked: on null sessions ``unexplained`` appears in at most 5 % of 40 seeds; on
sessions hiding a fault outside the catalogue whose gap (oracle against the paper's
model) is 1.5-4x the floor it appears in at least 90 %, with no effect named in at least
90 % (measured on branch diag11: 38-40 of 40 per fault, docs/diagnose.md).
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(os.environ.get("FLEXJAC_DIAGNOSE_SWEEPS") != "1",
                                reason="slow 40-seed sweep: set FLEXJAC_DIAGNOSE_SWEEPS=1")
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def tool():
    spec = importlib.util.spec_from_file_location("measure",
                                                  ROOT / "tools" / "measure" / "diagnose_verdict.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_null_sessions_are_unexplained_in_at_most_5_percent(tool):
    rates = tool.null(range(40))
    assert rates["n"] - rates["explained"] <= 2, rates


def test_out_of_catalogue_faults_are_unexplained_in_at_least_90_percent(tool):
    for fault, rates in tool.open_world(range(500, 540)).items():
        assert rates["unexplained"] >= 36, (fault, rates)
        assert rates["clean"] >= 36, (fault, rates)  # unexplained and no wrong name
