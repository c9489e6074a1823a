"""`flexjac regenerate MODEL.toml` (issue 24, "Docs that cannot drift", last item): what `make
regenerate MODEL=...` does, from any installation with `pip install 'flexjac[derive]'`.

Promises checked:

- it derives the model.toml's model into the generated/ folder beside it and builds it:
  flexjac.load_model then evaluates the specialized model, with the effect folded in;
- the derivation it runs is the one shipped in the package (flexjac._derive, the derive/
  folder of a checkout), run in a child process: finding it imports no sympy, casadi or
  derivation into the caller;
- without the derive extra, `regenerate` and `diagnose --effects` say what to install, in
  one line, exit code 2, never a traceback; so do a missing or malformed model file;
- the cache of derived user effects is keyed by every source of the derivation, not only
  derive/'s top-level files (an edit to derive/effects/ must not hand back a stale catalogue).

The wheel itself (built, installed with the extra outside the tree, then diagnose --effects
and regenerate run there): tests/support/wheel_smoke.py (`make test-wheel`).
"""

from __future__ import annotations

import ast
import importlib.util
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import flexjac
from flexjac.cli.command import main
from tests.support.model_files import write_model

ROOT = Path(__file__).resolve().parents[2]


def errors(text: str) -> list[str]:
    return [line for line in text.splitlines() if "error:" in line]


@pytest.fixture
def no_sympy(monkeypatch):
    """This interpreter as one without the derive extra (sympy not installed)."""
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "sympy" else real(name, *a))


def test_regenerate_derives_beside_the_model_and_builds_it(tmp_path, capsys):
    """`flexjac regenerate DIR/model.toml` writes DIR/generated/ and compiles it: load_model
    then evaluates the specialized model, with the effect's value folded in; the result line
    is on stdout, --json FILE records what was built."""
    toml = write_model(tmp_path / "m", {"port_compliance": 1e-3})
    code = main(["regenerate", str(toml), "--json", str(tmp_path / "r.json"), "--quiet"])
    out = capsys.readouterr()
    assert code == 0, out.err
    assert (tmp_path / "m" / "generated" / "manifest.json").is_file()
    assert "regenerated:" in out.out and out.err == ""
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["specialized"] and report["effects"] == ["port_compliance"]
    assert report["generated"] == str((tmp_path / "m" / "generated").resolve())
    assert report["derivation"] == str(derivation_folder())
    kw = {"trust": True} if "trust" in flexjac.load_model.__code__.co_varnames else {}
    assert flexjac.load_model(toml, **kw).specialized


def derivation_folder():
    from flexjac._runtime import derivation

    return derivation.locate().folder


def test_the_derivation_is_the_packaged_one_run_in_a_child():
    """The derivation found is flexjac._derive (in a checkout: derive/ itself, through the
    editable install), and finding it and hashing its sources imports nothing of it, nor
    sympy or casadi."""
    code = ("import sys; from flexjac._runtime import derivation as d; x = d.locate(); "
            "x.source_key(); print(x.argv[1:], x.folder.name, "
            "[m for m in sys.modules if m.split('.')[0] in ('sympy', 'casadi', 'derive') "
            "or m.startswith('flexjac._derive')])")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "('-P', '-m', 'flexjac._derive') derive []"


def test_without_the_derive_extra_regenerate_says_what_to_install(tmp_path, capsys, no_sympy):
    """Without sympy: one line naming pip install 'flexjac[derive]', exit code 2."""
    toml = write_model(tmp_path / "m", {})
    assert main(["regenerate", str(toml)]) == 2
    err = capsys.readouterr().err
    assert errors(err) == [err.strip()] and "Traceback" not in err
    assert "pip install 'flexjac[derive]'" in err and "sympy" in err
    assert not (tmp_path / "m" / "generated").exists()


def test_without_the_derive_extra_diagnose_effects_says_what_to_install(tmp_path, capsys, no_sympy):
    """`diagnose --effects` without sympy: the same one line (not 'a source checkout',
    not 'flexjac[dev]'), exit code 2."""
    effect = tmp_path / "e.py"
    effect.write_text("NAME = 'x'\n")
    assert main(["diagnose", "no-such.csv", "--effects", str(effect), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert errors(err) == [err.strip()]
    assert "pip install 'flexjac[derive]'" in err and "checkout" not in err


@pytest.mark.parametrize("text, match", [
    (None, "no such model file"),
    ('name = "t"\nlength_m = -1\nei_n_m2 = 1.0\n', "length_m"),
    ('name = "t"\nlength_m = 0.3\nei_n_m2 = 1.0\n[[effects]]\nname = "warp_drive"\n', "warp_drive"),
], ids=["missing", "bad-length", "unknown-effect"])
def test_a_bad_model_file_is_one_line(tmp_path, capsys, text, match):
    """A missing or malformed model.toml: the derivation's message in one line, exit 2."""
    toml = tmp_path / "model.toml"
    if text is not None:
        toml.write_text(text)
    assert main(["regenerate", str(toml), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert errors(err) == [err.strip()] and "Traceback" not in err
    assert match in err


def test_a_refusal_of_the_derivation_is_one_line(tmp_path, capsys):
    """A model.toml the runtime reads but the derivation refuses (its user effects file is
    gone): the derivation's message, naming the file, in one line, exit 2."""
    toml = tmp_path / "model.toml"
    toml.write_text('name = "t"\nlength_m = 0.3\nei_n_m2 = 1.0\n[[user_effects]]\n'
                    f'name = "gone"\nfile = "gone.py"\nsha256 = "{"0" * 64}"\n')
    assert main(["regenerate", str(toml), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert errors(err) == [err.strip()] and "Traceback" not in err
    assert "gone.py" in err


def test_user_effects_cache_key_covers_every_derivation_source(tmp_path):
    """An edit anywhere in the derivation (a subpackage's .py, a C template) changes the key
    the derived user catalogue is cached under."""
    from flexjac._runtime import derivation

    folder = tmp_path / "derive"
    shutil.copytree(derivation.locate().folder, folder,
                    ignore=shutil.ignore_patterns("__pycache__"))
    derive = derivation.Derivation(("python",), None, folder)
    keys = {derive.source_key()}
    for rel in ("effects/effects.py", "codegen/templates/planar_api.c.in"):
        with (folder / rel).open("a") as f:
            f.write("\n# edited\n")
        keys.add(derive.source_key())
    assert len(keys) == 3


def test_the_derivation_imports_itself_relatively():
    """Inside derive/ no module imports ``derive`` by that name: from a wheel it runs as
    flexjac._derive, where no top-level ``derive`` exists (it would fail only there)."""
    found = []
    for path in sorted((ROOT / "derive").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = ([node.module] if isinstance(node, ast.ImportFrom) and node.level == 0
                     else [a.name for a in node.names] if isinstance(node, ast.Import) else [])
            found += [f"{path.relative_to(ROOT)}:{node.lineno}" for n in names
                      if n and n.split(".")[0] == "derive"]
    assert found == []
