"""The floor of the SIMD loop on the running CPU (floor.c), printed beside the loop's rows.

The loop's cost per configuration cannot be below what its operations cost as vector code on
this core: the manifest's operation counts of ``flexjac_batch_flexion_jacobian`` (2 tan,
1 sqrt, 4 divisions, ~90 multiplies and adds) times each operation's cost per element,
measured here by floor.c compiled with the loop's own flags (libmvec's tan, vsqrtpd, vdivpd,
FMAs over cached arrays); nor, over a batch too large for the caches, below the memory stream of
its inputs and outputs (6 float64 read, 4 float64 and an int32 written per row, structure of
arrays, outputs touched before, as the C harness's are).
"""

from __future__ import annotations

import json
import subprocess
import tempfile
from pathlib import Path

from flexjac._runtime import batch_build as _batch_build
from flexjac._runtime.build import find_compiler

SOURCE = Path(__file__).resolve().parent / "floor.c"


def measure(cached_n: int = 4096, reps: int = 11, stream_n: int = 1_000_000) -> dict:
    """floor.c's figures (ns per element; ``stream_ns`` per row of ``stream_n``), and the
    compiler command."""
    cc = find_compiler().split()
    with tempfile.TemporaryDirectory(prefix="flexjac-floor-") as tmp:
        exe = Path(tmp) / "floor"
        cmd = [*cc, *_batch_build.KERNEL_FLAGS, str(SOURCE), "-o", str(exe), *_batch_build.LIBS]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode:
            raise RuntimeError(f"floor.c did not build: {proc.stderr[-2000:]}")
        proc = subprocess.run([str(exe), str(cached_n), str(reps), str(stream_n)],
                              capture_output=True, text=True, timeout=300)
        if proc.returncode:
            raise RuntimeError(f"floor.c failed: {proc.stderr[-2000:]}")
    out = json.loads(proc.stdout)
    out["command"] = " ".join([cc[0], *_batch_build.KERNEL_FLAGS, "benchmarks/floor.c"])
    return out


def of_loop(costs: dict, operations: dict) -> dict:
    """The loop's floor from the measured ``costs`` and its ``operations`` (the manifest's
    counts): the transcendental part, the arithmetic, and their sum (ns per configuration)."""
    calls = {k: operations.get(k, 0) for k in ("tan", "sqrt", "div")}
    special = sum(calls[k] * costs[f"{k}_ns"] for k in calls)
    flops = operations.get("add", 0) + operations.get("mul", 0)
    arithmetic = flops * costs["flop_ns"]
    return {"operations": dict(operations), "special_ns": special, "arithmetic_ns": arithmetic,
            "compute_ns": special + arithmetic, "stream_ns": costs["stream_ns"],
            "stream_rows": costs["stream_n"]}
