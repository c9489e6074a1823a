"""Moved to :mod:`flexjac.effects.model_file`; this name works for one release (CHANGELOG.md)."""

from flexjac._runtime.shim import moved

moved(__name__, "flexjac.effects.model_file")
