"""A seeded random sample of cosmic-ray's mutants of src/flexjac/, each run against its module's tests.

    python tools/mutation_sample/run.py [--seed 28] [--size 300] [--jobs 2] [--json out/mutation-sample.json]
    python tools/mutation_sample/run.py --rerun out/mutation-sample.json   # its survivors only

cosmic-ray (its operators, its session db) makes every mutant; this driver samples from them and
runs them, because cosmic-ray's own runner runs one test command for every mutant and the whole
suite per mutant is minutes.  Each mutant is applied to a scratch copy of the checkout (one per
job, so the worktree is never mutated) and runs only the test files of testmap.py with `-x`;
a run past its time limit counts as killed by timeout, apart from the plain kills.  A survivor whose
id is in equivalent.toml, with the reason beside it, counts as equivalent and leaves the score's
denominator.  See docs/testing.md, "## Mutation".
"""

from __future__ import annotations

import argparse
import ast
import json
import os
import queue
import random
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
from testmap import test_files  # noqa: E402  (a sibling file of this script, not a package)

SRC = ROOT / "src" / "flexjac"
# Operators whose mutated text is drawn at random each time it is made: no stable id names them.
RANDOM_OPERATORS = {"core/VariableReplacer", "core/VariableInserter"}
# Functions whose text no promise covers.
NO_PROMISE = {"__repr__", "__str__"}
# Progress and log lines: what they print is for a person watching, not a result.
PROGRESS = re.compile(r"^\s*(print|log|logger|LOG|_log|progress|_progress|say)\w*(\.\w+)?\(")
# Keyword arguments of a figure call that set its look (sizes, line widths, transparency): a
# literal given to one of them is layout, which no promise covers and no result depends on.
LAYOUT_KEYWORDS = {"fontsize", "figsize", "dpi", "lw", "linewidth", "linewidths", "ms", "markersize",
                   "s", "zorder", "capsize", "alpha", "xlim", "ylim"}
IGNORE = shutil.ignore_patterns(".venv", ".git", "out", "build", "mutants", ".ruff_cache", "bench",
                                ".hypothesis", "*.egg-info")


def _annotation_spans(tree: ast.AST) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """(start, end) (line, col) of every annotation: not evaluated (`from __future__ import annotations`)."""
    nodes = []
    for node in ast.walk(tree):
        if isinstance(node, ast.arg | ast.AnnAssign) and node.annotation is not None:
            nodes.append(node.annotation)
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.returns is not None:
            nodes.append(node.returns)
    return [((n.lineno, n.col_offset), (n.end_lineno, n.end_col_offset)) for n in nodes]


def _layout_spans(tree: ast.AST) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """(start, end) of every literal given to a LAYOUT_KEYWORDS argument (`fontsize=8`,
    `figsize=(16, 8.5)`); a name or an expression there (`alpha=alpha`) is not layout."""
    nodes = [kw.value for node in ast.walk(tree) if isinstance(node, ast.Call) for kw in node.keywords
             if kw.arg in LAYOUT_KEYWORDS and all(isinstance(n, ast.Constant | ast.Tuple | ast.UnaryOp
                                                                 | ast.unaryop | ast.expr_context)
                                                  for n in ast.walk(kw.value))]
    return [((n.lineno, n.col_offset), (n.end_lineno, n.end_col_offset)) for n in nodes]


def import_time_lines(source: str) -> set[int]:
    """Lines that run when the module is imported, not when a function is called: module- and
    class-level statements, and each def's header (its decorators and default values).

    Coverage records such a line under whichever test first imported the module in its process,
    so the map's tests for it are an accident of test order; a mutant there runs the module's
    own test files too."""
    tree = ast.parse(source)
    body: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda):
            stmts = node.body if isinstance(node.body, list) else [node.body]
            for stmt in stmts:
                body.update(range(stmt.lineno, (stmt.end_lineno or stmt.lineno) + 1))
    return set(range(1, len(source.splitlines()) + 1)) - body


def candidates(db_path: Path) -> tuple[list[dict], dict[str, int]]:
    """Every cosmic-ray mutant of src/flexjac/ (its `init` into a session db), less the excluded."""
    from cosmic_ray.commands.init import init
    from cosmic_ray.work_db import WorkDB, use_db

    modules = sorted(p for p in SRC.rglob("*.py") if "__pycache__" not in p.parts)
    db_path.parent.mkdir(parents=True, exist_ok=True)
    db_path.unlink(missing_ok=True)
    with use_db(str(db_path), WorkDB.Mode.create) as db:
        init(modules, db, {})
        items = [item.mutations[0] for item in db.work_items]
    sources = {p: p.read_text(encoding="utf-8") for p in modules}
    trees = {p: ast.parse(s) for p, s in sources.items()}
    spans = {p: _annotation_spans(t) for p, t in trees.items()}
    layout = {p: _layout_spans(t) for p, t in trees.items()}
    excluded = {"random operator": 0, "__repr__/__str__": 0, "annotation": 0, "progress/log line": 0,
                "figure layout literal": 0}
    out = []
    for m in items:
        path = Path(m.module_path).resolve()
        line = sources[path].splitlines()[m.start_pos[0] - 1]
        if m.operator_name in RANDOM_OPERATORS:
            excluded["random operator"] += 1
        elif m.definition_name in NO_PROMISE:
            excluded["__repr__/__str__"] += 1
        elif any(a <= tuple(m.start_pos) and tuple(m.end_pos) <= b for a, b in spans[path]):
            excluded["annotation"] += 1
        elif PROGRESS.match(line):
            excluded["progress/log line"] += 1
        elif any(a <= tuple(m.start_pos) and tuple(m.end_pos) <= b for a, b in layout[path]):
            excluded["figure layout literal"] += 1
        else:
            out.append({"file": str(path.relative_to(SRC)), "operator": m.operator_name,
                        "occurrence": m.occurrence, "line": m.start_pos[0], "end_line": m.end_pos[0]})
    return out, excluded


def build_map(data: Path) -> dict[str, dict[int, list[str]]]:
    """Run the suite once with covmap.py: {file under src/flexjac/: {line: [node ids that run it]}}.

    The tests that only time or fuzz (testmap.SLOW) are left out, as they are for the mutants."""
    from testmap import SLOW

    for old in data.parent.glob(data.name + "*"):
        old.unlink()
    for old in data.parent.glob(data.name + "-durations.*"):
        old.unlink()
    env = dict(os.environ, PYTHONPATH=str(HERE), FLEXJAC_COVMAP=str(data.resolve()))
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "covmap", "-n", "2", "--dist", "loadfile",
           "-p", "no:cacheprovider", *(f"--ignore={f}" for f in sorted(SLOW))]
    subprocess.run(cmd, cwd=ROOT, env=env, check=False)
    return combine_map(data)


def combine_durations(data: Path) -> dict[str, float]:
    """{node id: seconds} from the files covmap.py wrote beside the data (`data`-durations.*)."""
    out: dict[str, float] = {}
    for path in data.parent.glob(data.name + "-durations.*.json"):
        out.update(json.loads(path.read_text(encoding="utf-8")))
    return out


# A test the map run did not time (new since the map) is assumed to take this long.
UNTIMED_S = 5.0
# What pytest takes to start and collect before the first test, on top of the tests' own time.
STARTUP_S = 20.0


def mutant_timeout(nodes: list[str], durations: dict[str, float], floor: float) -> float:
    """A mutant's time limit: three times what its tests took unmutated, plus pytest's start.

    A fixed limit would call a survivor whose tests simply take long "killed by timeout"; three
    times the unmutated time is a mutant that loops or slows the code down, which is a kill."""
    expected = sum(durations.get(n, UNTIMED_S) for n in nodes)
    return max(floor, 3.0 * expected + STARTUP_S)


def combine_map(data: Path) -> dict[str, dict[int, list[str]]]:
    """The map from the data files covmap.py wrote (`data`.*)."""
    from coverage import Coverage

    cov = Coverage(data_file=str(data), config_file=False)
    cov.combine([str(p) for p in data.parent.glob(data.name + ".*")])
    cov_data = cov.get_data()
    out: dict[str, dict[int, list[str]]] = {}
    for name in cov_data.measured_files():
        path = Path(name).resolve()
        if SRC not in path.parents:
            continue
        by_line = cov_data.contexts_by_lineno(name)
        out[str(path.relative_to(SRC))] = {ln: sorted(c for c in ctx if c) for ln, ctx in by_line.items()
                                           if any(ctx)}
    return out


def stratum(rel: str) -> str:
    """The feature a module belongs to: its package under src/flexjac/, or 'top' for a top-level module."""
    parts = Path(rel).parts
    return parts[0] if len(parts) > 1 else "top"


def sample(cands: list[dict], size: int, seed: int) -> list[dict]:
    """`size` mutants drawn with `seed`, stratified by feature: each gets its share of `size` in
    proportion to its mutants (largest remainder), and at least a floor (8 in a sample of 300),
    so that a small feature is still represented."""
    rng = random.Random(seed)
    groups: dict[str, list[dict]] = {}
    for c in cands:
        groups.setdefault(stratum(c["file"]), []).append(c)
    floor = max(1, min(8, size // (2 * len(groups))))
    total = len(cands)
    quota = {g: min(len(v), max(floor, size * len(v) // total)) for g, v in sorted(groups.items())}
    spare = size - sum(quota.values())
    by_rest = sorted(groups, key=lambda g: -(size * len(groups[g]) / total - size * len(groups[g]) // total))
    while spare > 0 and any(quota[g] < len(groups[g]) for g in groups):
        for g in by_rest:
            if spare > 0 and quota[g] < len(groups[g]):
                quota[g] += 1
                spare -= 1
    picked = [m for g in sorted(groups) for m in rng.sample(groups[g], quota[g])]
    rng.shuffle(picked)
    return picked


def mutate(mutant: dict) -> tuple[str, str]:
    """(original, mutated) text of the mutant's module; also fills its stable id."""
    from cosmic_ray.mutating import mutate_code
    from cosmic_ray.plugins import get_operator

    original = (SRC / mutant["file"]).read_text(encoding="utf-8")
    mutated = mutate_code(original, get_operator(mutant["operator"])(), mutant["occurrence"])
    if mutated is None:
        raise RuntimeError(f"cosmic-ray made no mutant for {mutant}")
    line = mutant["line"]
    new = mutated.splitlines()[line - 1].strip() if line <= len(mutated.splitlines()) else ""
    mutant["id"] = f"{mutant['file']}:{line}:{mutant['operator']}:{new}"
    return original, mutated


def run_one(mutant: dict, scratch: Path, floor: float, covmap: dict, covmap_mtime: float,
            durations: dict[str, float]) -> dict:
    """Apply the mutant to `scratch`, run its tests, restore the file: the mutant's record."""
    original, mutated = mutate(mutant)
    target = scratch / "src" / "flexjac" / mutant["file"]
    cache = target.parent / "__pycache__"
    rel = Path(mutant["file"])
    lines = covmap.get(mutant["file"], {})
    covering = sorted({t for ln in range(mutant["line"], mutant.get("end_line", mutant["line"]) + 1)
                       for t in lines.get(ln, lines.get(str(ln), []))})
    specific = test_files(scratch, rel)
    if covering:
        # every test of the files that run the line: a module- or session-scoped fixture runs
        # under the context of the first test that asks for it, so the test that checks what the
        # fixture computed is in the same file but not always among the line's contexts
        files_run = {t.split("::")[0] for t in covering}
        covering = sorted(set(covering) | {t for t in durations if t.split("::")[0] in files_run})
    at_import = bool(set(range(mutant["line"], mutant.get("end_line", mutant["line"]) + 1))
                     & import_time_lines(original))
    if covering and at_import:
        # the map's tests for an import-time line are those that happened to import it first
        covering = sorted(set(covering) | set(specific))
    if covering:
        # the tests that run the mutated line, those of the module's own test files first and the
        # fastest first within each (-x stops at the first kill); then the module's test files
        # changed since the map was made (a new test is not in it yet)
        own = set(specific)
        files = sorted(covering, key=lambda t: (t.split("::")[0] not in own,
                                                durations.get(t, UNTIMED_S), t))
        files += [f for f in specific if (scratch / f).stat().st_mtime > covmap_mtime]
        selection = "coverage + module tests" if at_import else "coverage"
    else:
        # a line run only at import, or only in a child process (the CLI): the module's test files
        files, selection = specific, "folder"
    timeout = mutant_timeout(files, durations, floor) if selection == "coverage" else max(floor, 300.0)
    if at_import and covering:
        timeout = max(timeout, 300.0)  # whole test files: no per-test times for them
    env = dict(os.environ, PYTHONPATH=str(scratch / "src"), PYTHONDONTWRITEBYTECODE="1")
    # A module that writes the flexjac cache gets a fresh one, so it cannot leave a wrong entry
    # that a later mutant's tests would read; the others share one per job (builds once).
    fresh = "cache_dir" in original
    tmp = tempfile.mkdtemp(prefix="fj-mut-cache-") if fresh else None
    env["FLEXJAC_CACHE_DIR"] = tmp or str(scratch / ".flexjac-cache")
    cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-rfE", "--no-header",
           "-p", "no:randomly", *files]
    start = time.monotonic()
    try:
        for pyc in cache.glob(f"{target.stem}.*.pyc"):
            pyc.unlink()
        target.write_text(mutated, encoding="utf-8")
        try:
            proc = subprocess.run(cmd, cwd=scratch, env=env, capture_output=True, text=True,
                                  timeout=timeout, start_new_session=True)
            rc, out = proc.returncode, proc.stdout + proc.stderr
        except subprocess.TimeoutExpired as exc:
            rc, out = None, (exc.stdout or b"").decode(errors="replace") if isinstance(exc.stdout, bytes) \
                else (exc.stdout or "")
    finally:
        target.write_text(original, encoding="utf-8")
        for pyc in cache.glob(f"{target.stem}.*.pyc"):
            pyc.unlink()
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    seconds = round(time.monotonic() - start, 1)
    killer = re.search(r"^(?:FAILED|ERROR) (\S+)", out, re.M)
    status = {None: "timeout", 0: "survived", 1: "killed", 5: "no tests"}.get(rc, "killed")
    return {**mutant, "status": status, "returncode": rc, "seconds": seconds,
            "killed_by": killer.group(1) if killer else (f"pytest exit {rc}" if status == "killed" else None),
            "selection": selection, "tests": len(files), "timeout": round(timeout),
            "tail": out.strip().splitlines()[-3:] if status != "killed" else []}


def load_equivalent() -> dict[str, str]:
    path = HERE / "equivalent.toml"
    if not path.exists():
        return {}
    return {e["id"]: e["why"] for e in tomllib.loads(path.read_text(encoding="utf-8")).get("equivalent", [])}


def summarize(results: list[dict], seed: int, seconds: float, jobs: int, cands: int,
              excluded: dict[str, int]) -> dict:
    equivalent = load_equivalent()
    for r in results:
        if r["status"] == "survived" and r["id"] in equivalent:
            r["status"], r["why"] = "equivalent", equivalent[r["id"]]
    count = {s: sum(r["status"] == s for r in results)
             for s in ("killed", "timeout", "survived", "equivalent", "no tests")}
    scored = len(results) - count["equivalent"] - count["no tests"]
    score = (count["killed"] + count["timeout"]) / scored if scored else 0.0
    per = {}
    for r in results:
        g = per.setdefault(stratum(r["file"]), {"size": 0, "killed": 0})
        g["size"] += 1
        g["killed"] += r["status"] in ("killed", "timeout")
    return {"tool": "cosmic-ray", "seed": seed, "size": len(results), "candidates": cands,
            "excluded": excluded, "jobs": jobs, "seconds": round(seconds, 1), "counts": count,
            "score": round(score, 4), "per_feature": per, "mutants": results}


def report(summary: dict) -> str:
    c = summary["counts"]
    lines = [f"# Mutation sample: {summary['score']:.1%} killed",
             "", f"cosmic-ray mutants of src/flexjac/: {summary['candidates']} candidates, "
             f"seed {summary['seed']}, sample {summary['size']}, {summary['jobs']} jobs, "
             f"{summary['seconds'] / 60:.1f} min.",
             f"killed {c['killed']}, by timeout {c['timeout']}, survived {c['survived']}, "
             f"equivalent {c['equivalent']}, no tests {c['no tests']}.", "", "| feature | killed / size |",
             "| --- | --- |"]
    lines += [f"| {g} | {v['killed']} / {v['size']} |" for g, v in sorted(summary["per_feature"].items())]
    survivors = [m for m in summary["mutants"] if m["status"] in ("survived", "no tests")]
    lines += ["", f"## Survivors ({len(survivors)})", ""] + [f"- `{m['id']}`" for m in survivors]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=28)
    ap.add_argument("--size", type=int, default=300)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="least seconds per mutant (else 3x its tests' unmutated time + 20 s)")
    ap.add_argument("--json", type=Path, default=ROOT / "out" / "mutation-sample.json")
    ap.add_argument("--rerun", type=Path, help="an earlier --json: run its survivors again")
    ap.add_argument("--map", type=Path, help="a coverage map written earlier (else one is built)")
    args = ap.parse_args(argv)

    start = time.monotonic()
    work = args.json.parent / "mutation-sample"
    work.mkdir(parents=True, exist_ok=True)
    if args.rerun and not args.map and (work / "covmap.json").exists():
        args.map = work / "covmap.json"
    if args.map:
        covmap = json.loads(args.map.read_text(encoding="utf-8"))
        map_mtime = args.map.stat().st_mtime
        timed = args.map.with_name("durations.json")
        durations = json.loads(timed.read_text(encoding="utf-8")) if timed.exists() else {}
    else:
        covmap = build_map(work / "covmap.data")
        durations = combine_durations(work / "covmap.data")
        (work / "covmap.json").write_text(json.dumps(covmap), encoding="utf-8")
        (work / "durations.json").write_text(json.dumps(durations), encoding="utf-8")
        map_mtime = (work / "covmap.json").stat().st_mtime
    print(f"coverage map: {sum(len(v) for v in covmap.values())} lines, "
          f"{time.monotonic() - start:.0f} s", flush=True)

    if args.rerun:
        earlier = json.loads(args.rerun.read_text(encoding="utf-8"))
        from testmap import SLOW

        # again: what was not killed, and what only a test that is no verdict (testmap.SLOW) killed
        picked = [{k: m[k] for k in ("file", "operator", "occurrence", "line", "end_line")}
                  for m in earlier["mutants"] if m["status"] in ("survived", "equivalent", "no tests")
                  or (m.get("killed_by") or "").split("::")[0] in SLOW]
        ncand, excluded = earlier["candidates"], earlier["excluded"]
    else:
        cands, excluded = candidates(work / "session.sqlite")
        picked, ncand = sample(cands, args.size, args.seed), len(cands)
    print(f"{len(picked)} mutants of {ncand}", flush=True)

    workdir = Path(tempfile.mkdtemp(prefix="flexjac-mutation-"))
    slots: queue.Queue[Path] = queue.Queue()
    for j in range(args.jobs):
        shutil.copytree(ROOT, workdir / f"w{j}", ignore=IGNORE, symlinks=True)  # keeps mtimes
        slots.put(workdir / f"w{j}")

    partial = work / "partial.jsonl"
    partial.unlink(missing_ok=True)
    lock = threading.Lock()

    def job(m: dict) -> dict:
        scratch = slots.get()
        try:
            r = run_one(m, scratch, args.timeout, covmap, map_mtime, durations)
        finally:
            slots.put(scratch)
        print(f"{r['status']:9} {r['seconds']:6.1f}s {r['id']}", flush=True)
        with lock, open(partial, "a", encoding="utf-8") as f:  # what an interrupted run leaves
            f.write(json.dumps(r) + "\n")
        return r

    try:
        with ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(job, picked))
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    summary = summarize(results, args.seed, time.monotonic() - start, args.jobs, ncand, excluded)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    out = args.json if not args.rerun else args.json.with_name(args.json.stem + "-rerun.json")
    out.write_text(json.dumps(summary, indent=1), encoding="utf-8")
    out.with_suffix(".md").write_text(report(summary), encoding="utf-8")
    print(report(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
