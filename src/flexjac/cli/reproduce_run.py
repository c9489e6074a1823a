"""``flexjac reproduce`` (the paper's evaluation) and ``flexjac simulate`` (one closed-loop run):
the implementations (the parsers: flexjac.cli.reproduce).

``reproduce`` writes files and reports on stderr (stdout: nothing, or the summary with
``--json -``).  ``simulate`` prints its trajectory table on stdout (on stderr with
``--json -``) and exits 1 when the loop did not come to the target: it diverged, or the
model or the plant gave out on the way (FAILED).
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

import numpy as np

from flexjac._runtime.outputs import check_outputs, replacing
from flexjac.cli.conventions import EXIT_FINDING, UserError, json_to_stdout, messenger, write_json

MAX_STEPS = 10_000  # controller cycles of `simulate`, printed one line each: bounds output and run time
# closed-loop outcomes that are a finding (exit 1): the loop did not bring the tip to the target
FAILED = ("diverged", "no_jacobian", "left_domain")


def reproduce(args) -> int:
    """``flexjac reproduce``: run the evaluation (``--3d``: the 3-D one); returns the exit code (0)."""
    three_d = getattr(args, "three_d", False)
    if args.out is None:
        args.out = Path("out/reproduction-3d" if three_d else "out/reproduction")
    if three_d:
        from flexjac.reproduce.threed import FIGURES_3D as PLOTTERS
        from flexjac.reproduce.threed import run_reproduction_3d as run_reproduction
    else:
        from flexjac.reproduce import run_reproduction
        from flexjac.reproduce.plots import PLOTTERS

    to_stdout = json_to_stdout(args)
    json_path = args.out / "summary.json" if args.json is None else Path(args.json)
    if args.out.exists() and not args.out.is_dir():
        raise UserError(f"{args.out}: --out exists and is not a folder")
    figures = [args.out / f"{name}.{ext}" for name in PLOTTERS for ext in ("png", "csv")]
    check_outputs([*figures] if to_stdout else [*figures, json_path],
                  force=args.force)  # before minutes of work
    say = messenger(args, "reproduce")
    summary = run_reproduction(args.out, None if to_stdout else json_path, progress=say,
                               quick=args.quick, seed=args.seed)
    if to_stdout:
        write_json(summary, "-")
    say(f"wrote {args.out}/*.png, *.csv{'' if to_stdout else ' and ' + str(json_path)} in "
        f"{summary['runtime_s']:.1f} s")
    return 0


def simulate(args) -> int:
    """``flexjac simulate``: one closed loop; returns 0, or 1 (EXIT_FINDING) if it failed."""
    from flexjac.reproduce.control import TwoLinkArm, simulate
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
    to_stdout = json_to_stdout(args)
    outputs = [Path(p) for p in (args.csv, None if to_stdout else args.json) if p is not None]
    check_outputs(outputs, force=args.overwrite, force_option="--overwrite")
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
    table = sys.stderr if to_stdout else sys.stdout

    def show(line: str) -> None:
        print(line, file=table)

    show(f"# r/L = {args.depth:g}, L = {args.length:g} m, |F_t/EI| = {args.force:g} 1/m^2 "
          f"(plant holds F_{args.hold[0]}/EI), controller = {args.controller}, robot = {args.robot}, "
          f"noise = {args.noise} ({level.label})")
    if metric is not None:
        show(f"# worst-case ||G|| over the 64 noise-box vertices (flexion J): {metric:.4g} "
              f"({'< 1: convergent' if metric < 1 else '>= 1: may diverge'})")
    show(f"{'cycle':>5} {'true error mm':>14} {'measured mm':>12} {'||G_k||':>9}")
    for k in range(len(tr.error)):
        me = f"{tr.motion_error[k]:9.4f}" if k < len(tr.motion_error) else f"{'':>9}"
        show(f"{k:5d} {1e3 * tr.error[k]:14.6f} {1e3 * tr.measured_error[k]:12.6f} {me}")
    show(f"# status: {tr.status} ({tr.reason})")
    if args.csv:
        with replacing(args.csv, "w", overwrite=args.overwrite, newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["cycle", "tip_x_m", "tip_y_m", "wrist_x_m", "wrist_y_m", "error_m",
                        "measured_error_m", "motion_error"])
            for k in range(len(tr.error)):
                me = tr.motion_error[k] if k < len(tr.motion_error) else float("nan")
                w.writerow([k, *tr.tip[k], *tr.wrist[k], tr.error[k], tr.measured_error[k], me])
        messenger(args, "simulate")(f"wrote {args.csv}")
    if args.json is not None:
        write_json(_run_record(args, tr, metric), args.json)
    return EXIT_FINDING if tr.status in FAILED else 0


def _run_record(args, tr, metric: float | None) -> dict:
    """What ``--json`` holds: the settings, the outcome and the trajectory (SI units)."""
    def floats(a) -> list:
        return [None if not math.isfinite(v) else float(v) for v in np.ravel(a)]

    settings = {k: (list(v) if isinstance(v, tuple) else v) for k, v in vars(args).items()
                if k in ("depth", "length", "force", "hold", "controller", "robot", "noise",
                         "position_noise", "angle_noise", "target", "steps", "seed")}
    return {"settings": settings, "status": tr.status, "reason": tr.reason,
            "finding": tr.status in FAILED, "worst_vertex_motion_error": metric,
            "error_m": floats(tr.error), "measured_error_m": floats(tr.measured_error),
            "motion_error": floats(tr.motion_error), "tip_m": [floats(row) for row in tr.tip],
            "wrist_m": [floats(row) for row in tr.wrist]}
