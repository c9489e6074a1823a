"""How the bench times a method, so that its figures mean the same on a quiet and a busy machine.

Three clocks, each where it holds under load:

- **A single call** (100 ns - 50 us) is timed alone by the wall clock (``perf_counter_ns``, net
  of the timer's own cost); a call that another process pre-empts is one slow sample among
  thousands, and the median does not move.  Each round of calls also records its thread CPU
  time, wall time and the load average, so a reader sees how busy the machine was.
- **A batch on one thread** (1-2000 ms) would be pre-empted on a busy machine in proportion to its
  length: a 200 ms numpy call beside a 10 ms flexjac call overstated their ratio up to 1.6x
  (CPU/wall 0.6 against 1.0).  Its figure is therefore the thread's CPU time
  (``thread_time_ns``, CLOCK_THREAD_CPUTIME_ID), which pre-emption does not lengthen; the wall
  time and the CPU/wall of every sample are recorded beside it.
- **A batch over several threads** (workers) runs on more than one CPU, and only the wall clock
  shows it: a sample counts when the process's CPU time over its wall time says its threads ran
  all along (:data:`PREEMPTED`); pre-empted samples are retaken, alternating with the one-thread
  call they are compared with, within a time budget.  Where too few clean samples can be had
  (both cores busy all the time), the row says so and its targets are not judged.

pyperf (installable here) was considered and not used: its figures are wall-clock times
(``time.perf_counter``) of many worker processes, which a busy machine inflates as it inflates
ours; it cannot time the C harness's loops; and its calibrated multi-process runs do not fit
40 rows into the bench's 30 s.
"""

from __future__ import annotations

import gc
import time

import numpy as np

#: A multi-threaded sample whose CPU/wall (per thread) is below this was pre-empted: retaken.
PREEMPTED = 0.9

#: Single-call methods are timed in this many interleaved rounds (a slow spell of a shared
#: machine then falls on every method alike, and the ratios stay fair).
ROUNDS = 10


def load1() -> float:
    """The 1-minute load average (NaN where the platform has none)."""
    try:
        with open("/proc/loadavg") as fh:
            return float(fh.read().split()[0])
    except (OSError, ValueError, IndexError):
        return float("nan")


class Samples(np.ndarray):
    """Per-sample figures with what the machine was doing: the ns array of the figure, with
    ``.wall``, ``.cpu`` (ns, one per sample) and ``.load`` attached (concatenated with it)."""

    def __new__(cls, figure, wall, cpu, load, clock: str):
        obj = np.asarray(figure, dtype=float).view(cls)
        obj.wall, obj.cpu, obj.load, obj.clock = (np.asarray(wall, float), np.asarray(cpu, float),
                                                   np.asarray(load, float), clock)
        return obj

    def __array_finalize__(self, obj):
        for k in ("wall", "cpu", "load", "clock"):
            setattr(self, k, getattr(obj, k, None))


def concat(parts: list) -> np.ndarray:
    """Samples of several rounds as one (the clock of the first)."""
    if not parts:
        return np.array([])
    if all(isinstance(p, Samples) for p in parts):
        return Samples(np.concatenate([np.asarray(p) for p in parts]),
                       np.concatenate([p.wall for p in parts]), np.concatenate([p.cpu for p in parts]),
                       np.concatenate([p.load for p in parts]), parts[0].clock)
    return np.concatenate([np.asarray(p) for p in parts])


def time_calls(fn, args: list[tuple], n: int, warmup: int = 200,
               keywords: dict | None = None) -> np.ndarray:
    """Raw wall ns of n calls fn(*args[i % len(args)], **keywords), each timed alone, as
    :class:`Samples` whose ``wall``/``cpu``/``load`` are the round's (one entry).

    The timed statement is the literal call a user writes, ``fn(w, t, L, port_hint=h)``
    (compiled once for the arity and the keyword names): neither a wrapper frame nor a
    ``*args`` / ``**kwargs`` unpacking is timed with it.
    """
    keywords = keywords or {}
    arity = len(args[0])
    names = [f"a{j}" for j in range(arity)]
    call = ", ".join(names + [f"{k}={k}" for k in keywords])
    src = (f"def loop(fn, args, n, pc, out, {', '.join(['_'] + list(keywords))}):\n"
           f"    k = len(args)\n"
           f"    for i in range(n):\n"
           f"        {', '.join(names)}, = args[i % k]\n"
           f"        t0 = pc()\n"
           f"        fn({call})\n"
           f"        out[i] = pc() - t0\n")
    scope: dict = {}
    exec(compile(src, "<benchmarks timed call>", "exec"), scope)
    loop = scope["loop"]
    k = len(args)
    for i in range(min(warmup, n)):
        fn(*args[i % k], **keywords)
    out = [0] * n
    w0, c0 = time.perf_counter_ns(), time.thread_time_ns()
    loop(fn, args, n, time.perf_counter_ns, out, None, **keywords)
    c1, w1 = time.thread_time_ns(), time.perf_counter_ns()
    return Samples(out, [w1 - w0], [c1 - c0], [load1()], "wall, each call alone")


def timer_overhead(n: int = 100_000) -> float:
    """Median ns of an empty ``t0 = perf_counter_ns(); perf_counter_ns() - t0``."""
    pc = time.perf_counter_ns
    out = [0] * n
    for i in range(n):
        t0 = pc()
        out[i] = pc() - t0
    return float(np.median(out))


def interleaved(timers: dict, rounds: int, reps: dict | None = None) -> dict:
    """Run each timer ``rounds`` times in turn (or ``reps[name]`` times, spread over the
    rounds), concatenating the samples: {name: ns array}."""
    out: dict = {name: [] for name in timers}
    for r in range(rounds):
        for name, timer in timers.items():
            want = reps[name] if reps else rounds
            if r * want // rounds != (r + 1) * want // rounds:  # this method's turn
                out[name].append(timer())
        gc.collect()
    return {name: concat(v) for name, v in out.items()}


def time_batch(fn, args: tuple, reps: int, warm: bool = True) -> Samples:
    """reps whole calls fn(*args) (after one untimed call, if warm): the thread's CPU ns of each
    (the figure), with its wall ns and the load."""
    if warm:
        fn(*args)
    pc, tc = time.perf_counter_ns, time.thread_time_ns
    wall, cpu, load = [], [], []
    for _ in range(reps):
        w0, c0 = pc(), tc()
        fn(*args)
        c1, w1 = tc(), pc()
        wall.append(w1 - w0)
        cpu.append(c1 - c0)
        load.append(load1())
    return Samples(cpu, wall, cpu, load, "thread CPU time")


def time_parallel(one, many, args: tuple, threads: int, want: int, budget_s: float) -> dict:
    """The wall time of ``many(*args)`` (``threads`` threads) against ``one(*args)`` (one
    thread), alternating, each sample clean when not pre-empted (process CPU / wall at least
    :data:`PREEMPTED` per thread); pre-empted ones are retaken until ``want`` clean samples of
    each or ``budget_s`` seconds.  {"one": Samples, "many": Samples} of the clean samples where
    there are ``want`` of each, else of every sample, with "clean_one", "clean_many", "taken"."""
    pc, pt = time.perf_counter_ns, time.process_time_ns
    taken: dict = {"one": [], "many": []}
    end = time.perf_counter() + budget_s
    one(*args)
    many(*args)

    def clean(name):
        return sum(ok for *_, ok in taken[name])

    while (min(clean("one"), clean("many")) < want
           and (time.perf_counter() < end or min(len(taken["one"]), len(taken["many"])) < want)):
        for name, fn, k in (("one", one, 1), ("many", many, threads)):
            w0, c0 = pc(), pt()
            fn(*args)
            c1, w1 = pt(), pc()
            taken[name].append((w1 - w0, c1 - c0, load1(), (c1 - c0) >= PREEMPTED * k * (w1 - w0)))
    enough = min(clean("one"), clean("many")) >= want
    out = {}
    for name, rows in taken.items():
        rows = [r for r in rows if r[3]][:want] if enough else rows
        w, c, ld = ([r[j] for r in rows] for j in range(3))
        out[name] = Samples(w, w, c, ld, f"wall, kept when CPU/wall >= {PREEMPTED} per thread"
                            if enough else "wall, pre-empted samples included")
    out.update(clean_one=clean("one"), clean_many=clean("many"), enough=enough,
               taken=len(taken["one"]) + len(taken["many"]))
    return out
