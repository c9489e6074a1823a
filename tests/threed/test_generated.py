"""Issue 12, item 3: the generated 3-D artifact (generated/threed) is what derive/threed derives.

C (the prebuilt flexjac._threed), the CasADi functions rebuilt from casadi/functions.py on the
installed CasADi, and the golden vectors (the pipeline's from the SymPy stages, evaluated
independently of the CasADi translation; the lever's in 30 digits) agree to 1e-12; the manifest
lists every file with its hash, and its source hash covers derive/threed (make check-generated).
"""

import importlib.util
import json

import numpy as np
import pytest

from flexjac import _threed as C
from flexjac._runtime import artifact as _artifact

FOLDER = _artifact.shipped("threed")
MANIFEST = json.loads((FOLDER / "manifest.json").read_text())
GOLDEN = json.loads((FOLDER / "golden.json").read_text())
TOL = 1e-12


def _rel_err(got, want):
    got, want = np.asarray(got, float), np.asarray(want, float)
    return float(np.max(np.abs(got - want) / np.maximum(1.0, np.abs(want))))


def _casadi_source():
    spec = importlib.util.spec_from_file_location("threed_functions", FOLDER / "casadi" / "functions.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("entry", MANIFEST["functions"], ids=lambda e: e["name"])
def test_c_and_casadi_match_the_golden_vectors(entry):
    """Every generated function, in C and rebuilt in CasADi, reproduces its golden vectors."""
    pytest.importorskip("casadi")
    golden = GOLDEN[entry["name"]]
    f = _casadi_source().build(entry["symbol"])
    index = C.functions().index(entry["symbol"])
    worst_c = worst_ca = 0.0
    for ins, outs in zip(golden["inputs"], golden["outputs"]):
        want = [float(v) for v in outs]
        got_ca = np.asarray(f(*ins)).ravel()
        out = np.empty((1, len(want)))
        C.evaluate(index, tuple(np.array([v], float) for v in ins), out)
        worst_c, worst_ca = max(worst_c, _rel_err(out[0], want)), max(worst_ca, _rel_err(got_ca, want))
    assert worst_c < TOL and worst_ca < TOL, (worst_c, worst_ca)


def test_c_api_pipeline_matches_golden_and_is_the_flexion_path():
    """The checked C entry point (decisions included) returns the golden pipeline with code 0."""
    g = GOLDEN["pipeline"]
    for ins, outs in zip(g["inputs"], g["outputs"]):
        out, codes = C.pipeline(np.array([ins[0]]), np.array([ins[1]]), ins[2][0], None,
                                np.array(ins[3]), 1e-9, C.n_out)
        assert codes[0] == 0
        assert _rel_err(out[0], [float(v) for v in outs]) < TOL


def test_simd_loop_matches_golden_and_accepts_the_golden_rows():
    """The SIMD loop itself (flexjac_threed_batch.c, its own rewrites: the swing-twist test, the
    shared divisions; not the checked path it hands rows to) reproduces the golden pipeline to
    1e-12, full and J-only, and certifies every golden row as the flexion path (code 0)."""
    g = GOLDEN["pipeline"]
    if C.variant == "none":
        pytest.skip("no SIMD loop in this build")
    for ins, outs in zip(g["inputs"], g["outputs"]):
        want = [float(v) for v in outs]
        w, t = np.array([ins[0]] * 5), np.array([ins[1]] * 5)  # a vector's worth and a remainder
        for full, width in ((True, C.n_out), (False, 9)):
            out, codes = C.kernel(w, t, ins[2][0], np.array(ins[3], float), 1e-9, full)
            assert list(codes) == [0] * 5
            assert _rel_err(out, [want[:width]] * 5) < TOL


def test_manifest_lists_every_file_with_its_hash_and_the_build_matches():
    """The artifact loads with every file checked, and the prebuilt binding was built from it."""
    art = _artifact.load(FOLDER)
    assert art.manifest["prefix"] == "flexjac_threed_" and art.manifest["model"] == "threed"
    assert {"c/flexjac_threed.c", "c/flexjac_threed_api.c", "c/flexjac_threed_batch.c",
            "c/flexjac_threed_decide.h", "decide.py", "golden.json",
            "casadi/functions.py"} <= set(art.manifest["files"])
    assert art.manifest["files"]["c/flexjac_threed.c"] == C.source_hash
    assert art.manifest["files"]["c/flexjac_threed_api.c"] == C.api_hash
    assert all(f["operations"] > 0 for f in art.manifest["functions"])
    assert [p["code"] for p in art.manifest["paths"]] == [p[0] for p in art.decide.PATHS]
    for rel in art.manifest["files"]:
        if rel.endswith((".c", ".h", ".py")):
            assert "GENERATED FILE - do not edit" in (FOLDER / rel).read_text()[:400], rel


def test_source_hash_covers_derive_threed_and_is_current():
    """make check-generated fails when derive/threed changes: its hash is in the manifest's."""
    codegen = pytest.importorskip("derive.codegen.artifact")
    assert codegen.source_hash(model="threed") != codegen.source_hash()
    assert codegen.check(FOLDER) == []


def test_path_codes_are_one_table_in_c_and_python():
    """decide.py and the C binding name the same codes with the same sentences."""
    art = _artifact.load(FOLDER)
    for code, _const, _name, _valid, reason in art.decide.PATHS:
        assert C.reason(code) == reason
    for code, _const, _arg, reason in art.decide.REFUSALS:
        assert C.reason(code) == reason
