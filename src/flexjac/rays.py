"""Moved to :mod:`flexjac.planar.rays`; this name works for one release (CHANGELOG.md)."""

from flexjac._runtime.shim import moved

moved(__name__, "flexjac.planar.rays")
