"""A model artifact: a folder of generated code that describes itself (derive/codegen/).

``manifest.json`` lists every file with its sha256, the functions with their inputs and
outputs, the path table and the provenance.  :func:`load` reads it and checks every file it
lists before anything is used, so a missing or edited file is an :class:`ArtifactError`
naming that file, never a crash or a silent fallback.  Every path the manifest names must
lie inside the folder (relative, no ``..``, no symlink that leads out) and be one of the
hashed files; ``decide.py`` is executed from the very bytes that were hashed.  A hash proves
that the files are the ones the manifest lists, not who wrote them: loading a folder runs
its code, so only folders the user chose to trust are loaded (docs/security.md).  The
shipped artifacts (the paper's model and the parametric catalogue of effects) are package
data of ``flexjac.artifacts``, found with :mod:`importlib.resources`.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.resources
import importlib.util
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from flexjac._runtime.errors import ArtifactError

PAPER = "paper"
CATALOGUE = "catalogue"
FORMAT = 2


def shipped(name: str) -> Path:
    """The folder of a shipped artifact ("paper", "catalogue" or "wrench")."""
    root = importlib.resources.files("flexjac.artifacts") / name
    path = Path(str(root))
    if not (path / "manifest.json").is_file():
        raise ArtifactError(f"{path / 'manifest.json'} not found: the flexjac installation is "
                            "incomplete (reinstall it; in a checkout run `make regenerate`)")
    return path


@dataclass
class Artifact:
    folder: Path
    manifest: dict
    decide: object  # the generated decide.py module
    functions: dict = field(default_factory=dict)  # name -> manifest entry

    @property
    def name(self) -> str:
        return self.manifest.get("model", "paper")

    def path(self, rel: str) -> Path:
        return self.folder / rel

    def golden(self) -> dict:
        """{function: {"input_arrays": [(P, width) per input], "output_array": (P, n_out),
        "reference", "input_names", "output_names"}}: P points, float64."""
        rel = self.manifest["golden"]
        # keyed by the file's hash too: an artifact regenerated in place has other vectors
        return _golden(self.folder / rel, self.manifest["files"].get(rel, ""))


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def read_manifest(folder: Path) -> dict:
    path = Path(folder) / "manifest.json"
    try:
        manifest = json.loads(path.read_text())
    except FileNotFoundError:
        raise ArtifactError(f"{path} not found: not a flexjac model artifact (give the folder "
                            "`make regenerate` wrote)") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ArtifactError(f"{path}: unreadable manifest ({exc})") from None
    found = manifest.get("format") if isinstance(manifest, dict) else None
    if found != FORMAT:
        raise ArtifactError(f"{path}: manifest format {found}, this flexjac reads format {FORMAT}: "
                            "regenerate the model")
    for key in ("files", "functions", "prefix", "c_source", "decide", "golden", "paths"):
        if key not in manifest:
            raise ArtifactError(f"{path}: manifest has no {key!r}: regenerate the model")
    return manifest


#: Manifest keys that name a file of the artifact (each must be one of its hashed files).
_FILE_KEYS = ("c_source", "c_header", "decide", "casadi_source", "golden")


def confined(folder: Path, rel, what: str) -> Path:
    """``folder / rel`` for a path a manifest names, refused (ArtifactError) unless it is a
    relative path without ``..`` whose every symlink resolves inside ``folder`` (resolved)."""
    mpath = folder / "manifest.json"
    if not isinstance(rel, str) or not rel or "\0" in rel:
        raise ArtifactError(f"{mpath}: {what} must be a file name inside the folder, got {rel!r:.80}")
    parts = Path(rel).parts
    if Path(rel).is_absolute() or rel.startswith(("/", "\\")) or ".." in parts or "\\" in rel:
        raise ArtifactError(f"{mpath}: {what} {rel!r:.80} leaves the artifact folder (an absolute "
                            "path or '..'): refused")
    path = folder / rel
    try:
        inside = path.resolve().is_relative_to(folder)
    except (OSError, RuntimeError):  # a symlink loop
        inside = False
    if not inside:
        raise ArtifactError(f"{path}: a symlink that leads out of the artifact folder {folder}: "
                            "refused")
    return path


def _verified(folder: Path, manifest: dict) -> dict[str, bytes]:
    """{relative path: bytes} of every file the manifest lists, each confined to ``folder``
    and checked against its hash; every other path the manifest names must be one of them."""
    files = manifest["files"]
    if not isinstance(files, dict):
        raise ArtifactError(f"{folder / 'manifest.json'}: 'files' must map paths to sha256")
    named = [(key, manifest.get(key)) for key in _FILE_KEYS if manifest.get(key) is not None]
    named += [(f"functions[{f.get('name')!r}].casadi", f["casadi"])
              for f in manifest["functions"] if isinstance(f, dict) and f.get("casadi")]
    for what, rel in named:
        if rel not in files:
            raise ArtifactError(f"{folder / 'manifest.json'}: {what} {rel!r:.80} is not one of the "
                                "files it hashes: regenerate the model")
    out: dict[str, bytes] = {}
    for rel, digest in files.items():
        path = confined(folder, rel, "a file")
        if not path.is_file():
            raise ArtifactError(f"{path} is missing from the model artifact {folder}")
        data = path.read_bytes()
        if hashlib.sha256(data).hexdigest() != digest:
            raise ArtifactError(f"{path} does not match its manifest hash (edited or damaged): "
                                "regenerate the model instead of editing generated files")
        out[rel] = data
    return out


@functools.lru_cache(maxsize=16)
def _load_cached(folder: str, manifest_digest: str) -> Artifact:
    folder_p = Path(folder)
    manifest = read_manifest(folder_p)
    data = _verified(folder_p, manifest)
    name = f"_flexjac_decide_{manifest_digest[:12]}"
    path = folder_p / manifest["decide"]
    spec = importlib.util.spec_from_loader(name, loader=None, origin=str(path))
    decide = importlib.util.module_from_spec(spec)
    decide.__file__ = str(path)
    # the bytes that were hashed, not the file read again: no window to swap it between
    exec(compile(data[manifest["decide"]], str(path), "exec"), decide.__dict__)
    return Artifact(folder_p, manifest, decide, {f["name"]: f for f in manifest["functions"]})


def load(folder: Path | str) -> Artifact:
    """The artifact in ``folder``, every file checked against the manifest (cached by the
    manifest's own hash, so an artifact rewritten in place is read again)."""
    folder = Path(folder).resolve()
    mpath = folder / "manifest.json"
    try:
        digest = _sha256(mpath)
    except FileNotFoundError:
        raise ArtifactError(f"{mpath} not found: not a flexjac model artifact (give the folder "
                            "`make regenerate` wrote)") from None
    return _load_cached(str(folder), digest)


@functools.lru_cache(maxsize=8)
def _golden(path: Path, digest: str) -> dict:
    raw = json.loads(Path(path).read_text())
    out = {}
    for name, entry in raw.items():
        out[name] = {**entry,
                     "input_arrays": [np.array([p[k] for p in entry["inputs"]], dtype=float)
                                      for k in range(len(entry["input_names"]))],
                     "output_array": np.array([[float(v) for v in row] for row in entry["outputs"]])}
    return out
