"""Moved to :mod:`flexjac.casadi`; this name works for one release (CHANGELOG.md)."""

from flexjac._runtime.shim import moved

moved(__name__, "flexjac.casadi")
