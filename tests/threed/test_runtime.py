"""Issue 12, item 3: the 3-D runtime API (flexjac.threed) keeps the model's promises.

Frame and ordering of every Jacobian checked here: world frame; J[i, j] = d p_tip[i] / d p_wrist[j];
W[i, j] = the tip frame's angular velocity omega[i] (dR_tip/dt = [omega]x R_tip, rad/m) per unit
wrist velocity along world axis j; both with the port, the (transverse) load direction and the
held force fixed, by central differences (h = 1e-6 m) of :func:`flexjac.forward_3d`.
"""

import numpy as np
import pytest

import flexjac
from tests.support import reference3d as ref

H = 1e-6


def _R(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _q_of(R):
    """Scalar-last quaternion of a rotation matrix (Shepperd)."""
    tr = np.trace(R)
    k = int(np.argmax([tr, R[0, 0], R[1, 1], R[2, 2]]))
    if k == 0:
        w = np.sqrt(1 + tr) / 2
        return np.array([(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
                         (R[1, 0] - R[0, 1]) / (4 * w), w])
    i = k - 1
    j, m = (i + 1) % 3, (i + 2) % 3
    qi = np.sqrt(1 + R[i, i] - R[j, j] - R[m, m]) / 2
    q = np.zeros(4)
    q[i], q[j], q[m], q[3] = qi, (R[j, i] + R[i, j]) / (4 * qi), (R[m, i] + R[i, m]) / (4 * qi), \
        (R[m, j] - R[j, m]) / (4 * qi)
    return q


def _rot(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _config(seed, force=3.0, L=0.355):
    """A bent shaft in a random (non-world) plane, with the transverse load direction n."""
    rng = np.random.default_rng(seed)
    wrist = rng.uniform(-0.05, 0.05, 3)
    u = rng.normal(size=3)
    port = wrist + rng.uniform(0.3, 0.7) * L * u / np.linalg.norm(u)
    fr = flexjac.forward_3d(wrist, port, rng.normal(size=3), force, L, wrist_roll=rng.uniform(-3, 3))
    n = flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L).in_plane_normal
    est = flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L)
    load = n if est.port_force_over_ei > 0 else -n  # the transverse part of the load
    return wrist, port, load, L, fr


def _fd(wrist, port, load, force, L, held="port", roll=0.0):
    J, W = np.zeros((3, 3)), np.zeros((3, 3))
    for j in range(3):
        dp = np.zeros(3)
        dp[j] = H
        a = flexjac.forward_3d(wrist + dp, port, load, force, L, held=held, wrist_roll=roll)
        b = flexjac.forward_3d(wrist - dp, port, load, force, L, held=held, wrist_roll=roll)
        J[:, j] = (a.tip_pose[:3] - b.tip_pose[:3]) / (2 * H)
        Rt = _R(flexjac.forward_3d(wrist, port, load, force, L, held=held, wrist_roll=roll).tip_pose[3:])
        S = (_R(a.tip_pose[3:]) - _R(b.tip_pose[3:])) / (2 * H) @ Rt.T
        W[:, j] = [S[2, 1], S[0, 2], S[1, 0]]
    return J, W


@pytest.mark.parametrize("seed", [1, 2])
def test_jacobians_match_finite_differences_of_forward_3d(seed):
    """J (F_p/EI and F_t/EI held), W (exact) equal central differences of the forward model,
    world frame, J[i, j] = d tip_i / d wrist_j; W_reg equals W's out-of-plane column (the paper's
    'only the registration changes' is exact there); W_reg in every direction equals the
    registration's angular velocity by central differences of the reference model
    (tests/support/reference3d.py) and differs from W by the shape change the model predicts."""
    wrist, port, load, L, fr = _config(seed)
    f = abs(float(flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L).port_force_over_ei))
    J_fd, W_fd = _fd(wrist, port, load, f, L)
    J = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L)
    W = flexjac.orientation_jacobian(fr.wrist_pose, fr.tip_pose, L)
    np.testing.assert_allclose(J, J_fd, atol=2e-6)
    np.testing.assert_allclose(W, W_fd, atol=2e-5)
    W_reg = flexjac.orientation_jacobian(fr.wrist_pose, fr.tip_pose, L, reading="registration")
    # every column, not only the out-of-plane one (there W_reg = W by construction): the
    # registration (e, n, b)'s angular velocity by central differences of the independent
    # reference model (tests/support/reference3d.py), world frame, per unit wrist velocity
    _, W_ref, Wr_ref = ref.central_differences(wrist, port, L, load=load, port_force_over_ei=f)
    np.testing.assert_allclose(W_reg, Wr_ref, atol=2e-5)
    # and the registration reading differs from the exact one by what the model says (the tip
    # slope's change as a follows eq. 18), a difference that is not small
    np.testing.assert_allclose(W - W_reg, W_ref - Wr_ref, atol=2e-5)
    assert np.abs(W - W_reg).max() > 1e-2
    ft = f * fr.port_arc_length / L  # F_t L = F_p a
    J_fd_t, W_fd_t = _fd(wrist, port, load, ft, L, held="tip")
    np.testing.assert_allclose(flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L, held="tip"),
                               J_fd_t, atol=2e-6)
    np.testing.assert_allclose(flexjac.orientation_jacobian(fr.wrist_pose, fr.tip_pose, L, held="tip"),
                               W_fd_t, atol=2e-5)


def _planar_pose(x, y, theta):
    """A 6-DoF pose in the world x-y plane with the sensor +z along (cos theta, sin theta, 0)."""
    R = np.array([[0.0, -np.sin(theta), np.cos(theta)], [0.0, np.cos(theta), np.sin(theta)],
                  [-1.0, 0.0, 0.0]])
    return np.r_[x, y, 0.0, _q_of(R)]


def test_planar_reduction_equals_flexion_jacobian():
    """Everything in the world x-y plane: the x-y block of J is flexjac.flexion_jacobian's, the
    out-of-plane couplings vanish and J_zz = 1 - L/a."""
    from benchmarks.workload import bent_configurations

    wl = bent_configurations(6, seed=7)
    for w, t in zip(wl.wrist, wl.tip):
        J2 = flexjac.flexion_jacobian(w, t, wl.length)
        J3, info = flexjac.flexion_jacobian_3d(_planar_pose(*w), _planar_pose(*t), wl.length,
                                               return_info=True)
        np.testing.assert_allclose(J3[:2, :2], J2, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose([J3[0, 2], J3[1, 2], J3[2, 0], J3[2, 1]], 0, atol=1e-9)
        assert J3[2, 2] == pytest.approx(1 - wl.length / info.estimate.port_arc_length, rel=1e-9)


def test_straight_limit_is_continuous_and_the_lever_about_the_hint():
    """||J - J_lever|| / (F_p/EI) stays the same as the force goes to 0 (the limit is the 3-D
    lever whatever the plane); a straight shaft needs port_hint (code 4), then J is the lever."""
    rng = np.random.default_rng(5)
    wrist, L = np.zeros(3), 0.355
    port = np.array([0.1, 0.12, -0.05])
    load = rng.normal(size=3)
    ratios = []
    for f in (1e-2, 1e-3, 1e-4):
        fr = flexjac.forward_3d(wrist, port, load, f, L)
        J = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L)
        ratios.append(np.linalg.norm(J - flexjac.lever_jacobian_3d(wrist, port, L)) / f)
    assert max(ratios) / min(ratios) < 1.01
    fr = flexjac.forward_3d(wrist, port, load, 0.0, L)
    J, info = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L, return_info=True)
    assert info.path_code == 4 and not info.valid and np.isnan(J).all()
    with pytest.raises(flexjac.FlexionError, match="straight"):
        flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L)
    J, info = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L, port_hint=port, return_info=True)
    J_l, W_l = flexjac.lever_jacobian_3d(wrist, port, L, orientation=True)
    assert info.path_code == 1
    np.testing.assert_allclose(J, J_l, atol=1e-12)
    np.testing.assert_allclose(flexjac.orientation_jacobian(fr.wrist_pose, fr.tip_pose, L, port_hint=port),
                               W_l, atol=1e-12)


def test_an_exactly_straight_shaft_is_the_lever_single_and_batch():
    """The common servo-loop case (user promise: the straight shaft is the lever limit): poses
    whose tangents are bit-for-bit the chord direction (all three unit vectors equal: any plane
    through the shaft) are path code 4 without a hint and 1 with one, J the 3-D lever about it,
    the estimate's plane residual 0 (not NaN) -- one row, and a batch through the SIMD loop."""
    L, hint = 0.355, np.array([0.12, 0.0, 0.0])
    # sensor +z along world +x (q rotates z to x), +y, and a diagonal
    quats = [np.r_[0.5, 0.5, 0.5, 0.5], np.r_[-np.sqrt(0.5), 0, 0, np.sqrt(0.5)]]
    rows_w, rows_t = [], []
    for q in quats:
        z = np.array([2 * (q[0] * q[2] + q[1] * q[3]), 2 * (q[1] * q[2] - q[0] * q[3]),
                      1 - 2 * (q[0] ** 2 + q[1] ** 2)])  # the sensor's +z in the world
        rows_w.append(np.r_[0.0, 0.0, 0.0, q])
        rows_t.append(np.r_[L * z, q])
    for w, t in zip(rows_w, rows_t):
        port = 0.4 * t[:3]
        J, info = flexjac.flexion_jacobian_3d(w, t, L, return_info=True)
        assert info.path_code == 4 and np.isnan(J).all()
        assert flexjac.estimate_3d(w, t, L).plane_residual == 0.0
        J, info = flexjac.flexion_jacobian_3d(w, t, L, port_hint=port, return_info=True)
        assert info.path_code == 1
        np.testing.assert_allclose(J, flexjac.lever_jacobian_3d(w[:3], port, L), atol=1e-12)
    W, T = np.repeat(np.array(rows_w), 100, axis=0), np.repeat(np.array(rows_t), 100, axis=0)
    J, info = flexjac.flexion_jacobian_3d(W, T, L, port_hint=hint, return_info=True)
    assert (info.path_code == 1).all()
    np.testing.assert_allclose(J, flexjac.lever_jacobian_3d(W[:, :3], hint, L), atol=1e-12)


def test_bad_quaternions_are_errors_naming_argument_row_and_columns():
    """A quaternion whose norm is not 1 within QUATERNION_NORM_TOL (1e-3), or NaN: ValueError
    with the argument, the row and the columns, never a number; with return_info a NaN row is
    that row's refusal (tests/threed/test_tracker_gates.py), not the batch's."""
    _, _, _, L, fr = _config(3)
    wrist = np.tile(fr.wrist_pose, (3, 1))
    tip = np.tile(fr.tip_pose, (3, 1))
    bad = tip.copy()
    bad[2, 3:] *= 1 + 2e-3
    with pytest.raises(ValueError, match=r"tip_pose row 2, columns 3-6 .*norm"):
        flexjac.flexion_jacobian_3d(wrist, bad, L)
    with pytest.raises(ValueError, match=r"wrist_pose columns 3-6"):
        flexjac.flexion_jacobian_3d(fr.wrist_pose * [1, 1, 1, 1.1, 1.1, 1.1, 1.1], fr.tip_pose, L)
    nan = tip.copy()
    nan[1, 5] = np.nan
    _, info = flexjac.flexion_jacobian_3d(wrist, nan, L, return_info=True)
    assert list(info.path_code) == [0, -4, 0]
    with pytest.raises(ValueError, match=r"tip_pose: non-finite value nan at row 1, column 5"):
        flexjac.flexion_jacobian_3d(wrist, nan, L)
    ok = tip.copy()
    ok[0, 3:] *= 1 + 5e-4  # within the tolerance: renormalized
    assert np.isfinite(flexjac.flexion_jacobian_3d(wrist, ok, L)).all()
    with pytest.raises(ValueError, match="sign_hint"):
        flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L,
                                    sign_hint=fr.tip_pose[:3] - fr.wrist_pose[:3])


def test_inconsistent_poses_are_flagged_rows_with_their_path_codes():
    """Tip behind the wrist (8), port outside (0, L) (5, or the lever with a hint: 2), tangents off
    the plane (9): flagged rows with NaN J in a batch, the others untouched; a twist of either
    sign (0.1 rad about the tip tangent) is not flagged (code 10 is retired: J does not depend
    on it) and gives the untwisted row's J.  (lam_1 <=
    lam_2 ~ bending^2, so only a shaft bent well beyond 0.05 rad can show code 9; a less bent one
    absorbs the disagreement into its plane.)"""
    _, _, _, L, fr = _config(4, force=8.0)
    wrist = np.tile(fr.wrist_pose, (6, 1))
    tip = np.tile(fr.tip_pose, (6, 1))
    R_w = _R(fr.wrist_pose[3:])
    wrist[1, 3:] = _q_of(_rot(R_w[:, 0], np.pi) @ R_w)  # the wrist tangent reversed
    chord = (fr.tip_pose[:3] - fr.wrist_pose[:3]) / np.linalg.norm(fr.tip_pose[:3] - fr.wrist_pose[:3])
    R_t = _R(fr.tip_pose[3:])
    b = flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L).plane_normal
    tip[3, :3] += 0.1 * L * b  # the chord 0.1 rad off the tangents' plane
    tip[4, 3:] = _q_of(_rot(R_t[:, 2], 0.1) @ R_t)  # 0.1 rad twist about the tip tangent
    tip[5, 3:] = _q_of(_rot(R_t[:, 2], -0.1) @ R_t)  # and -0.1 rad
    # row 2: a planar-like port outside: wrist tangent along the chord, tip slightly turned
    R_c = np.column_stack([np.cross(b, chord), b, chord])
    wrist[2, 3:] = _q_of(R_c)
    tip[2, 3:] = _q_of(_rot(b, 0.01) @ R_c)
    J, info = flexjac.flexion_jacobian_3d(wrist, tip, L, return_info=True)
    assert list(info.path_code) == [0, 8, 5, 9, 0, 0]
    assert list(info.valid) == [True, False, False, False, True, True]
    assert np.isfinite(J[0]).all() and np.isnan(J[1:4]).all()
    np.testing.assert_allclose(J[4:], np.broadcast_to(J[0], (2, 3, 3)), rtol=1e-12, atol=1e-12)
    assert "behind" in info.reasons[1] and "outside" in info.reasons[2]
    _, info = flexjac.flexion_jacobian_3d(wrist, tip, L, port_hint=fr.wrist_pose[:3] + 0.1 * chord,
                                          return_info=True)
    assert list(info.path_code) == [0, 8, 2, 9, 0, 0]
    with pytest.raises(flexjac.FlexionError, match="configuration 1 .and 2 more.: a tangent points"):
        flexjac.flexion_jacobian_3d(wrist, tip, L)


def test_batch_equals_single_and_the_estimate_is_the_forward_model():
    """A batch row is the single call's answer (SIMD loop against the checked scalar path), and
    noise-free poses give back the forward model's port and arc length."""
    cfgs = [_config(s) for s in range(10, 16)]
    L = cfgs[0][3]
    wrist = np.array([c[4].wrist_pose for c in cfgs])
    tip = np.array([c[4].tip_pose for c in cfgs])
    wrist = np.repeat(wrist, 50, axis=0)  # several SIMD chunks' worth of rows
    tip = np.repeat(tip, 50, axis=0)
    J = flexjac.flexion_jacobian_3d(wrist, tip, L)
    Jb, info = flexjac.flexion_jacobian_3d(wrist, tip, L, return_info=True)
    W = flexjac.orientation_jacobian(wrist, tip, L)
    for k in range(0, len(wrist), 50):
        one_J = flexjac.flexion_jacobian_3d(wrist[k], tip[k], L)
        one_W = flexjac.orientation_jacobian(wrist[k], tip[k], L)
        np.testing.assert_allclose(J[k], one_J, rtol=1e-10, atol=1e-11)
        np.testing.assert_allclose(W[k], one_W, rtol=1e-10, atol=1e-11)
    np.testing.assert_allclose(J, Jb, rtol=1e-10, atol=1e-11)
    est = info.estimate
    for k, c in enumerate(cfgs):
        np.testing.assert_allclose(est.port_position[50 * k], c[1], atol=1e-9)
        assert est.port_arc_length[50 * k] == pytest.approx(float(c[4].port_arc_length), abs=1e-9)
        assert est.plane_residual[50 * k] < 1e-12 and abs(est.twist[50 * k]) < 1e-9


def test_quaternion_signs_do_not_matter():
    """q and -q are one rotation, and each sensor picks its own sign: J, W and the path code do
    not change when either end's quaternion is negated (the twist is taken modulo the cover)."""
    _, _, _, L, fr = _config(8)
    J, info = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, L, return_info=True)
    for w_sign, t_sign in ((1, -1), (-1, 1), (-1, -1)):
        w = np.r_[fr.wrist_pose[:3], w_sign * fr.wrist_pose[3:]]
        t = np.r_[fr.tip_pose[:3], t_sign * fr.tip_pose[3:]]
        Jf, inf = flexjac.flexion_jacobian_3d(w, t, L, return_info=True)
        assert inf.path_code == 0 and abs(inf.estimate.twist) < 1e-9
        np.testing.assert_allclose(Jf, J, atol=1e-12)
        np.testing.assert_allclose(flexjac.flexion_jacobian_3d(np.tile(w, (2, 1)), t, L)[1], J, atol=1e-12)


@pytest.mark.parametrize("n", [1, 3, 4, 5, 127, 128, 129, 255, 256, 257, 517])
def test_every_batch_row_is_its_single_call_whatever_the_chunking(n):
    """User promise: a batch's row i is the single call's J of row i for any batch size (the
    binding transposes chunks of 128 rows four at a time: tails of 1-3 rows, chunk edges), and a
    row the SIMD loop rechecks (here an exactly straight shaft among bent ones, with a port_hint)
    lands in its own place."""
    from benchmarks.threed import configurations

    wrist, tip, L = configurations(n, seed=40 + n)
    J = flexjac.flexion_jacobian_3d(wrist, tip, L)
    single = np.array([flexjac.flexion_jacobian_3d(wrist[i], tip[i], L) for i in range(n)])
    np.testing.assert_allclose(J, single, rtol=1e-10, atol=1e-11)
    k = n // 2
    wrist[k] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    tip[k] = [0.0, 0.0, L, 0.0, 0.0, 0.0, 1.0]
    hint = np.array([0.0, 0.0, 0.5 * L])
    Jh = flexjac.flexion_jacobian_3d(wrist, tip, L, port_hint=hint)
    np.testing.assert_allclose(Jh[k], flexjac.lever_jacobian_3d(wrist[k, :3], hint, L), atol=1e-12)
    rows = np.arange(n) != k
    np.testing.assert_allclose(Jh[rows], single[rows], rtol=1e-10, atol=1e-11)


def test_a_sign_hint_along_one_rows_shaft_is_refused_in_a_batch_too():
    """User promise (bad input is refused, batch or not): a sign_hint within 1e-3 of a row's
    shaft axis is a ValueError naming sign_hint in a batch as in the single call (the SIMD loops
    must hand that row to the checked path), and a fine sign_hint changes no J."""
    from benchmarks.threed import _tangent, configurations

    wrist, tip, L = configurations(40, seed=11)
    chord = tip[7, :3] - wrist[7, :3]
    vecs = [chord / np.linalg.norm(chord), _tangent(wrist[7:8, 3:])[0], _tangent(tip[7:8, 3:])[0]]
    axes = np.linalg.eigh(sum(np.outer(v, v) for v in vecs))[1]
    along = axes[:, 2] + 5e-4 * axes[:, 0]  # within 1e-3 of the shaft's mean axis, off the plane
    with pytest.raises(ValueError, match="sign_hint"):
        flexjac.flexion_jacobian_3d(wrist[7], tip[7], L, sign_hint=along)
    with pytest.raises(ValueError, match="sign_hint"):
        flexjac.flexion_jacobian_3d(wrist, tip, L, sign_hint=along)
    J = flexjac.flexion_jacobian_3d(wrist, tip, L, sign_hint=[0.3, -0.2, 0.9])
    np.testing.assert_allclose(J, flexjac.flexion_jacobian_3d(wrist, tip, L), rtol=1e-10, atol=1e-11)
