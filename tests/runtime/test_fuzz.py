"""User promise (issue 9): no input crashes the process, every input is computed exactly as
its float64 C-order equivalent or refused with an exception naming the argument.  Each API
function is fuzzed in its own subprocess (tests/support/fuzz_api.py), so a signal fails the test
instead of killing the suite; `make test-sanitize` runs the same under ASan/UBSan."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

FUZZ = Path(__file__).resolve().parents[1] / "support" / "fuzz_api.py"
CASES = int(os.environ.get("FLEXJAC_FUZZ_CASES", "150"))
FUNCTIONS = ["flexion_jacobian", "flexion_jacobian_info", "estimate", "controller_step", "forward",
             "lever_jacobian", "motion_error"]


@pytest.mark.parametrize("function", FUNCTIONS)
def test_fuzzed_inputs_are_computed_exactly_or_refused_by_name(function):
    proc = subprocess.run([sys.executable, str(FUZZ), function, str(CASES), "20261215"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, (f"{function}: the fuzzing process died (exit {proc.returncode})"
                                  f"\n{proc.stderr[-3000:]}")
    stats = json.loads(proc.stdout.split("FUZZ ", 1)[1])
    assert stats["cases"] == CASES and stats["computed"] > 0 and stats["refused"] > 0, stats
    assert not stats["failures"], "\n".join(stats["failures"][:20])
