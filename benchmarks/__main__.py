"""``python -m benchmarks [--out bench/results.json] [--tiny] [--cpu N] [--n-batch N]``.

Runs every method of :mod:`benchmarks` on one core and writes the results JSON
and a table to stdout.  The process first re-executes itself with
OPENBLAS_NUM_THREADS=OMP_NUM_THREADS=MKL_NUM_THREADS=1 (no BLAS worker threads
competing for the core; they must be set before numpy loads), then pins every
thread to one CPU with ``os.sched_setaffinity`` (the last allowed CPU unless
``--cpu`` says otherwise).  Exit code 1 when any method's answer is wrong.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def _reexec_single_threaded(argv: list[str]) -> None:
    if os.environ.get("FLEXJAC_BENCH_CHILD") == "1":
        return
    env = dict(os.environ, FLEXJAC_BENCH_CHILD="1", **{v: "1" for v in _THREAD_VARS})
    sys.stdout.flush()
    os.execve(sys.executable, [sys.executable, "-m", "benchmarks", *argv], env)


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, run the bench, print the table, write the JSON."""
    import benchmarks as bench
    from benchmarks import report

    p = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", type=Path, default=None,
                   help="results JSON (default bench/results.json; bench/build/results-tiny.json "
                        "with --tiny, so that a test run never overwrites a real one)")
    p.add_argument("--tiny", action="store_true", help="tiny sizes (tests): checks, no timings")
    p.add_argument("--cpu", type=int, default=None, help="CPU to pin to (default: last allowed)")
    p.add_argument("--n-batch", type=int, default=None, help="batch size (default 10^6)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    args = p.parse_args(argv)
    if args.out is None:
        args.out = Path("bench/build/results-tiny.json" if args.tiny else "bench/results.json")
    allowed = tuple(sorted(os.sched_getaffinity(0))) if hasattr(os, "sched_getaffinity") else None
    cpu = bench.pin_to_one_core(args.cpu)
    cfg = bench.Config.tiny() if args.tiny else bench.Config()
    cfg.pinned_cpu, cfg.allowed_cpus = cpu, allowed
    if args.n_batch:
        cfg.n_batch = args.n_batch
    progress = None if args.quiet else (lambda msg: print(msg, file=sys.stderr, flush=True))
    results = bench.run(cfg, progress)
    results["command"] = " ".join([Path(sys.executable).name, "-m", "benchmarks",
                                   *(argv if argv is not None else sys.argv[1:])])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=1, default=float) + "\n")
    print(report.header(results))
    print()
    print(report.table(results))
    print(f"\n{results['seconds']:.1f} s; results: {args.out}")
    for line in results["failures"]:
        print(f"FAILED: {line}", file=sys.stderr)
    return 0 if results["ok"] else 1


if __name__ == "__main__":
    _reexec_single_threaded(sys.argv[1:])
    sys.exit(main())
