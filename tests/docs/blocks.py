"""How the code blocks of README.md and docs/*.md are found and run (sybil parsers).

The conventions a page follows (README.md, "Docs that are tested", says them to a writer):

- a ```python block runs in one namespace per page; a block that starts with ``>>>`` is a
  doctest, its printed output checked (ELLIPSIS, NORMALIZE_WHITESPACE and sybil's NUMBER:
  a number matches to the digits written);
- a ```sh block runs in bash, line by line, each line expected to exit 0 or as its comment
  says (``# exits 1``); a ```text block right after it (nothing but blank lines between) is
  its stdout, checked as a doctest's output is;
- ``<!-- skip: next "REASON" -->`` right before a block says why it does not run here
  (sybil's skip directive; a reason is required, see test_docs.py).

Every page runs in a folder of its own, a scratch copy of the checkout: the tracked top-level
entries linked, ``.venv`` linked to the interpreter's prefix, so that ``.venv/bin/flexjac``
and a bare ``flexjac`` or ``python`` are the ones under test and every output lands in the
scratch folder, never in the checkout.
"""

from __future__ import annotations

import doctest
import os
import re
import subprocess
import sys
from collections.abc import Iterable
from pathlib import Path

from sybil import Document, Example, Region, Sybil
from sybil.evaluators.doctest import NUMBER, OutputChecker
from sybil.parsers.markdown import PythonCodeBlockParser, SkipParser

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
#: Fenced languages whose blocks are commands or code to run here.
RUNNABLE = {"python", "sh"}
#: Fenced languages that are not run: output, data, or code for another compiler (c, cpp:
#: tests/runtime/test_c_interface.py compiles the examples/c programs they are taken from).
NOT_RUN = {"", "text", "c", "cpp", "toml", "json"}
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE | NUMBER
#: Top-level entries of the checkout a page may read (linked into its scratch folder).
LINKED = ("data", "examples", "tools", "tests", "src", "derive", "generated", "benchmarks", "docs",
          "cmake", "Makefile", "pyproject.toml", "setup.py", "CMakeLists.txt", "README.md",
          "CHANGELOG.md", "LICENSE", "CITATION.cff")
BLOCK_TIMEOUT_S = 300

FENCE = re.compile(r"^```(?P<lang>[\w+-]*)[^\n]*\n(?P<body>.*?)^```[ \t]*$", re.M | re.S)
SHELL = re.compile(r"^```sh[ \t]*\n(?P<source>.*?)^```[ \t]*(?:\n|\Z)"
                   r"(?:(?:[ \t]*\n)*```text[ \t]*\n(?P<output>.*?)^```[ \t]*$)?", re.M | re.S)
EXITS = re.compile(r"#.*\bexits (\d+)\b")


def logical_lines(source: str) -> list[str]:
    """The block's commands: continuation lines joined, blank and comment-only lines dropped."""
    lines, pending = [], ""
    for raw in source.splitlines():
        pending += raw + "\n"
        if raw.endswith("\\"):
            continue
        if pending.strip() and not pending.lstrip().startswith("#"):
            lines.append(pending.rstrip("\n"))
        pending = ""
    if pending.strip():
        lines.append(pending.rstrip("\n"))
    return lines


def script(source: str) -> str:
    """bash that runs each line and stops at the first whose exit status is not the text's.

    The comment stays on the line (bash ends it at the newline); the status is restored after
    the check, so that a following ``echo $?`` prints the command's own status.
    """
    out = ["set -o pipefail"]
    for k, line in enumerate(logical_lines(source), 1):
        match = EXITS.search(line.splitlines()[-1])
        want = int(match.group(1)) if match else 0
        out += ["__s=0", "{ " + line, "} || __s=$?",
                f'if [ "$__s" -ne {want} ]; then echo "docs: command {k} exited $__s, the text '
                f'says {want}" >&2; exit 97; fi', "(exit $__s)"]
    return "\n".join([*out, "exit 0"]) + "\n"


def environment() -> dict[str, str]:
    """The caller's environment with the interpreter under test first on PATH."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env.pop("PYTHONPATH", None)
    return env


def evaluate_shell(example: Example) -> str | None:
    source, want = example.parsed
    workdir = example.namespace["__workdir__"]
    proc = subprocess.run(["bash", "-c", script(source)], cwd=workdir, env=environment(),
                          capture_output=True, text=True, timeout=BLOCK_TIMEOUT_S)
    if proc.returncode:
        return (f"exit status {proc.returncode}\n--- stdout\n{proc.stdout[-3000:]}"
                f"\n--- stderr\n{proc.stderr[-3000:]}")
    if "Traceback (most recent call last)" in proc.stderr:
        return f"a traceback on stderr:\n{proc.stderr[-3000:]}"
    if want is not None:
        checker = OutputChecker()
        if not checker.check_output(want, proc.stdout, FLAGS):
            got = doctest.Example("", proc.stdout)
            return checker.output_difference(doctest.Example("", want), got.want, FLAGS)
    return None


class ShellBlockParser:
    """```sh blocks, each with the ```text block that follows it, if any, as its stdout."""

    def __call__(self, document: Document) -> Iterable[Region]:
        for match in SHELL.finditer(document.text):
            yield Region(match.start(), match.end(), (match.group("source"), match.group("output")),
                         evaluate_shell)


SYBIL = Sybil(parsers=[SkipParser(), PythonCodeBlockParser(doctest_optionflags=FLAGS),
                       ShellBlockParser()])


def parse(page: Path) -> Document:
    return SYBIL.parse(page)


def fences(text: str) -> list[tuple[int, str, str]]:
    """(line, language, body) of every fenced block of a page."""
    return [(text.count("\n", 0, m.start()) + 1, m.group("lang"), m.group("body"))
            for m in FENCE.finditer(text)]


def make_workdir(folder: Path) -> Path:
    """A scratch copy of the checkout in folder: the LINKED entries and .venv as symlinks."""
    for name in LINKED:
        if (ROOT / name).exists():
            (folder / name).symlink_to(ROOT / name)
    (folder / ".venv").symlink_to(Path(sys.prefix))
    return folder
