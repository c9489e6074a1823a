"""Find where the paper's model and a dataset disagree, name the missing effects, add them.

Prints the gap-shrink table on stdout and the progress on stderr; writes
DIR/model.toml and the plots (``--out``) and the JSON report (``--json``).
A bad dataset is refused with the contract's message (file, row, column) and
exit code 2 (flexjac.cli.main), and so is a dataset that contradicts the model
or its sidecar (flexjac.diagnose.sanity), an output that is an input file or
exists without ``--force``.  Method: docs/diagnose.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from . import DEFAULT_MAX_EFFECTS, diagnose
from .sanity import MAX_DRAWS
from .select import DEFAULT_ALPHA, DEFAULT_DRAWS


def register(subparsers) -> None:
    """Add the ``diagnose`` subcommand to ``flexjac``'s subparsers."""
    p = subparsers.add_parser("diagnose", help="find where the paper's model and a dataset disagree, "
                              "name the missing effect, write the corrected model",
                              description=__doc__.splitlines()[0])
    p.add_argument("data", type=Path, metavar="DATA.csv", help="dataset (its sidecar DATA.json beside it)")
    p.add_argument("--json", type=Path, default=None, metavar="REPORT.json", help="write the JSON report")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="where model.toml and the plots go (default: ./NAME-diagnosis)")
    p.add_argument("--max-effects", type=int, default=DEFAULT_MAX_EFFECTS, metavar="K",
                   help=f"name at most K effects (default {DEFAULT_MAX_EFFECTS})")
    p.add_argument("--length", type=float, default=None, help="shaft length L, m (overrides the sidecar)")
    p.add_argument("--ei", type=float, default=None, help="nominal EI, N m^2 (overrides the sidecar)")
    p.add_argument("--alpha", type=float, default=DEFAULT_ALPHA,
                   help=f"false-naming rate per step the threshold is calibrated to "
                   f"(default {DEFAULT_ALPHA})")
    p.add_argument("--draws", type=int, default=DEFAULT_DRAWS,
                   help=f"bootstrap draws for the threshold, 100 to {MAX_DRAWS} (default "
                   f"{DEFAULT_DRAWS})")
    p.add_argument("--seed", type=int, default=0, help="seed of the split (if the file has none) and "
                   "of the bootstrap (default 0)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--force", action="store_true", help="replace earlier outputs (model.toml, "
                   "plots, report); an input file is never written over")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Diagnose; print the table; returns 0."""
    out = args.out if args.out is not None else Path(f"{args.data.stem}-diagnosis")
    rep = diagnose(args.data, length=args.length, ei=args.ei, out_dir=out, json_path=args.json,
                   max_effects=args.max_effects, alpha=args.alpha, draws=args.draws, seed=args.seed,
                   plots=not args.no_plots, force=args.force)
    print(rep.table())
    print(f"model: {out / 'model.toml'}  (make regenerate MODEL={out / 'model.toml'})")
    return 0
