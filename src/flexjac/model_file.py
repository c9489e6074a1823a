"""model.toml, as `flexjac diagnose` writes it and :func:`flexjac.load_model` reads it.

(Placeholder until the reliability work lands: parses the known keys only.)
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

EFFECTS = ("distributed_load", "wrist_clamp", "tip_angle_bias", "stiffness_scale",
           "port_compliance", "large_deflection")
_NO_VALUE = ("wrist_clamp", "large_deflection")


@dataclass(frozen=True)
class ModelToml:
    name: str
    length_m: float
    ei_n_m2: float
    effects: dict = field(default_factory=dict)
    source: str = ""


def read_model_toml(path) -> ModelToml:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ValueError(f"{path}: no such model file") from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"{path}: not a readable TOML model file: {exc}") from None
    for key in ("length_m", "ei_n_m2"):
        v = data.get(key)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
            raise ValueError(f"{path}: {key} must be a finite number > 0, got {v!r}")
    effects = {}
    for i, entry in enumerate(data.get("effects", [])):
        name = entry.get("name") if isinstance(entry, dict) else None
        if name == "none":
            continue
        if name not in EFFECTS:
            raise ValueError(f"{path}: effects[{i}].name {name!r} is not one of {', '.join(EFFECTS)}")
        value = entry.get("value")
        if name in _NO_VALUE:
            effects[name] = None
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ValueError(f"{path}: effects[{i}] {name} needs a finite value")
        effects[name] = float(value)
    return ModelToml(str(data.get("name", path.stem)), float(data["length_m"]), float(data["ei_n_m2"]),
                     effects, str(data.get("source", "")))
