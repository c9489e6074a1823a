"""What `make regenerate MODEL=...` gains over evaluating a model.toml through the shipped
parametric catalogue: operation counts and time per configuration, measured in one run.

    python tools/measure/specialization.py [MODEL.toml]

Without an argument it diagnoses the shipped dataset (data/session.csv) into a temporary
folder first.  The specialized model is regenerated beside its model.toml (needs derive/
and SymPy: a source checkout).  Prints a table; docs/diagnose.md quotes it.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def per_call_ns(fn, reps: int) -> float:
    fn()
    best = []
    for _ in range(5):
        t0 = time.perf_counter_ns()
        for _ in range(reps):
            fn()
        best.append((time.perf_counter_ns() - t0) / reps)
    return float(np.median(best))


def main() -> int:
    import flexjac
    from tests.support.configurations import bent_configurations

    tmp = Path(tempfile.mkdtemp(prefix="flexjac-spec-"))
    if len(sys.argv) > 1:
        toml = Path(sys.argv[1])
    else:
        subprocess.run([sys.executable, "-m", "flexjac", "diagnose", str(ROOT / "data/session.csv"),
                        "--out", str(tmp / "diag")], check=False, capture_output=True)
        toml = tmp / "diag" / "model.toml"
    catalogue = flexjac.load_model(toml)
    subprocess.run([sys.executable, "-m", "derive", "--model", str(toml)], check=True, cwd=ROOT,
                   capture_output=True)
    special = flexjac.load_model(toml, trust=True)  # the build made just above
    assert special.specialized and not catalogue.specialized
    b = bent_configurations(1000, seed=3)
    W, T, L = b["wrist_pose"], b["tip_pose"], b["length"]
    ops = {m: {f["name"]: f["operations"] for f in m.artifact.manifest["functions"]}
           for m in (catalogue, special)}
    rows = []
    for label, name in (("flexion_jacobian", "flexion_jacobian"), ("estimate", "estimate"),
                        ("predict", "predict")):
        if name == "predict":
            force = np.tile([0.05, -0.2], (len(W), 1))
            calls = {m: (lambda m=m, force=force: m.predict(W, b["port"], force))
                     for m in (catalogue, special)}
        else:
            calls = {m: (lambda m=m, name=name: getattr(m, name)(W, T, L)) for m in (catalogue, special)}
        t = {m: per_call_ns(f, 20) / len(W) for m, f in calls.items()}
        rows.append((label, ops[catalogue][catalogue._fn(name)], ops[special][name], t[catalogue],
                     t[special]))
    print(f"model {special.name!r}: effects {special.effects}; batch of {len(W)}, one core shared")
    print("| function | ops catalogue | ops specialized | ns/config catalogue | ns/config specialized "
          "| speed-up |")
    print("| --- | --- | --- | --- | --- | --- |")
    for label, oc, os_, tc, ts in rows:
        print(f"| {label} | {oc} | {os_} | {tc:.0f} | {ts:.0f} | {tc / ts:.2f}x |")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    sys.exit(main())
