"""The wrench section's verdict over seeded sessions (docs/diagnose.md, "Wrist force/torque
sensor"): how often the wrench is called inconsistent and `wrench_scale` named, per hidden
effect, with the gain's error where the sensor's gain is the cause.

    python tools/measure/wrench_verdict.py [--seeds 20] [--samples 400] [--cases NAME ...]

Sessions: random geometry and pose noise (tests/support/diagnose_sessions.py, loads F L^2/EI
in [0.02, 0.25]), the simulator's default wrench noise (1/160 N, 0.5 mN m), default diagnose
options (2000 draws, alpha 0.01), seeds 0..N-1.  Cases: no effect; the F/T sensor reading
1.10x (the issue's case); 0.92x with force offsets (0.04, -0.03) N; the sensor mounted turned
0.1 rad about z (not a gain: inconsistent, nothing to name); and each catalogue effect alone
at 2.5-4 noise sigmas on the tip (tests/support/diagnose_cases.py), where the wrench must
stay consistent and nothing be named wrench_scale (large_deflection: loads beyond the
statics' limit, not judged).
Prints one line per case: inconsistent, wrench_scale named, not judged, the gain's median
|error| and the share within 3 of its standard errors, other names the search gave, and the
section's median time.
"""

from __future__ import annotations

import argparse
import math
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
from tests.support.diagnose_cases import SINGLE, session_with  # noqa: E402

#: case -> (hidden effects, the true gain or None, wrench offset, a turn of the sensor (rad))
CASES = {
    "none": ({"none": None}, None, (0.0, 0.0, 0.0), 0.0),
    "gain 1.10": ({"wrench_scale": 1.10}, 1.10, (0.0, 0.0, 0.0), 0.0),
    "gain 0.92 + offset": ({"wrench_scale": 0.92}, 0.92, (0.04, -0.03, 0.0), 0.0),
    "turned 0.1 rad": ({"none": None}, None, (0.0, 0.0, 0.0), 0.1),
}
#: the catalogue's effects alone at 2.5-4 noise sigmas on the tip (tests/support/diagnose_cases.py)
CASES.update({name: ((name,), None, (0.0, 0.0, 0.0), 0.0) for name in SINGLE})


def _config(case: str, seed: int, samples: int):
    effects, _, offset, _ = CASES[case]
    if isinstance(effects, tuple):
        cfg = session_with(effects, seed)
        return replace(cfg, n_samples=samples)
    return replace(D.random_config(seed, n_samples=samples), effects=effects, wrench_offset=offset)


def _turn(path: Path, angle: float) -> None:
    """Rotate the recorded fx_w, fy_w of a written session by ``angle`` (a mounting turn)."""
    lines = path.read_text().splitlines()
    head = lines[0].split(",")
    ix, iy = head.index("fx_w"), head.index("fy_w")
    c, s = math.cos(angle), math.sin(angle)
    out = [lines[0]]
    for line in lines[1:]:
        cells = line.split(",")
        fx, fy = float(cells[ix]), float(cells[iy])
        cells[ix], cells[iy] = repr(c * fx - s * fy), repr(s * fx + c * fy)
        out.append(",".join(cells))
    path.write_text("\n".join(out) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--cases", nargs="*", default=list(CASES), choices=list(CASES))
    args = ap.parse_args()
    print(f"{'case':<20}{'inconsistent':>13}{'wrench_scale':>13}{'not judged':>11}"
          f"{'|g err| med':>12}{'g in 3 se':>10}{'section ms':>11}  other names")
    with tempfile.TemporaryDirectory() as tmp:
        for case in args.cases:
            _, gain, _, turn = CASES[case]
            flagged = named = skipped = inside = 0
            errs, cost, others = [], [], {}
            for seed in range(args.seeds):
                cfg = _config(case, seed, args.samples)
                tag = "".join(ch if ch.isalnum() else "_" for ch in case)
                path = write_session(simulate_session(cfg), Path(tmp), f"{tag}_{seed}")[0]
                if turn:
                    _turn(path, turn)
                rep = diagnose(path, progress=None, plots=False)
                v = rep.summary["wrench"]["verdict"]
                skipped += v["verdict"] == "not judged"
                flagged += v["verdict"] == "inconsistent"
                named += v["wrench_scale_named"]
                for e in rep.named_effects:
                    if e != "wrench_scale":
                        others[e] = others.get(e, 0) + 1
                if gain is not None and "gain" in v:
                    errs.append(abs(v["gain"]["value"] - gain))
                    inside += abs(v["gain"]["value"] - gain) <= 3 * v["gain"]["se"]
                ds = rep.data
                t0 = time.perf_counter()
                W.wrench_section(ds, Rows.from_dataset(ds), rep.test, rep.summary)
                cost.append((time.perf_counter() - t0) * 1e3)
                print(f"  {case} seed {seed}: {v['verdict']}, named {rep.named_effects}",
                      file=sys.stderr, flush=True)
            n = args.seeds
            med = f"{np.median(errs):.2g}" if errs else "-"
            ins = f"{inside}/{len(errs)}" if errs else "-"
            other = ", ".join(f"{k} {c}/{n}" for k, c in sorted(others.items())) or "-"
            print(f"{case:<20}{flagged:>10}/{n:<2}{named:>10}/{n:<2}{skipped:>8}/{n:<2}{med:>12}"
                  f"{ins:>10}{np.median(cost):>11.1f}  {other}", flush=True)


if __name__ == "__main__":
    main()
