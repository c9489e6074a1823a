"""Every field of the planar result types (ForwardResult, Estimate, FlexionInfo,
RayIntersection) against an oracle that is not the code under test: the independent reference
model (tests/support/reference3d.py, its own Newton solve of eqs. 1, 8, 18) with everything in
the world x-y plane, the shape's closed forms (eqs. 1-2, 10: reference3d.shape), and rays
through a hand-placed point.  World frame; angles are the sensor tangent's direction, rad."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from flexjac.planar import results as R
from flexjac.planar.rays import port_from_rays
from tests.support import reference3d as ref

L = 0.355


def _angle(frame):
    """The world angle of a sensor frame's +z (the shaft tangent)."""
    return float(np.arctan2(frame[1, 2], frame[0, 2]))


def _planar(wrist, port, **force):
    """The reference model's solution with the load normal to the wrist-port line, in plane."""
    d = np.asarray(port) - wrist
    phi = np.arctan2(d[1], d[0])
    load = np.array([-np.sin(phi), np.cos(phi), 0.0])
    return ref.solve(np.r_[wrist, 0.0], np.r_[port, 0.0], L, load=load, **force)


CASES = [(np.array([-0.2, 0.03]), np.array([0.0, 0.0]), 5.0),
         (np.array([0.05, -0.1]), np.array([0.1, 0.05]), -3.0),
         (np.array([0.0, 0.0]), np.array([-0.25, 0.05]), 8.0)]


@pytest.mark.parametrize("held", ["port", "tip"])
def test_forward_fields_equal_the_reference_model(held):
    """ForwardResult: tip_pose (x_t, y_t, theta_t), wrist_angle and port_arc_length equal the
    reference solve; port_force_over_ei is the input (port held) or F_t L / a (tip held, the
    reference's F_p); valid True and reason "" for a reachable row; a batch row too deflected
    for eq. (18) (allow_invalid) is not valid, NaN, with the reason the docstring names."""
    kw = {"port": "port_force_over_ei", "tip": "tip_force_over_ei"}[held]
    for wrist, port, c in CASES:
        sol = _planar(wrist, port, **{kw: c})
        fr = flexjac.forward(wrist, port, L, **{kw: c})
        np.testing.assert_allclose(fr.tip_pose, [*sol["tip"][:2], _angle(sol["tip_frame"])], atol=1e-10)
        assert fr.wrist_angle == pytest.approx(_angle(sol["wrist_frame"]), abs=1e-10)
        assert fr.port_arc_length == pytest.approx(sol["a"], abs=1e-12)
        assert fr.port_force_over_ei == pytest.approx(sol["port_force_over_ei"], rel=1e-9)
        assert fr.valid and fr.reason == ""
    model = flexjac.paper_model()
    both = model.forward(np.stack([CASES[0][0]] * 2), CASES[0][1], L, port_force_over_ei=[5.0, 1e5],
                         allow_invalid=True)
    assert both.valid.tolist() == [True, False]
    assert both.reason[0] == "" and "eq. (18)" in both.reason[1]
    assert np.isnan(both.tip_pose[1]).all() and np.isnan(both.port_force_over_ei[1])


def test_estimate_fields_equal_the_reference_model():
    """Estimate from the reference model's poses: port_arc_length a, port_force_over_ei c,
    port_deflection y_m(a) and slope_difference y_m'(L) - y_m'(0) (eqs. 1-2, 10 by hand),
    port_position the true port, chord_angle the wrist-to-tip direction; path_code 0, valid,
    reason "".  A straight shaft: not valid, path_code NO_PORT_STRAIGHT, its reason text."""
    for wrist, port, c in CASES:
        sol = _planar(wrist, port, port_force_over_ei=c)
        w = np.r_[wrist, _angle(sol["wrist_frame"])]
        t = np.r_[sol["tip"][:2], _angle(sol["tip_frame"])]
        est = flexjac.estimate(w, t, L)
        y_a, s0, sL = ref.shape(sol["a"], c, L)
        assert est.port_arc_length == pytest.approx(sol["a"], abs=1e-9)
        assert est.port_force_over_ei == pytest.approx(c, rel=1e-7)
        assert est.port_deflection == pytest.approx(y_a, rel=1e-7)
        assert est.slope_difference == pytest.approx(sL - s0, rel=1e-8)
        np.testing.assert_allclose(est.port_position, port, atol=1e-10)
        d = sol["tip"][:2] - wrist
        assert est.chord_angle == pytest.approx(np.arctan2(d[1], d[0]), abs=1e-12)
        assert est.path_code == 0 and est.valid and est.reason == ""
    straight = flexjac.estimate([0.0, 0.0, 0.3], [L * np.cos(0.3), L * np.sin(0.3), 0.3], L)
    assert not straight.valid and straight.path_code == R.NO_PORT_STRAIGHT
    assert straight.reason == R.PATH_REASONS[R.NO_PORT_STRAIGHT] and straight.reason


def test_flexion_info_fields_name_the_path_and_the_port():
    """FlexionInfo: a bent shaft is path "flexion" (code 0), valid, pivoting about the true port
    (the reference's), its estimate estimate()'s; a straight shaft with a port_hint is the lever
    "port_hint" about the hint; without one "invalid" (J NaN), port_position NaN; reason the
    generated sentence of each path."""
    wrist, port, c = CASES[0]
    sol = _planar(wrist, port, port_force_over_ei=c)
    w, t = np.r_[wrist, _angle(sol["wrist_frame"])], np.r_[sol["tip"][:2], _angle(sol["tip_frame"])]
    _, info = flexjac.flexion_jacobian(w, t, L, return_info=True)
    assert info.path_code == 0 and info.path == "flexion" and info.valid
    assert info.reason == R.PATH_REASONS[0] and "flexion model" in info.reason
    np.testing.assert_allclose(info.port_position, port, atol=1e-10)
    assert info.estimate.port_arc_length == pytest.approx(flexjac.estimate(w, t, L).port_arc_length,
                                                          rel=1e-12)
    sw, st = [0.0, 0.0, 0.3], [L * np.cos(0.3), L * np.sin(0.3), 0.3]
    hint = [0.2 * np.cos(0.3), 0.2 * np.sin(0.3)]
    _, lever = flexjac.flexion_jacobian(sw, st, L, port_hint=hint, return_info=True)
    assert lever.path == "port_hint" and lever.valid and 1 <= lever.path_code <= 3
    np.testing.assert_array_equal(lever.port_position, hint)
    assert lever.reason == R.PATH_REASONS[int(lever.path_code)]
    J, none = flexjac.flexion_jacobian(sw, st, L, return_info=True)
    assert np.isnan(J).all() and not none.valid and none.path == "invalid"
    assert none.path_code == R.NO_PORT_STRAIGHT and np.isnan(none.port_position).all()
    assert none.reason == R.PATH_REASONS[R.NO_PORT_STRAIGHT] and "port_hint" in none.reason


def test_ray_intersection_fields_by_hand():
    """RayIntersection: two rays through (0.1, 0.2) at angles 0 and pi/3 give the point,
    residual_rms 0, angular_spread pi/3, condition_number (1 + cos)/(1 - cos) = 3 (the normal
    matrix sum(I - u u^T) has eigenvalues 1 +- cos(pi/3)), n_rays 2, valid, reason "".  Three
    lines x = 0, y = 0 and x + y = 1 (by hand: the least-squares point (1/3, 1/3) (1 - 1/(2+1)),
    distances 1/3, 1/3 and 1/(3 sqrt 2)): residual_rms sqrt((1/9 + 1/9 + 1/18) / 3).  Parallel
    rays: not valid, NaN port, a reason."""
    p = np.array([0.1, 0.2])
    ang = np.array([0.0, np.pi / 3])
    est = port_from_rays(p - 0.1 * np.c_[np.cos(ang), np.sin(ang)], ang)
    np.testing.assert_allclose(est.port_position, p, atol=1e-14)
    assert est.residual_rms == pytest.approx(0.0, abs=1e-14)
    assert est.angular_spread == pytest.approx(np.pi / 3, rel=1e-12)
    assert est.condition_number == pytest.approx(3.0, rel=1e-12)
    assert est.n_rays == 2 and est.valid and est.reason == ""
    three = port_from_rays(np.array([[0.0, 0.5], [0.5, 0.0], [1.0, 0.0]]),
                           np.array([np.pi / 2, 0.0, 3 * np.pi / 4]))
    q = three.port_position
    # the least-squares point of x = 0, y = 0, x + y = 1 solves [[3/2, 1/2], [1/2, 3/2]] q = [1/2, 1/2]
    np.testing.assert_allclose(q, [0.25, 0.25], atol=1e-14)
    dist = np.array([q[0], q[1], (1 - q.sum()) / np.sqrt(2)])
    assert three.residual_rms == pytest.approx(np.sqrt(np.mean(dist**2)), rel=1e-12)
    assert three.n_rays == 3 and three.valid
    par = port_from_rays(np.array([[0.0, 0.0], [0.0, 1.0]]), np.array([0.4, 0.4]))
    assert not par.valid and par.reason and np.isnan(par.port_position).all()
    assert par.angular_spread == 0.0 and par.condition_number == np.inf
