"""Parsers of ``flexjac reproduce`` and ``flexjac simulate`` (implementation: flexjac.cli.reproduce_run)."""

from __future__ import annotations

import argparse
from pathlib import Path

from flexjac.cli.conventions import add_json, add_quiet


def _reproduce(args: argparse.Namespace) -> int:
    from flexjac.cli.reproduce_run import reproduce

    return reproduce(args)


def _simulate(args: argparse.Namespace) -> int:
    from flexjac.cli.reproduce_run import simulate

    return simulate(args)


def register(subparsers) -> None:
    """Add the ``reproduce`` and ``simulate`` subcommands."""
    p = subparsers.add_parser(
        "reproduce", help="reproduce the paper's Figs. 6-10 and the Liberty band",
        description="Reproduce the paper's evaluation: PNG + CSV per figure in --out, "
                    "key numbers in --json (L = 0.355 m, F_t/EI = 3 1/m^2 along -y_m).  "
                    "Progress on stderr.")
    p.add_argument("--out", default=None, type=Path,
                   help="folder for the PNGs and CSVs (default: out/reproduction, with --3d "
                        "out/reproduction-3d)")
    p.add_argument("--3d", dest="three_d", action="store_true",
                   help="the 3-D evaluation instead: 6-DoF noise, the bending plane's orientation, "
                        "ball noise, eq. (4) in 3-D (docs/reproduction-3d.md)")
    add_json(p, "the key numbers", default_note="; default: OUT/summary.json")
    p.add_argument("--quick", action="store_true",
                   help="coarse depth grid and few samples (seconds; for smoke tests)")
    p.add_argument("--seed", type=int, default=7, help="random seed (default: %(default)s)")
    add_quiet(p)
    p.add_argument("--force", action="store_true",
                   help="replace the PNGs, CSVs and JSON of an earlier run")
    p.set_defaults(func=_reproduce)

    s = subparsers.add_parser(
        "simulate", help="run the eq. (4) controller in closed loop at one insertion depth",
        description="Closed loop of eq. (4) on the paper's beam model: the tip starts at "
                    "depth r/L (port at the origin, chord along +x) and is driven to a target "
                    "offset from it.  Prints the tip error per controller cycle on stdout.  "
                    "Exit code 1 if the loop diverged or left the model, 0 otherwise.")
    s.add_argument("--depth", type=float, default=0.7, help="insertion depth r/L (default: 0.7)")
    s.add_argument("--length", type=float, default=0.355, help="shaft length L, m")
    s.add_argument("--force", type=float, default=3.0,
                   help="|F_t/EI|, 1/m^2, along the paper's -y_m (default: 3)")
    s.add_argument("--hold", choices=("port", "tip"), default="port",
                   help="which force the plant holds as the wrist moves (default: port, as the "
                        "flexion Jacobian assumes)")
    s.add_argument("--controller", choices=("flexion", "lever"), default="flexion")
    s.add_argument("--robot", choices=("cartesian", "two-link"), default="cartesian",
                   help="J_r = I, or a planar two-link arm (links 0.35 m, 0.30 m)")
    s.add_argument("--noise", choices=("none", "uniform", "worst-vertex"), default="uniform",
                   help="sensor noise: none, a fresh uniform draw per cycle, or the constant "
                        "worst vertex of the noise box (default: uniform)")
    s.add_argument("--position-noise", type=float, default=0.0021,
                   help="position noise half-width / L (default: Liberty, 0.0021)")
    s.add_argument("--angle-noise", type=float, default=0.0026,
                   help="angle noise half-width, rad (default: Liberty, 0.0026)")
    s.add_argument("--target", type=float, nargs=2, default=(0.005, 0.005), metavar=("DX", "DY"),
                   help="target offset from the start tip, m (default: 0.005 0.005)")
    s.add_argument("--steps", type=int, default=25, help="controller cycles (default: 25)")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--csv", type=Path, default=None, help="write the trajectory as CSV")
    add_json(s, "the run (settings, status, trajectory)")
    # not --force: that is the tip force of this command
    s.add_argument("--overwrite", action="store_true",
                   help="replace an existing --csv or --json file")
    add_quiet(s)
    s.set_defaults(func=_simulate)
