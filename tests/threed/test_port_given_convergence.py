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


def test_the_3d_controller_refuses_inputs_whose_row_counts_differ():
    """controller_step_3d: every per-row input has N rows or one (broadcast); a target of 2
    rows against poses of 3 is refused naming both counts, never broadcast or cut."""
    from flexjac.reproduce.threed.geometry3d import configurations_3d

    cfg = configurations_3d(np.array([0.5, 0.6, 0.7]))
    target = cfg.tip_pose[:2, :3] + 1e-3
    with pytest.raises(ValueError, match=r"has 2 rows but \w+ has 3"):
        flexjac.controller_step_3d(cfg.wrist_pose, cfg.tip_pose, target, cfg.length)
    one = flexjac.controller_step_3d(cfg.wrist_pose, cfg.tip_pose, cfg.tip_pose[0, :3] + 1e-3, cfg.length)
    assert one.shape == (3, 3)


def test_forward_3d_broadcasts_a_one_row_batch_against_n_rows():
    """forward_3d takes a (1, 3) wrist, port or load direction against N rows of the others
    (one port for a whole sweep), as numpy broadcasts: the same answer as the row repeated."""
    port = np.array([[0.2, 0.0, 0.0]])
    wrist = np.array([[0.0, 0.0, 0.0], [0.01, 0.0, 0.0], [0.0, 0.01, 0.0]])
    load = np.tile([0.0, 1.0, 0.0], (3, 1))
    one = flexjac.forward_3d(wrist, port, load, 5.0, 0.355)
    repeated = flexjac.forward_3d(wrist, np.repeat(port, 3, axis=0), load, 5.0, 0.355)
    np.testing.assert_array_equal(one.tip_pose, repeated.tip_pose)
    assert one.tip_pose.shape == (3, 7)


def test_the_3d_lever_names_the_first_row_whose_port_is_too_far():
    """lever_jacobian_3d: a port so far from the wrist that d**2 overflows has no finite lever;
    with two such rows the error names the first (row 1 here), as every refusal does."""
    wrist = np.zeros((4, 3))
    port = np.array([[0.2, 0.0, 0.0], [1e200, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 1e200, 0.0]])
    with pytest.raises(ValueError, match=r"lever_jacobian_3d: row 1: port_position is too far"):
        flexjac.lever_jacobian_3d(wrist, port, 0.355)
