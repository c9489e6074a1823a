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

from flexjac._errors import ArtifactError, BuildError, StaleBuildError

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
    except (BuildError, ArtifactError, StaleBuildError) as exc:  # the installation, not the input
        print(f"flexjac: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # a path the user gave, or the build cache: missing, not writable
        print(f"flexjac: error: {describe_os_error(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
