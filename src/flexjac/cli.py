"""The ``flexjac`` command line.

Each application registers its own subcommand from its own module
(``register(subparsers)`` adds a parser whose ``func(args) -> int`` runs
it), so no module here knows the others.  A user mistake is reported as
``flexjac: error: ...`` with exit code 2, never as a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# module path -> registers one or more subcommands
_SUBCOMMAND_MODULES = (
    "flexjac.info",
    "flexjac_truth.cli",
    "flexjac.reproduce.cli",
    "flexjac.diagnose.cli",
)


class UserError(Exception):
    """A mistake in the user's input: printed as one line, exit code 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="flexjac", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _SUBCOMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name and name.startswith(exc.name):
                continue  # that application is not part of this build
            raise
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except (UserError, ValueError) as exc:
        print(f"flexjac: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # a path the user gave: missing, not a folder, not writable
        where = f": {exc.filename}" if exc.filename else ""
        print(f"flexjac: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
