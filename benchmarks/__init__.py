"""``python -m benchmarks`` (``make bench``): flexjac against what a user would otherwise
write, measured side by side in one run, on one pinned core.

The work is the paper's full pipeline from the endpoint poses to J_i (inversion,
eqs. 8-14, and the Jacobian, eq. 5) on the same random bent configurations
(:mod:`benchmarks.workload`), by

1. flexjac, single call from Python (:func:`flexjac.flexion_jacobian`);
2. the CasADi Function of the same expressions, called from Python;
3. the same formulas in plain Python ``math``;
4. SymPy ``lambdify`` of the derived expressions (numpy backend), single call;
5. flexjac over a batch of ``n_batch`` configurations (the SIMD loop);
6. vectorized numpy of the same formulas over the same batch;
7. CasADi ``map`` over the same batch;
8. the generated C called from a C harness in a loop (and the SIMD loop from C);
9. one controller step, eq. (4) with J_r = I (estimate, J_i, the 2x2 solve for the
   wrist command), from Python (:func:`flexjac.controller_step`) and from C:
   median and p99 latency over ``steps`` steps;
10. the wrist wrench inversion (:func:`flexjac.estimate_from_wrench`), single and over
    ``n_wrench`` rows, against its CasADi Function (:mod:`benchmarks.wrench`).

Every result is checked before it is timed: the compiled pipeline against the
artifact's golden vectors (30-digit values of the derivation, shipped with the
package: the bench needs neither derive/ nor SymPy), then every method against the
paper's formulas in numpy on every row (which must agree with the compiled path),
relative error at most :data:`TOL` (row-wise, relative to the row's largest entry).
The SymPy ``lambdify`` baseline runs only where derive/ and SymPy are importable.
A wrong answer is reported and fails the bench (exit code 1); a missed target is
reported with its margin.

Timing (:mod:`benchmarks.timing`): single calls are timed one by one with
``time.perf_counter_ns`` (net of the timer's own cost, which is reported), cycling through
``n_pool`` distinct configurations; batch calls are timed whole by the thread's CPU time and
divided by the batch size (wall time and load recorded beside); the workers rows by wall time,
pre-empted samples retaken; the C harnesses' passes by their thread CPU time.
"""

from __future__ import annotations

import functools
import gc
import os
import subprocess
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from benchmarks.timing import (  # noqa: F401  (re-exported: the row modules time through these)
    ROUNDS,
    interleaved,
    time_batch,
    time_calls,
    time_parallel,
    timer_overhead,
)
from benchmarks.workers import widened, workers_row  # noqa: F401  (re-exported, as above)

#: Largest accepted relative error of any method against the reference.
TOL = 1e-9


@dataclass
class Config:
    """Sizes of one bench run (the defaults are the documented bench's, docs/performance.md;
    :meth:`tiny` is for tests)."""

    n_batch: int = 1_000_000
    n_pool: int = 1000
    n_check: int = 64
    calls: dict = field(default_factory=lambda: {
        "flexjac_single": 100_000, "casadi_single": 5_000, "math_single": 50_000,
        "lambdify_single": 5_000, "math_controller_step": 50_000, "flexjac_single_lists": 100_000,
        "flexjac_single_hint_list": 100_000, "flexjac_single_info": 20_000,
        "wrench_single": 50_000, "casadi_wrench_single": 5_000, "wrench_single_evaluate": 50_000,
        "threed_single": 100_000, "casadi_threed_single": 5_000, "threed_single_info": 50_000,
        "wrench3d_single": 50_000})
    steps: int = 100_000
    batch_reps: dict = field(default_factory=lambda: {
        "flexjac_batch": 21, "numpy_batch": 3, "casadi_map": 3, "flexjac_batch_scalar_path": 3,
        "flexjac_batch_sliced": 21, "flexjac_batch_info": 11,
        "wrench_batch": 11, "casadi_wrench_map": 3, "wrench_batch_evaluate": 11,
        "threed_batch": 21, "numpy_threed_batch": 3, "casadi_threed_map": 3,
        "threed_batch_workers": 21, "threed_batch_out": 21, "wrench3d_batch": 11})
    #: rows of the wrench batch (benchmarks.wrench)
    n_wrench: int = 100_000
    #: rows of the 3-D batch (benchmarks.threed)
    n_threed: int = 100_000
    #: rows of the CasADi map rows (7, 11b, 13c take these many of the batch: their cost per
    #: row does not depend on N, and 10^6 rows of row 7 alone took 10 s of a 55 s bench)
    n_casadi_map: int = 30_000
    #: the rows, clean samples wanted and time budget of the workers rows (5e, 13d)
    n_workers: int = 1_000_000
    workers_samples: int = 7
    workers_budget_s: float = 2.5
    c_rows: int = 100_000
    #: rows of the C harness's large pass (the SIMD loop beyond the caches)
    c_big: int = 1_000_000
    c_reps: int = 31
    servo_steps: int = 1_000_000
    seed: int = 2026
    pinned_cpu: int | None = None
    #: the CPUs the process could use before the pin (row 13d's threads run on them)
    allowed_cpus: tuple[int, ...] | None = None

    @classmethod
    def tiny(cls) -> Config:
        """A few seconds: every method runs and is checked, timings mean nothing."""
        return cls(n_batch=2000, n_pool=50, n_check=8, n_threed=500, n_casadi_map=300,
                   n_workers=2 * 8192 + 100, workers_samples=2, workers_budget_s=0.3,
                   calls={k: 200 for k in cls().calls}, steps=500,
                   batch_reps={k: 2 for k in cls().batch_reps}, c_rows=500, c_big=2000, c_reps=2,
                   servo_steps=2000)


def _kernel_code(ext) -> dict:
    """What the compiled SIMD loop is: instructions, vector width, divisions, libmvec calls."""
    path = getattr(ext, "__file__", None)
    if not path:
        return {}
    try:
        dis = subprocess.run(["objdump", "-d", "--no-show-raw-insn", path], capture_output=True,
                             text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return {"objdump": "unavailable"}
    body, inside = [], False
    for line in dis.splitlines():
        if line.endswith("<flexjac_batch_flexion_jacobian>:"):
            inside = True
            continue
        if inside and line.endswith(">:"):
            break
        if inside and "\t" in line:
            body.append(line.split("\t", 1)[1])
    calls = sorted({ln.split("<")[1].split(">")[0] for ln in body if ln.startswith("call") and "<" in ln})
    return {"instructions": len(body),
            "zmm_instructions": sum("zmm" in ln for ln in body),
            "ymm_instructions": sum("ymm" in ln for ln in body),
            "vdivpd": sum(ln.startswith("vdivpd") for ln in body),
            "vsqrtpd": sum(ln.startswith("vsqrtpd") for ln in body),
            "calls": calls,
            "note": "the whole function: gcc emits a 512-bit main loop, a 256-bit and a scalar "
                    "epilogue; the libmvec calls (_ZGV*) are the vector tan"}


class Bench:
    """One run: the workload, the reference, every method's check and timing."""

    def __init__(self, cfg: Config, progress=None):
        self.cfg = cfg
        self.progress = progress or (lambda msg: None)
        self.methods: dict = {}
        self.failures: list[str] = []

    def _record(self, name, label, unit, how, err, timings=None, n_work=1, **extra):
        from benchmarks import report

        m = {"label": label, "unit": unit, "how": how, "max_rel_error": err,
             "correct": bool(err is not None and err <= TOL)}
        if timings is not None:
            m.update(report.summarize(timings, n_work))
        m.update(extra)
        self.methods[name] = m
        if not m["correct"]:
            self.failures.append(f"{name}: max relative error {err:.3g} > {TOL:g}")
        self.progress(f"  {label:>3} {name:<28} median {m.get('median_ns', float('nan')):10.1f} ns"
                      f"  p99 {m.get('p99_ns', float('nan')):10.1f} ns  err {err:.1e}")

    def run(self) -> dict:
        import flexjac
        from benchmarks import baselines, cbench, report
        from benchmarks.workload import Reference, bent_configurations, max_rel_error
        from flexjac._runtime import batch_build as _batch_build

        cfg, say = self.cfg, self.progress
        t_start = time.perf_counter()
        work = bent_configurations(cfg.n_batch, cfg.seed)
        W, T, L = work.wrist, work.tip, work.length
        P = min(cfg.n_pool, len(work))
        say(f"flexjac bench: {len(work)} bent configurations, L = {L} m; reference ...")
        model = flexjac.paper_model()
        ref = Reference(work, model)
        # the reference (the checked scalar path) reproduces the derivation's 30-digit golden
        # vectors before anything is checked against it
        ref_err = ref.golden_error(ref.scalar)
        if not ref_err <= 1e-12:
            self.failures.append(f"the compiled pipeline differs from the golden vectors: {ref_err:.3g}")
        ref64 = ref.float64()

        def err_of(out, sel=slice(None)):
            return max_rel_error(np.asarray(out), ref64[sel])

        ext = _batch_build.kernel_for(model)
        overhead = timer_overhead()
        pool = [(W[i].copy(), T[i].copy(), L) for i in range(P)]
        gc.collect()

        # -- single calls ---------------------------------------------------------------
        cas = baselines.CasadiBaseline(model.backend.casadi_function("flexion_jacobian"))
        lam = baselines.LambdifyBaseline()
        singles = [
            ("flexjac_single", "1", flexjac.flexion_jacobian, "flexjac.flexion_jacobian(w, t, L)"),
            ("casadi_single", "2", cas.single, "casadi.Function.load(...)(w, t, L), DM -> ndarray"),
            ("math_single", "3", baselines.math_single, "the paper's formulas in plain Python math"),
        ] + ([("lambdify_single", "4", lam.single,
               "sympy.lambdify(..., 'numpy', cse=True)(*w, *t, L)")] if lam.available else [])
        # the same call with the inputs as users also write them (lists, a list port_hint,
        # return_info): each has a fast path, which the targets hold close to the plain call
        hint_list = [0.0, 0.0]
        pools = {"flexjac_single_lists": [(w.tolist(), t.tolist(), length) for w, t, length in pool]}
        singles += [
            ("flexjac_single_lists", "1b", flexjac.flexion_jacobian,
             "flexjac.flexion_jacobian(w, t, L) with w, t Python lists"),
            ("flexjac_single_hint_list", "1c", flexjac.flexion_jacobian,
             "flexjac.flexion_jacobian(w, t, L, port_hint=[x, y])"),
            ("flexjac_single_info", "1d", flexjac.flexion_jacobian,
             "flexjac.flexion_jacobian(w, t, L, return_info=True)"),
        ]
        keywords = {"flexjac_single_hint_list": {"port_hint": hint_list},
                    "flexjac_single_info": {"return_info": True}}
        say("single calls (each timed alone, net of the timer; methods interleaved in rounds):")

        def jacobian_of(out):  # return_info=True gives (J, info)
            return out[0] if isinstance(out, tuple) else out

        errs = {name: err_of(np.array([jacobian_of(fn(*a, **keywords.get(name, {})))
                                       for a in pools.get(name, pool)]), slice(0, P))
                for name, _, fn, _ in singles}
        per_round = {name: max(n // ROUNDS, 1) for name, n in cfg.calls.items()}
        timed = interleaved({name: functools.partial(time_calls, fn, pools.get(name, pool),
                                                     per_round[name], keywords=keywords.get(name))
                             for name, _, fn, _ in singles if errs[name] <= TOL}, ROUNDS)
        for name, label, _, how in singles:
            samples = timed[name] - overhead if name in timed else None
            self._record(name, label, "per call", how, errs[name], samples)

        # -- batches ---------------------------------------------------------------------
        say(f"batches of {len(work)} (each call timed whole, per configuration):")
        def scalar_path(w, t, length):
            return model._fast(w, t, length, None, flexjac.BENDING_TOL, None, None)

        n_map = min(cfg.n_casadi_map, len(work))
        cas.prepare_map(n_map)
        log = np.ascontiguousarray(np.c_[W, T])  # a tracker log: wrist and tip side by side
        batches = [
            ("flexjac_batch", "5", flexjac.flexion_jacobian,
             "flexjac.flexion_jacobian(W, T, L), W, T (N, 3): the SIMD loop"),
            ("numpy_batch", "6", baselines.numpy_batch, "the paper's formulas, numpy over the batch"),
            ("casadi_map", "7", lambda w, t, length: cas.map(w[:n_map], t[:n_map], length),
             f"Function.map(n) of the CasADi Function, from Python, over the first n = {n_map} rows"),
            ("flexjac_batch_scalar_path", "5b", scalar_path,
             "flexjac's checked scalar C path looped over the batch (FLEXJAC_BATCH=0)"),
            ("flexjac_batch_sliced", "5c", lambda w, t, length: flexjac.flexion_jacobian(
                log[:, :3], log[:, 3:], length),
             "flexjac.flexion_jacobian(M[:, :3], M[:, 3:], L), M the (N, 6) log: column views"),
            ("flexjac_batch_info", "5d", lambda w, t, length: flexjac.flexion_jacobian(
                w, t, length, return_info=True)[0], "flexjac.flexion_jacobian(W, T, L, return_info=True)"),
        ]
        rows_of = {"casadi_map": n_map}
        errs = {}
        for name, _, fn, _ in batches:
            errs[name] = err_of(fn(W, T, L), slice(0, rows_of.get(name, len(work))))
            gc.collect()
        reps = {name: cfg.batch_reps[name] for name, *_ in batches}
        rounds = max(reps.values())
        timed = interleaved({name: functools.partial(time_batch, fn, (W, T, L), 1, warm=False)
                             for name, _, fn, _ in batches if errs[name] <= TOL}, rounds, reps)
        for name, label, _, how in batches:
            err, samples = errs[name], timed.get(name)
            extra = {}
            if name == "flexjac_batch" and ext is not None:
                _, flagged = ext.flexion_jacobian(W, T, L, flexjac.BENDING_TOL, None, None)
                extra = {"rows_flagged_for_the_scalar_path": int(flagged.size),
                         "kernel": ext.__name__, "kernel_flags": ext.flags}
            elif name == "flexjac_batch":
                extra = {"kernel": None, "note": "SIMD loop unavailable: scalar path measured"}
            self._record(name, label, "per configuration", how, err, samples,
                         rows_of.get(name, len(work)), **extra)
        self._workers(flexjac.flexion_jacobian, work, say)

        # -- controller step from Python ------------------------------------------------------
        say(f"controller steps, eq. (4) (each timed alone, {cfg.steps} steps):")
        step_pool = [(W[i].copy(), T[i].copy(), work.target[i].copy(), L) for i in range(P)]
        step_ref = np.linalg.solve(ref64[:P], (work.target[:P] - T[:P, :2])[..., None])[..., 0]
        for name, label, fn, how, n in (
                ("controller_step_python", "9", flexjac.controller_step,
                 "flexjac.controller_step(w, t, p_desired, L)", cfg.steps),
                ("math_controller_step", "9b", baselines.math_controller_step,
                 "the same step in plain Python math (formulas as 3)", cfg.calls["math_controller_step"])):
            out = np.array([fn(*a) for a in step_pool])
            err = max_rel_error(out, step_ref)
            samples = time_calls(fn, step_pool, n) - overhead if err <= TOL else None
            self._record(name, label, "per step", how, err, samples)

        # -- the wrist wrench inversion (benchmarks.wrench) ------------------------------
        from benchmarks import wrench as wrench_rows

        wrench_rows.run(self, work, overhead, say)

        # -- the 3-D pipeline (benchmarks.threed) -----------------------------------------
        from benchmarks import threed as threed_rows

        threed_rows.run(self, overhead, say)

        # -- the 3-D wrist wrench inversion (benchmarks.wrench3d) --------------------------
        from benchmarks import wrench3d as wrench3d_rows

        wrench3d_rows.run(self, overhead, say)

        # -- C -----------------------------------------------------------------------------
        rows_c = min(cfg.c_rows, len(work))
        say(f"C harness ({rows_c} rows x {cfg.c_reps} passes, {cfg.steps} steps):")
        c = cbench.run(model.backend.folder, work, rows_c, cfg.c_reps, cfg.steps, cfg.c_big)
        tm = c["timing"]
        self._record("c_scalar", "8", "per evaluation",
                     f"generated/paper/c/flexjac.c ({tm['flags']['scalar']}) in a C loop over the rows; "
                     "median/p99 over passes", err_of(c["J_scalar"], slice(0, rows_c)),
                     **_c_stats(tm["scalar"], cfg.c_reps))
        self._record("c_batch_loop", "8b", "per evaluation",
                     f"generated/paper/c/flexjac_batch.c ({tm['flags']['batch']}) from C, SoA arrays; "
                     "median/p99 over passes", err_of(c["J_batch"], slice(0, rows_c)),
                     **_c_stats(tm["batch"], cfg.c_reps))
        idx = np.arange(cfg.steps) % rows_c
        c_step_ref = np.linalg.solve(ref64[idx], (work.target[idx] - T[idx, :2])[..., None])[..., 0]
        self._record("controller_step_c", "9c", "per step",
                     "eq. (4) in C on the generated C, each step timed alone (clock_gettime), "
                     "net of the timer", max_rel_error(c["step"], c_step_ref),
                     **_c_stats(tm["step"], cfg.steps),
                     mean_back_to_back_ns=tm["step"]["mean_back_to_back_ns"],
                     timer_ns=tm["timer_ns"]["median_ns"])
        self._record("c_one", "8c", "per evaluation",
                     "flexjac_batch_flexion_jacobian_one (generated/paper/c/flexjac_batch.c): one "
                     "configuration per call from a C loop; median/p99 over passes",
                     err_of(c["J_one"], slice(0, rows_c)), **_c_stats(tm["one"], cfg.c_reps))
        self._record("controller_step_c_one", "9d", "per step",
                     "eq. (4) in C on flexjac_batch_flexion_jacobian_one, each step timed alone, net "
                     "of the timer", max_rel_error(c["step_one"], c_step_ref),
                     **_c_stats(tm["step_one"], cfg.steps))
        self._record("c_pipeline", "8d", "per evaluation",
                     f"flexjac_pipeline (generated/paper/c/flexjac_api.c, {tm['flags']['scalar']}), "
                     "the C API: checks, pipeline, path code; J alone (estimate NULL), in a C loop",
                     err_of(c["J_pipeline"], slice(0, rows_c)), **_c_stats(tm["pipeline"], cfg.c_reps))
        self._record("c_pipeline_estimate", "8e", "per evaluation",
                     "flexjac_pipeline with the estimate (7 values) too",
                     err_of(c["J_pipeline"], slice(0, rows_c)), **_c_stats(tm["pipeline_est"], cfg.c_reps))
        self._record("c_rows_loop", "8f", "per evaluation",
                     "flexjac_batch_flexion_jacobian_rows from C: the SIMD loop on (N, 3) pose rows, J "
                     "into (N, 2, 2) rows (the loop row 5 runs)", err_of(c["J_rows"], slice(0, rows_c)),
                     **_c_stats(tm["rows"], cfg.c_reps))
        self._record("c_batch_loop_big", "8g", "per evaluation",
                     f"row 8b over {cfg.c_big} rows (the rows tiled): inputs and outputs beyond the "
                     "caches", err_of(c["J_batch"], slice(0, rows_c)),
                     **_c_stats(tm["batch_big"], cfg.c_reps))
        self._floor(manifest_ops=model.backend.manifest.get("batch", {}).get("operations", {}), say=say)

        self._servo(model, say)

        manifest = model.backend.manifest
        results = {
            "config": {**asdict(cfg), "tol": TOL, "timer_overhead_ns": overhead,
                       "reference_vs_golden_30_digits": ref_err},
            "machine": report.machine(), "versions": report.versions(),
            "backend": {"kind": model.backend.kind, "scalar_extension": model.backend.detail,
                        "batch_extension": getattr(ext, "__file__", None),
                        "batch_min_rows": _batch_build.MIN_ROWS,
                        "simd_copies": report.simd_copies()},
            "operations": {
                "scalar_pipeline_casadi_instructions": next(
                    f["operations"] for f in manifest["functions"] if f["name"] == "flexion_jacobian"),
                "batch_loop_sympy_ops": manifest.get("batch", {}).get("operations"),
                "batch_loop_code": _kernel_code(ext) if ext is not None else None},
            "methods": self.methods,
        }
        report.evaluate(results)
        results["failures"] = self.failures
        results["ok"] = not self.failures
        results["seconds"] = time.perf_counter() - t_start
        return results


    def _floor(self, manifest_ops: dict, say) -> None:
        """Row 8h: the SIMD loop's floor on this CPU (benchmarks.floor): its operations at the
        measured vector costs, and the memory stream of a c_big-row batch."""
        from benchmarks import floor

        ops = manifest_ops.get("flexjac_batch_flexion_jacobian")
        if not ops:
            return
        say("the floor (vector costs of tan, sqrt, div, a flop; the memory stream):")
        costs = floor.measure(stream_n=self.cfg.c_big, reps=max(3, min(11, self.cfg.c_reps)))
        f = floor.of_loop(costs, ops)
        self._record("simd_floor", "8h", "per configuration",
                     f"the loop's {ops['total']} operations at this CPU's vector costs ({costs['command']}): "
                     f"tan {costs['tan_ns']:.3f}, sqrt {costs['sqrt_ns']:.3f}, div {costs['div_ns']:.3f}, "
                     f"a multiply or add {costs['flop_ns']:.4f} ns per element; median = compute floor",
                     0.0, median_ns=f["compute_ns"], p99_ns=f["compute_ns"], samples=costs["reps"],
                     costs=costs, **{k: v for k, v in f.items() if k != "operations"})
        stream = max(f["compute_ns"], f["stream_ns"])
        self._record("simd_floor_big", "8i", "per configuration",
                     f"the floor over {self.cfg.c_big} rows: the larger of the compute floor and the "
                     f"memory stream (6 float64 read, 4 float64 + 1 int32 written per row: "
                     f"{f['stream_ns']:.2f} ns)", 0.0, median_ns=stream, p99_ns=stream,
                     samples=costs["reps"])

    def _workers(self, fn, work, say) -> None:
        """Row 5e: the planar batch of ``n_workers`` rows (the bench's rows tiled) with one worker
        per CPU the process may use, against one worker, both by wall time (kept only where not
        pre-empted)."""
        from benchmarks.workload import max_rel_error

        cfg = self.cfg
        reps = -(-cfg.n_workers // len(work))
        W, T = (np.ascontiguousarray(np.tile(a, (reps, 1))[:cfg.n_workers]) for a in (work.wrist, work.tip))
        k = len(cfg.allowed_cpus or (0,))
        say(f"workers: {cfg.n_workers} rows, 1 against {k} threads (wall time, pre-empted samples retaken):")
        want = fn(W[:len(work)], T[:len(work)], work.length)
        got = fn(W, T, work.length, workers=k)
        err = max_rel_error(got[:len(work)], want) if len(got) == len(W) else float("inf")
        workers_row(self, "flexjac_batch_workers", "5e", fn, (W, T, work.length), k, err,
                    f"flexjac.flexion_jacobian(W, T, L, workers={k}), N = {cfg.n_workers}: one "
                    "thread per CPU the process may use (the bench's pin widened for the call)")

    def _servo(self, model, say) -> None:
        """examples/c/servo_loop.c: each step's time, and its last step against
        flexjac.controller_step (and the loop converged), when the checkout has it."""
        import flexjac
        from benchmarks import servo
        from benchmarks.workload import max_rel_error

        if servo.source() is None:
            say("servo loop: examples/c/servo_loop.c not in this installation: row skipped")
            return
        steps = self.cfg.servo_steps
        say(f"servo loop ({steps} steps, examples/c/servo_loop.c):")
        sv = servo.run(model.backend.folder, steps)
        last = sv["last"]
        want = flexjac.controller_step(last["wrist"], last["tip"], last["target"], sv["length_m"],
                                       port_hint=sv["port_m"])
        err = max_rel_error(np.array([last["step"]]), np.array([want]))
        if not (sv["converged"] and sv["exit_code"] == 0):
            err = float("inf")
            self.failures.append(f"servo_loop_c: did not converge: {sv['report']}")
        self._record("servo_loop_c", "9e", "per step",
                     f"examples/c/servo_loop.c ({sv['command']}): 1 kHz loop skeleton, free-running, "
                     "flexjac_step + command per step timed alone (clock_gettime), plant = "
                     "flexjac_forward_port_force; median = p50; its last step against "
                     "flexjac.controller_step", err, median_ns=float(sv["p50_ns"]),
                     p99_ns=float(sv["p99_ns"]), max_ns=float(sv["max_ns"]),
                     mean_ns=sv["mean_ns"], samples=steps,
                     converged_at_step=sv["converged_at_step"],
                     max_error_second_half_m=sv["max_error_second_half_m"])


def _c_stats(t: dict, samples: int) -> dict:
    out = {"median_ns": t["median_ns"], "p99_ns": t["p99_ns"], "samples": samples}
    if "wall_median_ns" in t:  # a pass of the harness: its CPU time is the figure
        out.update(clock="thread CPU time", wall_median_ns=t["wall_median_ns"],
                   cpu_over_wall={"median": t["cpu_over_wall"]})
    return out


def run(cfg: Config | None = None, progress=None) -> dict:
    """Run the bench (see the module docstring); returns the results dict."""
    return Bench(cfg or Config(), progress).run()


def pin_to_one_core(cpu: int | None = None) -> int | None:
    """Pin every thread of this process to one CPU (the last allowed one by default)."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    allowed = sorted(os.sched_getaffinity(0))
    cpu = allowed[-1] if cpu is None else cpu
    tids = [int(t) for t in os.listdir("/proc/self/task")] if os.path.isdir("/proc/self/task") else [0]
    for tid in tids:
        try:
            os.sched_setaffinity(tid, {cpu})
        except OSError:
            pass
    return cpu
