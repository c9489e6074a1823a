"""Survivors of `make mutation-sample` in _runtime/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np
import pytest

from flexjac._runtime import validate as V


@pytest.mark.parametrize("x, real", [
    (np.array(0.355), True), (np.array(3), True), (np.array([0.355]), False),
    (np.zeros((1, 1)), False), (np.array(True), False), (np.array(1 + 0j), False),
    (np.array("0.3"), False)])
def test_a_zero_dimensional_real_array_is_one_number_and_a_one_element_vector_is_not(x, real):
    """is_real_number's arrays (csrc/flexjac_args.h applies the same rule): a 0-d integer or
    floating array is one real number; a (1,) or (1, 1) array is not a scalar, nor a 0-d bool,
    complex or text array."""
    assert V.is_real_number(x) is real


def test_a_length_given_as_a_one_element_vector_is_refused_by_name():
    """A scalar argument refuses an array of shape (1,) naming itself, and takes a 0-d array
    as the number it holds (the Python path, planar.forward)."""
    import flexjac

    args = (np.array([0.0, 0.0]), np.array([0.2, 0.0]))
    ok = flexjac.forward(*args, np.array(0.355), port_force_over_ei=1.0)
    ref = flexjac.forward(*args, 0.355, port_force_over_ei=1.0)
    assert np.array_equal(ok.tip_pose, ref.tip_pose)
    with pytest.raises((TypeError, ValueError), match="length"):
        flexjac.forward(*args, np.array([0.355]), port_force_over_ei=1.0)


def test_the_build_tables_model_values_name_the_models_own_files_and_hashes():
    """csrc/extensions.py model_values: the macros a binding is compiled with name its model's
    header (the .c's stem + .h) and symbol prefix, and carry the sha256 of each C file it has
    ("" for a part it lacks: the wrench has no api file), so a stale build is told apart."""
    import hashlib
    import json
    from pathlib import Path

    from flexjac.csrc import extensions

    root = Path(__file__).resolve().parents[2]
    table = json.loads((root / "src" / "flexjac" / "csrc" / "extensions.json").read_text())
    for name in ("paper", "wrench"):
        model = table["models"][name]
        values = extensions.model_values(model, root)
        stem = model["model"][:-2]
        assert values["model"] == model["model"] and values["header"] == stem + ".h"
        assert values["prefix"] == stem + "_"
        for part in ("model", "api", "batch"):
            expect = (hashlib.sha256((root / model["dir"] / model[part]).read_bytes()).hexdigest()
                      if part in model else "")
            assert values[part + "_sha256"] == expect, (name, part)
    assert extensions.model_values(table["models"]["wrench"], root)["api_sha256"] == ""


@pytest.mark.parametrize("missing, verb", [(["sympy"], "is"), (["sympy", "casadi"], "are")])
def test_the_missing_derivation_says_what_to_install_in_a_sentence(monkeypatch, missing, verb):
    """Without the derive extra, flexjac says which of SymPy and CasADi is (are) missing and
    what to install, in one grammatical sentence."""
    from flexjac._runtime import derivation as D

    monkeypatch.setattr(D, "_find", lambda name: None if name in missing else object())
    with pytest.raises(D.DerivationUnavailable) as err:
        D.locate("--effects")
    text = str(err.value)
    assert f"{' and '.join(missing)} {verb} not installed: {D.INSTALL}" in text
    assert text.startswith("--effects derives the model")


def test_a_bad_simd_setting_names_the_value_and_the_bindings_reason(monkeypatch):
    """FLEXJAC_SIMD=bogus: the error names the value, keeps the binding's reason (after its
    first ': ', the rest whole) and lists the valid values."""
    from flexjac._runtime import build

    monkeypatch.setenv("FLEXJAC_SIMD", "bogus")
    err = build.simd_error("FLEXJAC_SIMD=bogus: not a copy: of this build")
    assert str(err).startswith("FLEXJAC_SIMD='bogus' is not a valid value (not a copy: of this build)")
    assert all(name in str(err) for name in build.SIMD_NAMES)


def test_casadi_functions_load_from_the_cache_when_the_versions_are_equal_strings(monkeypatch):
    """load_casadi uses the serialized cache when the installed CasADi's version equals the
    one the artifact was generated with, compared as text: an equal version string read from
    the manifest (another str object) is the same version."""
    from types import SimpleNamespace

    import casadi

    from flexjac._runtime import artifact as A
    from flexjac._runtime import backend as B

    real = A.load(A.shipped(A.PAPER))
    version = "".join(list(casadi.__version__))  # equal text, another object
    art = SimpleNamespace(manifest={**real.manifest, "versions": {"casadi": version}},
                          path=real.path, folder=real.folder)
    loaded = []
    monkeypatch.setattr(casadi.Function, "load", staticmethod(lambda path: loaded.append(path) or "cached"))
    assert B.load_casadi(art, "x", "some/cache.casadi", None) == "cached" and loaded
