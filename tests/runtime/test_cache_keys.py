"""Every cache hands back a new answer when an input its key covers changes, and the same one
when nothing changed.

One test per covered input, for each cache in the runtime: the CasADi function cache
(flexjac.casadi: model, name, bending_tol), the artifact cache (flexjac._runtime.artifact: the
folder and the manifest's own hash; its golden vectors: the golden file's hash), the CasADi
graph modules (flexjac._runtime.backend: the graph source's path and hash), the build keys of
the compiled extensions (flexjac._runtime.build and batch_build: every source, flag and tool
that makes the binary), the derivation's source key (flexjac._runtime.derivation), and the
user-effects cache (flexjac.diagnose.user_effects: the effects files' content and the
derivation's sources), and the diagnosis's sensitivity memo (flexjac.diagnose.candidates: the
model's effects and coordinates; its lag memos: tests/diagnose/test_surrogate.py).  Each test
fails when its input is dropped from the key.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac._runtime import artifact as _artifact
from flexjac._runtime import backend as _backend
from flexjac._runtime import batch_build as _batch_build
from flexjac._runtime import build as _build
from flexjac._runtime.derivation import Derivation
from flexjac.diagnose import user_effects as UE


# --- the CasADi function cache -------------------------------------------------------------
@pytest.fixture(scope="module")
def ca():
    return pytest.importorskip("casadi")


def _status(f, **args):
    return int(f(**args)["status"])


def test_the_casadi_function_cache_keys_on_bending_tol(ca):
    """casadi_function(name, bending_tol=...): another tolerance is another function (its status
    says straight where the default says bent), the same tolerance the same object."""
    w, t, L = np.array([0.0, 0.0, 0.05]), None, 0.355
    fw = flexjac.forward([0.0, 0.0], [0.15, 0.0], L, port_force_over_ei=2.0)
    w, t = np.r_[0.0, 0.0, fw.wrist_angle], np.asarray(fw.tip_pose)
    args = {"wrist_pose": w, "tip_pose": t, "length": L, "port_hint": [0.15, 0.0]}
    f1 = flexjac.casadi_function("flexion_jacobian", bending_tol=1e-9)
    f2 = flexjac.casadi_function("flexion_jacobian", bending_tol=10.0)
    assert f1 is not f2
    assert flexjac.casadi_function("flexion_jacobian", bending_tol=1e-9) is f1
    assert flexjac.casadi_function("flexion_jacobian", bending_tol=10.0) is f2
    assert (_status(f1, **args), _status(f2, **args)) == (0, 1)
    f0 = flexjac.casadi_function("flexion_jacobian", bending_tol=1e-9)
    assert _status(f0, **args) == 0  # asked again after the other: not the last one made


def test_the_casadi_function_cache_keys_on_the_name_and_the_model(ca, tmp_path):
    """Another name is another function; another model (a copy of the paper's artifact, loaded
    as a Model of its own) is another function object, bound to that model."""
    f = flexjac.casadi_function("flexion_jacobian")
    g = flexjac.casadi_function("estimate")
    assert f is not g and f.name() == "flexion_jacobian" and g.name() == "estimate"
    copy = tmp_path / "paper"
    shutil.copytree(_artifact.shipped(_artifact.PAPER), copy)
    other = flexjac.Model(copy)
    h = flexjac.casadi_function("flexion_jacobian", other)
    assert h is not f and flexjac.casadi_function("flexion_jacobian", other) is h
    assert flexjac.casadi_function("flexion_jacobian") is f  # the paper's, still kept


# --- the artifact cache ----------------------------------------------------------------------
def _copy_paper(tmp_path: Path) -> Path:
    copy = tmp_path / "paper"
    shutil.copytree(_artifact.shipped(_artifact.PAPER), copy)
    return copy


def _rewrite_manifest(folder: Path, edit) -> None:
    path = folder / "manifest.json"
    manifest = json.loads(path.read_text())
    edit(manifest)
    path.write_text(json.dumps(manifest, indent=1))


def _rehash(folder: Path, rel: str, data: bytes) -> None:
    """Write ``rel`` with ``data`` and record its new hash in the manifest (a regeneration)."""
    (folder / rel).write_bytes(data)
    _rewrite_manifest(folder, lambda m: m["files"].__setitem__(rel, hashlib.sha256(data).hexdigest()))


def test_the_artifact_cache_keys_on_the_manifest_hash(tmp_path):
    """load(folder) twice: the same Artifact.  The manifest rewritten in place (a regeneration):
    a new Artifact that carries the new manifest, not the one first read."""
    folder = _copy_paper(tmp_path)
    a = _artifact.load(folder)
    assert _artifact.load(folder) is a
    _rewrite_manifest(folder, lambda m: m.__setitem__("note", "regenerated"))
    b = _artifact.load(folder)
    assert b is not a and b.manifest.get("note") == "regenerated" and "note" not in a.manifest


def test_the_artifact_cache_keys_on_the_folder(tmp_path):
    """Two folders with the same bytes: two Artifacts, each naming its own folder."""
    a, b = _artifact.load(_copy_paper(tmp_path / "a")), _artifact.load(_copy_paper(tmp_path / "b"))
    assert a is not b and a.folder != b.folder and a.manifest == b.manifest


def test_the_golden_vectors_are_read_again_when_the_golden_file_changes(tmp_path):
    """An artifact regenerated in place with other golden vectors: golden() gives the new ones."""
    folder = _copy_paper(tmp_path)
    a = _artifact.load(folder)
    first = a.golden()
    rel = a.manifest["golden"]
    raw = json.loads((folder / rel).read_text())
    name = next(iter(raw))
    raw[name]["reference"] = "edited"
    _rehash(folder, rel, json.dumps(raw).encode())
    b = _artifact.load(folder)
    assert b.golden()[name]["reference"] == "edited"
    assert a.golden() is first or a.golden()[name]["reference"] != "edited"


def test_the_casadi_graph_module_keys_on_the_graph_source(ca, tmp_path):
    """The graph source of an artifact regenerated in place: the module built from the new
    source, not the one first imported from that path; unchanged, the same module."""
    folder = _copy_paper(tmp_path)
    a = _artifact.load(folder)
    ma = _backend._graph_module(a)
    assert _backend._graph_module(a) is ma
    rel = a.manifest["casadi_source"]
    _rehash(folder, rel, (folder / rel).read_bytes() + b"\nREGENERATED = True\n")
    b = _artifact.load(folder)
    mb = _backend._graph_module(b)
    assert mb is not ma and getattr(mb, "REGENERATED", False)


# --- build keys --------------------------------------------------------------------------------
SCALAR = {"source_hash": "a" * 64, "prefix": "flexjac_", "compiler": "cc", "extra": ("True", "b" * 64)}


def _scalar_key(**change):
    return _build.build_key(**{**SCALAR, **change})


@pytest.mark.parametrize("change", [{"source_hash": "c" * 64}, {"prefix": "flexjac_other_"},
                                    {"compiler": "gcc-12"}, {"extra": ("False", "b" * 64)},
                                    {"extra": ("True", "d" * 64)}])
def test_the_scalar_build_key_covers_each_argument(change):
    """The compiled model's cache name: the C source's hash, the symbol prefix, the compiler,
    the pipeline flag and the API source's hash each change it; nothing changed, nothing does."""
    assert _scalar_key() == _scalar_key()
    assert _scalar_key(**change) != _scalar_key()


@pytest.mark.parametrize("what", ["flags", "python", "numpy", "binding", "header"])
def test_the_scalar_build_key_covers_flags_tools_and_binding(what, monkeypatch, tmp_path):
    """... and the flags (sanitizers), Python's and NumPy's versions, the binding's source and
    each header it includes."""
    base = _scalar_key()
    if what == "flags":
        monkeypatch.setattr(_build, "sanitize_flags", lambda: ("-fsanitize=address",))
    elif what == "python":
        monkeypatch.setattr(sys, "version", sys.version + " (other)")
    elif what == "numpy":
        monkeypatch.setattr(np, "__version__", np.__version__ + ".post1")
    else:
        copy = tmp_path / _build.BINDING.name
        shutil.copy(_build.BINDING, copy)
        for h in _build.BINDING_HEADERS:
            shutil.copy(_build.BINDING.parent / h, tmp_path / h)
        assert _build.build_key(**SCALAR, binding=copy) == base
        edited = copy if what == "binding" else tmp_path / _build.BINDING_HEADERS[0]
        edited.write_bytes(edited.read_bytes() + b"\n/* edited */\n")
        assert _build.build_key(**SCALAR, binding=copy) != base
        return
    assert _scalar_key() != base


@pytest.fixture
def batch_source(tmp_path, monkeypatch):
    """A fake batch loop folder (the key reads the loop's header and the decide header) and a
    compiler whose version and -march=native resolution are fixed."""
    c = tmp_path / "loop.c"
    c.write_text("/* loop */\n")
    c.with_suffix(".h").write_text("/* header */\n")
    (tmp_path / "flexjac_decide.h").write_text("/* decide */\n")
    monkeypatch.setattr(_batch_build, "_compiler_version", lambda compiler: "cc 1.0")
    monkeypatch.setattr(_batch_build, "_native_target", lambda compiler: "cpu A")
    return c


@pytest.mark.parametrize("what", ["source_hash", "compiler", "version", "cpu", "flags", "header",
                                  "decide", "python", "numpy"])
def test_the_batch_build_key_covers_each_input(what, batch_source, monkeypatch):
    """The SIMD loop's cache name: its hash, the compiler, its version, the CPU -march=native
    resolves to, every flag, the loop's header, the decisions' header, Python and NumPy."""
    def key(source_hash="a" * 64, compiler="cc"):
        return _batch_build.build_key(batch_source, source_hash, compiler)

    base = key()
    assert key() == base
    if what == "source_hash":
        assert key(source_hash="c" * 64) != base
        return
    if what == "compiler":
        assert key(compiler="clang") != base
        return
    if what == "version":
        monkeypatch.setattr(_batch_build, "_compiler_version", lambda compiler: "cc 2.0")
    elif what == "cpu":
        monkeypatch.setattr(_batch_build, "_native_target", lambda compiler: "cpu B")
    elif what == "flags":
        monkeypatch.setattr(_batch_build, "KERNEL_FLAGS", (*_batch_build.KERNEL_FLAGS, "-O2"))
    elif what == "header":
        batch_source.with_suffix(".h").write_text("/* header, edited */\n")
    elif what == "decide":
        (batch_source.parent / "flexjac_decide.h").write_text("/* decide, edited */\n")
    elif what == "python":
        monkeypatch.setattr(sys, "version", sys.version + " (other)")
    else:
        monkeypatch.setattr(np, "__version__", np.__version__ + ".post1")
    assert key() != base


# --- the derivation's source key and the user-effects cache --------------------------------------
def _derivation(folder: Path) -> Derivation:
    return Derivation(argv=("python", "-m", "derive"), cwd=None, folder=folder)


@pytest.fixture
def derive_folder(tmp_path):
    folder = tmp_path / "derive"
    (folder / "sub").mkdir(parents=True)
    (folder / "a.py").write_text("A = 1\n")
    (folder / "sub" / "b.py").write_text("B = 2\n")
    (folder / "t.in").write_text("template\n")
    return folder


@pytest.mark.parametrize("edit", ["content", "template", "rename", "new file"])
def test_the_derivation_source_key_covers_every_source_file(derive_folder, edit):
    """Every .py and .in below the derivation: its content and its path; not its byte code."""
    key = _derivation(derive_folder).source_key()
    (derive_folder / "__pycache__").mkdir()
    (derive_folder / "__pycache__" / "a.cpython-311.pyc").write_bytes(b"\0bytecode")
    (derive_folder / "notes.txt").write_text("not a source\n")
    assert _derivation(derive_folder).source_key() == key
    if edit == "content":
        (derive_folder / "sub" / "b.py").write_text("B = 3\n")
    elif edit == "template":
        (derive_folder / "t.in").write_text("template, edited\n")
    elif edit == "rename":
        (derive_folder / "sub" / "b.py").rename(derive_folder / "sub" / "c.py")
    else:
        (derive_folder / "sub" / "new.py").write_text("\n")
    assert _derivation(derive_folder).source_key() != key


def test_the_user_effects_key_covers_each_files_content_and_the_derivation(derive_folder, tmp_path):
    """_key(files, derivation): an edited effects file, another of several, or an edited
    derivation each give another key; the same bytes (even moved) the same key."""
    e1, e2 = tmp_path / "one.py", tmp_path / "two.py"
    e1.write_text("EFFECT = 1\n")
    e2.write_text("EFFECT = 2\n")
    d = _derivation(derive_folder)
    base = UE._key([e1, e2], d)
    moved = tmp_path / "moved.py"
    shutil.copy(e1, moved)
    assert UE._key([moved, e2], d) == base
    e2.write_text("EFFECT = 2.5\n")
    assert UE._key([e1, e2], d) != base
    e2.write_text("EFFECT = 2\n")
    assert UE._key([e1, e2], d) == base
    e1.write_text("EFFECT = 1.5\n")
    assert UE._key([e1, e2], d) != base
    e1.write_text("EFFECT = 1\n")
    (derive_folder / "a.py").write_text("A = 2\n")
    assert UE._key([e1, e2], d) != base


def test_an_edited_effects_file_is_derived_again_not_served_from_the_cache(derive_folder, tmp_path,
                                                                          monkeypatch):
    """prepare(files) with a stand-in derivation: the first call derives, the same file again
    does not, the file edited derives again and names the new content (no stale derivation)."""
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(UE, "_needs", lambda: _derivation(derive_folder))
    runs = []

    def derive(paths, out, derive):
        runs.append([p.read_text() for p in paths])
        out.mkdir(parents=True, exist_ok=True)
        meta = [{"name": f"user_{k}", "sha256": hashlib.sha256(p.read_bytes()).hexdigest(),
                 "text": p.read_text()} for k, p in enumerate(paths)]
        (out / "manifest.json").write_text(json.dumps({"model_meta": {"user_effects": meta}}))

    monkeypatch.setattr(UE, "derive_user_effects", derive)
    effects = tmp_path / "mine.py"
    effects.write_text("EFFECT = 1\n")
    f1, m1 = UE.prepare([effects])
    f2, _ = UE.prepare([effects])
    assert f2 == f1 and len(runs) == 1
    effects.write_text("EFFECT = 2\n")
    f3, m3 = UE.prepare([effects])
    assert f3 != f1 and len(runs) == 2 and m3[0]["text"] == "EFFECT = 2\n"
    assert m1[0]["text"] == "EFFECT = 1\n"


# --- the diagnosis's sensitivity memo --------------------------------------------------------
@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    from flexjac.cli.command import main
    from flexjac.dataset import load_dataset
    from flexjac.diagnose.candidates import Rows

    folder = tmp_path_factory.mktemp("sensitivity-session")
    assert main(["simulate-dataset", "--effect", "none", "--samples", "40", "--seed", "2",
                 "--out", str(folder), "--quiet"]) == 0
    return Rows.from_dataset(load_dataset(folder / "session.csv"))


@pytest.mark.parametrize("second", [
    ("tip_angle_bias", {"tip_angle_bias": 0.004}),       # another coordinate
    ("distributed_load", {"distributed_load": 0.002}),   # another effect
    (("tip_angle_bias", "wrist_clamp"), {"tip_angle_bias": 0.001}),  # same coordinates
    ("tip_angle_bias", {"tip_angle_bias": 0.001}),       # the same model: the kept answer
])
def test_the_kept_sensitivities_are_those_of_the_model_asked(rows, second):
    """Evaluator.sensitivity keeps S and s per model (effects and coordinates): after one model,
    another one's are what a fresh Evaluator computes for it, bit for bit; the same model asked
    again is handed the kept arrays."""
    from flexjac.diagnose.candidates import Candidate, Evaluator

    ev = Evaluator(rows)
    first = Candidate(("tip_angle_bias",), {"tip_angle_bias": 0.001})
    kept_first = ev.sensitivity(first)
    effects = second[0] if isinstance(second[0], tuple) else (second[0],)
    model = Candidate(effects, second[1])
    got, fresh = ev.sensitivity(model), Evaluator(rows).sensitivity(model)
    for g, f in zip(got, fresh):
        assert (g is None and f is None) or np.array_equal(g, f)
    if model == first:
        assert got[0] is kept_first[0]
