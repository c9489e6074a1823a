"""`python -m derive [--check | --update] [--model MODEL.toml [--trust]] [--out DIR]`."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .codegen import artifact, registry
from .codegen.spec import STAMP


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    p.add_argument("--check", action="store_true", help="fail if generated/ is stale")
    p.add_argument("--update", action="store_true", help="rewrite generated/ (the default action)")
    p.add_argument("--model", type=Path, help="model.toml naming effects to add (flexjac diagnose)")
    p.add_argument("--out", type=Path, help="output folder (default: generated/, or a model's own)")
    p.add_argument("--user-effects", type=Path, nargs="+", metavar="FILE",
                   help="write the predict functions with these user effects to --out "
                   "(flexjac diagnose --effects)")
    p.add_argument("--trust", action="store_true",
                   help="with --model: also run [[user_effects]] files outside the model's "
                   "folder (their sha256 is checked first either way; docs/security.md)")
    args = p.parse_args(argv)
    if args.user_effects:
        from .effects import user_effects

        if args.out is None:
            p.error("--user-effects needs --out")
        return user_effects.user_main(args.user_effects, args.out)
    if args.model is not None:
        from .effects import artifact as effects_artifact

        return effects_artifact.main(args.model, args.out, check=args.check, trust=args.trust)
    root = args.out or artifact.GENERATED
    if args.check:
        problems = [p for art in registry.ARTIFACTS for p in artifact.check(root / art.name)]
        for line in problems:
            print(f"check-generated: {line}", file=sys.stderr)
        if not problems:
            print(f"check-generated: {root} is up to date with derive/")
        return 1 if problems else 0
    t0 = time.perf_counter()
    root.mkdir(parents=True, exist_ok=True)
    (root / "__init__.py").write_text(f'"""{STAMP}\nThe shipped model artifacts '
                                      '(package data of flexjac.artifacts)."""\n')
    docs = None if args.out else artifact.ROOT / "docs"  # reports only beside the shipped artifacts
    for art in registry.ARTIFACTS:
        folder = root / art.name
        manifest = artifact.write(art, folder, docs=docs)
        ops = sum(f["operations"] for f in manifest["functions"])
        print(f"regenerate: {art.name}: {len(manifest['functions'])} functions, {ops} operations, "
              f"{len(manifest['facts'])} facts checked -> {folder}")
    print(f"regenerate: {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
