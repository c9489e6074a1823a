"""How far the 3-D CasADi functions are from the compiled ones: the largest difference, relative
to the largest entry, over N forward-model configurations (bent shafts in random planes,
F_p/EI uniform in (-6, 6) 1/m^2, tests/casadi/test_threed.config).

    python tools/measure/casadi3d_vs_c_api.py [N]          # default 200

Against the C API (flexjac_threed_flexion_jacobian: generated/threed/c compiled here with
gcc -O2, no fast-math, called through ctypes) for all five 3x3 blocks and the estimate, and
against the Python binding (flexion_jacobian_3d, whose J comes from its SIMD loops); the last
figure is the binding's own difference from the C API.
"""

from __future__ import annotations

import ctypes
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

import flexjac
from flexjac._runtime import artifact as _artifact

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tests.casadi.test_threed import C_BLOCKS, C_FIELDS, config, num  # noqa: E402

L = 0.355


def main(n: int) -> None:
    c = ROOT / "generated" / "threed" / "c"
    with tempfile.TemporaryDirectory() as tmp:
        so = Path(tmp) / "libthreed.so"
        subprocess.run(["gcc", "-O2", "-std=c99", "-fPIC", "-shared", f"-I{c}", str(c / "flexjac_threed.c"),
                        str(c / "flexjac_threed_api.c"), "-lm", "-o", str(so)], check=True)
        lib = ctypes.CDLL(str(so))
    D = ctypes.POINTER(ctypes.c_double)
    lib.flexjac_threed_flexion_jacobian.argtypes = [D, D, ctypes.c_double, D, D, ctypes.c_double, D]
    layout = _artifact.load(_artifact.shipped("threed")).manifest["c_api"]
    start, k = {}, 0
    for name, width in layout["blocks"]:
        start[name], k = k, k + width
    f = flexjac.casadi_function("flexion_jacobian_3d")
    worst = {"blocks_vs_c_api": 0.0, "estimate_vs_c_api": 0.0, "J_vs_binding": 0.0, "c_api_vs_binding": 0.0}
    for seed in range(n):
        _, _, _, _, fr = config(seed, np.random.default_rng(seed + 10**6).uniform(-6, 6))
        wp, tp = (np.ascontiguousarray(x, float) for x in (fr.wrist_pose, fr.tip_pose))
        out = np.empty(lib.flexjac_threed_n_out())
        code = lib.flexjac_threed_flexion_jacobian(wp.ctypes.data_as(D), tp.ctypes.data_as(D), L, None, None,
                                                   flexjac.BENDING_TOL, out.ctypes.data_as(D))
        r = f(wrist_pose=wp, tip_pose=tp, length=L)
        assert code == int(r["status"]), (seed, code)
        for block, public in C_BLOCKS.items():
            M = out[start[block]:start[block] + 9].reshape(3, 3)
            worst["blocks_vs_c_api"] = max(worst["blocks_vs_c_api"],
                                           np.abs(num(r[public]) - M).max() / np.abs(M).max())
        est = out[start["estimate"]:]
        for field, (first, width) in C_FIELDS.items():
            i = layout["estimate"].index(first)
            want = est[i:i + width]
            diff = np.abs(num(r[field]).ravel() - want).max() / max(1.0, np.abs(want).max())
            worst["estimate_vs_c_api"] = max(worst["estimate_vs_c_api"], diff)
        Jb = flexjac.flexion_jacobian_3d(wp, tp, L)
        scale = np.abs(Jb).max()
        worst["J_vs_binding"] = max(worst["J_vs_binding"], np.abs(num(r["J"]) - Jb).max() / scale)
        worst["c_api_vs_binding"] = max(worst["c_api_vs_binding"],
                                        np.abs(out[:9].reshape(3, 3) - Jb).max() / scale)
    print(f"{n} configurations; largest difference / largest entry:",
          ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200)
