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

    cas_map = cas_f.map(n)

    def casadi_map(w, f, p, length, ei):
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
         "Function.map(N) of the CasADi pinned_inversion"),
        ("wrench_batch_evaluate", "11c", evaluate_batch, evaluate_batch,
         "the compiled pinned_inversion alone over the rows (Backend.evaluate)"),
    ]
    say(f"wrench inversion, batches of {n} (each call timed whole, per configuration):")
    args = (wrist, force, port, L, EI)
    errs = {name: max_rel_error(fn(*args), ref) for name, _, fn, _, _ in batches}
    reps = {name: cfg.batch_reps[name] for name, *_ in batches}
    timed = interleaved({name: functools.partial(time_batch, fn, args, 1, warm=False)
                         for name, _, _, fn, _ in batches if errs[name] <= 1e-9},
                        max(reps.values()), reps)
    for name, label, _, _, how in batches:
        bench._record(name, label, "per configuration", how, errs[name], timed.get(name), n)
