"""Every field of the 3-D result types (ForwardResult3D, Estimate3D, FlexionInfo3D) against an
oracle that is not the code under test: the independent reference model
(tests/support/reference3d.py: its own Newton solve of the shaft through the port), closed forms
(F_t L = F_p a; the eigenvalues of the scatter of three unit vectors, by numpy) or a hand-made
pose (a known roll of the tip sensor about its tangent).  Frame: world, SI, quaternions scalar
last; a 3-D rotation is compared as a matrix (q and -q are one rotation)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import flexjac
from tests.support import reference3d as ref


def _cases(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        wrist, port, load, L, c = ref.random_case(rng)
        # the transverse part of the load as the held direction (reference and flexjac agree on it)
        load = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)["n"]
        yield wrist, port, load, L, c


def _matrix(q):
    return Rotation.from_quat(q).as_matrix()


@pytest.mark.parametrize("held", ["port", "tip"])
def test_forward_3d_fields_equal_the_reference_model(held):
    """ForwardResult3D: wrist_pose, tip_pose (positions and frames), port_arc_length,
    port_position, port_force_over_ei and tip_force_over_ei equal the reference model's solve with
    the same held force (world frame); the implied force obeys F_t L = F_p a, so the ratio
    tip_force_over_ei / port_force_over_ei is a / L (not L / a) whichever force is held."""
    for wrist, port, load, L, c in _cases(6, 11):
        kw = {"port": "port_force_over_ei", "tip": "tip_force_over_ei"}[held]
        sol = ref.solve(wrist, port, L, load=load, **{kw: c})
        fr = flexjac.forward_3d(wrist, port, load, c, L, held=held)
        np.testing.assert_allclose(fr.wrist_pose[:3], wrist, atol=1e-15)
        np.testing.assert_allclose(_matrix(fr.wrist_pose[3:]), sol["wrist_frame"], atol=1e-9)
        np.testing.assert_allclose(fr.tip_pose[:3], sol["tip"], atol=1e-10)
        np.testing.assert_allclose(_matrix(fr.tip_pose[3:]), sol["tip_frame"], atol=1e-9)
        assert fr.wrist_pose[6] >= 0 and fr.tip_pose[6] >= 0
        assert fr.port_arc_length == pytest.approx(sol["a"], abs=1e-12)
        np.testing.assert_array_equal(fr.port_position, port)
        fp, ft = sol["port_force_over_ei"], sol["port_force_over_ei"] * sol["a"] / L
        assert fr.port_force_over_ei == pytest.approx(fp, rel=1e-9)
        assert fr.tip_force_over_ei == pytest.approx(ft, rel=1e-9)
        assert fr.tip_force_over_ei / fr.port_force_over_ei == pytest.approx(sol["a"] / L, rel=1e-9)
        assert (fr.port_force_over_ei if held == "port" else fr.tip_force_over_ei) == c


def test_estimate_3d_fields_equal_the_reference_model():
    """Estimate3D from the reference model's noise-free poses: port_arc_length, F_p/EI,
    port_position (the true port), plane_normal (+-b), chord_direction e, in_plane_normal n,
    port_deflection y_m(a) and slope_difference y_m'(L) - y_m'(0) (eqs. 10, 13, 14 of the
    reference's shape), plane_residual 0 and plane_definition the middle eigenvalue of
    sum u u^T over the chord and both tangents (numpy's eigvalsh), twist 0, path_code 0, valid."""
    for wrist, port, load, L, c in _cases(6, 12):
        sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
        w = np.r_[wrist, sol["wrist_quaternion"]]
        t = np.r_[sol["tip"], sol["tip_quaternion"]]
        est = flexjac.estimate_3d(w, t, L)
        assert est.port_arc_length == pytest.approx(sol["a"], abs=1e-9)
        sign = np.sign(est.plane_normal @ sol["b"])  # the sign hint picks b's sign, and F_p's
        assert est.port_force_over_ei == pytest.approx(sign * c, rel=1e-7)
        np.testing.assert_allclose(est.port_position, port, atol=1e-10)
        np.testing.assert_allclose(est.plane_normal, sign * sol["b"], atol=1e-8)
        np.testing.assert_allclose(est.chord_direction, sol["e"], atol=1e-10)
        np.testing.assert_allclose(est.in_plane_normal, sign * sol["n"], atol=1e-8)
        _, s0, sL = ref.shape(sol["a"], c, L)
        assert est.slope_difference == pytest.approx(sign * (sL - s0), rel=1e-7)
        assert est.port_deflection == pytest.approx(sign * sol["port_deflection"], rel=1e-7)
        u = [sol["e"], sol["wrist_frame"][:, 2], sol["tip_frame"][:, 2]]
        lam = np.linalg.eigvalsh(sum(np.outer(x, x) for x in u))
        assert est.plane_residual == pytest.approx(0.0, abs=1e-14)
        assert est.plane_definition == pytest.approx(lam[1], rel=1e-6)
        assert abs(est.twist) < 1e-9
        assert est.path_code == 0 and est.valid


def test_estimate_3d_twist_and_plane_residual_of_a_hand_made_pose():
    """A tip sensor rolled by 0.2 rad about its own tangent reads twist = +-0.2 rad (the roll,
    sign by the right-hand rule about t_t); a tip tangent tilted out of the plane by an angle
    eps makes plane_residual the smallest eigenvalue of sum u u^T (numpy), ~ eps^2 / 3 (a turn about n)."""
    wrist, port, load, L, c = next(_cases(1, 13))
    sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
    w = np.r_[wrist, sol["wrist_quaternion"]]
    Rt = sol["tip_frame"]
    rolled = Rt @ Rotation.from_rotvec([0, 0, 0.2]).as_matrix()  # about the sensor z = tangent
    est = flexjac.estimate_3d(w, np.r_[sol["tip"], Rotation.from_matrix(rolled).as_quat()], L)
    assert est.twist == pytest.approx(0.2, abs=1e-9)
    eps = 1e-3
    tilted = Rotation.from_rotvec(eps * sol["n"]).as_matrix() @ Rt  # turns t_t out of the plane
    est = flexjac.estimate_3d(w, np.r_[sol["tip"], Rotation.from_matrix(tilted).as_quat()], L)
    u = [sol["e"], sol["wrist_frame"][:, 2], tilted[:, 2]]
    lam = np.linalg.eigvalsh(sum(np.outer(x, x) for x in u))
    assert est.plane_residual == pytest.approx(lam[0], rel=1e-3)
    assert est.plane_residual > 1e-8


def test_flexion_info_3d_fields_are_the_path_and_the_estimate():
    """FlexionInfo3D: path_code 0 and valid for a bent shaft; a straight shaft with a port_hint
    takes a lever path (code 1-3, valid), without one no Jacobian (code >= 4, not valid); estimate
    is estimate_3d's (the same numbers); reasons is the generated sentence of each code."""
    wrist, port, load, L, c = next(_cases(1, 14))
    sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
    w, t = np.r_[wrist, sol["wrist_quaternion"]], np.r_[sol["tip"], sol["tip_quaternion"]]
    _, info = flexjac.flexion_jacobian_3d(w, t, L, return_info=True)
    assert info.path_code == 0 and info.valid
    est = flexjac.estimate_3d(w, t, L)
    assert info.estimate.port_arc_length == est.port_arc_length
    np.testing.assert_array_equal(info.estimate.port_position, est.port_position)
    assert info.reasons == flexjac.threed.path_reason(0)
    straight_t = np.r_[wrist + L * sol["e"], w[3:]]
    _, hint = flexjac.flexion_jacobian_3d(np.stack([w, w]), np.stack([straight_t, straight_t]), L,
                                          port_hint=port, return_info=True)
    assert np.all((hint.path_code >= 1) & (hint.path_code <= 3)) and hint.valid.all()
    assert hint.reasons == [flexjac.threed.path_reason(int(k)) for k in hint.path_code]


@pytest.mark.parametrize("reading", ["exact", "registration"])
def test_controller_step_3d_uses_the_orientation_reading_it_is_given(reading):
    """controller_step_3d with a target orientation is the least-squares solution of
    [w_p J; w_o W] dp = [w_p (p_d - p_t); w_o rotvec(R_d R_t^T)] (world frame), solved here by
    numpy's lstsq with W the reference model's angular velocity by central differences
    (tests/support/reference3d.py: the tip frame's for "exact", the registration's for
    "registration"); the two readings give steps that differ (the reading is not ignored)."""
    wrist, port, load, L, c = next(_cases(1, 15))
    sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
    w, t = np.r_[wrist, sol["wrist_quaternion"]], np.r_[sol["tip"], sol["tip_quaternion"]]
    J_fd, W_fd, Wr_fd = ref.central_differences(wrist, port, L, load=load, port_force_over_ei=c)
    W = W_fd if reading == "exact" else Wr_fd
    target = sol["tip"] + np.array([2e-3, -1e-3, 1.5e-3])
    turn = Rotation.from_rotvec([0.02, -0.01, 0.015])
    q_d = (turn * Rotation.from_quat(sol["tip_quaternion"])).as_quat()
    wp, wo = 1.0, 1.0  # 1 mrad counts as 1 mm: the orientation rows matter
    A = np.vstack([wp * J_fd, wo * W])
    rhs = np.r_[wp * (target - sol["tip"]), wo * turn.as_rotvec()]
    want = np.linalg.lstsq(A, rhs, rcond=None)[0]
    got = flexjac.controller_step_3d(w, t, target, L, target_orientation=q_d, orientation_weight=wo,
                                     orientation_reading=reading)
    np.testing.assert_allclose(got, want, atol=1e-9)
    other = flexjac.controller_step_3d(w, t, target, L, target_orientation=q_d, orientation_weight=wo,
                                       orientation_reading={"exact": "registration",
                                                            "registration": "exact"}[reading])
    assert np.abs(got - other).max() > 1e-6  # 1000 x the agreement with lstsq
