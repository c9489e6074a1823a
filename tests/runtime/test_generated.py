"""User promise: generated/ is the derivation, compiled.  SymPy (derive/), the
serialized CasADi functions and the compiled C give the same numbers, the
committed files are what `make regenerate` writes, and the C target runs
without Python."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import flexjac
from derive.codegen import artifact as codegen
from derive.planar import functions
from tests.support.configurations import assert_close_rel, bent_configurations

ROOT = Path(__file__).resolve().parents[2]


ARTIFACTS = {"paper": ROOT / "generated" / "paper", "catalogue": ROOT / "generated" / "catalogue",
             "wrench": ROOT / "generated" / "wrench"}


def test_generated_is_up_to_date_with_derive():
    """`make check-generated`: the manifests' hash of derive/ matches derive/ on disk and
    every file matches its manifest hash."""
    for folder in ARTIFACTS.values():
        assert codegen.check(folder) == []


def _unified_diff(new: Path, old: Path, rel: str) -> str:
    import difflib

    try:
        a, b = old.read_text().splitlines(True), new.read_text().splitlines(True)
    except UnicodeDecodeError:
        return f"{rel}: binary files differ\n"
    return "".join(difflib.unified_diff(a, b, f"committed/{rel}", f"regenerated/{rel}", n=2))[:4000]


def test_regenerating_reproduces_the_committed_files(tmp_path):
    """Golden test (SymForce style): regenerating into a fresh folder gives byte-identical
    files (a failure shows the unified diff); `make regenerate` rewrites them.  Only the
    temporary folder is written (the appendix report included)."""
    from derive import __main__ as derive_main

    report = ROOT / "docs" / "appendix-check.md"
    before = report.stat().st_mtime_ns
    assert derive_main.main(["--out", str(tmp_path)]) == 0
    assert report.stat().st_mtime_ns == before  # the appendix report went to the temporary folder
    committed = ROOT / "generated"
    names = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*") if p.is_file())
    assert names == sorted(str(p.relative_to(committed)) for p in committed.rglob("*")
                           if p.is_file() and "__pycache__" not in p.parts)
    diffs = [_unified_diff(tmp_path / n, committed / n, n) for n in names
             if (tmp_path / n).read_bytes() != (committed / n).read_bytes()
]
    assert not diffs, "regenerated files differ:\n" + "\n".join(diffs)


def test_generated_bytes_depend_on_the_expressions_alone():
    """Issue 8: the hash of derive/ lives in the manifest only: no generated file but the
    manifest names it, so a comment edit in derive/ rewrites no C and rebuilds nothing."""
    for folder in ARTIFACTS.values():
        digest = json.loads((folder / "manifest.json").read_text())["source_hash"]
        for path in folder.rglob("*"):
            if path.is_file() and path.name != "manifest.json" and path.suffix != ".casadi":
                assert digest not in path.read_text(), path


def test_generated_files_say_do_not_edit_and_count_operations():
    for rel in ("c/flexjac.c", "c/flexjac.h", "c/flexjac_batch.c", "c/flexjac_decide.h", "decide.py"):
        text = (ARTIFACTS["paper"] / rel).read_text()
        assert "do not edit" in text.splitlines()[0], rel
    assert "operations)" in (ARTIFACTS["paper"] / "c/flexjac.c").read_text()


@pytest.mark.parametrize("backend", ["compiled", "casadi", "casadi-from-source"])
@pytest.mark.parametrize("artifact", ["paper", "catalogue", "wrench"])
def test_every_backend_reproduces_the_golden_vectors(artifact, backend):
    """The golden vectors shipped with each artifact (30-digit SymPy references, or the
    CasADi graph in float64 where a function is built numerically) are reproduced by each
    backend to 1e-12 relative: checked with numpy alone, as a user's install can.
    "casadi-from-source" is what a user with another CasADi version gets: every function
    rebuilt from the generated graph source, not loaded from the serialized cache."""
    from flexjac._runtime import backend as _backend

    b = _backend.load(ARTIFACTS[artifact], prefer=backend.split("-")[0])
    if backend == "casadi-from-source":
        graphs = _backend._graph_module(b.artifact)
        for name, f in b.artifact.functions.items():
            b._casadi[name] = graphs.build(f["symbol"])
    golden = b.artifact.golden()
    assert set(golden) == set(b.artifact.functions)
    for name, g in golden.items():
        ins = [np.ascontiguousarray(x) for x in g["input_arrays"]]
        out = b.evaluate(name, ins, len(ins[0]))
        assert_close_rel(out, g["output_array"], 1e-12, f"{artifact}.{name} ({backend})")


def _inputs_for(spec, n, rng, bent):
    """Random float inputs of the right width; the pipeline gets bent poses."""
    names = [name for name, _ in spec.inputs]
    if names[:2] == ["wrist_pose", "tip_pose"]:
        return [bent["wrist_pose"][:n], bent["tip_pose"][:n], np.full((n, 1), bent["length"])]
    cols = []
    for name, syms in spec.inputs:
        if name == "length":
            cols.append(rng.uniform(0.2, 0.6, (n, 1)))
        elif name == "port_arc_length" or name == "x_m":
            cols.append(rng.uniform(0.05, 0.19, (n, 1)))
        elif name == "j_true" or name == "j_est":
            cols.append(np.eye(2).ravel() + rng.normal(0, 0.3, (n, 4)))
        else:
            cols.append(rng.uniform(-0.2, 0.2, (n, len(syms))) * (1 if "position" in name else 20))
    return cols


@pytest.mark.parametrize("spec", [s for s in functions.catalogue() if s.exprs is not None],
                         ids=lambda s: s.name)
def test_compiled_casadi_and_sympy_agree(spec):
    """Issue 2: compiled C, CasADi and SymPy agree to 1e-12 relative on
    thousands of random configurations, for every generated closed form."""
    n = 2000
    rng = np.random.default_rng(7)
    bent = bent_configurations(n, seed=3)
    cols = _inputs_for(spec, n, rng, bent)
    symbols = [s for _, syms in spec.inputs for s in syms]
    ref_fn = sp.lambdify(symbols, spec.exprs, modules="numpy")
    flat = np.concatenate(cols, axis=1)
    ref = np.column_stack([np.broadcast_to(np.asarray(v, dtype=float), (n,))
                           for v in ref_fn(*flat.T)])
    compiled = flexjac.Model(backend="compiled").backend
    casadi_backend = flexjac.Model(backend="casadi").backend
    c_out = compiled.evaluate(spec.name, [np.ascontiguousarray(c) for c in cols], n)
    ca_out = casadi_backend.evaluate(spec.name, [np.ascontiguousarray(c) for c in cols], n)
    assert np.isfinite(ref).all()
    assert_close_rel(c_out, ref, 1e-12, f"{spec.name}: C vs SymPy")
    assert_close_rel(ca_out, ref, 1e-12, f"{spec.name}: CasADi vs SymPy")


def test_forward_agrees_with_an_exact_root_of_eq18():
    """The unrolled Newton solve of eq. (18) in C and in CasADi hits the
    physical root (bisection in SymPy's arbitrary precision) to 1e-12."""
    from derive.planar import forward as fwd

    rng = np.random.default_rng(11)
    L = 0.355
    compiled = flexjac.Model(backend="compiled").backend
    casadi_backend = flexjac.Model(backend="casadi").backend
    for held in ("port", "tip"):
        n = 50
        wrist = rng.uniform(-0.05, 0.05, (n, 2))
        d = rng.uniform(0.1, 0.9, n) * L
        ang = rng.uniform(-np.pi, np.pi, n)
        port = wrist + d[:, None] * np.c_[np.cos(ang), np.sin(ang)]
        force = rng.uniform(-8, 8, (n, 1))
        ins = [wrist, np.ascontiguousarray(port), force, np.array([[L]])]
        c_out = compiled.evaluate(f"forward_{held}_force", ins, n)
        ca_out = casadi_backend.evaluate(f"forward_{held}_force", ins, n)
        for i in range(n):
            g = sp.lambdify(fwd.a, fwd.residual_eq18(fwd.a, float(force[i, 0]), float(d[i]) ** 2,
                                                     L, held), "mpmath")
            lo, hi = sp.Float(1e-9, 40), sp.Float(d[i], 40)
            for _ in range(120):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if g(mid) < 0 else (lo, mid)
            assert abs(c_out[i, 4] - float(lo)) <= 1e-12 * L
            assert abs(ca_out[i, 4] - float(lo)) <= 1e-12 * L
        np.testing.assert_allclose(c_out, ca_out, rtol=1e-12, atol=1e-15)


def test_c_target_without_python(tmp_path, bent):
    """The C users drop into a controller: examples/c/flexion_demo.c compiled
    with generated/c/flexjac.c and its API alone (no Python) prints the SymPy values with
    path code 0, and the straight shaft's path (no port given) with its reason."""
    exe = tmp_path / "flexion_demo"
    subprocess.run(["cc", "-O2", "-Wall", "-Werror", "-I", str(ROOT / "generated/paper/c"),
                    str(ROOT / "examples/c/flexion_demo.c"), str(ROOT / "generated/paper/c/flexjac.c"),
                    str(ROOT / "generated/paper/c/flexjac_api.c"), "-lm", "-o", str(exe)], check=True)
    spec = next(s for s in functions.catalogue() if s.name == "flexion_jacobian")
    symbols = [s for _, syms in spec.inputs for s in syms]
    ref_fn = sp.lambdify(symbols, spec.exprs, modules="math")
    for i in range(20):
        args = [*bent["wrist_pose"][i], *bent["tip_pose"][i], bent["length"]]
        out = subprocess.run([str(exe), *[repr(float(v)) for v in args]], capture_output=True,
                             text=True, check=True).stdout.split("\n")
        assert out[0] == "0"  # FLEXJAC_PATH_FLEXION
        values = np.array(out[1].split(), dtype=float)
        assert_close_rel(values, np.array(ref_fn(*args), dtype=float), 1e-12, "C target")
    straight = subprocess.run([str(exe), "0", "0", "0", "0.355", "0", "0", "0.355"],
                              capture_output=True, text=True)
    assert straight.returncode == 3 and "straight" in straight.stderr
