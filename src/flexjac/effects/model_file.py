"""model.toml: what `flexjac diagnose` writes and the only thing :func:`read_model_toml` accepts.

The file (also read by derive/effects/models.py for ``make regenerate MODEL=...``)::

    # written by flexjac diagnose; ...       (fixed text: no user data in comments)
    name = "session"                          # [a-z0-9_], the C symbol prefix
    length_m = 0.355                          # m, finite, > 0
    ei_n_m2 = 1.15                            # N m^2, finite, > 0
    source = "path/of/the/dataset.csv"        # free text, TOML-escaped

    [[effects]]
    name = "distributed_load"                 # one of EFFECT_VALUES, at most once
    value = 3.02                              # only for an effect with a parameter

    [[user_effects]]                          # an effect a user added (diagnose --effects)
    name = "tendon_tip_moment"                # then usable in [[effects]] (with a value)
    file = "tendon_tip_moment.py"             # its SymPy file, relative to this model.toml
                                              # (diagnose copies it beside the model.toml)
    sha256 = "..."                            # of that file when diagnosed

Every string is written through :func:`toml_string` (a TOML basic string with
every control character escaped), never interpolated raw, so a dataset path
with a newline or quotes cannot add a line or a key.  Reading is strict
because the model file steers generated code: an unknown key, an unknown or
repeated effect, a value out of its bounds or not a finite number is refused
with a :class:`ModelFileError` (a ValueError) naming the file and the key.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import stat
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from flexjac._runtime.outputs import replacing, write_text

#: effect -> (symbol, unit, lower bound, upper bound, bounds inclusive) of its value, or None
#: for an effect without a parameter.  The names are the contract's effects that diagnose
#: may name (flexjac.diagnose.candidates.CANDIDATES); the bounds are those of diagnose's fit
#: coordinates (kappa in [e^-3, e^3], beta in [-pi, pi], k > 0 finite: a rigid port is no
#: port_compliance at all, d in [0, L/2) (checked against length_m too), |epsilon| < 0.5;
#: tau in s, or in samples for a session without a time column; the F/T sensor's gain g > 0,
#: which only diagnose's wrench section names: no pose depends on it).
EFFECT_VALUES: dict[str, tuple[str, str, float, float, bool] | None] = {
    "distributed_load": ("q", "N/m", -math.inf, math.inf, False),
    "wrist_clamp": None,
    "tip_angle_bias": ("beta", "rad", -math.pi, math.pi, True),
    "stiffness_scale": ("kappa", "-", math.exp(-3.0), math.exp(3.0), True),
    "port_compliance": ("k", "N/m", 0.0, math.inf, False),
    "large_deflection": None,
    "tip_sensor_offset": ("d", "m", 0.0, math.inf, True),
    "stream_lag": ("tau", "s", -math.inf, math.inf, False),
    "wrist_angle_scale": ("epsilon", "-", -0.5, 0.5, False),
    "wrench_scale": ("g", "-", 0.0, math.inf, False),
}
TOP_KEYS = ("name", "length_m", "ei_n_m2", "source", "effects", "user_effects")
#: User effects diagnose is considering (flexjac.diagnose.user_effects registers them while it
#: runs): name -> (symbol, unit, file, sha256).  write_model_toml records the ones named.
USER_EFFECTS: dict[str, tuple[str, str, str, str]] = {}
_NAME = re.compile(r"[a-z0-9_]{1,64}")
# the kappa bound is written as a rounded float; allow that rounding on reading
_BOUND_SLACK = 1e-12


class ModelFileError(ValueError):
    """A model.toml that is not what `flexjac diagnose` writes; names the file and the key."""


@dataclass(frozen=True)
class ModelToml:
    """A parsed model.toml: name (the C symbol prefix), length_m (m), ei_n_m2 (nominal EI,
    N m^2), effects {contract name: value in SI units, None without a parameter} in the
    order named, source (the dataset it was diagnosed from, free text)."""

    name: str
    length_m: float
    ei_n_m2: float
    effects: dict[str, float | None] = field(default_factory=dict)
    source: str = ""
    user_effects: dict[str, tuple[str, str]] = field(default_factory=dict)  # name -> (file, sha256)


def model_name(stem: str) -> str:
    """A dataset's file stem as a model name: lower case, [a-z0-9_], at most 64 characters."""
    return (re.sub(r"[^a-z0-9]+", "_", stem.lower()).strip("_") or "session")[:64].strip("_") \
        or "session"


_ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f",
            "\r": "\\r"}


def toml_string(text: str) -> str:
    """``text`` as a TOML basic string: quotes, backslashes and every control character
    escaped.  A lone surrogate (an undecodable byte of a file name, os.fsdecode's
    surrogateescape) is not valid Unicode in TOML: it is written as the text \\xNN."""
    out = ['"']
    for ch in text:
        code = ord(ch)
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif code < 0x20 or code == 0x7F:
            out.append(f"\\u{code:04X}")
        elif 0xD800 <= code <= 0xDFFF:
            byte = code - 0xDC00 if 0xDC80 <= code <= 0xDCFF else code
            out.append(f"\\\\x{byte:02X}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _toml_float(value: float, what: str) -> str:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"model.toml: {what} must be a finite number, got {value!r}")
    return repr(value)


def write_model_toml(path: str | Path, name: str, length_m: float, ei_n_m2: float,
                     effects: dict[str, float | None], source: str | os.PathLike = "", *,
                     overwrite: bool = False) -> Path:
    """Write ``path`` (model.toml) for the model ``name`` (a file stem: made a valid model
    name) with L = length_m (m), nominal EI = ei_n_m2 (N m^2) and ``effects`` {contract
    name: value or None} in the order named; ``source``: the dataset, recorded as an escaped
    string.  Refuses an existing file unless ``overwrite`` (FileExistsError).  What it writes
    passes :func:`read_model_toml` (checked before the file is written)."""
    path = Path(path)
    lines = ["# written by flexjac diagnose (the dataset it came from: key 'source')",
             "# derive it: flexjac regenerate <this file>; load it: flexjac.load_model(<this file>)",
             f"name = {toml_string(model_name(name))}",
             f"length_m = {_toml_float(length_m, 'length_m')}",
             f"ei_n_m2 = {_toml_float(ei_n_m2, 'ei_n_m2')}",
             f"source = {toml_string(os.fsdecode(source))}"]
    copies: dict[Path, bytes] = {}
    for effect in effects:
        if effect in USER_EFFECTS and effect not in EFFECT_VALUES:
            _, _, file, digest = USER_EFFECTS[effect]
            file, data = _beside(path, effect, Path(file), digest)
            if data is not None:
                copies[path.parent / file] = data
            lines += ["", "[[user_effects]]", f"name = {toml_string(effect)}",
                      f"file = {toml_string(file)}", f"sha256 = {toml_string(digest)}"]
    for effect, value in effects.items():
        spec = EFFECT_VALUES.get(effect) or USER_EFFECTS.get(effect, ("?", "?"))[:2]
        lines += ["", "[[effects]]", f"name = {toml_string(effect)}"]
        if value is not None:
            unit = f"{spec[0]}, {spec[1]}" if spec else "?"
            lines.append(f"value = {_toml_float(value, effect)}  # {unit}")
    text = "\n".join(lines) + "\n"
    parse_model_toml(text, path)  # never write a file that load_model would then refuse
    path.parent.mkdir(parents=True, exist_ok=True)
    for target, data in copies.items():
        _write_new(target, data, overwrite)
    write_text(path, text, overwrite=overwrite)  # a link at path is replaced, not followed
    return path


def _beside(model: Path, effect: str, source: Path, digest: str) -> tuple[str, bytes | None]:
    """(the path to record, relative to the model.toml; the bytes to copy there or None) for
    the user effects file ``source`` the user named in this run.  A file outside the
    model's folder is copied beside it as ``<effect>.py``: regenerating then needs no file
    from elsewhere (and derive runs only effects files inside the model's folder unless
    told to trust others, docs/security.md)."""
    folder = model.parent.resolve()
    source = source.resolve()
    if source.is_relative_to(folder):
        return source.relative_to(folder).as_posix(), None
    try:
        data = source.read_bytes()
    except OSError as exc:
        raise ValueError(f"{source}: the user effects file cannot be read "
                         f"({exc.strerror or exc})") from None
    if hashlib.sha256(data).hexdigest() != digest:
        raise ValueError(f"{source}: the user effects file changed while diagnose ran "
                         "(sha256 differs): run diagnose again")
    return f"{effect}.py", data


def _write_new(target: Path, data: bytes, overwrite: bool) -> None:
    """Write ``data`` to ``target``: a new file, or (``overwrite``) one that replaces what is
    there, a symlink included, without following it.  The same bytes already there: kept."""
    if target.is_file() and not target.is_symlink() and target.read_bytes() == data:
        return
    with replacing(target, "wb", overwrite=overwrite) as handle:
        handle.write(data)


def _number(value, path: Path, key: str, low: float, high: float, inclusive: bool) -> float:
    # bool is an int in Python but not a number in a model file; a TOML integer may have any
    # number of digits, which float() cannot hold
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelFileError(f"{path}: key '{key}' must be a number, got {value!r:.80}")
    try:
        number = float(value)
    except OverflowError:
        raise ModelFileError(f"{path}: key '{key}' must be a finite number, got an integer "
                             f"of {len(str(abs(value)))} digits") from None
    if not math.isfinite(number):
        raise ModelFileError(f"{path}: key '{key}' must be a finite number, got {number!r}")
    slack = _BOUND_SLACK * max(abs(low), abs(high)) if inclusive and math.isfinite(high) else 0.0
    ok = (low - slack <= number <= high + slack) if inclusive else (low < number < high)
    if not ok:
        bracket = "[]" if inclusive else "()"
        raise ModelFileError(f"{path}: key '{key}' must lie in {bracket[0]}{low:.6g}, "
                             f"{high:.6g}{bracket[1]}, got {number!r}")
    return number


def parse_model_toml(text: str, path: str | Path = "model.toml") -> ModelToml:
    """:func:`read_model_toml` on the text of a file (``path`` names it in the messages)."""
    path = Path(path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ModelFileError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:
        raise ModelFileError(f"{path}: not valid TOML: nested too deeply") from None
    unknown = [key for key in data if key not in TOP_KEYS]
    if unknown:
        raise ModelFileError(f"{path}: key '{unknown[0]:.80}': unknown key (a model.toml holds "
                             f"only {', '.join(TOP_KEYS)})")
    for key in ("name", "length_m", "ei_n_m2"):
        if key not in data:
            raise ModelFileError(f"{path}: key '{key}': missing")
    name = data["name"]
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise ModelFileError(f"{path}: key 'name' must be 1 to 64 characters of [a-z0-9_], "
                             f"got {name!r:.80}")
    length = _number(data["length_m"], path, "length_m", 0.0, math.inf, False)
    ei = _number(data["ei_n_m2"], path, "ei_n_m2", 0.0, math.inf, False)
    source = data.get("source", "")
    if not isinstance(source, str):
        raise ModelFileError(f"{path}: key 'source' must be a string, got {source!r:.80}")
    user: dict[str, tuple[str, str]] = {}
    declared = data.get("user_effects", [])
    if not isinstance(declared, list):
        raise ModelFileError(f"{path}: key 'user_effects' must be an array of tables")
    for i, entry in enumerate(declared):
        where = f"user_effects[{i}]"
        if not isinstance(entry, dict) or set(entry) != {"name", "file", "sha256"} or not all(
                isinstance(v, str) for v in entry.values()):
            raise ModelFileError(f"{path}: key '{where}' must hold name, file and sha256 strings")
        if not _NAME.fullmatch(entry["name"]) or entry["name"] in EFFECT_VALUES:
            raise ModelFileError(f"{path}: key '{where}.name' must be a new [a-z0-9_] name, got "
                                 f"{entry['name']!r:.80}")
        user[entry["name"]] = (entry["file"], entry["sha256"])
    entries = data.get("effects", [])
    if not isinstance(entries, list):
        raise ModelFileError(f"{path}: key 'effects' must be an array of tables ([[effects]])")
    effects: dict[str, float | None] = {}
    for i, entry in enumerate(entries):
        where = f"effects[{i}]"
        if not isinstance(entry, dict):
            raise ModelFileError(f"{path}: key '{where}' must be a table ([[effects]])")
        extra = [key for key in entry if key not in ("name", "value")]
        if extra:
            raise ModelFileError(f"{path}: key '{where}.{extra[0]:.80}': unknown key (an effect "
                                 "holds only name and value)")
        effect = entry.get("name")
        if isinstance(effect, str) and effect in user:
            if effect in effects:
                raise ModelFileError(f"{path}: key '{where}.name': {effect} named twice")
            if "value" not in entry:
                raise ModelFileError(f"{path}: key '{where}.value': missing ({effect} is a "
                                     "user effect with a parameter)")
            effects[effect] = _number(entry["value"], path, f"{where}.value", -math.inf,
                                      math.inf, False)
            continue
        if not isinstance(effect, str) or effect not in EFFECT_VALUES:
            raise ModelFileError(f"{path}: key '{where}.name' must be one of "
                                 f"{', '.join(EFFECT_VALUES)}, got {effect!r:.80}")
        if effect in effects:
            raise ModelFileError(f"{path}: key '{where}.name': {effect} named twice")
        spec = EFFECT_VALUES[effect]
        if spec is None:
            if "value" in entry:
                raise ModelFileError(f"{path}: key '{where}.value': {effect} takes no value")
            effects[effect] = None
            continue
        if "value" not in entry:
            raise ModelFileError(f"{path}: key '{where}.value': missing ({effect} needs "
                                 f"{spec[0]} in {spec[1]})")
        effects[effect] = _number(entry["value"], path, f"{where}.value", *spec[2:])
        if effect == "tip_sensor_offset" and not effects[effect] < length / 2:
            raise ModelFileError(f"{path}: key '{where}.value' must be below L/2 = "
                                 f"{length / 2:.6g} m (a tracker behind the middle of the "
                                 f"shaft), got {effects[effect]!r}")
    return ModelToml(name, length, ei, effects, source, user)


#: A model.toml is a few hundred bytes; anything past this is not one (and reading a
#: device or a huge file without bound would hang or exhaust memory).
MAX_MODEL_BYTES = 1 << 20


def read_model_bytes(path: str | Path) -> bytes:
    """The bytes of the model file ``path``: a regular file (a FIFO, device or socket is
    refused, never waited on) of at most MAX_MODEL_BYTES; ModelFileError otherwise."""
    path = Path(path)
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; checked on the open file
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise ModelFileError(f"{path}: no such model file") from None
    except IsADirectoryError:
        raise ModelFileError(f"{path}: is a folder, not a model file") from None
    except OSError as exc:
        raise ModelFileError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        if stat.S_ISDIR(mode):
            raise ModelFileError(f"{path}: is a folder, not a model file")
        raise ModelFileError(f"{path}: not a regular file (a FIFO, device or socket): a "
                             "model file must be a plain file")
    os.set_blocking(fd, True)
    with os.fdopen(fd, "rb") as handle:
        try:
            raw = handle.read(MAX_MODEL_BYTES + 1)
        except OSError as exc:
            raise ModelFileError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if len(raw) > MAX_MODEL_BYTES:
        raise ModelFileError(f"{path}: larger than {MAX_MODEL_BYTES} bytes: not a model file "
                             "(flexjac diagnose writes a few hundred bytes)")
    return raw


def decode_model_text(raw: bytes, path: str | Path) -> str:
    """``raw`` as UTF-8 text; ModelFileError naming ``path`` otherwise."""
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelFileError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None


def read_model_toml(path: str | Path) -> ModelToml:
    """Parse a model.toml written by :func:`write_model_toml`; anything else raises
    :class:`ModelFileError` naming the file and the key (a missing file, one that is not a
    regular file or is larger than MAX_MODEL_BYTES too)."""
    path = Path(path)
    return parse_model_toml(decode_model_text(read_model_bytes(path), path), path)


__all__ = ["EFFECT_VALUES", "MAX_MODEL_BYTES", "ModelFileError", "ModelToml", "decode_model_text",
           "model_name", "parse_model_toml", "read_model_bytes", "read_model_toml",
           "toml_string", "write_model_toml"]
