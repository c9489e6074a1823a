"""Paper fact: J_i = d p_t / d p_w (eq. 5), world frame, rows (x_t, y_t),
columns (x_w, y_w), with the port fixed, F_p/EI held fixed and a following
eq. (18).  Checked against central finite differences of `flexjac.forward`."""

import numpy as np
import pytest

import flexjac


def central_difference(wrist, port, length, h=1e-6, **force):
    """d tip / d wrist by central differences of the forward model, (N, 2, 2)."""
    J = np.empty((len(wrist), 2, 2))
    for j in range(2):
        step = np.zeros(2)
        step[j] = h
        plus = flexjac.forward(wrist + step, port, length, **force).tip_pose[:, :2]
        minus = flexjac.forward(wrist - step, port, length, **force).tip_pose[:, :2]
        J[:, :, j] = (plus - minus) / (2 * h)
    return J


def test_pipeline_jacobian_matches_finite_differences(bent):
    """The paper's pipeline (poses -> eqs. 8-14 -> J_i) equals the finite-difference
    Jacobian of the forward model about the true port with F_p/EI fixed."""
    J = flexjac.flexion_jacobian(bent["wrist_pose"], bent["tip_pose"], bent["length"])
    fd = central_difference(bent["wrist_pose"][:, :2], bent["port"], bent["length"],
                            port_force_over_ei=bent["port_force_over_ei"])
    np.testing.assert_allclose(J, fd, atol=2e-7)
    # and it is not the lever: the flexion correction is measurable here
    lever = flexjac.lever_jacobian(bent["wrist_pose"][:, :2], bent["port"], bent["length"])
    assert np.abs(J - lever).max() > 1e-2


@pytest.mark.parametrize("held", ["port_force_over_ei", "tip_force_over_ei"])
def test_fixed_port_jacobian_matches_finite_differences(bent, held):
    """Both readings of 'the force is constant during a wrist motion' (F_p/EI or
    F_t/EI fixed) have closed-form Jacobians that match finite differences."""
    wrist, port, L = bent["wrist_pose"][:300, :2], bent["port"][:300], bent["length"]
    force = bent["port_force_over_ei"][:300]
    if held == "tip_force_over_ei":
        force = force * bent["port_arc_length"][:300] / L  # F_t L = F_p a
    fw = flexjac.forward(wrist, port, L, **{held: force})
    J = flexjac.fixed_port_jacobian(wrist, port, fw.port_arc_length, L, **{held: force})
    np.testing.assert_allclose(J, central_difference(wrist, port, L, **{held: force}), atol=2e-7)


def test_lever_jacobian_matches_finite_differences():
    """Eq. (17) in eq. (5): the rigid lever p_t = p_w + L (p_p - p_w)/|p_p - p_w|."""
    rng = np.random.default_rng(4)
    wrist, port, L, h = rng.normal(0, 0.1, (50, 2)), rng.normal(0, 0.1, (50, 2)), 0.355, 1e-6

    def tip(w):
        u = port - w
        return w + L * u / np.linalg.norm(u, axis=1, keepdims=True)

    fd = np.stack([(tip(wrist + h * e) - tip(wrist - h * e)) / (2 * h) for e in np.eye(2)], axis=2)
    np.testing.assert_allclose(flexjac.lever_jacobian(wrist, port, L), fd, rtol=1e-6, atol=1e-6)


def test_controller_step_solves_eq4(bent):
    """Eq. (4) with J_r = I: J_i times the wrist step equals the tip error."""
    target = bent["tip_pose"][:, :2] + 1e-3
    step = flexjac.controller_step(bent["wrist_pose"], bent["tip_pose"], target, bent["length"])
    J = flexjac.flexion_jacobian(bent["wrist_pose"], bent["tip_pose"], bent["length"])
    np.testing.assert_allclose(np.einsum("nij,nj->ni", J, step), 1e-3 * np.ones((len(J), 2)),
                               rtol=1e-9)
    jr = np.array([[0.5, 0.1], [-0.2, 0.7]])
    step_r = flexjac.controller_step(bent["wrist_pose"], bent["tip_pose"], target, bent["length"],
                                     robot_jacobian=jr)
    np.testing.assert_allclose(np.einsum("nij,jk,nk->ni", J, jr, step_r), 1e-3, rtol=1e-9)


def test_motion_error_is_zero_for_the_true_jacobian_and_matches_svd(bent):
    """Eqs. (15)-(16): ||I - J J^-1|| = 0, and the closed form equals numpy's 2-norm."""
    J = flexjac.flexion_jacobian(bent["wrist_pose"], bent["tip_pose"], bent["length"])
    assert np.abs(flexjac.motion_error(J, J)).max() < 1e-12
    lever = flexjac.lever_jacobian(bent["wrist_pose"][:, :2], bent["port"], bent["length"])
    G = np.eye(2) - J @ np.linalg.inv(lever)
    np.testing.assert_allclose(flexjac.motion_error(J, lever), np.linalg.norm(G, 2, axis=(1, 2)),
                               rtol=1e-10)


def test_tip_force_is_the_port_force_by_the_moment_balance(bent):
    """Sec. II: the moment balance about the pinned wrist, F_t L = F_p a.  forward with F_t/EI
    held gives the same poses as forward with F_p/EI = (F_t/EI) L / a held (a the returned
    port arc length), and the poses' own estimate (eqs. 11-12) recovers that F_p/EI."""
    wrist, port, L = bent["wrist_pose"][:200, :2], bent["port"][:200], bent["length"]
    c_t = np.random.default_rng(8).uniform(-6.0, 6.0, 200)
    by_tip = flexjac.forward(wrist, port, L, tip_force_over_ei=c_t)
    c_p = c_t * L / by_tip.port_arc_length
    by_port = flexjac.forward(wrist, port, L, port_force_over_ei=c_p)
    np.testing.assert_allclose(by_tip.tip_pose, by_port.tip_pose, rtol=0, atol=1e-12)
    np.testing.assert_allclose(by_tip.wrist_angle, by_port.wrist_angle, rtol=0, atol=1e-12)
    est = flexjac.estimate(np.c_[wrist, by_tip.wrist_angle], by_tip.tip_pose, L)
    np.testing.assert_allclose(est.port_force_over_ei, c_p, rtol=1e-6, atol=1e-9)
