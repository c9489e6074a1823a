"""Parser of ``flexjac diagnose`` (implementation: flexjac.cli.diagnose_run).

The defaults shown in the help are literals here, because reading them from
flexjac.diagnose would import scipy; tests/cli/test_conventions.py checks that
they equal the implementation's.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from flexjac.cli.conventions import add_json, add_quiet

DEFAULT_MAX_EFFECTS = None  # flexjac.diagnose.DEFAULT_MAX_EFFECTS: no cap but the catalogue
DEFAULT_ALPHA = 0.01  # flexjac.diagnose.select.DEFAULT_ALPHA
DEFAULT_DRAWS = 2000  # flexjac.diagnose.select.DEFAULT_DRAWS
MAX_DRAWS = 10_000  # flexjac.diagnose.sanity.MAX_DRAWS


def _run(args: argparse.Namespace) -> int:
    from flexjac.cli.diagnose_run import run

    return run(args)


def register(subparsers) -> None:
    """Add the ``diagnose`` subcommand to ``flexjac``'s subparsers."""
    p = subparsers.add_parser(
        "diagnose", help="find where the paper's model and a dataset disagree, name the missing "
        "effect, write the corrected model",
        description="Find where the paper's model and a dataset disagree, name the missing "
        "effects, add them.  Prints the gap-shrink table on stdout and the progress on stderr; "
        "writes DIR/model.toml and the plots (--out) and the JSON report (--json).  A bad "
        "dataset, one that contradicts the model or its sidecar, or an output that is an input "
        "or exists without --force is refused with exit code 2.  Given a folder or several "
        "files, diagnoses each session into DIR/NAME/ in parallel and writes the fleet report "
        "(DIR/fleet.txt, DIR/fleet.json, plots; --json: the fleet JSON): exit code 2 if any "
        "session was refused, else 1 for a finding (a significant drift of a fitted parameter "
        "across sessions, a session's verdict unexplained).  One session: exit code 1 when the "
        "verdict is 'unexplained' (the named effects, fitted, leave more than sensor noise "
        "explains) or 'heavy_tailed' (noise heavier-tailed than declared), 0 when "
        "'explained'.  Method: docs/diagnose.md; format: docs/dataset-format.md.")
    p.add_argument("data", type=Path, nargs="+", metavar="DATA.csv",
                   help="dataset (its sidecar DATA.json beside it); a folder of them or several "
                   "files: many sessions, diagnosed in parallel, and a fleet report (docs/diagnose.md, "
                   "'Many sessions')")
    add_json(p, "the report")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="where model.toml and the plots go (default: ./NAME-diagnosis; many "
                   "sessions: ./FOLDER-diagnosis or ./fleet-diagnosis)")
    p.add_argument("--max-effects", type=int, default=DEFAULT_MAX_EFFECTS, metavar="K",
                   help="name at most K effects (default: no cap; the search goes on while "
                   "an effect clears the threshold, bounded by the catalogue)")
    p.add_argument("--length", type=float, default=None,
                   help="shaft length L, m (overrides the sidecar)")
    p.add_argument("--ei", type=float, default=None,
                   help="nominal EI, N m^2 (overrides the sidecar)")
    p.add_argument("--alpha", type=float, default=DEFAULT_ALPHA,
                   help=f"false-naming rate per step the threshold is calibrated to "
                   f"(default {DEFAULT_ALPHA})")
    p.add_argument("--draws", type=int, default=DEFAULT_DRAWS,
                   help=f"bootstrap draws for the threshold, 100 to {MAX_DRAWS} (default "
                   f"{DEFAULT_DRAWS})")
    p.add_argument("--seed", type=int, default=0, help="seed of the split (if the file has "
                   "none) and of the bootstrap (default 0)")
    p.add_argument("--effects", type=Path, action="append", default=None, metavar="FILE",
                   help="a user effects file (SymPy; docs/diagnose.md, 'Effects a user adds'): "
                   "its effect is derived, generated and considered beside the contract's "
                   "(repeatable; needs pip install 'flexjac[derive]')")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--force", action="store_true", help="replace earlier outputs (model.toml, "
                   "plots, report); an input file is never written over")
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="many sessions: N local processes (default: the number of cores)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="many sessions: run them on the Dask distributed scheduler at ADDRESS "
                   "(e.g. tcp://host:8786; needs pip install 'flexjac[dask]' and the files on a "
                   "file system the workers share)")
    add_quiet(p)
    p.set_defaults(func=_run)
