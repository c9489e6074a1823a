"""The artifacts of the effects, on the planar writer: the parametric catalogue
(generated/catalogue: every effect of the dataset contract, its parameters as inputs) and a
model.toml's specialized model (`python -m derive --model`, derive/effects/models.py)."""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

from ..codegen import artifact
from ..planar.artifact import planar
from . import effects, models


def _specs() -> list:
    return models.parametric_catalogue()


#: No derivatives in its C: load_model compiles it on first use (derive/planar/artifact.py).
CATALOGUE = planar("catalogue", "flexjac_catalogue_", specs=_specs, differentiated=())


def output_folder(model_path: Path) -> Path:
    return Path(model_path).parent / "generated"


def main(model_path: Path, out: Path | None, check: bool = False, trust: bool = False) -> int:
    try:
        spec = models.load_toml(model_path, trust=trust)
    except models.ModelFileError as exc:
        print(f"regenerate: error: {exc}", file=sys.stderr)
        return 2
    out = out or output_folder(model_path)
    toml_sha256 = hashlib.sha256(Path(model_path).read_bytes()).hexdigest()  # load_model's key
    extra = Path(model_path).read_bytes() + models.user_bytes(spec)
    if check:
        problems = artifact.check(out, model_extra=extra)
        for p in problems:
            print(f"check-generated: {p}", file=sys.stderr)
        return 1 if problems else 0
    specs = models.catalogue(spec)
    meta = {"length_m": spec.length_m, "ei_n_m2": spec.ei_n_m2, "model_toml_sha256": toml_sha256,
            "effects": spec.effects, "clamp": spec.clamp,
            "numeric_effects": [e for e in spec.effects if e in effects.RUNTIME],
            "user_effects": [e.meta() for e in spec.user]}
    manifest = artifact.write(planar(spec.name, f"flexjac_{spec.name}_", specs=lambda: specs,
                                     model_extra=extra, model_meta=lambda: meta), out)
    ops = sum(f["operations"] for f in manifest["functions"])
    print(f"regenerate: model '{spec.name}' ({', '.join(spec.effects) or 'no effects'}): "
          f"{len(manifest['functions'])} functions, {ops} operations -> {out}")
    return 0
