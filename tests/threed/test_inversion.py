"""Issue 12, item 1: the inversion from 6-DoF poses (derive/threed/inversion.py): the bending plane by
least squares from the chord and both tangents, then eqs. (8)-(14) in it.  Poses from the
independent forward model of tests/support/reference3d.py, quaternions scalar last (scipy)."""

import numpy as np
from scipy.spatial.transform import Rotation

from derive.threed import inversion as inversion3d
from tests.support import reference3d as ref


def poses(rng, c=None, roll=None):
    wrist, port, load, L, c0 = ref.random_case(rng)
    c = c0 if c is None else c
    sol = ref.solve(wrist, port, L, load=load, port_force_over_ei=c,
                    roll=rng.uniform(-3, 3) if roll is None else roll)
    return wrist, port, L, c, sol


def test_inversion_recovers_plane_port_and_force_exactly():
    """Noise-free poses give back a, F_p/EI (sign relative to n, n by the hint's side of b), the
    port and the plane to 1e-9, with zero out-of-plane residual and zero twist."""
    rng = np.random.default_rng(21)
    f = inversion3d.numeric()
    for _ in range(40):
        wrist, port, L, c, sol = poses(rng)
        hint = rng.normal(size=3)
        est = f(wrist, sol["wrist_quaternion"], sol["tip"], sol["tip_quaternion"], L, hint)
        sign = np.sign(sol["b"] @ hint)
        assert est["normal"] @ hint >= 0
        np.testing.assert_allclose(est["normal"], sign * sol["b"], atol=1e-9)
        assert abs(est["port_arc_length"] - sol["a"]) <= 1e-9 * L
        assert abs(est["port_force_over_ei"] - sign * c) <= 1e-9 * abs(c)
        assert np.linalg.norm(est["port"] - port) <= 1e-9 * L
        assert est["eigenvalues"][0] <= 1e-14 * est["eigenvalues"][1] and abs(est["twist"]) < 1e-10


def test_plane_closed_form_is_the_smallest_eigenvector_of_the_scatter():
    """The closed form (largest eigenpair by Viete, then a 2x2 problem) equals numpy's smallest
    eigenvector of S = c c^T + t_w t_w^T + t_t t_t^T, on poses that disagree (noise)."""
    rng = np.random.default_rng(22)
    f = inversion3d.numeric()
    for _ in range(30):
        wrist, port, L, c, sol = poses(rng)
        turn = Rotation.from_rotvec(rng.normal(0, 3e-3, 3))
        qt = (turn * Rotation.from_quat(sol["tip_quaternion"])).as_quat()
        est = f(wrist, sol["wrist_quaternion"], sol["tip"] + rng.normal(0, 1e-3, 3), qt, L)
        w, V = np.linalg.eigh(est["scatter"])
        b = V[:, 0] * np.sign(V[2, 0])
        np.testing.assert_allclose(est["normal"], b, atol=1e-9)
        np.testing.assert_allclose(sorted(est["eigenvalues"]), w, atol=1e-12)


def test_plane_error_shrinks_with_noise():
    """Least squares under noise: tangents and chord that disagree give lam_1 > 0 (the
    out-of-plane residual) and a plane whose error scales with the noise (x10 noise, ~x10 error)."""
    rng = np.random.default_rng(23)
    f = inversion3d.numeric()
    configs = [poses(rng) for _ in range(40)]
    medians, residuals = [], []
    for sigma in (1e-3, 1e-4, 1e-5):
        errs, res = [], []
        for wrist, _port, L, _c, sol in configs:
            noisy = [(Rotation.from_rotvec(rng.normal(0, sigma, 3)) * Rotation.from_quat(q)).as_quat()
                     for q in (sol["wrist_quaternion"], sol["tip_quaternion"])]
            est = f(wrist + rng.normal(0, sigma * L, 3), noisy[0], sol["tip"] + rng.normal(0, sigma * L, 3),
                    noisy[1], L)
            errs.append(np.arccos(min(1.0, abs(est["normal"] @ sol["b"]))))
            res.append(np.sqrt(est["eigenvalues"][0]))
        medians.append(np.median(errs))
        residuals.append(np.median(res))
    ratios = np.array(medians[:-1]) / np.array(medians[1:])
    assert ((ratios > 5) & (ratios < 20)).all(), medians
    assert residuals[0] > residuals[1] > residuals[2] > 0


def test_twist_diagnostic_sees_a_roll_about_the_tip_tangent():
    """The model is torsion-free: turning the tip sensor about its own tangent by tau shows up as
    a twist of tau and changes nothing else."""
    rng = np.random.default_rng(24)
    f = inversion3d.numeric()
    wrist, port, L, c, sol = poses(rng)
    base = f(wrist, sol["wrist_quaternion"], sol["tip"], sol["tip_quaternion"], L)
    t_t = sol["tip_frame"][:, 2]
    qt = (Rotation.from_rotvec(0.05 * t_t) * Rotation.from_quat(sol["tip_quaternion"])).as_quat()
    est = f(wrist, sol["wrist_quaternion"], sol["tip"], qt, L)
    assert abs(est["twist"] - 0.05) < 1e-9
    np.testing.assert_allclose(est["port"], base["port"], atol=1e-12)


def test_quaternion_sign_does_not_matter():
    """q and -q are the same rotation: the estimate is unchanged."""
    rng = np.random.default_rng(25)
    f = inversion3d.numeric()
    wrist, port, L, c, sol = poses(rng)
    a = f(wrist, sol["wrist_quaternion"], sol["tip"], sol["tip_quaternion"], L)
    b = f(wrist, -sol["wrist_quaternion"], sol["tip"], -sol["tip_quaternion"], L)
    np.testing.assert_allclose(a["port"], b["port"], atol=1e-12)
    assert abs(a["twist"] - b["twist"]) < 1e-12 or abs(abs(a["twist"] - b["twist"]) - 2 * np.pi) < 1e-9
