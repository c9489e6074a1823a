"""The wrist force/torque sensor as the measurement (derive/wrench/wrench.py, flexjac.wrench): the
wrench inversion recovers the model exactly on noise-free forward-simulated data, its J is
eq. (5) (finite differences), the straight shaft is the lever limit, and bad input is refused
or flagged with its reason, never a silent number."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac.reproduce.geometry import configurations_at_depths, true_flexion_jacobian
from flexjac.wrench import api as W

ROOT = Path(__file__).resolve().parents[2]
EI = 1.15


def _chord(cfg):
    d = cfg.tip_pose[:, :2] - cfg.wrist_pose[:, :2]
    return np.arctan2(d[:, 1], d[:, 0])


def _session(depths=None, rotation=0.4, force=-3.0, axial=0.7):
    depths = np.linspace(0.08, 0.92, 15) if depths is None else depths
    cfg = configurations_at_depths(depths, tip_force_over_ei=force, rotation_rad=rotation)
    wrench = W.wrist_wrench_of(_chord(cfg), cfg.port_arc_length, cfg.port_force_over_ei,
                               cfg.length, EI, axial)
    return cfg, wrench


def test_wrench_inversion_recovers_a_loads_and_tip_pose_exactly():
    """Issue: from the wrist pose, the wrist wrench, the calibrated port and EI, with no tip
    tracker: a, F_p, the tip load and the tip pose, exact on noise-free data (eq. 18 solved
    by flexjac.forward; the wrench from the statics of eq. 1)."""
    cfg, wrench = _session()
    est = flexjac.estimate_from_wrench(cfg.wrist_pose, wrench, cfg.port_position, cfg.length, EI)
    assert est.valid.all()
    np.testing.assert_allclose(est.port_arc_length, cfg.port_arc_length, rtol=0, atol=1e-12)
    np.testing.assert_allclose(est.port_force_over_ei, cfg.port_force_over_ei, rtol=1e-10)
    np.testing.assert_allclose(est.port_force, EI * cfg.port_force_over_ei, rtol=1e-10)
    np.testing.assert_allclose(est.tip_pose, cfg.tip_pose, rtol=0, atol=1e-12)
    # the tip load: normal F_t = F_p a / L (moment balance) plus the axial force put in
    n = np.column_stack([-np.sin(_chord(cfg)), np.cos(_chord(cfg))])
    t = np.column_stack([np.cos(_chord(cfg)), np.sin(_chord(cfg))])
    f_tip = EI * cfg.tip_force_over_ei * n + 0.7 * t
    np.testing.assert_allclose(est.tip_force, f_tip, rtol=0, atol=1e-10)
    np.testing.assert_allclose(est.tip_force_axial, 0.7, rtol=1e-10)
    np.testing.assert_allclose(est.jacobian, true_flexion_jacobian(cfg), rtol=0, atol=1e-10)
    np.testing.assert_allclose(est.wrist_angle_residual, 0.0, atol=1e-12)


def test_wrench_jacobian_matches_finite_differences_of_the_forward_model():
    """J_i of the wrench estimate is d tip / d wrist with the port and F_p/EI fixed (eq. 5):
    central differences of flexjac.forward."""
    cfg, wrench = _session(np.array([0.3, 0.6, 0.85]))
    J = W.flexion_jacobian_from_wrench(cfg.wrist_pose, wrench, cfg.port_position, cfg.length, EI)
    h = 1e-6
    for i in range(len(cfg)):
        fd = np.empty((2, 2))
        for j in range(2):
            e = np.zeros(2)
            e[j] = h
            tip = [np.asarray(flexjac.forward(cfg.wrist_pose[i, :2] + s * e, cfg.port_position[i],
                                              cfg.length, port_force_over_ei=cfg.port_force_over_ei[i]
                                              ).tip_pose)[:2] for s in (1, -1)]
            fd[:, j] = (tip[0] - tip[1]) / (2 * h)
        np.testing.assert_allclose(J[i], fd, atol=1e-7)


def test_straight_shaft_is_the_lever_limit_continuously():
    """F_p -> 0: the wrench inversion needs no port_hint path; J tends to eq. (17)'s lever
    about the calibrated port, continuously (the pose inversion is 0/0 there)."""
    wrist = np.array([-0.2, 0.01, 0.05])
    port = wrist[:2] + 0.2 * np.array([np.cos(0.05), np.sin(0.05)])
    lever = flexjac.lever_jacobian(wrist[:2], port, 0.355)
    est0 = flexjac.estimate_from_wrench(wrist, [0.0, 0.0, 0.0], port, 0.355, EI)
    assert est0.valid and est0.port_force_over_ei == 0.0
    np.testing.assert_allclose(est0.jacobian, lever, atol=1e-14)
    gaps = []
    for f in (1e-2, 1e-4, 1e-6):
        n = np.array([-np.sin(0.05), np.cos(0.05)])
        est = flexjac.estimate_from_wrench(wrist, [*(f * n), 0.0], port, 0.355, EI)
        gaps.append(np.abs(est.jacobian - lever).max())
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 1e-5


def test_clamped_wrist_recovers_the_clamp_moment_and_both_loads():
    """wrist_clamp: mz_w is the clamp moment, the wrench gives F_p and F_t (a textbook
    cantilever here, independent of the generated code), and the tip pose."""
    L, a, cp, ct, th = 0.355, 0.2, 4.0, 1.5, 0.3  # c = F_p/EI, c_t = F_t/EI
    Fp, Ft = EI * cp, EI * ct
    t, n = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
    y = lambda x: (-cp * x**2 * (3 * a - x) / 6 if x <= a else -cp * a**2 * (3 * x - a) / 6) \
        + ct * x**2 * (3 * L - x) / 6  # noqa: E731  (cantilever superposition)
    slope_L = -cp * a**2 / 2 + ct * L**2 / 2
    wrist = np.array([0.01, 0.02])
    port = wrist + a * t + y(a) * n
    R, M = Fp - Ft, a * Fp - L * Ft  # force and moment balance of the shaft
    wrench = [*(R * n), M]
    est = flexjac.estimate_from_wrench([*wrist, th], wrench, port, L, EI, model="clamped")
    assert est.valid
    np.testing.assert_allclose([est.port_arc_length, est.port_force, est.tip_force_over_ei * EI,
                                est.clamp_moment], [a, Fp, Ft, M], rtol=1e-12)
    chi = np.arctan(y(L) / L)
    np.testing.assert_allclose(est.tip_pose, [*(wrist + L * np.array([np.cos(th + chi), np.sin(th + chi)])),
                                              th + np.arctan(slope_L)], atol=1e-12)
    # the same wrench read as a pinned wrist is flagged: its moment is far beyond the noise
    pinned = flexjac.estimate_from_wrench([*wrist, th], wrench, port, L, EI)
    assert not pinned.valid and "mz_w" in pinned.reason and "clamped" in pinned.reason
    assert np.isnan(pinned.jacobian).all()


def test_bad_input_is_refused_or_flagged_with_its_reason():
    """Bad input: a wrench without a port calibration (an error naming port_position), a
    wrist farther from the port than L (flagged), ei <= 0, malformed wrenches; the Jacobian
    and controller refuse flagged rows (FlexionError), never a silent number."""
    cfg, wrench = _session(np.array([0.5]))
    wp, pp, L = cfg.wrist_pose[0], cfg.port_position[0], cfg.length
    with pytest.raises(ValueError, match="port_position is required"):
        flexjac.estimate_from_wrench(wp, wrench[0], None, L, EI)
    with pytest.raises(ValueError, match="ei must be"):
        flexjac.estimate_from_wrench(wp, wrench[0], pp, L, 0.0)
    with pytest.raises(ValueError, match="wrist_wrench"):
        flexjac.estimate_from_wrench(wp, [1.0, np.nan, 0.0], pp, L, EI)
    with pytest.raises(ValueError, match="model must be"):
        flexjac.estimate_from_wrench(wp, wrench[0], pp, L, EI, model="glued")
    far = flexjac.estimate_from_wrench(wp, wrench[0], wp[:2] + [0.5, 0.0], L, EI)
    assert not far.valid and "|p_p - p_w| >= L" in far.reason
    with pytest.raises(flexjac.FlexionError, match="p_p - p_w"):
        W.flexion_jacobian_from_wrench(wp, wrench[0], wp[:2] + [0.5, 0.0], L, EI)
    bad_moment = wrench[0] + [0, 0, 0.01]
    with pytest.raises(flexjac.FlexionError, match="mz_w"):
        flexjac.controller_step(wp, None, cfg.tip_pose[0, :2], L, wrist_wrench=bad_moment,
                                port_position=pp, ei=EI)
    with pytest.raises(ValueError, match="needs ei"):
        flexjac.controller_step(wp, None, cfg.tip_pose[0, :2], L, wrist_wrench=wrench[0],
                                port_position=pp)
    # within the noise the moment is only a check
    ok = flexjac.estimate_from_wrench(wp, wrench[0] + [0, 0, 1e-4], pp, L, EI)
    assert ok.valid


def test_controller_step_accepts_the_wrench_as_its_measurement():
    """Eq. (4) from the wrench equals eq. (4) from the tracked poses on noise-free data (same
    J, the predicted tip is the true one)."""
    cfg, wrench = _session(np.array([0.4, 0.7]))
    target = cfg.tip_pose[:, :2] + [2e-3, -1e-3]
    from_poses = flexjac.controller_step(cfg.wrist_pose, cfg.tip_pose, target, cfg.length)
    from_wrench = flexjac.controller_step(cfg.wrist_pose, None, target, cfg.length,
                                          wrist_wrench=wrench, port_position=cfg.port_position,
                                          ei=EI)
    np.testing.assert_allclose(from_wrench, from_poses, rtol=1e-9, atol=1e-15)


def test_the_derivation_states_what_the_wrench_determines():
    """The manifest lists the identifiability facts derive/wrench/wrench.py proved: the poses do not
    determine EI, poses + wrench do; a wrench without a port does not determine the model;
    wrench + port stay determined for a straight shaft; a clamped wrist needs the wrench."""
    facts = json.loads((ROOT / "generated" / "wrench" / "manifest.json").read_text())["facts"]
    text = "\n".join(facts)
    assert "the endpoint poses, EI unknown: 6 equations, 6 unknowns, rank 5: NOT determined" in text
    assert "poses + wrench, EI unknown: 9 equations, 7 unknowns, rank 7: determined" in text
    assert "wrist pose + wrench without the port" in text and "rank 5 (straight shaft: rank 5): NOT" in text
    assert ("wrist pose + wrench + calibrated port: 8 equations, 6 unknowns, rank 6 "
            "(straight shaft: rank 6)") in text
    assert "clamped wrist, the endpoint poses: 6 equations, 6 unknowns, rank 5: NOT determined" in text


def test_casadi_function_of_the_wrench_inversion_is_differentiable():
    """The named CasADi function (generated/wrench/casadi/api.py) gives the runtime's numbers,
    and CasADi's derivative of its tip with respect to the wrist force matches differences."""
    ca = pytest.importorskip("casadi")
    cfg, wrench = _session(np.array([0.6]))
    f = W.casadi_function("pinned_inversion")
    out = f(wrist_pose=cfg.wrist_pose[0], wrist_wrench=wrench[0], port_position=cfg.port_position[0],
            length=cfg.length, ei=EI)
    np.testing.assert_allclose(np.asarray(out["J"]), true_flexion_jacobian(cfg)[0], atol=1e-10)
    w = ca.SX.sym("w", 3)
    tip = f(wrist_pose=cfg.wrist_pose[0], wrist_wrench=w, port_position=cfg.port_position[0],
            length=cfg.length, ei=EI)["tip_position"]
    d = ca.Function("d", [w], [ca.jacobian(tip, w)])(wrench[0])
    h = 1e-6
    fd = [(np.asarray(f(wrist_pose=cfg.wrist_pose[0], wrist_wrench=wrench[0] + h * e,
                        port_position=cfg.port_position[0], length=cfg.length, ei=EI)["tip_position"])
           - np.asarray(f(wrist_pose=cfg.wrist_pose[0], wrist_wrench=wrench[0] - h * e,
                          port_position=cfg.port_position[0], length=cfg.length, ei=EI)["tip_position"]))
          / (2 * h) for e in np.eye(3)]
    np.testing.assert_allclose(np.asarray(d), np.hstack(fd), atol=1e-8)
    with pytest.raises(KeyError, match="known"):
        W.casadi_function("nope")
