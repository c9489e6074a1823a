"""The bench runs (on a tiny size) and its correctness checks pass.  Nothing here asserts
a speed: timings of a tiny run on a shared machine mean nothing."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import flexjac
from benchmarks import baselines, report
from benchmarks.workload import Reference, bent_configurations, max_rel_error

EXPECTED = {"flexjac_single", "casadi_single", "math_single", "lambdify_single", "flexjac_batch",
            "flexjac_single_lists", "flexjac_single_hint_list", "flexjac_single_info",
            "flexjac_batch_sliced", "flexjac_batch_info",
            "numpy_batch", "casadi_map", "flexjac_batch_scalar_path", "c_scalar", "c_batch_loop",
            "controller_step_python", "math_controller_step", "controller_step_c", "c_one",
            "controller_step_c_one", "servo_loop_c",
            "wrench_single", "casadi_wrench_single", "wrench_single_evaluate", "wrench_batch",
            "casadi_wrench_map", "wrench_batch_evaluate", "wrench3d_single", "wrench3d_batch",
            "threed_single", "casadi_threed_single", "threed_single_info", "threed_batch",
            "numpy_threed_batch",
            "casadi_threed_map", "c_threed_scalar", "threed_batch_workers",
            "threed_batch_out", "flexjac_batch_workers", "c_pipeline", "c_pipeline_estimate",
            "c_rows_loop", "c_batch_loop_big", "simd_floor", "simd_floor_big", "c_wrench_scalar"}


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "results.json"
    env = dict(os.environ)
    env.pop("FLEXJAC_BENCH_CHILD", None)
    proc = subprocess.run([sys.executable, "-m", "benchmarks", "--tiny", "--out", str(out)],
                          capture_output=True, text=True, env=env, timeout=600)
    return proc, out


def test_tiny_bench_runs_and_every_answer_is_checked(tiny_run):
    proc, out = tiny_run
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads(out.read_text())
    assert res["ok"] and not res["failures"]
    assert set(res["methods"]) == EXPECTED
    for name, m in res["methods"].items():
        assert m["correct"] and m["max_rel_error"] <= 1e-9, name
        assert m["median_ns"] > 0 and m["p99_ns"] >= m["median_ns"] * 0.999, name
    assert res["config"]["reference_vs_golden_30_digits"] < 1e-12
    assert len(res["targets"]) == len(report.TARGETS)
    for t in res["targets"]:  # each verdict is its value against its bound (docs/performance.md)
        m = res["methods"][t["method"]]
        if t["quantity"].startswith("ratio:"):  # a ratio is the baseline's median over the method's
            base = t["quantity"].split(":", 1)[1]
            value = res["methods"][base]["median_ns"] / m["median_ns"]
        elif t["quantity"].startswith("over:"):  # ... and "over" the method's over the baseline's
            base = t["quantity"].split(":", 1)[1]
            value = m["median_ns"] / res["methods"][base]["median_ns"]
        elif t["quantity"] == "speedup" and m["speedup"] is None:  # too few clean samples
            assert t["pass"] is None and t["value"] is None
            continue
        else:
            value = m[t["quantity"]]
        assert t["value"] == pytest.approx(value, rel=1e-12), t
        op, bound = t["target"].split()
        assert t["pass"] is (value <= float(bound) if op == "<=" else value >= float(bound)), t
        assert t["margin"] == pytest.approx(float(bound) / value if op == "<=" else value / float(bound))
    for key in ("cpu", "cores", "affinity"):
        assert key in res["machine"]
    assert len(res["machine"]["affinity"]) == 1  # pinned to one core
    for key in ("python", "numpy", "casadi", "gcc"):
        assert res["versions"][key]
    assert "| flexjac_single |" in proc.stdout and "| target |" in proc.stdout
    # the batch rows' figures depend on the SIMD copy that ran: the results and the header say which
    import flexjac._threed

    assert res["backend"]["simd_copies"]["threed"] == flexjac._threed.variant
    assert f"threed {flexjac._threed.variant}" in proc.stdout


def test_a_wrong_answer_fails_the_bench(monkeypatch):
    """A fast wrong answer is reported as wrong and never timed."""
    import benchmarks as bench

    monkeypatch.setattr(baselines, "numpy_batch", lambda w, t, L: np.zeros((len(w), 2, 2)))
    cfg = bench.Config.tiny()
    b = bench.Bench(cfg)
    res = b.run()
    assert not res["ok"]
    assert any("numpy_batch" in f for f in res["failures"])
    assert not res["methods"]["numpy_batch"]["correct"]
    assert "median_ns" not in res["methods"]["numpy_batch"]


def test_baselines_compute_the_same_jacobian():
    """The bench's reference reproduces the 30-digit golden vectors, and every baseline
    (the paper's formulas in math and numpy, the public API) agrees with it."""
    w = bent_configurations(40, seed=3)
    ref = Reference(w, flexjac.paper_model())
    assert ref.golden_error(ref.scalar) < 1e-12
    assert ref.golden_error(baselines.math_single) < 1e-11
    J = ref.float64()
    single = np.array([baselines.math_single(w.wrist[i], w.tip[i], w.length) for i in range(len(w))])
    assert max_rel_error(single, J) < 1e-11
    assert max_rel_error(baselines.numpy_batch(w.wrist, w.tip, w.length), J) < 1e-11
    assert max_rel_error(flexjac.flexion_jacobian(w.wrist, w.tip, w.length), J) < 1e-11
    step = baselines.math_controller_step(w.wrist[0], w.tip[0], w.target[0], w.length)
    assert np.allclose(step, flexjac.controller_step(w.wrist[0], w.tip[0], w.target[0], w.length),
                       rtol=1e-10, atol=0)


def test_workload_is_the_model_exactly():
    """The bench's configurations are eq. (1)-(2) shapes: the estimate recovers a and F_p/EI."""
    w = bent_configurations(500, seed=8)
    est = flexjac.estimate(w.wrist, w.tip, w.length)
    assert np.allclose(est.port_arc_length, w.port_arc_length, rtol=1e-9)
    assert np.allclose(est.port_force_over_ei, w.port_force_over_ei, rtol=1e-7)


def test_targets_and_ratios_are_evaluated():
    res = {"methods": {"flexjac_single": {"median_ns": 500.0, "p99_ns": 600.0},
                       "casadi_single": {"median_ns": 20000.0}, "math_single": {"median_ns": 1000.0}}}
    checks = report.evaluate(res)
    by = {(c["method"], c["quantity"]): c for c in checks}
    assert by[("flexjac_single", "median_ns")]["pass"] is True
    assert by[("flexjac_single", "ratio:casadi_single")]["value"] == pytest.approx(40.0)
    assert by[("flexjac_single", "ratio:math_single")]["pass"] is False  # 2x < 4x
    assert by[("flexjac_single", "ratio:math_single")]["margin"] == pytest.approx(0.5)
    assert by[("flexjac_batch", "median_ns")]["pass"] is None  # not measured
    assert "MISS" in report.table({**res, "machine": {}, "versions": {}})
