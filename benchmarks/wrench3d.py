"""The 3-D wrench rows of the bench: the 6-axis wrist F/T sensor's inversion from the 6-DoF wrist
pose, the wrench (world frame), the calibrated port and EI to the 3x3 J and the tip pose
(:func:`flexjac.estimate_from_wrench_3d`, generated/wrench/c/flexjac_wrench3d_batch.c).

15. ``wrench3d_single``: ``flexjac.estimate_from_wrench_3d(w, f, p, L, EI)``, (7,), (6,), (3,)
    float64 arrays (the one-row function, the WrenchEstimate3D made in C);
16. ``wrench3d_batch``: the same over ``n_wrench`` rows (N, 7), (N, 6), one port (3,) (the SIMD
    loop), per configuration.

Compared with rows 12 and 13 (the 3-D pose pipeline, same run).  The configurations: the 3-D
rows' bent shafts (:func:`benchmarks.threed.configurations`, poses of the generated forward
model), their port from :func:`flexjac.estimate_3d` and their wrench from the pinned statics
written here (R_w n - f_ax e, R_w = EI c (L - a)/L; derive/threed/beam.py's balance).  The
reference is the single call on every checked row; its tip must be the workload's tip (the
inversion is exact on the model).  Compared per row: J (9) and the tip position (3).
"""

from __future__ import annotations

import functools

import numpy as np

#: Nominal EI of the bench's shaft, N m^2 (benchmarks.wrench's).
EI = 1.15
#: (method, quantity, op, bound): issue 26's targets for the 3-D wrench (report.TARGETS adds them).
TARGETS = (
    ("wrench3d_single", "median_ns", "<=", 2000.0),
    ("wrench3d_batch", "median_ns", "<=", 100.0),
)
BASELINES = {
    "wrench3d_single": ("threed_single",),
    "wrench3d_batch": ("threed_batch",),
}


def workload(n: int, seed: int = 2026):
    """(wrist (n, 7), wrench (n, 6), port (3,), tip (n, 7), L): one port, n bent shafts through it."""
    import flexjac

    rng = np.random.default_rng(seed)
    L = 0.355
    port = np.array([0.01, -0.02, 0.03])
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    wrist = port - rng.uniform(0.3, 0.7, (n, 1)) * L * u
    load = rng.normal(size=(n, 3))
    c = rng.choice([-1.0, 1.0], n) * rng.uniform(0.5, 8.0, n)
    fw = flexjac.forward_3d(wrist, port, load, c, L, wrist_roll=rng.uniform(-np.pi, np.pi, n))
    est = flexjac.estimate_3d(fw.wrist_pose, fw.tip_pose, L)
    a, cp = est.port_arc_length, est.port_force_over_ei
    axial = rng.uniform(-1.0, 1.0, n)
    force = (EI * cp * (L - a) / L)[:, None] * est.in_plane_normal - axial[:, None] * est.chord_direction
    wrench = np.ascontiguousarray(np.c_[force, np.zeros((n, 3))])
    return np.ascontiguousarray(fw.wrist_pose), wrench, port, fw.tip_pose, L


def _of_estimate(est) -> np.ndarray:
    return np.c_[np.asarray(est.jacobian).reshape(-1, 9), np.asarray(est.tip_pose).reshape(-1, 7)[:, :3]]


def run(bench, overhead: float, say) -> None:
    """Check and time the 3-D wrench rows; records them on ``bench``."""
    import flexjac
    from benchmarks import ROUNDS, interleaved, time_batch, time_calls
    from benchmarks.workload import max_rel_error

    cfg = bench.cfg
    n = min(cfg.n_wrench, cfg.n_batch)  # a tiny run's rows are few
    wrist, wrench, port, tip, L = workload(n)
    m = min(cfg.n_check, n)
    ref = np.array([np.ravel(_of_estimate(flexjac.estimate_from_wrench_3d(wrist[i], wrench[i], port, L, EI)))
                    for i in range(m)])
    tip_err = max_rel_error(ref[:, 9:], tip[:m, :3])
    if not tip_err <= 1e-9:
        bench.failures.append(f"the 3-D wrench inversion's tip differs from the workload's: {tip_err:.3g}")
    P = min(cfg.n_pool, m)
    pool = [(wrist[i].copy(), wrench[i].copy(), port.copy(), L, EI) for i in range(P)]
    say(f"3-D wrench inversion, single calls ({P} configurations, EI = {EI} N m^2):")
    err = max_rel_error(np.array([np.ravel(_of_estimate(flexjac.estimate_from_wrench_3d(*a)))
                                  for a in pool]), ref[:P])
    per_round = max(cfg.calls.get("wrench3d_single", 50_000) // ROUNDS, 1)
    timed = interleaved({"wrench3d_single": functools.partial(
        time_calls, flexjac.estimate_from_wrench_3d, pool, per_round)}, ROUNDS) if err <= 1e-9 else {}
    samples = timed["wrench3d_single"] - overhead if timed else None
    bench._record("wrench3d_single", "15", "per call",
                  "flexjac.estimate_from_wrench_3d(w, f, p, L, EI), (7,), (6,), (3,) arrays", err, samples)
    say(f"3-D wrench inversion, a batch of {n} (the call timed whole, per configuration):")
    args = (wrist, wrench, port, L, EI)
    err = max_rel_error(_of_estimate(flexjac.estimate_from_wrench_3d(*args))[:m], ref)
    reps = cfg.batch_reps.get("wrench3d_batch", 11)
    timed = interleaved({"wrench3d_batch": functools.partial(time_batch, flexjac.estimate_from_wrench_3d,
                                                             args, 1, warm=False)},
                        reps, {"wrench3d_batch": reps}) if err <= 1e-9 else {}
    bench._record("wrench3d_batch", "16", "per configuration",
                  f"flexjac.estimate_from_wrench_3d(W, F, p, L, EI), (N, 7), (N, 6), (3,), N = {n}",
                  err, timed.get("wrench3d_batch"), n)
