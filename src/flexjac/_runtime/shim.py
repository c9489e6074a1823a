"""Old import paths that keep working for one release (CHANGELOG.md lists them).

A shim module puts the module it moved to in its own place in ``sys.modules``, so that every
name of the new module, private ones included, is what the old path gives, with a
DeprecationWarning naming the new path."""

from __future__ import annotations

import importlib
import sys
import warnings


def moved(old: str, new: str) -> None:
    """Make ``import old`` give the module ``new`` (and say so once, as a DeprecationWarning)."""
    warnings.warn(f"{old} moved to {new}; the old name goes in the next release",
                  DeprecationWarning, stacklevel=3)
    sys.modules[old] = importlib.import_module(new)
