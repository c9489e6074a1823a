"""Rates of `flexjac diagnose`'s verdict and names over seeded sweeps (docs/diagnose.md).

    .venv/bin/python tools/measure/diagnose_verdict.py [--seeds 40] [--effect-seeds 10]
        [--parts null open catalogue threes] [--faults NAME ...] [--jobs 1]

Sessions (400 samples, random shaft, stiffness, port, loads and noise: tests/support/diagnose_sessions.py):

- ``null``: no effect, the elastica's departure from the linear beam scaled to <= 1 % of the
  floor (as tests/diagnose/test_none.py), half of them without the sidecar's noise: the
  share named ``none`` and judged ``explained``;
- ``catalogue``: each effect of the catalogue hidden alone at 2.5-4 noise sigmas
  (tests/diagnose/test_effects.py): the share where every hidden effect is named
  (large_deflection the only other name) and judged explained; max held-out RMS / true model;
- ``threes``: three effects hidden at once, the defaults (no --max-effects);
- ``open``: a fault outside the catalogue (tests/support/diagnose_open_world.py) with a gap of
  1.5-4x the floor: the share judged ``unexplained``, and ``unexplained`` with no name.

Prints one line per case; the wall time per diagnosis (median, max; with --jobs N the
sessions run in N processes, each time that of one diagnosis in its process).  On stderr,
one line per session: its wall and CPU time and its answer (JSON: verdict, names, each
step's name and not-named candidates, the partial effects), to compare two versions of the
code session by session.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # tests.support

from flexjac.diagnose import diagnose  # noqa: E402
from tests.support import diagnose_open_world as O  # noqa: E402
from tests.support import diagnose_sessions as D  # noqa: E402
from tests.support.diagnose_cases import SINGLE, THREES, named_all, session_with  # noqa: E402

TRIPLES = THREES + [("distributed_load", "tip_angle_bias", "port_compliance"),
                    ("wrist_clamp", "tip_angle_bias", "distributed_load")]


def run(csv_path: Path, label: str = ""):
    """(report, (wall s, CPU s of this process: the machine's other load left out)); one
    line per session on stderr (to find the worst case)."""
    t0, c0 = time.perf_counter(), time.process_time()
    rep = diagnose(csv_path, progress=None)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    print(f"{label}: wall {wall:.1f} s CPU {cpu:.1f} s, {len(rep.summary['steps'])} steps; "
          f"answer {json.dumps(answer(rep.summary))}", file=sys.stderr, flush=True)
    return rep, (wall, cpu)


def answer(summary: dict) -> dict:
    """What a speed change must leave as it is: the verdict, the names, each step's name and
    not-named candidates, the partial (stand-in) effects."""
    partial = summary["verdict"].get("partial")
    wrench = (summary.get("wrench") or {}).get("verdict") or {}
    return {"verdict": summary["verdict"]["verdict"], "named": summary["named_effects"],
            "wrench": wrench.get("verdict"),
            "steps": [[s["name"], [c["name"] for c in s["not_named"]]] for s in summary["steps"]],
            "partial": partial["effects"] if partial else None}


def ratio(after: dict, ref: dict) -> float:
    return max(after[k] / ref[k] for k in after)


def line(label: str, parts: list[str], times: list[tuple]) -> None:
    wall, cpu = np.array(times).T
    print(f"{label:<46} " + "  ".join(parts) + f"  time median {np.median(wall):.1f} s max "
          f"{max(wall):.1f} s (CPU median {np.median(cpu):.1f} s max {max(cpu):.1f} s)", flush=True)


#: map(function, items): the built-in one, or a process pool's with --jobs > 1
MAP = map


def null_one(seed: int) -> tuple:
    cfg = D.random_config(seed)
    dep = max(D.departure(cfg))
    if dep > 0.01:
        cfg = D.scale_load(cfg, (0.01 / dep) ** 0.5)
    with tempfile.TemporaryDirectory() as tmp:
        csv_path, _ = D.write(cfg, Path(tmp))
        if seed % 2:
            meta = json.loads(csv_path.with_suffix(".json").read_text())
            del meta["noise"]
            csv_path.with_suffix(".json").write_text(json.dumps(meta))
        rep, t = run(csv_path, f"null seed {seed}")
    return seed, rep.named_effects, rep.summary["verdict"]["verdict"], t


def null(seeds) -> dict:
    ok, explained, times, named = 0, 0, [], []
    for seed, names, v, t in MAP(null_one, seeds):
        times.append(t)
        explained += v == "explained"
        ok += v == "explained" and not names
        if names or v != "explained":
            named.append((seed, names, v))
    n = len(seeds)
    line("null", [f"none+explained {ok}/{n}", f"explained {explained}/{n}",
                  f"unexplained {n - explained}/{n}", f"others {named}"], times)
    return {"n": n, "none_explained": ok, "explained": explained,
            "max_time_s": max(t[0] for t in times)}


def catalogue_one(item) -> tuple:
    case, seed = item
    with tempfile.TemporaryDirectory() as tmp:
        csv_path, session = D.write(session_with(case, seed), Path(tmp))
        rep, t = run(csv_path, f"{'+'.join(case)} seed {seed}")
    return (named_all(rep, case), rep.summary["verdict"]["verdict"] == "explained",
            ratio(rep.summary["gap"]["after"], D.truth_rms(session, rep.test)), t,
            (seed, rep.named_effects))


def catalogue(cases, seeds, label: str) -> dict:
    out = {}
    for case in cases:
        hits, explained, worst, times, misses = 0, 0, 0.0, [], []
        for hit, ok, r, t, names in MAP(catalogue_one, [(case, seed) for seed in seeds]):
            times.append(t)
            hits += hit
            explained += ok
            worst = max(worst, r)
            if not (hit and ok):
                misses.append(names)
        n = len(seeds)
        line(f"{label} {'+'.join(case)}", [f"named {hits}/{n}", f"explained {explained}/{n}",
                                           f"max RMS/true {worst:.3f}", f"misses {misses}"], times)
        out[case] = {"n": n, "named": hits, "explained": explained, "worst_over_truth": worst}
    return out


def open_one(item) -> tuple:
    fault, seed = item
    target = float(np.random.default_rng(seed).uniform(1.5, 4.0))
    session, amp, _ = O.faulty_session(seed, fault, target)
    with tempfile.TemporaryDirectory() as tmp:
        rep, t = run(O.write(session, Path(tmp)), f"{fault} seed {seed}")
    v = rep.summary["verdict"]["verdict"] == "unexplained"
    return (v, rep.named_effects, ratio(rep.summary["gap"]["after"],
                                        O.oracle_rms(session, fault, amp, rep.test)), t, seed)


def open_world(seeds, faults=O.FAULTS) -> dict:
    out = {}
    for fault in faults:
        unexplained, clean, worst, times, names = 0, 0, 0.0, [], []
        for v, named, r, t, seed in MAP(open_one, [(fault, seed) for seed in seeds]):
            times.append(t)
            unexplained += v
            clean += v and not named
            if named:
                names.append((seed, named))
            worst = max(worst, r)
        n = len(seeds)
        line(f"open {fault}", [f"unexplained {unexplained}/{n}", f"unexplained+no name {clean}/{n}",
                               f"RMS after/oracle max {worst:.2f}", f"named {names}"], times)
        out[fault] = {"n": n, "unexplained": unexplained, "clean": clean}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=40, help="null and open-world sessions per case")
    parser.add_argument("--effect-seeds", type=int, default=10, help="catalogue sessions per case")
    parser.add_argument("--parts", nargs="+", default=["null", "open", "catalogue", "threes"])
    parser.add_argument("--effects", nargs="+", default=list(SINGLE), choices=SINGLE,
                        help="the catalogue effects of the catalogue part")
    parser.add_argument("--threes", type=int, nargs="+", default=list(range(len(TRIPLES))),
                        help="indices of TRIPLES for the threes part")
    parser.add_argument("--faults", nargs="+", default=list(O.FAULTS), choices=O.FAULTS,
                        help="the out-of-catalogue faults of the open part")
    parser.add_argument("--jobs", type=int, default=1, help="sessions diagnosed in parallel")
    args = parser.parse_args()
    global MAP
    if args.jobs > 1:
        pool = multiprocessing.get_context("spawn").Pool(args.jobs)
        MAP = pool.imap
    if "null" in args.parts:
        null(range(args.seeds))
    if "open" in args.parts:
        open_world(range(500, 500 + args.seeds), args.faults)
    if "catalogue" in args.parts:
        catalogue([(e,) for e in args.effects], range(400, 400 + args.effect_seeds), "alone")
    if "threes" in args.parts:
        catalogue([TRIPLES[i] for i in args.threes], range(600, 600 + args.effect_seeds), "three")


if __name__ == "__main__":
    main()
