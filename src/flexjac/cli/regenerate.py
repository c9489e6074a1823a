"""Parser of ``flexjac regenerate`` (implementation: flexjac.cli.regenerate_run)."""

from __future__ import annotations

import argparse
from pathlib import Path

from flexjac.cli.conventions import add_json, add_quiet


def _run(args: argparse.Namespace) -> int:
    from flexjac.cli.regenerate_run import run

    return run(args)


def register(subparsers) -> None:
    """Add the ``regenerate`` subcommand to ``flexjac``'s subparsers."""
    p = subparsers.add_parser(
        "regenerate", help="derive a model.toml's model (its fitted effects folded in) and build it",
        description="Derive the model of MODEL.toml (what `flexjac diagnose` wrote: its fitted "
        "effects, and the user effects it names, folded into the paper's model) into the "
        "generated/ folder beside it, then compile it, so that flexjac.load_model(MODEL.toml) "
        "evaluates the specialized model.  What `make regenerate MODEL=...` does in a source "
        "checkout.  Needs SymPy and CasADi: pip install 'flexjac[derive]'.  A malformed or "
        "missing model file, or a derivation that cannot run, is refused with exit code 2.")
    p.add_argument("model", type=Path, metavar="MODEL.toml", help="the model file (flexjac diagnose "
                   "writes DIR/model.toml); generated/ is written beside it")
    p.add_argument("--trust", action="store_true",
                   help="also run user effects files the model names outside its folder "
                   "(Python: their code runs; python -m derive --model's --trust, "
                   "docs/security.md)")
    add_json(p, "what was generated and built")
    add_quiet(p)
    p.set_defaults(func=_run)
