"""`python -m derive [--check | --update] [--model MODEL.toml] [--out DIR]`."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from derive.codegen import artifact as codegen


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    p.add_argument("--check", action="store_true", help="fail if generated/ is stale")
    p.add_argument("--update", action="store_true", help="rewrite generated/ (the default action)")
    p.add_argument("--model", type=Path, help="model.toml naming effects to add (flexjac diagnose)")
    p.add_argument("--out", type=Path, help="output folder (default: generated/, or a model's own)")
    p.add_argument("--user-effects", type=Path, nargs="+", metavar="FILE",
                   help="write the predict functions with these user effects to --out "
                   "(flexjac diagnose --effects)")
    args = p.parse_args(argv)
    if args.user_effects:
        from derive.effects import user_effects

        if args.out is None:
            p.error("--user-effects needs --out")
        return user_effects.user_main(args.user_effects, args.out)
    if args.model is not None:
        from derive.effects import models

        return models.main(args.model, args.out, check=args.check)
    root = args.out or codegen.GENERATED
    artifacts = {"paper": root / "paper", "catalogue": root / "catalogue", "wrench": root / "wrench",
                 "threed": root / "threed"}
    if args.check:
        problems = [p for folder in artifacts.values() for p in codegen.check(folder)]
        for line in problems:
            print(f"check-generated: {line}", file=sys.stderr)
        if not problems:
            print(f"check-generated: {root} is up to date with derive/")
        return 1 if problems else 0
    from derive.effects import models

    t0 = time.perf_counter()
    root.mkdir(parents=True, exist_ok=True)
    (root / "__init__.py").write_text(f'"""{codegen.STAMP}\nThe shipped model artifacts '
                                      '(package data of flexjac.artifacts)."""\n')
    docs = None if args.out else codegen.ROOT / "docs"
    for name, folder in artifacts.items():
        if name == "threed":  # the 3-D model (derive/threed/artifact.py: its own layout writer)
            from derive.threed import artifact as artifact3d

            manifest = artifact3d.generate(folder)
            ops = sum(f["operations"] for f in manifest["functions"])
            print(f"regenerate: {name}: {len(manifest['functions'])} functions, {ops} operations, "
                  f"{len(manifest['facts'])} facts checked -> {folder}")
            continue
        if name == "wrench":  # the wrist wrench and the fusion of sensors (derive/wrench/wrench.py)
            from derive.wrench import fusion, wrench
            from derive.wrench import simd as wrench_simd

            kw = {"prefix": "flexjac_wrench_", "specs": fusion.specs(), "model_name": "wrench",
                  "batch": False, "docs": None, "extra_facts": wrench.check(),
                  "extra_files": wrench_simd.files(codegen.STAMP),
                  "model_meta": {"reasons": wrench.REASONS, "newton_tol": wrench.NEWTON_TOL,
                                 "fusion_state": list(fusion.STATE), "fusion_axes": list(fusion.AXES),
                                 "fusion_derived": list(fusion.DERIVED),
                                 "fusion_steps": fusion.FUSE_STEPS,
                                 "fusion_clamped_state": list(fusion.CLAMPED_STATE),
                                 "fusion_clamped_derived": list(fusion.CLAMPED_DERIVED),
                                 "pinned_kernel": wrench_simd.manifest_entry()}}
        else:
            kw = ({"docs": docs} if name == "paper" else
                  {"prefix": "flexjac_catalogue_", "specs": models.parametric_catalogue(),
                   "model_name": "catalogue", "batch": False, "docs": None})
        manifest = codegen.generate(folder, **kw)
        ops = sum(f["operations"] for f in manifest["functions"])
        print(f"regenerate: {name}: {len(manifest['functions'])} functions, {ops} operations, "
              f"{len(manifest['facts'])} facts checked -> {folder}")
    print(f"regenerate: {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
