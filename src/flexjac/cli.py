"""The ``flexjac`` command line.

Each application registers its own subcommand from a small parser module
(``register(subparsers)`` adds a parser whose ``func(args) -> int`` runs it); the
parser modules import nothing heavy, and ``func`` imports the application, so that
``--help`` costs no scipy, matplotlib or casadi.  Conventions, the same for every
command (tests/test_cli_conventions.py checks each):

- results on stdout; progress and messages on stderr; ``--quiet`` drops the progress;
- ``--json FILE`` writes the machine-readable result to FILE, ``--json -`` to stdout
  (and then nothing else goes to stdout);
- exit codes: 0 ok, 1 a finding (``simulate``: the closed loop diverged or left the model),
  2 a user error (one line ``flexjac: error: ...``, never a traceback), 141 when the
  reader of stdout went away (``flexjac info | head -1``), 130 on Ctrl-C.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import json
import os
import sys
from pathlib import Path

from flexjac._errors import ArtifactError, BuildError, StaleBuildError

# parser module -> (its subcommands, the application module they run, the optional
# dependencies the application needs).  Only the parser modules are imported to build the
# parser; the rest is checked with find_spec, which imports nothing.
_SUBCOMMAND_MODULES = {
    "flexjac.info": (("info",), "flexjac.info", ()),
    "flexjac_truth.cli": (("simulate-dataset",), "flexjac_truth.sessions", ()),
    "flexjac.commands.reproduce": (("reproduce", "simulate"), "flexjac.reproduce",
                                   ("scipy", "matplotlib")),
    "flexjac.commands.diagnose": (("diagnose",), "flexjac.diagnose", ("scipy", "matplotlib")),
}

#: Optional dependencies -> the extra that installs them (pyproject.toml).
_EXTRAS = {"scipy": "diagnose", "matplotlib": "diagnose", "casadi": "casadi"}

EXIT_OK, EXIT_FINDING, EXIT_USAGE = 0, 1, 2
# what a shell reports for a process ended by SIGPIPE (128 + 13); not 1, which means a finding
EXIT_PIPE = 141


class UserError(ValueError):
    """A mistake in the user's input: printed as one line, exit code 2.  A ValueError, so
    that it is caught the same when this module also runs as ``python -m flexjac.cli``
    (where it exists twice, as __main__ and as flexjac.cli)."""


class _UsageError(Exception):
    """argparse refused the command line (raised instead of argparse's exit)."""


class _Parser(argparse.ArgumentParser):
    """argparse, but a refused command line is one line and exit code 2 from main (argparse
    itself prints the whole usage, several lines for simulate-dataset, and calls sys.exit,
    which in-process callers of main() would have to catch).  Subparsers inherit the class."""

    def error(self, message: str):
        raise _UsageError(f"{message} (see '{self.prog} --help')")


def missing_extra(exc: ModuleNotFoundError) -> str | None:
    """The one-line message for a missing optional dependency, or None if it is not one."""
    top = (exc.name or "").split(".")[0]
    return _extra_message(top) if top in _EXTRAS else None


def _extra_message(top: str) -> str:
    return (f"this command needs {top}, which is not installed: "
            f"pip install 'flexjac[{_EXTRAS[top]}]'")


def add_quiet(parser: argparse.ArgumentParser) -> None:
    """``--quiet``: the same option and words on every command."""
    parser.add_argument("--quiet", "-q", action="store_true",
                        help="no progress lines or messages on stderr (errors still show)")


def add_json(parser: argparse.ArgumentParser, what: str, *, default_note: str = "") -> None:
    """``--json FILE``: the same meaning on every command that has it (``-``: stdout)."""
    parser.add_argument("--json", metavar="FILE", default=None,
                        help=f"write {what} as JSON to FILE ('-' for stdout){default_note}")


def json_to_stdout(args: argparse.Namespace) -> bool:
    """True if ``--json -`` asked for the JSON on stdout (then stdout carries nothing else)."""
    return getattr(args, "json", None) == "-"


def write_json(obj, dest: str | Path) -> None:
    """``obj`` as indented JSON to the file ``dest``, or to stdout for ``-``."""
    text = json.dumps(obj, indent=1) + "\n"
    if str(dest) == "-":
        sys.stdout.write(text)
        return
    path = Path(dest)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def messenger(args: argparse.Namespace, prefix: str):
    """A function printing one progress line to stderr, or doing nothing under --quiet."""
    if getattr(args, "quiet", False):
        return lambda _message: None
    return lambda message: print(f"{prefix}: {message}", file=sys.stderr, flush=True)


def _unavailable(sub, commands: tuple[str, ...], message: str) -> None:
    """Subcommands whose application cannot load: each says why, exit 2."""
    def run(_args):
        raise UserError(message)

    for command in commands:
        p = sub.add_parser(command, help=f"(unavailable: {message})", description=message)
        # whatever options follow are left over (parse_known_args in _run), not refused as
        # unknown: the message to show is which extra to install
        p.set_defaults(func=run, unavailable=True)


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


def _installed(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:  # a parent package is missing
        return False


def build_parser() -> argparse.ArgumentParser:
    """The whole parser; imports the small parser modules only (see the module docstring)."""
    import flexjac

    parser = _Parser(
        prog="flexjac", description="Model-based Jacobian correction for flexible instruments "
        "steered through a port: the paper's evaluation, closed-loop runs, dataset diagnosis.",
        epilog="Exit codes: 0 ok, 1 a finding (e.g. simulate: the loop diverged), "
        "2 a user error.  'flexjac COMMAND --help' for each command.")
    parser.add_argument("--version", action="version", version=f"flexjac {flexjac.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (commands, application, needs) in _SUBCOMMAND_MODULES.items():
        if not _installed(application):
            continue  # that application is not part of this build
        missing = [top for top in needs if not _installed(top)]
        if missing:
            _unavailable(sub, commands, _extra_message(missing[0]))
            continue
        importlib.import_module(name).register(sub)
    return parser


def _run(argv: list[str] | None) -> int:
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra and not getattr(args, "unavailable", False):
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
    except _UsageError as exc:
        print(f"flexjac: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except SystemExit as exc:  # --help, --version: argparse printed them
        return int(exc.code or 0)
    if not getattr(args, "func", None):
        print("flexjac: error: give a COMMAND ('flexjac --help' lists them)", file=sys.stderr)
        return EXIT_USAGE
    try:
        return int(args.func(args) or 0)
    except ModuleNotFoundError as exc:
        message = missing_extra(exc)
        if message is None:
            raise
        print(f"flexjac: error: {message}", file=sys.stderr)
        return EXIT_USAGE
    except ValueError as exc:  # UserError, and the applications' refusals (all ValueErrors)
        print(f"flexjac: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except (BuildError, ArtifactError, StaleBuildError) as exc:  # the installation, not the input
        print(f"flexjac: error: {exc}", file=sys.stderr)
        return EXIT_USAGE


def main(argv: list[str] | None = None) -> int:
    """Run ``flexjac`` with ``argv`` (default: sys.argv[1:]); returns the exit code."""
    try:
        code = _run(argv)
        sys.stdout.flush()  # inside the try: a closed pipe shows here, not at exit
        return code
    except BrokenPipeError:
        # The reader went away (`flexjac info | head -1`): end quietly.  Python's documented
        # recipe (library/signal.html, "Note on SIGPIPE"): point stdout at devnull so that
        # the interpreter's final flush cannot raise a second time.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_PIPE
    except OSError as exc:  # a path the user gave, or the build cache: missing, not writable
        print(f"flexjac: error: {describe_os_error(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
