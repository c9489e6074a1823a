"""Survivors of `make mutation-sample` in effects/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.effects.elastica import solve


@pytest.mark.parametrize("compliance", [-1e-12, -0.5, -np.nextafter(0.0, 1.0)])
def test_the_elastica_refuses_a_negative_port_compliance(compliance):
    """effects.elastica.solve needs compliance 1/k >= 0 (a port spring cannot push back with a
    negative stiffness): any negative value, however small, is refused naming it; 0 is the end
    point and is accepted."""
    args = (np.array([-0.2, 0.0, 0.0]), np.array([0.0, 0.0]), np.array([0.0, 0.05]))
    with pytest.raises(ValueError, match="compliance >= 0"):
        solve(*args, length=0.3, ei=1.0, compliance=compliance)
    assert solve(*args, length=0.3, ei=1.0, compliance=0.0).converged.all()


def test_a_port_spring_of_stiffness_k_is_a_compliance_of_one_over_k():
    """A model's port_compliance effect is a spring stiffness k, N/m; the elastica takes the
    compliance 1/k, m/N (the port moves by F_p / k), and none without the effect."""
    from flexjac.effects.elastica import params_of

    assert params_of({"port_compliance": 250.0})["compliance"] == 1.0 / 250.0
    assert params_of({"port_compliance": 0.5})["compliance"] == 2.0
    assert params_of({})["compliance"] == 0.0
