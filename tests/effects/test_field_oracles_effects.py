"""ElasticaPrediction's fields that tests/effects/test_elastica.py leaves unasserted, against
the truth simulator (flexjac_truth.elastica, which never imports the model): the wrist angle
theta(0) (rad, world) at large loads, and the unknowns as a warm start (solving again from
them returns the same solution: they are the solution's own scaled unknowns)."""

from __future__ import annotations

import numpy as np

from flexjac.effects import elastica as elastica_model
from flexjac_truth.elastica import solve_elastica_batch
from tests.effects.test_elastica import random_rows


def test_wrist_angle_and_unknowns_against_the_truth_simulator():
    """Pinned wrist, F L^2 / EI up to 2.5: wrist_angle is the truth's theta_w to 1e-6 rad and
    converged where the truth converged; the same problem started from ``unknowns`` converges
    to the same tip pose (1e-12 m) and the same unknowns, shape (N, 4)."""
    wrist, port, force, length, ei = random_rows(5, 30, 2.5)
    sol = elastica_model.solve(wrist, port, force, length=length, ei=ei)
    truth = solve_elastica_batch(wrist[:, :2], port, force, length=length, ei=ei)
    both = sol.converged & truth.converged
    assert both.mean() > 0.95
    np.testing.assert_allclose(sol.wrist_angle[both], truth.theta_w[both], atol=1e-6)
    assert sol.unknowns.shape == (30, 4)
    again = elastica_model.solve(wrist, port, force, length=length, ei=ei, initial=sol.unknowns)
    ok = sol.converged
    assert again.converged[ok].all()
    np.testing.assert_allclose(again.tip_pose[ok], sol.tip_pose[ok], atol=1e-12)
    np.testing.assert_allclose(again.unknowns[ok], sol.unknowns[ok], atol=1e-10)


def test_model_toml_fields_are_the_files_keys(tmp_path):
    """ModelToml read from a model.toml written here by hand: name, length_m (m), ei_n_m2
    (N m^2), source, effects {name: value or None} in the file's order, and user_effects
    {name: (file, sha256)} as the file's [[user_effects]] tables give them."""
    import hashlib

    from flexjac.effects.model_file import read_model_toml

    digest = hashlib.sha256(b"x").hexdigest()
    path = tmp_path / "model.toml"
    path.write_text(
        'name = "my_model"\nlength_m = 0.3\nei_n_m2 = 1.25\nsource = "/data/s.csv"\n\n'
        '[[user_effects]]\nname = "tendon_tip_moment"\nfile = "tendon.py"\n'
        f'sha256 = "{digest}"\n\n'
        '[[effects]]\nname = "wrist_clamp"\n\n'
        '[[effects]]\nname = "distributed_load"\nvalue = -2.5\n\n'
        '[[effects]]\nname = "tendon_tip_moment"\nvalue = 0.01\n')
    spec = read_model_toml(path)
    assert (spec.name, spec.length_m, spec.ei_n_m2, spec.source) == ("my_model", 0.3, 1.25, "/data/s.csv")
    assert list(spec.effects.items()) == [("wrist_clamp", None), ("distributed_load", -2.5),
                                          ("tendon_tip_moment", 0.01)]
    assert spec.user_effects == {"tendon_tip_moment": ("tendon.py", digest)}
