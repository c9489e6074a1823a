"""Every runnable code block of README.md and docs/*.md runs, and prints what the text shows.

The user promise: a command or a snippet copied from the docs works as written, and an output
the docs show is the output one gets.  The conventions (```python, doctest ``>>>``, ```sh with
a ```text block for its stdout, ``<!-- skip: next "REASON" -->``) are in tests/docs/blocks.py.
A page added to docs/ is picked up by the glob; a block in a language the collector does not
know, a runnable block it does not collect, a skip without a reason or a command in an
indented (unfenced) block fails test_every_block_runs_or_says_why.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
from sybil.evaluators.skip import Skipper

from tests.docs.blocks import FENCE, NOT_RUN, PAGES, ROOT, RUNNABLE, make_workdir, parse

DOCUMENTS = {page: parse(page) for page in PAGES}
#: An indented code line that is a command: commands belong in a fenced ```sh block.
INDENTED_COMMAND = re.compile(r"^(?: {4}|\t)(?:\.venv/bin/|make |flexjac |python |pip |\$ )", re.M)
#: A block whose first line is a command, as in a fence without a language.
COMMAND = re.compile(r"(?:\.venv/bin/|make |flexjac |python |pip |\$ )")


def skip_reason(parsed) -> str:
    """The reason of a ``skip: next "REASON"`` directive, or '' when it has none."""
    action, reason = parsed
    if action != "next" or not reason:
        return ""
    try:
        value = ast.literal_eval(reason.strip())
    except (ValueError, SyntaxError):
        return ""
    return value.strip() if isinstance(value, str) else ""


def collected():
    """(page, examples, reason) of every runnable fenced block; reason says why it is skipped.

    One test per block: a doctest block is several sybil examples, run in order.  A skip
    directive covers the first fenced block after it.
    """
    out = []
    for page, document in DOCUMENTS.items():
        examples = list(document)
        skips = [e for e in examples if isinstance(e.region.evaluator, Skipper)]
        previous_end = 0
        for match in FENCE.finditer(document.text):
            inside = [e for e in examples if match.start() <= e.start < match.end()
                      and not isinstance(e.region.evaluator, Skipper)]
            before = [s for s in skips if previous_end <= s.start < match.start()]
            previous_end = match.end()
            if not inside:
                continue
            reason = skip_reason(before[-1].parsed) if before else None
            out.append(pytest.param(page, inside, reason,
                                    id=f"{page.relative_to(ROOT)}:{inside[0].line}"))
    return out


ITEMS = collected()


@pytest.fixture(scope="session")
def workdirs(tmp_path_factory):
    """One scratch copy of the checkout per page (tests/docs/blocks.py, make_workdir)."""
    made: dict[Path, Path] = {}

    def get(page: Path) -> Path:
        if page not in made:
            made[page] = make_workdir(tmp_path_factory.mktemp(f"docs-{page.stem}"))
        return made[page]

    return get


@pytest.mark.parametrize(("page", "examples", "reason"), ITEMS)
def test_block(page, examples, reason, workdirs, monkeypatch):
    """The block runs as the page shows it (its output, its exit status), or the page says why
    it does not run here."""
    if reason is not None:
        pytest.skip(reason)
    workdir = workdirs(page)
    monkeypatch.chdir(workdir)
    for example in examples:
        example.namespace["__workdir__"] = workdir
        example.evaluate()


def test_every_block_runs_or_says_why():
    """Every fenced block is in a known language; every ```python and ```sh block is collected
    and either runs or follows a skip directive with its reason; no command hides in an
    indented block, where the collector would not see it."""
    problems = []
    for page, document in DOCUMENTS.items():
        name, text = page.relative_to(ROOT), document.text
        examples = list(document)
        starts = [e.start for e in examples if not isinstance(e.region.evaluator, Skipper)]
        for match in FENCE.finditer(text):
            line, lang = text.count("\n", 0, match.start()) + 1, match.group("lang")
            if lang not in RUNNABLE | NOT_RUN:
                problems.append(f"{name}:{line}: ```{lang} is neither run ({sorted(RUNNABLE)}) "
                                f"nor known not to be ({sorted(NOT_RUN)})")
            elif lang in RUNNABLE and not any(match.start() <= s < match.end() for s in starts):
                problems.append(f"{name}:{line}: ```{lang} block not collected")
            elif lang in ("", "text") and COMMAND.match(match.group("body")):
                problems.append(f"{name}:{line}: a command in a ```{lang} block (label it ```sh)")
        for example in examples:
            if isinstance(example.region.evaluator, Skipper):
                if not skip_reason(example.parsed):
                    problems.append(f"{name}:{example.line}: a skip needs `next` and a quoted "
                                    f'reason: <!-- skip: next "why" -->')
                following = [m for m in FENCE.finditer(text) if m.start() >= example.end]
                if not following or following[0].group("lang") not in RUNNABLE:
                    problems.append(f"{name}:{example.line}: the skip is not followed by a "
                                    "runnable block")
        outside = FENCE.sub("", text)
        for match in INDENTED_COMMAND.finditer(outside):
            snippet = outside[match.start():outside.find("\n", match.start())].strip()
            problems.append(f"{name}: an indented command (fence it as ```sh): {snippet}")
    assert not problems, "\n".join(problems)


def test_the_pages_have_examples_that_run():
    """The collection finds the README's examples and runs most of them (a collector that
    silently found nothing, or skipped everything, would pass forever)."""
    readme = [p for p in ITEMS if p.values[0] == ROOT / "README.md"]
    assert len(readme) >= 8
    assert sum(p.values[2] is None for p in ITEMS) >= 10


WRONG = '''
```sh
echo 41
```

```text
42
```

```sh
false   # exits 0
```

```python
>>> 6 * 7
41
```

```sh
printf '0.12345 tail\\n'
```

```text
0.1235 tail
```
'''


def test_a_wrong_output_or_exit_status_fails(tmp_path, monkeypatch):
    """The collector is not vacuous: a ```text block that is not the command's stdout, a line
    whose exit status differs from its comment and a doctest with the wrong output each fail;
    a number matches to the digits written (sybil's NUMBER)."""
    page = tmp_path / "page.md"
    page.write_text(WRONG)
    monkeypatch.chdir(tmp_path)
    examples = list(parse(page))
    assert len(examples) == 4
    outcomes = []
    for example in examples:
        example.namespace["__workdir__"] = tmp_path
        try:
            example.evaluate()
            outcomes.append("ok")
        except AssertionError as failure:
            outcomes.append(str(failure))
    assert "42" in outcomes[0] and "41" in outcomes[0]
    assert "command 1 exited 1, the text says 0" in outcomes[1]
    assert "Expected:" in outcomes[2]
    assert outcomes[3] == "ok"
