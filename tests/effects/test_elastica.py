"""flexjac.effects.elastica: the numeric geometrically exact model behind ``large_deflection``.

Promises checked: it is the small-deflection beam of the generated model in the
limit of small loads (with every linear effect), it is the truth simulator's
elastica at large loads (an independent implementation: different unknowns and
direction of shooting), it does not lean on the truth simulator, and
``flexjac.load_model`` of a model.toml naming ``large_deflection`` predicts with it.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac.effects import elastica as elastica_model
from flexjac_truth.elastica import solve_elastica_batch

ROOT = Path(__file__).resolve().parents[2]
EFFECT_CASES = {
    "none": {},
    "distributed_load": {"q": 2.0},
    "stiffness_scale+port_compliance": {"kappa": 0.7, "compliance": 1 / 3000.0},
    "tip_angle_bias": {"beta": 0.01},
    "wrist_clamp": {"clamp": True},
}


def random_rows(seed: int, n: int, load: float, length: float | None = None, ei: float | None = None):
    """Random geometry (L m, EI N m^2, port, shaft directions, depths) and tip forces with
    F L^2 / EI up to ``load``; returns (wrist_pose (n, 3), port (2,), force (n, 2), L, EI)."""
    rng = np.random.default_rng(seed)
    length_r, ei_r = rng.uniform(0.2, 0.5), np.exp(rng.uniform(np.log(0.3), np.log(3.0)))
    length, ei = length or length_r, ei or ei_r
    port = rng.uniform(-0.1, 0.1, 2)
    direction = rng.uniform(-np.pi, np.pi) + rng.uniform(-0.5, 0.5, n)
    d = rng.uniform(0.25, 0.8, n) * length
    wrist = port - d[:, None] * np.c_[np.cos(direction), np.sin(direction)]
    f_dir = rng.uniform(0, 2 * np.pi, n)
    force = (rng.uniform(0.3, 1.0, n) * load * ei / length**2)[:, None] * np.c_[np.cos(f_dir), np.sin(f_dir)]
    return np.c_[wrist, direction], port, force, length, ei


def linear(wrist, port, force, length, ei, q=0.0, beta=0.0, kappa=1.0, compliance=0.0, clamp=False):
    backend = flexjac.paper_model().backend
    n = len(wrist)
    return backend.evaluate("predict_clamped" if clamp else "predict_pinned",
                            [np.ascontiguousarray(wrist), np.ascontiguousarray(np.broadcast_to(port, (n, 2))),
                             np.ascontiguousarray(force), np.array([[ei]]), np.array([[length]]),
                             np.array([[q, beta, kappa, compliance]])], n)


@pytest.mark.parametrize("case", list(EFFECT_CASES))
def test_small_loads_give_the_linear_beam(case):
    """At small load the elastica is the paper's beam (with the same effect): the
    difference shrinks like the load squared while the deflection shrinks like the load,
    and the port force and arc length agree."""
    kw = dict(EFFECT_CASES[case])
    if "q" in kw:
        kw["q"] *= 0.02  # the uniform load is a load too: scale it with the tip force
    ratios = []
    for load in (0.02, 0.01):
        wrist, port, force, length, ei = random_rows(1, 60, load)
        scale = dict(kw, q=kw.get("q", 0.0) * load / 0.02)
        lin = linear(wrist, port, force, length, ei, **scale)
        sol = elastica_model.solve(wrist, port, force, length=length, ei=ei, **scale)
        assert sol.converged.all()
        direction = np.arctan2(port[1] - wrist[:, 1], port[0] - wrist[:, 0])
        rigid = np.c_[wrist[:, :2] + length * np.c_[np.cos(direction), np.sin(direction)]]
        deflection = np.abs(lin[:, :2] - rigid).max()
        difference = np.abs(sol.tip_pose - lin[:, :3]).max()
        ratios.append(difference / deflection)
        np.testing.assert_allclose(sol.port_arc_length, lin[:, 4], rtol=0, atol=2e-3 * length * load / 0.02)
        np.testing.assert_allclose(sol.port_force_over_ei, lin[:, 5],
                                   atol=0.05 * np.abs(lin[:, 5]).max())
    assert ratios[0] < 0.02
    assert ratios[1] < 0.65 * ratios[0]  # the relative departure falls with the load


@pytest.mark.parametrize("case", list(EFFECT_CASES))
def test_large_loads_match_the_truth_simulator(case):
    """At F L^2 / EI up to 2.5 (tip slopes of ~1 rad) the model is the truth simulator's
    elastica to 1e-7 L in position and 1e-6 rad in angle, for each effect."""
    kw = EFFECT_CASES[case]
    wrist, port, force, length, ei = random_rows(2, 80, 2.5)
    sol = elastica_model.solve(wrist, port, force, length=length, ei=ei, **kw)
    truth = solve_elastica_batch(
        wrist[:, :2], port, force, length=length, ei=ei, stiffness_scale=kw.get("kappa", 1.0),
        clamp_angle=wrist[:, 2] if kw.get("clamp") else None, distributed_load=kw.get("q", 0.0),
        port_stiffness=1 / kw["compliance"] if kw.get("compliance") else None)
    both = sol.converged & truth.converged
    assert both.mean() > 0.95
    np.testing.assert_allclose(sol.tip_pose[both, 0], truth.x_t[both], atol=1e-7 * length)
    np.testing.assert_allclose(sol.tip_pose[both, 1], truth.y_t[both], atol=1e-7 * length)
    np.testing.assert_allclose(sol.tip_pose[both, 2] - kw.get("beta", 0.0), truth.theta_t[both], atol=1e-6)
    np.testing.assert_allclose(sol.port_arc_length[both], truth.a[both], atol=1e-8 * length)
    bend = sol.tip_pose[both, 2] - kw.get("beta", 0.0) - direction_of(wrist, port)[both]
    assert np.abs(bend).max() > 0.5  # the loads really are large


def direction_of(wrist, port):
    return np.arctan2(port[1] - wrist[:, 1], port[0] - wrist[:, 0])


def test_unreachable_rows_are_flagged_not_raised():
    """A port beyond the shaft's reach gives converged=False (NaN pose), the others solve."""
    wrist, port, force, length, ei = random_rows(3, 5, 0.2)
    wrist[2, :2] = port - np.array([1.2 * length, 0.0])
    sol = elastica_model.solve(wrist, port, force, length=length, ei=ei)
    assert sol.converged.tolist() == [True, True, False, True, True]
    assert np.isnan(sol.tip_pose[2]).all() and np.isfinite(sol.tip_pose[[0, 1, 3, 4]]).all()


def test_independent_of_the_truth_simulator():
    """The judge must not be the model: elastica_model imports nothing from flexjac_truth."""
    tree = ast.parse((ROOT / "src/flexjac/effects/elastica.py").read_text())
    names = [a.name for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names]
    names += [node.module or "" for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)]
    assert not [n for n in names if "truth" in n], names


def test_load_model_predicts_with_the_elastica(tmp_path):
    """A model.toml with large_deflection (and kappa, q) derives, loads, and its predict()
    is the elastica with those values, one row or a batch."""
    path = tmp_path / "model.toml"
    path.write_text('name = "ld"\nlength_m = 0.3\nei_n_m2 = 0.9\n[[effects]]\nname = "large_deflection"\n'
                    '[[effects]]\nname = "stiffness_scale"\nvalue = 0.8\n'
                    '[[effects]]\nname = "distributed_load"\nvalue = 1.5\n')
    subprocess.run([sys.executable, "-m", "derive", "--model", str(path)], check=True, cwd=ROOT,
                   capture_output=True)
    with pytest.warns(RuntimeWarning, match="large_deflection"):
        model = flexjac.load_model(path, trust=True)  # the build we just made
    wrist, port, force, _, _ = random_rows(4, 7, 1.5, length=0.3, ei=0.9)
    res = model.predict(wrist, port, force)
    ref = elastica_model.solve(wrist, port, force, length=0.3, ei=0.9, kappa=0.8, q=1.5)
    assert res.valid.all()
    np.testing.assert_allclose(res.tip_pose, ref.tip_pose, atol=1e-12)
    one = model.predict(wrist[0], port, force[0])
    np.testing.assert_allclose(one.tip_pose, ref.tip_pose[0], atol=1e-12)
    assert one.tip_pose.shape == (3,)
