"""The numpydoc sections of a docstring, and ``check``: a function documents every parameter
and has Returns and Raises sections (tests/core/test_docstrings.py and the C-entry tests)."""

from __future__ import annotations

import inspect
import re
import sys


def section(doc: str, title: str) -> str | None:
    """The text of a numpydoc section (title, dashes underneath, up to the next section)."""
    m = re.search(rf"^\s*{title}\n\s*-{{{len(title)}}}\n(.*?)(?=^\s*\w[\w ]*\n\s*-{{3,}}\n|\Z)",
                  doc, flags=re.S | re.M)
    return None if m is None else m.group(1)


def documented_names(params: str) -> set[str]:
    """Names in the 'name : type' / 'a, b : type' lines of a Parameters section."""
    names = set()
    for line in params.splitlines():
        m = re.match(r"^\s*([\w, ]+?)\s*(:|$)", line)
        if m and line.strip() and not line.startswith(" " * 12):
            names |= {n.strip() for n in m.group(1).split(",")}
    return names


def implementation(obj):
    """A public function itself, or for a C entry (flexjac._runtime.entry's builtins: the common call in
    C) the Python function it hands every other call to (``_<name>`` of its module); None for
    anything else."""
    if inspect.isfunction(obj):
        return obj
    module = sys.modules.get(getattr(obj, "__module__", None) or "")
    impl = getattr(module, "_" + getattr(obj, "__name__", ""), None)
    return impl if inspect.isbuiltin(obj) and inspect.isfunction(impl) else None


def check(func, skip=("self",)) -> None:
    doc = inspect.getdoc(func) or ""
    params = [p for p in inspect.signature(func).parameters if p not in skip]
    if params:
        text = section(doc, "Parameters")
        assert text is not None, f"{func.__qualname__}: no Parameters section"
        missing = set(params) - documented_names(text)
        assert not missing, f"{func.__qualname__}: Parameters does not name {sorted(missing)}"
    for title in ("Returns", "Raises"):
        assert section(doc, title) is not None, f"{func.__qualname__}: no {title} section"
