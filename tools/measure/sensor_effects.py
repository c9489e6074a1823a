"""How well `flexjac diagnose` names the contract's sensor effects and recovers their
parameter: sessions of random geometry and noise (tests/support/diagnose_sessions.py) with one
sensor effect hidden at a given size, default diagnose options.

    python tools/measure/sensor_effects.py [--seeds N]

Prints, per effect: how often it is named first, the median and worst relative error of
its fitted value, and the median time.  docs/diagnose.md quotes the table.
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
from tests.support import diagnose_sessions as D  # noqa: E402

#: the sizes hidden: d / L, tau s (the simulator's 0.05 s samples), eps
SIZES = {"tip_sensor_offset": 0.01, "stream_lag": 0.02, "wrist_angle_scale": 0.01}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--seeds", type=int, default=10)
    args = p.parse_args()
    print("| hidden | size | named first | median rel. error | max rel. error | median time |")
    print("| --- | --- | --- | --- | --- | --- |")
    for effect, size in SIZES.items():
        named, errors, times = 0, [], []
        for seed in range(300, 300 + args.seeds):
            cfg = D.random_config(seed)
            value = size * (cfg.length_m if effect == "tip_sensor_offset" else 1.0)
            with tempfile.TemporaryDirectory() as tmp:
                csv_path, _ = D.write(replace(cfg, effects={effect: value}), Path(tmp))
                t0 = time.perf_counter()
                rep = diagnose(csv_path, progress=None)
                times.append(time.perf_counter() - t0)
            if rep.named_effects[:1] == [effect]:
                named += 1
                errors.append(abs(rep.summary["fitted_values"][effect] / value - 1))
            print(f"  {effect} seed {seed}: {rep.named_effects}", file=sys.stderr, flush=True)
        err = np.array(errors) if errors else np.array([np.nan])
        label = {"tip_sensor_offset": f"d = {size} L", "stream_lag": f"tau = {size} s",
                 "wrist_angle_scale": f"eps = {size}"}[effect]
        print(f"| {effect} | {label} | {named}/{args.seeds} | {np.median(err):.2%} | "
              f"{np.max(err):.2%} | {np.median(times):.1f} s |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
