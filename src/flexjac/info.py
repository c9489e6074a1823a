"""`flexjac info`: which backend is in use, what it was built from, and the functions."""

from __future__ import annotations

import argparse
import json


def describe(model=None) -> dict:
    """Backend, build, versions and generated functions of ``model`` (default: the paper's)."""
    import flexjac
    from flexjac import _batch_build

    model = model or flexjac.paper_model()
    b = model.backend
    m = b.manifest
    batch = _batch_build.kernel_for(model) if model._fast is not None else None
    return {
        "version": flexjac.__version__,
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
    info = describe()
    if args.json:
        print(json.dumps(info, indent=1))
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
    p = sub.add_parser("info", help="which backend is in use and what it was built from")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=run)
