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

# module path -> the subcommands it registers
_SUBCOMMAND_MODULES = {
    "flexjac.info": ("info",),
    "flexjac_truth.cli": ("simulate-dataset",),
    "flexjac.reproduce.cli": ("reproduce", "simulate"),
    "flexjac.diagnose.cli": ("diagnose",),
}


#: Optional dependencies -> the extra that installs them (pyproject.toml).
_EXTRAS = {"scipy": "diagnose", "matplotlib": "diagnose", "casadi": "casadi"}


class UserError(Exception):
    """A mistake in the user's input: printed as one line, exit code 2."""


def missing_extra(exc: ModuleNotFoundError) -> str | None:
    """The one-line message for a missing optional dependency, or None if it is not one."""
    top = (exc.name or "").split(".")[0]
    if top in _EXTRAS:
        return (f"this command needs {top}, which is not installed: "
                f"pip install 'flexjac[{_EXTRAS[top]}]'")
    return None


def _unavailable(sub, commands: tuple[str, ...], message: str) -> None:
    """Subcommands whose application cannot load: each says why, exit 2."""
    def run(_args):
        raise UserError(message)

    for command in commands:
        p = sub.add_parser(command, help=f"(unavailable: {message})")
        p.add_argument("rest", nargs=argparse.REMAINDER)
        p.set_defaults(func=run)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="flexjac", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, commands in _SUBCOMMAND_MODULES.items():
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            message = missing_extra(exc)
            if message is not None:
                _unavailable(sub, commands, message)
                continue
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
    except ModuleNotFoundError as exc:
        message = missing_extra(exc)
        if message is None:
            raise
        print(f"flexjac: error: {message}", file=sys.stderr)
        return 2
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
