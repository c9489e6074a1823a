"""The cost of ``flexion_jacobian_3d(..., return_info=True)`` against the plain call on N rows:
wall time (min of 3 calls of each, alternating in one process, so that the load of a shared
machine falls on both alike) and the peak resident memory of a fresh process that makes the
poses and one call of one kind (so the peak is the inputs plus what the call holds).

    python tools/measure/threed_info_cost.py [N ...]          # default: 10^6
    python tools/measure/threed_info_cost.py 1000000 10000000

Each (N, call) peak runs in its own child process (``--child``), one after the other: the peak
RSS (``resource.getrusage``, ru_maxrss) is that child's alone; the times are a third child's.
The poses are random bent shafts of the bench's row 13 (benchmarks/threed.py), tiled to N rows
from 10^5 distinct ones.  The machine is shared: run 10^7 rows (~4-8 GB) at a quiet moment, once.
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CALLS = ("plain", "return_info")


def _poses(n: int):
    import numpy as np

    sys.path.insert(0, str(ROOT))
    from benchmarks.threed import configurations

    w0, t0, length = configurations(min(n, 100_000))
    reps = -(-n // len(w0))
    W = np.ascontiguousarray(np.tile(w0, (reps, 1))[:n])
    T = np.ascontiguousarray(np.tile(t0, (reps, 1))[:n])
    return W, T, length


def _call(call: str, W, T, length):
    import flexjac

    if call == "return_info":
        return flexjac.flexion_jacobian_3d(W, T, length, return_info=True)
    return flexjac.flexion_jacobian_3d(W, T, length)


def _child(n: int, call: str) -> dict:
    W, T, length = _poses(n)
    if call == "times":
        times = {c: [] for c in CALLS}
        for _ in range(3):
            for c in CALLS:
                start = time.perf_counter()
                result = _call(c, W, T, length)
                times[c].append(time.perf_counter() - start)
                del result  # the next call's memory is not on top of this one's
        return {c: min(t) for c, t in times.items()}
    result = _call(call, W, T, length)
    peak_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # kB on Linux
    del result
    return {"peak_rss_mb": peak_kb / 1024, "inputs_mb": (W.nbytes + T.nbytes) / 2**20}


def main(argv: list[str]) -> int:
    if argv[:1] == ["--child"]:
        print(json.dumps(_child(int(argv[1]), argv[2])))
        return 0
    sizes = [int(float(a)) for a in argv] or [10**6]
    for n in sizes:
        res = {}
        for call in (*CALLS, "times"):
            out = subprocess.run([sys.executable, __file__, "--child", str(n), call],
                                 capture_output=True, text=True, check=True)
            res[call] = json.loads(out.stdout.strip().splitlines()[-1])
        t, p = res["times"], {c: res[c]["peak_rss_mb"] for c in CALLS}
        print(f"N = {n}: min of 3 calls each; peak RSS of a fresh process "
              f"(inputs {res['plain']['inputs_mb']:.0f} MB)")
        for call in CALLS:
            print(f"  {call:12s} {t[call]:8.3f} s  {t[call] / t['plain']:5.2f}x   "
                  f"peak RSS {p[call]:8.0f} MB  {p[call] / p['plain']:5.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
