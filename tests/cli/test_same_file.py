"""No command writes over its input, whatever the spelling of the path that names it.

The rule (flexjac._runtime.outputs): an output that is one of the command's inputs is refused,
even with --force, before any work; an output that exists is refused without --force.  "Is" means
the same file, not the same string: the input named through ``dir/../name``, through a
symbolic link (to the file or to its folder), through a hard link, or (on a case-insensitive
file system) in other letters.  For each command's output options: refused with one line,
exit 2, the input's bytes unchanged.

    diagnose DATA.csv --json / --out (model.toml and the plots); the sidecar and --effects
        files are inputs too;
    diagnose FOLDER (a fleet) --json;
    reproduce --out / --json (two outputs that are one file);
    info --json, simulate-dataset --out (no input: the existing file, however named, needs
        --force / --overwrite).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from flexjac.cli.command import main

SPELLINGS = ["dotdot", "symlink", "folder_symlink", "hardlink", "case"]


def _case_insensitive(folder: Path) -> bool:
    probe = folder / "CaseProbe"
    probe.write_text("")
    try:
        return (folder / "caseprobe").exists()
    finally:
        probe.unlink()


def spelled(target: Path, how: str, work: Path) -> Path:
    """Another path naming the file ``target`` (which need not exist but for a hard link and
    another case), made in ``work``."""
    work.mkdir(parents=True, exist_ok=True)
    if how == "dotdot":
        (target.parent / "sub").mkdir(exist_ok=True)
        return target.parent / "sub" / ".." / target.name
    if how == "symlink":
        link = work / f"link-{target.name}"
        link.symlink_to(target)
        return link
    if how == "folder_symlink":
        link = work / "linked-folder"
        if not link.exists():
            link.symlink_to(target.parent, target_is_directory=True)
        return link / target.name
    if how == "hardlink":
        link = work / f"hard-{target.name}"
        os.link(target, link)
        return link
    if how == "case":
        if sys.platform.startswith("linux") or not _case_insensitive(target.parent):
            pytest.skip("needs a case-insensitive file system")
        return target.parent / target.name.swapcase()
    raise AssertionError(how)


def run(argv, capsys):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def refused(code, err, *needles):
    lines = [ln for ln in err.strip().splitlines() if ln]
    assert code == 2 and len(lines) == 1 and "Traceback" not in err, (code, err)
    assert lines[0].startswith("flexjac: error: "), err
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


@pytest.fixture(scope="module")
def pristine(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("same-file-session")
    assert main(["simulate-dataset", "--effect", "none", "--samples", "120", "--seed", "5",
                 "--out", str(folder), "--quiet"]) == 0
    return folder


@pytest.fixture
def session(pristine, tmp_path) -> Path:
    """A fresh copy of a small simulated session (CSV and sidecar) per test: links are made to it."""
    folder = tmp_path / "data"
    folder.mkdir()
    for name in ("session.csv", "session.json"):
        (folder / name).write_bytes((pristine / name).read_bytes())
    return folder / "session.csv"


def _bytes(*paths):
    return [p.read_bytes() for p in paths]


@pytest.mark.parametrize("how", SPELLINGS)
@pytest.mark.parametrize("which", ["csv", "sidecar"])
def test_diagnose_json_naming_an_input_is_refused(session, tmp_path, capsys, how, which):
    """diagnose DATA.csv --json X --force, X another spelling of the CSV or its sidecar."""
    inputs = (session, session.with_suffix(".json"))
    before = _bytes(*inputs)
    target = spelled(inputs[0] if which == "csv" else inputs[1], how, tmp_path / "w")
    code, _, err = run(["diagnose", session, "--json", target, "--out", tmp_path / "out",
                        "--force", "--no-plots", "--quiet"], capsys)
    refused(code, err, "is an input")
    assert _bytes(*inputs) == before
    assert not (tmp_path / "out" / "model.toml").exists()


@pytest.mark.parametrize("how", ["symlink", "hardlink", "dotdot"])
@pytest.mark.parametrize("output", ["model.toml", "gap.png"])
def test_diagnose_out_whose_files_are_the_input_is_refused(session, tmp_path, capsys, how, output):
    """diagnose DATA.csv --out DIR --force, where DIR/model.toml (or a plot) is the CSV: by a
    link planted there, or DIR itself named through ``..``."""
    before = _bytes(session)
    out = tmp_path / "out"
    out.mkdir()
    if how == "symlink":
        (out / output).symlink_to(session)
        given = out
    elif how == "hardlink":
        os.link(session, out / output)
        given = out
    else:  # the input's own folder, spelled out/../data, and the CSV named as that output
        os.link(session, session.parent / output)
        given = out / ".." / session.parent.name
        session = session.parent / output
        session.with_suffix(".json").write_bytes(
            (session.parent / "session.json").read_bytes())
    code, _, err = run(["diagnose", session, "--out", given, "--force", "--quiet"], capsys)
    refused(code, err, "is an input")
    assert _bytes(session) == before


@pytest.mark.parametrize("how", ["dotdot", "symlink", "hardlink"])
def test_diagnose_json_naming_the_effects_file_is_refused_before_deriving(session, tmp_path,
                                                                         capsys, how):
    """diagnose DATA.csv --effects FILE --json X --force, X another name of FILE: the effects
    file is an input; refused before the derivation runs, FILE unchanged."""
    effects = tmp_path / "effects" / "mine.py"
    effects.parent.mkdir()
    effects.write_text("# the user's own effects file\n")
    before = effects.read_bytes()
    target = spelled(effects, how, tmp_path / "w")
    code, _, err = run(["diagnose", session, "--effects", effects, "--json", target,
                        "--out", tmp_path / "out", "--force", "--no-plots", "--quiet"], capsys)
    refused(code, err, "is an input")
    assert effects.read_bytes() == before


@pytest.mark.parametrize("how", ["dotdot", "symlink", "hardlink"])
def test_a_fleet_json_naming_an_input_is_refused(pristine, tmp_path, capsys, how):
    """diagnose FOLDER --json X --force, X another name of one session's CSV."""
    folder = tmp_path / "fleet"
    folder.mkdir()
    for stem in ("a", "b"):
        for ext in ("csv", "json"):
            (folder / f"{stem}.{ext}").write_bytes((pristine / f"session.{ext}").read_bytes())
    before = _bytes(folder / "a.csv", folder / "b.json")
    target = spelled(folder / "a.csv", how, tmp_path / "w")
    code, _, err = run(["diagnose", folder, "--json", target, "--out", tmp_path / "out",
                        "--force", "--no-plots", "--jobs", "1", "--quiet"], capsys)
    refused(code, err, "is an input")
    assert _bytes(folder / "a.csv", folder / "b.json") == before
    target = spelled(folder / "b.json", how if how != "dotdot" else "symlink", tmp_path / "w2")
    code, _, err = run(["diagnose", folder, "--json", target, "--out", tmp_path / "out",
                        "--force", "--no-plots", "--jobs", "1", "--quiet"], capsys)
    refused(code, err, "is an input")
    assert _bytes(folder / "a.csv", folder / "b.json") == before


@pytest.mark.parametrize("how", ["dotdot", "symlink", "folder_symlink"])
@pytest.mark.parametrize("three_d", [False, True])
@pytest.mark.parametrize("earlier", [True, False])
def test_reproduce_json_naming_one_of_its_figures_is_refused(tmp_path, capsys, how, three_d,
                                                             earlier):
    """reproduce --out DIR --json X --force, X another name of one of the files DIR gets (a
    figure's CSV, from an earlier run or not yet written): one file written twice; refused
    before any work."""
    out = tmp_path / "out"
    out.mkdir()
    name = "fig7_3d.csv" if three_d else "fig6.csv"
    if earlier:
        (out / name).write_text("an earlier figure\n")
    target = spelled(out / name, how, tmp_path / "w")
    argv = ["reproduce", "--out", out, "--json", target, "--force", "--quick", "--quiet"]
    code, _, err = run(argv + (["--3d"] if three_d else []), capsys)
    refused(code, err, "written twice")
    if earlier:
        assert (out / name).read_text() == "an earlier figure\n"
    else:
        assert not (out / name).exists()
    assert not (out / "fig7.png").exists() and not (out / "summary.json").exists()


@pytest.mark.parametrize("how", SPELLINGS)
def test_info_json_naming_an_existing_file_needs_force(tmp_path, capsys, how):
    """info --json X, X another name of an existing file: refused without --force, unchanged."""
    victim = tmp_path / "data" / "data.csv"
    victim.parent.mkdir()
    victim.write_text("a dataset\n")
    target = spelled(victim, how, tmp_path / "w")
    code, _, err = run(["info", "--json", target], capsys)
    refused(code, err, "exists", "--force")
    assert victim.read_text() == "a dataset\n"


@pytest.mark.parametrize("how", ["dotdot", "folder_symlink"])
def test_simulate_dataset_out_naming_an_existing_dataset_needs_overwrite(pristine, tmp_path, capsys,
                                                                        how):
    """simulate-dataset --out D, D another name of a folder holding the dataset: refused without
    --overwrite, the dataset unchanged."""
    folder = tmp_path / "data"
    folder.mkdir()
    for name in ("session.csv", "session.json"):
        (folder / name).write_bytes((pristine / name).read_bytes())
    before = _bytes(folder / "session.csv", folder / "session.json")
    given = spelled(folder / "session.csv", how, tmp_path / "w").parent
    code, _, err = run(["simulate-dataset", "--effect", "none", "--samples", "10", "--seed", "1",
                        "--out", given, "--quiet"], capsys)
    refused(code, err, "refusing to overwrite")
    assert _bytes(folder / "session.csv", folder / "session.json") == before
