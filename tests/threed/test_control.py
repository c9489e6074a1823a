"""controller_step_3d: eq. (4) with the 3x3 flexion Jacobian of 6-DoF poses (issue 12 item 3)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import flexjac
from flexjac._runtime.errors import FlexionError
from flexjac.reproduce.threed import model3d
from flexjac.reproduce.threed.geometry3d import configurations_3d, load_direction, plane_orientation
from flexjac.threed.control import controller_step_3d

L = 0.355


def _tilted(depths=(0.7,), roll=0.6, chord=(1.0, 0.5, 0.3)):
    return configurations_3d(list(depths), orientation=plane_orientation(roll, chord))


def test_reduces_to_the_planar_controller_step_in_a_world_plane():
    """In the world x-y plane (b = +z) the 3-D step of eq. (4) is the planar
    flexjac.controller_step in x, y and 0 in z, for an in-plane target."""
    cfg = configurations_3d([0.3, 0.55, 0.7, 0.85])
    target = cfg.tip_pose[:, :3] + np.array([0.004, -0.003, 0.0])
    step = controller_step_3d(cfg.wrist_pose, cfg.tip_pose, target, L)
    planar = flexjac.controller_step(cfg.planar.wrist_pose, cfg.planar.tip_pose, target[:, :2], L)
    np.testing.assert_allclose(step[:, :2], planar, rtol=1e-9, atol=1e-13)
    np.testing.assert_allclose(step[:, 2], 0.0, atol=1e-13)


def test_out_of_plane_target_moves_the_wrist_by_the_lever_about_the_port():
    """A tip error along the plane normal b is a lever about the port with arm a: the wrist
    moves by e / (1 - L/a) along b (docs/model-3d.md, "The rotating plane")."""
    cfg = configurations_3d([0.7])
    a = float(cfg.port_arc_length[0])
    step = controller_step_3d(cfg.wrist_pose[0], cfg.tip_pose[0],
                              cfg.tip_pose[0, :3] + [0, 0, 1e-3], L)
    np.testing.assert_allclose(step, [0, 0, 1e-3 / (1 - L / a)], atol=1e-12)


@pytest.mark.parametrize("depth", [0.45, 0.7])
def test_converges_on_the_forward_model(depth):
    """Noise-free poses of the 3-D forward model (port, load direction, F_p/EI held): eq. (4)
    brings the tip to a target off the bending plane, quadratically (Newton on the model)."""
    cfg = _tilted([depth])
    m = load_direction(cfg)[0]
    port, c = cfg.port_position[0], float(cfg.port_force_over_ei[0])
    wrist = cfg.wrist_pose[0, :3].copy()
    target = cfg.tip_pose[0, :3] + 3e-3 * cfg.plane_normal[0] + 2e-3 * cfg.in_plane_normal[0]
    errors = []
    for _ in range(6):
        f = model3d.forward_3d(wrist, port, m, c, L)
        errors.append(np.linalg.norm(target - f.tip_pose[:3]))
        wrist = wrist + controller_step_3d(f.wrist_pose, f.tip_pose, target, L)
    assert errors[-1] < 1e-12 * L
    assert errors[2] < errors[1] ** 2 / 1e-3  # quadratic: the ratio falls with the error


def test_orientation_rows_are_the_weighted_least_squares_step():
    """With a target orientation the step solves [w_p J; w_o W] dp = [w_p e_p; w_o e_o] in the
    least-squares sense, W the exact orientation Jacobian; the error is rotvec(R_d R_t^T)."""
    cfg = _tilted()
    w, t = cfg.wrist_pose[0], cfg.tip_pose[0]
    target = t[:3] + [1e-3, -2e-3, 5e-4]
    q_d = (Rotation.from_rotvec([2e-3, -1e-3, 3e-3]) * Rotation.from_quat(t[3:])).as_quat()
    wp, wo = 2.0, 0.3
    step = controller_step_3d(w, t, target, L, target_orientation=q_d, position_weight=wp,
                              orientation_weight=wo)
    J = model3d.flexion_jacobian_3d(w, t, L)
    W = model3d.orientation_jacobian(w, t, L)
    e_o = (Rotation.from_quat(q_d) * Rotation.from_quat(t[3:]).inv()).as_rotvec()
    expect = np.linalg.lstsq(np.vstack([wp * J, wo * W]),
                             np.concatenate([wp * (target - t[:3]), wo * e_o]), rcond=None)[0]
    np.testing.assert_allclose(step, expect, rtol=1e-10, atol=1e-15)
    # the current orientation as the target: the orientation rows ask for no rotation, and the
    # step is no longer the pure position step (the rows pull against the tip's rotation)
    same = controller_step_3d(w, t, target, L, target_orientation=t[3:])
    pure = controller_step_3d(w, t, target, L)
    assert np.linalg.norm(W @ same) < 0.9 * np.linalg.norm(W @ pure)


def test_orientation_rows_reduce_the_orientation_error_in_closed_loop():
    """A reachable pose target (the tip pose of another wrist position): the stacked step
    reaches both its position and its orientation on the forward model."""
    cfg = _tilted()
    m, port, c = load_direction(cfg)[0], cfg.port_position[0], float(cfg.port_force_over_ei[0])
    goal = model3d.forward_3d(cfg.wrist_pose[0, :3] + [2e-3, -1e-3, 2e-3], port, m, c, L)
    wrist = cfg.wrist_pose[0, :3].copy()
    for _ in range(8):
        f = model3d.forward_3d(wrist, port, m, c, L)
        wrist = wrist + controller_step_3d(f.wrist_pose, f.tip_pose, goal.tip_pose[:3], L,
                                           target_orientation=goal.tip_pose[3:])
    f = model3d.forward_3d(wrist, port, m, c, L)
    assert np.linalg.norm(f.tip_pose[:3] - goal.tip_pose[:3]) < 1e-10
    rot = Rotation.from_quat(f.tip_pose[3:]) * Rotation.from_quat(goal.tip_pose[3:]).inv()
    assert rot.magnitude() < 1e-8


def test_robot_jacobian_enters_as_J_i_J_r():
    """With a joint Jacobian the step solves (J_i J_r) dtheta = e (eq. 4); with fewer joints
    and orientation rows it is the least-squares step of [J_i; w_o W] J_r."""
    cfg = _tilted()
    w, t = cfg.wrist_pose[0], cfg.tip_pose[0]
    jr = np.array([[0.3, 0.1, 0.0], [-0.2, 0.4, 0.1], [0.05, 0.0, 0.35]])
    e = np.array([1e-3, 2e-3, -1e-3])
    step = controller_step_3d(w, t, t[:3] + e, L, robot_jacobian=jr)
    np.testing.assert_allclose(model3d.flexion_jacobian_3d(w, t, L) @ jr @ step, e, atol=1e-15)
    # two joints and orientation rows: the least-squares step of the stacked [J; W] J_r
    jr2 = jr[:, :2]
    step2 = controller_step_3d(w, t, t[:3] + e, L, robot_jacobian=jr2, target_orientation=t[3:],
                               orientation_weight=0.5)
    A = np.vstack([model3d.flexion_jacobian_3d(w, t, L), 0.5 * model3d.orientation_jacobian(w, t, L)])
    expect = np.linalg.lstsq(A @ jr2, np.concatenate([e, np.zeros(3)]), rcond=None)[0]
    np.testing.assert_allclose(step2, expect, rtol=1e-9, atol=1e-15)


def test_bad_input_is_a_clear_error():
    """Malformed shapes, NaN, a non-unit target quaternion, a non-positive length or weight, a
    non-square J_i J_r without orientation rows, a singular J_r, text for a pose: errors naming
    the argument (and row and column), in the planar controller_step's words where it has the
    same mistake (the shared flexjac._runtime.validate)."""
    cfg = configurations_3d([0.7])
    w, t, g = cfg.wrist_pose[0], cfg.tip_pose[0], cfg.tip_pose[0, :3]
    with pytest.raises(ValueError, match="wrist_pose"):
        controller_step_3d(w[:6], t, g, L)
    with pytest.raises(ValueError, match="tip_pose: non-finite value nan at row 0, column 6"):
        controller_step_3d(w, np.r_[t[:6], np.nan], g, L)
    with pytest.raises(ValueError, match="target_orientation: row 0 is not a unit"):
        controller_step_3d(w, t, g, L, target_orientation=[0, 0, 0, 2.0])
    with pytest.raises(ValueError, match="length"):
        controller_step_3d(w, t, g, -1.0)
    with pytest.raises(ValueError, match="orientation_weight"):
        controller_step_3d(w, t, g, L, target_orientation=t[3:], orientation_weight=0.0)
    with pytest.raises(ValueError, match="square"):
        controller_step_3d(w, t, g, L, robot_jacobian=np.eye(3)[:, :2])
    with pytest.raises(FlexionError, match="singular"):
        controller_step_3d(w, t, g, L, robot_jacobian=np.diag([1.0, 1.0, 0.0]))
    with pytest.raises(ValueError, match="wrist_pose: expected numbers"):
        controller_step_3d("pose", t, g, L)
