"""``flexjac simulate-dataset``: write a simulated session as a contract dataset.

Writes ``DIR/NAME.csv`` and ``DIR/NAME.json`` (the dataset contract) and
``DIR/NAME.answers.json`` (the hidden truth: effects, their true values
and the per-sample noise-free state), which diagnosis tools never read.
User mistakes raise :class:`~flexjac_truth.sessions.SimulationError`
(a ValueError), which ``flexjac.cli.command.main`` prints as one line, exit 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .catalogue import EFFECTS, MAX_SAMPLES

_EFFECT_HELP = ", ".join(
    name if spec is None else f"{name} ({spec[0]}, default {spec[1]:g})"
    for name, spec in EFFECTS.items())


class _EffectToken(argparse.Action):
    """Record --effect NAME and --value X in command-line order (paired in run)."""

    def __call__(self, parser, namespace, values, option_string=None):
        tokens = list(getattr(namespace, self.dest, None) or [])
        tokens.append((option_string, values))
        setattr(namespace, self.dest, tokens)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``simulate-dataset`` subcommand to ``flexjac``'s subparsers."""
    p = subparsers.add_parser(
        "simulate-dataset",
        help="simulate an instrument session (elastica truth) and write it as a dataset",
        description="Write a simulated session as a contract dataset: DIR/NAME.csv and "
        "DIR/NAME.json (docs/dataset-format.md), and DIR/NAME.answers.json (the hidden truth: "
        "effects, their true values and the per-sample noise-free state), which diagnosis "
        "never reads.  Prints the paths written on stdout, progress on stderr.")
    # required=True: argparse checks that --effect itself was seen, and the usage shows it
    p.add_argument("--effect", dest="effect_tokens", action=_EffectToken, metavar="NAME",
                   required=True, help=f"a missing effect to put in the session (repeatable): {_EFFECT_HELP}")
    p.add_argument("--value", dest="effect_tokens", action=_EffectToken, metavar="X",
                   help="parameter of the preceding --effect (SI units)")
    p.add_argument("--samples", type=int, required=True,
                   help=f"number of samples N (1 to {MAX_SAMPLES})")
    p.add_argument("--seed", type=int, required=True, help="random seed")
    p.add_argument("--out", type=Path, required=True, help="output directory")
    p.add_argument("--name", default="session", help="dataset name (default: session)")
    p.add_argument("--length", type=float, default=0.355, help="shaft length L, m")
    p.add_argument("--ei", type=float, default=1.15, help="nominal stiffness EI, N m^2")
    p.add_argument("--depth-min", type=float, default=0.2, help="min insertion depth r/L")
    p.add_argument("--depth-max", type=float, default=0.8, help="max insertion depth r/L")
    p.add_argument("--force-min", type=float, default=None,
                   help="min tip force magnitude, N (default 0.05 EI/L^2; "
                   "with large_deflection 1 EI/L^2)")
    p.add_argument("--force-max", type=float, default=None,
                   help="max tip force magnitude, N (default 0.3 EI/L^2; "
                   "with large_deflection 2.5 EI/L^2)")
    p.add_argument("--position-noise", type=float, default=3e-4,
                   help="position sensor noise std, m (default 0.0003)")
    p.add_argument("--angle-noise", type=float, default=2e-3,
                   help="angle sensor noise std, rad (default 0.002)")
    p.add_argument("--force-noise", type=float, default=1.0 / 160.0,
                   help="wrist force sensor noise std, N (default 1/160: the ATI Gamma's resolution)")
    p.add_argument("--moment-noise", type=float, default=5e-4,
                   help="wrist moment sensor noise std, N m (default 0.0005, an assumption)")
    p.add_argument("--no-wrench", action="store_true",
                   help="omit the wrist force/torque columns fx_w, fy_w, mz_w")
    p.add_argument("--no-split", action="store_true", help="omit the train/test split column")
    p.add_argument("--3d", dest="three_d", action="store_true",
                   help="a 3-D session (6-DoF poses, the 3-D elastica, gravity along -z; "
                   "the contract's '3-D sessions' columns)")
    p.add_argument("--overwrite", "--force", dest="overwrite", action="store_true",
                   help="replace an existing dataset")
    # its own option (not flexjac.cli.command.add_quiet): this package never imports flexjac
    p.add_argument("--quiet", "-q", action="store_true",
                   help="no progress lines or messages on stderr (errors still show)")
    p.set_defaults(func=run)


def parse_effect_tokens(tokens: list[tuple[str, str]] | None) -> list[tuple[str, float | None]]:
    """Pair each ``--value`` with the preceding ``--effect``."""
    from .sessions import SimulationError

    pairs: list[list] = []
    for option, raw in tokens or []:
        if option == "--effect":
            pairs.append([raw, None])
            continue
        if not pairs:
            raise SimulationError(f"--value {raw} must follow an --effect")
        if pairs[-1][1] is not None:
            raise SimulationError(f"effect {pairs[-1][0]!r} got more than one --value")
        try:
            pairs[-1][1] = float(raw)
        except ValueError:
            raise SimulationError(
                f"--value for {pairs[-1][0]!r} must be a number, got {raw!r}") from None
    if not pairs:
        raise SimulationError(f"give at least one --effect NAME (one of: {', '.join(EFFECTS)})")
    return [(name, value) for name, value in pairs]


def run(args: argparse.Namespace) -> int:
    """Simulate and write the dataset; returns the exit code (0)."""
    # the simulator (numpy) loads here, not when the parser is built
    from .sessions import (
        SessionConfig,
        SimulationError,
        check_writable,
        resolve_effects,
        simulate_session,
        write_session,
    )

    effects = resolve_effects(parse_effect_tokens(args.effect_tokens))
    config = SessionConfig(
        n_samples=args.samples, seed=args.seed, effects=effects, length_m=args.length,
        ei_n_m2=args.ei, depth_min=args.depth_min, depth_max=args.depth_max,
        force_min=args.force_min, force_max=args.force_max,
        position_noise_m=args.position_noise, angle_noise_rad=args.angle_noise,
        split=not args.no_split, wrench=not args.no_wrench, force_noise_n=args.force_noise,
        moment_noise_n_m=args.moment_noise)
    config.validate()
    check_writable(args.out, args.name, args.overwrite)  # fail before the work

    def progress(done: int, total: int) -> None:
        if total > 250 and not args.quiet:
            print(f"simulate-dataset: {done}/{total} samples solved", file=sys.stderr,
                  flush=True)

    if getattr(args, "three_d", False):
        from .sessions3d import simulate_session_3d as simulate_session
        from .sessions3d import write_session_3d as write_session
    session = simulate_session(config, progress=progress)
    try:
        paths = write_session(session, args.out, args.name, overwrite=args.overwrite)
    except FileExistsError as exc:
        raise SimulationError(f"refusing to overwrite existing {exc.filename}") from None
    for path in paths:
        print(path)
    return 0
