"""A session unlike the rest of the fleet (docs/diagnose.md, "Many sessions"): the issue's
fleet, seeded, many times over.

    python tools/measure/fleet_outlier.py [--fleets 20] [--sessions 6] [--rows 400]

Each fleet is one instrument (the ZEUS shaft, the simulator's defaults) recorded once a day,
its port spring softening 3 % a day (port_compliance k = 1200 N/m x 0.97^day), and one session
(day = fleet number mod sessions) whose tip tracker sits 5 mm behind the tip
(tip_sensor_offset).  Every session is diagnosed with the default options (flexjac.diagnose
.fleet.diagnose_fleet, one process, no plots).  Prints per fleet what the findings named, and
the rates: the faulty session named in a finding, named as "unlike the rest" (the effect of
one session only) or as a parameter outside the spread, healthy sessions named in such a
finding (false), and the drift of k found.
"""

from __future__ import annotations

import argparse
import json
import resource
import tempfile
import time
from datetime import UTC, datetime, timedelta
from pathlib import Path

from flexjac.diagnose.fleet import diagnose_fleet
from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

K0, SOFTENING, OFFSET_M = 1200.0, 0.97, 0.005


def make_fleet(folder: Path, fleet: int, sessions: int, rows: int) -> str:
    """Write the fleet's sessions; returns the faulty session's name."""
    faulty = fleet % sessions
    for day in range(sessions):
        effects = {"port_compliance": K0 * SOFTENING**day}
        if day == faulty:
            effects["tip_sensor_offset"] = OFFSET_M
        cfg = SessionConfig(n_samples=rows, seed=10_000 * (fleet + 1) + day, effects=effects)
        _, sidecar, answers = write_session(simulate_session(cfg), folder, f"day{day:02d}")
        answers.unlink()
        meta = json.loads(sidecar.read_text())
        meta["recorded_at"] = (datetime(2026, 3, 2, 9, tzinfo=UTC) + timedelta(days=day)).isoformat()
        sidecar.write_text(json.dumps(meta))
    return f"day{faulty:02d}"


def _cpu() -> float:
    """CPU seconds of this process and its finished workers."""
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + kids.ru_utime + kids.ru_stime


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--fleets", type=int, default=20)
    ap.add_argument("--sessions", type=int, default=6)
    ap.add_argument("--rows", type=int, default=400)
    args = ap.parse_args()
    hit = rare_hit = odd_hit = false = drift = 0
    healthy = 0
    t0 = _cpu()
    with tempfile.TemporaryDirectory() as tmp:
        for f in range(args.fleets):
            folder = Path(tmp) / f"fleet{f}"
            folder.mkdir()
            faulty = make_fleet(folder, f, args.sessions, args.rows)
            fleet = diagnose_fleet([folder], out_dir=Path(tmp) / f"out{f}", jobs=1, plots=False)
            rare = {s for r in fleet["rare_effects"] for s in r["sessions"]}
            odd = {o["session"] for o in fleet["outliers"]}
            rare_hit += faulty in rare
            odd_hit += faulty in odd
            hit += faulty in rare | odd
            wrong = (rare | odd) - {faulty}
            false += len(wrong)
            healthy += args.sessions - 1
            tr = (fleet["trends"].get("port_compliance") or {}).get("trend") or {}
            drift += bool(tr.get("significant")) and tr.get("slope", 0) < 0
            named = {s["name"]: s["named_effects"] for s in fleet["sessions"]}
            print(f"fleet {f}: faulty {faulty} named {named[faulty]}; findings: "
                  + " | ".join(fleet["findings"]), flush=True)
    n = args.fleets
    print(f"\nfaulty session named in a finding: {hit}/{n} (as the effect of one session only "
          f"{rare_hit}/{n}, as a parameter outside the spread {odd_hit}/{n}); healthy sessions "
          f"named in such a finding: {false}/{healthy}; k's drift significant (k falling: the "
          f"spring softens) {drift}/{n}; CPU {time.process_time() - t0:.0f} s")


if __name__ == "__main__":
    main()
