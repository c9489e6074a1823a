"""The 3-D rows of the bench: 6-DoF poses to the 3x3 J, in the same run.

12. ``threed_single``: ``flexjac.flexion_jacobian_3d(w, t, L)``, (7,) float64 arrays;
12b. ``casadi_threed_single``: the CasADi Function of the same pipeline (generated/threed's
     ``pipeline_jacobian``, rebuilt from casadi/functions.py), DM -> (3, 3) ndarray;
12c. ``threed_single_info``: row 12 with ``return_info=True`` (J and a FlexionInfo3D);
13. ``threed_batch``: ``flexion_jacobian_3d`` over ``n_threed`` rows (N, 7) at once (the SIMD loop);
13b. ``numpy_threed_batch``: the same 3-D pipeline written in vectorized numpy (tangents, the
     scatter's smallest eigenvector by ``numpy.linalg.eigh``, eqs. 8-14 in the plane, the closed
     form J of docs/model-3d.md section 4);
13c. ``casadi_threed_map``: ``Function.map(N)`` of the CasADi Function over the rows;
13d. ``threed_batch_workers``: row 13 over ``n_workers`` rows (these tiled) with one worker per
     CPU the process may use against one worker, by wall time with pre-empted samples retaken
     (:func:`benchmarks.workers_row`; the bench's one-CPU pin widened for the call);
13e. ``threed_batch_out``: row 13 into one preallocated (N, 3, 3) buffer (``out=``);
14. ``c_threed_scalar``: generated/threed/c's checked entry point ``flexjac_threed_jacobian``
    from a C loop (-O3 -march=native), median over passes.

The configurations: random bent shafts in random (non-world) planes, made by the generated
forward model (:func:`flexjac.forward_3d`), so the poses satisfy the model.  The reference is
the checked scalar path on every row, once the artifact reproduced its golden vectors; every
method must agree with it to the bench's TOL (row-wise relative error).
"""

from __future__ import annotations

import functools
import importlib.util
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

#: (method, quantity, op, bound): the 3-D targets (report.TARGETS adds them).
TARGETS = (
    ("threed_single", "median_ns", "<=", 600.0),
    ("threed_batch", "median_ns", "<=", 40.0),
    ("c_threed_scalar", "median_ns", "<=", 200.0),
    ("threed_single", "ratio:casadi_threed_single", ">=", 20.0),
    ("threed_batch", "ratio:numpy_threed_batch", ">=", 5.0),
    ("threed_batch", "ratio:casadi_threed_map", ">=", 30.0),
    # the path information costs at most what it does in the planar case (row 1d: <= 3x) plus
    # its 13 estimate fields: 1 us, a thousandth of a 1 kHz servo period
    ("threed_single_info", "median_ns", "<=", 1000.0),
    # two cores do twice the work: 1.8x at N = 10^6 (the threads' start and the uneven split
    # may cost the rest)
    ("threed_batch_workers", "speedup", ">=", 1.8),
)
BASELINES = {
    "threed_single": ("casadi_threed_single", "flexjac_single", "threed_single_info"),
    "threed_batch": ("numpy_threed_batch", "casadi_threed_map", "flexjac_batch", "c_threed_scalar"),
    "threed_batch_out": ("threed_batch",),
    "c_threed_scalar": ("c_scalar",),
}


def configurations(n: int, seed: int = 2026, length: float = 0.355):
    """(wrist (n, 7), tip (n, 7), L): bent shafts, |F_p/EI| in [0.5, 8] 1/m^2, d/L in [0.3, 0.7]."""
    import flexjac

    rng = np.random.default_rng(seed)
    wrist = rng.uniform(-0.05, 0.05, (n, 3))
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    port = wrist + rng.uniform(0.3, 0.7, (n, 1)) * length * u
    load = rng.normal(size=(n, 3))
    force = rng.choice([-1.0, 1.0], n) * rng.uniform(0.5, 8.0, n)
    fr = flexjac.forward_3d(wrist, port, load, force, length, wrist_roll=rng.uniform(-3, 3, n))
    return np.ascontiguousarray(fr.wrist_pose), np.ascontiguousarray(fr.tip_pose), length


def _tangent(q):
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], axis=1)


def numpy_batch(wrist, tip, length):
    """The 3-D pipeline in vectorized numpy: (N, 7) poses in, (N, 3, 3) J out."""
    L = length
    tw, tt = _tangent(wrist[:, 3:]), _tangent(tip[:, 3:])
    ch = tip[:, :3] - wrist[:, :3]
    ch /= np.linalg.norm(ch, axis=1, keepdims=True)
    S = ch[:, :, None] * ch[:, None, :] + tw[:, :, None] * tw[:, None, :] + tt[:, :, None] * tt[:, None, :]
    b = np.linalg.eigh(S)[1][:, :, 0]  # the least-squares plane normal
    b *= np.where(b[:, 2:3] < 0, -1.0, 1.0)  # b . (+z) >= 0
    e = ch - np.sum(ch * b, axis=1, keepdims=True) * b
    e /= np.linalg.norm(e, axis=1, keepdims=True)
    n = np.cross(b, e)
    s0 = np.sum(tw * n, axis=1) / np.sum(tw * e, axis=1)  # eq. (13)
    sL = np.sum(tt * n, axis=1) / np.sum(tt * e, axis=1)  # eq. (14)
    a = L * (2 * sL + s0) / (sL - s0)  # eq. (12)
    c = 2 * (s0 - sL) / (a * (a - L))  # eq. (11)
    y = -c * a * a * (a - L) ** 2 / (3 * L)  # eq. (10)
    dy = -c * 2 * a * (a - L) * (2 * a - L) / (3 * L)  # dy_m(a)/da, F_p/EI held
    delta = a[:, None] * e + y[:, None] * n  # eq. (8): port - wrist
    d2 = a * a + y * y  # eq. (18)
    K = (a * dy - y) / ((a + y * dy) * d2)
    g = -np.cross(b, delta) / d2[:, None] + K[:, None] * delta
    J = L * (n[:, :, None] * g[:, None, :] - b[:, :, None] * b[:, None, :] / a[:, None, None])
    J += np.eye(3)
    return J


def _casadi_function():
    from flexjac._runtime import artifact as _artifact

    folder = _artifact.shipped("threed")
    spec = importlib.util.spec_from_file_location("threed_casadi", folder / "casadi" / "functions.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.build("flexjac_threed_pipeline_jacobian")


HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "flexjac_threed_api.h"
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
    if (argc < 6) return 2;
    long rows = atol(argv[3]);
    int reps = atoi(argv[4]);
    double L = atof(argv[5]);
    double *in = malloc(sizeof(double) * 14 * rows), *out = malloc(sizeof(double) * 9 * rows);
    double *t = malloc(sizeof(double) * reps), *w = malloc(sizeof(double) * reps);
    FILE *f = fopen(argv[1], "rb");
    if (!f || fread(in, sizeof(double), 14 * rows, f) != (size_t)(14 * rows)) return 2;
    fclose(f);
    for (int r = -1; r < reps; ++r) { /* r = -1: warm-up */
        double w0 = now(CLOCK_MONOTONIC), t0 = now(CLOCK_THREAD_CPUTIME_ID);
        for (long i = 0; i < rows; ++i)
            flexjac_threed_jacobian(in + 14 * i, in + 14 * i + 7, L, 1e-9, out + 9 * i);
        double t1 = now(CLOCK_THREAD_CPUTIME_ID), w1 = now(CLOCK_MONOTONIC);
        if (r < 0) continue;
        t[r] = (t1 - t0) / rows * 1e9; /* the thread's CPU time: pre-emption does not lengthen it */
        w[r] = (w1 - w0) / rows * 1e9;
    }
    double *cw = malloc(sizeof(double) * reps);
    for (int r = 0; r < reps; ++r) cw[r] = t[r] / w[r];
    qsort(cw, reps, sizeof(double), cmp);
    qsort(t, reps, sizeof(double), cmp);
    qsort(w, reps, sizeof(double), cmp);
    f = fopen(argv[2], "wb");
    fwrite(out, sizeof(double), 9 * rows, f);
    fclose(f);
    printf("{\"median_ns\": %.3f, \"p99_ns\": %.3f, \"min_ns\": %.3f, \"samples\": %d, "
           "\"wall_median_ns\": %.3f, \"cpu_over_wall\": {\"median\": %.4f}, "
           "\"clock\": \"thread CPU time\"}\n", t[reps / 2], t[reps - 1], t[0], reps, w[reps / 2],
           cw[reps / 2]);
    return 0;
}
"""

def c_scalar(wrist, tip, length, reps: int) -> tuple[dict, np.ndarray]:
    """Time flexjac_threed_jacobian from C over the rows: (timing, J (rows, 3, 3))."""
    from flexjac._runtime import artifact as _artifact
    from flexjac._runtime.build import find_compiler

    cdir = _artifact.shipped("threed") / "c"
    cc = find_compiler().split()
    rows = len(wrist)
    with tempfile.TemporaryDirectory(prefix="flexjac-bench3d-") as tmp:
        tmp = Path(tmp)
        (tmp / "h.c").write_text(HARNESS)
        exe = tmp / "h"
        cmd = [*cc, "-O3", "-march=native", f"-I{cdir}", str(tmp / "h.c"), str(cdir / "flexjac_threed_api.c"),
               str(cdir / "flexjac_threed.c"), "-o", str(exe), "-lm"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode:
            raise RuntimeError(f"3-D C harness did not build: {proc.stderr[-2000:]}")
        np.ascontiguousarray(np.c_[wrist, tip]).tofile(tmp / "in.bin")
        proc = subprocess.run([str(exe), str(tmp / "in.bin"), str(tmp / "out.bin"), str(rows), str(reps),
                               repr(length)], capture_output=True, text=True, timeout=600)
        if proc.returncode:
            raise RuntimeError(f"3-D C harness failed: {proc.stderr[-2000:]}")
        return json.loads(proc.stdout), np.fromfile(tmp / "out.bin").reshape(rows, 3, 3)


def run(bench, overhead: float, say) -> None:
    """Check and time the 3-D rows; records them on ``bench`` (a :class:`benchmarks.Bench`)."""
    import flexjac
    from benchmarks import ROUNDS, interleaved, time_batch, time_calls, workers_row
    from benchmarks.workload import max_rel_error
    from flexjac import _threed

    cfg = bench.cfg
    n = cfg.n_threed
    wrist, tip, L = configurations(n, cfg.seed)
    golden = flexjac.threed.api._artifact3d().golden()["pipeline"]  # the artifact's own reader
    w_g, t_g, l_g, h_g = golden["input_arrays"]
    worst = 0.0
    for k in range(len(w_g)):
        got, _ = _threed.pipeline(w_g[k:k + 1], t_g[k:k + 1], float(l_g[k, 0]), None,
                                  np.ascontiguousarray(h_g[k]), 1e-9, _threed.n_out)
        worst = max(worst, max_rel_error(got, golden["output_array"][k:k + 1]))
    if not worst <= 1e-12:
        bench.failures.append(f"the compiled 3-D pipeline differs from its golden vectors: {worst:.3g}")
    P = min(cfg.n_pool, n)
    ref_full = np.array([flexjac.flexion_jacobian_3d(wrist[i], tip[i], L) for i in range(min(n, 2000))])

    def err(J, rows=None):
        k = len(ref_full) if rows is None else rows
        return max_rel_error(np.asarray(J).reshape(-1, 9)[:k], ref_full[:k].reshape(-1, 9))

    cas_f = _casadi_function()

    def casadi_single(w, t, length):
        return np.asarray(cas_f(w, t, length, [0.0, 0.0, 1.0]))[:9, 0].reshape(3, 3)

    pool = [(wrist[i].copy(), tip[i].copy(), L) for i in range(P)]
    singles = [("threed_single", "12", flexjac.flexion_jacobian_3d,
                "flexjac.flexion_jacobian_3d(w, t, L), (7,) float64 arrays"),
               ("casadi_threed_single", "12b", casadi_single,
                "the CasADi Function of generated/threed's pipeline_jacobian (w, t, L, h), DM -> ndarray"),
               ("threed_single_info", "12c", flexjac.flexion_jacobian_3d,
                "flexjac.flexion_jacobian_3d(w, t, L, return_info=True): J and FlexionInfo3D")]
    keywords = {"threed_single_info": {"return_info": True}}
    say(f"3-D pipeline, single calls (each timed alone; {n} configurations):")

    def jacobian_of(result):  # return_info=True gives (J, info)
        return result[0] if isinstance(result, tuple) else result

    errs = {name: err(np.array([jacobian_of(fn(*a, **keywords.get(name, {}))) for a in pool]), P)
            for name, _, fn, _ in singles}
    per_round = {name: max(cfg.calls[name] // ROUNDS, 1) for name, *_ in singles}
    timed = interleaved({name: functools.partial(time_calls, fn, pool, per_round[name],
                                                 keywords=keywords.get(name))
                         for name, _, fn, _ in singles if errs[name] <= 1e-9}, ROUNDS)
    for name, label, _, how in singles:
        samples = timed[name] - overhead if name in timed else None
        bench._record(name, label, "per call", how, errs[name], samples)

    n_map = min(cfg.n_casadi_map, n)
    cas_map = cas_f.map(n_map)

    def casadi_map(w, t, length):
        w, t = w[:n_map], t[:n_map]
        out = np.asarray(cas_map(w.T, t.T, length, [0.0, 0.0, 1.0]))
        return np.ascontiguousarray(out[:9].T).reshape(-1, 3, 3)

    batches = [("threed_batch", "13", flexjac.flexion_jacobian_3d,
                f"flexjac.flexion_jacobian_3d(W, T, L), (N, 7) arrays, N = {n} (the SIMD loop)"),
               ("numpy_threed_batch", "13b", numpy_batch,
                "the same 3-D pipeline in vectorized numpy (eigh for the plane)"),
               ("casadi_threed_map", "13c", casadi_map,
                f"Function.map(n) of the CasADi pipeline_jacobian over the first n = {n_map} rows"),
               ("threed_batch_out", "13e", functools.partial(flexjac.flexion_jacobian_3d,
                                                             out=np.empty((n, 3, 3))),
                "row 13 into a caller's buffer (out=, allocated once): no new array, no first-touch "
                "page faults")]
    say(f"3-D pipeline, batches of {n} (each call timed whole, per configuration):")
    args = (wrist, tip, L)
    rows_of = {"casadi_threed_map": n_map}
    errs = {name: err(fn(*args), min(rows_of.get(name, n), len(ref_full))) for name, _, fn, _ in batches}
    reps = {name: cfg.batch_reps[name] for name, *_ in batches}
    timed = interleaved({name: functools.partial(time_batch, fn, args, 1, warm=False)
                         for name, _, fn, _ in batches if errs[name] <= 1e-9}, max(reps.values()), reps)
    for name, label, _, how in batches:
        bench._record(name, label, "per configuration", how, errs[name], timed.get(name),
                      rows_of.get(name, n))
    # row 13d: the workers, over n_workers rows (these rows tiled)
    tiles = -(-cfg.n_workers // n)
    Wk, Tk = (np.ascontiguousarray(np.tile(a, (tiles, 1))[:cfg.n_workers]) for a in (wrist, tip))
    k = len(cfg.allowed_cpus or (0,))
    say(f"3-D workers: {cfg.n_workers} rows, 1 against {k} threads (wall time, pre-empted samples "
        "retaken):")
    got = flexjac.flexion_jacobian_3d(Wk, Tk, L, workers=k)
    workers_row(bench, "threed_batch_workers", "13d", flexjac.flexion_jacobian_3d, (Wk, Tk, L), k,
                err(got[:n]), f"row 13 with workers={k}, N = {cfg.n_workers}: one thread per CPU "
                "the process may use (the bench's one-CPU pin widened for the call)")

    rows_c = min(cfg.c_rows, n)
    say(f"3-D C harness ({rows_c} rows x {cfg.c_reps} passes):")
    timing, J_c = c_scalar(wrist[:rows_c], tip[:rows_c], L, cfg.c_reps)
    bench._record("c_threed_scalar", "14", "per evaluation",
                  "generated/threed/c flexjac_threed_jacobian (-O3 -march=native) in a C loop over the "
                  "rows; median/p99 over passes", err(J_c, min(rows_c, len(ref_full))),
                  **timing)
