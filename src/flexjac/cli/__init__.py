"""The ``flexjac`` command line (:func:`main`; :func:`entry`, the program); conventions in
:mod:`flexjac.cli.conventions`."""

from flexjac.cli.command import entry, main

__all__ = ["entry", "main"]
