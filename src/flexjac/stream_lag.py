"""Moved to :mod:`flexjac.effects.stream_lag`; this name works for one release (CHANGELOG.md)."""

from flexjac._runtime.shim import moved

moved(__name__, "flexjac.effects.stream_lag")
