"""``flexjac reproduce`` (the paper's evaluation) and ``flexjac simulate`` (one closed-loop run)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from flexjac._outputs import check_outputs
from flexjac.cli import UserError

MAX_STEPS = 10_000  # controller cycles of `simulate`: ~1 ms each, printed one line each


def register(subparsers) -> None:
    """Add the ``reproduce`` and ``simulate`` subcommands."""
    p = subparsers.add_parser(
        "reproduce", help="reproduce the paper's Figs. 6-10 and the Liberty band",
        description="Reproduce the paper's evaluation: PNG + CSV per figure in --out, "
                    "key numbers in --json (L = 0.355 m, F_t/EI = 3 1/m^2 along -y_m).")
    p.add_argument("--out", default="out/reproduction", type=Path,
                   help="folder for the PNGs and CSVs (default: %(default)s)")
    p.add_argument("--json", type=Path, default=None,
                   help="write the key numbers here (default: <out>/summary.json)")
    p.add_argument("--quick", action="store_true",
                   help="coarse depth grid and few samples (seconds; for smoke tests)")
    p.add_argument("--seed", type=int, default=7, help="random seed (default: %(default)s)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--force", action="store_true",
                   help="replace the PNGs, CSVs and JSON of an earlier run")
    p.set_defaults(func=_reproduce)

    s = subparsers.add_parser(
        "simulate", help="run the eq. (4) controller in closed loop at one insertion depth",
        description="Closed loop of eq. (4) on the paper's beam model: the tip starts at "
                    "depth r/L (port at the origin, chord along +x) and is driven to a target "
                    "offset from it.  Prints the tip error per controller cycle.")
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
    # not --force: that is the tip force of this command
    s.add_argument("--overwrite", action="store_true", help="replace an existing --csv file")
    s.set_defaults(func=_simulate)


def _reproduce(args) -> int:
    from flexjac.reproduce import run_reproduction
    from flexjac.reproduce.plots import PLOTTERS

    json_path = args.json if args.json is not None else args.out / "summary.json"
    if args.out.exists() and not args.out.is_dir():
        raise UserError(f"{args.out}: --out exists and is not a folder")
    figures = [args.out / f"{name}.{ext}" for name in PLOTTERS for ext in ("png", "csv")]
    check_outputs([*figures, json_path], force=args.force)  # before minutes of work
    progress = None if args.quiet else (lambda m: print(m, flush=True))
    summary = run_reproduction(args.out, json_path, progress=progress, quick=args.quick,
                               seed=args.seed)
    if not args.quiet:
        print(f"wrote {args.out}/*.png, *.csv and {json_path} in {summary['runtime_s']:.1f} s")
    return 0


def _simulate(args) -> int:
    from flexjac.control import TwoLinkArm, simulate
    from flexjac.reproduce.geometry import (
        PAPER_FORCE_SIGN,
        configurations_at_depths,
        true_flexion_jacobian,
    )
    from flexjac.reproduce.noise import NoiseLevel, box_vertices, evaluate_noise

    for option, value in (("--depth", args.depth), ("--length", args.length), ("--force", args.force),
                          ("--position-noise", args.position_noise),
                          ("--angle-noise", args.angle_noise), ("--target", args.target[0]),
                          ("--target", args.target[1])):
        if not math.isfinite(value):
            raise UserError(f"{option} must be a finite number, got {value}")
    if not 0 < args.length <= 1e3:
        raise UserError(f"--length must lie in (0, 1000] m, got {args.length}")
    if not 0 < args.depth < 1:
        raise UserError(f"--depth must lie in (0, 1), got {args.depth}")
    if not 1 <= args.steps <= MAX_STEPS:
        raise UserError(f"--steps must lie in [1, {MAX_STEPS}], got {args.steps}")
    if args.csv is not None:
        check_outputs([args.csv], force=args.overwrite, force_option="--overwrite")
    if args.position_noise < 0 or args.angle_noise < 0:
        raise UserError("noise half-widths must be >= 0")
    c = PAPER_FORCE_SIGN * args.force
    cfg = configurations_at_depths([args.depth], length=args.length, tip_force_over_ei=c)
    level = NoiseLevel(args.position_noise, args.angle_noise)
    hw = level.half_widths(args.length)
    noise_kw = {"noise_half_widths": hw, "noise": "none"}
    metric = None
    if args.noise != "none" or args.controller == "flexion":
        j_true = true_flexion_jacobian(cfg, args.hold)
        g = evaluate_noise(cfg, j_true, hw, box_vertices()).motion_error[0]
        metric = float(g.max())
        if args.noise == "uniform":
            noise_kw.update(noise="uniform", rng=np.random.default_rng(args.seed))
        elif args.noise == "worst-vertex":
            noise_kw.update(noise="fixed", noise_unit=box_vertices()[int(np.argmax(g))])
    wrist0 = cfg.wrist_pose[0, :2]
    arm = TwoLinkArm(base=tuple(wrist0 - np.array([0.1, 0.45]))) if args.robot == "two-link" else None
    force = ({"port_force_over_ei": float(cfg.port_force_over_ei[0])} if args.hold == "port"
             else {"tip_force_over_ei": c})
    target = cfg.tip_pose[0, :2] + np.asarray(args.target)
    tr = simulate(wrist0, cfg.port_position[0], args.length, target, controller=args.controller,
                  arm=arm, n_steps=args.steps, **force, **noise_kw)
    print(f"# r/L = {args.depth:g}, L = {args.length:g} m, |F_t/EI| = {args.force:g} 1/m^2 "
          f"(plant holds F_{args.hold[0]}/EI), controller = {args.controller}, robot = {args.robot}, "
          f"noise = {args.noise} ({level.label})")
    if metric is not None:
        print(f"# worst-case ||G|| over the 64 noise-box vertices (flexion J): {metric:.4g} "
              f"({'< 1: convergent' if metric < 1 else '>= 1: may diverge'})")
    print(f"{'cycle':>5} {'true error mm':>14} {'measured mm':>12} {'||G_k||':>9}")
    for k in range(len(tr.error)):
        me = f"{tr.motion_error[k]:9.4f}" if k < len(tr.motion_error) else f"{'':>9}"
        print(f"{k:5d} {1e3 * tr.error[k]:14.6f} {1e3 * tr.measured_error[k]:12.6f} {me}")
    print(f"# status: {tr.status} ({tr.reason})")
    if args.csv:
        with Path(args.csv).open("w" if args.overwrite else "x", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["cycle", "tip_x_m", "tip_y_m", "wrist_x_m", "wrist_y_m", "error_m",
                        "measured_error_m", "motion_error"])
            for k in range(len(tr.error)):
                me = tr.motion_error[k] if k < len(tr.motion_error) else float("nan")
                w.writerow([k, *tr.tip[k], *tr.wrist[k], tr.error[k], tr.measured_error[k], me])
        print(f"# wrote {args.csv}")
    return 0
