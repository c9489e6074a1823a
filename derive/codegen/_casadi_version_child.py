"""Run inside a throwaway venv by derive/codegen/check_casadi_versions.py: stdlib, casadi and numpy only.

Usage: python child.py BUNDLE_DIR SERIALIZED_DIR RESULT_JSON.  Rebuilds every
function of BUNDLE_DIR/flexjac_casadi_source.py on the CasADi installed here,
checks names and shapes against BUNDLE_DIR/golden.json, evaluates the golden
inputs and records the largest relative difference; then tries to load each
SERIALIZED_DIR/*.casadi file.  Writes the findings to RESULT_JSON.
"""

import importlib.util
import json
import sys
import traceback
from pathlib import Path

import casadi as ca
import numpy as np


def max_relative_difference(a, b) -> float:
    """max |a - b| / max(|a|, |b|) over entries.

    0 where equal (nan == nan and inf == inf count as equal), inf for nan against a number.
    The one definition: check_casadi_versions.py imports it from here, as this file, copied
    into a venv of another CasADi, can import nothing of derive/.
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    same = (a == b) | (np.isnan(a) & np.isnan(b))
    if same.all():
        return 0.0
    a, b = a[~same], b[~same]
    with np.errstate(invalid="ignore", divide="ignore"):
        rel = np.abs(a - b) / np.maximum(np.abs(a), np.abs(b))
    return float(np.nanmax(np.where(np.isfinite(rel), rel, np.inf)))


def check_function(module, name, gold, rel_tol):
    f = module.build(name)
    got = {"name": f.name(), "name_in": f.name_in(), "name_out": f.name_out(),
           "size_in": [list(f.size_in(i)) for i in range(f.n_in())],
           "size_out": [list(f.size_out(i)) for i in range(f.n_out())]}
    want = {"name": name, **{k: gold[k] for k in ("name_in", "name_out", "size_in", "size_out")}}
    if got != want:
        return {"ok": False, "error": f"signature differs: {got} != {want}"}
    inputs = [np.array(x, float) for x in gold["inputs"]]
    n = inputs[0].shape[0]
    res = f.map(n)(*[ca.DM(x.T) for x in inputs])
    res = res if isinstance(res, (list, tuple)) else [res]
    diff = max(max_relative_difference(np.array(r.full()).T, np.array(y, float))
               for r, y in zip(res, gold["outputs"]))
    return {"ok": diff <= rel_tol, "max_rel_diff": diff, "operations": f.n_instructions()}


def main():
    bundle, serialized, result_path = (Path(p) for p in sys.argv[1:4])
    golden = json.loads((bundle / "golden.json").read_text())
    path = bundle / "flexjac_casadi_source.py"
    spec = importlib.util.spec_from_file_location("flexjac_casadi_source", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    functions = {}
    for name, gold in golden["functions"].items():
        try:
            functions[name] = check_function(module, name, gold, golden["rel_tol"])
        except Exception:  # noqa: BLE001 - every failure is a finding to report, not a crash
            functions[name] = {"ok": False, "error": traceback.format_exc(limit=2)[-600:]}
    loads = {}
    for path in sorted(serialized.glob("*.casadi")):
        try:
            ca.Function.load(str(path))
            loads[path.stem] = "ok"
        except Exception as e:  # noqa: BLE001 - the failure to load is what we report
            loads[path.stem] = " ".join(str(e).split())[:300]
    diffs = [r["max_rel_diff"] for r in functions.values() if "max_rel_diff" in r]
    result = {"version": ca.__version__, "casadi": ca.__version__, "numpy": np.__version__,
              "ok": all(r["ok"] for r in functions.values()),
              "max_rel_diff": max(diffs) if diffs else float("inf"),
              "functions": functions, "serialized": loads}
    Path(result_path).write_text(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
