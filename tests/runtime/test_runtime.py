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
import flexjac.cli.command as cli
from flexjac._runtime import build as _build

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


PAPER = ROOT / "generated" / "paper"


def regenerated_copy(tmp_path: Path, note: str = "changed") -> Path:
    """A copy of the paper's artifact whose C differs by a comment (its manifest updated):
    what a user's `make regenerate` leaves, which the package's built extension does not
    match, so the runtime compiles it on first use."""
    gen = tmp_path / "generated"
    shutil.copytree(PAPER, gen)
    c = gen / "c/flexjac.c"
    c.write_text(c.read_text() + f"\n/* {note} */\n")
    manifest = json.loads((gen / "manifest.json").read_text())
    manifest["files"]["c/flexjac.c"] = hashlib.sha256(c.read_bytes()).hexdigest()
    (gen / "manifest.json").write_text(json.dumps(manifest))
    return gen


def test_the_shipped_model_needs_no_compiler(fresh_cache, monkeypatch):
    """Issue 8: the paper's model is compiled with the package: with no compiler on the
    machine it still loads compiled, and compiles nothing."""
    monkeypatch.setenv("CC", "/nonexistent/cc")
    model = flexjac.Model()
    assert model.backend.kind == "compiled" and "flexjac/_core" in model.backend.detail
    assert not fresh_cache.exists() or not list(fresh_cache.glob("*.so"))


def test_build_is_skipped_when_nothing_changed(fresh_cache, tmp_path, caplog):
    """Keyed on the generated sources, the binding and the flags: the second load of a
    regenerated model compiles nothing (and says so through logging, not print)."""
    gen = regenerated_copy(tmp_path)
    with caplog.at_level("INFO", logger="flexjac"):
        flexjac.Model(gen)
        flexjac.Model(gen)
    assert len([r for r in caplog.records if "compiling" in r.getMessage()]) == 1
    assert len(list(fresh_cache.glob("_flexjac_ext_*.so"))) == 1


def test_build_key_depends_on_sources_and_flags(monkeypatch):
    key = _build.build_key("a" * 64, "flexjac_", "cc")
    assert key != _build.build_key("b" * 64, "flexjac_", "cc")
    assert key != _build.build_key("a" * 64, "flexjac_", "gcc")
    monkeypatch.setattr(_build, "CFLAGS", _build.CFLAGS + ("-O1",))
    assert key != _build.build_key("a" * 64, "flexjac_", "cc")


def test_edited_generated_source_is_refused(tmp_path, fresh_cache):
    """A generated file edited by hand does not match its manifest hash: the error names it."""
    gen = tmp_path / "generated"
    shutil.copytree(PAPER, gen)
    c = gen / "c/flexjac.c"
    c.write_text(c.read_text().replace("a0=", "a0 =", 1))
    with pytest.raises(flexjac.ArtifactError, match=r"c/flexjac\.c does not match its manifest hash"):
        flexjac.Model(gen)


def test_missing_artifact_file_is_named(tmp_path, fresh_cache):
    gen = tmp_path / "generated"
    shutil.copytree(PAPER, gen)
    (gen / "decide.py").unlink()
    with pytest.raises(flexjac.ArtifactError, match=r"decide\.py is missing"):
        flexjac.Model(gen)
    (gen / "manifest.json").write_text("{not json")
    with pytest.raises(flexjac.ArtifactError, match="unreadable manifest"):
        flexjac.Model(gen)


@pytest.mark.parametrize("damage", ["truncate_half", "empty", "junk"])
def test_a_damaged_cached_library_is_rebuilt_not_loaded(tmp_path, fresh_cache, damage, bent):
    """Issue 9: a truncated or junk library in the cache is detected before it is mapped
    (its bytes against the build's record) and rebuilt; the model then gives the numbers."""
    import os
    import subprocess

    gen = regenerated_copy(tmp_path)
    w, t = list(bent["wrist_pose"][0]), list(bent["tip_pose"][0])
    code = ("import flexjac, numpy as np, sys; m = flexjac.Model(sys.argv[1]); "
            f"print(m.backend.kind, m.flexion_jacobian(np.array({w!r}), np.array({t!r}), 0.355)[0, 0], "
            "m.backend.detail)")
    env = {**os.environ, "FLEXJAC_CACHE_DIR": str(fresh_cache)}

    def run():  # in a child: a library mapped by this process must not be overwritten
        proc = subprocess.run([sys.executable, "-c", code, str(gen)], capture_output=True,
                              text=True, env=env)
        assert proc.returncode == 0, proc.stderr
        return proc

    first = Path(run().stdout.split()[2])
    data = first.read_bytes()
    first.write_bytes({"truncate_half": data[:len(data) // 2], "empty": b"",
                       "junk": b"\x7fELF" + bytes(range(256)) * 10}[damage])
    proc = run()
    assert proc.stdout.split()[0] == "compiled"
    ref = flexjac.flexion_jacobian(bent["wrist_pose"][0], bent["tip_pose"][0], 0.355)[0, 0]
    assert float(proc.stdout.split()[1]) == pytest.approx(ref, rel=1e-14)


def test_a_compiler_that_fails_raises_build_error_with_its_message(tmp_path, fresh_cache, monkeypatch):
    """Issue 8: a compiler that runs and fails is a BuildError carrying its output, not a
    silent fallback to CasADi."""
    fake = tmp_path / "badcc"
    fake.write_text("#!/bin/sh\necho 'badcc: internal error 42' >&2\nexit 3\n")
    fake.chmod(0o755)
    monkeypatch.setenv("CC", str(fake))
    with pytest.raises(flexjac.BuildError, match="internal error 42"):
        flexjac.Model(regenerated_copy(tmp_path))


def test_a_compiler_that_hangs_times_out(tmp_path, fresh_cache, monkeypatch):
    fake = tmp_path / "slowcc"
    fake.write_text("#!/bin/sh\nsleep 30\n")
    fake.chmod(0o755)
    monkeypatch.setenv("CC", str(fake))
    monkeypatch.setenv("FLEXJAC_BUILD_TIMEOUT", "0.5")
    with pytest.raises(flexjac.BuildError, match="did not finish within 0.5 s"):
        flexjac.Model(regenerated_copy(tmp_path))


def test_an_unwritable_cache_is_named(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(blocker / "cache"))
    with pytest.raises(flexjac.BuildError, match="build cache .* is not writable"):
        flexjac.Model(regenerated_copy(tmp_path))


def test_concurrent_first_users_build_once(tmp_path, fresh_cache):
    """Two processes loading a regenerated model at once with an empty cache: both work,
    one compiles."""
    import os
    import subprocess

    gen = regenerated_copy(tmp_path)
    code = ("import logging, sys, flexjac; logging.basicConfig(level=logging.INFO); "
            "m = flexjac.Model(sys.argv[1]); print(m.backend.kind)")
    env = {**os.environ, "FLEXJAC_CACHE_DIR": str(fresh_cache)}
    procs = [subprocess.Popen([sys.executable, "-c", code, str(gen)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, env=env) for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    assert [o[0].strip() for o in outs] == ["compiled", "compiled"]
    assert sum(o[1].count("compiling") for o in outs) == 1


def test_without_a_compiler_falls_back_to_casadi_with_one_warning(fresh_cache, monkeypatch, bent,
                                                                   tmp_path):
    """A regenerated model on a machine with no compiler at all: CasADi, one warning, the
    same numbers."""
    ref = flexjac.flexion_jacobian(bent["wrist_pose"][:200], bent["tip_pose"][:200], bent["length"])
    monkeypatch.setenv("CC", "/nonexistent/cc")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model = flexjac.Model(regenerated_copy(tmp_path))
    assert model.backend.kind == "casadi"
    assert len([w for w in caught if "CasADi backend" in str(w.message)]) == 1
    J = model.flexion_jacobian(bent["wrist_pose"][:200], bent["tip_pose"][:200], bent["length"])
    # 200 rows take the SIMD loop (-ffast-math, libmvec: AVX2 or AVX-512 by the CPU), which
    # differs from scalar C and CasADi by rounding at the scale of J, not of each entry
    scale = np.abs(ref).max(axis=(1, 2), keepdims=True)
    worst = (np.abs(J - ref) / scale).max()
    assert worst <= 1e-12, f"CasADi backend differs from the compiled one by {worst:.3g} of |J|"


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
    """The C header and decide.py are generated from one table (derive/planar/decisions.py)."""
    ext = flexjac.paper_model().backend._ext
    from flexjac.planar import results as _results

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
    from flexjac.reproduce.instruments import ZEUS, zeus_cantilever

    c = zeus_cantilever()
    assert ZEUS.second_moment_m4 == pytest.approx(np.pi * (3.35e-3**4 - 1.47e-3**4) / 64)
    assert c["ei_n_m2"] == pytest.approx(1.149, abs=1e-3)
    assert c["deflection_m"] == pytest.approx(0.0130, abs=1e-4)
    assert c["implied_youngs_modulus_pa"] == pytest.approx(167e9, rel=1e-2)
    # the implied E reproduces the paper's 15 mm exactly
    from flexjac.reproduce.instruments import cantilever_tip_deflection

    assert cantilever_tip_deflection(1.0, 0.355, c["implied_ei_n_m2"]) == pytest.approx(0.015)


def test_cli_reports_path_problems_without_a_traceback(tmp_path, capsys):
    """User promise: a bad --out (an existing file) is one line and exit code 2."""
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    assert cli.main(["reproduce", "--out", str(blocker), "--quick"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("flexjac: error:") and "a_file" in err and "Traceback" not in err


def test_the_build_key_covers_every_header_the_binding_includes(tmp_path):
    """User promise (skip rebuilding only when nothing changed): a model built on first use is
    keyed on the binding's source and every csrc/ header it includes, so an edited header
    rebuilds it; those headers ship in the wheel (setup.py's package data) beside the binding."""
    import re

    text = _build.BINDING.read_text()
    included = {name for name in re.findall(r'#include "([^"]+)"', text)
                if (_build.BINDING.parent / name).exists()}
    assert included and included == set(_build.BINDING_HEADERS)
    setup = (Path(__file__).resolve().parents[2] / "setup.py").read_text()
    assert '"flexjac.csrc": CSRC_DATA' in setup  # the runtime bindings and the headers they include
    binding = tmp_path / _build.BINDING.name
    shutil.copy(_build.BINDING, binding)
    for name in _build.BINDING_HEADERS:
        shutil.copy(_build.BINDING.parent / name, tmp_path / name)
    key = _build.build_key("a" * 64, "flexjac_", "cc", binding=binding)
    assert key == _build.build_key("a" * 64, "flexjac_", "cc")
    header = tmp_path / _build.BINDING_HEADERS[0]
    header.write_bytes(header.read_bytes() + b"\n")
    assert _build.build_key("a" * 64, "flexjac_", "cc", binding=binding) != key
