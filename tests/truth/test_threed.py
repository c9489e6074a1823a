"""Specification of the 3-D truth simulator (src/flexjac_truth/elastica3d.py, sessions3d.py).

The 3-D elastica must reduce to the planar truth simulator when everything lies in one world
plane, keep the shaft in the plane of its loads when there is no gravity, meet its boundary
conditions (spherical pin, frictionless port, free tip) and statics, and write frames by the
dataset contract (unit quaternions scalar last, sensor to world, +z along the tangent; the tip
frame the wrist frame parallel transported along the torsion-free shaft).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from flexjac.cli.command import main
from flexjac.dataset.threed import load_dataset_3d
from flexjac_truth.elastica import solve_elastica_batch
from flexjac_truth.elastica3d import solve_elastica3d_batch
from flexjac_truth.frames3d import frame_quaternions
from flexjac_truth.sessions import SessionConfig, SimulationError
from flexjac_truth.sessions3d import simulate_session_3d

L, EI = 0.355, 1.15
FAST = 16  # RK4 steps per segment where the test does not compare with the planar solver


def _planar_configurations(n=8, seed=1):
    rng = np.random.default_rng(seed)
    angle = rng.uniform(-3, 3, n)
    depth = rng.uniform(0.2, 0.8, n) * L
    port = rng.uniform(-0.1, 0.1, (n, 2))
    wrist = port - depth[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    f_angle = rng.uniform(0, 2 * np.pi, n)
    force = (rng.uniform(0.03, 2.5, n) * EI / L**2)[:, None] * np.column_stack(
        [np.cos(f_angle), np.sin(f_angle)])
    return wrist, port, force


def _random_3d(n=6, seed=2, load=(0.03, 2.5)):
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    port = rng.uniform(-0.1, 0.1, (n, 3))
    wrist = port - (rng.uniform(0.2, 0.8, n) * L)[:, None] * u
    f = rng.normal(size=(n, 3))
    f *= (rng.uniform(*load, n) * EI / L**2 / np.linalg.norm(f, axis=1))[:, None]
    return wrist, port, f, rng.uniform(-np.pi, np.pi, n)


@pytest.mark.parametrize("plane, q", [("xy", 0.0), ("xz", 4.0)])
def test_a_session_in_a_world_plane_is_the_planar_truth(plane, q):
    """Planar reduction: loads and supports in one world plane give the planar elastica
    (flexjac_truth.elastica, solved independently with angles) to 1e-8 L in tip and port arc
    length, 1e-8 rad in the tip tangent; with gravity along -z the plane is x-z (the planar
    simulator's load is along its -y)."""
    wrist, port, force = _planar_configurations()
    planar = solve_elastica_batch(wrist, port, force, length=L, ei=EI, distributed_load=q)
    zero = np.zeros(len(wrist))

    def embed(v):
        return np.column_stack([v[:, 0], v[:, 1], zero] if plane == "xy" else [v[:, 0], zero, v[:, 1]])

    sol = solve_elastica3d_batch(embed(wrist), embed(port), embed(force), length=L, ei=EI,
                                 distributed_load=q)
    assert sol.converged.all() and planar.converged.all()
    tip2 = np.column_stack([planar.x_t, planar.y_t])
    assert np.abs(sol.tip - embed(tip2)).max() < 1e-8 * L
    out = 2 if plane == "xy" else 1
    assert np.abs(sol.shape_r[:, :, out]).max() == 0.0
    theta = np.arctan2(sol.tip_tangent[:, 1 if plane == "xy" else 2], sol.tip_tangent[:, 0])
    assert np.abs(np.angle(np.exp(1j * (theta - planar.theta_t)))).max() < 1e-8
    assert np.abs(sol.a - planar.a).max() < 1e-8 * L
    f_scale = np.linalg.norm(force, axis=1).max()
    assert np.abs(sol.port_force - embed(planar.port_force)).max() < 1e-6 * f_scale


def test_without_gravity_the_shaft_stays_in_the_plane_of_its_loads():
    """Statics (docs/model-3d.md section 1, here without linearisation): with no distributed
    load the wrist, the port and the tip force span the bending plane, and the whole
    geometrically exact shape and its tangents lie in it (1e-12 m); gravity along -z then bends
    the shaft out of that plane (the 3-D solve, not a superposition)."""
    wrist, port, force, roll = _random_3d()
    normal = np.cross(port - wrist, force)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    flat = solve_elastica3d_batch(wrist, port, force, length=L, ei=EI, wrist_roll=roll,
                                  steps=FAST)
    assert flat.converged.all()
    off = np.einsum("nkj,nj->nk", flat.shape_r - wrist[:, None], normal)
    assert np.abs(off).max() < 1e-12
    assert np.abs(np.einsum("nkj,nj->nk", flat.shape_t, normal)).max() < 1e-12
    heavy = solve_elastica3d_batch(wrist, port, force, length=L, ei=EI, distributed_load=5.0,
                                   steps=FAST)
    off = np.einsum("nkj,nj->nk", heavy.shape_r - wrist[:, None], normal)
    assert np.abs(off).max(axis=1).min() > 1e-5


def _simpson(values, s):
    """Simpson's rule over each uniform segment [0, a] and [a, L] (K = 2 steps + 1 nodes)."""
    steps = (values.shape[1] - 1) // 2
    total = 0.0
    for seg in (slice(0, steps + 1), slice(steps, 2 * steps + 1)):
        v, h = values[:, seg], (s[:, seg][:, 1] - s[:, seg][:, 0])[:, None]
        total = total + h / 3 * (v[:, 0] + v[:, -1] + 4 * v[:, 1:-1:2].sum(1) + 2 * v[:, 2:-1:2].sum(1))
    return total


def test_pin_port_and_free_tip_conditions_and_statics_hold():
    """Boundary conditions and equilibrium: r(0) = p_w with zero wrist moment (spherical pin),
    r(a) = p_p with the port force normal to the shaft (frictionless), and the shaft in force
    and moment balance about the wrist (wrist + port + tip forces + the weight = 0; the moments
    of port, tip and distributed load vanish: the tip is moment free) to 1e-7 (RK4 at 16 steps)."""
    wrist, port, force, roll = _random_3d(seed=3)
    q = 5.0
    sol = solve_elastica3d_batch(wrist, port, force, length=L, ei=EI, distributed_load=q,
                                 wrist_roll=roll, steps=FAST)
    k = sol.port_index
    assert np.abs(sol.shape_r[:, 0] - wrist).max() == 0.0
    assert np.abs(sol.wrist_moment).max() == 0.0
    assert np.abs(sol.shape_r[:, k] - port).max() < 1e-11 * L
    f_scale = np.linalg.norm(force, axis=1) + q * L
    assert np.all(np.abs(np.sum(sol.port_force * sol.shape_t[:, k], axis=1)) < 1e-10 * f_scale)
    weight = np.array([0.0, 0.0, -q * L])
    assert np.abs(sol.wrist_force + sol.port_force + force + weight).max() < 1e-12 * f_scale.max()
    arm = sol.shape_r - wrist[:, None]
    gravity_moment = _simpson(np.cross(arm, np.array([0.0, 0.0, -q])), sol.shape_s)
    moment = (np.cross(arm[:, k], sol.port_force) + np.cross(arm[:, -1], force)
              + gravity_moment + sol.wrist_moment)
    assert np.abs(moment).max() < 1e-7 * (f_scale * L).max()  # RK4 at 16 steps per segment


def test_frames_follow_the_contract_and_are_parallel_transported():
    """Quaternions are scalar last and rotate sensor to world (scipy's from_quat gives the
    frame, its third column the shaft tangent from wrist toward tip); the tip frame is the
    wrist frame carried along the torsion-free shaft: without gravity it is the wrist frame
    turned about the plane normal by the shortest arc from T_w to T_t (docs/model-3d.md 2)."""
    wrist, port, force, roll = _random_3d(seed=4)
    sol = solve_elastica3d_batch(wrist, port, force, length=L, ei=EI, wrist_roll=roll, steps=FAST)
    q_w = frame_quaternions(sol.wrist_tangent, sol.wrist_x_axis)
    q_t = frame_quaternions(sol.tip_tangent, sol.tip_x_axis)
    assert np.allclose(np.linalg.norm(q_w, axis=1), 1.0, atol=1e-14)
    r_w, r_t = Rotation.from_quat(q_w), Rotation.from_quat(q_t)
    assert np.abs(r_w.as_matrix()[:, :, 2] - sol.wrist_tangent).max() < 1e-12
    assert np.abs(r_t.as_matrix()[:, :, 0] - sol.tip_x_axis).max() < 1e-12
    tw, tt = sol.wrist_tangent, sol.tip_tangent
    arc = np.column_stack([np.cross(tw, tt), 1 + np.sum(tw * tt, axis=1)])
    q_rel = Rotation.from_quat(arc / np.linalg.norm(arc, axis=1, keepdims=True))
    assert np.abs((q_rel * r_w).as_matrix() - r_t.as_matrix()).max() < 1e-7  # RK4, 16 steps
    # the roll is the robot's: it turns the sensor x axis about the tangent, nothing else
    other = solve_elastica3d_batch(wrist, port, force, length=L, ei=EI, wrist_roll=roll + 0.7,
                                   steps=FAST)
    assert np.abs(other.tip - sol.tip).max() == 0.0
    assert np.allclose(np.sum(other.wrist_x_axis * sol.wrist_x_axis, axis=1), np.cos(0.7))


def test_a_3d_session_writes_a_contract_dataset_with_noise_on_the_poses(tmp_path):
    """`flexjac simulate-dataset --3d` writes the contract's 3-D columns (unit quaternions,
    the wrist wrench, the port and tip force exact) that flexjac.dataset.threed loads; the recorded
    poses are the truth plus noise of the configured size; effects without a 3-D meaning
    are refused (exit 2, one line)."""
    assert main(["simulate-dataset", "--3d", "--effect", "distributed_load", "--samples", "20",
                 "--seed", "7", "--out", str(tmp_path), "--quiet"]) == 0
    data = load_dataset_3d(tmp_path / "session.csv")
    assert data.n_samples == 20 and data.wrist_wrench.shape == (20, 6)
    assert np.allclose(np.linalg.norm(data.tip_pose[:, 3:], axis=1), 1.0, atol=1e-12)
    config = SessionConfig(n_samples=20, seed=7, effects={"distributed_load": 20.0},
                           position_noise_m=0.0, angle_noise_rad=0.0, wrench=False)
    clean = simulate_session_3d(config)
    pos_err = data.wrist_pose[:, 0] - clean.recorded["x_w"]
    assert 1e-4 < np.std(pos_err) < 6e-4  # sigma 3e-4 m
    assert np.array_equal(data.tip_force[:, 2], clean.recorded["fz_t"])
    rot = Rotation.from_quat(data.wrist_pose[:, 3:]) * Rotation.from_quat(
        np.column_stack([clean.recorded[f"q{a}_w"] for a in "xyzw"])).inv()
    assert 1e-3 < np.median(rot.magnitude()) < 6e-3  # three N(0, 2 mrad) components
    with pytest.raises(SimulationError, match="not simulated in 3-D"):
        simulate_session_3d(SessionConfig(n_samples=5, seed=1, effects={"stream_lag": 0.05}))


def test_the_3d_pose_noise_has_the_configured_standard_deviation():
    """The recorded 3-D poses are the truth plus Gaussian noise of the configured size, on every
    axis: the rotation R_true^T R_recorded's rotation vector (sensor frame, rad) and the position
    error (world, m) of the wrist and of the tip sensor, each axis over n rows, give
    sum(x^2) / sigma^2 inside chi^2(n)'s two-sided 1e-4 bounds (a noise 1.3 x too small or too
    large, let alone doubled, falls outside)."""
    from scipy.stats import chi2

    n, sp, sa = 240, 3e-4, 2e-3
    s = simulate_session_3d(SessionConfig(n_samples=n, seed=5, effects={"none": None},
                                          position_noise_m=sp, angle_noise_rad=sa, wrench=False))
    lo, hi = chi2.ppf(1e-4, n), chi2.isf(1e-4, n)
    assert hi / n < 1.3**2 and lo / n > 1.3**-2  # the bounds can tell 1.3 x the sigma
    for p, q_true, p_true in (("w", "q_w", "p_w"), ("t", "q_t_sensor", "p_t_sensor")):
        rec = Rotation.from_quat(np.column_stack([s.recorded[f"q{a}_{p}"] for a in "xyzw"]))
        true = Rotation.from_quat(np.column_stack([s.truth[f"{q_true}_{a}"] for a in "xyzw"]))
        rotvec = (true.inv() * rec).as_rotvec()
        shift = np.column_stack([s.recorded[f"{a}_{p}"] - s.truth[f"{p_true}_{a}"] for a in "xyz"])
        for errors, sigma in ((rotvec, sa), (shift, sp)):
            stat = np.sum(errors**2, axis=0) / sigma**2
            assert np.all((lo < stat) & (stat < hi)), (p, sigma, stat / n)
