"""The 6-axis wrist force/torque sensor in 3-D (issue 26 item 4; derive/wrench/threed.py,
flexjac.estimate_from_wrench_3d): the wrench inversion recovers the tip pose and the port arc
length from noise-free statics of the independent truth simulator (flexjac_truth's 3-D
elastica) to 1e-9, and from the independent small-deflection reference model
(tests/support/reference3d.py) at any load; its J equals central differences of that reference
(world frame); the wrench in the sensor's frame gives the world frame's estimate; a straight
shaft is the 3-D lever; in the world x-y plane it is the planar inversion; bad input is refused
naming the argument; a noisy wrench moves the estimate as first-order propagation says."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import flexjac
from flexjac.wrench import threed as W3
from flexjac_truth.elastica3d import solve_elastica3d_batch
from flexjac_truth.frames3d import frame_quaternions
from tests.support import reference3d as ref

EI = 1.15
L = 0.355


def _truth(n, force, seed, roll=True):
    """n noise-free 3-D elastica configurations (flexjac_truth), the tip force of magnitude
    ``force`` (N) in a random direction: (wrist poses (n, 7), wrenches (n, 6, world), port
    (n, 3), solution)."""
    rng = np.random.default_rng(seed)
    wrist = rng.uniform(-0.1, 0.1, (n, 3))
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    port = wrist + rng.uniform(0.2, 0.8, (n, 1)) * L * u
    f = rng.normal(size=(n, 3))
    f *= force / np.linalg.norm(f, axis=1, keepdims=True)
    sol = solve_elastica3d_batch(wrist, port, f, length=L, ei=EI,
                                 wrist_roll=rng.uniform(-np.pi, np.pi, n) if roll else 0.0)
    assert sol.converged.all()
    q = frame_quaternions(sol.wrist_tangent, sol.wrist_x_axis)
    return np.c_[wrist, q], np.c_[sol.wrist_force, sol.wrist_moment], port, sol


def _errors(est, sol):
    """(a, tip position, tip frame rotation angle, tip force) errors against the truth, per row."""
    qt = frame_quaternions(sol.tip_tangent, sol.tip_x_axis)
    turn = (Rotation.from_quat(est.tip_pose[:, 3:]) * Rotation.from_quat(qt).inv()).magnitude()
    return (np.abs(est.port_arc_length - sol.a), np.abs(est.tip_pose[:, :3] - sol.tip).max(axis=1),
            turn)


def test_truth_statics_give_tip_pose_and_port_arc_length_to_1e9():
    """Issue 26: from noise-free statics (the truth simulator's 3-D elastica: its wrist reaction
    as the 6-axis wrench, world frame; the model itself never), the tip position, the tip frame
    and a to 1e-9 (m, rad) at loads where the small-deflection model is exact to that order
    (|f_t| = 1 mN, 40 random configurations in random planes and rolls); the tip force to
    1e-4 of itself (the force's split along the chord is first order in the bending angle).
    The residual is the neglected nonlinearity: ten times the load, a hundred times the error
    (quadratic in the load, within 0.5-2x of 100)."""
    small = _truth(40, 1e-3, 3)
    est = flexjac.estimate_from_wrench_3d(*small[:3], L, EI)
    assert est.valid.all()
    da, dp, dq = _errors(est, small[3])
    assert da.max() < 1e-9 and dp.max() < 1e-9 and dq.max() < 1e-9
    f_true = -(small[3].wrist_force + small[3].port_force)
    f_err = np.linalg.norm(est.tip_force - f_true, axis=1)
    assert (f_err < 1e-4 * np.linalg.norm(f_true, axis=1)).all()
    large = _truth(40, 1e-2, 3)
    est10 = flexjac.estimate_from_wrench_3d(*large[:3], L, EI)
    _, dp10, _ = _errors(est10, large[3])
    ratio = np.median(dp10 / dp)
    assert 50 < ratio < 200, ratio


def _reference_rows(k, seed, axial=0.0):
    """k configurations of the independent reference model with their pinned-wrist wrench
    (R_w n - f_ax e with R_w = EI c (L - a)/L, derive/threed/beam.py's balance, written here)."""
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(k):
        wrist, port, load, Lr, c = ref.random_case(rng)
        roll = rng.uniform(-np.pi, np.pi)
        sol = ref.solve(wrist, port, Lr, load=load, port_force_over_ei=c, roll=roll)
        force = EI * c * (Lr - sol["a"]) / Lr * sol["n"] - axial * sol["e"]
        rows.append((np.r_[wrist, sol["wrist_quaternion"]], np.r_[force, 0, 0, 0], port, Lr, c, load,
                     roll, sol))
    return rows


def test_reference_model_recovered_at_any_load():
    """At loads far beyond small deflection's exactness (|F_p| L^2/EI up to 8), the estimate
    equals the independent reference model that made its wrench: a, |F_p/EI| and F_p, y_m(a),
    the tip position and frame (as matrices: q and -q are one rotation), the tip force (normal
    F_t = F_p a/L along n plus the axial force put in), n, b = e x n and a zero wrist-tangent
    residual, to 1e-9."""
    for wrist, wrench, port, Lr, c, _, _, sol in _reference_rows(12, 5, axial=0.4):
        est = flexjac.estimate_from_wrench_3d(wrist, wrench, port, Lr, EI)
        assert est.valid and est.reason == "" and est.model == "pinned"
        sign = np.sign(c)  # the estimate's n is the wrench's transverse direction: c >= 0
        assert est.port_arc_length == pytest.approx(sol["a"], abs=1e-9 * Lr)
        assert est.port_force_over_ei == pytest.approx(abs(c), rel=1e-9)
        assert est.port_force == pytest.approx(EI * abs(c), rel=1e-9)
        assert est.port_deflection == pytest.approx(sign * sol["port_deflection"], abs=1e-12)
        np.testing.assert_allclose(est.tip_pose[:3], sol["tip"], atol=1e-9)
        np.testing.assert_allclose(Rotation.from_quat(est.tip_pose[3:]).as_matrix(), sol["tip_frame"],
                                   atol=1e-9)
        np.testing.assert_allclose(est.in_plane_normal, sign * sol["n"], atol=1e-9)
        np.testing.assert_allclose(est.plane_normal, sign * sol["b"], atol=1e-9)
        f_tip = EI * c * sol["a"] / Lr * sol["n"] + 0.4 * sol["e"]
        np.testing.assert_allclose(est.tip_force, f_tip, atol=1e-9)
        assert est.tip_force_axial == pytest.approx(0.4, abs=1e-9)
        assert est.wrist_tangent_residual < 1e-7  # atan2 of a rounding-level sine
        np.testing.assert_array_equal(est.wrist_moment, 0.0)


def test_jacobian_equals_central_differences_of_the_reference():
    """J[i, j] = d p_tip[i] / d p_wrist[j], world frame, port and F_p/EI held (the load keeps its
    world direction): central differences (h = 1e-6 m) of the reference model, to 1e-6."""
    for wrist, wrench, port, Lr, c, _, _, sol in _reference_rows(6, 7):
        est = flexjac.estimate_from_wrench_3d(wrist, wrench, port, Lr, EI)
        Jfd, _, _ = ref.central_differences(wrist[:3], port, Lr, load=sol["n"], port_force_over_ei=c)
        np.testing.assert_allclose(est.jacobian, Jfd, atol=1e-6)
        J = W3.flexion_jacobian_from_wrench_3d(wrist, wrench, port, Lr, EI)
        np.testing.assert_array_equal(J, est.jacobian)


def test_both_frames_agree():
    """The wrench in the wrist sensor's frame (R(q_w)^T f, R(q_w)^T m: what a wrist F/T sensor
    reads) gives the world frame's estimate, field by field (a batch of truth configurations,
    a pinned and a moment-carrying row included), to rounding (1e-12 of each field's scale)."""
    wrist, wrench, port, _ = _truth(20, 5e-2, 8)
    wrench = wrench.copy()
    wrench[3, 3:] = [0.0, 0.2, 0.0]  # a moment: flagged in both frames
    R = Rotation.from_quat(wrist[:, 3:]).as_matrix()
    sensor = np.c_[np.einsum("nji,nj->ni", R, wrench[:, :3]), np.einsum("nji,nj->ni", R, wrench[:, 3:])]
    world = flexjac.estimate_from_wrench_3d(wrist, wrench, port, L, EI)
    local = flexjac.estimate_from_wrench_3d(wrist, sensor, port, L, EI, frame="sensor")
    for name in ("port_arc_length", "port_force_over_ei", "tip_pose", "tip_force", "in_plane_normal",
                 "plane_normal", "wrist_moment", "jacobian", "wrist_tangent_residual"):
        np.testing.assert_allclose(getattr(local, name), getattr(world, name), rtol=1e-12, atol=1e-12,
                                   err_msg=name)
    np.testing.assert_array_equal(local.valid, world.valid)
    assert not world.valid[3] and "moment" in world.reason[3]
    one = flexjac.estimate_from_wrench_3d(wrist[0], sensor[0], port[0], L, EI, frame="sensor")
    np.testing.assert_allclose(one.tip_pose, world.tip_pose[0], atol=1e-14)


def test_straight_shaft_is_the_3d_lever():
    """A wrench along the wrist-port line (only an axial tip force: the shaft is straight): J is
    the 3-D lever I - (L/d)(I - u u^T) (eq. 17 in 3-D, flexjac.lever_jacobian_3d), the tip
    p_w + L u with the wrist's frame, a = d, no load; no special path is needed.  Exactly
    along the line (an axis-aligned shaft: f_perp = 0) there is no plane: n = b = 0."""
    for rotvec in ([0.3, -0.2, 0.1], [0.0, 0.0, 0.7]):  # the second: the shaft along world +z
        wrist = np.r_[0.01, 0.02, -0.03, Rotation.from_rotvec(rotvec).as_quat()]
        u = Rotation.from_quat(wrist[3:]).as_matrix()[:, 2]
        port = wrist[:3] + 0.17 * u
        est = flexjac.estimate_from_wrench_3d(wrist, np.r_[-0.8 * u, 0, 0, 0], port, L, EI)
        assert est.valid
        np.testing.assert_allclose(est.jacobian, flexjac.lever_jacobian_3d(wrist[:3], port, L),
                                   atol=1e-14)
        np.testing.assert_allclose(est.tip_pose[:3], wrist[:3] + L * u, atol=1e-15)
        np.testing.assert_allclose(Rotation.from_quat(est.tip_pose[3:]).as_matrix(),
                                   Rotation.from_quat(wrist[3:]).as_matrix(), atol=1e-15)
        assert est.port_arc_length == pytest.approx(0.17, abs=1e-15)
        assert abs(est.port_force) < 1e-15 and est.tip_force_axial == pytest.approx(0.8)
    np.testing.assert_array_equal(u, [0.0, 0.0, 1.0])
    np.testing.assert_array_equal(est.in_plane_normal, 0.0)
    np.testing.assert_array_equal(est.plane_normal, 0.0)


def test_in_the_world_xy_plane_it_is_the_planar_inversion():
    """Wrist, port and force in the world x-y plane: a, F_p/EI, the tip position and J's in-plane
    block equal flexjac.estimate_from_wrench (the planar kernel, another program), J's z row and
    column the out-of-plane lever (1 - L/a on the diagonal, 0 elsewhere)."""
    rng = np.random.default_rng(2)
    for _ in range(8):
        phi = rng.uniform(-np.pi, np.pi)
        wrist2 = np.r_[rng.uniform(-0.1, 0.1, 2), phi]
        port2 = wrist2[:2] + rng.uniform(0.2, 0.8) * L * np.r_[np.cos(phi + 0.05), np.sin(phi + 0.05)]
        f2 = np.r_[rng.normal(size=2) * 0.5, 0.0]
        planar = flexjac.estimate_from_wrench(wrist2, f2, port2, L, EI)
        q = Rotation.from_matrix([[0, -np.sin(phi), np.cos(phi)], [0, np.cos(phi), np.sin(phi)],
                                  [-1, 0, 0]]).as_quat()  # sensor +z along (cos, sin, 0)
        est = flexjac.estimate_from_wrench_3d(np.r_[wrist2[:2], 0, q], np.r_[f2[:2], 0, 0, 0, 0],
                                              np.r_[port2, 0], L, EI)
        assert est.valid and planar.valid
        assert est.port_arc_length == pytest.approx(planar.port_arc_length, abs=1e-13)
        assert est.port_force_over_ei == pytest.approx(abs(planar.port_force_over_ei), rel=1e-10)
        np.testing.assert_allclose(est.tip_pose[:2], planar.tip_pose[:2], atol=1e-13)
        np.testing.assert_allclose(est.jacobian[:2, :2], planar.jacobian, atol=1e-11)
        assert est.jacobian[2, 2] == pytest.approx(1 - L / est.port_arc_length, rel=1e-12)
        np.testing.assert_allclose([est.jacobian[0, 2], est.jacobian[1, 2], est.jacobian[2, 0],
                                    est.jacobian[2, 1]], 0.0, atol=1e-13)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), axial=st.floats(-2.0, 2.0))
def test_round_trip_for_any_reference_configuration(seed, axial):
    """Property over the reference model's configurations (random planes, rolls, |F_p| L^2/EI up
    to 8, axial tip force up to 2 N): a and the tip position recovered to 1e-9, the one-row call
    and the batch of one give the same numbers."""
    (wrist, wrench, port, Lr, c, _, _, sol), = _reference_rows(1, seed, axial)
    one = flexjac.estimate_from_wrench_3d(wrist, wrench, port, Lr, EI)
    many = flexjac.estimate_from_wrench_3d(wrist[None], wrench[None], port[None], Lr, EI)
    assert one.valid and many.valid.all()
    assert abs(one.port_arc_length - sol["a"]) < 1e-9
    np.testing.assert_allclose(one.tip_pose[:3], sol["tip"], atol=1e-9)
    np.testing.assert_allclose(many.tip_pose[0], one.tip_pose, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(many.jacobian[0], one.jacobian, rtol=1e-13, atol=1e-14)


def test_noisy_wrench_moves_the_tip_as_first_order_propagation_says():
    """Noise is an input: with Gaussian force noise sd (the ATI Gamma's 1/160 N per axis,
    flexjac.FORCE_SD_N) on the truth's wrench, the tip position's scatter per configuration
    equals the first-order propagation sd^2 G G^T (G = d tip / d f by central differences of
    the estimate itself, world frame) within 15 % (400 draws), and its mean stays at the
    noise-free estimate (within 4 standard errors); no row is flagged by a moment noise at the
    stated moment_sd."""
    wrist, wrench, port, _ = _truth(3, 0.5, 11)
    sd, sd_m = flexjac.wrench.FORCE_SD_N, flexjac.wrench.MOMENT_SD_N_M
    rng = np.random.default_rng(12)
    for k in range(3):
        base = flexjac.estimate_from_wrench_3d(wrist[k], wrench[k], port[k], L, EI)
        G = np.empty((3, 3))
        for j in range(3):
            step = np.zeros(6)
            step[j] = 1e-6
            p = flexjac.estimate_from_wrench_3d(wrist[k], wrench[k] + step, port[k], L, EI).tip_pose[:3]
            m = flexjac.estimate_from_wrench_3d(wrist[k], wrench[k] - step, port[k], L, EI).tip_pose[:3]
            G[:, j] = (p - m) / 2e-6
        noise = np.c_[rng.normal(0, sd, (400, 3)), rng.normal(0, sd_m, (400, 3))]
        est = flexjac.estimate_from_wrench_3d(np.tile(wrist[k], (400, 1)), wrench[k] + noise,
                                              port[k], L, EI, moment_sd=sd_m)
        assert est.valid.all()
        err = est.tip_pose[:, :3] - base.tip_pose[:3]
        want = sd**2 * G @ G.T
        got = np.cov(err.T)
        assert np.trace(got) == pytest.approx(np.trace(want), rel=0.15)
        se = np.sqrt(np.diag(want) / 400)
        assert np.all(np.abs(err.mean(axis=0)) < 4 * se + 1e-12)


def test_a_wrist_moment_beyond_its_noise_is_flagged_with_the_figures():
    """A clamped wrist (flexjac_truth's wrist_clamp: the wrist transmits a moment): the pinned
    estimate is flagged, its reason names the moment and its figures, J is NaN; a single row
    and the batch say the same."""
    rng = np.random.default_rng(4)
    wrist = rng.uniform(-0.1, 0.1, (4, 3))
    u = np.tile([0.0, 0.6, 0.8], (4, 1))
    port = wrist + 0.15 * u
    sol = solve_elastica3d_batch(wrist, port, np.tile([0.3, 0.0, 0.1], (4, 1)), length=L, ei=EI,
                                 clamp_direction=u)
    q = frame_quaternions(sol.wrist_tangent, sol.wrist_x_axis)
    est = flexjac.estimate_from_wrench_3d(np.c_[wrist, q], np.c_[sol.wrist_force, sol.wrist_moment],
                                          port, L, EI)
    assert not est.valid.any()
    assert all("moment" in r and "N m >" in r for r in est.reason)
    assert np.isnan(est.jacobian).all()
    one = flexjac.estimate_from_wrench_3d(np.r_[wrist[0], q[0]], np.r_[sol.wrist_force[0],
                                          sol.wrist_moment[0]], port[0], L, EI)
    assert not one.valid and one.reason == est.reason[0]
    with pytest.raises(flexjac.FlexionError, match="moment"):
        W3.flexion_jacobian_from_wrench_3d(np.c_[wrist, q], np.c_[sol.wrist_force, sol.wrist_moment],
                                           port, L, EI)


_W = np.r_[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
_F = np.r_[0.0, 0.3, 0.0, 0.0, 0.0, 0.0]
_P = np.r_[0.0, 0.0, 0.2]


@pytest.mark.parametrize("args,kw,match", [
    ((_W[:6], _F, _P, L, EI), {}, "wrist_pose: expected shape"),
    ((_W, _F[:3], _P, L, EI), {}, "wrist_wrench: expected shape"),
    ((_W, _F, _P[:2], L, EI), {}, "port_position: expected shape"),
    ((np.r_[_W[:6], np.nan], _F, _P, L, EI), {}, "wrist_pose: non-finite"),
    ((_W, np.r_[_F[:5], np.inf], _P, L, EI), {}, "wrist_wrench: non-finite"),
    ((np.r_[_W[:6], 1.1], _F, _P, L, EI), {}, "wrist_pose.*norm"),
    ((_W, _F, None, L, EI), {}, "port_position is required"),
    ((_W, _F, _P, 0.0, EI), {}, "length"),
    ((_W, _F, _P, L, -1.0), {}, "ei"),
    ((_W, _F, _P, L, EI), {"frame": "tool"}, "frame must be"),
    ((_W, _F, _P, L, EI), {"moment_sd": 0.0}, "moment_sd"),
    ((_W, _F, _P, L, EI), {"moment_sigmas": np.nan}, "moment_sigmas"),
    ((np.tile(_W, (3, 1)), np.tile(_F, (2, 1)), _P, L, EI), {},
     "wrist_pose has 3 rows but wrist_wrench has 2"),
    ((_W, _F, "port", L, EI), {}, "port_position"),
    ((np.tile(_W, (2, 1)), _F, np.tile(_P, (3, 1)), L, EI), {}, "wrist_pose has 2 rows but port_position"),
])
def test_bad_input_is_refused_naming_the_argument(args, kw, match):
    """Malformed input: a ValueError naming the argument (and what is wrong), never a number."""
    with pytest.raises(ValueError, match=match):
        flexjac.estimate_from_wrench_3d(*args, **kw)


def test_a_port_beyond_the_shaft_is_flagged_not_refused():
    """A port farther than L from the wrist: flagged 'outside' with NaN J (a measurement, not a
    malformed call)."""
    est = flexjac.estimate_from_wrench_3d(_W, _F, np.r_[0.0, 0.0, 0.5], L, EI)
    assert not est.valid and "not between the wrist and the tip" in est.reason
    assert np.isnan(est.jacobian).all()


def test_lists_give_the_arrays_numbers():
    """Lists and other dtypes take the checked path and give the same numbers as float64 arrays."""
    a = flexjac.estimate_from_wrench_3d(_W, _F, _P, L, EI)
    b = flexjac.estimate_from_wrench_3d(_W.tolist(), _F.tolist(), list(_P), L, EI)
    np.testing.assert_array_equal(a.tip_pose, b.tip_pose)
    np.testing.assert_array_equal(a.jacobian, b.jacobian)


def _model_poses(seed):
    """A bent shaft of the generated forward model and the pinned wrench its wrist reads."""
    rng = np.random.default_rng(seed)
    wrist, port = rng.uniform(-0.05, 0.05, 3), np.array([0.12, 0.05, 0.16])
    fw = flexjac.forward_3d(wrist, port, rng.normal(size=3), rng.uniform(1, 6), L,
                            wrist_roll=rng.uniform(-3, 3))
    e = flexjac.estimate_3d(fw.wrist_pose, fw.tip_pose, L)
    f = EI * e.port_force_over_ei * (L - e.port_arc_length) / L * e.in_plane_normal
    return fw, np.r_[f, 0.0, 0.0, 0.0], port


def test_controller_step_3d_with_the_wrench_is_the_trackers_step():
    """Eq. (4) with the wrench as the measurement (flexjac.controller_step_3d(..., wrist_wrench=,
    port_position=, ei=)): on a shaft the model explains, the tracker's step from the 6-DoF
    poses, whether p_t is the predicted tip (tip_pose None) or the measured one; with a robot
    Jacobian too; a batch gives the rows' steps."""
    steps, tracked = [], []
    for seed in range(4):
        fw, wrench, port = _model_poses(seed)
        target = fw.tip_pose[:3] + [0.001, -0.0005, 0.0007]
        want = flexjac.controller_step_3d(fw.wrist_pose, fw.tip_pose, target, L)
        got = flexjac.controller_step_3d(fw.wrist_pose, None, target, L, wrist_wrench=wrench,
                                         port_position=port, ei=EI)
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-15)
        measured = flexjac.controller_step_3d(fw.wrist_pose, fw.tip_pose, target, L,
                                              wrist_wrench=wrench, port_position=port, ei=EI)
        np.testing.assert_allclose(measured, want, rtol=1e-9, atol=1e-15)
        jr = np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.1], [0.3, 0.0, 1.0]])
        np.testing.assert_allclose(
            flexjac.controller_step_3d(fw.wrist_pose, None, target, L, robot_jacobian=jr,
                                       wrist_wrench=wrench, port_position=port, ei=EI),
            flexjac.controller_step_3d(fw.wrist_pose, fw.tip_pose, target, L, robot_jacobian=jr),
            rtol=1e-9, atol=1e-15)
        steps.append((fw.wrist_pose, wrench, port, target))
        tracked.append(want)
    w, f, p, t = (np.array(x) for x in zip(*steps))
    batch = flexjac.controller_step_3d(w, None, t, L, wrist_wrench=f, port_position=p, ei=EI)
    np.testing.assert_allclose(batch, np.array(tracked), rtol=1e-9, atol=1e-15)


def test_controller_step_3d_with_a_wrench_refuses_what_it_cannot_do():
    """No ei, a target_orientation (the wrench estimate has no W), no tip pose without a wrench,
    a flagged wrench: named errors."""
    fw, wrench, port = _model_poses(1)
    target = fw.tip_pose[:3]
    with pytest.raises(ValueError, match="needs ei"):
        flexjac.controller_step_3d(fw.wrist_pose, None, target, L, wrist_wrench=wrench,
                                   port_position=port)
    with pytest.raises(ValueError, match="target_orientation"):
        flexjac.controller_step_3d(fw.wrist_pose, None, target, L, wrist_wrench=wrench,
                                   port_position=port, ei=EI, target_orientation=fw.tip_pose[3:])
    with pytest.raises(ValueError, match="tip_pose is required"):
        flexjac.controller_step_3d(fw.wrist_pose, None, target, L)
    with pytest.raises(flexjac.FlexionError, match="moment"):
        flexjac.controller_step_3d(fw.wrist_pose, None, target, L, wrist_wrench=wrench + [0, 0, 0, 0.1, 0, 0],
                                   port_position=port, ei=EI)
