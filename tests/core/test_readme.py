"""The README's examples work as written (issue 10, item 5).

Every ```python block runs, in a fresh namespace, from the repository root.  Every line of a
```sh block that calls a quick flexjac command (info, simulate, --version, --help) runs in a
shell from the root, and exits as its comment says ("exits 1" where the README says so,
else 0).  Slow commands (reproduce, diagnose) and lines with placeholders (DATA.csv) are
left to `make demo`, which runs the same jobs.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text()
QUICK = ("info", "simulate", "--version", "--help")


def blocks(language: str) -> list[str]:
    return re.findall(rf"^```{language}\n(.*?)^```", README, flags=re.S | re.M)


def quick_commands() -> list[str]:
    lines = [line.strip() for block in blocks("sh") for line in block.splitlines()]
    found = []
    for line in lines:
        words = line.split()
        if not words or not words[0].endswith("bin/flexjac") or re.search(r"\b[A-Z]+\.csv", line):
            continue
        if len(words) > 1 and words[1] in QUICK:
            found.append(line)
    return found


def test_the_readme_has_examples():
    """The extraction finds the README's Python example and its quick commands (a test that
    silently ran nothing would pass forever)."""
    assert len(blocks("python")) >= 1
    assert len(quick_commands()) >= 3


@pytest.mark.parametrize("code", blocks("python"), ids=lambda c: c.splitlines()[0][:40])
def test_python_block_runs(code, monkeypatch):
    """Each ```python block of the README runs without error."""
    monkeypatch.chdir(ROOT)
    exec(compile(code, "README.md", "exec"), {"__name__": "__readme__"})


@pytest.mark.parametrize("line", quick_commands())
def test_sh_command_runs(line):
    """Each quick flexjac command of the README exits as the README says."""
    command, _, comment = line.partition("#")
    expected = 1 if "exits 1" in comment else 0
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == expected, (proc.stdout[-2000:], proc.stderr[-2000:])
    assert "Traceback" not in proc.stderr
