"""The reader of extensions.json, the one description of what flexjac's compiled parts are
built from: setup.py (the wheel), flexjac's build on first use, tools/mutation.py and the
Makefile use it (CMakeLists.txt reads the JSON itself).

Standard library only, and no import of flexjac: setup.py loads this file by its path before
anything is built, and the Makefile runs it with the system's python3 (``python3
src/flexjac/csrc/extensions.py`` prints every file a build reads, one a line).

An extension of the table is one binding of this folder over one model's generated C.  With a
``simd`` entry the model's SIMD loop (its ``batch`` source) is compiled once per variant with
the table's kernel flags, the entry's own and the variant's, its ``symbols`` renamed
``<symbol>__<variant>`` so that the copies link side by side; the binding learns the copies
from FLEXJAC_VARIANTS ("X(baseline) X(avx2) ...") and picks one when it loads.  A loop that
does not compile skips the extension (``optional``: the runtime falls back to the scalar
path), or with the entry's own ``optional`` leaves the binding without a loop.
"""

from __future__ import annotations

import hashlib
import json
import platform
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
TABLE_PATH = HERE / "extensions.json"
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def table() -> dict:
    return json.loads(TABLE_PATH.read_text())


def variants(tab: dict | None = None) -> list[tuple[str, list[str]]]:
    """(name, flags) of each copy of a SIMD loop on this platform, baseline first."""
    tab = tab or table()
    x86 = platform.machine().lower() in ("x86_64", "amd64") and sys.platform.startswith("linux")
    return [(name, list(flags)) for name, flags in tab["variants"]["x86_64-linux" if x86 else "other"]]


def headers(source: Path) -> tuple[Path, ...]:
    """The files of ``source``'s folder that it includes, directly or through one another, in
    the order first met: what its build depends on besides itself."""
    found: list[Path] = []
    todo = [Path(source)]
    while todo:
        for name in _INCLUDE.findall(todo.pop(0).read_text()):
            path = Path(source).parent / name
            if path.exists() and path not in found:
                found.append(path)
                todo.append(path)
    return tuple(found)


def defines(binding: str, values: dict, tab: dict | None = None) -> list[tuple[str, str]]:
    """The -D macros (name, value) of ``binding`` with the builder's ``values`` filled in."""
    spec = (tab or table())["bindings"][binding]
    out = [(k, '"' + v.format_map(values) + '"') for k, v in spec.get("strings", {}).items()]
    return out + [(k, v.format_map(values)) for k, v in spec.get("tokens", {}).items()]


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def model_values(model: dict, root: Path) -> dict:
    """The values a binding's macros name that come from its model folder (its files' names
    and hashes; "" for a part the model does not have)."""
    folder = root / model["dir"]
    stem = model["model"][:-2]
    values = {"model": model["model"], "header": stem + ".h", "prefix": stem + "_"}
    for part in ("model", "api", "batch"):
        values[part + "_sha256"] = sha256(folder / model[part]) if part in model else ""
    return values


def depends(root: Path, tab: dict | None = None) -> list[Path]:
    """Every file the table's extensions are built from, relative to ``root``: the table, the
    bindings and their headers, and the model folders' files."""
    tab = tab or table()
    files = {TABLE_PATH, Path(__file__).resolve()}
    for ext in tab["extensions"]:
        binding = HERE / ext["binding"]
        files.update((binding, *headers(binding)))
    for model in tab["models"].values():
        files.update(p for p in (root / model["dir"]).glob("*") if p.is_file())
    return sorted(p.resolve().relative_to(root.resolve()) for p in files)


if __name__ == "__main__":
    here_root = HERE.parents[2]
    print("\n".join(str(p) for p in depends(here_root)))
