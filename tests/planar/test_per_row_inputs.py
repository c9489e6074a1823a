"""User promise: "every function takes one configuration or a batch with a leading axis N"
(README, Python API), and each optional input given per row (port_hint (N, 2), robot_jacobian
(N, 2, 2), target_position (N, 2), a per-row force or port) is that row's own.

Each batched call of every C entry point (flexion_jacobian, controller_step, evaluate through
forward / fixed_port_jacobian / lever_jacobian) is checked row by row against the single-row
call with that row's inputs, on both backends (the compiled binding and the CasADi fallback),
and the eq. (4) step against numpy's solve of (J_i J_r) dtheta = p_desired - p_t with J_r the
row's own (a binding that read row 0's J_r for every row moves the wrong joints).  The lever
rows are also checked against eq. (17) written out here: J = I - (L/d)(I - u u^T), u the unit
vector from the wrist to the port, d their distance; J = d p_tip / d p_wrist, world frame,
rows (x_t, y_t), columns (x_w, y_w).
"""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac.planar.model import Model
from flexjac.reproduce.control import TwoLinkArm
from tests.support.configurations import bent_configurations

L = 0.355


@pytest.fixture(scope="module", params=["compiled", "casadi"])
def model(request):
    m = Model(backend=request.param)
    if m.backend.kind != request.param:
        pytest.skip(f"the {request.param} backend is not available here")
    return m


def lever_eq17(wrist_xy, port, length):
    """Eq. (17) in (5), independently of the generated code: I - (L/d)(I - u u^T)."""
    d = np.asarray(port, float) - np.asarray(wrist_xy, float)
    r = np.hypot(*d)
    u = d / r
    return np.eye(2) - (length / r) * (np.eye(2) - np.outer(u, u))


@pytest.fixture(scope="module")
def batch():
    """8 rows: bent (rows 0, 2, 4, 6), straight (1, 5: need the hint), port estimate outside
    the shaft (3, 7: need the hint); distinct hints, targets and two-link arm J_r per row."""
    b = bent_configurations(8, seed=4)
    W, T = b["wrist_pose"].copy(), b["tip_pose"].copy()
    phi = np.arctan2(T[:, 1] - W[:, 1], T[:, 0] - W[:, 0])
    for i in (1, 5):
        W[i, 2] = T[i, 2] = phi[i]
    for i in (3, 7):
        W[i, 2], T[i, 2] = phi[i] + 0.02, phi[i] + 0.019
    rng = np.random.default_rng(9)
    hint = b["port"] + rng.uniform(-0.01, 0.01, (8, 2))
    target = T[:, :2] + rng.uniform(-0.005, 0.005, (8, 2))
    arm = TwoLinkArm()
    joints = np.c_[rng.uniform(-1.0, 1.0, 8), rng.uniform(0.4, 2.0, 8)]
    JR = np.array([arm.jacobian(q) for q in joints])
    assert np.abs(JR - JR[0]).max() > 0.05  # the rows' J_r really differ
    return W, T, hint, target, JR


def test_flexion_jacobian_per_row_hint_is_each_rows_own(model, batch):
    """flexion_jacobian(W, T, L, port_hint=H (N, 2)) row i is the single call with H[i]; the
    rows that fall back to the hint are eq. (17) about H[i]."""
    W, T, H, _, _ = batch
    J, info = model.flexion_jacobian(W, T, L, port_hint=H, return_info=True)
    J_fast = model.flexion_jacobian(W, T, L, port_hint=H)
    assert list(info.path) == ["flexion", "port_hint"] * 4
    for i in range(len(W)):
        one = model.flexion_jacobian(W[i], T[i], L, port_hint=H[i])
        np.testing.assert_allclose(J[i], one, rtol=1e-9, atol=1e-12, err_msg=f"row {i}")
        np.testing.assert_allclose(J_fast[i], one, rtol=1e-9, atol=1e-12, err_msg=f"row {i}")
        if i % 2:
            np.testing.assert_allclose(J[i], lever_eq17(W[i, :2], H[i], L), rtol=1e-12, atol=1e-14)
            np.testing.assert_array_equal(info.port_position[i], H[i])


def test_controller_step_per_row_robot_jacobian_hint_and_target(model, batch):
    """controller_step with J_r (N, 2, 2), port_hint (N, 2) and target (N, 2): row i is the
    single call with row i's inputs, and solves eq. (4) (J_i J_r) dtheta = p_desired - p_t
    with row i's J_r (numpy's solve on the row's J_i)."""
    W, T, H, G, JR = batch
    step = model.controller_step(W, T, G, L, robot_jacobian=JR, port_hint=H)
    J = model.flexion_jacobian(W, T, L, port_hint=H)
    for i in range(len(W)):
        one = model.controller_step(W[i], T[i], G[i], L, robot_jacobian=JR[i], port_hint=H[i])
        ref = np.linalg.solve(J[i] @ JR[i], G[i] - T[i, :2])
        np.testing.assert_allclose(step[i], one, rtol=1e-9, atol=1e-15, err_msg=f"row {i}")
        np.testing.assert_allclose(step[i], ref, rtol=1e-8, atol=1e-15, err_msg=f"row {i}")
    # one (2, 2) J_r is shared by every row, and J_r = I is the wrist increment
    shared = model.controller_step(W, T, G, L, robot_jacobian=JR[3], port_hint=H)
    plain = model.controller_step(W, T, G, L, port_hint=H)
    for i in range(len(W)):
        np.testing.assert_allclose(shared[i], np.linalg.solve(J[i] @ JR[3], G[i] - T[i, :2]),
                                   rtol=1e-8, atol=1e-15)
        np.testing.assert_allclose(plain[i], np.linalg.solve(J[i], G[i] - T[i, :2]),
                                   rtol=1e-8, atol=1e-15)


def test_evaluated_functions_take_per_row_ports_and_forces(model):
    """forward, fixed_port_jacobian and lever_jacobian with a port and a force per row: row i is
    the single call; lever_jacobian is eq. (17) about row i's port."""
    b = bent_configurations(6, seed=12)
    wrist, port, force = b["wrist_pose"][:, :2], b["port"], b["port_force_over_ei"]
    fw = model.forward(wrist, port, L, port_force_over_ei=force)
    Jf = model.fixed_port_jacobian(wrist, port, fw.port_arc_length, L, port_force_over_ei=force)
    Jl = model.lever_jacobian(wrist, port, L)
    for i in range(len(wrist)):
        one = model.forward(wrist[i], port[i], L, port_force_over_ei=force[i])
        np.testing.assert_allclose(fw.tip_pose[i], one.tip_pose, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(fw.port_arc_length[i], one.port_arc_length, rtol=1e-12)
        np.testing.assert_allclose(
            Jf[i], model.fixed_port_jacobian(wrist[i], port[i], one.port_arc_length, L,
                                             port_force_over_ei=force[i]), rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(Jl[i], lever_eq17(wrist[i], port[i], L), rtol=1e-12, atol=1e-14)
    # one port for all rows (N or 1 rows per input)
    shared = model.forward(wrist, port[2], L, port_force_over_ei=force)
    one = model.forward(wrist[4], port[2], L, port_force_over_ei=force[4])
    np.testing.assert_allclose(shared.tip_pose[4], one.tip_pose, rtol=1e-12, atol=1e-15)


def test_public_functions_use_the_per_row_inputs():
    """The module-level API (flexjac.controller_step) is the same per-row contract."""
    b = bent_configurations(3, seed=2)
    W, T = b["wrist_pose"], b["tip_pose"]
    arm = TwoLinkArm()
    JR = np.array([arm.jacobian(q) for q in ([0.1, 1.0], [0.9, 0.5], [-0.6, 1.7])])
    G = T[:, :2] + 0.003
    step = flexjac.controller_step(W, T, G, L, robot_jacobian=JR)
    for i in range(3):
        J = flexjac.flexion_jacobian(W[i], T[i], L)
        np.testing.assert_allclose(step[i], np.linalg.solve(J @ JR[i], G[i] - T[i, :2]), rtol=1e-8)
