"""Compile and run the C harness (harness.c) against the generated C, in a temporary folder."""

from __future__ import annotations

import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from flexjac._runtime import batch_build as _batch_build
from flexjac._runtime.build import find_compiler

HARNESS = Path(__file__).resolve().parent / "harness.c"
#: The scalar generated C as a C user would build it.
SCALAR_FLAGS = ("-O3", "-march=native")


def run(generated: Path, work, rows: int, reps: int, steps: int, big: int | None = None) -> dict:
    """Timings (see harness.c) and the outputs to check: J_scalar, J_batch, J_one, J_pipeline,
    J_rows (rows, 2, 2), steps.  ``big``: the rows of the batch_big pass (default ``rows``)."""
    generated = Path(generated)
    cdir = generated / "c"
    cc = find_compiler().split()
    with tempfile.TemporaryDirectory(prefix="flexjac-bench-") as tmp:
        tmp = Path(tmp)
        objs = []
        for src, flags in ((cdir / "flexjac.c", SCALAR_FLAGS), (cdir / "flexjac_api.c", SCALAR_FLAGS),
                           (cdir / "flexjac_batch.c", _batch_build.KERNEL_FLAGS),
                           (HARNESS, SCALAR_FLAGS)):
            obj = tmp / (src.stem + ".o")
            _check([*cc, *flags, "-c", str(src), f"-I{cdir}", "-o", str(obj)])
            objs.append(str(obj))
        exe = tmp / "harness"
        _check([*cc, *objs, "-o", str(exe), *_batch_build.LIBS])
        inp = np.ascontiguousarray(np.c_[work.wrist[:rows], work.tip[:rows], work.target[:rows]])
        inp.tofile(tmp / "in.bin")
        proc = subprocess.run([str(exe), str(tmp / "in.bin"), str(tmp / "out.bin"), str(rows),
                               str(reps), str(steps), repr(work.length), str(big or rows)],
                              capture_output=True, text=True, timeout=600)
        if proc.returncode != 0:
            raise RuntimeError(f"C harness failed: {proc.stderr[-2000:]}")
        timing = json.loads(proc.stdout)
        out = np.fromfile(tmp / "out.bin")
    j_scalar = out[:4 * rows].reshape(rows, 2, 2)
    j_batch = out[4 * rows:8 * rows].reshape(rows, 2, 2)
    step = out[8 * rows:8 * rows + 2 * steps].reshape(steps, 2)
    step_one = out[8 * rows + 2 * steps:8 * rows + 4 * steps].reshape(steps, 2)
    rest = out[8 * rows + 4 * steps:].reshape(3, rows, 2, 2)
    j_one, j_pipeline, j_rows = rest
    timing["flags"] = {"scalar": " ".join(SCALAR_FLAGS),
                       "batch": " ".join(_batch_build.KERNEL_FLAGS)}
    return {"timing": timing, "J_scalar": j_scalar, "J_batch": j_batch, "step": step,
            "step_one": step_one, "J_one": j_one, "J_pipeline": j_pipeline, "J_rows": j_rows}


def _check(cmd: list[str]) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr[-2000:]}")
