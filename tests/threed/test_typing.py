"""User promise (issue 26, item 5): the 3-D API is fully typed.  mypy (the dev extra) on a user's
snippet of every public 3-D function and result infers no ``Any``: ``--disallow-any-expr``
refuses any expression of type Any, and each revealed type is the documented one (J, W:
float64 arrays; ``return_info=True`` a (J, FlexionInfo3D) tuple; the Estimate3D fields arrays of
float64, int and bool).  mypy reads the package as a user's installed copy would (its own errors
silenced with --follow-imports=silent, the source folder on MYPYPATH so an editable install is
found too)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("mypy")
ROOT = Path(__file__).resolve().parents[2]
F64 = r"numpy.ndarray\[tuple\[Any, \.\.\.\], numpy.dtype\[numpy.float64\]\]"

SNIPPET = '''
import flexjac
from flexjac.threed import PATHS, Estimate3D, FlexionInfo3D, ForwardResult3D, path_reason

fr = flexjac.forward_3d([-0.25, 0, 0], [0, 0, 0], [0, 1, 0.2], 4.0, 0.355, wrist_roll=0.3)
reveal_type(fr)  # forward
reveal_type(fr.tip_pose)  # tip_pose
J = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, 0.355)
reveal_type(J)  # J
J2, info = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, 0.355, return_info=True)
reveal_type(J2)  # J2
reveal_type(info)  # info
reveal_type(info.path_code)  # path_code
reveal_type(info.valid)  # valid
reveal_type(info.estimate)  # estimate
reveal_type(info.estimate.port_position)  # port_position
reveal_type(info.reasons)  # reasons
W = flexjac.orientation_jacobian(fr.wrist_pose, fr.tip_pose, 0.355, reading="registration")
reveal_type(W)  # W
est = flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, 0.355)
reveal_type(est.plane_normal)  # plane_normal
lever = flexjac.lever_jacobian_3d([0, 0, 0], [0.1, 0, 0], 0.355)
reveal_type(lever)  # lever
JL, WL = flexjac.lever_jacobian_3d([0, 0, 0], [0.1, 0, 0], 0.355, orientation=True)
reveal_type(WL)  # lever_W
step = flexjac.controller_step_3d(fr.wrist_pose, fr.tip_pose, [0.1, 0, 0], 0.355)
reveal_type(step)  # step
reveal_type(PATHS)  # PATHS
reveal_type(path_reason(0))  # reason
'''
#: label -> the type mypy must reveal (a regular expression; "builtins." dropped, as newer mypy prints it)
EXPECTED = {
    "forward": "flexjac.threed.results.ForwardResult3D", "tip_pose": F64, "J": F64, "J2": F64,
    "info": "flexjac.threed.results.FlexionInfo3D",
    "path_code": r"numpy.ndarray\[tuple\[Any, \.\.\.\], numpy.dtype\[numpy.signedinteger\[.*\]\]\]",
    "valid": r"numpy.ndarray\[tuple\[Any, \.\.\.\], numpy.dtype\[numpy.bool(\[bool\])?\]\]",
    "estimate": "flexjac.threed.results.Estimate3D", "port_position": F64,
    "reasons": r"list\[str\] \| str", "W": F64, "plane_normal": F64, "lever": F64, "lever_W": F64,
    "step": F64, "PATHS": r"tuple\[tuple\[int, str, str, bool, str\], \.\.\.\]", "reason": "str",
}


def test_mypy_infers_no_any_for_a_3d_user_snippet(tmp_path):
    """No expression of the snippet is Any (--disallow-any-expr passes) and every revealed type
    is the expected one; shapes stay numpy's generic tuple[Any, ...], the only Any left, inside
    the array type (numpy does not type shapes)."""
    snippet = tmp_path / "user_snippet.py"
    snippet.write_text(SNIPPET)
    env = dict(os.environ, MYPYPATH=str(ROOT / "src"))
    proc = subprocess.run([sys.executable, "-m", "mypy", "--follow-imports=silent", "--disallow-any-expr",
                           "--no-error-summary", "--cache-dir", str(tmp_path / "cache"),
                           "--python-version", "3.11", str(snippet)],
                          capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600)
    lines = SNIPPET.splitlines()
    revealed = {}
    errors = []
    for line in proc.stdout.splitlines():
        m = re.match(r".*user_snippet\.py:(\d+): (\w+): (.*)", line)
        if m is None:
            continue
        text = lines[int(m.group(1)) - 1]
        if m.group(2) == "note" and m.group(3).startswith("Revealed type is"):
            revealed[text.split("# ")[-1]] = m.group(3).split('"')[1].replace("builtins.", "")
        elif m.group(2) == "error":
            errors.append(line)
    assert not errors, "\n".join(errors)
    assert set(revealed) == set(EXPECTED)
    for label, t in revealed.items():
        assert re.fullmatch(EXPECTED[label], t), (label, t)
    for label, t in revealed.items():
        assert t != "Any" and "Any |" not in t and "| Any" not in t, (label, t)
