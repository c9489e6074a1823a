"""Reliability of the commands (issue 9): refusals, no overwritten file, one-line errors.

Promises checked: `flexjac diagnose` refuses (exit 2, the criterion in the message) a dataset
that contradicts its sidecar or the model by orders of magnitude instead of naming an effect;
no command writes over its input, and none over an earlier output without --force
(--overwrite for `simulate`, whose --force is the tip force); model.toml cannot be injected
through the dataset's path; user mistakes (absurd sidecar numbers, --length 0, --force-max
inf, an unusable build cache, unbounded --draws / --samples) are one line `flexjac: error:`
and exit 2, never a traceback; more than MAX_ROWS rows are diagnosed on a stated subset.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import flexjac.diagnose.session as diagnose_session
from flexjac.cli.command import main
from flexjac.effects.model_file import read_model_toml

DRAWS = ["--draws", "200", "--no-plots"]


@pytest.fixture(scope="module")
def session(tmp_path_factory) -> Path:
    """A 200-sample session without a missing effect (the simulator's defaults)."""
    folder = tmp_path_factory.mktemp("session")
    assert main(["simulate-dataset", "--effect", "none", "--samples", "200", "--seed", "11",
                 "--out", str(folder)]) == 0
    return folder / "session.csv"


def copy_session(session: Path, folder: Path, *, edit_rows=None, edit_sidecar=None,
                 name: str = "d") -> Path:
    """The session copied to folder/NAME.csv (+ .json), rows and sidecar edited in place."""
    folder.mkdir(parents=True, exist_ok=True)
    with session.open() as fh:
        table = list(csv.reader(fh))
    header = table[0]
    for row in table[1:]:
        if edit_rows:
            edit_rows(header, row)
    target = folder / f"{name}.csv"
    with target.open("w", newline="") as fh:
        csv.writer(fh, lineterminator="\n").writerows(table)
    meta = json.loads(session.with_suffix(".json").read_text())
    if edit_sidecar:
        edit_sidecar(meta)
    target.with_suffix(".json").write_text(json.dumps(meta))
    return target


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def run(argv, capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.startswith("flexjac: error:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


# ------------------------------------------------------------------ 1. refuse, never name
def shift_port(header, row):
    for col in ("x_p", "y_p"):
        row[header.index(col)] = repr(float(row[header.index(col)]) + 1e6)


def scale_length(meta):
    meta["length_m"] *= 10


def tiny_noise(meta):
    meta["noise"] = {"position_m": meta["noise"]["position_m"] * 1e-3,
                     "angle_rad": meta["noise"]["angle_rad"] * 1e-3}


@pytest.mark.parametrize("edit, match", [
    ({"edit_rows": shift_port}, r"cannot diagnose: the median wrist-to-port distance is 1\.414e\+06 m"),
    ({"edit_sidecar": scale_length}, r"cannot diagnose: the median wrist-to-tip distance is "
                                     r"0\.35\d* m, 0\.1 times the length L = 3\.55 m"),
    ({"edit_sidecar": tiny_noise}, r"cannot diagnose: the paper model's held-out tip position RMS "
                                   r"is \S+ times the noise floor the sidecar's noise implies"),
])
def test_contradicting_dataset_is_refused_not_named(session, tmp_path, capsys, edit, match):
    """Port columns 1e6 m off (every row invalid), a sidecar length 10x too long, a sidecar
    noise 1000x too small: exit 2 with the criterion, no effect named, nothing written."""
    data = copy_session(session, tmp_path, **edit)
    code, out, err = run(["diagnose", data, "--out", tmp_path / "o", *DRAWS], capsys)
    assert code == 2
    assert "must" in one_error_line(err) and "named effects" not in out
    assert re.search(match, err), err
    assert not (tmp_path / "o" / "model.toml").exists()


def test_mostly_invalid_rows_are_refused():
    """Fewer than half of the rows with an equilibrium: refused with the count."""
    import numpy as np

    from flexjac.diagnose.sanity import NotDiagnosable, check_paper_fit

    valid = np.arange(100) < 30
    rms = {"tip_position_rms_m": 1e-3, "tip_angle_rms_rad": 1e-3}
    with pytest.raises(NotDiagnosable, match=r"d\.csv: cannot diagnose: .* only 30 of 100 rows"):
        check_paper_fit("d.csv", 0.355, valid, rms, rms, True)


# ------------------------------------------------------------------ 2. no overwritten file
@pytest.mark.parametrize("target", ["csv", "json"])
@pytest.mark.parametrize("force", [False, True])
def test_report_over_the_input_is_refused_even_with_force(session, tmp_path, capsys, target,
                                                          force):
    """`diagnose DATA.csv --json DATA.csv` (or DATA.json): exit 2 naming the file, before any
    work; the input is unchanged, with or without --force."""
    data = copy_session(session, tmp_path)
    victim = data if target == "csv" else data.with_suffix(".json")
    before = digest(victim)
    argv = ["diagnose", data, "--json", victim, "--out", tmp_path / "o", *DRAWS]
    code, _, err = run(argv + (["--force"] if force else []), capsys)
    assert code == 2
    assert f"{victim}: is an input of this command" in one_error_line(err)
    assert "fitting" not in err and digest(victim) == before


def test_earlier_diagnose_outputs_need_force(session, tmp_path, capsys):
    """An existing model.toml (or report) in --out is not replaced without --force."""
    data = copy_session(session, tmp_path)
    out = tmp_path / "o"
    out.mkdir()
    (out / "model.toml").write_text("# mine\n")
    code, _, err = run(["diagnose", data, "--out", out, *DRAWS], capsys)
    assert code == 2 and f"{out / 'model.toml'}: exists" in one_error_line(err)
    assert "--force" in err and (out / "model.toml").read_text() == "# mine\n"
    code, _, err = run(["diagnose", data, "--out", out, "--force", *DRAWS], capsys)
    assert code == 0, err
    assert read_model_toml(out / "model.toml").length_m == pytest.approx(0.355)


def test_simulate_csv_and_reproduce_outputs_need_force(tmp_path, capsys):
    """`simulate --csv FILE` over an existing file needs --overwrite; `reproduce` over an
    earlier run's PNG or JSON needs --force (refused before the minutes of work)."""
    trajectory = tmp_path / "t.csv"
    trajectory.write_text("keep\n")
    code, _, err = run(["simulate", "--steps", "2", "--csv", trajectory], capsys)
    assert code == 2 and f"{trajectory}: exists" in one_error_line(err)
    assert trajectory.read_text() == "keep\n"
    assert run(["simulate", "--steps", "2", "--csv", trajectory, "--overwrite"], capsys)[0] == 0
    assert trajectory.read_text().startswith("cycle,")
    out = tmp_path / "rep"
    out.mkdir()
    (out / "fig6.png").write_bytes(b"mine")
    code, _, err = run(["reproduce", "--quick", "--quiet", "--out", out], capsys)
    assert code == 2 and f"{out / 'fig6.png'}: exists" in one_error_line(err)
    (out / "fig6.png").unlink()
    summary = tmp_path / "summary.json"
    summary.write_text("{}")
    code, _, err = run(["reproduce", "--quick", "--quiet", "--out", out, "--json", summary], capsys)
    assert code == 2 and f"{summary}: exists" in one_error_line(err)
    assert summary.read_text() == "{}" and not any(out.iterdir())


# ------------------------------------------------------------------ 3. escaping
def test_dataset_path_cannot_inject_into_model_toml(session, tmp_path, capsys):
    """A folder name with a newline and a TOML effect table is recorded as an escaped string:
    model.toml names exactly the effects the report names, and its source is the path."""
    folder = tmp_path / 'x\n[[effects]]\nname = "large_deflection"\n#'
    data = copy_session(session, folder)
    out = tmp_path / "o"
    code, _, err = run(["diagnose", data, "--out", out, "--json", tmp_path / "r.json", *DRAWS],
                       capsys)
    assert code == 0, err
    report = json.loads((tmp_path / "r.json").read_text())
    text = (out / "model.toml").read_text()
    assert [e["name"] for e in tomllib.loads(text).get("effects", [])] == report["named_effects"]
    model = read_model_toml(out / "model.toml")
    assert model.source == str(data) and list(model.effects) == report["named_effects"]


# ------------------------------------------------------------------ 4. one-line errors
@pytest.mark.parametrize("edit, match", [
    (lambda m: m.update(length_m=int("1" + "0" * 400)), r"key 'length_m' .*401 digits"),
    (lambda m: m.update(length_m=1e-300), r"key 'length_m' must lie in"),
    (lambda m: m.update(ei_n_m2=1e300), r"key 'ei_n_m2' must lie in"),
])
def test_absurd_sidecar_numbers_are_one_line(session, tmp_path, capsys, edit, match):
    """Sidecar numbers with 400 digits, 1e-300 or 1e300: `flexjac: error: FILE: key ...`."""
    data = copy_session(session, tmp_path, edit_sidecar=edit)
    code, _, err = run(["diagnose", data, "--out", tmp_path / "o", *DRAWS], capsys)
    line = one_error_line(err)
    assert code == 2 and str(data.with_suffix(".json")) in line
    assert re.search(match, line), line


def test_deeply_nested_sidecar_is_one_line(session, tmp_path, capsys):
    """Deeply nested unknown keys: one line naming the sidecar, exit 2 (was RecursionError)."""
    data = copy_session(session, tmp_path)
    meta = data.with_suffix(".json").read_text()
    data.with_suffix(".json").write_text(meta[:-1] + ', "x": ' + "[" * 100000 + "]" * 100000 + "}")
    code, _, err = run(["diagnose", data, *DRAWS], capsys)
    assert code == 2 and "nested too deeply" in one_error_line(err)


@pytest.mark.parametrize("option, match", [
    (["--length", "0"], r"--length must lie in \[1e-06, 1000\] m, got 0"),
    (["--force-max", "inf"], r"--force-max must be a finite number, got inf"),
    (["--ei", "nan"], r"--ei must be a finite number"),
    (["--samples", str(10**9)], r"--samples must be <= 1000000"),
])
def test_simulate_dataset_bad_numbers_are_one_line(tmp_path, capsys, option, match):
    """`simulate-dataset --length 0`, `--force-max inf`, ... and an unbounded --samples:
    one line naming the option, exit 2, nothing written."""
    argv = ["simulate-dataset", "--effect", "none", "--samples", "10", "--seed", "1",
            "--out", tmp_path / "s", *option]
    code, _, err = run(argv, capsys)
    assert code == 2 and re.search(match, one_error_line(err))
    assert not (tmp_path / "s").exists()


def test_unbounded_draws_are_refused(session, tmp_path, capsys):
    """--draws beyond MAX_DRAWS: one line naming --draws, exit 2, before loading."""
    data = copy_session(session, tmp_path)
    code, _, err = run(["diagnose", data, "--draws", str(10**9)], capsys)
    assert code == 2 and "100 <= --draws <= 10000" in one_error_line(err)


def test_unusable_build_cache_is_named_as_the_cache(tmp_path, monkeypatch):
    """The shipped model needs no build cache (compiled at install): a command runs with an
    unusable one.  Where a cache is needed (the OSError of a path inside it, e.g. a model a
    user regenerated), the one line names the path and says it is the build cache."""
    import flexjac.cli.command as cli

    blocker = tmp_path / "file"
    blocker.write_text("")
    env = {**os.environ, "FLEXJAC_CACHE_DIR": str(blocker / "cache")}
    proc = subprocess.run([sys.executable, "-m", "flexjac.cli.command", "simulate", "--steps", "2"],
                          env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode in (0, 1), proc.stderr
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(blocker / "cache"))
    line = cli.describe_os_error(NotADirectoryError(20, "Not a directory", str(blocker / "cache")))
    assert str(blocker / "cache") in line and "build cache" in line and "FLEXJAC_CACHE_DIR" in line


# ------------------------------------------------------------------ 5. bounded cost
def test_large_dataset_is_diagnosed_on_a_stated_subset(session, tmp_path, capsys, monkeypatch):
    """Above MAX_ROWS rows, diagnose works on a seeded random subset of MAX_ROWS rows and the
    report and the table say so (how the cost stays bounded at 10^5 rows)."""
    monkeypatch.setattr(diagnose_session, "MAX_ROWS", 150)
    data = copy_session(session, tmp_path)
    code, out, err = run(["diagnose", data, "--json", tmp_path / "r.json", "--out", tmp_path / "o",
                          *DRAWS], capsys)
    assert code == 0, err
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["subsample"]["n_rows"] == 200 and report["subsample"]["n_used"] == 150
    assert report["split"]["n_train"] + report["split"]["n_test"] == 150
    assert "random subset of 150 of the 200 rows" in out


@pytest.mark.parametrize("argv, match", [
    (["simulate", "--steps", "2", "--length", "0"], r"--length must lie in \(0, 1000\] m"),
    (["simulate", "--steps", "2", "--force", "inf"], r"--force must be a finite number"),
    (["simulate", "--steps", "2", "--target", "nan", "0"], r"--target must be a finite number"),
])
def test_simulate_bad_numbers_name_the_option(capsys, argv, match):
    """`simulate` with a zero length, an infinite force or a NaN target: one line naming the
    option (was a message about the requested depth or a row and column), exit 2."""
    code, _, err = run(argv, capsys)
    assert code == 2 and re.search(match, one_error_line(err))


def test_negative_seed_names_the_option(session, tmp_path, capsys):
    """`diagnose --seed -1`: one line naming --seed (was numpy's bare message), exit 2."""
    code, _, err = run(["diagnose", copy_session(session, tmp_path), "--seed", "-1", *DRAWS], capsys)
    assert code == 2 and "--seed must be >= 0" in one_error_line(err)


def test_out_that_is_a_file_is_refused_before_work(session, tmp_path, capsys):
    """`diagnose --out FILE`: refused before any fitting (it failed after all the work)."""
    data = copy_session(session, tmp_path)
    (tmp_path / "f").write_text("mine")
    code, _, err = run(["diagnose", data, "--out", tmp_path / "f", *DRAWS], capsys)
    assert code == 2 and "--out exists and is not a folder" in one_error_line(err)
    assert "fitting" not in err and (tmp_path / "f").read_text() == "mine"
