"""Heavy-tailed tracker noise (docs/diagnose.md, "The verdict"): the issue's case over seeded
sessions.

    python tools/measure/heavy_tails.py [--seeds 20] [--samples 400] [--outliers 0.01]

Sessions of random geometry (tests/support/diagnose_sessions.py), no hidden effect, simulated
without pose noise; then every pose column (x_w, y_w, theta_w, x_t, y_t, theta_t) gets
Student t noise with 3 degrees of freedom and scale the declared sigma (the sidecar's
noise.position_m / angle_rad, as the simulator would write them), and a share ``--outliers``
of the rows (1 %) has its tip position put 10 sigma off in a random direction.  Default
diagnose options.  Prints the verdicts, how often anything is named, the Student t fit (nu,
scale) and how many of the planted outlier rows are listed.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # tests.support

from flexjac.diagnose import diagnose  # noqa: E402
from tests.support.heavy_tails import heavy_session  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--outliers", type=float, default=0.01)
    args = ap.parse_args()
    verdicts, named, listed, planted_total, nus, scales = Counter(), 0, 0, 0, [], []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(args.seeds):
            path, planted = heavy_session(Path(tmp), seed, args.samples, args.outliers)
            rep = diagnose(path, progress=None, plots=False)
            v = rep.summary["verdict"]
            t = v["noise_tails"]
            verdicts[v["verdict"]] += 1
            named += bool(rep.named_effects)
            listed += len(planted & set(t["outlier_rows"]))
            planted_total += len(planted)
            nus.append(t["nu"])
            scales.append(t["scale"])
            print(f"seed {seed}: {v['verdict']}, named {rep.named_effects}, chi2/dof "
                  f"{v['chi2_per_dof']:.3g}, nu {t['nu']:.3g}, scale {t['scale']:.3g}, "
                  f"{t['n_outliers']} outlier rows listed ({len(planted & set(t['outlier_rows']))} of "
                  f"{len(planted)} planted)", flush=True)
    n = args.seeds
    print(f"\nverdicts: {dict(verdicts)} of {n}; anything named: {named}/{n}; planted outlier rows "
          f"listed: {listed}/{planted_total}; Student t nu median {np.median(nus):.3g}, scale "
          f"median {np.median(scales):.3g}")


if __name__ == "__main__":
    main()
