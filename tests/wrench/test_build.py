"""Issue 13: the wrench artifact (generated/wrench) is compiled with the package, like the
paper's core: ``estimate_from_wrench`` and ``fuse`` need no compiler and no CasADi, and give
the derivation's golden numbers; a regenerated copy of the artifact is not matched by the
prebuilt extension (its source hash differs) and is compiled on first use instead.  The
single call is checked in C (the binding's ``call``) and flagged on floats: it must give the
batch path's row exactly, and refuse bad input naming the argument, as the CasADi fallback's
Python checks do."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac._runtime import artifact as _artifact
from flexjac._runtime import backend as _backend
from flexjac._runtime.once import on_first_use
from flexjac.wrench import api as W

ROOT = Path(__file__).resolve().parents[2]
WRENCH = ROOT / "generated" / "wrench"


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(W, "backend", on_first_use(W.backend.__wrapped__))  # loaded again here
    return tmp_path / "cache"


def _golden_error(backend, name: str) -> float:
    g = backend.artifact.golden()[name]
    ins = [np.ascontiguousarray(x) for x in g["input_arrays"]]
    out = backend.evaluate(name, ins, len(ins[0]))
    want = g["output_array"]
    return float(np.max(np.abs(out - want) / np.maximum(np.abs(want), 1.0)))


def test_the_shipped_wrench_needs_no_compiler(fresh_cache, monkeypatch):
    """With no compiler (CC names none) the wrench loads the extension built at install,
    compiles nothing, and every generated function reproduces its golden vectors."""
    monkeypatch.setenv("CC", "/nonexistent/cc")
    est = flexjac.estimate_from_wrench([-0.25, 0.0, -0.0131], [0.05, 1.2, 0.0], [0.0, 0.0],
                                       0.355, 1.15)
    b = W.backend()
    assert b.kind == "compiled" and "flexjac/_wrench" in b.detail, b.detail
    assert est.valid and np.isfinite(est.jacobian).all()
    fused = flexjac.fuse(0.355, 1.15, wrist_pose=[-0.25, 0.0, -0.0131],
                         wrist_wrench=[0.05, 1.2, 0.0], port_position=[0.0, 0.0])
    assert fused.determined
    assert not fresh_cache.exists() or not list(fresh_cache.glob("*.so"))
    for name in b.artifact.functions:
        assert _golden_error(b, name) < 1e-12, name


def _regenerated_copy(tmp_path: Path) -> Path:
    """generated/wrench with its C changed by a comment and the manifest updated: what a
    `make regenerate` without `make install` leaves."""
    gen = tmp_path / "wrench"
    shutil.copytree(WRENCH, gen, ignore=shutil.ignore_patterns("__pycache__"))
    c = gen / "c" / "flexjac_wrench.c"
    c.write_text(c.read_text() + "\n/* regenerated */\n")
    manifest = json.loads((gen / "manifest.json").read_text())
    manifest["files"]["c/flexjac_wrench.c"] = hashlib.sha256(c.read_bytes()).hexdigest()
    (gen / "manifest.json").write_text(json.dumps(manifest))
    return gen


def test_a_regenerated_wrench_is_compiled_on_first_use(fresh_cache, tmp_path):
    """The prebuilt extension records the hash of the C it was built from: the shipped
    artifact matches it, a regenerated copy does not and is compiled by the JIT (same numbers)."""
    shipped = _artifact.load(_artifact.shipped("wrench"))
    assert _backend._prebuilt(shipped).__name__ == "flexjac._wrench"
    copy = _artifact.load(_regenerated_copy(tmp_path))
    assert _backend._prebuilt(copy) is None
    jit = _backend.load(copy.folder)
    assert jit.kind == "compiled" and str(fresh_cache) in jit.detail
    assert _golden_error(jit, "pinned_inversion") < 1e-12


def _by_name(est) -> dict:
    """A WrenchEstimate's fields by name (slots: it has no __dict__)."""
    return {f.name: getattr(est, f.name) for f in dataclasses.fields(est)}


def _fields(est):
    return {k: np.asarray(v) for k, v in _by_name(est).items()}


def _same(one, row):
    """Field for field (NaN where the other has NaN), and of the same kind (0-d, shapes); the
    numbers to 1e-13 (the batch's SIMD loop uses vector math, the single call scalar libm:
    they differ in the last bits), flags and reasons exactly."""
    a, b = _fields(one), _fields(row)
    assert a.keys() == b.keys()
    for k in a:
        assert a[k].shape == b[k].shape and a[k].dtype.kind == b[k].dtype.kind, k
        if a[k].dtype.kind == "f":
            np.testing.assert_allclose(a[k], b[k], rtol=1e-13, atol=1e-15, err_msg=k)
        else:
            assert (a[k] == b[k]).all(), k


CASES = [  # (wrist_pose, wrist_wrench, port_position): valid, outside, a moment, straight
    ([-0.25, 0.0, -0.0131], [0.05, 1.2, 0.0], [0.0, 0.0]),
    ([-0.25, 0.0, -0.0131], [0.05, 1.2, 0.0], [0.3, 0.0]),
    ([-0.25, 0.0, -0.0131], [0.05, 1.2, 0.01], [0.0, 0.0]),
    ([-0.25, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0]),
]


@pytest.mark.parametrize("model", ["pinned", "clamped"])
def test_one_configuration_is_the_batch_row(model):
    """The single-call path (checked in C, flags on floats) gives what the batch path gives for
    that row, flagged rows and their reasons included, whatever the input's container."""
    rows = [np.array(c) for c in zip(*CASES)]
    batch = flexjac.estimate_from_wrench(*rows, 0.355, 1.15, model=model)
    for i, (w, f, p) in enumerate(CASES):
        row = type(batch)(**{k: (v if k == "model" else v[i]) for k, v in _by_name(batch).items()})
        for args in ((w, f, p), tuple(map(tuple, (w, f, p))), tuple(map(np.array, (w, f, p)))):
            _same(flexjac.estimate_from_wrench(*args, 0.355, 1.15, model=model), row)
    assert [bool(v) for v in batch.valid] == ([True, False, False, True] if model == "pinned"
                                              else [True, False, True, True])


def test_casadi_backend_gives_the_compiled_numbers(monkeypatch):
    """Where the compiled backend is missing (CasADi fallback) the Python checks run instead
    of the binding's and the estimate is the same."""
    pytest.importorskip("casadi")
    rows = [np.array(c) for c in zip(*CASES)]
    compiled = flexjac.estimate_from_wrench(*rows, 0.355, 1.15)
    casadi_backend = _backend.load(_artifact.shipped("wrench"), prefer="casadi")
    monkeypatch.setattr(W, "backend", lambda: casadi_backend)
    assert not W.backend().can_call
    fallback = flexjac.estimate_from_wrench(*rows, 0.355, 1.15)
    for k, v in _by_name(compiled).items():
        if np.asarray(v).dtype.kind == "f":
            np.testing.assert_allclose(getattr(fallback, k), v, rtol=1e-12, atol=1e-15, err_msg=k)
        else:
            assert (np.asarray(getattr(fallback, k)) == np.asarray(v)).all(), k
    with pytest.raises(ValueError, match="wrist_wrench"):
        flexjac.estimate_from_wrench(CASES[0][0], [1.0, np.nan, 0.0], CASES[0][2], 0.355, 1.15)


@pytest.mark.parametrize("args, match", [
    (([0.0, 0.0], [0.05, 1.2, 0.0], [0.0, 0.0], 0.355, 1.15), r"wrist_pose: expected shape \(3,\)"),
    (([-0.25, 0.0, 0.0], [0.05, 1.2, 0.0], [0.0, np.nan], 0.355, 1.15),
     "port_position: non-finite value nan at row 0, column 1"),
    (([-0.25, 0.0, 0.0], ["a", 1.2, 0.0], [0.0, 0.0], 0.355, 1.15), "wrist_wrench: expected numbers"),
    ((np.zeros((2, 3)), np.zeros((3, 3)), [0.0, 0.0], 0.355, 1.15), "wrist_wrench has 3 rows"),
    ((np.zeros((2, 3)), [0.0, 0.0, 0.0], [0.0, 0.0], 0.355, 1.15), "wrist_pose is a batch"),
    (([-0.25, 0.0, 0.0], [0.05, 1.2, 0.0], np.zeros((2, 2)), 0.355, 1.15), "port_position has 2 rows"),
    (([-0.25, 0.0, 0.0], [0.05, 1.2, 0.0], [0.0, 0.0], True, 1.15), "length must be a number"),
    (([-0.25, 0.0, 0.0], [0.05, 1.2, 0.0], [0.0, 0.0], 0.355, -1.0), "ei must be a finite number > 0"),
    (([-0.25, 0.0, 0.0], [0.05, 1.2, 0.0], [0.0, 0.0], float("nan"), 1.15), "length must be a finite"),
])
def test_bad_input_is_refused_naming_the_argument(args, match):
    with pytest.raises(ValueError, match=match):
        flexjac.estimate_from_wrench(*args)
