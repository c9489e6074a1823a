"""`python -m derive [--check | --update] [--model MODEL.toml] [--out DIR]`."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from derive import codegen


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    p.add_argument("--check", action="store_true", help="fail if generated/ is stale")
    p.add_argument("--update", action="store_true", help="rewrite generated/ (the default action)")
    p.add_argument("--model", type=Path, help="model.toml naming effects to add (flexjac diagnose)")
    p.add_argument("--out", type=Path, help="output folder (default: generated/, or a model's own)")
    args = p.parse_args(argv)
    if args.model is not None:
        from derive import models

        return models.main(args.model, args.out, check=args.check)
    out = args.out or codegen.GENERATED
    if args.check:
        problems = codegen.check(out)
        for line in problems:
            print(f"check-generated: {line}", file=sys.stderr)
        if not problems:
            print(f"check-generated: {out} is up to date with derive/")
        return 1 if problems else 0
    t0 = time.perf_counter()
    manifest = codegen.generate(out)
    ops = sum(f["operations"] for f in manifest["functions"])
    print(f"regenerate: {len(manifest['functions'])} functions, {ops} operations, "
          f"{len(manifest['facts'])} facts checked, {time.perf_counter() - t0:.1f} s -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
