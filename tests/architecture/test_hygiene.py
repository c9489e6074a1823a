"""The project's own files agree with what it declares (issue 10, item 5): the LICENSE is the
licence pyproject.toml names, CITATION.cff cites the paper and this version, CHANGELOG.md
has the released version and an Unreleased section, docs link the in-repository dataset
format, and py.typed ships (the wheel itself: tests/support/wheel_smoke.py)."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import flexjac

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_license_file_is_the_declared_bsd_3_clause():
    text = (ROOT / "LICENSE").read_text()
    assert PYPROJECT["project"]["license"] == "BSD-3-Clause"
    assert text.startswith("BSD 3-Clause License")
    assert "Copyright (c) " in text and "the flexjac developers" in text
    assert "Neither the name of the copyright holder" in text  # the third clause


def test_citation_cites_the_paper_and_this_version():
    text = (ROOT / "CITATION.cff").read_text()
    assert re.search(r"^cff-version: 1\.2\.0$", text, flags=re.M)
    assert f"\nversion: {flexjac.__version__}\n" in text
    assert PYPROJECT["project"]["version"] == flexjac.__version__
    assert re.search(r"^preferred-citation:\n(  .*\n)*  title: \"Model-Based Error Correction for "
                     r"Flexible Robotic Surgical Instruments\"", text, flags=re.M)
    assert "\t" not in text  # YAML: no tabs


def test_changelog_has_unreleased_and_the_current_version():
    headings = re.findall(r"^## \[([^\]]+)\]", (ROOT / "CHANGELOG.md").read_text(), flags=re.M)
    assert headings[0] == "Unreleased" and flexjac.__version__ in headings


def test_dataset_format_is_documented_in_the_repository():
    """The README and docs point at docs/dataset-format.md, not outside the repository."""
    readme = (ROOT / "README.md").read_text()
    assert "docs/dataset-format.md" in readme and "shared/spec" not in readme
    doc = (ROOT / "docs" / "dataset-format.md").read_text()
    from flexjac.dataset import REQUIRED_COLUMNS

    for column in (*REQUIRED_COLUMNS, "sample", "split", "length_m", "ei_n_m2", "noise"):
        assert f"`{column}`" in doc, column


def test_py_typed_is_package_data():
    assert (ROOT / "src" / "flexjac" / "py.typed").is_file()
    assert '"py.typed"' in (ROOT / "setup.py").read_text()


def test_every_mutation_of_make_mutation_still_finds_its_source_text():
    """Project promise (tests are specifications, checked by `make mutation`): each mutation's
    old text occurs exactly once in its file, so that a refactor which moves the code shows up
    here at CI time rather than as an ERROR in the slow mutation run (three had gone stale);
    and each test file it runs exists (pytest fails on a missing file, which the mutation run
    would count as a kill)."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location("_flexjac_tools_mutation",
                                                  ROOT / "tools" / "mutation.py")
    mutation = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mutation  # its dataclasses look their module up there
    spec.loader.exec_module(mutation)
    stale = [(m.id, m.file, (ROOT / m.file).read_text().count(m.old)) for m in mutation.MUTATIONS
             if (ROOT / m.file).read_text().count(m.old) != 1]
    assert not stale, f"mutations whose old text is not found exactly once (id, file, count): {stale}"
    missing = [(m.id, test) for m in mutation.MUTATIONS for test in m.tests if not (ROOT / test).is_file()]
    assert not missing, f"mutations whose test files do not exist (id, file): {missing}"
