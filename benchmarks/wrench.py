"""The wrench rows of the bench: the pinned wrench inversion from the wrist pose,
the wrist wrench, the calibrated port and EI to J_i and the tip pose
(:func:`flexjac.estimate_from_wrench`, generated/wrench's ``pinned_inversion``).

Rows, in the same run as the others:

10. ``wrench_single``: ``flexjac.estimate_from_wrench(w, f, p, L, EI)``, one configuration
    (the thin path: flexjac._wrench_fast over generated/wrench/c/flexjac_wrench_batch.c);
10b. ``casadi_wrench_single``: the CasADi Function of the same inversion, DM -> ndarray;
10c. ``wrench_single_evaluate``: CasADi's generated C of the same program through the
     backend's ``evaluate`` (the checked path's floor: no validation, no flags, no dataclass);
11. ``wrench_batch``: ``estimate_from_wrench`` over ``n_wrench`` rows (N, 3) at once (its SIMD
    loop);
11b. ``casadi_wrench_map``: ``Function.map(N)`` of the CasADi Function over the same rows;
11c. ``wrench_batch_evaluate``: CasADi's generated C alone over the rows.

11d. ``c_wrench_scalar``: generated/wrench/c's ``flexjac_wrench_pinned_one`` (the same
     inversion for one row, in the SIMD loop's file) from a C loop over the rows, by the
     thread's CPU time (the C equivalent of row 10 without Python).

Rows 10 and 11 are compared with rows 1 and 5 (the planar pose pipeline, same run): the
targets of report.py ask for at most 3x those, and for at most 1 us a call and 60 ns a row.

The configurations are the bench's bent shafts (:mod:`benchmarks.workload`), their port
from eqs. (8) and (10) and their wrist wrench from the pinned statics
(:func:`flexjac.wrench.wrist_wrench_of`).  The reference is the compiled inversion, once it
has reproduced the artifact's 30-digit golden vectors; its tip pose must be the workload's
tip (the inversion is exact on the model).  Compared per row: J_i (4) and the tip pose (3).
"""

from __future__ import annotations

import functools
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

#: Nominal EI of the bench's shaft, N m^2 (the wheel smoke's).
EI = 1.15
#: J_i and the tip pose in pinned_inversion's output vector.
COLUMNS = [0, 1, 2, 3, 9, 10, 11]


def workload(work, n: int):
    """(wrist (n, 3), wrench (n, 3), port (n, 2), length) of the first n bent configurations."""
    from flexjac.wrench import api as W

    L = work.length
    wrist, tip = work.wrist[:n], work.tip[:n]
    a, c = work.port_arc_length[:n], work.port_force_over_ei[:n]
    d = tip[:, :2] - wrist[:, :2]
    phi = np.arctan2(d[:, 1], d[:, 0])  # eq. (9)
    ya = -c * a**2 * (a - L) ** 2 / (3 * L)  # eq. (10)
    cp, sp = np.cos(phi), np.sin(phi)
    port = wrist[:, :2] + np.c_[cp * a - sp * ya, sp * a + cp * ya]  # eq. (8)
    force = W.wrist_wrench_of(phi, a, c, L, EI)
    return (np.ascontiguousarray(wrist), np.ascontiguousarray(force), np.ascontiguousarray(port), L)


def _of_estimate(est) -> np.ndarray:
    J = np.asarray(est.jacobian).reshape(-1, 4)
    return np.c_[J, np.asarray(est.tip_pose).reshape(-1, 3)]


def run(bench, work, overhead: float, say) -> None:
    """Check and time the wrench rows; records them on ``bench`` (a :class:`benchmarks.Bench`)."""
    import flexjac
    from benchmarks import ROUNDS, interleaved, time_batch, time_calls
    from benchmarks.workload import max_rel_error
    from flexjac.wrench import api as W

    cfg = bench.cfg
    n = min(cfg.n_wrench, len(work))
    wrist, force, port, L = workload(work, n)
    b = W.backend()
    golden = b.artifact.golden()["pinned_inversion"]
    g_in = [np.ascontiguousarray(x) for x in golden["input_arrays"]]
    g_err = max_rel_error(b.evaluate("pinned_inversion", g_in, len(g_in[0])), golden["output_array"])
    if not g_err <= 1e-12:
        bench.failures.append(f"the compiled wrench inversion differs from its golden vectors: {g_err:.3g}")
    consts = [np.array([[L]]), np.array([[EI]])]
    ref = b.evaluate("pinned_inversion", [wrist, force, port, *consts], n)[:, COLUMNS]
    tip = work.tip[:n].copy()
    tip[:, 2] += np.round((ref[:, 6] - tip[:, 2]) / (2 * np.pi)) * 2 * np.pi  # the same angle mod 2 pi
    tip_err = max_rel_error(ref[:, 4:], tip)
    if not tip_err <= 1e-9:
        bench.failures.append(f"the wrench inversion's tip pose differs from the workload's: {tip_err:.3g}")

    cas_f = b.casadi_function("pinned_inversion")

    def casadi_single(w, f, p, length, ei):
        return np.asarray(cas_f(w, f, p, length, ei))[COLUMNS, 0]

    def evaluate_single(w, f, p, length, ei):
        return b.evaluate("pinned_inversion", [w[None], f[None], p[None], np.array([[length]]),
                                               np.array([[ei]])], 1)[0, COLUMNS]

    P = min(cfg.n_pool, n)
    pool = [(wrist[i].copy(), force[i].copy(), port[i].copy(), L, EI) for i in range(P)]
    singles = [
        ("wrench_single", "10", lambda *a: _of_estimate(flexjac.estimate_from_wrench(*a)),
         flexjac.estimate_from_wrench, "flexjac.estimate_from_wrench(w, f, p, L, EI), (3,) arrays"),
        ("casadi_wrench_single", "10b", casadi_single, casadi_single,
         "the CasADi Function of generated/wrench's pinned_inversion (w, f, p, L, EI), DM -> ndarray"),
        ("wrench_single_evaluate", "10c", evaluate_single, evaluate_single,
         "the compiled pinned_inversion alone: Backend.evaluate on (1, k) arrays "
         "(no checks, flags, dataclass)"),
    ]
    say(f"wrench inversion, single calls (each timed alone; {n} configurations, EI = {EI} N m^2):")
    errs = {name: max_rel_error(np.array([np.ravel(check(*a)) for a in pool]), ref[:P])
            for name, _, check, _, _ in singles}
    per_round = {name: max(cfg.calls[name] // ROUNDS, 1) for name, *_ in singles}
    timed = interleaved({name: functools.partial(time_calls, fn, pool, per_round[name])
                         for name, _, _, fn, _ in singles if errs[name] <= 1e-9}, ROUNDS)
    for name, label, _, _, how in singles:
        samples = timed[name] - overhead if name in timed else None
        bench._record(name, label, "per call", how, errs[name], samples)

    n_map = min(cfg.n_casadi_map, n)
    cas_map = cas_f.map(n_map)

    def casadi_map(w, f, p, length, ei):
        w, f, p = w[:n_map], f[:n_map], p[:n_map]
        out = np.asarray(cas_map(w.T, f.T, p.T, length, ei))
        return np.ascontiguousarray(out[COLUMNS].T)

    def evaluate_batch(w, f, p, length, ei):
        return b.evaluate("pinned_inversion", [w, f, p, np.array([[length]]), np.array([[ei]])],
                          len(w))[:, COLUMNS]

    batches = [  # (name, label, checked as, timed as, how): the estimate itself is timed
        ("wrench_batch", "11", lambda *a: _of_estimate(flexjac.estimate_from_wrench(*a)),
         flexjac.estimate_from_wrench,
         f"flexjac.estimate_from_wrench(W, F, P, L, EI), (N, 3) arrays, N = {n}"),
        ("casadi_wrench_map", "11b", casadi_map, casadi_map,
         f"Function.map(n) of the CasADi pinned_inversion over the first n = {n_map} rows"),
        ("wrench_batch_evaluate", "11c", evaluate_batch, evaluate_batch,
         "the compiled pinned_inversion alone over the rows (Backend.evaluate)"),
    ]
    say(f"wrench inversion, batches of {n} (each call timed whole, per configuration):")
    args = (wrist, force, port, L, EI)
    rows_of = {"casadi_wrench_map": n_map}
    errs = {name: max_rel_error(fn(*args), ref[:rows_of.get(name, n)]) for name, _, fn, _, _ in batches}
    reps = {name: cfg.batch_reps[name] for name, *_ in batches}
    timed = interleaved({name: functools.partial(time_batch, fn, args, 1, warm=False)
                         for name, _, _, fn, _ in batches if errs[name] <= 1e-9},
                        max(reps.values()), reps)
    for name, label, _, _, how in batches:
        bench._record(name, label, "per configuration", how, errs[name], timed.get(name),
                      rows_of.get(name, n))
    rows_c = min(cfg.c_rows, n)
    say(f"wrench C harness ({rows_c} rows x {cfg.c_reps} passes):")
    timing, out = c_scalar(wrist[:rows_c], force[:rows_c], port[:rows_c], L, EI, cfg.c_reps)
    failed = timing.pop("failed")
    bench._record("c_wrench_scalar", "11d", "per evaluation",
                  "generated/wrench/c flexjac_wrench_pinned_one (the loop's flags) in a C loop over the "
                  "rows; median/p99 over passes", max_rel_error(out[:, COLUMNS], ref[:rows_c])
                  if not failed else float("inf"), **timing)


HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "flexjac_wrench_batch.h"
static double now(clockid_t clock) {
    struct timespec t;
    clock_gettime(clock, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}
int main(int argc, char **argv) {
    if (argc < 7) return 2;
    long rows = atol(argv[3]);
    int reps = atoi(argv[4]);
    double L = atof(argv[5]), ei = atof(argv[6]), limit = 1e300;
    double *in = malloc(sizeof(double) * 8 * rows), *out = malloc(sizeof(double) * 17 * rows);
    double *t = malloc(sizeof(double) * reps), *w = malloc(sizeof(double) * reps);
    int failed = 0;
    FILE *f = fopen(argv[1], "rb");
    if (!f || fread(in, sizeof(double), 8 * rows, f) != (size_t)(8 * rows)) return 2;
    fclose(f);
    for (int r = -1; r < reps; ++r) {
        double w0 = now(CLOCK_MONOTONIC), t0 = now(CLOCK_THREAD_CPUTIME_ID);
        for (long i = 0; i < rows; ++i)
            failed |= flexjac_wrench_pinned_one(in + 8 * i, in + 8 * i + 3, in + 8 * i + 6, L, ei,
                                                limit, out + 17 * i);
        double t1 = now(CLOCK_THREAD_CPUTIME_ID), w1 = now(CLOCK_MONOTONIC);
        if (r < 0) continue;
        t[r] = (t1 - t0) / rows * 1e9;
        w[r] = (w1 - w0) / rows * 1e9;
    }
    double *cw = malloc(sizeof(double) * reps);
    for (int r = 0; r < reps; ++r) cw[r] = t[r] / w[r];
    qsort(cw, reps, sizeof(double), cmp);
    qsort(t, reps, sizeof(double), cmp);
    qsort(w, reps, sizeof(double), cmp);
    f = fopen(argv[2], "wb");
    fwrite(out, sizeof(double), 17 * rows, f);
    fclose(f);
    printf("{\"median_ns\": %.3f, \"p99_ns\": %.3f, \"min_ns\": %.3f, \"samples\": %d, "
           "\"wall_median_ns\": %.3f, \"cpu_over_wall\": {\"median\": %.4f}, "
           "\"clock\": \"thread CPU time\", \"failed\": %d}\n", t[reps / 2], t[reps - 1], t[0],
           reps, w[reps / 2], cw[reps / 2], failed);
    return 0;
}
"""


def c_scalar(wrist, force, port, length: float, ei: float, reps: int) -> tuple[dict, np.ndarray]:
    """Time flexjac_wrench_pinned_one from C over the rows (built as the wheel builds the loop's
    file): (timing, out (rows, 17))."""
    from flexjac._runtime import artifact as _artifact
    from flexjac._runtime import batch_build as _batch_build
    from flexjac._runtime.build import find_compiler

    cdir = _artifact.shipped("wrench") / "c"
    cc = find_compiler().split()
    rows = len(wrist)
    with tempfile.TemporaryDirectory(prefix="flexjac-benchwrench-") as tmp:
        tmp = Path(tmp)
        (tmp / "h.c").write_text(HARNESS)
        exe = tmp / "h"
        for cmd in ([*cc, *_batch_build.KERNEL_FLAGS, f"-I{cdir}", "-c", str(cdir / "flexjac_wrench_batch.c"),
                     "-o", str(tmp / "k.o")],
                    [*cc, "-O3", "-march=native", f"-I{cdir}", str(tmp / "h.c"), str(tmp / "k.o"), "-o",
                     str(exe), *_batch_build.LIBS]):
            proc = subprocess.run(cmd, capture_output=True, text=True)
            if proc.returncode:
                raise RuntimeError(f"wrench C harness did not build: {proc.stderr[-2000:]}")
        np.ascontiguousarray(np.c_[wrist, force, port]).tofile(tmp / "in.bin")
        proc = subprocess.run([str(exe), str(tmp / "in.bin"), str(tmp / "out.bin"), str(rows), str(reps),
                               repr(length), repr(ei)], capture_output=True, text=True, timeout=600)
        if proc.returncode:
            raise RuntimeError(f"wrench C harness failed: {proc.stderr[-2000:]}")
        return json.loads(proc.stdout), np.fromfile(tmp / "out.bin").reshape(rows, 17)
