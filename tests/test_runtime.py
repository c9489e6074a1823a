"""User promises of the runtime: it builds the generated C once and reuses the
build while nothing changed, refuses a library or source that does not match
the manifest, falls back to CasADi (with one warning) without a compiler, and
every backend and path gives the same numbers."""

from __future__ import annotations

import hashlib
import json
import shutil
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac import _build, cli

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def manifest_hash():
    return json.loads((ROOT / "generated/manifest.json").read_text())["files"]["c/flexjac.c"]


def test_build_is_skipped_when_nothing_changed(fresh_cache):
    """Keyed on the generated sources, the binding and the flags: the second
    load compiles nothing."""
    messages = []
    src = ROOT / "generated/c/flexjac.c"
    _build.build(src, manifest_hash(), "flexjac_", progress=messages.append)
    _build.build(src, manifest_hash(), "flexjac_", progress=messages.append)
    assert len(messages) == 1 and "compiling" in messages[0]
    assert len(list(fresh_cache.glob("_flexjac_ext_*"))) == 1


def test_build_key_depends_on_sources_and_flags(monkeypatch):
    src = ROOT / "generated/c/flexjac.c"
    key = _build.build_key(src, "a" * 64, "flexjac_", "cc")
    assert key != _build.build_key(src, "b" * 64, "flexjac_", "cc")
    monkeypatch.setattr(_build, "CFLAGS", _build.CFLAGS + ("-O1",))
    assert key != _build.build_key(src, "a" * 64, "flexjac_", "cc")


def test_edited_generated_source_is_refused(tmp_path, fresh_cache):
    """A generated file edited by hand does not match its manifest hash."""
    gen = tmp_path / "generated"
    shutil.copytree(ROOT / "generated", gen)
    c = gen / "c/flexjac.c"
    c.write_text(c.read_text().replace("a0=", "a0 =", 1))
    with pytest.raises(flexjac.StaleBuildError, match="does not match its manifest hash"):
        flexjac.Model(gen)


def test_library_built_from_other_sources_is_refused(tmp_path, fresh_cache):
    """A cached library whose embedded source hash differs from the manifest's
    (a stale or swapped build) is refused at load."""
    gen = tmp_path / "generated"
    shutil.copytree(ROOT / "generated", gen)
    real = flexjac.Model(gen).backend.detail  # builds from the real sources
    c = gen / "c/flexjac.c"
    c.write_text(c.read_text() + "\n/* changed */\n")
    manifest = json.loads((gen / "manifest.json").read_text())
    new_hash = hashlib.sha256(c.read_bytes()).hexdigest()
    manifest["files"]["c/flexjac.c"] = new_hash
    (gen / "manifest.json").write_text(json.dumps(manifest))
    key = _build.build_key(c.resolve(), new_hash, "flexjac_", _build.find_compiler())
    suffix = Path(real).name.split(".", 1)[1]
    shutil.copy(real, fresh_cache / f"_flexjac_ext_{key}.{suffix}")
    with pytest.raises(flexjac.StaleBuildError, match="built from other sources"):
        flexjac.Model(gen)


def test_without_a_compiler_falls_back_to_casadi_with_one_warning(fresh_cache, monkeypatch, bent):
    ref = flexjac.flexion_jacobian(bent["wrist_pose"][:200], bent["tip_pose"][:200], bent["length"])
    monkeypatch.setenv("CC", "/nonexistent/cc")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model = flexjac.Model()
    assert model.backend.kind == "casadi"
    assert len([w for w in caught if "CasADi backend" in str(w.message)]) == 1
    J = model.flexion_jacobian(bent["wrist_pose"][:200], bent["tip_pose"][:200], bent["length"])
    np.testing.assert_allclose(J, ref, rtol=1e-12, atol=1e-14)


def test_all_paths_agree_on_a_mixed_batch(bent):
    """Fast path, info path and the CasADi backend take the same branch per row
    and give the same matrices (branch logic exists in C and in numpy)."""
    wrist = np.r_[bent["wrist_pose"][:50], [[0, 0, 0.0], [0, 0, 0.0]]]
    tip = np.r_[bent["tip_pose"][:50], [[0.355, 0, 0.0], [0.355, 0, 0.01]]]
    hint = np.array([0.2, 0.01])
    fast = flexjac.flexion_jacobian(wrist, tip, 0.355, port_hint=hint)
    J, info = flexjac.flexion_jacobian(wrist, tip, 0.355, port_hint=hint, return_info=True)
    Jc, info_c = flexjac.Model(backend="casadi").flexion_jacobian(wrist, tip, 0.355,
                                                                  port_hint=hint, return_info=True)
    np.testing.assert_array_equal(fast, J)
    np.testing.assert_allclose(Jc, J, rtol=1e-12, atol=1e-14)
    np.testing.assert_array_equal(info.path_code, info_c.path_code)
    assert list(info.path[-2:]) == ["port_hint", "port_hint"]


def test_path_reasons_match_between_c_and_python():
    ext = flexjac.paper_model().backend._ext
    from flexjac import _results

    assert tuple(ext.path_reasons) == _results.PATH_REASONS


def test_lists_and_other_dtypes_are_accepted(bent):
    """Array-likes (lists, float32, non-contiguous) take the converting path."""
    w, t = bent["wrist_pose"][0], bent["tip_pose"][0]
    ref = flexjac.flexion_jacobian(w, t, 0.355)
    np.testing.assert_array_equal(flexjac.flexion_jacobian(list(w), list(t), 0.355), ref)
    wide = np.c_[bent["wrist_pose"][:5], np.zeros(5)][:, :3]  # non-contiguous view
    assert not wide.flags.c_contiguous
    np.testing.assert_array_equal(flexjac.flexion_jacobian(wide, bent["tip_pose"][:5], 0.355),
                                  flexjac.flexion_jacobian(bent["wrist_pose"][:5],
                                                           bent["tip_pose"][:5], 0.355))


def test_runtime_never_imports_sympy_or_derive():
    """The house rule: derive/ (SymPy) is build time only."""
    import subprocess

    code = ("import sys, flexjac, numpy as np; flexjac.flexion_jacobian(np.zeros(3), "
            "np.array([0.355, 0, 0.]), 0.355, port_hint=np.array([0.2, 0.])); "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('sympy', 'derive')]; "
            "sys.exit(1 if bad else 0)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_info_command_names_the_backend(capsys):
    assert cli.main(["info"]) == 0
    out = capsys.readouterr().out
    assert "flexjac backend: compiled" in out and "flexion_jacobian" in out


def test_cantilever_of_the_introduction():
    """Paper, Sec. I: ZEUS shaft (355 mm, OD 3.35 mm, ID 1.47 mm), 1 N at the tip,
    about 15 mm.  EI from the tube: 1.149 N m^2 with E = 193 GPa, giving 13.0 mm;
    15 mm implies E = 167 GPa."""
    from flexjac.instruments import ZEUS, zeus_cantilever

    c = zeus_cantilever()
    assert ZEUS.second_moment_m4 == pytest.approx(np.pi * (3.35e-3**4 - 1.47e-3**4) / 64)
    assert c["ei_n_m2"] == pytest.approx(1.149, abs=1e-3)
    assert c["deflection_m"] == pytest.approx(0.0130, abs=1e-4)
    assert c["implied_youngs_modulus_pa"] == pytest.approx(167e9, rel=1e-2)
    # the implied E reproduces the paper's 15 mm exactly
    from flexjac.instruments import cantilever_tip_deflection

    assert cantilever_tip_deflection(1.0, 0.355, c["implied_ei_n_m2"]) == pytest.approx(0.015)


def test_cli_reports_path_problems_without_a_traceback(tmp_path, capsys):
    """User promise: a bad --out (an existing file) is one line and exit code 2."""
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    assert cli.main(["reproduce", "--out", str(blocker), "--quick"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("flexjac: error:") and "a_file" in err and "Traceback" not in err
