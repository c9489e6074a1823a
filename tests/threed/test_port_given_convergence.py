"""forward_3d (the 3-D forward model, port fixed) answers only where eq. (18) converged: a force
too large for the small-deflection model leaves a finite but large residual of eq. (18), and
the row is refused with FlexionError naming it, never a pose that solves nothing."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac._runtime.errors import FlexionError


@pytest.mark.parametrize("force_over_ei", [1e4, 1e6])
def test_a_force_beyond_the_small_deflection_model_is_refused_with_its_row(force_over_ei):
    wrist = np.zeros((3, 3))
    port = np.tile([0.2, 0.0, 0.0], (3, 1))
    load = np.tile([0.0, 1.0, 0.0], (3, 1))
    force = np.array([10.0, force_over_ei, 10.0])
    with pytest.raises(FlexionError, match=r"forward_3d: row 1: eq. \(18\) did not converge"):
        flexjac.forward_3d(wrist, port, load, force, 0.355)


def test_the_same_rows_with_a_modest_force_give_the_planar_answer():
    """The refusal is of the force, not of the geometry: at F_p/EI = 10 1/m^2 the port arc
    length is the planar model's (a shaft bent in the x-y plane)."""
    r3 = flexjac.forward_3d([0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 1.0, 0.0], 10.0, 0.355)
    r2 = flexjac.forward([0.0, 0.0], [0.2, 0.0], 0.355, port_force_over_ei=10.0)
    assert r3.port_arc_length == pytest.approx(r2.port_arc_length, rel=1e-12)
