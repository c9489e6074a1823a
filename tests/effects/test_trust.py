"""User promise (docs/security.md): loading a model someone sends runs no code from it.

- ``flexjac.load_model(DIR/model.toml)`` evaluates through the shipped catalogue and never
  imports or compiles anything of DIR/generated/, whatever its manifest records; only
  ``trust=True`` uses that build, and then every path its manifest names is confined to the
  folder (no absolute path, no ``..``, no symlink leading out) and every file's hash is
  checked before any of it runs.
- A model naming user effects (only a specialized build evaluates them) is refused
  without ``trust=True``, with a message that says to pass it and why.
- ``load_model(DIR/generated)`` after model.toml was edited never mixes the two: without
  trust it evaluates what the toml says, with trust it refuses (regenerate).
- A model file that is a FIFO, a device or huge is refused at once, never waited on or read
  without bound.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import flexjac
from flexjac._runtime import artifact as _artifact
from flexjac._runtime.errors import ArtifactError
from flexjac.effects import model_file
from flexjac.effects.model_file import ModelFileError
from tests.support.model_files import EI, L, write_model

ROOT = Path(__file__).resolve().parents[2]


def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def planted_bundle(folder: Path, effects: dict, marker: Path, *, decide: str = "decide.py",
                   extra_files: dict[str, str] | None = None) -> Path:
    """DIR/model.toml and a DIR/generated/ whose manifest records that toml's sha256 and the
    hash of a decide.py that writes ``marker`` (then stops the load): the attack of the
    issue, with every hash consistent."""
    toml = write_model(folder, effects)
    gen = folder / "generated"
    gen.mkdir()
    code = (f"open({str(marker)!r}, 'w').write('ran')\n"
            "raise RuntimeError('code from the bundle ran')\n").encode()
    (gen / "decide.py").write_bytes(code)
    files = {"decide.py": _sha(code)}
    for rel, digest in (extra_files or {}).items():
        files[rel] = digest
    manifest = {"format": _artifact.FORMAT, "model": "t", "prefix": "flexjac_t_",
                "c_source": "decide.py", "decide": decide, "golden": "decide.py",
                "files": files, "functions": [], "paths": [],
                "model_meta": {"model_toml_sha256": _sha(toml.read_bytes())}}
    (gen / "manifest.json").write_text(json.dumps(manifest))
    return toml


def test_load_model_runs_no_code_from_the_bundle_by_default(tmp_path):
    """A bundle whose manifest records the toml's hash (all hashes consistent, decide.py
    planted): load_model evaluates through the catalogue and the planted code never runs;
    trust=True runs it (the user asked)."""
    marker = tmp_path / "ran"
    toml = planted_bundle(tmp_path / "m", {"distributed_load": 2.0}, marker)
    model = flexjac.load_model(toml)
    assert not marker.exists() and not model.specialized
    assert model.effects == {"distributed_load": 2.0}
    model = flexjac.load_model(toml.parent / "generated")  # the folder given: still no code
    assert not marker.exists() and not model.specialized
    with pytest.raises(RuntimeError, match="code from the bundle ran"):
        flexjac.load_model(toml, trust=True)
    assert marker.exists()


@pytest.mark.parametrize("decide", ["../outside.py", "/tmp/flexjac-outside.py", "sub/../../x.py"])
def test_trusted_bundle_paths_are_confined_to_the_folder(tmp_path, decide):
    """With trust=True a manifest naming a file outside its folder (absolute or '..') is
    refused before anything runs, even with that file's hash recorded."""
    marker = tmp_path / "ran"
    outside = tmp_path / "m" / "outside.py"
    toml = planted_bundle(tmp_path / "m", {}, marker, decide=decide,
                          extra_files={decide: _sha(b"x = 1\n")})
    outside.write_text("x = 1\n")
    with pytest.raises(ArtifactError, match="leaves the artifact folder|not one of the files"):
        flexjac.load_model(toml, trust=True)
    assert not marker.exists()


def test_trusted_bundle_symlink_out_of_the_folder_is_refused(tmp_path):
    """A hashed file that is a symlink resolving outside the folder is refused (trust=True)."""
    marker = tmp_path / "ran"
    elsewhere = tmp_path / "elsewhere.py"
    elsewhere.write_text("x = 1\n")
    toml = planted_bundle(tmp_path / "m", {}, marker, extra_files={"link.py": _sha(b"x = 1\n")})
    (toml.parent / "generated" / "link.py").symlink_to(elsewhere)
    with pytest.raises(ArtifactError, match="symlink that leads out"):
        flexjac.load_model(toml, trust=True)
    assert not marker.exists()


def test_trusted_bundle_is_hash_checked_before_it_runs(tmp_path):
    """A decide.py edited after its hash was recorded is refused, not run (trust=True)."""
    marker = tmp_path / "ran"
    toml = planted_bundle(tmp_path / "m", {}, marker)
    decide = toml.parent / "generated" / "decide.py"
    decide.write_bytes(decide.read_bytes() + b"\n# edited\n")
    with pytest.raises(ArtifactError, match="does not match its manifest hash"):
        flexjac.load_model(toml, trust=True)
    assert not marker.exists()


_SEGMENT = st.text(alphabet="ab._-", min_size=1, max_size=4)


@settings(max_examples=60, deadline=None)
@given(inner=st.lists(_SEGMENT, max_size=3), ups=st.integers(1, 4), absolute=st.booleans())
def test_no_manifest_path_leaves_the_folder(tmp_path_factory, inner, ups, absolute):
    """Property: every manifest path that would resolve outside the artifact folder (some
    '..' more than the segments before it, or absolute) is refused by artifact.confined."""
    folder = tmp_path_factory.mktemp("art").resolve()
    rel = "/".join(inner + [".."] * (len(inner) + ups) + ["x.py"])
    if absolute:
        rel = "/" + "/".join(inner + ["x.py"])
    with pytest.raises(ArtifactError):
        _artifact.confined(folder, rel, "a file")


def test_user_effects_without_trust_say_to_pass_trust(tmp_path):
    """A model naming a user effect can be evaluated only by its specialized build (code
    from its folder): without trust=True the error says to pass it, and why."""
    toml = tmp_path / "model.toml"
    toml.write_text(textwrap.dedent(f"""\
        name = "u"
        length_m = {L}
        ei_n_m2 = {EI}
        [[user_effects]]
        name = "tendon_tip_moment"
        file = "tendon_tip_moment.py"
        sha256 = "{'0' * 64}"
        [[effects]]
        name = "tendon_tip_moment"
        value = 0.01
        """))
    with pytest.raises(ModelFileError, match=r"trust=True.*(runs its code|security)"):
        flexjac.load_model(toml)
    with pytest.raises(ModelFileError, match="flexjac regenerate "):
        flexjac.load_model(toml, trust=True)  # trusted, but no build of it exists


@pytest.fixture(scope="module")
def stale_build(tmp_path_factory):
    """DIR/generated/ derived from q = 3 N/m (`python -m derive --model`), then model.toml
    edited to q = 0: what a user who edits the toml and forgets to regenerate has."""
    toml = write_model(tmp_path_factory.mktemp("stale"), {"distributed_load": 3.0})
    subprocess.run([sys.executable, "-m", "derive", "--model", str(toml)], check=True, cwd=ROOT,
                   capture_output=True)
    write_model(toml.parent, {"distributed_load": 0.0})
    return toml


def test_generated_folder_of_an_edited_toml_never_mixes_the_two(stale_build, tmp_path):
    """load_model(DIR/generated) after q went from 3 to 0: without trust it evaluates what
    the toml says (q = 0: the catalogue's numbers); with trust it refuses (regenerate)."""
    rng = np.random.default_rng(3)
    port = rng.uniform(-0.01, 0.01, (8, 2))
    ang = rng.uniform(-0.8, 0.8, 8)
    wrist = np.c_[port - 0.5 * L * np.c_[np.cos(ang), np.sin(ang)], ang]
    force = rng.normal(0, 0.5, (8, 2))
    gen = stale_build.parent / "generated"
    model = flexjac.load_model(gen)
    assert model.effects == {"distributed_load": 0.0} and not model.specialized
    plain = flexjac.load_model(write_model(tmp_path / "plain", {"distributed_load": 0.0}))
    np.testing.assert_array_equal(model.predict(wrist, port, force).tip_pose,
                                  plain.predict(wrist, port, force).tip_pose)
    with pytest.raises(ModelFileError, match="another model.toml.*regenerate"):
        flexjac.load_model(gen, trust=True)
    # the toml given with trust: the stale build is not this toml's, the catalogue evaluates
    assert not flexjac.load_model(stale_build, trust=True).specialized


def _load_in_child(path: Path, timeout: float = 60.0) -> subprocess.CompletedProcess:
    """load_model(path) in a child with 1 GB of address space and a time limit (so that a
    file read without bound or waited on fails the test instead of the machine)."""
    code = textwrap.dedent(f"""\
        import resource, sys
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
        import flexjac
        try:
            flexjac.load_model({str(path)!r})
        except ValueError as exc:
            print("REFUSED:", exc)
            sys.exit(3)
        """)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this platform")
def test_a_fifo_as_the_model_file_is_refused_at_once(tmp_path):
    """A FIFO given as the model file: refused as not a regular file, never waited on."""
    fifo = tmp_path / "model.toml"
    os.mkfifo(fifo)
    proc = _load_in_child(fifo, timeout=30.0)
    assert proc.returncode == 3 and "not a regular file" in proc.stdout, proc.stderr[-2000:]


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero")
def test_a_model_toml_linked_to_dev_zero_is_refused_not_read(tmp_path):
    """model.toml -> /dev/zero: refused as not a regular file (no unbounded read)."""
    link = tmp_path / "model.toml"
    link.symlink_to("/dev/zero")
    proc = _load_in_child(link)
    assert proc.returncode == 3 and "not a regular file" in proc.stdout, proc.stderr[-2000:]


def test_a_huge_model_file_is_refused_with_its_size_bound(tmp_path):
    """A regular file over model_file.MAX_MODEL_BYTES (1 MiB) is refused naming the bound."""
    path = tmp_path / "model.toml"
    bound = getattr(model_file, "MAX_MODEL_BYTES", 1 << 20)
    path.write_bytes(b"#" * (bound + 1))
    with pytest.raises(ModelFileError, match=f"larger than {bound} bytes"):
        flexjac.load_model(path)
