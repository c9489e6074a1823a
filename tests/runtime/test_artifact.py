"""User promises of the model artifact (issue 8): a generated model is a self-describing
folder (code, decisions, golden vectors, manifest) shipped as package data, loaded from
anywhere, with each decision defined once (derive/planar/decisions.py) and generated into C and
Python; the parametric catalogue with neutral parameters is the paper's model."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac._runtime import artifact as _artifact
from tests.support.configurations import assert_close_rel, bent_configurations

ROOT = Path(__file__).resolve().parents[2]


def test_the_shipped_artifacts_are_package_data():
    """Found with importlib.resources (flexjac.artifacts), not by a path into the checkout."""
    for name in (_artifact.PAPER, _artifact.CATALOGUE):
        folder = _artifact.shipped(name)
        art = _artifact.load(folder)
        assert art.name == name and (folder / "manifest.json").is_file()
        assert set(art.functions) == set(art.golden())


def test_one_path_table_in_c_python_and_the_manifest():
    """The path codes and reasons of the C binding (flexjac_decide.h), of decide.py and of
    the manifest are one table, generated from derive/planar/decisions.py."""
    model = flexjac.paper_model()
    table = model.artifact.manifest["paths"]
    assert [(p["code"], p["name"], p["reason"]) for p in table] == [
        (p[0], p[2], p[4]) for p in model.decide.PATHS]
    assert tuple(model.backend._ext.path_reasons) == tuple(p["reason"] for p in table)
    header = (model.artifact.folder / "c" / "flexjac_decide.h").read_text()
    for p in table:
        assert f"FLEXJAC_PATH_{p['const']} = {p['code']}" in header


def _mixed_batch():
    """Bent rows, straight rows (no bending), and rows whose port estimate lies outside."""
    b = bent_configurations(40, seed=4)
    wrist, tip = b["wrist_pose"].copy(), b["tip_pose"].copy()
    straight = np.array([[0.0, 0.0, 0.0], [0.01, 0.02, 0.3]])
    straight_tip = np.c_[straight[:, :2] + 0.355 * np.c_[np.cos(straight[:, 2]), np.sin(straight[:, 2])],
                         straight[:, 2]]
    outside = wrist[:3].copy()
    outside_tip = tip[:3].copy()
    outside_tip[:, 2] = outside[:, 2]  # same slope at both ends: a at infinity
    outside_tip[:, 2] += np.array([1e-6, -1e-6, 2e-6])
    return (np.r_[wrist, straight, outside], np.r_[tip, straight_tip, outside_tip], 0.355)


@pytest.mark.parametrize("hint", [None, np.array([0.1, 0.0])])
def test_the_c_and_python_decisions_agree(hint):
    """The compiled binding (flexjac_decide.h) and the CasADi backend (decide.py) give every
    row of a mixed batch the same path code: the same logic, generated twice."""
    w, t, L = _mixed_batch()
    _, info_c = flexjac.flexion_jacobian(w, t, L, port_hint=hint, return_info=True)
    _, info_p = flexjac.Model(backend="casadi").flexion_jacobian(w, t, L, port_hint=hint,
                                                                 return_info=True)
    np.testing.assert_array_equal(info_c.path_code, info_p.path_code)
    assert set(info_c.path_code.tolist()) >= {0, 1 if hint is not None else 4}


def test_an_artifact_copied_anywhere_loads_and_gives_the_same_numbers(tmp_path):
    """A model is its folder: copied elsewhere it loads (its files checked against the
    manifest) and gives the shipped model's numbers."""
    copy = tmp_path / "somewhere" / "paper"
    shutil.copytree(_artifact.shipped(_artifact.PAPER), copy)
    b = bent_configurations(20, seed=9)
    np.testing.assert_array_equal(flexjac.Model(copy).flexion_jacobian(b["wrist_pose"], b["tip_pose"], 0.355),
                                  flexjac.flexion_jacobian(b["wrist_pose"], b["tip_pose"], 0.355))


@pytest.mark.parametrize("backend", ["compiled", "casadi"])
def test_neutral_catalogue_is_the_paper_model(backend, tmp_path):
    """The catalogue of effects with neutral parameters (no effect named) is the paper's
    model: estimate, flexion Jacobian and forward agree to 1e-10 relative."""
    toml = tmp_path / "model.toml"
    toml.write_text('name = "neutral"\nlength_m = 0.355\nei_n_m2 = 1.15\n')
    model = flexjac.load_model(toml, backend=backend)
    assert not model.specialized
    b = bent_configurations(200, seed=5)
    J = model.flexion_jacobian(b["wrist_pose"], b["tip_pose"], 0.355)
    assert_close_rel(J.reshape(-1, 4), flexjac.flexion_jacobian(b["wrist_pose"], b["tip_pose"], 0.355)
                     .reshape(-1, 4), 1e-10, "catalogue J vs paper J")
    e, e0 = model.estimate(b["wrist_pose"], b["tip_pose"], 0.355), flexjac.estimate(
        b["wrist_pose"], b["tip_pose"], 0.355)
    assert_close_rel(e.port_position, e0.port_position, 1e-10, "port")
    np.testing.assert_array_equal(e.valid, e0.valid)
    f = model.forward(b["wrist_pose"][:, :2], b["port"], 0.355, port_force_over_ei=b["port_force_over_ei"])
    f0 = flexjac.forward(b["wrist_pose"][:, :2], b["port"], 0.355, port_force_over_ei=b["port_force_over_ei"])
    assert_close_rel(f.tip_pose, f0.tip_pose, 1e-10, "forward tip pose")


def test_runtime_import_loads_no_sympy_casadi_or_derive():
    """numpy is the runtime's only dependency: the paper's pipeline imports nothing else."""
    code = ("import sys, numpy as np, flexjac; "
            "flexjac.flexion_jacobian(np.zeros(3), np.array([0.355, 0, 0.]), 0.355, port_hint=[0.2, 0.]); "
            "flexjac.estimate(np.zeros(3), np.array([0.355, 0, 0.01]), 0.355); "
            "bad = sorted({m.split('.')[0] for m in sys.modules} & {'sympy', 'derive', 'casadi', "
            "'scipy', 'matplotlib'}); print(bad); sys.exit(1 if bad else 0)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd="/")
    assert proc.returncode == 0, proc.stdout + proc.stderr
