"""Closed-loop eq. (4): convergence and divergence against the metric of eqs. (15)-(16)."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac.reproduce.control import TwoLinkArm, simulate
from flexjac.reproduce.geometry import configurations_at_depths, true_flexion_jacobian
from flexjac.reproduce.noise import LIBERTY, box_vertices, evaluate_noise

L = 0.355


def _start(depth):
    cfg = configurations_at_depths([depth])
    return cfg, cfg.wrist_pose[0, :2], cfg.port_position[0], float(cfg.port_force_over_ei[0])


def _worst_vertex(cfg):
    """The noise-box vertex with the largest ||G||, its G, and ||G||."""
    hw = LIBERTY.half_widths(L)
    j_true = true_flexion_jacobian(cfg)
    g = evaluate_noise(cfg, j_true, hw, box_vertices()).motion_error[0]
    u = box_vertices()[int(np.argmax(g))]
    w = cfg.wrist_pose[0] + u[:3] * hw[:3]
    t = cfg.tip_pose[0] + u[3:] * hw[3:]
    G = np.eye(2) - j_true[0] @ np.linalg.inv(flexjac.flexion_jacobian(w, t, L))
    return u, G, float(g.max()), t


def test_two_link_arm_kinematics():
    """J_r of eq. (4) must be the derivative of the arm's forward kinematics, and the
    inverse kinematics must invert them."""
    arm = TwoLinkArm((0.35, 0.3), base=(-0.2, -0.4), elbow=-1)
    q = np.array([0.7, -1.1])
    np.testing.assert_allclose(arm.inverse(arm.wrist_position(q)), q, atol=1e-12)
    h = 1e-7
    fd = np.column_stack([(arm.wrist_position(q + h * e) - arm.wrist_position(q - h * e)) / (2 * h)
                          for e in np.eye(2)])
    np.testing.assert_allclose(arm.jacobian(q), fd, atol=1e-8)
    with pytest.raises(ValueError, match="reach"):
        arm.inverse(np.array([5.0, 5.0]))


@pytest.mark.parametrize("robot", ["cartesian", "two-link"])
def test_noise_free_flexion_controller_is_exact(robot):
    """Discussion: "Barring sensor noise, the flexion model commands accurate motions":
    with the plant holding F_p/EI (the Jacobian's assumption) the error falls
    quadratically (Newton's method), ||G_k|| ~ 0."""
    cfg, wrist0, port, c = _start(0.6)
    arm = TwoLinkArm(base=tuple(wrist0 - [0.1, 0.45])) if robot == "two-link" else None
    tr = simulate(wrist0, port, L, cfg.tip_pose[0, :2] + [4e-3, -3e-3], port_force_over_ei=c,
                  arm=arm, n_steps=10, converge_tol=1e-12)
    assert tr.robot == robot
    assert tr.status == "converged" and tr.steps <= 5
    assert tr.motion_error[0] < 1e-8
    e = tr.measured_error
    # quadratic: e_{k+1} <= K e_k^2 with one curvature constant K (1/m) for every step
    assert np.all(e[1:3] / e[:2] ** 2 < 10.0)
    assert e[2] < 1e-4 * e[0]


def test_noise_free_lever_controller_has_motion_error():
    """Discussion: "the rigid instrument model results in motion errors": the lever
    controller about the ray-estimated port converges only linearly, each step's error
    ratio bounded by its ||G_k|| (> 0.05 here), the port estimate biased by the bending."""
    cfg, wrist0, port, c = _start(0.6)
    tr = simulate(wrist0, port, L, cfg.tip_pose[0, :2] + [4e-3, 4e-3], port_force_over_ei=c,
                  controller="lever", n_steps=30, converge_tol=1e-10)
    assert tr.status == "converged"
    assert np.all(tr.motion_error > 0.05)
    r = tr.error_ratio[np.isfinite(tr.error_ratio)]
    assert np.all(r <= tr.motion_error[:len(r)] * 1.01 + 1e-3)
    assert r[0] > 0.01  # not Newton-fast: the lever Jacobian is wrong
    bias = np.hypot(*(tr.port_estimate[0] - port))
    assert 1e-4 < bias < 0.02  # wrist rays of a bent shaft miss the port by millimetres


@pytest.mark.parametrize("controller", ["flexion", "lever"])
def test_two_link_arm_steps_solve_eq4_with_J_i_J_r(controller):
    """Eq. (4) with a non-identity robot: dtheta = (J_i J_r)^-1 (p_desired - p_t), the product
    in that order (J_i = d p_tip / d p_wrist, J_r = d p_wrist / d theta, world frame; J_r J_i
    is a different matrix).  Every commanded joint step of a noise-free two-link run is checked
    against numpy's solve with the arm's exact J_r at that step; the run converges, and each
    step's error ratio is bounded by the metric written with J_r,
    ||I - (J_true J_r)(Jhat J_r)^-1|| (J_true: the plant's Jacobian, port and F_p held), which
    equals the reported ||G_k|| because J_r is known exactly (first order, eqs. 15-16)."""
    cfg, wrist0, port, c = _start(0.6)
    arm = TwoLinkArm(base=tuple(wrist0 - [0.1, 0.45]))
    target = cfg.tip_pose[0, :2] + [4e-3, 4e-3]
    tr = simulate(wrist0, port, L, target, port_force_over_ei=c, arm=arm, controller=controller,
                  n_steps=40, converge_tol=1e-10)
    assert tr.status == "converged", tr.reason
    assert tr.steps <= (5 if controller == "flexion" else 25)
    for k in range(tr.steps):
        j_r = arm.jacobian(tr.joints[k])
        assert np.abs(j_r - np.eye(2)).max() > 0.1  # J_r is far from the identity
        fw = flexjac.forward(tr.wrist[k], port, L, port_force_over_ei=c)
        w_pose, t_pose = np.r_[tr.wrist[k], fw.wrist_angle], fw.tip_pose
        if controller == "flexion":
            j_hat = flexjac.flexion_jacobian(w_pose, t_pose, L)
        else:
            j_hat = flexjac.lever_jacobian(tr.wrist[k], tr.port_estimate[k], L)
        step = tr.joints[k + 1] - tr.joints[k]
        np.testing.assert_allclose(step, np.linalg.solve(j_hat @ j_r, target - t_pose[:2]),
                                   rtol=1e-7, atol=1e-13)
        j_true = flexjac.fixed_port_jacobian(tr.wrist[k], port, fw.port_arc_length, L,
                                             port_force_over_ei=c)
        g = np.linalg.norm(np.eye(2) - (j_true @ j_r) @ np.linalg.inv(j_hat @ j_r), 2)
        assert g == pytest.approx(tr.motion_error[k], rel=1e-6, abs=1e-12)
        if controller == "lever":
            assert tr.error_ratio[k] <= 1.01 * g + 1e-3


def test_metric_below_one_gives_monotone_convergence():
    """Sec. III: ||G|| < 1 means "commanded motions always shrink the length of the
    position error": at r/L = 0.7 with the worst Liberty vertex as a constant sensor bias
    every step shrinks the error, by no more than ||G_k|| (first order)."""
    cfg, wrist0, port, c = _start(0.7)
    u, G, g, t_meas = _worst_vertex(cfg)
    assert g < 1
    top = np.linalg.svd(G)[2][0]
    for arm in (None, TwoLinkArm(base=tuple(wrist0 - [0.1, 0.45]))):
        tr = simulate(wrist0, port, L, t_meas[:2] + 2e-3 * top, port_force_over_ei=c, arm=arm,
                      noise_half_widths=LIBERTY.half_widths(L), noise="fixed", noise_unit=u,
                      n_steps=15)
        assert np.all(np.diff(tr.measured_error) < 0)
        assert np.all(tr.error_ratio <= tr.motion_error * 1.01)
        assert tr.error_ratio[0] == pytest.approx(g, rel=0.02)  # along the worst direction


def test_metric_above_one_gives_divergence():
    """Sec. III: ||G|| > 1 indicates "the potential for divergence": at r/L = 0.45 the
    worst Liberty vertex (||G|| ~ 2) as a constant bias makes the error grow by ~||G|| per
    step along the worst direction until the controller fails."""
    cfg, wrist0, port, c = _start(0.45)
    u, G, g, t_meas = _worst_vertex(cfg)
    assert g > 1.5
    top = np.linalg.svd(G)[2][0]
    tr = simulate(wrist0, port, L, t_meas[:2] + 2e-3 * top, port_force_over_ei=c,
                  noise_half_widths=LIBERTY.half_widths(L), noise="fixed", noise_unit=u,
                  n_steps=15)
    assert tr.error_ratio[0] == pytest.approx(g, rel=0.02)
    assert tr.measured_error.max() > 10 * tr.measured_error[0]
    assert tr.status in ("diverged", "left_domain", "no_jacobian")


def test_divergence_is_declared_at_diverge_factor_times_the_initial_error():
    """Trajectory.status: "diverged" once the measured error grows past diverge_factor times
    the initial error (relative, not in metres): at r/L = 0.45 with the worst Liberty vertex
    and diverge_factor 3 the run stops at the first step beyond 3 e_0."""
    cfg, wrist0, port, c = _start(0.45)
    u, G, g, t_meas = _worst_vertex(cfg)
    top = np.linalg.svd(G)[2][0]
    tr = simulate(wrist0, port, L, t_meas[:2] + 2e-3 * top, port_force_over_ei=c,
                  noise_half_widths=LIBERTY.half_widths(L), noise="fixed", noise_unit=u,
                  n_steps=15, diverge_factor=3.0)
    e = tr.measured_error
    assert tr.status == "diverged", tr.reason
    assert e[-1] > 3 * e[0] and np.all(e[:-1] <= 3 * e[0])


def test_plant_holding_tip_force_converges_at_the_metric_rate():
    """Sec. II.B differentiates with F_p fixed; a plant that holds F_t/EI instead makes
    the noise-free flexion controller converge linearly at the rate eq. (16) predicts."""
    cfg, wrist0, port, _ = _start(0.6)
    tr = simulate(wrist0, port, L, cfg.tip_pose[0, :2] + [3e-3, 3e-3],
                  tip_force_over_ei=cfg.tip_force_over_ei, n_steps=20, converge_tol=1e-11)
    assert tr.status == "converged"
    assert np.all(tr.motion_error > 1e-3)
    r = tr.error_ratio[np.isfinite(tr.error_ratio)]
    assert np.all(r <= tr.motion_error[:len(r)] * 1.01 + 1e-6)


def test_uniform_noise_reaches_the_noise_floor():
    """With fresh Liberty noise every cycle at a convergent depth the true tip error falls
    from 7 mm to the order of the sensor noise (0.0021 L = 0.75 mm)."""
    cfg, wrist0, port, c = _start(0.7)
    tr = simulate(wrist0, port, L, cfg.tip_pose[0, :2] + [5e-3, 5e-3], port_force_over_ei=c,
                  noise_half_widths=LIBERTY.half_widths(L), noise="uniform",
                  rng=np.random.default_rng(3), n_steps=15)
    assert tr.status == "max_steps"
    assert tr.error[5:].max() < 3e-3 and np.median(tr.error[5:]) < 1.5e-3


def test_bad_arguments():
    """User mistakes are ValueErrors with a message, not tracebacks deep in the model."""
    cfg, wrist0, port, c = _start(0.6)
    tgt = cfg.tip_pose[0, :2]
    with pytest.raises(ValueError, match="controller"):
        simulate(wrist0, port, L, tgt, port_force_over_ei=c, controller="pid")
    with pytest.raises(ValueError, match="exactly one"):
        simulate(wrist0, port, L, tgt)
    with pytest.raises(ValueError, match="noise_unit"):
        simulate(wrist0, port, L, tgt, port_force_over_ei=c, noise="fixed",
                 noise_half_widths=np.ones(6) * 1e-3)
    with pytest.raises(ValueError, match="outside the model"):
        simulate(port + [0.5, 0.0], port, L, tgt, port_force_over_ei=c)
