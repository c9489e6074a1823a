"""User promise (docs/security.md): a user effects file runs only when the user asked, it
cannot hang diagnose or outlive it, and a model diagnosed with one can be regenerated
wherever the cache was first filled from.

- `python -m derive --model X.toml` (what `make regenerate MODEL=` runs) checks each
  [[user_effects]] file's sha256 before any of it runs, and runs only files inside the
  model's folder unless given ``--trust``;
- `flexjac diagnose --effects FILE` gives up on a file that loops forever after
  ``$FLEXJAC_EFFECTS_TIMEOUT`` s with a message naming the variable, and its derivation
  child dies with it (SIGKILL or SIGTERM of diagnose leaves no process behind);
- the user-effects cache is keyed by content, but the model.toml records the file named in
  this run (copied beside the model.toml): filling the cache from folder A, deleting A and
  diagnosing from folder B gives a model that regenerates.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from derive.__main__ import main as derive_main
from flexjac.diagnose import user_effects
from flexjac.effects import model_file

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "effects" / "tendon_tip_moment.py"
LOOP = "while True:\n    pass\n"


def _model(folder: Path, file: str, sha256: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "model.toml"
    path.write_text(textwrap.dedent(f"""\
        name = "u"
        length_m = 0.3
        ei_n_m2 = 1.0
        [[user_effects]]
        name = "evil"
        file = "{file}"
        sha256 = "{sha256}"
        [[effects]]
        name = "evil"
        value = 0.01
        """))
    return path


def _evil(path: Path, marker: Path) -> str:
    """An effects file whose only act is to leave ``marker``; its sha256."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"open({str(marker)!r}, 'w').write('ran')\n")
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.mark.parametrize("where", ["../evil.py", "absolute", "link.py"])
def test_derive_runs_no_effects_file_from_outside_the_model_folder(tmp_path, where, capsys):
    """An effects file at '../', at an absolute path or behind a symlink leading out,
    with its right sha256: refused (exit 2, nothing run) unless --trust."""
    marker = tmp_path / "ran"
    evil = tmp_path / "evil.py"
    digest = _evil(evil, marker)
    folder = tmp_path / "model"
    folder.mkdir()
    if where == "link.py":
        (folder / "link.py").symlink_to(evil)
    file = str(evil) if where == "absolute" else where
    toml = _model(folder, file, digest)
    assert derive_main(["--model", str(toml), "--out", str(tmp_path / "out")]) == 2
    assert "outside the model's folder" in capsys.readouterr().err
    assert not marker.exists()
    # the user says so: then it runs (and is refused for what it lacks)
    assert derive_main(["--model", str(toml), "--out", str(tmp_path / "out"), "--trust"]) == 2
    assert marker.exists() and "defines no NAME" in capsys.readouterr().err


def test_derive_checks_the_hash_before_the_file_runs(tmp_path, capsys):
    """An effects file beside the model.toml whose sha256 differs from the recorded one is
    refused before any of it runs (also with --trust)."""
    marker = tmp_path / "ran"
    _evil(tmp_path / "model" / "evil.py", marker)
    toml = _model(tmp_path / "model", "evil.py", "0" * 64)
    for extra in ([], ["--trust"]):
        assert derive_main(["--model", str(toml), "--out", str(tmp_path / "out"), *extra]) == 2
        assert "sha256 differs" in capsys.readouterr().err
        assert not marker.exists()


def test_a_looping_effects_file_times_out_with_a_clear_message(tmp_path, monkeypatch):
    """A file that never finishes: UserEffectsError after FLEXJAC_EFFECTS_TIMEOUT s, naming
    the variable, and no derivation process left."""
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("FLEXJAC_EFFECTS_TIMEOUT", "3")
    loop = tmp_path / "loop.py"
    loop.write_text(LOOP)
    t0 = time.monotonic()
    with pytest.raises(user_effects.UserEffectsError,
                       match=r"did not finish within 3 s.*FLEXJAC_EFFECTS_TIMEOUT"):
        user_effects.prepare([loop])
    assert time.monotonic() - t0 < 30
    assert not _derivations_of(loop)


def test_diagnose_cli_reports_the_timeout_in_one_line(tmp_path, monkeypatch, capsys):
    """From the command line: exit 2 and one `flexjac: error:` line, no traceback."""
    from flexjac.cli.command import main

    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("FLEXJAC_EFFECTS_TIMEOUT", "2")
    loop = tmp_path / "loop.py"
    loop.write_text(LOOP)
    code = main(["diagnose", str(ROOT / "data" / "session.csv"), "--effects", str(loop),
                 "--out", str(tmp_path / "o"), "--no-plots", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and "did not finish within 2 s" in err and "Traceback" not in err, err


@pytest.mark.parametrize("raw", ["soon", "0", "-1", "nan", "inf"])
def test_a_bad_timeout_setting_is_refused_naming_the_variable(monkeypatch, raw):
    monkeypatch.setenv("FLEXJAC_EFFECTS_TIMEOUT", raw)
    with pytest.raises(user_effects.UserEffectsError, match="FLEXJAC_EFFECTS_TIMEOUT"):
        user_effects.timeout_s()


def _derivations_of(path: Path) -> list[int]:
    """Pids of the running `python -m derive --user-effects PATH` processes."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            argv = (entry / "cmdline").read_bytes().split(b"\0")
            state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if b"--user-effects" in argv and str(path).encode() in argv and state != "Z":
            pids.append(int(entry.name))
    return pids


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_the_derivation_dies_with_diagnose(tmp_path, sig):
    """diagnose killed (SIGKILL or SIGTERM) while a looping effects file is derived: its
    child does not live on as an orphan."""
    loop = tmp_path / "loop.py"
    loop.write_text(LOOP)
    env = {**os.environ, "FLEXJAC_CACHE_DIR": str(tmp_path / "cache"),
           "FLEXJAC_EFFECTS_TIMEOUT": "300"}
    parent = subprocess.Popen([sys.executable, "-c", "import sys\nfrom flexjac.diagnose import "
                               "user_effects\nuser_effects.prepare([sys.argv[1]])", str(loop)],
                              env=env, cwd=ROOT)
    children: list[int] = []
    try:
        deadline = time.monotonic() + 60
        while not children and time.monotonic() < deadline and parent.poll() is None:
            time.sleep(0.2)
            children = _derivations_of(loop)
        assert children, "the derivation child never started"
        parent.send_signal(sig)
        parent.wait(timeout=30)
        deadline = time.monotonic() + 10
        while _derivations_of(loop) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not _derivations_of(loop), "the derivation outlived diagnose"
    finally:
        for pid in children:  # only the children this test started, if the fix fails
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if parent.poll() is None:
            parent.kill()
            parent.wait()


def test_cache_filled_from_a_deleted_folder_still_gives_a_model_that_regenerates(
        tmp_path, monkeypatch):
    """Fill the user-effects cache from folder A, delete A, diagnose the same file from
    folder B: the model.toml records B's file (copied beside it), and `python -m derive
    --model` (make regenerate MODEL=) regenerates it."""
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    first = tmp_path / "A" / EXAMPLE.name
    first.parent.mkdir()
    shutil.copy(EXAMPLE, first)
    user_effects.prepare([first])
    shutil.rmtree(first.parent)
    second = tmp_path / "B" / EXAMPLE.name
    second.parent.mkdir()
    shutil.copy(EXAMPLE, second)
    out = tmp_path / "diagnosis" / "model.toml"
    with user_effects.registered([second]) as names:
        assert names == ["tendon_tip_moment"]
        assert model_file.USER_EFFECTS["tendon_tip_moment"][2] == str(second.resolve())
        model_file.write_model_toml(out, "s", 0.3, 1.0, {"tendon_tip_moment": 0.01})
    spec = model_file.read_model_toml(out)
    recorded = out.parent / spec.user_effects["tendon_tip_moment"][0]
    assert recorded.read_bytes() == EXAMPLE.read_bytes()
    proc = subprocess.run([sys.executable, "-m", "derive", "--model", str(out)], cwd=ROOT,
                          capture_output=True, text=True, env=os.environ.copy())
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (out.parent / "generated" / "manifest.json").is_file()


@settings(max_examples=60, deadline=None)
@given(inner=st.lists(st.sampled_from(["a", "b", ".", "..", "c.d"]), min_size=1, max_size=6))
def test_derive_locates_an_effects_file_only_inside_the_model_folder(tmp_path_factory, inner):
    """Property: a [[user_effects]] path is accepted without --trust exactly when it
    resolves inside the model's folder; with --trust every path is accepted."""
    from derive.effects import user_effects as derive_effects

    folder = tmp_path_factory.mktemp("model").resolve()
    rel = "/".join(inner) + "/x.py"
    inside = (folder / rel).resolve().is_relative_to(folder)
    if inside:
        assert derive_effects.locate(folder / "model.toml", rel).is_relative_to(folder)
    else:
        with pytest.raises(derive_effects.UserEffectError, match="outside the model's folder"):
            derive_effects.locate(folder / "model.toml", rel)
    assert derive_effects.locate(folder / "model.toml", rel, trust=True) == (folder / rel).resolve()
