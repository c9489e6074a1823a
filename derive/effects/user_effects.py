"""Effects a user adds: a small Python file that describes one effect in SymPy.

The file (see examples/effects/tendon_tip_moment.py) defines, at module level::

    NAME = "tendon_tip_moment"      # [a-z0-9_], not a name of the contract
    PARAMETER = "m_t"               # the value's symbol (report, model.toml comment)
    UNIT = "N m"                    # the value's unit
    NEUTRAL = 0.0                   # the value that leaves the paper's model
    BOUNDS = (-2.0, 2.0)            # of the fit coordinate u = value / scale(L, EI)
    DESCRIPTION = "..."             # one line: what is really there

    def scale(L, ei):               # SymPy: the value per unit of the fit coordinate
        return ei / L

    def shape(x, L, ei, value, clamped):
        # SymPy: the deflection the effect adds to the beam, m, in the model frame (x_m
        # along the chord of a pinned wrist, along theta_w of a clamped one; ei the true
        # stiffness kappa EI); clamped: a bool, which wrist condition
        ...

The added shape is superposed on the model's (small deflections are linear).  What is
derived and checked here, each failure naming the file: the pinned shape keeps the
wrist and the tip on the chord and transmits no moment at the pin (y(0) = y(L) =
y''(0) = 0); the clamped one starts clamped (y(0) = y'(0) = 0); both vanish at NEUTRAL,
which must be 0 (u = 0 is the paper's model); scale is positive; BOUNDS hold 0.  The
pinned port force then balances the effect's tip shear: F_t = F_p a / L - EI y^(3)(L)
(the uniform load's rule, re-derived here from the shapes of derive/effects/effects.py).
Generated as the other effects: the value is one more entry of ``params`` (BOUND
inputs), or folded in by ``make regenerate MODEL=...``.
"""

from __future__ import annotations

import hashlib
import importlib.util
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from ..codegen.spec import Spec, sized_inputs
from ..planar import beam
from ..proof import require
from . import effects

#: the symbols a user shape is written in (beam.x_m and beam.L are the model's)
KEI = sp.Symbol("kei_user", positive=True)
EI = sp.Symbol("ei_user", positive=True)


class UserEffectError(ValueError):
    """A user effects file that cannot be used; the message names the file."""


@dataclass(frozen=True, eq=False)
class UserEffect:
    """One user effect: its metadata, and its added shapes as SymPy expressions in beam.x_m,
    beam.L, ``kei`` (kappa EI) and ``value`` (its own symbol)."""

    name: str
    parameter: str
    unit: str
    neutral: float
    bounds: tuple[float, float]
    description: str
    path: Path
    sha256: str
    value: sp.Symbol
    kei: sp.Symbol
    pinned: sp.Expr
    clamped: sp.Expr
    scale: sp.Expr  # in beam.L and EI

    def meta(self) -> dict:
        return {"name": self.name, "parameter": self.parameter, "unit": self.unit,
                "neutral": self.neutral, "bounds": list(self.bounds), "description": self.description,
                "file": str(self.path), "sha256": self.sha256, "scale": str(self.scale),
                "scale_symbols": ["L", "ei"]}


def _module(path: Path, raw: bytes):
    # executed from the bytes read (and hashed) once: no window to swap the file in between
    spec = importlib.util.spec_from_loader(f"flexjac_user_effect_{path.stem}", loader=None,
                                           origin=str(path))
    module = importlib.util.module_from_spec(spec)
    module.__file__ = str(path)
    try:
        exec(compile(raw, str(path), "exec"), module.__dict__)
    except Exception as exc:  # the user's code: any error is theirs, named with the file
        raise UserEffectError(f"{path}: could not be run: {type(exc).__name__}: {exc}") from None
    return module


def locate(model: Path, file: str, *, trust: bool = False) -> Path:
    """The user effects file ``file`` a model.toml ``model`` names (relative to it),
    resolved.  Unless ``trust``, it must lie inside the model's folder (no absolute path,
    no ``..`` or symlink that leads out): a model someone sends must not run a file from
    elsewhere on this machine (docs/security.md)."""
    folder = Path(model).resolve().parent
    path = (folder / file).resolve()
    if not trust and not path.is_relative_to(folder):
        raise UserEffectError(f"{file}: lies outside the model's folder {folder} (an absolute "
                              "path, '..' or a symlink): refused without --trust; copy the "
                              "effects file beside the model.toml, or pass --trust if you "
                              "trust it")
    return path


def _read(path: Path, sha256: str | None) -> bytes:
    if not path.is_file():  # a FIFO or device is no effects file either
        raise UserEffectError(f"{path}: no such effects file")
    raw = path.read_bytes()
    if sha256 is not None and hashlib.sha256(raw).hexdigest() != sha256:
        raise UserEffectError(f"{path} changed since the model was diagnosed (sha256 differs; "
                              "nothing of it was run): diagnose again")
    return raw


def load(path: str | Path, sha256: str | None = None, raw: bytes | None = None) -> UserEffect:
    """Read and check the user effects file ``path`` (module docstring); with ``sha256``,
    its hash is checked before any of it runs."""
    path = Path(path).resolve()
    raw = _read(path, sha256) if raw is None else raw
    m = _module(path, raw)
    missing = [k for k in ("NAME", "PARAMETER", "UNIT", "NEUTRAL", "BOUNDS", "scale", "shape")
               if not hasattr(m, k)]
    if missing:
        raise UserEffectError(f"{path}: defines no {', '.join(missing)} (see docs/diagnose.md, "
                              "'Effects a user adds')")
    name = m.NAME
    if not isinstance(name, str) or not re.fullmatch(r"[a-z][a-z0-9_]{0,40}", name):
        raise UserEffectError(f"{path}: NAME must be 1 to 41 characters of [a-z0-9_], got {name!r}")
    if name in effects.EFFECTS:
        raise UserEffectError(f"{path}: NAME {name!r} is an effect of the contract already")
    try:
        lo, hi = (float(b) for b in m.BOUNDS)
        neutral = float(m.NEUTRAL)
    except (TypeError, ValueError):
        raise UserEffectError(f"{path}: BOUNDS must be two numbers and NEUTRAL a number") from None
    if neutral != 0.0:
        raise UserEffectError(f"{path}: NEUTRAL must be 0 (the value that leaves the paper's "
                              f"model; shift the parameter if needed), got {neutral}")
    if not (lo < 0.0 < hi or lo == 0.0 < hi or lo < 0.0 == hi) or not all(map(math.isfinite, (lo, hi))):
        raise UserEffectError(f"{path}: BOUNDS must be finite with lower < upper and hold 0, "
                              f"got ({lo}, {hi})")
    value = sp.Symbol(f"user_{name}", real=True)
    x, L = beam.x_m, beam.L
    try:
        pinned = sp.sympify(m.shape(x, L, KEI, value, False))
        clamped = sp.sympify(m.shape(x, L, KEI, value, True))
        scale = sp.sympify(m.scale(L, EI))
    except Exception as exc:
        raise UserEffectError(f"{path}: shape() or scale() failed on SymPy symbols: "
                              f"{type(exc).__name__}: {exc}") from None
    effect = UserEffect(name, str(m.PARAMETER), str(m.UNIT), neutral, (lo, hi),
                        str(getattr(m, "DESCRIPTION", "")), path, hashlib.sha256(raw).hexdigest(),
                        value, KEI, pinned, clamped, scale)
    check(effect)
    return effect


def check(e: UserEffect) -> list[str]:
    """The derivation's checks of a user effect (module docstring); raises naming the file."""
    x, L = beam.x_m, beam.L
    allowed = {x, L, e.kei, e.value}
    for label, expr in (("shape(pinned)", e.pinned), ("shape(clamped)", e.clamped)):
        extra = expr.free_symbols - allowed
        if extra:
            raise UserEffectError(f"{e.path}: {label} uses symbols other than x, L, ei, value: "
                                  f"{', '.join(sorted(map(str, extra)))}")
    if e.scale.free_symbols - {L, EI}:
        raise UserEffectError(f"{e.path}: scale(L, ei) uses other symbols")

    def holds(expr, what):
        try:
            require(sp.simplify(expr) == 0, what)
        except Exception:
            raise UserEffectError(f"{e.path}: {what} does not hold") from None

    yp, yc = e.pinned, e.clamped
    holds(yp.subs(x, 0), "pinned: the added shape keeps the wrist on the chord, y(0) = 0")
    holds(yp.subs(x, L), "pinned: the added shape keeps the tip on the chord, y(L) = 0")
    holds(sp.diff(yp, x, 2).subs(x, 0), "pinned: no moment at the wrist pin, y''(0) = 0")
    holds(yc.subs(x, 0), "clamped: y(0) = 0")
    holds(sp.diff(yc, x).subs(x, 0), "clamped: y'(0) = 0 (the wrist holds theta_w)")
    holds(yp.subs(e.value, 0), "shape(pinned) = 0 at the neutral value")
    holds(yc.subs(e.value, 0), "shape(clamped) = 0 at the neutral value")
    positive = sp.simplify(e.scale.subs({L: sp.Rational(1, 3), EI: sp.Rational(7, 5)}))
    if not (positive.is_number and positive > 0):
        raise UserEffectError(f"{e.path}: scale(L, ei) must be positive, got {e.scale}")
    return [f"user effect {e.name} ({e.path.name}): pinned y(0) = y(L) = y''(0) = 0, clamped "
            "y(0) = y'(0) = 0, neutral at 0"]


def shear_rule() -> str:
    """The pinned balance with an added shape, F_t = F_p a / L - EI y_add^(3)(L), reproduces
    the uniform load's moment balance (derive/effects/effects.py)."""
    a, w, ct = beam.a, effects.w, effects.ct
    udl = effects.udl_pinned(beam.x_m, w, beam.L)
    shear = sp.diff(udl, beam.x_m, 3).subs(beam.x_m, beam.L)
    require(sp.simplify((ct + shear) * beam.L / a - effects.pinned_port_force(a, ct, w, beam.L)) == 0,
            "the tip-shear rule reproduces the uniform load's balance")
    return "user effects: the pinned tip-shear balance reproduces the uniform load's (eq. 1 + load)"


def load_all(paths, sha256s=None) -> list[UserEffect]:
    """Every file of ``paths``, checked; names must differ.  With ``sha256s`` (one per
    path), every file's hash is checked before any file runs."""
    paths = [Path(p).resolve() for p in paths]
    sha256s = [None] * len(paths) if sha256s is None else list(sha256s)
    raws = [_read(p, h) for p, h in zip(paths, sha256s, strict=True)]
    out: list[UserEffect] = []
    for p, raw in zip(paths, raws):
        e = load(p, raw=raw)
        if any(o.name == e.name for o in out):
            raise UserEffectError(f"{e.path}: NAME {e.name!r} is defined by another file too")
        out.append(e)
    if out:
        shear_rule()
    return out


def user_catalogue(user) -> list[Spec]:
    """The parametric predict functions (pinned_ and clamped_) with the user effects: params =
    (q, beta, kappa, 1/k, d, epsilon, then each user effect's value): what `flexjac diagnose
    --effects FILE` evaluates its candidates with."""
    bound = sized_inputs([("ei", 1), ("params", 6 + len(user))])
    names = ", ".join(e.name for e in user)
    out = []
    for clamp in (False, True):
        tag = "clamped" if clamp else "pinned"
        out.append(Spec(f"{tag}_predict", f"Tip pose of a dataset row ({tag} wrist) with the "
                        f"contract's effects and the user effects {names}.",
                        sized_inputs(effects.PREDICT_INPUTS[:3] + [("length", 1)]) + bound,
                        effects.PREDICT_OUTPUTS,
                        builder=effects.predict_builder(clamp, sensors=True, user=user)))
    return out


def user_main(paths, out: Path) -> int:
    """`python -m derive --user-effects FILE... --out DIR`: the user catalogue artifact."""
    from ..codegen import artifact
    from ..planar.artifact import planar

    try:
        user = load_all(paths)
    except UserEffectError as exc:
        print(f"regenerate: error: {exc}", file=sys.stderr)
        return 2
    extra = b"".join(e.path.read_bytes() for e in user)
    tag = hashlib.sha256(extra).hexdigest()[:10]
    specs = user_catalogue(user)
    meta = {"user_effects": [e.meta() for e in user]}
    manifest = artifact.write(planar("user_catalogue", f"flexjac_user_{tag}_", specs=lambda: specs,
                                     model_extra=extra, model_meta=lambda: meta), out)
    print(f"regenerate: user effects {', '.join(e.name for e in user)}: "
          f"{len(manifest['functions'])} functions -> {out}")
    return 0
