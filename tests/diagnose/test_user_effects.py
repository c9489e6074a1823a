"""Effects a user adds (issue 11, item 5): a small SymPy file describes an effect,
`flexjac diagnose --effects FILE` derives, generates and considers it beside the catalogue,
and `make regenerate MODEL=...` folds it in (docs/diagnose.md, "Effects a user adds").

Promises checked, with the worked example examples/effects/tendon_tip_moment.py (a constant
moment at the tip from a tendon-driven wrist):

- on a session with that moment hidden (simulated here, test-side, by the truth elastica
  with m(L) = M), `flexjac diagnose --effects FILE` names it first and recovers M; the
  model.toml it writes records the file; `python -m derive --model` (what `make
  regenerate MODEL=...` runs) generates the model with it, and load_model's prediction
  then follows the truth, and inverts its own poses;
- a file whose shape breaks the beam's conditions, or that lacks a key, is refused with
  the file named (exit code 2 from the command line); without SymPy, --effects says what
  to install.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac.cli.command import main
from flexjac.dataset import write_dataset
from flexjac.diagnose import user_effects
from flexjac_truth.elastica import solve_elastica_batch

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "effects" / "tendon_tip_moment.py"
L, EI, SP, SA = 0.3, 1.0, 3e-4, 2e-3


def tip_moment_session(seed: int, moment: float, n: int = 400, noise: bool = True):
    """Columns of a session (the simulator's geometry: random shaft directions within +-0.5
    rad, depths 0.2-0.8 L, tip forces F L^2/EI in [0.02, 0.25]) whose shaft carries the
    tip moment ``moment`` (N m): the truth elastica with m(L) = moment."""
    rng = np.random.default_rng(seed)
    port = rng.uniform(-0.05, 0.05, 2)
    direction = rng.uniform(-math.pi, math.pi) + rng.uniform(-0.5, 0.5, n)
    depth = rng.uniform(0.2, 0.8, n) * L
    wrist = port - (L - depth)[:, None] * np.c_[np.cos(direction), np.sin(direction)]
    angle, size = rng.uniform(0, 2 * math.pi, n), rng.uniform(0.02, 0.25, n) * EI / L**2
    force = size[:, None] * np.c_[np.cos(angle), np.sin(angle)]
    sol = solve_elastica_batch(wrist, port, force, length=L, ei=EI, tip_moment=moment)
    assert sol.converged.all()
    sp, sa = (SP, SA) if noise else (0.0, 0.0)
    return {"x_w": wrist[:, 0] + rng.normal(0, sp, n), "y_w": wrist[:, 1] + rng.normal(0, sp, n),
            "theta_w": sol.theta_w + rng.normal(0, sa, n), "x_t": sol.x_t + rng.normal(0, sp, n),
            "y_t": sol.y_t + rng.normal(0, sp, n), "theta_t": sol.theta_t + rng.normal(0, sa, n),
            "x_p": np.full(n, port[0]), "y_p": np.full(n, port[1]),
            "fx_t": force[:, 0], "fy_t": force[:, 1]}


def test_diagnose_names_a_user_effect_and_regenerate_folds_it_in(tmp_path, capsys):
    """The worked example of docs/diagnose.md, end to end (module docstring)."""
    moment = 0.01 * EI / L  # M L / EI = 0.01: ~2 noise sigmas of tip angle per row
    csv_path, _ = write_dataset(tip_moment_session(1, moment), tmp_path / "tendon.csv",
                                length_m=L, ei_n_m2=EI,
                                noise={"position_m": SP, "angle_rad": SA})
    out = tmp_path / "diagnosis"
    code = main(["diagnose", str(csv_path), "--effects", str(EXAMPLE), "--out", str(out),
                 "--json", str(tmp_path / "report.json"), "--no-plots", "--quiet"])
    assert code == 0
    table = capsys.readouterr().out
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["named_effects"][0] == "tendon_tip_moment", table
    assert report["fitted_values"]["tendon_tip_moment"] == pytest.approx(moment, rel=0.1)
    assert "M_t = " in table
    model_toml = out / "model.toml"
    assert "[[user_effects]]" in model_toml.read_text()
    with pytest.raises(ValueError, match="flexjac regenerate "):
        flexjac.load_model(model_toml, trust=True)  # the shipped catalogue does not hold it
    with pytest.raises(ValueError, match="trust=True"):
        flexjac.load_model(model_toml)  # only the specialized build has it: its code runs
    subprocess.run([sys.executable, "-m", "derive", "--model", str(model_toml)], check=True,
                   cwd=ROOT, capture_output=True)
    model = flexjac.load_model(model_toml, trust=True)
    assert model.specialized and "tendon_tip_moment" in model.effects
    clean = tip_moment_session(2, moment, n=60, noise=False)
    wrist = np.c_[clean["x_w"], clean["y_w"], clean["theta_w"]]
    port, force = np.c_[clean["x_p"], clean["y_p"]], np.c_[clean["fx_t"], clean["fy_t"]]
    pred = model.predict(wrist, port, force)
    paper = flexjac.load_model(_plain(tmp_path)).predict(wrist, port, force)
    err = np.abs(pred.tip_pose[:, 2] - clean["theta_t"]).max()
    assert err < 0.1 * np.abs(paper.tip_pose[:, 2] - clean["theta_t"]).max()
    est = model.estimate(np.c_[wrist[:, :2], pred.wrist_angle], pred.tip_pose, L)
    np.testing.assert_allclose(est.port_position, port, atol=1e-10)


def _plain(folder: Path) -> Path:
    path = folder / "plain" / "model.toml"
    path.parent.mkdir()
    path.write_text(f'name = "plain"\nlength_m = {L}\nei_n_m2 = {EI}\n')
    return path


BROKEN = '''
NAME = "bad_moment"
PARAMETER = "M"
UNIT = "N m"
NEUTRAL = 0.0
BOUNDS = (-1.0, 1.0)


def scale(L, ei):
    return ei / L


def shape(x, L, ei, value, clamped):
    return value * x**2 / (2 * ei)  # the cantilever's shape, also for the pinned wrist
'''


def test_a_user_effect_that_breaks_the_beam_is_refused_naming_the_file(tmp_path, capsys):
    """A pinned shape that moves the tip off the chord (y(L) != 0) is refused by the
    derivation, with the file and the failed condition named, exit code 2; so is a file
    without NAME."""
    bad = tmp_path / "bad_moment.py"
    bad.write_text(BROKEN)
    csv_path, _ = write_dataset(tip_moment_session(3, 0.0, n=40), tmp_path / "s.csv",
                                length_m=L, ei_n_m2=EI)
    argv = ["diagnose", str(csv_path), "--effects", str(bad), "--out", str(tmp_path / "o"),
            "--no-plots", "--quiet"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "bad_moment.py" in err and "y(L) = 0" in err
    bad.write_text(BROKEN.replace('NAME = "bad_moment"', ""))
    assert main(argv) == 2
    assert "defines no NAME" in capsys.readouterr().err


def test_without_sympy_effects_names_what_to_install(monkeypatch):
    """--effects derives with SymPy: without it the message names pip install 'flexjac[derive]'."""
    real = user_effects._derivation.importlib.util.find_spec
    monkeypatch.setattr(user_effects._derivation.importlib.util, "find_spec",
                        lambda name, *a: None if name == "sympy" else real(name, *a))
    with pytest.raises(user_effects.UserEffectsError, match=r"pip install 'flexjac\[derive\]'"):
        user_effects.prepare([EXAMPLE])
