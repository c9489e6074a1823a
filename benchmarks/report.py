"""Machine and versions, targets, the results table and JSON."""

from __future__ import annotations

import os
import platform
import subprocess
import sys

import numpy as np

#: The bench's targets: (method, quantity, op, bound).  "ratio:X" is X's median over this
#: method's median, i.e. how many times faster than X; "over:X" the inverse, this method's
#: median over X's (how many times X's time it takes).
TARGETS = (
    ("flexjac_single", "median_ns", "<=", 1000.0),
    ("flexjac_single", "ratio:casadi_single", ">=", 20.0),
    ("flexjac_single", "ratio:math_single", ">=", 4.0),
    ("flexjac_batch", "median_ns", "<=", 30.0),
    ("flexjac_batch", "ratio:numpy_batch", ">=", 5.0),
    ("flexjac_batch", "ratio:casadi_map", ">=", 30.0),
    ("c_scalar", "median_ns", "<=", 120.0),
    ("controller_step_python", "median_ns", "<=", 2000.0),
    ("controller_step_python", "p99_ns", "<=", 10000.0),
    ("controller_step_c", "median_ns", "<=", 200.0),
    # the same two targets on the other generated C (flexjac_batch.c's one-configuration function)
    ("c_one", "median_ns", "<=", 120.0),
    ("controller_step_c_one", "median_ns", "<=", 200.0),
    # the inputs as users write them cost little more than float64 arrays
    ("flexjac_single", "ratio:flexjac_single_lists", "<=", 3.0),
    ("flexjac_single", "ratio:flexjac_single_hint_list", "<=", 1.2),
    ("flexjac_single", "ratio:flexjac_single_info", "<=", 3.0),
    ("flexjac_batch", "ratio:flexjac_batch_sliced", "<=", 1.3),
    ("flexjac_batch", "ratio:flexjac_batch_info", "<=", 3.0),
    # the wrench inversion as thin as the rest (<= 1 us a call, <= 60 ns a row: at
    # most 3x the planar rows of the same run; the CasADi ratios of the pose pipeline's targets)
    ("wrench_single", "median_ns", "<=", 1000.0),
    ("wrench_single", "ratio:flexjac_single", ">=", 0.33),
    ("wrench_batch", "median_ns", "<=", 60.0),
    ("wrench_batch", "ratio:flexjac_batch", ">=", 0.33),
    ("wrench_single", "ratio:casadi_wrench_single", ">=", 20.0),
    ("wrench_batch", "ratio:casadi_wrench_map", ">=", 30.0),
    # the large batch from Python at the C loop's speed, the loop near the machine's floor,
    # both cores, the scalar C path (docs/performance.md, "Close to the machine's limit")
    ("flexjac_batch", "over:c_batch_loop", "<=", 1.3),
    ("c_batch_loop", "over:simd_floor", "<=", 2.0),
    ("c_batch_loop_big", "over:simd_floor_big", "<=", 2.0),
    ("flexjac_batch_workers", "speedup", ">=", 1.8),
    ("c_scalar", "median_ns", "<=", 50.0),
    ("c_pipeline", "median_ns", "<=", 50.0),
)

#: Which baselines each method's ratios are taken against.
BASELINES = {
    "flexjac_single": ("casadi_single", "math_single", "lambdify_single", "flexjac_single_lists",
                       "flexjac_single_hint_list", "flexjac_single_info"),
    "flexjac_batch": ("numpy_batch", "casadi_map", "flexjac_batch_scalar_path", "c_scalar",
                      "flexjac_batch_sliced", "flexjac_batch_info", "c_batch_loop", "c_rows_loop",
                      "c_batch_loop_big"),
    "c_batch_loop": ("c_scalar", "simd_floor"),
    "c_batch_loop_big": ("simd_floor_big",),
    "c_pipeline": ("c_scalar",),
    "c_one": ("c_scalar",),
    "controller_step_python": ("math_controller_step",),
    "controller_step_c_one": ("controller_step_c",),
    "wrench_single": ("casadi_wrench_single", "flexjac_single", "wrench_single_evaluate"),
    "wrench_batch": ("casadi_wrench_map", "flexjac_batch", "wrench_batch_evaluate"),
}
# the 3-D rows' targets and baselines, defined with them (benchmarks.threed)
from benchmarks.threed import BASELINES as _THREED_BASELINES  # noqa: E402
from benchmarks.threed import TARGETS as _THREED_TARGETS  # noqa: E402
from benchmarks.wrench3d import BASELINES as _WRENCH3D_BASELINES  # noqa: E402
from benchmarks.wrench3d import TARGETS as _WRENCH3D_TARGETS  # noqa: E402

TARGETS += _THREED_TARGETS + _WRENCH3D_TARGETS
BASELINES.update(_THREED_BASELINES)
BASELINES.update(_WRENCH3D_BASELINES)


def machine() -> dict:
    """CPU model (from /proc/cpuinfo), cores, the bench's CPU affinity, OS."""
    model, flags = "", ""
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name") and not model:
                    model = line.split(":", 1)[1].strip()
                if line.startswith("flags") and not flags:
                    flags = line.split(":", 1)[1]
    except OSError:
        pass
    simd = [f for f in ("sse4_2", "avx", "avx2", "fma", "avx512f", "avx512dq", "avx512vl")
            if f in flags.split()]
    mhz = None
    try:
        with open("/proc/cpuinfo") as fh:
            mhz = next(float(ln.split(":")[1]) for ln in fh if ln.startswith("cpu MHz"))
    except (OSError, StopIteration, ValueError):
        pass
    return {"cpu": model or platform.processor() or "unknown", "cores": os.cpu_count(),
            "cpu_mhz": mhz, "simd": simd,
            "affinity": sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
            "platform": platform.platform(), "load_average": _loadavg()}


def _loadavg():
    try:
        return list(os.getloadavg())
    except OSError:
        return None


def versions() -> dict:
    """python, numpy, casadi, sympy, gcc, glibc, flexjac."""
    import casadi

    import flexjac
    from flexjac._runtime.build import find_compiler

    out = {"python": platform.python_version(), "numpy": np.__version__,
           "casadi": casadi.__version__, "flexjac": flexjac.__version__,
           "glibc": "-".join(platform.libc_ver())}
    try:
        import sympy

        out["sympy"] = sympy.__version__
    except ImportError:
        out["sympy"] = None
    try:
        cc = find_compiler()
        out["cc"] = cc
        out["gcc"] = subprocess.run([*cc.split(), "--version"], capture_output=True, text=True,
                                    timeout=30).stdout.splitlines()[0]
    except Exception:  # noqa: BLE001  (a version string is informative only)
        out["gcc"] = None
    out["executable"] = sys.executable
    return out


def summarize(samples_ns, n_work: int = 1) -> dict:
    """median, p99, min, mean (ns per unit of work) and the number of samples; for
    :class:`benchmarks.timing.Samples` also the clock of the figure, the wall-clock median,
    the CPU/wall of the samples (or rounds) and the load average they met."""
    s = np.asarray(samples_ns, dtype=float) / n_work
    out = {"median_ns": float(np.median(s)), "p99_ns": float(np.percentile(s, 99)),
           "min_ns": float(s.min()), "mean_ns": float(s.mean()), "samples": int(s.size)}
    wall, cpu, load = (getattr(samples_ns, k, None) for k in ("wall", "cpu", "load"))
    if wall is not None and len(wall):
        out["clock"] = samples_ns.clock
        if len(wall) == len(s):  # one entry per sample (a batch), else one per round
            out["wall_median_ns"] = float(np.median(wall) / n_work)
        ratio = cpu / np.maximum(wall, 1.0)
        out["cpu_over_wall"] = {"median": float(np.median(ratio)), "min": float(ratio.min())}
        if np.isfinite(load).any():
            out["load"] = {"min": float(np.nanmin(load)), "max": float(np.nanmax(load))}
    return out


def evaluate(results: dict) -> list[dict]:
    """Ratios against the baselines and the targets' pass/fail (in place, and as a list)."""
    methods = results["methods"]
    for name, bases in BASELINES.items():
        m = methods.get(name)
        if not m or "median_ns" not in m:
            continue
        m["ratios"] = {b: methods[b]["median_ns"] / m["median_ns"] for b in bases
                       if b in methods and "median_ns" in methods[b]}
    for name, qty, _, _ in TARGETS:  # "over:X" targets: this method's median over X's
        m, base = methods.get(name), qty.split(":", 1)[1] if qty.startswith("over:") else None
        if base and m and "median_ns" in m and "median_ns" in methods.get(base, {}):
            m.setdefault("over", {})[base] = m["median_ns"] / methods[base]["median_ns"]
    checks = []
    for name, qty, op, bound in TARGETS:
        m = methods.get(name, {})
        if qty.startswith("ratio:"):
            value = m.get("ratios", {}).get(qty.split(":", 1)[1])
        elif qty.startswith("over:"):
            value = m.get("over", {}).get(qty.split(":", 1)[1])
        else:
            value = m.get(qty)
        ok = None if value is None else (value <= bound if op == "<=" else value >= bound)
        if value is None:
            margin = None
        elif op == "<=":
            margin = bound / value  # > 1: headroom; < 1: missed by that factor
        else:
            margin = value / bound
        entry = {"method": name, "quantity": qty, "target": f"{op} {bound:g}", "value": value,
                 "pass": ok, "margin": margin}
        checks.append(entry)
        m.setdefault("targets", []).append(entry)
    results["targets"] = checks
    return checks


def _fmt_ns(v) -> str:
    if v is None:
        return "-"
    if v >= 1e6:
        return f"{v / 1e6:.2f} ms"
    if v >= 1e3:
        return f"{v / 1e3:.2f} µs"
    return f"{v:.1f} ns"


def table(results: dict) -> str:
    """The markdown table the bench prints (and docs/performance.md quotes)."""
    rows = ["| # | method | unit | median | p99 | samples | clock | wall median | CPU/wall | load "
            "| x faster than | correct (max rel. err.) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for name, m in results["methods"].items():
        ratios = ", ".join(f"{b}: {r:.1f}x" for b, r in m.get("ratios", {}).items())
        if m.get("workers"):
            speed = m.get("speedup")
            ratios = (f"1 worker: {speed:.2f}x" if speed else "1 worker: not judged (pre-empted)") + (
                f", {ratios}" if ratios else "")
        err = m.get("max_rel_error")
        ok = "-" if err is None else (f"yes ({err:.1e})" if m.get("correct") else f"NO ({err:.1e})")
        clock = {"thread CPU time": "CPU"}.get(m.get("clock", ""), "wall" if m.get("clock") else "-")
        cw = m.get("cpu_over_wall", {}).get("median")
        load = m.get("load", {}).get("max")
        rows.append(f"| {m.get('label', '')} | {name} | {m.get('unit', '')} | "
                    f"{_fmt_ns(m.get('median_ns'))} | {_fmt_ns(m.get('p99_ns'))} | "
                    f"{m.get('samples', '-')} | {clock} | {_fmt_ns(m.get('wall_median_ns'))} | "
                    f"{'-' if cw is None else f'{cw:.2f}'} | {'-' if load is None else f'{load:.1f}'} | "
                    f"{ratios} | {ok} |")
    rows += ["", "| target | value | pass | margin |", "| --- | --- | --- | --- |"]
    for t in results.get("targets", []):
        v = t["value"]
        ratio = t["quantity"].startswith(("ratio", "over")) or t["quantity"] == "speedup"
        val = "-" if v is None else (f"{v:.2f}x" if ratio else _fmt_ns(v))
        status = {True: "pass", False: "MISS", None: "not measured"}[t["pass"]]
        margin = "-" if t["margin"] is None else f"{t['margin']:.2f}"
        rows.append(f"| {t['method']} {t['quantity']} {t['target']} | {val} | {status} | {margin} |")
    return "\n".join(rows)


def simd_copies() -> dict:
    """Which per-CPU copy of each SIMD loop ran (the batch rows' figures depend on it: the
    AVX-512 copy of a loop is markedly faster than its AVX2 copy; docs/performance.md)."""
    import importlib

    out = {}
    for name, module in (("planar", "flexjac._batch"), ("threed", "flexjac._threed"),
                         ("wrench", "flexjac._wrench_fast")):
        try:
            out[name] = importlib.import_module(module).variant
        except ImportError:
            out[name] = None
    return out


def header(results: dict) -> str:
    m, v = results["machine"], results["versions"]
    copies = results.get("backend", {}).get("simd_copies") or {}
    return (f"flexjac bench: {m['cpu']}, {m['cores']} cores ({', '.join(m['simd'])}), pinned to CPU "
            f"{results['config'].get('pinned_cpu')}; SIMD copies "
            f"{', '.join(f'{k} {c}' for k, c in copies.items()) or 'unknown'}; "
            f"Python {v['python']}, numpy {v['numpy']}, "
            f"CasADi {v['casadi']}, SymPy {v['sympy']}, {v['gcc']}, glibc {v['glibc']}; "
            f"load average before {m['load_average']}")
