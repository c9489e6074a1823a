"""``flexjac diagnose --effects FILE``: candidates a user adds, beside the contract's.

A user effects file describes one effect in SymPy (derive/effects/user_effects.py: its name,
parameter, unit, bounds, scale and the shape it adds to the beam).  :func:`prepare`
derives and generates the predict functions with it (``python -m derive --user-effects
FILE --out CACHE``, in a cache folder keyed by the files' and derive/'s hashes, never in
the installed package), and the runtime compiles them on first use (flexjac._runtime.build,
cached by hash).  The derivation runs the effects file (the user named it, so it is
trusted: docs/security.md) in a child process that dies with diagnose and is killed after
``$FLEXJAC_EFFECTS_TIMEOUT`` s (default 600).  :func:`registered` makes them candidates for
the diagnoses run inside it: their names join CANDIDATES/PARAMETRIC and model.toml's known
effects, the Evaluator uses the user catalogue, and a model.toml naming one records the
file named in this run ([[user_effects]]; copied beside the model.toml when it lies
elsewhere), which ``flexjac regenerate MODEL.toml`` (``make regenerate MODEL=...`` in a checkout) folds
in.

Deriving needs SymPy and CasADi (``pip install 'flexjac[derive]'``; the derivation itself
ships in the wheel as flexjac._derive, flexjac._runtime.derivation finds it): without them
``--effects`` is refused with that message; the rest of diagnose never imports either.
"""

from __future__ import annotations

import contextlib
import ctypes
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

from flexjac._runtime import build as _build
from flexjac._runtime import derivation as _derivation
from flexjac.effects import model_file

from . import candidates, report

#: The default limit on deriving user effects, s (FLEXJAC_EFFECTS_TIMEOUT overrides it): a
#: derivation takes seconds to a minute on a slow machine.
DEFAULT_TIMEOUT_S = 600.0
_PR_SET_PDEATHSIG = 1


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


def timeout_s() -> float:
    """How long the derivation of user effects may take, s: ``$FLEXJAC_EFFECTS_TIMEOUT`` or
    DEFAULT_TIMEOUT_S (a file that loops forever must not hang diagnose)."""
    raw = os.environ.get("FLEXJAC_EFFECTS_TIMEOUT", "")
    try:
        value = float(raw) if raw else DEFAULT_TIMEOUT_S
    except ValueError:
        raise UserEffectsError(f"FLEXJAC_EFFECTS_TIMEOUT must be a number of seconds, got "
                               f"{raw!r}") from None
    if not (value > 0 and math.isfinite(value)):
        raise UserEffectsError(f"FLEXJAC_EFFECTS_TIMEOUT must be a finite number of seconds "
                               f"> 0, got {raw!r}")
    return value


def _die_with_parent() -> None:  # pragma: no cover - runs in the child, before exec
    """Linux: the child gets SIGKILL when the process that started it dies (even by SIGKILL),
    so a derivation never outlives diagnose."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        pass
    if os.getppid() == 1:  # the parent died before prctl took effect
        os._exit(1)


def _kill_group(proc: subprocess.Popen) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


def derive_user_effects(paths: list[Path], out: Path, derive: _derivation.Derivation,
                        timeout: float | None = None) -> None:
    """Run the derivation (``derive.argv``) with ``--user-effects PATHS --out OUT`` in a child
    process of its own session that dies with this process, killed with its group after
    ``timeout`` s (default :func:`timeout_s`); UserEffectsError with the derivation's message."""
    timeout = timeout_s() if timeout is None else timeout
    linux = sys.platform.startswith("linux")
    proc = subprocess.Popen([*derive.argv, "--user-effects", *map(str, paths),
                             "--out", str(out)], cwd=derive.cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=_die_with_parent if linux else None)
    try:
        _, stderr = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        _kill_group(proc)
        raise UserEffectsError(
            f"--effects: deriving {', '.join(p.name for p in paths)} did not finish within "
            f"{timeout:g} s (does the file loop forever?); FLEXJAC_EFFECTS_TIMEOUT sets the "
            "limit, s") from None
    except BaseException:  # Ctrl-C or any error here: the derivation does not outlive it
        _kill_group(proc)
        raise
    if proc.returncode != 0:
        lines = [line for line in stderr.splitlines() if line.strip()]
        message = lines[-1] if lines else f"exit {proc.returncode}"
        raise UserEffectsError(f"--effects: {message.removeprefix('regenerate: error: ')}")


def prepare(files, progress=None) -> tuple[Path, list[dict]]:
    """(the user catalogue's folder, each effect's metadata) for the effects files ``files``
    (derived once per content; UserEffectsError for a file that cannot be used).  The
    metadata's ``file`` is the file named here, in this run, not the one the cache was
    first filled from (which may have moved or gone)."""
    derive = _needs()
    paths = [Path(f).resolve() for f in files]
    for path in paths:
        if not path.is_file():
            raise UserEffectsError(f"{path}: --effects: no such effects file")
    digests = [hashlib.sha256(path.read_bytes()).hexdigest() for path in paths]
    folder = _build.cache_dir() / "user-effects" / _key(paths, derive)
    if not (folder / "manifest.json").is_file():
        if progress:
            progress(f"deriving the user effects of {', '.join(p.name for p in paths)} -> {folder}")
        folder.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=folder.parent, prefix=".derive-"))
        try:
            derive_user_effects(paths, tmp, derive)
            try:
                os.replace(tmp, folder)
            except OSError:  # another process derived it meanwhile
                pass
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    meta = json.loads((folder / "manifest.json").read_text())["model_meta"]["user_effects"]
    by_digest = dict(zip(digests, paths))
    named = []
    for m in meta:
        if m.get("sha256") not in by_digest:
            raise UserEffectsError(f"{folder}: the cached derivation is not of the files named "
                                   "(its hashes differ): delete that folder and run again")
        named.append({**m, "file": str(by_digest[m["sha256"]])})
    return folder, named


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
