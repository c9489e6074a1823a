"""The workers rows of the bench (5e planar, 13d 3-D): k threads against one, by wall time."""

from __future__ import annotations

import functools
import os

import numpy as np

from benchmarks.timing import time_parallel


def widened(cfg, fn):
    """``fn`` called with the calling thread's pin widened to ``cfg.allowed_cpus`` (the CPUs the
    process could use before the bench pinned it to one; threads inherit it) and restored after:
    two syscalls, negligible beside a batch."""
    cpus = set(cfg.allowed_cpus or ())
    pinned = {cfg.pinned_cpu} if cfg.pinned_cpu is not None else None
    if not cpus or pinned is None or not hasattr(os, "sched_setaffinity"):
        return fn

    def call(*args, **kwargs):
        os.sched_setaffinity(0, cpus)  # 0: this thread
        try:
            return fn(*args, **kwargs)
        finally:
            os.sched_setaffinity(0, pinned)
    return call


def workers_row(bench, name: str, label: str, fn, args: tuple, k: int, err: float, how: str) -> None:
    """Record ``fn(*args, workers=k)`` against ``fn(*args, workers=1)`` (benchmarks.timing.
    time_parallel, both with the pin widened): the k-thread median and the speed-up, the
    one-thread median over the k-thread median of the clean samples; no speed-up (its target
    not judged) where fewer than 3 clean samples of each could be had in the budget."""
    from benchmarks import TOL

    cfg = bench.cfg
    n = len(args[0])
    one = widened(cfg, functools.partial(fn, workers=1))
    many = widened(cfg, functools.partial(fn, workers=k))
    if not err <= TOL:
        bench._record(name, label, "per configuration", how, err)
        return
    t = time_parallel(one, many, args, k, cfg.workers_samples, cfg.workers_budget_s)
    samples = t["many"]
    extra = {"workers": k, "rows": n, "samples_taken": t["taken"], "clean_one": t["clean_one"],
             "clean_many": t["clean_many"], "one_worker_median_ns": float(np.median(t["one"]) / n),
             "speedup": float(np.median(t["one"]) / np.median(t["many"])) if t["enough"] else None}
    if not t["enough"]:
        how += " (too few samples not pre-empted: the speed-up is not judged)"
    bench._record(name, label, "per configuration", how, err, samples, n, **extra)
