"""How long `flexjac diagnose FOLDER` takes on a fleet: 100 simulated sessions of 400 rows
on 2 local processes (the figure for docs/diagnose.md, "Many sessions").

    .venv/bin/python tools/measure/fleet.py [--sessions 100] [--rows 400] [--jobs 2] [--keep DIR]

The sessions (flexjac_truth) are one instrument, the ZEUS shaft, recorded once a day, whose
stiffness drifts: kappa goes linearly from 0.5 to 0.3 across the fleet (the sidecars carry
recorded_at).  Simulating them is not timed; the command is timed as a user runs it
(a subprocess, default options: 2000 bootstrap draws, up to 2 effects, plots), and the
fleet report's per-session runtimes are summarised, with the CPU time the command and its
workers used (on a machine shared with other work, CPU time / jobs is what the wall time
would be on idle cores).  Prints the command, the wall time and
what the fleet report found.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np

KAPPA = (0.5, 0.3)


def make_session(job: tuple[Path, int, int, int]) -> str:
    from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

    folder, i, n, rows = job
    kappa = KAPPA[0] + (KAPPA[1] - KAPPA[0]) * i / max(n - 1, 1)
    session = simulate_session(SessionConfig(n_samples=rows, seed=1000 + i,
                                             effects={"stiffness_scale": kappa}))
    _, sidecar, answers = write_session(session, folder, f"session{i:03d}")
    answers.unlink()  # the fleet holds what a user has: CSV and sidecar
    meta = json.loads(sidecar.read_text())
    meta["recorded_at"] = (datetime(2026, 1, 5, 9, 0, tzinfo=UTC) + timedelta(days=i)).isoformat()
    sidecar.write_text(json.dumps(meta, indent=1) + "\n")
    return sidecar.name


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sessions", type=int, default=100)
    parser.add_argument("--rows", type=int, default=400)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--keep", type=Path, default=None,
                        help="simulate into this folder and keep it (default: a temporary one)")
    parser.add_argument("extra", nargs="*", help="more options for flexjac diagnose (after --)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        base = args.keep or Path(tmp)
        data, out = base / "fleet", base / "fleet-diagnosis"
        data.mkdir(parents=True, exist_ok=True)
        t0 = time.perf_counter()
        with ProcessPoolExecutor(args.jobs) as pool:
            list(pool.map(make_session, [(data, i, args.sessions, args.rows) for i in range(args.sessions)]))
        print(f"simulated {args.sessions} sessions of {args.rows} rows into {data} in "
              f"{time.perf_counter() - t0:.0f} s (not timed below)", file=sys.stderr)
        command = [sys.executable, "-m", "flexjac", "diagnose", str(data), "--jobs", str(args.jobs),
                   "--out", str(out), "--quiet", *args.extra]
        load = os.getloadavg()[0]
        cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        proc = subprocess.run(command, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        # the command and its workers (waited for, so counted): what the work costs whatever
        # else shares the cores
        cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
        fleet = json.loads((out / "fleet.json").read_text())
        runtimes = np.array([s["runtime_s"] for s in fleet["sessions"] if s["status"] == "diagnosed"])
        print("$ flexjac " + " ".join(command[3:]))
        print(proc.stdout)
        if proc.stderr:
            print(proc.stderr, file=sys.stderr)
        print(f"exit code {proc.returncode}; wall time {wall:.1f} s for {args.sessions} sessions of "
              f"{args.rows} rows on {args.jobs} processes ({wall / args.sessions:.2f} s per session); "
              f"per session in its worker: median {np.median(runtimes):.1f} s, max {runtimes.max():.1f} s, "
              f"sum {runtimes.sum():.0f} s")
        print(f"CPU time of the command and its workers {cpu:.0f} s ({cpu / args.jobs:.0f} s per core: the "
              f"wall time on {args.jobs} otherwise idle cores); load average 1 min {load:.2f} before, "
              f"{os.getloadavg()[0]:.2f} after, on {os.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    sys.exit(main())
