"""The conventions every ``flexjac`` command shares (the ``flexjac.cli`` module docstring lists
them): the exit codes, the one-line user error, ``--quiet`` and ``--json``, progress lines, the
message for a missing extra and for an OS error."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from flexjac._runtime.outputs import describe_os_error  # noqa: F401  (re-exported)

#: Optional dependencies -> the extra that installs them (pyproject.toml).
_EXTRAS = {"scipy": "diagnose", "matplotlib": "diagnose", "casadi": "casadi"}

EXIT_OK, EXIT_FINDING, EXIT_USAGE = 0, 1, 2
# what a shell reports for a process ended by SIGPIPE (128 + 13); not 1, which means a finding
EXIT_PIPE = 141
# Ctrl-C: what a shell reports for a process ended by SIGINT (128 + 2)
EXIT_INTERRUPT = 130


class UserError(ValueError):
    """A mistake in the user's input: printed as one line, exit code 2.  A ValueError, so
    that it is caught the same when this module also runs as ``python -m flexjac.cli.command``
    (where it exists twice, as __main__ and as flexjac.cli.command)."""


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
    from flexjac._runtime.outputs import write_text

    path = Path(dest)
    path.parent.mkdir(parents=True, exist_ok=True)  # as every command makes its output folder
    write_text(path, text)


def messenger(args: argparse.Namespace, prefix: str):
    """A function printing one progress line to stderr, or doing nothing under --quiet."""
    if getattr(args, "quiet", False):
        return lambda _message: None
    return lambda message: print(f"{prefix}: {message}", file=sys.stderr, flush=True)
