"""The package's layout as docs/architecture.md draws it, held by tools rather than by review.

The promises: the private runtime imports no feature, features import only the runtime and the
features beneath them, the applications sit above; nothing inside the package imports
``flexjac/__init__`` or ``flexjac/cli/__init__``; no import circle, counting the imports inside
functions; package ``__init__`` files only re-export; at most 12 Python files directly in
``src/flexjac/``.  The boundaries themselves are written once, in pyproject.toml's
``[tool.importlinter]``, which ``make lint`` checks.
"""

from __future__ import annotations

import ast
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

grimp = pytest.importorskip("grimp")

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")
CONFIG = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]


def _ignored() -> set[tuple[str, str]]:
    """The imports the contracts ignore (a compiled extension seen as the package root)."""
    layers = next(c for c in CONFIG["contracts"] if c["type"] == "layers")
    return {tuple(s.strip() for s in line.split("->")) for line in layers["ignored_imports"]}


def _cycles(graph) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    ignored = _ignored()
    edges = {m: {d for d in graph.find_modules_directly_imported_by(m) if (m, d) not in ignored}
             for m in graph.modules}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for module in sorted(graph.modules):
        if module not in index:
            visit(module)
    return found


def _lint_imports(src: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(LINT_IMPORTS), "--config", str(ROOT / "pyproject.toml"), "--no-cache"],
                          cwd=src, capture_output=True, text=True, timeout=300)


@pytest.mark.skipif(not LINT_IMPORTS.exists(), reason="import-linter is not installed")
def test_the_declared_boundaries_hold():
    proc = _lint_imports(SRC)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "0 broken" in proc.stdout


@pytest.mark.skipif(not LINT_IMPORTS.exists(), reason="import-linter is not installed")
@pytest.mark.parametrize("importer, upward", [
    ("_runtime/constants.py", "flexjac.planar.results"),  # the runtime reaching into a feature
    ("planar/eq4.py", "flexjac.wrench.results"),  # a feature reaching into one above it
    ("wrench/results.py", "flexjac.diagnose.noise"),  # a feature reaching into an application
    ("threed/inputs.py", "flexjac"),  # the package root from inside
])
def test_a_planted_upward_import_breaks_the_lint(tmp_path, importer, upward):
    """The check is not vacuous: the same tree with one import planted against the layers fails."""
    tree = tmp_path / "src"
    for package in ("flexjac", "flexjac_truth"):
        shutil.copytree(SRC / package, tree / package,
                        ignore=shutil.ignore_patterns("*.so", "csrc", "__pycache__"))
    planted = tree / "flexjac" / importer
    planted.write_text(planted.read_text() + f"\n\ndef _planted():\n    import {upward}  # noqa: F401\n")
    proc = _lint_imports(tree)
    assert proc.returncode != 0 and "BROKEN" in proc.stdout, proc.stdout
    assert importer.removesuffix(".py").replace("/", ".") in proc.stdout


def test_no_import_circles_counting_imports_inside_functions():
    graph = grimp.build_graph("flexjac", "flexjac_truth", cache_dir=None)
    assert _cycles(graph) == []


def test_at_most_twelve_python_files_directly_in_the_package():
    files = sorted(p.name for p in (SRC / "flexjac").glob("*.py"))
    assert len(files) <= 12, files


def _only_re_exports(tree: ast.Module) -> list[str]:
    """The statements of an ``__init__`` that are more than a re-export: imports, ``__all__``,
    a table of where lazily re-exported names live, and the PEP 562 ``__getattr__`` and
    ``__dir__`` that serve it."""
    allowed_names = {"__all__", "__version__", "_SOURCES", "_LAZY"}
    problems = []
    for node in tree.body:
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            continue
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
            continue  # the docstring
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            if all(isinstance(n, (ast.Import, ast.ImportFrom)) for n in node.body):
                continue
        if isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if all(isinstance(t, ast.Name) and t.id in allowed_names for t in targets):
                continue
        if isinstance(node, ast.FunctionDef) and node.name in ("__getattr__", "__dir__"):
            if len(node.body) <= 12:
                continue
        problems.append(f"line {node.lineno}: {ast.unparse(node).splitlines()[0][:80]}")
    return problems


@pytest.mark.parametrize("init", sorted(str(p.relative_to(SRC)) for p in SRC.rglob("__init__.py")
                                        if "artifacts" not in p.parts))
def test_package_init_files_only_re_export(init):
    problems = _only_re_exports(ast.parse((SRC / init).read_text()))
    assert problems == [], problems


SHIMS = {"flexjac.rays": "flexjac.planar.rays", "flexjac.model_file": "flexjac.effects.model_file",
         "flexjac.stream_lag": "flexjac.effects.stream_lag", "flexjac.control": "flexjac.reproduce.control",
         "flexjac.control3d": "flexjac.threed.control", "flexjac.dataset3d": "flexjac.dataset.threed",
         "flexjac.casadi_api": "flexjac.casadi"}


@pytest.mark.parametrize("old, new", sorted(SHIMS.items()))
def test_an_import_path_the_docs_named_works_for_one_release_with_a_warning(old, new):
    """CHANGELOG.md, "Deprecated": the old path is the new module itself (private names too),
    and says where it went."""
    import importlib

    sys.modules.pop(old, None)
    with pytest.warns(DeprecationWarning, match=new.replace(".", r"\.")):
        module = importlib.import_module(old)
    assert module is importlib.import_module(new)
    sys.modules.pop(old, None)
