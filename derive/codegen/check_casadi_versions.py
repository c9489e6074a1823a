"""Check that the emitted CasADi source rebuilds every function on other CasADi versions.

``python -m derive.codegen.check_casadi_versions [VERSIONS...]`` writes the module
from :func:`derive.codegen.emit_casadi.emit` for the catalogue (plus a function using
every supported op) and golden inputs/outputs computed with the installed
CasADi to a temp dir, then for each version (default: the latest patch of
3.6, 3.7 and 3.8 on the package index) makes a throwaway venv under /tmp,
installs ``casadi==X numpy``, rebuilds every function there and compares.
It also tries to load the shipped generated/paper/casadi/*.casadi files there, the
cross-version failure that motivates the emitted source.  Exit status is
non-zero when any version fails to rebuild or to reproduce the outputs.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

from .emit_casadi import emit, op_coverage_function

ROOT = Path(__file__).resolve().parents[2]
SERIALIZED = ROOT / "generated" / "paper" / "casadi"
SERIES = ("3.6", "3.7", "3.8")
REL_TOL = 1e-14
MODULE = "flexjac_casadi_source.py"
_L = 0.355


def plausible_inputs(f: ca.Function, n: int, seed: int) -> list[np.ndarray]:
    """n random points for f's inputs, each input an (n, nnz) array at the scale of the instrument.

    Positions ~0.1 m, angles ~0.1 rad, length 0.355 m, forces over EI ~5 1/m^2,
    Jacobians near identity; effect params (q, beta, kappa, 1/k) neutral
    (0, 0, 1, 0) at every other point.  One point in ten has a zero force, to
    reach the branches that guard it.
    """
    rng = np.random.default_rng(seed)
    u = rng.uniform
    zero_force = (np.arange(n) % 10 == 3)[:, None]
    wrist = np.c_[u(-0.1, 0.1, (n, 2)), u(-0.1, 0.1, n)]
    sampler = {
        "wrist_pose": lambda: wrist,
        "tip_pose": lambda: np.c_[wrist[:, :2] + np.c_[u(0.2, 0.3, n), u(-0.05, 0.05, n)], u(-0.3, 0.3, n)],
        "length": lambda: np.full((n, 1), _L),
        "wrist_position": lambda: wrist[:, :2],
        "port_position": lambda: wrist[:, :2] + np.c_[u(0.05, 0.25, n), u(-0.03, 0.03, n)],
        "port_arc_length": lambda: u(0.05, 0.3, (n, 1)),
        "force_over_ei": lambda: np.where(zero_force, 0.0, u(-5, 5, (n, 1))),
        "port_force_over_ei": lambda: np.where(zero_force, 0.0, u(-5, 5, (n, 1))),
        "tip_force": lambda: np.where(zero_force, 0.0, u(-1, 1, (n, 2))),
        "ei": lambda: u(0.1, 0.3, (n, 1)),
        "x_m": lambda: u(0, _L, (n, 1)),
        "j_true": lambda: np.eye(2).ravel() + rng.normal(0, 0.3, (n, 4)),
        "j_est": lambda: np.eye(2).ravel() + rng.normal(0, 0.3, (n, 4)),
        "params": lambda: np.where((np.arange(n) % 2 == 0)[:, None], [0.0, 0.0, 1.0, 0.0],
                                   np.c_[u(-2, 2, n), u(-0.05, 0.05, n), u(0.9, 1.1, n), u(0, 0.01, n)]),
        "x": lambda: u(0.01, 0.99, (n, 1)),
        "y": lambda: u(1.01, 1.99, (n, 1)),
    }
    out = []
    for i in range(f.n_in()):
        name, width = f.name_in(i), f.nnz_in(i)
        value = sampler[name]() if name in sampler else u(-0.1, 0.1, (n, width))
        out.append(np.ascontiguousarray(np.broadcast_to(value, (n, width)), dtype=float))
    return out


def evaluate(f: ca.Function, inputs: list[np.ndarray]) -> list[np.ndarray]:
    """f at each row of inputs: one (n, nnz_out) array per output (nonzeros column-major)."""
    n = inputs[0].shape[0]
    res = f.map(n)(*[ca.DM(x.T) for x in inputs])
    res = res if isinstance(res, (list, tuple)) else [res]
    return [np.array(r.full()).T for r in res]


def latest_patches(series: tuple[str, ...] = SERIES) -> list[str]:
    """The newest casadi release of each series on the package index, for this Python."""
    text = subprocess.run([sys.executable, "-m", "pip", "index", "versions", "casadi"],
                          capture_output=True, text=True, check=True).stdout
    match = re.search(r"Available versions: (.*)", text)
    if not match:
        raise RuntimeError(f"cannot read `pip index versions casadi`:\n{text}")
    available = [v.strip() for v in match.group(1).split(",")]
    key = lambda v: tuple(int(p) for p in v.split("."))  # noqa: E731
    return [max((v for v in available if v.startswith(s + ".")), key=key) for s in series
            if any(v.startswith(s + ".") for v in available)]


def write_bundle(out: Path, n: int = 200, seed: int = 2026) -> list[ca.Function]:
    """Emitted module, golden data (golden.json) and child script in out; returns the functions."""
    from ..planar.functions import catalogue

    funcs = [spec.casadi("flexjac_") for spec in catalogue()] + [op_coverage_function()]
    (out / MODULE).write_text(emit(funcs, f"Cross-version check bundle, emitted by CasADi {ca.__version__}"))
    golden = {}
    for k, f in enumerate(funcs):
        inputs = plausible_inputs(f, n, seed + k)
        golden[f.name()] = {
            "name_in": f.name_in(), "name_out": f.name_out(), "operations": f.n_instructions(),
            "size_in": [list(f.size_in(i)) for i in range(f.n_in())],
            "size_out": [list(f.size_out(i)) for i in range(f.n_out())],
            "inputs": [x.tolist() for x in inputs],
            "outputs": [y.tolist() for y in evaluate(f, inputs)],
        }
    (out / "golden.json").write_text(json.dumps({"casadi": ca.__version__, "rel_tol": REL_TOL,
                                                 "functions": golden}))
    (out / "child.py").write_text((Path(__file__).parent / "_casadi_version_child.py").read_text())
    return funcs


def _last_line(text: str) -> str:
    lines = [line for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else "(no output)"


def run_version(version: str, bundle: Path, keep: bool = False) -> dict:
    """Install casadi==version in a throwaway venv and run the child check there."""
    t0 = time.perf_counter()
    venv = Path(tempfile.mkdtemp(prefix=f"flexjac-casadi-{version}-", dir="/tmp"))
    try:
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        pip = subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet",
                              "--disable-pip-version-check", f"casadi=={version}", "numpy"],
                             capture_output=True, text=True)
        if pip.returncode:
            return {"version": version, "ok": False, "error": "pip install failed: " + _last_line(pip.stderr),
                    "seconds": time.perf_counter() - t0}
        t1 = time.perf_counter()
        result_path = venv / "result.json"
        child = subprocess.run([str(venv / "bin" / "python"), "-I", str(bundle / "child.py"), str(bundle),
                                str(SERIALIZED), str(result_path)], capture_output=True, text=True,
                               cwd=venv)
        if not result_path.exists():
            return {"version": version, "ok": False, "error": "child crashed: " + _last_line(child.stderr),
                    "seconds": time.perf_counter() - t0}
        result = json.loads(result_path.read_text())
        gold = json.loads((bundle / "golden.json").read_text())["functions"]
        result["emitted_operations"] = {name: g["operations"] for name, g in gold.items()}
        result["install_seconds"] = t1 - t0
        result["check_seconds"] = time.perf_counter() - t1
        result["seconds"] = time.perf_counter() - t0
        return result
    finally:
        if not keep:
            shutil.rmtree(venv, ignore_errors=True)


def table(results: list[dict]) -> str:
    """Markdown table of the per-version results."""
    rows = ["| CasADi | emitted source | functions rebuilt | max rel. difference | 3.8.2 `.casadi` "
            "files load | op count same; total (emitted) | venv + install (s) | rebuild + evaluate (s) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in results:
        if "functions" not in r:
            rows.append(f"| {r['version']} | FAIL: {r['error'][:80]} | | | | | {r['seconds']:.0f} | |")
            continue
        fs = r["functions"].values()
        built = sum(1 for x in fs if x.get("ok"))
        loads = sum(1 for x in r["serialized"].values() if x == "ok")
        emitted = r["emitted_operations"]
        same = sum(1 for name, x in r["functions"].items() if x.get("operations") == emitted[name])
        ops = sum(x.get("operations", 0) for x in fs)
        rows.append(f"| {r['casadi']} | {'pass' if r['ok'] else 'FAIL'} | {built}/{len(r['functions'])} | "
                    f"{r['max_rel_diff']:.3g} | {loads}/{len(r['serialized'])} | "
                    f"{same}/{len(emitted)}, {ops} ({sum(emitted.values())}) | "
                    f"{r['install_seconds']:.1f} | {r['check_seconds']:.2f} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("versions", nargs="*", help="casadi versions (default: latest patch of "
                        + ", ".join(SERIES) + ")")
    parser.add_argument("--json", type=Path, help="also write the full results here")
    parser.add_argument("--keep", action="store_true", help="keep the venvs and the bundle")
    args = parser.parse_args(argv)
    versions = args.versions or latest_patches()
    bundle = Path(tempfile.mkdtemp(prefix="flexjac-casadi-bundle-", dir="/tmp"))
    try:
        funcs = write_bundle(bundle)
        print(f"bundle {bundle}: {len(funcs)} functions, golden outputs from CasADi {ca.__version__}; "
              f"versions {' '.join(versions)}", flush=True)
        results = []
        for version in versions:
            r = run_version(version, bundle, keep=args.keep)
            results.append(r)
            print(f"  {version}: {'pass' if r.get('ok') else 'FAIL'} ({r['seconds']:.0f} s)", flush=True)
            for name, fr in r.get("functions", {}).items():
                if not fr.get("ok"):
                    print(f"    {name}: {fr}")
            for name, why in r.get("serialized", {}).items():
                if why != "ok":
                    print(f"    {name}.casadi does not load: {why}")
                    break  # the same message for every file
        print(table(results))
        if args.json:
            args.json.write_text(json.dumps(results, indent=1) + "\n")
        return 0 if results and all(r.get("ok") for r in results) else 1
    finally:
        if not args.keep:
            shutil.rmtree(bundle, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
