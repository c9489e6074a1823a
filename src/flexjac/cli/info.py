"""`flexjac info`: which backend is in use, what it was built from, and the functions."""

from __future__ import annotations

import argparse


def describe(model=None) -> dict:
    """Backend, build, versions and generated functions of ``model`` (default: the paper's)."""
    from flexjac import planar
    from flexjac._runtime import batch_build as _batch_build
    from flexjac._runtime.constants import VERSION

    model = model or planar.paper_model()
    b = model.backend
    m = b.manifest
    batch = _batch_build.kernel_for(model) if model._fast is not None else None
    return {
        "version": VERSION,
        "model": m.get("model", "paper"),
        "backend": b.kind,
        "detail": b.detail,
        "simd_batch": None if batch is None else {"library": batch.__file__,
                                                  "variant": getattr(batch, "variant", "native")},
        "generated": str(b.folder),
        "source_hash": m["source_hash"],
        "versions": m["versions"],
        "functions": {f["name"]: f["operations"] for f in m["functions"]},
    }


def run(args: argparse.Namespace) -> int:
    from flexjac.cli.conventions import write_json

    info = describe()
    if args.json is not None:
        write_json(info, args.json)
        if args.json == "-":
            return 0
    print(f"flexjac backend: {info['backend']} ({info['detail']})")
    simd = info["simd_batch"]
    print(f"SIMD batch loop: {simd['variant'] + ' (' + simd['library'] + ')' if simd else 'unavailable'}")
    print(f"model artifact:  {info['generated']}  (derive/ hash {info['source_hash'][:12]})")
    print("versions:        " + ", ".join(f"{k} {v}" for k, v in info["versions"].items()))
    print("functions (operations):")
    for name, ops in info["functions"].items():
        print(f"  {name:38s} {ops:5d}")
    return 0


def register(sub) -> None:
    from flexjac.cli.conventions import add_json, add_quiet

    p = sub.add_parser("info", help="which backend is in use and what it was built from",
                       description="Which backend and SIMD batch loop are in use, the model "
                       "artifact, the tool versions it was built with, and its functions.")
    add_json(p, "the same, machine-readable,")
    add_quiet(p)  # nothing to suppress today: accepted so that every command takes it
    p.set_defaults(func=run)
