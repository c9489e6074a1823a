"""What the wrist force/torque sensor adds to `flexjac diagnose`: sessions of random geometry
and pose noise (tests/support/diagnose_sessions.py), the simulator's default wrench noise (ATI Gamma
1/160 N, 0.5 mN m), default diagnose options, one hidden effect per session.

    python tools/measure/wrench_check.py [--seeds N] [--samples N] [--effects NAME ...]

Prints, per hidden effect: how often the clamp test says "mz_w contradicts a pinned wrist"
(detection on wrist_clamp, false alarms elsewhere), how often the search named wrist_clamp,
the EI estimate's error against the true EI (kappa EI for stiffness_scale) and how often its
95 % interval holds it, the held-out tip RMS of the pose model and of the wrench (estimated
EI) beside each other, and the wrench section's time.  docs/diagnose.md quotes the table.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # tests.support

from flexjac.diagnose import diagnose  # noqa: E402
from flexjac.diagnose import wrench_check as W  # noqa: E402
from flexjac.diagnose.candidates import Rows  # noqa: E402
from flexjac_truth.sessions import simulate_session, write_session  # noqa: E402
from tests.support import diagnose_sessions as D  # noqa: E402

#: hidden effect -> value (distributed_load: set per session to 0.3 EI / L^3)
EFFECTS = {"none": None, "wrist_clamp": None, "stiffness_scale": 0.6, "tip_angle_bias": 0.006,
           "distributed_load": None}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--effects", nargs="*", default=list(EFFECTS), choices=list(EFFECTS))
    args = ap.parse_args()
    print(f"{'effect':<18}{'clamp test fires':>17}{'clamp named':>12}{'EI err med':>11}"
          f"{'EI err max':>11}{'EI in 95%':>10}{'pose mm':>9}{'wrench mm':>10}{'section ms':>11}")
    with tempfile.TemporaryDirectory() as tmp:
        for effect in args.effects:
            value = EFFECTS[effect]
            fired = named = inside = 0
            errs, pose, wr, cost = [], [], [], []
            for seed in range(args.seeds):
                cfg = D.random_config(seed, n_samples=args.samples, effects={effect: value})
                if effect == "distributed_load":  # 0.3 of the shaft's bending scale EI/L^3
                    cfg = replace(cfg, effects={effect: 0.3 * cfg.ei_n_m2 / cfg.length_m**3})
                path = write_session(simulate_session(cfg), Path(tmp), f"{effect}{seed}")[0]
                rep = diagnose(path, progress=None, plots=False)
                w = rep.summary["wrench"]
                fired += w["clamp_test"]["contradicts_pinned"]
                named += "wrist_clamp" in rep.named_effects
                ei = w["ei"]
                true_ei = cfg.ei_n_m2 * (cfg.effects.get("stiffness_scale") or 1.0)
                if ei.get("ei_n_m2") is not None:
                    errs.append(abs(ei["ei_n_m2"] / true_ei - 1))
                    lo, hi = ei["interval_95_n_m2"]
                    inside += bool(lo is not None and lo <= true_ei <= (hi if hi is not None else np.inf))
                pose.append(w["added"]["pose_model"]["final"]["tip_position_rms_m"] * 1e3)
                g = w["added"].get("wrench_estimated_ei") or w["added"]["wrench_nominal_ei"]
                wr.append((g["tip_position_rms_m"] or np.nan) * 1e3)
                ds = rep.data
                t0 = time.perf_counter()
                W.wrench_section(ds, Rows.from_dataset(ds), rep.test, rep.summary)
                cost.append((time.perf_counter() - t0) * 1e3)
                del ds
            n = args.seeds
            med = f"{np.median(errs):.2%}" if errs else "-"
            mx = f"{np.max(errs):.2%}" if errs else "-"
            print(f"{effect:<18}{fired:>14}/{n:<2}{named:>9}/{n:<2}{med:>11}{mx:>11}"
                  f"{(f'{inside}/{len(errs)}' if errs else '-'):>10}{np.median(pose):>9.3f}"
                  f"{np.nanmedian(wr):>10.3f}{np.median(cost):>11.1f}", flush=True)


if __name__ == "__main__":
    main()
