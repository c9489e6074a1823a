"""The ``flexjac`` command line.

Each application registers its own subcommand from its own module
(``register(subparsers)`` adds a parser whose ``func(args) -> int`` runs
it), so no module here knows the others.  A user mistake is reported as
``flexjac: error: ...`` with exit code 2, never as a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from pathlib import Path

# module path -> registers one or more subcommands
_SUBCOMMAND_MODULES = (
    "flexjac.info",
    "flexjac_truth.cli",
    "flexjac.reproduce.cli",
    "flexjac.diagnose.cli",
)


class UserError(Exception):
    """A mistake in the user's input: printed as one line, exit code 2."""


def _cache_folder() -> Path | None:
    try:
        from flexjac._build import cache_dir
    except Exception:  # the CLI must report the first error, not a second one
        return None
    return Path(os.path.abspath(cache_dir()))


def describe_os_error(exc: OSError) -> str:
    """One line naming the path and, for the compiled library's build cache (where a bare
    "Not a directory" never said it was the cache), what the path was for."""
    reason = exc.strerror or str(exc)
    paths = [Path(os.path.abspath(f)) for f in (exc.filename, exc.filename2) if f]
    cache = _cache_folder()
    for path in paths:
        if cache is not None and (path.is_relative_to(cache) or cache.is_relative_to(path)):
            source = "FLEXJAC_CACHE_DIR" if os.environ.get("FLEXJAC_CACHE_DIR") else "default"
            return (f"{path}: {reason} (the build cache for the compiled library, {cache}, "
                    f"{source}; set FLEXJAC_CACHE_DIR to a writable folder)")
    return f"{paths[0]}: {reason}" if paths else reason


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
    except OSError as exc:  # a path the user gave, or the build cache: missing, not writable
        print(f"flexjac: error: {describe_os_error(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
