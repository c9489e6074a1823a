"""Instructions per call of the public functions, counted by callgrind: a figure that a busy
shared machine does not move, for comparing two checkouts where `make bench`'s wall-clock
medians drift by more than the difference sought (docs/performance.md).

    python tools/measure/call_instructions.py /path/to/checkout-a /path/to/checkout-b

Each checkout must have its .venv (``make install``).  For every case, two runs under
``valgrind --tool=callgrind``: the call once (loads, C entries made) and the call once plus N
times; the difference over N is the cost of a call.  OpenBLAS's idle threads spin for a
varying count, so its instructions are left out.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

CASE = '''
import sys
import numpy as np
import flexjac
case, n = sys.argv[1], int(sys.argv[2])
L = 0.355
port = np.array([0.2, 0.0])
f = flexjac.forward(np.array([0.0, 0.0]), port, L, tip_force_over_ei=2.0)
w = np.array([0.0, 0.0, float(f.wrist_angle)])
t = np.asarray(f.tip_pose, float)
g = flexjac.forward_3d([0.0, 0.0, 0.0], [0.01, 0.0, 0.2], [1.0, 0.0, 0.0], 2.0, L)
w3, t3 = np.asarray(g.wrist_pose, float), np.asarray(g.tip_pose, float)
W, T = np.tile(w, (10000, 1)), np.tile(t, (10000, 1))
wrench = np.array([0.0, 0.5, 0.0])
calls = {
    "flexion_jacobian": lambda: flexjac.flexion_jacobian(w, t, L),
    "flexion_jacobian_info": lambda: flexjac.flexion_jacobian(w, t, L, return_info=True),
    "estimate": lambda: flexjac.estimate(w, t, L),
    "forward": lambda: flexjac.forward(w[:2], port, L, tip_force_over_ei=1.0),
    "controller_step": lambda: flexjac.controller_step(w, t, [0.31, 0.0], L),
    "estimate_from_wrench": lambda: flexjac.estimate_from_wrench(w, wrench, port, L, 1.15),
    "flexion_jacobian_3d": lambda: flexjac.flexion_jacobian_3d(w3, t3, L),
    "batch_10000": lambda: flexjac.flexion_jacobian(W, T, L),
}
call = calls[case]
call()
for _ in range(n):
    call()
'''
CASES = {"flexion_jacobian": 4000, "flexion_jacobian_info": 4000, "estimate": 4000, "forward": 4000,
         "controller_step": 4000, "estimate_from_wrench": 4000, "flexion_jacobian_3d": 4000,
         "batch_10000": 40}


def instructions(checkout: Path, script: Path, case: str, n: int, scratch: Path) -> int:
    """Instructions of one run, OpenBLAS's left out."""
    out = scratch / f"{checkout.name}.{case}.{n}.out"
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                    str(checkout / ".venv" / "bin" / "python"), str(script), case, str(n)],
                   check=True, capture_output=True)
    report = subprocess.run(["callgrind_annotate", "--threshold=100", str(out)], check=True,
                            capture_output=True, text=True).stdout
    total = blas = 0
    for line in report.splitlines():
        m = re.match(r"\s*([\d,]+) \(", line)
        if m:
            value = int(m.group(1).replace(",", ""))
            if "TOTALS" in line:
                total = value
            elif "openblas" in line:
                blas += value
    return total - blas


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkouts", nargs="+", type=Path)
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        scratch = Path(tmp)
        script = scratch / "case.py"
        script.write_text(CASE)
        print(f"{'case':24s}" + "".join(f"{c.name:>16s}" for c in args.checkouts) + "   ratio")
        for case, n in CASES.items():
            per = []
            for checkout in args.checkouts:
                print(f"  {case} in {checkout} ...", file=sys.stderr, flush=True)
                once = instructions(checkout, script, case, 0, scratch)
                per.append((instructions(checkout, script, case, n, scratch) - once) / n)
            ratio = f"{per[-1] / per[0]:8.3f}" if len(per) > 1 else ""
            print(f"{case:24s}" + "".join(f"{v:16.0f}" for v in per) + ratio, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
