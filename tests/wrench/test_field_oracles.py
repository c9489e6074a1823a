"""The fields of WrenchEstimate and FusedEstimate that other tests leave unasserted, each
against an oracle that is not the code under test: the configurations of the planar forward
model (flexjac.reproduce.geometry, eqs. 1-18) with the wrench from the statics of eq. (1),
the closed form of the shape (eq. 10: y_m(a) = -c a^2 (a - L)^2 / (3 L), the moment balance
F_t L = F_p a), a textbook cantilever for the clamped wrist, and a Monte Carlo of Gaussian
sensor noise for the standard deviations and the chi-square.  World frame, SI units."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.stats import chi2 as chi2_dist

import flexjac
from flexjac.reproduce.geometry import configurations_at_depths
from flexjac.wrench import api as W
from flexjac.wrench.fusion import SensorNoise

EI = 1.15


def _session(depths, rotation=0.4, force=-3.0, axial=0.7):
    cfg = configurations_at_depths(np.asarray(depths, float), tip_force_over_ei=force,
                                   rotation_rad=rotation)
    d = cfg.tip_pose[:, :2] - cfg.wrist_pose[:, :2]
    chord = np.arctan2(d[:, 1], d[:, 0])
    wrench = W.wrist_wrench_of(chord, cfg.port_arc_length, cfg.port_force_over_ei, cfg.length,
                               EI, axial)
    return cfg, wrench, chord


def test_pinned_wrench_estimate_fields_against_the_forward_model():
    """model "pinned"; chord_angle the wrist-to-tip direction of the forward model's poses;
    port_deflection y_m(a) of eq. (10) by hand; tip_force_over_ei F_p a / (EI L) (the moment
    balance); clamp_moment the wrench's mz_w (0 here, the consistency residual); valid, reason
    "" for reachable rows and the documented text for a port farther than L."""
    cfg, wrench, chord = _session(np.linspace(0.1, 0.9, 7))
    L = cfg.length
    est = flexjac.estimate_from_wrench(cfg.wrist_pose, wrench, cfg.port_position, L, EI)
    assert est.model == "pinned" and est.valid.all() and (est.reason == "").all()
    np.testing.assert_allclose(est.chord_angle, chord, atol=1e-12)
    a, c = cfg.port_arc_length, cfg.port_force_over_ei
    np.testing.assert_allclose(est.port_deflection, -c * a**2 * (a - L) ** 2 / (3 * L), rtol=1e-9)
    np.testing.assert_allclose(est.tip_force_over_ei, c * a / L, rtol=1e-9)
    np.testing.assert_array_equal(est.clamp_moment, wrench[:, 2])
    for i in (0, 3, 6):  # one configuration: the single call's own assembly, the same fields
        one = flexjac.estimate_from_wrench(cfg.wrist_pose[i], wrench[i], cfg.port_position[i], L, EI)
        assert one.model == "pinned" and one.valid and one.reason == ""
        assert one.chord_angle == pytest.approx(chord[i], abs=1e-12)
        assert one.port_deflection == pytest.approx(-c[i] * a[i] ** 2 * (a[i] - L) ** 2 / (3 * L),
                                                    rel=1e-9)
        assert one.tip_force_over_ei == pytest.approx(c[i] * a[i] / L, rel=1e-9)
        assert one.clamp_moment == wrench[i, 2]
    far = flexjac.estimate_from_wrench(cfg.wrist_pose[0], wrench[0],
                                       cfg.wrist_pose[0, :2] + [0.5, 0.0], L, EI)
    assert not far.valid and "|p_p - p_w| >= L" in str(far.reason)


def test_clamped_wrench_estimate_fields_against_a_cantilever():
    """model "clamped": chord_angle is theta_w (the clamp's direction), port_deflection the
    clamp frame's y(a) of the cantilever superposition (by hand), wrist_angle_residual 0 (the
    wrist angle is an input), jacobian NaN (not derived for the clamped wrist), F_p/EI and the
    tip force (force balance: R = F_p - F_t along n)."""
    L, a, cp, ct, th = 0.355, 0.2, 4.0, 1.5, 0.3
    t, n = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
    y_a = -cp * a**3 / 3 + ct * a**2 * (3 * L - a) / 6
    wrist = np.array([0.01, 0.02])
    port = wrist + a * t + y_a * n
    Fp, Ft = EI * cp, EI * ct
    est = flexjac.estimate_from_wrench([*wrist, th], [*((Fp - Ft) * n), a * Fp - L * Ft], port, L, EI,
                                       model="clamped")
    assert est.model == "clamped" and est.valid and est.reason == ""
    assert est.chord_angle == th
    assert est.port_deflection == pytest.approx(y_a, rel=1e-10)
    assert est.port_force_over_ei == pytest.approx(cp, rel=1e-10)
    assert est.wrist_angle_residual == 0.0
    assert np.isnan(est.jacobian).all()
    # the tip force on the tip from the environment: F_t along -n here would be the port's
    # sign; the balance R + F_tip = F_p n gives F_tip = F_t n
    np.testing.assert_allclose(est.tip_force, Ft * n, atol=1e-10)
    assert est.tip_force_axial == pytest.approx(float(est.tip_force @ t), abs=1e-12)


def test_fused_state_and_standard_deviations_against_a_monte_carlo():
    """FusedEstimate with every sensor, pinned: state (x_w, y_w, chord angle phi, a, F_p/EI) is
    the forward model's on noise-free data with chi2 = 0; over 3000 Gaussian draws of the
    configured noise, port_position_sd, tip_pose_sd, port_force_sd and the diagonal of
    derived_covariance (port x, y, tip x, y, angle, F_p: the manifest's fusion_derived order)
    are the Monte Carlo standard deviations to 10 %, the covariance's state block too, and chi2
    is chi-square with 10 - 5 = 5 degrees of freedom (11 measured axes, the wrist force's axial
    part profiled out: derive/wrench/fusion.py), two-sided 1e-4 bounds on the sum."""
    cfg, wrench, chord = _session([0.7], rotation=0.25, axial=0.4)
    meas = {"wrist_pose": cfg.wrist_pose[0], "tip_pose": cfg.tip_pose[0], "wrist_wrench": wrench[0],
            "port_position": cfg.port_position[0]}
    noise = SensorNoise()
    exact = flexjac.fuse(cfg.length, EI, noise=noise, **meas)
    np.testing.assert_allclose(exact.state, [*cfg.wrist_pose[0, :2], chord[0], cfg.port_arc_length[0],
                                             cfg.port_force_over_ei[0]], rtol=1e-9, atol=1e-12)
    assert exact.port_arc_length == pytest.approx(cfg.port_arc_length[0], abs=1e-12)  # state[3]
    assert exact.chi2 == pytest.approx(0.0, abs=1e-12)
    m = 3000
    rng = np.random.default_rng(8)
    draws = {k: v + rng.normal(size=(m, len(v))) * np.asarray(getattr(noise, k)) for k, v in meas.items()}
    mc = flexjac.fuse(cfg.length, EI, noise=noise, **draws)
    assert mc.determined.all()
    np.testing.assert_allclose(mc.port_position.std(axis=0), exact.port_position_sd, rtol=0.1)
    np.testing.assert_allclose(mc.tip_pose.std(axis=0), exact.tip_pose_sd, rtol=0.1)
    assert mc.port_force.std() == pytest.approx(float(exact.port_force_sd), rel=0.1)
    derived = np.column_stack([mc.port_position, mc.tip_pose, mc.port_force])
    sd_derived = np.sqrt(np.diag(exact.derived_covariance))[[0, 1, 2, 3, 4, 6]]
    np.testing.assert_allclose(derived.std(axis=0), sd_derived, rtol=0.1)
    np.testing.assert_allclose(mc.state.std(axis=0), np.sqrt(np.diag(exact.covariance)), rtol=0.1)
    dof = 3 + 3 + (3 - 1) + 2 - 5
    total = float(np.sum(mc.chi2))
    assert chi2_dist.ppf(1e-4, m * dof) < total < chi2_dist.isf(1e-4, m * dof)
