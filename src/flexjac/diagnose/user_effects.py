"""``flexjac diagnose --effects FILE``: candidates a user adds, beside the contract's.

A user effects file describes one effect in SymPy (derive/effects/user_effects.py: its name,
parameter, unit, bounds, scale and the shape it adds to the beam).  :func:`prepare`
derives and generates the predict functions with it (``python -m derive --user-effects
FILE --out CACHE``, in a cache folder keyed by the files' and derive/'s hashes, never in
the installed package), and the runtime compiles them on first use (flexjac._runtime.build, cached
by hash).  :func:`registered` makes them candidates for the diagnoses run inside it: their
names join CANDIDATES/PARAMETRIC and model.toml's known effects, the Evaluator uses the
user catalogue, and a model.toml naming one records its file ([[user_effects]]), which
``flexjac regenerate MODEL.toml`` (``make regenerate MODEL=...`` in a checkout) folds in.

Deriving needs SymPy and CasADi (``pip install 'flexjac[derive]'``; the derivation itself
ships in the wheel as flexjac._derive, flexjac._runtime.derivation finds it): without them
``--effects`` is refused with that message; the rest of diagnose never imports either.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from flexjac._runtime import build as _build
from flexjac._runtime import derivation as _derivation
from flexjac.effects import model_file

from . import candidates, report


class UserEffectsError(ValueError):
    """An effects file that cannot be used, or no means to derive it (names what and why)."""


def _needs() -> _derivation.Derivation:
    try:
        return _derivation.locate("--effects")
    except _derivation.DerivationUnavailable as exc:
        raise UserEffectsError(str(exc)) from None


def _key(paths: list[Path], derive: _derivation.Derivation) -> str:
    h = hashlib.sha256(derive.source_key().encode())
    for path in paths:
        h.update(path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def prepare(files, progress=None) -> tuple[Path, list[dict]]:
    """(the user catalogue's folder, each effect's metadata) for the effects files ``files``
    (derived once per content; UserEffectsError for a file that cannot be used)."""
    derive = _needs()
    paths = [Path(f).resolve() for f in files]
    for path in paths:
        if not path.is_file():
            raise UserEffectsError(f"{path}: --effects: no such effects file")
    folder = _build.cache_dir() / "user-effects" / _key(paths, derive)
    if not (folder / "manifest.json").is_file():
        if progress:
            progress(f"deriving the user effects of {', '.join(p.name for p in paths)} -> {folder}")
        folder.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=folder.parent, prefix=".derive-"))
        try:
            proc = subprocess.run([*derive.argv, "--user-effects", *map(str, paths),
                                   "--out", str(tmp)], cwd=derive.cwd, capture_output=True, text=True)
            if proc.returncode != 0:
                lines = [line for line in proc.stderr.splitlines() if line.strip()]
                message = lines[-1] if lines else f"exit {proc.returncode}"
                raise UserEffectsError(f"--effects: {message.removeprefix('regenerate: error: ')}")
            try:
                os.replace(tmp, folder)
            except OSError:  # another process derived it meanwhile
                pass
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    meta = json.loads((folder / "manifest.json").read_text())["model_meta"]["user_effects"]
    return folder, meta


def _scale(text: str):
    import sympy as sp

    L, ei = sp.symbols("L ei_user", positive=True)
    expr = sp.sympify(text, locals={"L": L, "ei_user": ei})
    return sp.lambdify((L, ei), expr, modules="math")


@contextlib.contextmanager
def registered(files, progress=None):
    """Within this block, diagnose considers the effects of ``files`` too (module
    docstring); nothing changes when ``files`` is empty."""
    files = list(files or [])
    if not files:
        yield []
        return
    folder, meta = prepare(files, progress)
    names = [m["name"] for m in meta]
    saved = (list(candidates.CANDIDATES), list(candidates.PARAMETRIC), candidates.USER)
    try:
        candidates.CANDIDATES.extend(names)
        candidates.PARAMETRIC.extend(names)
        for m in meta:
            candidates.UNITS[m["name"]] = m["unit"]
            candidates.BOUNDS[m["name"]] = tuple(m["bounds"])
            report.SYMBOLS[m["name"]] = m["parameter"]
            model_file.USER_EFFECTS[m["name"]] = (m["parameter"], m["unit"], m["file"], m["sha256"])
        candidates.USER = candidates.UserCatalogue(folder, names,
                                                   {m["name"]: _scale(m["scale"]) for m in meta})
        yield names
    finally:
        candidates.CANDIDATES[:], candidates.PARAMETRIC[:], candidates.USER = saved
        for name in names:
            for table in (candidates.UNITS, candidates.BOUNDS, report.SYMBOLS, model_file.USER_EFFECTS):
                table.pop(name, None)
