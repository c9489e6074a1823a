"""`flexjac diagnose` on many sessions (issue 11, item 6; docs/diagnose.md, "Many sessions").

Promises checked: a folder (or several files) is diagnosed session by session in parallel,
on local processes and on a Dask distributed cluster alike, each into OUT/NAME/ as a single
run writes it; the fleet report counts the sessions naming each effect and fits each
parameter against the session's time: an instrument whose stiffness drifts (kappa 0.5 ->
0.3 over three weeks) shows stiffness_scale in the sessions and a significant negative
trend whose interval holds the true drift; a refused session is reported with its message
and the others still run; exit codes 2 (a session or the command refused), 1 (a finding:
a drift, an unexplained session), 0; the trend's interval has its stated coverage.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from flexjac.cli.command import main
from flexjac.diagnose import fleet as F
from flexjac.diagnose import fleet_report as FR
from flexjac.diagnose.trend import LEVEL, fit_trend
from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

KAPPAS = (0.5, 0.4333, 0.3667, 0.3)  # one session a week
DAYS = (0, 7, 14, 21)
FAST = ["--draws", "200", "--max-effects", "1"]  # the suite's budget: few draws, one step


def _session(folder: Path, name: str, seed: int, kappa: float, **sidecar) -> Path:
    session = simulate_session(SessionConfig(n_samples=200, seed=seed,
                                             effects={"stiffness_scale": kappa}))
    csv_path, json_path, answers = write_session(session, folder, name)
    answers.unlink()
    meta = json.loads(json_path.read_text())
    json_path.write_text(json.dumps({**meta, **sidecar}))
    return csv_path


@pytest.fixture(scope="module")
def fleet_dir(tmp_path_factory) -> Path:
    """Four sessions of one instrument whose stiffness drifts, recorded weekly, and a broken
    one (an empty CSV) that must be refused without stopping the others."""
    folder = tmp_path_factory.mktemp("fleet")
    for i, (kappa, day) in enumerate(zip(KAPPAS, DAYS)):
        _session(folder, f"s{i:02d}", 50 + i, kappa, recorded_at=f"2026-03-{1 + day:02d}T09:00:00Z")
    (folder / "broken.csv").write_text("")
    (folder / "broken.json").write_text('{"length_m": 0.355, "ei_n_m2": 1.15}')
    (folder / "notes.csv").write_text("not a session: no sidecar\n")
    return folder


@pytest.fixture(scope="module")
def local_run(fleet_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("out") / "diag"
    copy = out.parent / "copy.json"
    proc = subprocess.run([sys.executable, "-m", "flexjac.cli.command", "diagnose", str(fleet_dir), "--out",
                           str(out), "--json", str(copy), "--jobs", "2", *FAST],
                          capture_output=True, text=True, timeout=600)
    return out, copy, proc


def test_drifting_stiffness_shows_as_a_significant_trend(local_run):
    """The fleet report names stiffness_scale in (nearly) every session and fits a negative
    slope per day whose interval excludes 0 (p < 0.05) and holds the true drift."""
    out, copy, proc = local_run
    fleet = json.loads((out / "fleet.json").read_text())
    assert fleet["axis"]["kind"] == "recorded_at" and fleet["axis"]["unit"] == "days"
    assert fleet["effects"]["stiffness_scale"]["sessions"] >= 3
    trend = fleet["trends"]["stiffness_scale"]
    assert [p["x"] for p in trend["points"]] == pytest.approx(DAYS[:len(trend["points"])])
    tr = trend["trend"]
    truth = (KAPPAS[-1] - KAPPAS[0]) / (DAYS[-1] - DAYS[0])
    assert tr["slope"] < 0 and tr["slope_ci"][1] < 0 and tr["p_value"] < 0.05 and tr["significant"]
    assert tr["slope_ci"][0] <= truth <= tr["slope_ci"][1]
    assert any("stiffness_scale drifts" in f for f in fleet["findings"])
    assert "significant" in proc.stdout and "stiffness_scale" in proc.stdout


def test_refused_session_is_reported_and_the_others_run(local_run):
    """The empty CSV is refused with the loader's message; the four others are diagnosed;
    exit code 2 with one error line naming it; a CSV without sidecar is skipped (said)."""
    out, copy, proc = local_run
    assert proc.returncode == 2, proc.stderr
    fleet = json.loads((out / "fleet.json").read_text())
    assert fleet["counts"] == {"sessions": 5, "diagnosed": 4, "refused": 1, "failed": 0}
    broken = next(s for s in fleet["sessions"] if s["name"] == "broken")
    assert broken["status"] == "refused" and "empty file" in broken["error"]
    assert not (out / "broken").exists()
    errors = [line for line in proc.stderr.splitlines() if "error:" in line]
    assert len(errors) == 1 and "1 of 5 sessions not diagnosed" in errors[0] and "broken" in errors[0]
    assert "notes.csv: skipped (no sidecar" in proc.stderr and "Traceback" not in proc.stderr


def test_each_session_gets_what_a_single_run_writes(local_run):
    """OUT/NAME/ holds model.toml, report.json and the plots; the fleet's record of the
    session is its report's; fleet.txt is the printed table, --json a copy of fleet.json;
    progress (done / total, ETA) on stderr."""
    out, copy, proc = local_run
    fleet = json.loads((out / "fleet.json").read_text())
    for s in fleet["sessions"]:
        if s["status"] != "diagnosed":
            continue
        rep = json.loads((out / s["name"] / "report.json").read_text())
        assert rep["named_effects"] == s["named_effects"]
        assert rep["fitted_values"] == pytest.approx(s["fitted_values"])
        for f in ("model.toml", "residuals_before.png", "residuals_after.png", "gap.png"):
            assert (out / s["name"] / f).exists()
    for f in ("fleet_effects.png", "fleet_trends.png"):
        assert (out / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "fleet.txt").read_text().strip() in proc.stdout
    assert json.loads(copy.read_text()) == fleet
    assert "5/5 sessions done" in proc.stderr and "ETA" in proc.stderr


def test_dask_cluster_gives_the_same_fleet(fleet_dir, local_run, tmp_path, capsys):
    """--scheduler ADDRESS of a local Dask cluster (one worker process): the same sessions
    given as files give the same fitted values; no session refused, a drift: exit code 1;
    with --json - the fleet JSON alone on stdout (the table on stderr)."""
    from distributed import LocalCluster

    files = [str(fleet_dir / f"s{i:02d}.csv") for i in range(len(KAPPAS))]
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        code = main(["diagnose", *files, "--out", str(tmp_path / "d"), "--no-plots", "--quiet",
                     "--json", "-", "--scheduler", cluster.scheduler_address, *FAST])
    captured = capsys.readouterr()
    assert code == 1, captured.err
    dask = json.loads(captured.out)
    assert dask == json.loads((tmp_path / "d" / "fleet.json").read_text())
    assert "findings: stiffness_scale drifts" in captured.err
    local = json.loads((local_run[0] / "fleet.json").read_text())
    assert dask["scheduler"] and dask["counts"]["diagnosed"] == len(KAPPAS)
    by_name = {s["name"]: s for s in local["sessions"]}
    for s in dask["sessions"]:
        assert s["fitted_values"] == pytest.approx(by_name[s["name"]]["fitted_values"], rel=1e-9)
    assert dask["trends"]["stiffness_scale"]["trend"]["significant"]


def test_missing_dask_names_the_extra(fleet_dir, tmp_path, capsys, monkeypatch):
    """Without dask installed, --scheduler is refused before any work: exit 2, one line
    naming pip install 'flexjac[dask]'."""
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    code = main(["diagnose", str(fleet_dir), "--out", str(tmp_path / "o"), "--scheduler",
                 "tcp://127.0.0.1:8786"])
    assert code == 2
    assert "pip install 'flexjac[dask]'" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_every_session_refused_is_exit_2(tmp_path, capsys):
    """A fleet of refusals (an empty file; a malformed recorded_at, refused before it is
    diagnosed): exit 2, the fleet report still written, each refusal with its message."""
    data = tmp_path / "data"
    _session(data, "dated", 1, 0.5, recorded_at="last tuesday")
    (data / "empty.csv").write_text("")
    (data / "empty.json").write_text('{"length_m": 0.355, "ei_n_m2": 1.15}')
    code = main(["diagnose", str(data), "--out", str(tmp_path / "o"), "--jobs", "1", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and "every session was refused" in err
    fleet = json.loads((tmp_path / "o" / "fleet.json").read_text())
    assert fleet["counts"]["refused"] == 2
    errors = {s["name"]: s["error"] for s in fleet["sessions"]}
    assert "key 'recorded_at' must be an ISO-8601 date-time" in errors["dated"]
    assert "empty file" in errors["empty"]


@pytest.mark.parametrize("case", ["no session", "output exists", "jobs on one file", "jobs 0",
                                  "same name twice"])
def test_command_refused_before_any_work(case, fleet_dir, tmp_path, capsys):
    """Mistakes of the command line itself: exit 2 and one line, before any session runs."""
    out = tmp_path / "o"
    argv = {"no session": [str(tmp_path)],
            "output exists": [str(fleet_dir)],
            "jobs on one file": [str(fleet_dir / "s00.csv"), "--jobs", "2"],
            "jobs 0": [str(fleet_dir), "--jobs", "0"],
            "same name twice": [str(fleet_dir / "s00.csv"), str(tmp_path / "s00.csv")]}[case]
    message = {"no session": "no session in this folder", "output exists": "exists; refusing",
               "jobs on one file": "--jobs and --scheduler are for many sessions",
               "jobs 0": "--jobs must be >= 1", "same name twice": "have the same name"}[case]
    if case == "output exists":
        (out / "s01").mkdir(parents=True)
        (out / "s01" / "model.toml").write_text("earlier run\n")
    if case == "same name twice":
        (tmp_path / "s00.csv").write_text("x\n")
    code = main(["diagnose", *argv, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and message in err.strip().splitlines()[-1], err
    assert not (out / "fleet.json").exists()


def test_failed_session_is_recorded_and_the_fleet_goes_on(fleet_dir, tmp_path, monkeypatch):
    """A bug in one session (an unexpected exception) is status "failed" with its traceback;
    a refusal "refused"; the fleet report is still written (exit code 2)."""
    import flexjac.diagnose.session as D

    def fake(csv_path, **_):
        if Path(csv_path).stem == "s01":
            raise RuntimeError("boom")
        raise ValueError(f"{csv_path}: refused for the test")

    monkeypatch.setattr(D, "diagnose", fake)
    files = [fleet_dir / "s00.csv", fleet_dir / "s01.csv"]
    fleet = F.diagnose_fleet(files, out_dir=tmp_path / "o", jobs=1, plots=False)
    status = {s["name"]: s for s in fleet["sessions"]}
    assert status["s01"]["status"] == "failed" and "RuntimeError: boom" in status["s01"]["error"]
    assert "Traceback" in status["s01"]["traceback"] and status["s00"]["status"] == "refused"
    assert F.exit_code(fleet) == 2 and (tmp_path / "o" / "fleet.txt").exists()
    # --json OUT/fleet.json is the fleet's own file, not a second output of the same path
    again = F.diagnose_fleet(files, out_dir=tmp_path / "p", json_path=tmp_path / "p" / "fleet.json",
                             jobs=1, plots=False)
    assert json.loads((tmp_path / "p" / "fleet.json").read_text())["counts"] == again["counts"]


def crash_s01(task: dict) -> dict:
    """A worker that kills its own process on session s01 (as a crash in compiled code would)."""
    import os

    if task["name"] == "s01":
        os._exit(3)
    return {"name": task["name"], "status": "diagnosed"}


def test_a_session_that_kills_its_worker_fails_alone():
    """A worker process that dies breaks the process pool: the sessions caught in it are
    run again each in its own process, so only the culprit is "failed"."""
    tasks = [{"name": f"s{i:02d}", "csv": f"s{i:02d}.csv"} for i in range(4)]
    records = {}
    F.run_local(tasks, 2, lambda task, record: records.setdefault(task["name"], record), worker=crash_s01)
    assert sorted(records) == ["s00", "s01", "s02", "s03"]
    assert records["s01"]["status"] == "failed" and "worker process died" in records["s01"]["error"]
    assert all(records[n]["status"] == "diagnosed" for n in ("s00", "s02", "s03"))


def _record(name: str, verdict=None, named=("stiffness_scale",), value=0.5) -> dict:
    return {"name": name, "dataset": f"{name}.csv", "status": "diagnosed", "error": None,
            "named_effects": list(named), "fitted_values": {e: value for e in named},
            "units": {}, "verdict": verdict, "x": None}


def test_exit_code_says_whether_there_is_a_finding():
    """0 with no drift and nothing unexplained; 1 when a session's verdict (when its report
    gives one) is unexplained; a session with no effect counts under "nothing named"."""
    axis = {"kind": "order", "unit": "-", "origin": None, "note": ""}
    records = [_record("a"), _record("b", named=()), _record("c")]
    for x, r in enumerate(records):
        r["x"] = float(x)
    calm = FR.assemble(records, axis, {})
    assert F.exit_code(calm) == 0 and calm["nothing_named"] == ["b"]
    records[2]["verdict"] = "unexplained"
    found = FR.assemble(records, axis, {})
    assert F.exit_code(found) == 1 and found["verdicts"] == {"unexplained": 1}


def test_session_order_from_the_sidecars(tmp_path):
    """session_index orders the sessions when every diagnosed one has it; a key in only some
    sidecars falls back to the input order and says so."""
    paths = []
    for i, extra in enumerate(({"session_index": 3}, {"session_index": 1.5}, {})):
        p = tmp_path / f"s{i}.csv"
        p.with_suffix(".json").write_text(json.dumps({"length_m": 0.3, "ei_n_m2": 1.0, **extra}))
        paths.append(p)
    times, indices, bad = F.read_times(paths)
    assert not bad
    axis, x = F.session_axis(times, indices, [True, True, False])
    assert axis["kind"] == "session_index" and x[:2] == [3.0, 1.5]
    axis, x = F.session_axis(times, indices, [True, True, True])
    assert axis["kind"] == "order" and x == [0.0, 1.0, 2.0] and "session_index in 2" in axis["note"]


def test_trend_interval_has_its_coverage():
    """The slope interval holds the true slope in LEVEL of repeated fleets (1000 fleets of 6
    sessions, scatter-weighted and with the true uncertainties; binomial 4-sigma bounds), and
    flat data are called significant in about 1 - LEVEL of them."""
    rng = np.random.default_rng(7)
    x = np.array([0.0, 1, 2, 4, 7, 9])
    n, hits, false = 1000, {"scatter": 0, "uncertainty": 0}, 0
    for _ in range(n):
        sigma = rng.uniform(0.01, 0.03, len(x))
        y = 0.5 - 0.01 * x + rng.normal(0, sigma)
        for weights, s in (("scatter", None), ("uncertainty", sigma)):
            t = fit_trend(x, y, s)
            assert t.weights == weights
            hits[weights] += t.slope_ci[0] <= -0.01 <= t.slope_ci[1]
        false += fit_trend(x, 0.5 + rng.normal(0, 0.02, len(x))).significant
    bound = 4 * np.sqrt(LEVEL * (1 - LEVEL) / n)
    for k in hits.values():
        # the "uncertainty" interval never shrinks below the stated sigmas: at most conservative
        assert LEVEL - bound <= k / n <= 1.0
    assert abs(hits["scatter"] / n - LEVEL) <= bound
    assert abs(false / n - (1 - LEVEL)) <= bound
    assert fit_trend([0, 1], [1, 2]) is None and fit_trend([1, 1, 1], [1, 2, 3]) is None


def test_sessions_own_uncertainties_weight_the_trend(tmp_path):
    """When the session reports give fitted_uncertainty, the trend is weighted by it
    (weights "uncertainty") and the plot draws error bars; the table says so."""
    axis = {"kind": "session_index", "unit": "-", "origin": None, "note": "the sidecars' session_index"}
    records = []
    for i, (value, unc) in enumerate(((2500.0, 50.0), (2380.0, 80.0), (2270.0, 40.0), (2150.0, 60.0))):
        r = _record(f"s{i}", named=("port_compliance",), value=value)
        r.update(x=float(i), fitted_uncertainty={"port_compliance": unc}, units={"port_compliance": "N/m"})
        records.append(r)
    fleet = FR.assemble(records, axis, {})
    tr = fleet["trends"]["port_compliance"]["trend"]
    assert tr["weights"] == "uncertainty" and tr["significant"] and tr["slope_ci"][1] < 0
    assert "weights: uncertainty" in FR.format_fleet(fleet) and "N/m" in FR.format_fleet(fleet)
    FR.plot_trends(fleet, tmp_path / "t.png")
    assert (tmp_path / "t.png").read_bytes()[:4] == b"\x89PNG"
