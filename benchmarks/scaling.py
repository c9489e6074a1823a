"""``python -m benchmarks.scaling [--rows 1e4,1e5,1e6] [--workers 2]``: the speed-up of the planar
and the 3-D batch with ``workers`` threads over one, per batch size, as the bench's workers rows
measure it (benchmarks.timing.time_parallel: wall time, pre-empted samples retaken, the two calls
alternating).  The figures behind the documented default of ``workers`` (docs/performance.md)."""

from __future__ import annotations

import argparse
import functools
import os

import numpy as np


def main(argv: list[str] | None = None) -> int:
    import flexjac
    from benchmarks import threed
    from benchmarks.timing import time_parallel
    from benchmarks.workload import bent_configurations

    p = argparse.ArgumentParser(prog="python -m benchmarks.scaling", description=__doc__)
    p.add_argument("--rows", default="1e4,1e5,1e6", help="batch sizes, comma-separated")
    p.add_argument("--workers", type=int, default=len(os.sched_getaffinity(0))
                   if hasattr(os, "sched_getaffinity") else 2)
    p.add_argument("--samples", type=int, default=7, help="clean samples wanted of each")
    p.add_argument("--budget", type=float, default=5.0, help="seconds per size and pipeline")
    args = p.parse_args(argv)
    sizes = [int(float(x)) for x in args.rows.split(",")]
    big = max(sizes)
    work = bent_configurations(min(big, 100_000), seed=3)
    w3, t3, L3 = threed.configurations(min(big, 100_000), seed=3)
    tile = -(-big // len(work))
    planar = [np.ascontiguousarray(np.tile(a, (tile, 1))[:big]) for a in (work.wrist, work.tip)]
    tile3 = -(-big // len(w3))
    spatial = [np.ascontiguousarray(np.tile(a, (tile3, 1))[:big]) for a in (w3, t3)]
    k = args.workers
    print(f"| pipeline | rows | 1 worker | {k} workers | speed-up | clean samples (1 / {k}) "
          "| taken |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, fn, (W, T), L in (("planar", flexjac.flexion_jacobian, planar, work.length),
                                ("3-D", flexjac.flexion_jacobian_3d, spatial, L3)):
        for n in sizes:
            a = (W[:n], T[:n], L)
            t = time_parallel(functools.partial(fn, workers=1), functools.partial(fn, workers=k), a,
                              k, args.samples, args.budget)
            one, many = np.median(t["one"]) / n, np.median(t["many"]) / n
            note = "" if t["enough"] else " (too few clean: all samples)"
            print(f"| {name} | {n} | {one:.2f} ns | {many:.2f} ns | {one / many:.2f}x{note} | "
                  f"{t['clean_one']} / {t['clean_many']} | {t['taken']} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
