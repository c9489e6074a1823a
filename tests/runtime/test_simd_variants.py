"""User promise: every per-CPU copy of the SIMD loops that this CPU can run gives the checked
answers.  The wheel ships each loop (planar flexion, wrist wrench, 3-D) compiled three times
(x86-64 baseline, x86-64-v3 = AVX2, x86-64-v4 = AVX-512); the best the CPU supports is chosen at
load and ``FLEXJAC_SIMD`` forces one.  The rest of the suite runs only the chosen copy, so a
machine of one CPU level never runs the others' (the AVX-512 copies first ran on 2026-12-24,
when this machine gained AVX-512).  Here each copy runs in its own process."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import flexjac._batch
import flexjac._threed
import flexjac._wrench_fast
import pytest

PROBE = r"""
import json, os
import numpy as np
import flexjac
from flexjac import _batch, _threed, _wrench_fast
from benchmarks import threed, wrench
from benchmarks.workload import bent_configurations, max_rel_error

out = {"variants": [_batch.variant, _threed.variant, _wrench_fast.variant]}
work = bent_configurations(3000, seed=11)
model = flexjac.paper_model()
J = flexjac.flexion_jacobian(work.wrist, work.tip, work.length)
codes = np.empty(len(work.wrist), dtype=np.int32)
checked = model._fast(work.wrist, work.tip, work.length, None, flexjac.BENDING_TOL, codes,
                      np.empty((len(work.wrist), 7))).reshape(-1, 2, 2)
out["planar"] = max_rel_error(J.reshape(len(J), -1), checked.reshape(len(J), -1))
wrist, wrench_in, port, L = wrench.workload(work, 3000)
est = flexjac.estimate_from_wrench(wrist, wrench_in, port, L, wrench.EI)
out["wrench_valid"] = bool(np.all(est.valid))
out["wrench"] = max(float(np.abs(est.port_arc_length - work.port_arc_length[:3000]).max() / L),
                    float(np.abs(est.port_force_over_ei - work.port_force_over_ei[:3000]).max()
                          / np.abs(work.port_force_over_ei[:3000]).max()))
w3, t3, L3 = threed.configurations(700, seed=12)
J3 = flexjac.flexion_jacobian_3d(w3, t3, L3)
W3 = flexjac.orientation_jacobian(w3, t3, L3)
one = np.array([flexjac.flexion_jacobian_3d(w3[i], t3[i], L3) for i in range(len(w3))])
one_w = np.array([flexjac.orientation_jacobian(w3[i], t3[i], L3) for i in range(len(w3))])
out["threed"] = max(max_rel_error(J3.reshape(len(J3), -1), one.reshape(len(J3), -1)),
                    max_rel_error(W3.reshape(len(W3), -1), one_w.reshape(len(W3), -1)))
print(json.dumps(out))
"""


def _run(variant: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, FLEXJAC_SIMD=variant, OMP_NUM_THREADS="1")
    return subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True,
                          timeout=300)


def _supported() -> list[str]:
    """The copies this CPU can run (an import with the copy forced succeeds)."""
    probe = "import flexjac._batch, flexjac._threed, flexjac._wrench_fast"
    return [v for v in ("baseline", "avx2", "avx512")
            if subprocess.run([sys.executable, "-c", probe], env=dict(os.environ, FLEXJAC_SIMD=v),
                              capture_output=True).returncode == 0]


SUPPORTED = _supported()


def test_the_default_copy_is_the_best_this_cpu_runs():
    if flexjac._batch.variant in ("none", "native"):
        pytest.skip("this build carries no per-CPU copies (not x86-64 Linux)")
    assert flexjac._batch.variant == flexjac._threed.variant == flexjac._wrench_fast.variant
    assert flexjac._batch.variant == SUPPORTED[-1]


@pytest.mark.parametrize("variant", ["baseline", "avx2", "avx512"])
def test_each_copy_gives_the_checked_answers(variant):
    """Planar batch J = the checked scalar path (1e-9 row-wise relative, the loop's contract),
    the wrench batch recovers the noise-free a and F_p/EI of its forward data (1e-9), the 3-D batch
    J and W = the single calls (1e-10)."""
    if variant not in SUPPORTED:
        pytest.skip(f"this CPU does not run the {variant} copy")
    res = _run(variant)
    assert res.returncode == 0, res.stderr[-2000:]
    out = json.loads(res.stdout.splitlines()[-1])
    assert out["variants"] == [variant] * 3
    assert out["planar"] <= 1e-9
    assert out["wrench_valid"] and out["wrench"] <= 1e-9
    assert out["threed"] <= 1e-10


def test_forcing_a_copy_this_cpu_cannot_run_is_a_clear_import_error():
    """FLEXJAC_SIMD never silently runs another copy: an unknown name is refused by each binding."""
    for module in ("flexjac._batch", "flexjac._threed", "flexjac._wrench_fast"):
        res = subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True, text=True,
                             env=dict(os.environ, FLEXJAC_SIMD="avx1024"))
        assert res.returncode != 0, module
        assert "FLEXJAC_SIMD=avx1024: no such SIMD variant on this CPU" in res.stderr, module
