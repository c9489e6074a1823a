"""User promise (issue 5, step 5): the derivation takes the contract's effects as
options, `make regenerate MODEL=model.toml` emits the augmented functions, and
`flexjac.load_model` gives the runtime API with the effect included.  Each
augmented model inverts its own poses and its Jacobian matches finite
differences of its own forward model (frame: world; J[i, j] = d tip_i / d wrist_j)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flexjac
from derive.effects import effects, models
from tests.support.model_files import EI, L, write_model

ROOT = Path(__file__).resolve().parents[2]


def rows(n=40, seed=0):
    rng = np.random.default_rng(seed)
    port = rng.uniform(-0.02, 0.02, (n, 2))
    d = rng.uniform(0.25, 0.75, n) * L
    ang = rng.uniform(-1.2, 1.2, n)
    wrist = port - d[:, None] * np.c_[np.cos(ang), np.sin(ang)]
    force = rng.normal(0, 1.0, (n, 2))
    return np.c_[wrist, ang + rng.normal(0, 0.02, n)], port, force


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("models")


def regenerate(path: Path) -> None:
    """What `make regenerate MODEL=path` runs."""
    subprocess.run([sys.executable, "-m", "derive", "--model", str(path)], check=True, cwd=ROOT,
                   capture_output=True)


def test_effect_shapes_solve_the_beam_equation():
    """Each closed form of derive/effects/effects.py solves EI y'''' = w with its boundary conditions."""
    assert len(effects.check()) == 9  # the five shapes and the wrench facts effects.check adds


def test_neutral_effects_are_the_paper_model():
    """predict_pinned with (q, beta, kappa, 1/k) = (0, 0, 1, 0) is eq. (18) + (6), (7):
    the generic Newton equilibrium reproduces the paper's forward model."""
    wrist, port, force = rows()
    backend = flexjac.paper_model().backend
    n = len(wrist)
    out = backend.evaluate("predict_pinned", [wrist, port, force, np.array([[EI]]), np.array([[L]]),
                                              np.array([[0.0, 0.0, 1.0, 0.0]])], n)
    phi = np.arctan2(out[:, 1] - wrist[:, 1], out[:, 0] - wrist[:, 0])
    normal_force_over_ei = (force * np.c_[-np.sin(phi), np.cos(phi)]).sum(axis=1) / EI
    fw = flexjac.forward(wrist[:, :2], port, L, tip_force_over_ei=normal_force_over_ei)
    np.testing.assert_allclose(out[:, :3], fw.tip_pose, atol=1e-13)
    np.testing.assert_allclose(out[:, 3], fw.wrist_angle, atol=1e-13)
    casadi_out = flexjac.Model(backend="casadi").backend.evaluate(
        "predict_pinned", [wrist, port, force, np.array([[EI]]), np.array([[L]]),
                           np.array([[0.5, 0.01, 1.3, 1e-3]])], n)
    c_out = backend.evaluate("predict_pinned", [wrist, port, force, np.array([[EI]]), np.array([[L]]),
                                                np.array([[0.5, 0.01, 1.3, 1e-3]])], n)
    np.testing.assert_allclose(c_out, casadi_out, rtol=1e-12, atol=1e-15)


CASES = {
    "distributed_load": {"distributed_load": 3.0},
    "tip_angle_bias": {"tip_angle_bias": 0.02},
    "stiffness_scale": {"stiffness_scale": 0.7},
    "port_compliance": {"port_compliance": 400.0},
    "two_effects": {"distributed_load": 2.0, "stiffness_scale": 1.4},
    "wrist_clamp": {"wrist_clamp": None, "distributed_load": 1.0},
}


def _check(model, wrist, port, force):
    """The model inverts its own predictions and its J matches central differences of its
    forward (world frame; J[i, j] = d tip_i / d wrist_j, port and F_p/EI held)."""
    pred = model.predict(wrist, port, force)
    assert pred.valid.all()
    wrist_pose = wrist if model.clamped else np.c_[wrist[:, :2], pred.wrist_angle]
    hint = port if model.clamped else None
    est = model.estimate(wrist_pose, pred.tip_pose, L, port_hint=hint)
    np.testing.assert_allclose(est.port_force_over_ei, pred.port_force_over_ei, rtol=1e-8, atol=1e-10)
    if not model.clamped and "port_compliance" not in model.effects:
        np.testing.assert_allclose(est.port_position, port, atol=1e-10)
    J = model.flexion_jacobian(wrist_pose, pred.tip_pose, L, port_hint=hint)
    h, fd = 1e-6, np.zeros_like(J)
    for j in range(2):
        step = np.zeros(3)
        step[j] = h
        plus = model.forward(wrist_pose + step, port, L, port_force_over_ei=pred.port_force_over_ei)
        minus = model.forward(wrist_pose - step, port, L, port_force_over_ei=pred.port_force_over_ei)
        fd[:, :, j] = (plus.tip_pose[:, :2] - minus.tip_pose[:, :2]) / (2 * h)
    np.testing.assert_allclose(J, fd, atol=1e-7)
    return pred, est, J


@pytest.mark.parametrize("case", list(CASES))
def test_augmented_model_inverts_its_poses_and_its_jacobian_matches_fd(case, model_dir):
    """Issue 8: a model.toml is usable at once through the shipped catalogue (no compiler,
    no sympy): each effect alone and in pairs, pinned and clamped."""
    path = write_model(model_dir / case, CASES[case])
    wrist, port, force = rows()
    catalogue = flexjac.load_model(path)
    assert not catalogue.specialized and set(catalogue.effects) == set(CASES[case])
    pred = _check(catalogue, wrist, port, force)[0]
    # the effect is really in: the paper model's prediction differs
    paper = flexjac.paper_model().backend.evaluate(
        "predict_pinned", [wrist, port, force, np.array([[EI]]), np.array([[L]]),
                           np.array([[0.0, 0.0, 1.0, 0.0]])], len(wrist))
    assert np.abs(paper[:, :3] - pred.tip_pose).max() > 1e-4


#: `make regenerate MODEL=...` derives each effect's terms into a specialized artifact; one
#: pinned model holding every pinned effect and one clamped model exercise all of them with two
#: derivations (a derivation costs ~15 s, one per effect would be most of this file's time).
SPECIALIZED = {
    "all_pinned": {"distributed_load": 2.0, "tip_angle_bias": 0.02, "stiffness_scale": 1.4,
                   "port_compliance": 400.0},
    "wrist_clamp": CASES["wrist_clamp"],
}


@pytest.mark.parametrize("case", list(SPECIALIZED))
def test_regenerated_model_gives_the_catalogue_numbers(case, model_dir):
    """Issue 8: `make regenerate MODEL=...` (specialized) gives the catalogue's numbers, inverts
    its own poses, its J matches finite differences, and its manifest is current."""
    path = write_model(model_dir / f"spec_{case}", SPECIALIZED[case])
    wrist, port, force = rows()
    got = _check(flexjac.load_model(path), wrist, port, force)
    regenerate(path)
    model = flexjac.load_model(path, trust=True)  # the build we just made
    assert model.specialized and set(model.effects) == set(SPECIALIZED[case])
    want = _check(model, wrist, port, force)
    for a, b, what in ((got[0].tip_pose, want[0].tip_pose, "predict"),
                       (got[1].port_position, want[1].port_position, "estimate"),
                       (got[2], want[2], "flexion_jacobian")):
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12, err_msg=what)
    # and the manifest of the model folder says what it is and is up to date
    assert subprocess.run([sys.executable, "-m", "derive", "--model", str(path), "--check"], cwd=ROOT,
                          capture_output=True).returncode == 0


def test_clamped_model_needs_the_port(model_dir):
    """A clamped wrist's angle is not the shaft's, so the poses cannot locate the port."""
    path = write_model(model_dir / "clamp_only", {"wrist_clamp": None})
    model = flexjac.load_model(path)
    wrist, port, force = rows(3)
    pred = model.predict(wrist, port, force)
    with pytest.raises(flexjac.FlexionError, match="clamped wrist.*port_hint"):
        model.flexion_jacobian(wrist, pred.tip_pose, L)
    with pytest.raises(ValueError, match="port_hint"):
        model.estimate(wrist, pred.tip_pose, L)


@pytest.mark.parametrize("text, match", [
    ('length_m = 0.3\nei_n_m2 = 1\n[[effects]]\nname = "gravity"\n', "is not one of"),
    ('length_m = 0.3\nei_n_m2 = 1\n[[effects]]\nname = "tip_angle_bias"\n', "needs a finite 'value'"),
    ('length_m = 0.3\nei_n_m2 = 1\n[[effects]]\nname = "wrist_clamp"\nvalue = 1\n', "takes no value"),
    ('length_m = -1\nei_n_m2 = 1\n', "'length_m' must be a number > 0"),
    ('length_m = 0.3\nei_n_m2 = 1\n[[effects]]\nname = "stiffness_scale"\nvalue = 0\n', "must be > 0"),
    ("length_m = [", "not valid TOML"),
])
def test_bad_model_files_are_refused_with_the_reason(tmp_path, text, match):
    path = tmp_path / "model.toml"
    path.write_text(text)
    with pytest.raises(models.ModelFileError, match=match):
        models.load_toml(path)
    proc = subprocess.run([sys.executable, "-m", "derive", "--model", str(path)], cwd=ROOT,
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "error" in proc.stderr and "Traceback" not in proc.stderr


def test_large_deflection_model_warns_that_only_predict_is_exact(model_dir):
    """No closed form exists for the elastica: loading such a model says which methods
    are exact (predict, numerically) and which stay small-deflection."""
    path = write_model(model_dir / "large", {"large_deflection": None})
    with pytest.warns(RuntimeWarning, match="large_deflection.*predict.*small-deflection"):
        model = flexjac.load_model(path)
    wrist, port, force = rows(5)
    big = force * 10  # loads where the elastica departs from the beam
    exact = model.predict(wrist, port, big)
    linear = flexjac.paper_model().backend.evaluate(
        "predict_pinned", [wrist, port, np.ascontiguousarray(big), np.array([[EI]]), np.array([[L]]),
                           np.array([[0.0, 0.0, 1.0, 0.0]])], len(wrist))
    assert np.abs(exact.tip_pose[:, :2] - linear[:, :2]).max() > 1e-4
