"""Which test files run against a mutant of one module of src/flexjac/.

The map is by package folder (src/flexjac/<pkg>/ is specified by tests/<pkg>/), with the test
files anywhere in tests/ that import the module by name put first: `-x` stops at the first
failure, so the most specific tests running first makes a kill cheap.  A mutant that survives
runs every file listed, so the list is what the survivor was checked against.
"""

from __future__ import annotations

import re
from pathlib import Path

# src/flexjac/<first part> -> tests/<folder>, ...
PACKAGES = {
    "planar": ["planar"], "threed": ["threed"], "wrench": ["wrench"], "diagnose": ["diagnose"],
    "dataset": ["dataset"], "effects": ["effects"], "reproduce": ["reproduce"], "cli": ["cli"],
    "_runtime": ["runtime"], "csrc": ["runtime"],
}
# top-level modules of src/flexjac/
MODULES = {
    "casadi.py": ["casadi"], "casadi_api.py": ["casadi"], "control.py": ["planar"],
    "rays.py": ["planar"], "control3d.py": ["threed"], "dataset3d.py": ["dataset"],
    "model_file.py": ["effects"], "demo.py": ["docs", "cli"], "__init__.py": ["architecture", "planar"],
    "__main__.py": ["cli"],
}
# Suites that time a build or run every library under a fuzzer: minutes, not a mutant's seconds;
# and the interrupt test, whose Ctrl-C lands at random moments: its outcome depends on where the
# signal falls, so it is no verdict on a mutant (it also cannot run under the coverage map).
SLOW = {"tests/runtime/test_fuzz.py", "tests/benchmarks/test_bench.py", "tests/cli/test_interrupt.py"}


def dotted(rel: Path) -> str:
    """flexjac.<pkg>.<module> for a path relative to src/flexjac/ (a package's __init__ -> the package)."""
    parts = ["flexjac", *rel.with_suffix("").parts]
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _mentions(text: str, name: str) -> bool:
    """True when a test file imports `name` (dotted) directly or as `from parent import leaf`."""
    if re.search(rf"\b{re.escape(name)}\b", text):
        return True
    parent, _, leaf = name.rpartition(".")
    return bool(parent) and re.search(rf"from {re.escape(parent)} import [^\n]*\b{leaf}\b", text) is not None


def test_files(root: Path, rel: Path) -> list[str]:
    """Test files (paths relative to `root`) to run against a mutant of src/flexjac/`rel`."""
    tests = root / "tests"
    folders = MODULES.get(rel.name, []) if len(rel.parts) == 1 else PACKAGES.get(rel.parts[0], [])
    by_folder = sorted(str(p.relative_to(root)) for f in folders for p in (tests / f).glob("test_*.py"))
    name = dotted(rel)
    specific = sorted(str(p.relative_to(root)) for p in tests.rglob("test_*.py")
                      if _mentions(p.read_text(encoding="utf-8"), name))
    ordered = list(dict.fromkeys(specific + by_folder))
    return [f for f in ordered if f not in SLOW]
