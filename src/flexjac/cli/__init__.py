"""The ``flexjac`` command line (:func:`main`); conventions in :mod:`flexjac.cli.conventions`."""

from flexjac.cli.command import main

__all__ = ["main"]
