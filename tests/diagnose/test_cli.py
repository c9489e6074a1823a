"""`flexjac diagnose` end to end (issue 5, steps 1, 5, 6 and "Also").

Promises checked: the CLI writes the JSON report with the keys the issue lists and
DIR/model.toml, which `python -m derive --model` turns into a model whose
`flexjac.load_model(...).predict` gives the held-out RMS the report states; each bad
dataset of the contract is refused with its message and exit code 2 and is not
modified; the shipped 400-sample dataset (data/, hidden effect documented in
docs/diagnose.md) is diagnosed in under 30 s with progress shown, as `make demo` does.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import flexjac
from derive.effects.models import load_toml
from flexjac.cli.command import main
from flexjac.dataset import load_dataset
from flexjac.diagnose import run_demo_diagnosis
from tests.support import diagnose_sessions as D

ROOT = Path(__file__).resolve().parents[2]
RMS_KEYS = {"tip_position_rms_m", "tip_angle_rms_rad"}


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """A 150-sample session hiding a uniform load (4 sigmas), diagnosed through the CLI."""
    folder = tmp_path_factory.mktemp("cli")
    cfg = D.random_config(300, n_samples=150)
    cfg = replace(cfg, effects={"distributed_load": D.calibrate(cfg, "distributed_load", 4.0)})
    csv_path, _ = D.write(cfg, folder)
    out, report = folder / "diag", folder / "diag" / "report.json"
    command = [sys.executable, "-m", "flexjac.cli.command", "diagnose", str(csv_path), "--out", str(out),
               "--json", str(report), "--draws", "1000"]
    proc = subprocess.run(command, cwd=folder, capture_output=True, text=True)
    return csv_path, out, report, proc


def test_cli_writes_report_model_and_plots(cli_run):
    """Exit 0; progress per stage on stderr; the table on stdout; the JSON has named_effects,
    steps (name, value, evidence), gap before/after and noise_floor with both RMS keys,
    thresholds, every candidate's score, the noise, the split and the residual correlations;
    model.toml names the same effects with their values; the plots are PNG files."""
    csv_path, out, report, proc = cli_run
    assert proc.returncode == 0, proc.stderr
    n_cand = len(flexjac.diagnose.CANDIDATES)
    for stage in ("loading", f"fitting candidate 1/{n_cand}", "bootstrap threshold", "plotting"):
        assert stage in proc.stderr
    assert "named effects: distributed_load" in proc.stdout
    rep = json.loads(report.read_text())
    assert rep["named_effects"] == ["distributed_load"]
    step = rep["steps"][0]
    assert step["name"] == "distributed_load" and step["value"] > 0 and step["evidence"] > step["threshold"]
    assert {c["name"] for c in step["candidates"]} == set(flexjac.diagnose.CANDIDATES)
    assert rep["steps"][-1]["name"] == "none"
    assert RMS_KEYS <= set(rep["gap"]["before"]) and RMS_KEYS <= set(rep["gap"]["after"])
    assert RMS_KEYS <= set(rep["noise_floor"])
    assert len(rep["threshold"]) == len(rep["steps"])
    assert rep["noise"]["estimated"] is False and rep["split"]["n_test"] == 45
    before, after = (rep["residual_correlations"][k] for k in ("before", "after"))
    for corr in (before, after):  # "follows" is the table's largest |rho|
        table = corr["spearman"]
        top = max(((v, q) for v in table for q in table[v]), key=lambda vq: abs(table[vq[0]][vq[1]]))
        assert (corr["follows"]["variable"], corr["follows"]["quantity"]) == top
        assert corr["follows"]["rho"] == table[top[0]][top[1]]
    # the missing load leaves structure the named effect removes
    assert abs(before["follows"]["rho"]) > 0.3 and before["follows"]["p_value"] < 1e-3
    assert abs(after["follows"]["rho"]) < 0.5 * abs(before["follows"]["rho"])
    spec = load_toml(out / "model.toml")
    assert spec.effects == pytest.approx(rep["fitted_values"])
    for name in ("residuals_before.png", "residuals_after.png", "gap.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_derived_model_gives_the_reported_held_out_rms(cli_run):
    """make regenerate MODEL=DIR/model.toml, then flexjac.load_model: its predict on the
    held-out rows reproduces the report's gap.after (the controller gets the model diagnosed)."""
    csv_path, out, report, proc = cli_run
    assert proc.returncode == 0, proc.stderr
    subprocess.run([sys.executable, "-m", "derive", "--model", str(out / "model.toml")], cwd=ROOT,
                   check=True, capture_output=True)
    model = flexjac.load_model(out / "model.toml", trust=True)  # the build we just made
    assert model.specialized and set(model.effects) == {"distributed_load"}
    ds = load_dataset(csv_path)
    test = ds.split == "test"
    pred = model.predict(np.c_[ds.x_w, ds.y_w, ds.theta_w][test], np.c_[ds.x_p, ds.y_p][test],
                         np.c_[ds.fx_t, ds.fy_t][test])
    assert pred.valid.all()
    d = np.c_[ds.x_t, ds.y_t][test] - pred.tip_pose[:, :2]
    d_angle = (ds.theta_t[test] - pred.tip_pose[:, 2] + np.pi) % (2 * np.pi) - np.pi
    after = json.loads(report.read_text())["gap"]["after"]
    assert np.sqrt(np.mean(np.sum(d**2, axis=1))) == pytest.approx(after["tip_position_rms_m"], rel=1e-9)
    assert np.sqrt(np.mean(d_angle**2)) == pytest.approx(after["tip_angle_rms_rad"], rel=1e-9)


def _write_good(folder: Path, n: int = 20) -> Path:
    csv_path, _ = D.write(D.random_config(301, n_samples=n), folder)
    return csv_path


def _set_cell(csv_path: Path, row: int, column: str, value: str) -> None:
    lines = csv_path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[row - 1].split(",")
    cells[header.index(column)] = value
    lines[row - 1] = ",".join(cells)
    csv_path.write_text("\n".join(lines) + "\n")


def _edit_sidecar(csv_path: Path, **changes) -> None:
    sidecar = csv_path.with_suffix(".json")
    meta = json.loads(sidecar.read_text())
    meta.update(changes)
    sidecar.write_text(json.dumps(meta))


def _rename_column(csv_path: Path, old: str, new: str) -> None:
    lines = csv_path.read_text().splitlines()
    lines[0] = ",".join(new if c == old else c for c in lines[0].split(","))
    csv_path.write_text("\n".join(lines) + "\n")


def _coincide(csv_path: Path) -> None:
    ds = load_dataset(csv_path)
    _set_cell(csv_path, 4, "x_t", repr(float(ds.x_w[2])))
    _set_cell(csv_path, 4, "y_t", repr(float(ds.y_w[2])))


BAD = {
    "empty cell": (lambda p: _set_cell(p, 3, "x_t", ""), [], "row 3, column 'x_t': empty cell"),
    "nan": (lambda p: _set_cell(p, 3, "y_w", "nan"), [], "row 3, column 'y_w': nan is not a finite number"),
    "inf": (lambda p: _set_cell(p, 5, "fx_t", "inf"), [], "row 5, column 'fx_t': inf is not a finite"),
    "text": (lambda p: _set_cell(p, 2, "theta_w", "abc"), [], "column 'theta_w': not a number: 'abc'"),
    "missing column": (lambda p: _rename_column(p, "theta_t", "theta_tip"), [],
                       "column 'theta_t': missing required column"),
    "duplicated column": (lambda p: _rename_column(p, "sample", "x_w"), [],
                          "column 'x_w': duplicated column name"),
    "negative length": (lambda p: _edit_sidecar(p, length_m=-0.3), [],
                        "key 'length_m' must be a finite number > 0"),
    "zero stiffness": (lambda p: _edit_sidecar(p, ei_n_m2=0), [],
                       "key 'ei_n_m2' must be a finite number > 0"),
    "negative --length": (lambda p: None, ["--length", "-1"], "--length must be a finite number > 0"),
    "wrist and tip coincide": (_coincide, [],
                               "row 4, columns 'x_w', 'y_w', 'x_t', 'y_t': wrist and tip coincide"),
    "empty file": (lambda p: p.write_text(""), [], "empty file"),
    "no sidecar": (lambda p: p.with_suffix(".json").unlink(), [], "sidecar not found"),
    "too few samples": (lambda p: None, [], "too few to diagnose"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_dataset_is_refused_with_its_message_and_left_untouched(case, tmp_path, capsys):
    """Each error case of the contract (and a dataset too small to split): exit code 2, one
    line `flexjac: error: FILE: ...` naming row and column where they apply, no output
    written, and the input files byte for byte as they were."""
    csv_path = _write_good(tmp_path, n=8 if case == "too few samples" else 20)
    corrupt, options, message = BAD[case]
    corrupt(csv_path)
    before = {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in tmp_path.iterdir() if p.is_file()}
    out = tmp_path / "out"
    code = main(["diagnose", str(csv_path), "--out", str(out), *options])
    err = capsys.readouterr().err
    assert code == 2
    last = err.strip().splitlines()[-1]
    assert last.startswith("flexjac: error: ") and message in last, err
    assert str(csv_path.with_suffix("")) in last
    after = {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in tmp_path.iterdir() if p.is_file()}
    assert after == before and not out.exists()


def test_shipped_dataset_is_diagnosed_in_under_30_s(tmp_path, capsys):
    """`make demo`'s last part: data/session.csv (400 samples) is diagnosed in < 30 s here,
    with progress on stderr; it names the hidden effect docs/diagnose.md documents
    (port_compliance, k = 2500 N/m) and nothing else."""
    data = ROOT / "data"
    before = hashlib.sha256((data / "session.csv").read_bytes()).hexdigest()
    start = time.perf_counter()
    summary = run_demo_diagnosis(data, tmp_path / "diagnose")
    elapsed = time.perf_counter() - start
    captured = capsys.readouterr()
    print(f"data/session.csv diagnosed in {elapsed:.1f} s")
    assert elapsed < 30.0
    n_cand = len(flexjac.diagnose.CANDIDATES)
    assert summary["n_samples"] == 400 and f"fitting candidate {n_cand}/{n_cand}" in captured.err
    assert summary["named_effects"] == ["port_compliance"]
    assert summary["fitted_values"]["port_compliance"] == pytest.approx(2500.0, rel=0.15)
    assert "port_compliance" in captured.out and (tmp_path / "diagnose" / "report.json").exists()
    assert hashlib.sha256((data / "session.csv").read_bytes()).hexdigest() == before


def test_the_tip_sensor_only_floor_is_the_trackers_noise_alone(cli_run):
    """The report's tip_sensor_only (the gap figure's dotted line): the held-out RMS a perfect
    model would leave if the tip tracker were the only noise, i.e. the RMS of a 2-D Gaussian
    position error of sd sigma_p per axis, sqrt(2) sigma_p (checked against 10^5 draws), and
    sigma_a for the angle, with the sidecar's sigmas."""
    rep = json.loads(cli_run[2].read_text())
    sp, sa = rep["noise"]["position_m"], rep["noise"]["angle_rad"]
    draws = np.random.default_rng(0).normal(0.0, sp, (100_000, 2))
    assert rep["tip_sensor_only"]["tip_position_rms_m"] == pytest.approx(
        np.sqrt(np.mean(np.sum(draws**2, axis=1))), rel=0.01)
    assert rep["tip_sensor_only"]["tip_position_rms_m"] == pytest.approx(np.sqrt(2.0) * sp, rel=1e-12)
    assert rep["tip_sensor_only"]["tip_angle_rms_rad"] == sa


def test_a_noise_floor_beyond_a_tenth_of_the_shaft_is_refused(tmp_path, capsys):
    """A sidecar whose tracker noise, carried through the paper's model, puts the tip-position
    floor above FLOOR_OVER_LENGTH L (diagnose/sanity.py) describes no diagnosable session: exit 2,
    one line naming the floor and the bound, nothing written."""
    from flexjac.diagnose.sanity import FLOOR_OVER_LENGTH

    csv_path = _write_good(tmp_path, n=40)
    _edit_sidecar(csv_path, noise={"position_m": 0.05, "angle_rad": 0.002})
    out = tmp_path / "out"
    assert main(["diagnose", str(csv_path), "--out", str(out)]) == 2
    last = capsys.readouterr().err.strip().splitlines()[-1]
    assert "tip-position floor" in last and f"below {FLOOR_OVER_LENGTH} L" in last, last
    assert not out.exists()
