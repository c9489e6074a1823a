"""Issue 12, item 2: the 3-D Jacobians of the tip with respect to the wrist, port fixed
(derive/threed/jacobian.py), against central finite differences of an independent 3-D forward model
(tests/support/reference3d.py), in random bending planes that are not world planes."""

import numpy as np
import pytest

import flexjac
from derive.threed import inversion as inversion3d
from derive.threed import jacobian as jacobian3d
from tests.support import reference3d as ref

FORCE_KW = {"port": "port_force_over_ei", "tip": "tip_force_over_ei"}


def closed_forms(sol, wrist, port, L, force, held, mu=0.0):
    f = jacobian3d.numeric_from_frame(held)
    return f(sol["e"], sol["n"], sol["b"], port - wrist, sol["a"], force, L, mu)


def cases(n, seed, transverse=True):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        wrist, port, load, L, c = ref.random_case(rng)
        if transverse:  # the transverse part of the load as the held direction: mu = 0
            load = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)["n"]
        yield wrist, port, load, L, c


@pytest.mark.parametrize("held", ["port", "tip"])
def test_position_and_orientation_jacobians_match_finite_differences(held):
    """J (3x3), the tip's angular velocity W (3x3) and the stacked 6x3 equal central differences
    of the 3-D forward model with the port, the load direction and F_p/EI (or F_t/EI) held; also
    for a load with an axial part (mu = m.e/m.n != 0), where the plane turns about m."""
    for transverse in (True, False):
        for wrist, port, load, L, c in cases(12, 3 if transverse else 4, transverse):
            model = {"load": load, FORCE_KW[held]: c}
            sol = ref.solve(wrist, port, L, **model)
            mu = (load @ sol["e"]) / (load @ sol["n"])
            J, W_reg, W = closed_forms(sol, wrist, port, L, c, held, mu)
            J_fd, W_fd, Wr_fd = ref.central_differences(wrist, port, L, **model)
            np.testing.assert_allclose(J, J_fd, atol=1e-7)
            np.testing.assert_allclose(W, W_fd, atol=1e-6)
            np.testing.assert_allclose(W_reg, Wr_fd, atol=1e-6)
            np.testing.assert_allclose(np.vstack([J, W]), np.vstack([J_fd, W_fd]), atol=1e-6)


def test_tip_force_vector_held_is_the_tip_force_reading():
    """Holding the tip force as a world vector (normal to the chord at the configuration) is the
    F_t/EI-held reading: same J and W by finite differences."""
    for wrist, port, load, L, c in cases(8, 5):
        sol = ref.solve(wrist, port, L, load=load, tip_force_over_ei=c)
        J, _, W = closed_forms(sol, wrist, port, L, c, "tip")
        J_fd, W_fd, _ = ref.central_differences(wrist, port, L, tip_force=c * sol["n"])
        np.testing.assert_allclose(J, J_fd, atol=1e-7)
        np.testing.assert_allclose(W, W_fd, atol=1e-6)


def test_plane_rotates_about_the_port_line_along_n():
    """The Discussion's rotating plane: an out-of-plane wrist motion turns the whole shape about
    the line through the port along n (the port force's line of action) at 1/a rad per metre;
    the port stays on the shaft; the tip moves (1 - L/a) along b.  The torque-axis alternative
    (the port's line normal to the wrist-port line, gain 1 - L a/d^2) is measurably wrong."""
    ours, alt = [], []
    for wrist, port, load, L, c in cases(10, 6):
        sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
        h = 1e-6
        p = ref.solve(wrist + h * sol["b"], port, L, load=load, port_force_over_ei=c)
        m = ref.solve(wrist - h * sol["b"], port, L, load=load, port_force_over_ei=c)
        omega = ref.angular_velocity(p["registration"], m["registration"], h)
        np.testing.assert_allclose(omega, sol["n"] / sol["a"], atol=1e-6)
        gain = (p["tip"] - m["tip"]) @ sol["b"] / (2 * h)
        ours.append(abs(gain - (1 - L / sol["a"])))
        alt.append(abs(float(jacobian3d.alternative_out_of_plane_gain(sol["a"], sol["port_deflection"], L))
                       - gain))
    assert max(ours) < 1e-8 and max(alt) > 1e3 * max(ours)


def test_paper_orientation_reading_omits_the_shape_change():
    """'moving the wrist does not change the shape' (registration only, W_reg) is exact for the
    out-of-plane column; in the plane it misses b (d beta_t/da) da/dp_w, a change of the tip's
    slope as a follows eq. (18), which is not small."""
    for wrist, port, load, L, c in cases(6, 7):
        sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
        _, W_reg, W = closed_forms(sol, wrist, port, L, c, "port")
        _, W_fd, _ = ref.central_differences(wrist, port, L, load=load, port_force_over_ei=c)
        np.testing.assert_allclose(W_reg @ sol["b"], W_fd @ sol["b"], atol=1e-6)
        u = (port - wrist) / np.linalg.norm(port - wrist)
        assert np.linalg.norm((W_reg - W_fd) @ u) > 0.02 * np.linalg.norm(W_fd @ u)


def planar_case(c, angle=0.4, depth=0.6, L=0.355):
    port = np.array([0.01, -0.02, 0.0])
    wrist = port - depth * L * np.array([np.cos(angle), np.sin(angle), 0.0])
    load = np.array([-np.sin(angle), np.cos(angle), 0.0])  # b = +z
    return wrist, port, load, L


@pytest.mark.parametrize("c", [-6.0, 3.0])
def test_planar_reduction_equals_flexjac(c):
    """Everything in the world x-y plane: the 3-D pipeline (6-DoF poses -> plane -> J) has the
    x-y block of flexjac.flexion_jacobian (planar poses), J_zx = J_zy = J_xz = J_yz = 0 (the
    mirror symmetry through the plane) and J_zz = 1 - L/a (the plane turns about n through the
    port); the in-plane orientation columns turn about z only."""
    wrist, port, load, L = planar_case(c)
    sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
    est = inversion3d.numeric()(wrist, sol["wrist_quaternion"], sol["tip"], sol["tip_quaternion"], L)
    J, _, W = jacobian3d.numeric_from_frame("port")(est["chord"], est["deflection_direction"],
                                                     est["normal"], est["port"] - wrist,
                                                     est["port_arc_length"], est["port_force_over_ei"], L)
    th = lambda R: np.arctan2(R[1, 2], R[0, 2])  # noqa: E731  (the tangent's world angle)
    planar = flexjac.flexion_jacobian(np.r_[wrist[:2], th(sol["wrist_frame"])],
                                      np.r_[sol["tip"][:2], th(sol["tip_frame"])], L)
    np.testing.assert_allclose(J[:2, :2], planar, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose([J[2, 0], J[2, 1], J[0, 2], J[1, 2]], 0, atol=1e-12)
    assert abs(J[2, 2] - (1 - L / sol["a"])) < 1e-9
    np.testing.assert_allclose(W[:2, :2], 0, atol=1e-12)
    np.testing.assert_allclose(W[:, 2], sol["n"] / sol["a"], atol=1e-9)


def test_pipeline_from_poses_matches_finite_differences():
    """6-DoF poses -> derive/threed/inversion.py (plane, a, F_p/EI, port) -> J and W equal the finite
    differences of the forward model about the true port (transverse load, F_p/EI held)."""
    for wrist, port, load, L, c in cases(10, 8):
        sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
        est = inversion3d.numeric()(wrist, sol["wrist_quaternion"], sol["tip"], sol["tip_quaternion"], L,
                                    np.random.default_rng(0).normal(size=3))
        J, _, W = jacobian3d.numeric_from_frame("port")(est["chord"], est["deflection_direction"],
                                                         est["normal"], est["port"] - wrist,
                                                         est["port_arc_length"], est["port_force_over_ei"], L)
        J_fd, W_fd, _ = ref.central_differences(wrist, port, L, load=load, port_force_over_ei=c)
        np.testing.assert_allclose(J, J_fd, atol=1e-7)
        np.testing.assert_allclose(W, W_fd, atol=1e-6)


def lever3(wrist, port, L):
    d = np.linalg.norm(port - wrist)
    u = (port - wrist) / d
    cross = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) - L / d * (np.eye(3) - np.outer(u, u)), -cross / d


def test_straight_limit_is_the_3d_lever_continuously():
    """As the bending vanishes the plane becomes undefined but J and W from the poses tend to the
    3-D lever about the true port, linearly in F_p/EI (the same ratio at 1e-2, 1e-3, 1e-4)."""
    rng = np.random.default_rng(9)
    wrist, port, load, L, _ = ref.random_case(rng)
    ratios = []
    for c in (1e-2, 1e-3, 1e-4):
        sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c)
        est = inversion3d.numeric()(wrist, sol["wrist_quaternion"], sol["tip"], sol["tip_quaternion"], L)
        np.testing.assert_allclose(est["port"], port, atol=1e-6 * L)
        J, _, W = jacobian3d.numeric_from_frame("port")(est["chord"], est["deflection_direction"],
                                                         est["normal"], est["port"] - wrist,
                                                         est["port_arc_length"], est["port_force_over_ei"], L)
        Jl, Wl = lever3(wrist, port, L)
        ratios.append([np.abs(J - Jl).max() / c, np.abs(W - Wl).max() / c])
    np.testing.assert_allclose(ratios, np.broadcast_to(ratios[0], (3, 2)), rtol=2e-2)
