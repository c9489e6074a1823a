"""Where flexjac's derivation is, and the command line that runs it.

The derivation (SymPy: derive/ in a source checkout, shipped in the wheel as
``flexjac._derive``) writes the artifacts that ``flexjac regenerate MODEL.toml`` and
``flexjac diagnose --effects FILE`` need.  It runs in a child process only, never imported here:
the runtime then never holds sympy, casadi or the derivation (docs/architecture.md), and a
user effects file it executes runs outside the caller's interpreter.  Finding it imports
none of them: ``importlib.util.find_spec`` of a top-level name imports nothing, and that of
``flexjac._derive`` imports its parent, flexjac, already imported.

It needs SymPy and CasADi, the ``derive`` extra: ``pip install 'flexjac[derive]'``.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from dataclasses import dataclass
from pathlib import Path

#: What installs the derivation's dependencies (pyproject.toml's ``derive`` extra).
INSTALL = "pip install 'flexjac[derive]'"
#: The modules the derivation imports beyond numpy and the standard library.
NEEDS = ("sympy", "casadi")
#: A source checkout's root, where derive/ lies beside src/ (in a wheel: no derive/ there).
CHECKOUT = Path(__file__).resolve().parents[3]


class DerivationUnavailable(ValueError):
    """The derivation cannot run here: its extra is not installed (the message says what to
    install), or this flexjac holds no derivation.  A ValueError: the command line prints it
    as one line, exit code 2."""


@dataclass(frozen=True)
class Derivation:
    """How to run the derivation: ``argv`` (the interpreter and module; append the
    derivation's own options, ``python -m derive --help``), the working folder ``cwd``
    (None: the caller's) and the package's ``folder`` (its sources)."""

    argv: tuple[str, ...]
    cwd: Path | None
    folder: Path

    def source_key(self) -> str:
        """sha256 of the derivation's sources (every .py and .in below ``folder``,
        path-ordered): what a cache of derived artifacts is keyed by."""
        h = hashlib.sha256()
        for path in sorted(self.folder.rglob("*")):
            rel = path.relative_to(self.folder)
            if path.is_file() and path.suffix in (".py", ".in") and "__pycache__" not in rel.parts:
                h.update(rel.as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
        return h.hexdigest()


def _find(name: str):
    try:
        return importlib.util.find_spec(name)
    except (ImportError, ValueError):  # a broken parent, or a module without a spec
        return None


def locate(what: str = "this") -> Derivation:
    """The derivation of this installation; DerivationUnavailable naming ``what`` needs it
    (e.g. ``"--effects"``) and what to install when it cannot run."""
    missing = [name for name in NEEDS if _find(name) is None]
    if missing:
        raise DerivationUnavailable(
            f"{what} derives the model with SymPy and CasADi, and {' and '.join(missing)} "
            f"{'is' if len(missing) == 1 else 'are'} not installed: {INSTALL}")
    spec = _find("flexjac._derive")
    if spec is not None and spec.submodule_search_locations:
        # -P: the caller's folder is not put on sys.path, so that a folder named flexjac
        # there cannot stand in for the installed package
        return Derivation((sys.executable, "-P", "-m", "flexjac._derive"), None,
                          Path(next(iter(spec.submodule_search_locations))))
    if (CHECKOUT / "derive" / "__main__.py").is_file():  # a checkout installed before the wheel had it
        return Derivation((sys.executable, "-m", "derive"), CHECKOUT, CHECKOUT / "derive")
    raise DerivationUnavailable(f"{what} needs flexjac's derivation (flexjac._derive), which this "
                                f"installation lacks: reinstall flexjac with {INSTALL}")
