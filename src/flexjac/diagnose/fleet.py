"""Many sessions: ``flexjac diagnose DIR`` or ``flexjac diagnose A.csv B.csv ...``.

Each session is diagnosed by :func:`flexjac.diagnose.diagnose`, unchanged, into its own
folder OUT/NAME/ (model.toml, report.json, the plots); the sessions run in parallel, in
local processes (``jobs``, spawned, so safe whatever the parent imported) or on a Dask
distributed scheduler (``scheduler``: an address, ``distributed.Client(address)``; the
workers must see the same files, a shared file system).  A session that is refused (a bad
dataset, one that contradicts the model) or fails is recorded with its message and the
others go on.  The fleet report (:mod:`.fleet_report`) then says which effects appear in
how many sessions and fits each parameter against the session's time or order
(:mod:`.trend`): an instrument whose stiffness or port drifts shows as a significant slope.

Session time: the sidecar's optional ``recorded_at`` (ISO-8601 date-time; without a zone
offset, UTC) when every session has one, else its optional ``session_index`` (a number)
when every session has one, else the order of the inputs (a folder's CSVs sorted by name;
files in the order given).  docs/diagnose.md, "Many sessions".
"""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import time
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path

from flexjac._runtime.outputs import OutputError, check_outputs, same_file
from flexjac.diagnose.session import output_paths as session_output_paths

from .report import jsonable

FLEET_FILES = ("fleet.json", "fleet.txt")
FLEET_PLOTS = ("fleet_effects.png", "fleet_trends.png")
DASK_MISSING = ("--scheduler needs Dask's distributed scheduler, which is not installed: "
                "pip install 'flexjac[dask]'")
# the workers run one session each: BLAS threads on top of the processes would oversubscribe
_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def find_sessions(inputs: Sequence[str | Path], *, need_sidecar: bool = True) -> tuple[list[Path], list[str]]:
    """The session CSVs of ``inputs`` (each a folder or a CSV file): a folder gives every
    NAME.csv in it (not its subfolders) that has its sidecar NAME.json beside it (any CSV if
    ``need_sidecar`` is False), sorted by name; files are kept in the order given.  Returns
    (csvs, notes on skipped files).  Raises ValueError for a path that does not exist, a
    folder without sessions, a session given twice or two sessions with the same NAME (their
    output folders would collide)."""
    csvs, notes = [], []
    for raw in inputs:
        path = Path(raw)
        if path.is_dir():
            found = sorted(p for p in path.iterdir() if p.suffix == ".csv" and p.is_file())
            kept = [p for p in found if not need_sidecar or p.with_suffix(".json").is_file()]
            notes += [f"{p}: skipped (no sidecar {p.with_suffix('.json').name} beside it)"
                      for p in found if p not in kept]
            if not kept:
                raise ValueError(f"{path}: no session in this folder (no NAME.csv with its "
                                 "sidecar NAME.json)")
            csvs += kept
        elif path.exists():
            csvs.append(path)
        else:
            raise ValueError(f"{path}: no such file or folder")
    seen: dict[str, Path] = {}
    for p in csvs:
        other = seen.setdefault(p.stem, p)
        if other is not p:
            what = "given twice" if other.resolve() == p.resolve() else f"and {other} have the same name"
            raise ValueError(f"{p}: {what}: each session gets the output folder OUT/{p.stem}/; "
                             "give each session once, with distinct names")
    return csvs, notes


def _sidecar_time(csv_path: Path) -> tuple[datetime | None, float | None]:
    """(recorded_at, session_index) from the sidecar; None where absent or unreadable (the
    loader then refuses an unreadable sidecar with its own message).  ValueError for a
    malformed value."""
    sidecar = csv_path.with_suffix(".json")
    try:
        meta = json.loads(sidecar.read_bytes().decode("utf-8-sig"))
    except (OSError, ValueError):
        return None, None
    if not isinstance(meta, dict):
        return None, None
    at, index = meta.get("recorded_at"), meta.get("session_index")
    if at is not None:
        try:
            at = datetime.fromisoformat(at) if isinstance(at, str) else None
        except ValueError:
            at = None
        if at is None:
            raise ValueError(f"{sidecar}: key 'recorded_at' must be an ISO-8601 date-time such as "
                             f"\"2026-03-14T09:30:00Z\", got {meta['recorded_at']!r}")
        at = at if at.tzinfo is not None else at.replace(tzinfo=UTC)
    if index is not None:
        if isinstance(index, bool) or not isinstance(index, (int, float)) or not math.isfinite(index):
            raise ValueError(f"{sidecar}: key 'session_index' must be a finite number, got {index!r}")
        index = float(index)
    return at, index


def read_times(csvs: Sequence[Path]) -> tuple[list, list, dict[int, str]]:
    """Each session's sidecar recorded_at (datetime) and session_index (float), None where
    absent, and {i: refusal} for a malformed one (that session is refused, the others go on)."""
    times, indices, bad = [], [], {}
    for i, p in enumerate(csvs):
        try:
            at, index = _sidecar_time(p)
        except ValueError as exc:
            at, index, bad[i] = None, None, str(exc)
        times.append(at)
        indices.append(index)
    return times, indices, bad


def session_axis(times: Sequence, indices: Sequence, used: Sequence[bool]) -> tuple[dict, list[float]]:
    """The axis the sessions are ordered on (module docstring), decided on the ``used``
    (diagnosed) sessions only: (axis {"kind", "unit", "origin", "note"}, x per session)."""
    good = [i for i, u in enumerate(used) if u]
    if good and all(times[i] is not None for i in good):
        origin = min(times[i] for i in good)
        x = [(t - origin).total_seconds() / 86400.0 if t is not None else math.nan for t in times]
        return ({"kind": "recorded_at", "unit": "days", "origin": origin.isoformat(),
                 "note": "days since the earliest session's recorded_at"}, x)
    if good and all(indices[i] is not None for i in good):
        x = [v if v is not None else math.nan for v in indices]
        return {"kind": "session_index", "unit": "-", "origin": None,
                "note": "the sidecars' session_index"}, x
    note = "the order of the inputs (a folder's sessions sorted by name)"
    partial = sum(times[i] is not None for i in good), sum(indices[i] is not None for i in good)
    if any(partial):
        note += (f"; recorded_at in {partial[0]} and session_index in {partial[1]} of the "
                 f"{len(good)} diagnosed sessions' sidecars: a key is used only when every one has it")
    return {"kind": "order", "unit": "-", "origin": None, "note": note}, [float(i) for i in range(len(times))]


def _extra_json(out_dir: Path, json_path: str | Path | None) -> list[Path]:
    """``--json FILE`` unless it is stdout or OUT/fleet.json itself (written anyway)."""
    if json_path in (None, "-") or same_file(Path(json_path), out_dir / "fleet.json"):
        return []
    return [Path(json_path)]


def fleet_output_paths(out_dir: Path, json_path: str | Path | None, plots: bool) -> list[Path]:
    """The fleet's own files (the sessions' are in OUT/NAME/)."""
    paths = [out_dir / f for f in FLEET_FILES] + ([out_dir / f for f in FLEET_PLOTS] if plots else [])
    return paths + _extra_json(out_dir, json_path)


def _message(exc: BaseException) -> str:
    if isinstance(exc, OSError):
        from flexjac._runtime.outputs import describe_os_error

        return describe_os_error(exc)
    return str(exc) or type(exc).__name__


def _failed(task: dict, exc: BaseException, status: str = "failed") -> dict:
    text = _message(exc) if status == "refused" else f"{type(exc).__name__}: {_message(exc)}"
    return {"name": task["name"], "dataset": task["csv"], "status": status,
            "error": text, "runtime_s": 0.0}


def run_session(task: dict) -> dict:
    """Diagnose one session (the worker; a plain dict in and out, so that it pickles for
    processes and Dask).  A refusal (ValueError, OSError: the message names file, row,
    column) is status "refused", any other exception "failed" with its traceback."""
    from flexjac.diagnose.session import diagnose

    t0 = time.perf_counter()
    try:
        rep = diagnose(task["csv"], out_dir=task["out_dir"], json_path=task["json_path"],
                       progress=None, **task["options"])
    except (ValueError, OSError) as exc:
        return _failed(task, exc, "refused")
    except Exception as exc:  # a bug, not the input: keep the others going, say where
        return {**_failed(task, exc), "traceback": traceback.format_exc(limit=8)}
    s = rep.summary
    verdict = s.get("verdict")  # added by the verdict work (explained / unexplained)
    if isinstance(verdict, dict):
        verdict = verdict.get("verdict", verdict.get("label"))
    units = {step["name"]: step["unit"] for step in s["steps"] if step.get("unit")}
    return jsonable({
        "name": task["name"], "dataset": task["csv"], "status": "diagnosed",
        "error": None, "n_samples": s["n_samples"], "named_effects": list(s["named_effects"]),
        "fitted_values": s["fitted_values"], "units": units,
        # each parameter's standard uncertainty, when the session's report gives one
        "fitted_uncertainty": s.get("fitted_uncertainty"), "verdict": verdict,
        "gap_after": s["gap"]["after"], "noise_floor": s["noise_floor"],
        "outputs": s["outputs"], "runtime_s": time.perf_counter() - t0})


@contextmanager
def _single_threaded_workers():
    """Processes started inside inherit one BLAS thread each (unless the user set one)."""
    saved = {k: os.environ.get(k) for k in _THREAD_VARIABLES}
    for k in _THREAD_VARIABLES:
        os.environ.setdefault(k, "1")
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)


def run_local(tasks: list[dict], jobs: int, done: Callable[[dict, dict], None],
              worker: Callable[[dict], dict] = run_session) -> None:
    """Run ``worker`` (default :func:`run_session`) on ``tasks`` in ``jobs`` spawned
    processes (in this process for one job); ``done(task, record)`` as each finishes.  A
    worker process that dies (a crash in compiled code, the memory killer) breaks the pool
    and every session still in it: those are run again each in a process of its own, so
    that only the one that kills its process fails."""
    if jobs == 1 or len(tasks) == 1:
        for task in tasks:
            done(task, worker(task))
        return
    spawn = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=min(jobs, len(tasks)), mp_context=spawn)
    broken = []
    try:
        with _single_threaded_workers():  # the workers start as the tasks are submitted
            futures = {pool.submit(worker, task): task for task in tasks}
        for future in as_completed(futures):
            try:
                record = future.result()
            except BrokenProcessPool:
                broken.append(futures[future])
                continue
            except Exception as exc:  # e.g. a record that does not pickle back
                record = _failed(futures[future], exc)
            done(futures[future], record)
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    for task in broken:
        with _single_threaded_workers(), ProcessPoolExecutor(max_workers=1, mp_context=spawn) as alone:
            try:
                record = alone.submit(worker, task).result()
            except Exception as exc:
                record = _failed(task, RuntimeError(f"its worker process died ({exc})"))
        done(task, record)


def connect(address: str):
    """A ``distributed.Client`` of the scheduler at ``address``; ValueError (exit 2) if Dask is
    not installed (naming the extra) or nothing answers there."""
    try:
        from distributed import Client
    except ImportError:
        raise ValueError(DASK_MISSING) from None
    try:
        return Client(address, timeout="10s")
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        raise ValueError(f"--scheduler {address}: cannot reach a Dask scheduler there ({exc})") from None


def run_dask(tasks: list[dict], client, done: Callable[[dict, dict], None]) -> None:
    """Run ``tasks`` on the Dask ``client``'s cluster (client.map, as_completed)."""
    from distributed import as_completed as dask_completed

    futures = client.map(run_session, tasks, pure=False)
    by_key = {f.key: task for f, task in zip(futures, tasks)}
    for future in dask_completed(futures):
        try:
            record = future.result()
        except Exception as exc:  # the worker was lost or could not import flexjac
            record = _failed(by_key[future.key], exc)
        done(by_key[future.key], record)


def diagnose_fleet(inputs: Sequence[str | Path], *, out_dir: str | Path,
                   json_path: str | Path | None = None, jobs: int | None = None,
                   scheduler: str | None = None, plots: bool = True, force: bool = False,
                   progress: Callable[[str], None] | None = None, **options) -> dict:
    """Diagnose every session of ``inputs`` (folders and CSV files, :func:`find_sessions`)
    into OUT/NAME/ and write the fleet report: OUT/fleet.json, OUT/fleet.txt and the plots
    (``json_path``: the fleet JSON also there).  ``jobs``: local processes (default
    os.cpu_count()); ``scheduler``: a Dask scheduler address instead.  ``options``: of
    :func:`flexjac.diagnose.diagnose` (length, ei, max_effects, alpha, draws, seed).
    Returns the fleet report (a dict, keys in docs/diagnose.md).  Raises ValueError before
    any work for a bad input list, an output that exists (unless ``force``) or is an input,
    a bad ``jobs``, or a scheduler that cannot be reached; a bad session is not raised but
    recorded (status "refused"/"failed").  From a script with ``jobs`` > 1, call it under
    ``if __name__ == "__main__":`` (the spawned processes import the main module)."""
    from . import fleet_report as FR

    t0 = time.perf_counter()
    progress = progress or (lambda message: None)
    jobs = (os.cpu_count() or 1) if jobs is None else jobs
    if jobs < 1:
        raise ValueError(f"--jobs must be >= 1, got {jobs}")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out}: --out exists and is not a folder")
    need_sidecar = options.get("length") is None or options.get("ei") is None
    csvs, notes = find_sessions(inputs, need_sidecar=need_sidecar)
    times, indices, bad = read_times(csvs)
    outputs = fleet_output_paths(out, json_path, plots)
    for p in csvs:
        outputs += session_output_paths(out / p.stem, out / p.stem / "report.json", plots)
    check_outputs(outputs, [q for p in csvs for q in (p, p.with_suffix(".json"))], force=force)
    client = connect(scheduler) if scheduler else None
    # absolute paths: a Dask worker may run in another folder
    tasks = [{"name": p.stem, "csv": str(p.resolve()), "out_dir": str((out / p.stem).resolve()),
              "json_path": str((out / p.stem / "report.json").resolve()),
              "options": {**options, "plots": plots, "force": force}} for p in csvs]
    for note in notes:
        progress(note)
    where = (f"the Dask scheduler at {scheduler}" if scheduler else
             f"{min(jobs, len(tasks))} local process(es)")
    progress(f"{len(tasks)} sessions, on {where}")
    records: dict[str, dict] = {}

    def done(task: dict, record: dict) -> None:
        records[task["name"]] = record
        k, elapsed = len(records), time.perf_counter() - t0
        if record["status"] != "diagnosed":
            what = f"{record['status']}: {record['error']}"
        else:
            named = record["named_effects"]
            what = "named " + ", ".join(named) if named else "nothing named"
            what += f", {record['verdict']}" if record.get("verdict") else ""
        progress(f"{k}/{len(tasks)} sessions done ({task['name']}: {what}); {elapsed:.0f} s "
                 f"elapsed, ETA {elapsed / k * (len(tasks) - k):.0f} s")

    for i in bad:  # refused before any work: a malformed recorded_at / session_index
        done(tasks[i], _failed(tasks[i], ValueError(bad[i]), "refused"))
    todo = [t for i, t in enumerate(tasks) if i not in bad]
    try:
        if client is not None:
            run_dask(todo, client, done)
        else:
            run_local(todo, jobs, done)
    finally:
        if client is not None:
            client.close()
    sessions = [records[t["name"]] for t in tasks]
    axis, xs = session_axis(times, indices, [s["status"] == "diagnosed" for s in sessions])
    for s, x in zip(sessions, xs):
        s["x"] = x if math.isfinite(x) else None
    fleet = FR.assemble(sessions, axis, {
        "inputs": [str(p) for p in inputs], "skipped": notes, "jobs": None if scheduler else jobs,
        "scheduler": scheduler, "options": {**options, "plots": plots}})
    out.mkdir(parents=True, exist_ok=True)
    fleet["outputs"] = FR.write(fleet, out, json_path, plots, progress)
    fleet["runtime_s"] = time.perf_counter() - t0
    for path in [out / "fleet.json"] + _extra_json(out, json_path):
        FR.write_json(fleet, path)
    return fleet


def exit_code(fleet: dict) -> int:
    """2 if any session was refused or failed (the report covers the others), else 1 if
    there is a finding (a session's verdict "unexplained", or a significant drift), else 0."""
    counts = fleet["counts"]
    if counts["refused"] or counts["failed"]:
        return 2
    return 1 if fleet["findings"] else 0


__all__ = ["diagnose_fleet", "exit_code", "find_sessions", "run_session", "session_axis"]
