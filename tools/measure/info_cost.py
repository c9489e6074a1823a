"""The cost of return_info=True and of estimate against the plain flexion_jacobian call at
N = 10^6: median of 7 runs each, same process, time and peak traced memory.

    python tools/measure/info_cost.py [N]
"""

from __future__ import annotations

import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))


def main() -> int:
    import flexjac
    from tests.support.configurations import bent_configurations

    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10**6
    b = bent_configurations(min(n, 100_000), seed=1)
    reps = -(-n // len(b["wrist_pose"]))
    W = np.ascontiguousarray(np.tile(b["wrist_pose"], (reps, 1))[:n])
    T = np.ascontiguousarray(np.tile(b["tip_pose"], (reps, 1))[:n])
    calls = {"plain": lambda: flexjac.flexion_jacobian(W, T, 0.355),
             "return_info": lambda: flexjac.flexion_jacobian(W, T, 0.355, return_info=True),
             "return_info + .estimate.valid": lambda: flexjac.flexion_jacobian(
                 W, T, 0.355, return_info=True)[1].estimate.valid,
             "estimate": lambda: flexjac.estimate(W, T, 0.355),
             "estimate + .valid": lambda: flexjac.estimate(W, T, 0.355).valid}
    times = {k: [] for k in calls}
    for _ in range(7):
        for k, f in calls.items():
            t0 = time.perf_counter()
            f()
            times[k].append(time.perf_counter() - t0)
    peaks = {}
    for k, f in calls.items():
        tracemalloc.start()
        out = f()
        peaks[k] = tracemalloc.get_traced_memory()[1] / 1e6
        tracemalloc.stop()
        del out
    base = float(np.median(times["plain"]))
    print(f"N = {n}: median of 7, peak traced memory (the plain call's output J is "
          f"{n * 32 / 1e6:.0f} MB)")
    for k in calls:
        med = float(np.median(times[k]))
        print(f"  {k:30s} {1e3 * med:8.1f} ms  {med / base:5.2f}x   peak {peaks[k]:7.1f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
