"""`flexjac info`: which backend is in use, what it was built from, and the functions.

The tool versions are of two kinds, printed apart: those the model was generated with (the
manifest's record: the SymPy and CasADi of `python -m derive`) and those installed now (read
from the installed distributions' metadata, without importing them: the runtime never imports
SymPy).
"""

from __future__ import annotations

import argparse

#: The tools whose installed version info reports beside the generating one.
TOOLS = ("casadi", "sympy", "numpy")


def installed_versions(tools=TOOLS) -> dict[str, str | None]:
    """The installed version of each of ``tools`` (None: not installed), from package
    metadata: nothing is imported."""
    from importlib import metadata

    found: dict[str, str | None] = {}
    for tool in tools:
        try:
            found[tool] = metadata.version(tool)
        except metadata.PackageNotFoundError:
            found[tool] = None
    return found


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
        "versions": m["versions"],  # what the model was generated with (derive/)
        "installed": installed_versions(),
        "functions": {f["name"]: f["operations"] for f in m["functions"]},
    }


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from flexjac._runtime.outputs import check_outputs
    from flexjac.cli.conventions import write_json

    if args.json is not None and args.json != "-":  # the rule of every command: no overwrite
        check_outputs([Path(args.json)], force=args.force)
    info = describe()
    if args.json is not None:
        write_json(info, args.json)
        if args.json == "-":
            return 0
    print(f"flexjac backend: {info['backend']} ({info['detail']})")
    simd = info["simd_batch"]
    print(f"SIMD batch loop: {simd['variant'] + ' (' + simd['library'] + ')' if simd else 'unavailable'}")
    print(f"model artifact:  {info['generated']}  (derive/ hash {info['source_hash'][:12]})")
    print("generated with:  " + ", ".join(f"{k} {v}" for k, v in info["versions"].items()))
    print("installed:       " + ", ".join(f"{k} {v or 'not installed'}"
                                          for k, v in info["installed"].items()))
    print("functions (operations):")
    for name, ops in info["functions"].items():
        print(f"  {name:38s} {ops:5d}")
    return 0


def register(sub) -> None:
    from flexjac.cli.conventions import add_json, add_quiet

    p = sub.add_parser("info", help="which backend is in use and what it was built from",
                       description="Which backend and SIMD batch loop are in use, the model "
                       "artifact, the tool versions it was generated with and those installed, "
                       "and its functions.  --json FILE is not overwritten without --force.")
    add_json(p, "the same, machine-readable,")
    p.add_argument("--force", action="store_true", help="replace an existing --json FILE")
    add_quiet(p)  # nothing to suppress today: accepted so that every command takes it
    p.set_defaults(func=run)
