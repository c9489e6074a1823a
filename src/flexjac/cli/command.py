"""The ``flexjac`` command line.

Each application registers its own subcommand from a small parser module
(``register(subparsers)`` adds a parser whose ``func(args) -> int`` runs it); the
parser modules import nothing heavy, and ``func`` imports the application, so that
``--help`` costs no scipy, matplotlib or casadi.  Conventions, the same for every
command (tests/cli/test_conventions.py checks each):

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
import os
import sys
from typing import NoReturn

from flexjac._runtime.errors import (
    ArtifactError,
    BuildError,
    MissingExtraError,
    StaleBuildError,
    interrupted,
)
from flexjac.cli.conventions import (
    EXIT_INTERRUPT,
    EXIT_PIPE,
    EXIT_USAGE,
    UserError,
    _extra_message,
    describe_os_error,
    missing_extra,
)

# parser module -> (its subcommands, the application module they run, the optional
# dependencies the application needs).  Only the parser modules are imported to build the
# parser; the rest is checked with find_spec, which imports nothing.
_SUBCOMMAND_MODULES = {
    "flexjac.cli.info": (("info",), "flexjac.cli.info", ()),
    "flexjac_truth.cli": (("simulate-dataset",), "flexjac_truth.sessions", ()),
    "flexjac.cli.reproduce": (("reproduce", "simulate"), "flexjac.reproduce",
                                   ("scipy", "matplotlib")),
    "flexjac.cli.diagnose": (("diagnose",), "flexjac.diagnose", ("scipy", "matplotlib")),
    "flexjac.cli.regenerate": (("regenerate",), "flexjac.cli.regenerate_run", ()),
}

class _UsageError(Exception):
    """argparse refused the command line (raised instead of argparse's exit)."""


class _Parser(argparse.ArgumentParser):
    """argparse, but a refused command line is one line and exit code 2 from main (argparse
    itself prints the whole usage, several lines for simulate-dataset, and calls sys.exit,
    which in-process callers of main() would have to catch).  Subparsers inherit the class."""

    def error(self, message: str):
        raise _UsageError(f"{message} (see '{self.prog} --help')")


def _unavailable(sub, commands: tuple[str, ...], message: str) -> None:
    """Subcommands whose application cannot load: each says why, exit 2."""
    def run(_args):
        raise UserError(message)

    for command in commands:
        p = sub.add_parser(command, help=f"(unavailable: {message})", description=message)
        # whatever options follow are left over (parse_known_args in _run), not refused as
        # unknown: the message to show is which extra to install
        p.set_defaults(func=run, unavailable=True)


def _installed(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:  # a parent package is missing
        return False


def build_parser() -> argparse.ArgumentParser:
    """The whole parser; imports the small parser modules only (see the module docstring)."""
    from flexjac._runtime.constants import VERSION as __version__

    parser = _Parser(
        prog="flexjac", description="Model-based Jacobian correction for flexible instruments "
        "steered through a port: the paper's evaluation, closed-loop runs, dataset diagnosis.",
        epilog="Exit codes: 0 ok, 1 a finding (e.g. simulate: the loop diverged), "
        "2 a user error.  'flexjac COMMAND --help' for each command.")
    parser.add_argument("--version", action="version", version=f"flexjac {__version__}")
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
    except (BuildError, ArtifactError, StaleBuildError, MissingExtraError) as exc:  # the installation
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
        return EXIT_INTERRUPT
    except ImportError as exc:
        if interrupted(exc):  # Ctrl-C inside an extension module's init: "initialization failed"
            return EXIT_INTERRUPT
        if str(exc).startswith("FLEXJAC_SIMD="):  # a compiled part refused the setting
            from flexjac._runtime.build import simd_error

            print(f"flexjac: error: {simd_error(str(exc))}", file=sys.stderr)
            return EXIT_USAGE
        raise


def entry() -> NoReturn:
    """The ``flexjac`` program (console script, ``python -m flexjac``): :func:`main`, then exit.

    After a Ctrl-C the process ends at once with 130 (its streams flushed) instead of
    finalizing the interpreter: finalization with an interrupted import (a C extension half
    initialized) could abort ("Fatal Python error ... finalizing", exit 134), and CPython
    turns the exit status into death by SIGINT when the interrupt hit code it ran through
    PyRun_String during an import, even though main() caught it.  A Ctrl-C that CPython would
    swallow (one landing in an import's cleanup callback) ends it with 130 too
    (flexjac._runtime.errors.exit_on_swallowed_interrupt).  In-process callers use main(),
    which returns 130.
    """
    from flexjac._runtime.errors import exit_on_swallowed_interrupt

    exit_on_swallowed_interrupt(EXIT_INTERRUPT)
    code = main()
    if code == EXIT_INTERRUPT:
        hard_exit(EXIT_INTERRUPT)
    sys.exit(code)


def hard_exit(code: int) -> NoReturn:
    """Flush stdout and stderr (a reader gone away is ignored), then end with ``code`` without
    finalizing the interpreter."""
    from flexjac._runtime.errors import flush_streams

    flush_streams()
    os._exit(code)


if __name__ == "__main__":
    entry()
