"""Compile and run examples/c/servo_loop.c (the 1 kHz servo-loop skeleton over the generated
C API, against the generated forward model as the plant) and read its figures.

The example lives in the checkout, not in the installed package: :func:`source` is None
where it is absent (an installed wheel), and the bench then skips the row with a reason.
"""

from __future__ import annotations

import json
import subprocess
import tempfile
from pathlib import Path

from benchmarks.cbench import SCALAR_FLAGS
from flexjac._runtime.build import find_compiler

#: examples/c/servo_loop.c of the checkout this package runs from (benchmarks/..).
SERVO = Path(__file__).resolve().parents[1] / "examples" / "c" / "servo_loop.c"
#: As a C user builds it: C99, the generated C and its API, each step timed.
FLAGS = ("-std=c99", *SCALAR_FLAGS)


def source() -> Path | None:
    return SERVO if SERVO.is_file() else None


def run(generated: Path, steps: int, timeout: float = 600) -> dict:
    """The servo loop's JSON line (p50_ns, p99_ns, max_ns, converged, last, ...) after
    ``steps`` free-running steps, with the compiler command and the loop's text report."""
    src = source()
    if src is None:
        raise FileNotFoundError(f"{SERVO} not found (the bench runs it from a checkout)")
    cdir = Path(generated) / "c"
    cc = find_compiler().split()
    with tempfile.TemporaryDirectory(prefix="flexjac-servo-") as tmp:
        exe = Path(tmp) / "servo_loop"
        cmd = [*cc, *FLAGS, f"-I{cdir}", str(src), str(cdir / "flexjac.c"),
               str(cdir / "flexjac_api.c"), "-lm", "-o", str(exe)]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr[-2000:]}")
        proc = subprocess.run([str(exe), str(steps)], capture_output=True, text=True,
                              timeout=timeout)
    lines = proc.stdout.strip().splitlines()
    if not lines or not lines[-1].startswith("{"):
        raise RuntimeError(f"servo_loop printed no figures (exit {proc.returncode}): "
                           f"{proc.stderr[-2000:]}")
    out = json.loads(lines[-1])
    out.update(exit_code=proc.returncode, report=lines[:-1],
               command=" ".join(cmd[:len(cc) + len(FLAGS)]) + " ... servo_loop.c")
    return out
