"""``flexjac diagnose``, the implementation (the parser: flexjac.cli.diagnose).

Prints the gap-shrink table on stdout (on stderr with ``--json -``, where stdout carries the
report) and the progress on stderr; writes DIR/model.toml and the plots (``--out``) and the
JSON report (``--json``).  A bad dataset is refused with the contract's message (file, row,
column) and exit code 2 (flexjac.cli.command.main), and so is a dataset that contradicts the model
or its sidecar (flexjac.diagnose.sanity), an output that is an input file or exists
without ``--force``.  One session: exit code 1 when the verdict is ``unexplained``
(flexjac.diagnose.verdict), 0 when ``explained``.  Method: docs/diagnose.md.

A folder or several files: many sessions (flexjac.diagnose.fleet), each into DIR/NAME/, and
the fleet report (the table on stdout, DIR/fleet.txt, DIR/fleet.json, the plots); exit code
2 if any session was refused or failed (the report covers the others), else 1 for a
finding (flexjac.diagnose.fleet.exit_code), else 0.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from flexjac._runtime.outputs import check_outputs
from flexjac.cli.conventions import UserError, json_to_stdout, messenger
from flexjac.diagnose import diagnose
from flexjac.diagnose.report import jsonable
from flexjac.diagnose.session import output_paths
from flexjac.diagnose.user_effects import registered


def run(args: argparse.Namespace) -> int:
    """Diagnose one session (exit code 1 when the verdict is ``unexplained``: the named
    effects leave more than sensor noise explains) or many (:func:`run_fleet`)."""
    if len(args.data) > 1 or args.data[0].is_dir():
        return run_fleet(args)
    if args.jobs is not None or args.scheduler is not None:
        raise UserError("--jobs and --scheduler are for many sessions: give a folder of "
                        "sessions or several CSV files")
    data = args.data[0]
    out = args.out if args.out is not None else Path(f"{data.stem}-diagnosis")
    to_stdout = json_to_stdout(args)
    progress = messenger(args, "diagnose")
    effects = getattr(args, "effects", None) or []
    json_path = None if to_stdout else args.json
    # the effects files are inputs too (diagnose() knows only the dataset's), and the check
    # comes before the derivation: a --json naming one is refused, not written over it
    check_outputs(output_paths(out, json_path, not args.no_plots),
                  [data, data.with_suffix(".json"), *effects], force=args.force)
    with registered(effects, progress):  # --effects FILE
        rep = diagnose(data, length=args.length, ei=args.ei, out_dir=out,
                       json_path=json_path, max_effects=args.max_effects,
                       alpha=args.alpha, draws=args.draws, seed=args.seed, plots=not args.no_plots,
                       progress=progress, force=args.force)
        table = sys.stderr if to_stdout else sys.stdout
        print(rep.table(), file=table)  # inside: the user effects' symbols are known here
    print(f"model: {out / 'model.toml'}  (flexjac regenerate {out / 'model.toml'})", file=table)
    if to_stdout:
        from flexjac.cli.conventions import write_json

        write_json(jsonable(rep.summary), "-")
    return 1 if rep.summary["verdict"]["verdict"] in ("unexplained", "heavy_tailed") else 0


def run_fleet(args: argparse.Namespace) -> int:
    """Diagnose many sessions; print the fleet table; returns the exit code (module docstring)."""
    from flexjac.cli.conventions import write_json
    from flexjac.diagnose.fleet import diagnose_fleet, exit_code
    from flexjac.diagnose.fleet_report import format_fleet

    if getattr(args, "effects", None):
        # the workers are fresh processes: a user effect registered here is not theirs
        raise UserError("--effects takes one session for now: diagnose each session of the "
                        "folder alone with --effects FILE")
    if args.out is not None:
        out = args.out
    elif len(args.data) == 1:
        out = Path(f"{args.data[0].resolve().name}-diagnosis")
    else:
        out = Path("fleet-diagnosis")
    to_stdout = json_to_stdout(args)
    fleet = diagnose_fleet(args.data, out_dir=out, json_path=args.json, jobs=args.jobs,
                           scheduler=args.scheduler, plots=not args.no_plots, force=args.force,
                           progress=messenger(args, "diagnose"), length=args.length, ei=args.ei,
                           max_effects=args.max_effects, alpha=args.alpha, draws=args.draws,
                           seed=args.seed)
    table = sys.stderr if to_stdout else sys.stdout
    print(format_fleet(fleet), file=table)
    print(f"fleet report: {out / 'fleet.txt'}, {out / 'fleet.json'}; each session in {out}/NAME/",
          file=table)
    if to_stdout:
        write_json(fleet, "-")
    code = exit_code(fleet)
    if code == 2:
        c = fleet["counts"]
        bad = [s for s in fleet["sessions"] if s["status"] != "diagnosed"]
        what = ("every session was refused" if not c["diagnosed"] else
                f"{len(bad)} of {c['sessions']} sessions not diagnosed (the fleet report covers the "
                f"other {c['diagnosed']})")
        print(f"flexjac: error: {what}; first: {bad[0]['name']}: {bad[0]['error']}", file=sys.stderr)
    return code
