"""User promise: the straight shaft is the common case in a servo loop, not an
edge case.  As the bending vanishes, the flexion Jacobian tends continuously to
the lever Jacobian about the port; with no usable bending it is the lever about
`port_hint`; and every degenerate or bad input has a documented answer — never a
silent NaN, never a crash."""

import numpy as np
import pytest

import flexjac
from flexjac.planar import api as planar_api

L = 0.355


def configuration(port_force_over_ei, depth=0.6, angle=0.4):
    port = np.array([0.01, -0.02])
    wrist = port - depth * L * np.array([np.cos(angle), np.sin(angle)])
    fw = flexjac.forward(wrist, port, L, port_force_over_ei=port_force_over_ei)
    return np.r_[wrist, fw.wrist_angle], fw.tip_pose, port


@pytest.mark.parametrize("bending", [1e-3, 1e-6])
def test_flexion_jacobian_tends_to_lever_about_true_port(bending):
    """Eq. (12) stays well defined for any bending > 0 in noise-free data: at
    F_p/EI = 1e-3 and 1e-6 1/m^2 the poses still locate the true port, and J_i
    differs from the lever about it by O(F_p/EI)."""
    wrist, tip, port = configuration(bending)
    J, info = flexjac.flexion_jacobian(wrist, tip, L, return_info=True)
    assert info.path == "flexion"
    np.testing.assert_allclose(info.port_position, port, atol=1e-7 * L)
    lever = flexjac.lever_jacobian(wrist[:2], port, L)
    gap = np.abs(J - lever).max()
    assert gap <= 0.1 * bending  # measured slope ~0.03 per 1/m^2 at this depth
    if bending == 1e-3:
        assert gap > 1e-7  # the correction is there, not the lever by accident


def test_gap_to_lever_shrinks_linearly_with_bending():
    """Continuity at the singularity: ||J_i - J_lever|| / (F_p/EI) is the same
    constant at 1e-2, 1e-3, 1e-4 (a first-order limit, no jump)."""
    ratios = []
    for bending in (1e-2, 1e-3, 1e-4):
        wrist, tip, port = configuration(bending)
        J = flexjac.flexion_jacobian(wrist, tip, L)
        ratios.append(np.abs(J - flexjac.lever_jacobian(wrist[:2], port, L)).max() / bending)
    np.testing.assert_allclose(ratios, ratios[0], rtol=2e-2)


def test_straight_shaft_uses_port_hint_and_says_so():
    """Zero bending: eq. (12) is 0/0, the poses carry no port information; with a
    port_hint the result is the lever about it, and info says which path and why."""
    wrist, tip, port = configuration(0.0)
    J, info = flexjac.flexion_jacobian(wrist, tip, L, port_hint=port, return_info=True)
    np.testing.assert_array_equal(J, flexjac.lever_jacobian(wrist[:2], port, L))
    assert info.path == "port_hint" and info.valid and "straight" in info.reason
    np.testing.assert_array_equal(info.port_position, port)
    # the fast path (no return_info) gives the same matrix
    np.testing.assert_array_equal(flexjac.flexion_jacobian(wrist, tip, L, port_hint=port), J)


def test_straight_shaft_without_hint_raises_or_flags():
    """No bending and no hint: FlexionError naming the configuration and the
    remedy; with return_info the row is NaN and flagged invalid (not silent)."""
    wrist, tip, _ = configuration(0.0)
    with pytest.raises(flexjac.FlexionError, match="configuration 0: straight shaft.*port_hint"):
        flexjac.flexion_jacobian(wrist, tip, L)
    J, info = flexjac.flexion_jacobian(wrist, tip, L, return_info=True)
    assert np.isnan(J).all() and not info.valid and info.path == "invalid"


def lever_eq17(wrist_xy, port):
    """Eq. (17) in (5) written out: I - (L/d)(I - u u^T), u = (p_p - p_w)/d."""
    d = np.asarray(port, float) - np.asarray(wrist_xy, float)
    u = d / np.hypot(*d)
    return np.eye(2) - (L / np.hypot(*d)) * (np.eye(2) - np.outer(u, u))


def fd_fixed_port(wrist_xy, port, port_force_over_ei, h=1e-7):
    """d p_tip / d p_wrist by central differences of the model (eq. 18) with the port and
    F_p/EI held (Sec. II.B); world frame, rows (x_t, y_t), columns (x_w, y_w)."""
    def tip(w):
        return flexjac.forward(w, port, L, port_force_over_ei=port_force_over_ei).tip_pose[:2]
    return np.column_stack([(tip(wrist_xy + h * e) - tip(wrist_xy - h * e)) / (2 * h)
                            for e in np.eye(2)])


def test_batch_mixes_paths_per_configuration():
    """A batch holding bent shafts (both bending signs) and a straight one takes each row's own
    path: the bent rows are the finite-difference Jacobian of the model with the port and F_p
    held (noise-free poses locate the true port), the straight row is eq. (17) about the hint."""
    bendings = (2.0, 0.0, -1.5, 1e-3)
    rows = [configuration(c) for c in bendings]
    wrist = np.array([r[0] for r in rows])
    tip = np.array([r[1] for r in rows])
    port = rows[0][2]
    hint = port + [0.004, -0.003]  # not the true port: the straight row must pivot about it
    J, info = flexjac.flexion_jacobian(wrist, tip, L, port_hint=hint, return_info=True)
    assert list(info.path) == ["flexion", "port_hint", "flexion", "flexion"]
    for i, c in enumerate(bendings):
        if c == 0.0:
            np.testing.assert_allclose(J[i], lever_eq17(wrist[i, :2], hint), rtol=1e-12, atol=1e-14)
        else:
            np.testing.assert_allclose(J[i], fd_fixed_port(wrist[i, :2], port, c), rtol=0, atol=1e-6)
    assert np.abs(J[0] - J[2]).max() > 1e-3  # the bending's sign matters


def test_port_estimate_outside_shaft_falls_back_to_hint():
    """Noise can put the eq. (12) port outside (0, L): then J is eq. (17) about the hint."""
    wrist, tip = np.array([0, 0, 0.0]), np.array([L, 0, 0.01])  # eq. (12): a = 2L
    J, info = flexjac.flexion_jacobian(wrist, tip, L, port_hint=[0.2, 0.01], return_info=True)
    assert info.path == "port_hint" and "outside" in info.reason
    np.testing.assert_allclose(J, lever_eq17(wrist[:2], [0.2, 0.01]), rtol=1e-12, atol=1e-14)
    with pytest.raises(flexjac.FlexionError, match="outside"):
        flexjac.flexion_jacobian(wrist, tip, L)


def test_port_hint_at_the_wrist_is_invalid_not_nan_silently():
    wrist, tip = np.array([0, 0, 0.0]), np.array([L, 0, 0.0])
    J, info = flexjac.flexion_jacobian(wrist, tip, L, port_hint=[0.0, 0.0], return_info=True)
    assert not info.valid and "coincides with the wrist" in info.reason
    with pytest.raises(flexjac.FlexionError, match="coincides with the wrist"):
        flexjac.flexion_jacobian(wrist, tip, L, port_hint=[0.0, 0.0])


def test_forward_port_at_wrist_or_beyond_the_tip():
    """Eq. (18) has no root in (0, L) when the port is at the wrist or farther
    than L from it: a ValueError says so, or NaN flagged with allow_invalid."""
    with pytest.raises(ValueError, match="coincides with the wrist"):
        flexjac.forward([0, 0], [0, 0], L, port_force_over_ei=1.0)
    with pytest.raises(ValueError, match="farther from the port"):
        flexjac.forward([0, 0], [0.5, 0], L, port_force_over_ei=1.0)
    res = flexjac.forward([[0, 0], [0, 0]], [[0.5, 0], [0.2, 0]], L, port_force_over_ei=1.0,
                          allow_invalid=True)
    assert list(res.valid) == [False, True] and np.isnan(res.tip_pose[0]).all()
    with pytest.raises(ValueError, match="exactly one"):
        flexjac.forward([0, 0], [0.2, 0], L)


def test_coinciding_wrist_and_tip_is_an_error():
    with pytest.raises(ValueError, match="coincide at row 0"):
        flexjac.flexion_jacobian([0, 0, 0.0], [0, 0, 0.1], L)
    with pytest.raises(ValueError, match="coincide at row 1"):
        flexjac.flexion_jacobian(np.zeros((2, 3)) + [[0, 0, 0], [1, 1, 0]],
                                 np.array([[L, 0, 0.0], [1, 1, 0.0]]), L, port_hint=[0.1, 0])


def test_singular_estimated_jacobian_gives_infinite_motion_error():
    """A singular J_hat commands unbounded motion: ||G|| = inf (documented), and
    controller_step refuses with FlexionError."""
    assert flexjac.motion_error(np.eye(2), np.zeros((2, 2))) == np.inf
    assert flexjac.motion_error(np.eye(2), [[1, 2], [2, 4]]) == np.inf
    # a wrist at distance L from the port: the lever J = I - (I - u u^T) is singular
    wrist, tip = np.array([0, 0, 0.0]), np.array([L, 0, 0.0])
    with pytest.raises(flexjac.FlexionError, match="singular"):
        flexjac.controller_step(wrist, tip, [L + 0.01, 0], L, port_hint=[L, 0.0])


@pytest.mark.parametrize("bad, match", [
    (([0, 0, np.nan], [0.3, 0, 0], 0.355), "wrist_pose: non-finite value nan at row 0, column 2"),
    (([0, 0, 0], [0.3, np.inf, 0], 0.355), "tip_pose: non-finite"),
    (([0, 0], [0.3, 0, 0], 0.355), r"wrist_pose: expected shape \(3,\) or \(N, 3\)"),
    (([0, 0, 0], [0.3, 0, 0], -1.0), "length must be a finite number > 0"),
    (([0, 0, 0], [0.3, 0, 0], float("nan")), "length must be a finite number > 0"),
    (([0, 0, "x"], [0.3, 0, 0], 0.355), "wrist_pose: expected numbers"),
    ((np.zeros((2, 3)), np.zeros((3, 3)), 0.355), "wrist_pose has 2 rows but tip_pose has 3"),
])
def test_bad_input_is_refused_with_a_message_naming_the_argument(bad, match):
    with pytest.raises(ValueError, match=match):
        flexjac.flexion_jacobian(*bad)


@pytest.mark.parametrize("wrist", [np.array(["0", "0", "0"]), np.zeros(3, complex),
                                   np.array([True, False, True]), None,
                                   np.array([0.0, 0.0, None], dtype=object)],
                         ids=["text", "complex", "bool", "None", "object"])
def test_input_that_is_not_real_numbers_is_the_documented_value_error(wrist):
    """The docstrings' promise (Raises: ValueError, input that is not real numbers): text,
    complex, bool and None poses are a ValueError naming wrist_pose, from the module functions
    and the Model methods, the C entry and the Python function alike."""
    model = flexjac.paper_model()
    calls = [lambda: flexjac.flexion_jacobian(wrist, [0.3, 0, 0], L),
             lambda: planar_api._flexion_jacobian(wrist, [0.3, 0, 0], L),
             lambda: model.flexion_jacobian(wrist, [0.3, 0, 0], L),
             lambda: flexjac.controller_step(wrist, [0.3, 0, 0], [0.3, 0.01], L),
             lambda: model.controller_step(wrist, [0.3, 0, 0], [0.3, 0.01], L)]
    for call in calls:
        with pytest.raises(ValueError, match="wrist_pose"):
            call()


def test_bad_input_through_the_fast_path_names_row_and_column():
    """The compiled fast path checks too (float64 arrays go straight to C)."""
    wrist = np.zeros((3, 3))
    wrist[2, 1] = np.inf
    with pytest.raises(ValueError, match="wrist_pose: non-finite value inf at row 2, column 1"):
        flexjac.flexion_jacobian(wrist, np.ones((3, 3)), L)
    with pytest.raises(ValueError, match="port_hint: non-finite"):
        flexjac.flexion_jacobian(np.zeros(3), np.ones(3), L, port_hint=np.array([np.nan, 0]))


@pytest.mark.parametrize("length", [0.0, -0.1, float("inf")])
def test_python_entry_points_refuse_a_length_that_is_not_positive(length):
    """L is a length (> 0, finite): forward, lever_jacobian and estimate refuse L = 0 too,
    naming the argument (the validation of the Python layer, not the C binding's)."""
    with pytest.raises(ValueError, match="length must be a finite number > 0"):
        flexjac.forward([0, 0], [0.2, 0], length, port_force_over_ei=1.0)
    with pytest.raises(ValueError, match="length must be a finite number > 0"):
        flexjac.lever_jacobian([0, 0], [0.2, 0], length)
    with pytest.raises(ValueError, match="length must be a finite number > 0"):
        flexjac.estimate([0, 0, 0.0], [0.3, 0, 0.01], length)


def test_estimate_refuses_row_counts_that_differ_either_way():
    """wrist_pose and tip_pose with different row counts are refused whichever is longer."""
    with pytest.raises(ValueError, match="wrist_pose has 3 rows but tip_pose has 2"):
        flexjac.estimate(np.zeros((3, 3)), np.ones((2, 3)), L)
    with pytest.raises(ValueError, match="wrist_pose has 2 rows but tip_pose has 3"):
        flexjac.estimate(np.zeros((2, 3)), np.ones((3, 3)), L)
