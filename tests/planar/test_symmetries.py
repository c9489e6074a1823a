"""The symmetries of the planar model, as properties over random valid configurations.

1. An angle and the same angle plus a turn name one orientation: theta_w or theta_t + 2 pi k
   gives the same answers (within the rounding of the added turn).  (The planar analogue of the
   3-D q / -q: the planar model has no sensor roll to ignore.)
2. A rigid motion of the plane (rotation by phi about the origin, then a translation t) moves
   every answer with it, world frame: points R p + t, angles + phi, J and the lever (2x2 maps of
   a wrist velocity) R J R^T, the controller's step (a wrist displacement) R dx; a, F_p/EI,
   y_m(a), the slope difference, the path code and motion_error's worst-case ratio stay.
3. One input, four spellings: a single pose and row 0 of the batch of one, a list and its
   array, float32 and its float64 upcast: the same bits.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import flexjac
from tests.support import strategies as S

SETTINGS = settings(max_examples=30, deadline=None)


def _close(a, b, rtol, what=""):
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(np.abs(b).max(initial=0.0), 1.0)
    assert np.abs(a - b).max(initial=0.0) <= rtol * scale, f"{what}: {a} vs {b}"


def _rot(phi):
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s], [s, c]])


def _wrap(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


def _move(pose, phi, t):
    return np.r_[_rot(phi) @ pose[:2] + t, pose[2] + phi]


def _estimate_fields(e):
    return {n: np.asarray(getattr(e, n)) for n in ("port_arc_length", "port_force_over_ei",
                                                   "port_deflection", "port_position",
                                                   "chord_angle", "slope_difference")}


@SETTINGS
@given(c=S.configurations_planar(), kw=st.integers(-2, 2), kt=st.integers(-2, 2))
def test_a_turn_added_to_either_angle_changes_nothing(c, kw, kt):
    """theta_w + 2 pi kw, theta_t + 2 pi kt: the same J, path code and estimate (chord angle
    modulo a turn), to the rounding of the added turn (1e-12 relative)."""
    w2, t2 = c.wrist_pose.copy(), c.tip_pose.copy()
    w2[2] += 2 * np.pi * kw
    t2[2] += 2 * np.pi * kt
    L = c.length
    _close(flexjac.flexion_jacobian(w2, t2, L), flexjac.flexion_jacobian(c.wrist_pose, c.tip_pose, L),
           1e-10, "J")
    a, b = _estimate_fields(flexjac.estimate(w2, t2, L)), _estimate_fields(
        flexjac.estimate(c.wrist_pose, c.tip_pose, L))
    a["chord_angle"], b["chord_angle"] = _wrap(a["chord_angle"]), _wrap(b["chord_angle"])
    for name in a:
        _close(a[name], b[name], 1e-9, name)
    _, info = flexjac.flexion_jacobian(w2, t2, L, return_info=True)
    assert int(info.path_code) == 0


@SETTINGS
@given(c=S.configurations_planar(), phi=S.angles(), t=st.tuples(st.floats(-0.3, 0.3),
                                                                 st.floats(-0.3, 0.3)).map(np.array))
def test_forward_and_the_jacobians_move_with_a_rigid_motion(c, phi, t):
    """forward of the moved wrist and port: the moved tip pose, wrist angle + phi, the same a
    and force; J of the moved poses R J R^T; the estimate's port R p + t, chord angle + phi, the
    rest unchanged; lever_jacobian and fixed_port_jacobian R J R^T; motion_error unchanged."""
    R, L, f = _rot(phi), c.length, c.force
    wrist2, port2 = R @ c.wrist_pose[:2] + t, R @ c.port + t
    a = flexjac.forward(c.wrist_pose[:2], c.port, L, port_force_over_ei=f)
    b = flexjac.forward(wrist2, port2, L, port_force_over_ei=f)
    want = _move(np.asarray(a.tip_pose), phi, t)
    _close(b.tip_pose[:2], want[:2], 1e-9, "tip position")
    _close(_wrap(b.tip_pose[2] - want[2]), 0.0, 1e-9, "tip angle")
    _close(_wrap(b.wrist_angle - a.wrist_angle - phi), 0.0, 1e-9, "wrist angle")
    _close(b.port_arc_length, a.port_arc_length, 1e-9, "a")
    w2, t2 = _move(c.wrist_pose, phi, t), _move(c.tip_pose, phi, t)
    J, J2 = flexjac.flexion_jacobian(c.wrist_pose, c.tip_pose, L), flexjac.flexion_jacobian(w2, t2, L)
    _close(J2, R @ J @ R.T, 1e-8, "J")
    ea, eb = _estimate_fields(flexjac.estimate(c.wrist_pose, c.tip_pose, L)), \
        _estimate_fields(flexjac.estimate(w2, t2, L))
    for name in ea:
        if name == "port_position":
            _close(eb[name], R @ ea[name] + t, 1e-9, name)
        elif name == "chord_angle":
            _close(_wrap(eb[name] - ea[name] - phi), 0.0, 1e-9, name)
        else:
            _close(eb[name], ea[name], 1e-8, name)
    lever = flexjac.lever_jacobian(c.wrist_pose[:2], c.port, L)
    _close(flexjac.lever_jacobian(wrist2, port2, L), R @ lever @ R.T, 1e-12, "lever")
    fixed = flexjac.fixed_port_jacobian(c.wrist_pose[:2], c.port, c.arc, L, port_force_over_ei=f)
    _close(flexjac.fixed_port_jacobian(wrist2, port2, c.arc, L, port_force_over_ei=f),
           R @ fixed @ R.T, 1e-9, "fixed_port_jacobian")
    _close(flexjac.motion_error(R @ J @ R.T, R @ lever @ R.T), flexjac.motion_error(J, lever),
           1e-9, "motion_error")


@SETTINGS
@given(c=S.configurations_planar(), phi=S.angles(), t=st.tuples(st.floats(-0.3, 0.3),
                                                                 st.floats(-0.3, 0.3)).map(np.array))
def test_the_controller_step_and_the_straight_lever_move_with_a_rigid_motion(c, phi, t):
    """controller_step of the moved poses and target: R dx.  A straight shaft's J about the
    moved port hint (the lever, path code 1): R J R^T."""
    R, L = _rot(phi), c.length
    w2, t2 = _move(c.wrist_pose, phi, t), _move(c.tip_pose, phi, t)
    target = c.tip_pose[:2] + np.array([0.002, -0.003])
    a = flexjac.controller_step(c.wrist_pose, c.tip_pose, target, L)
    b = flexjac.controller_step(w2, t2, R @ target + t, L)
    _close(b, R @ a, 1e-8, "step")
    fw = flexjac.forward(c.wrist_pose[:2], c.port, L, port_force_over_ei=0.0)
    ws, ts = np.r_[c.wrist_pose[:2], fw.wrist_angle], np.asarray(fw.tip_pose)
    Ja, ia = flexjac.flexion_jacobian(ws, ts, L, port_hint=c.port, return_info=True)
    Jb, ib = flexjac.flexion_jacobian(_move(ws, phi, t), _move(ts, phi, t), L,
                                      port_hint=R @ c.port + t, return_info=True)
    assert int(ia.path_code) == int(ib.path_code) == 1
    _close(Jb, R @ Ja @ R.T, 1e-9, "lever about the hint")


def _arrays(result):
    if hasattr(result, "__dataclass_fields__"):
        out = []
        for n in result.__dataclass_fields__:
            if n.startswith("make_") or n.startswith("_") or n == "paths":
                continue
            out.append(np.asarray(getattr(result, n)))
        if hasattr(result, "estimate") and not callable(result.estimate):
            out += _arrays(result.estimate)
        if hasattr(result, "path_code"):
            out.append(np.asarray(result.path_code))
        return out
    if isinstance(result, tuple):
        return [x for r in result for x in _arrays(r)]
    return [np.asarray(result)]


def _agree(a, b, what, row0=False):
    pa, pb = _arrays(a), _arrays(b)
    assert len(pa) == len(pb), what
    for x, y in zip(pa, pb):
        y = y[0] if row0 else y
        nan = x.dtype.kind == "f"  # a reason string (ForwardResult.reason) is compared as is
        assert x.shape == y.shape and np.array_equal(x, y, equal_nan=nan), f"{what}: {x} vs {y}"


@SETTINGS
@given(c=S.configurations_planar())
def test_a_pose_a_batch_of_one_a_list_and_float32_agree_bit_for_bit(c):
    """flexion_jacobian (plain and return_info), estimate, controller_step on the poses;
    forward, lever_jacobian, fixed_port_jacobian on the positions: one configuration and row 0
    of its batch of one, a list and its array, float32 and its float64 upcast: the same bits."""
    L, f, target = c.length, c.force, c.tip_pose[:2] + 0.002
    pose_calls = {
        "flexion_jacobian": lambda w, t: flexjac.flexion_jacobian(w, t, L),
        "flexion_jacobian info": lambda w, t: flexjac.flexion_jacobian(w, t, L, return_info=True),
        "estimate": lambda w, t: flexjac.estimate(w, t, L),
        # the planar controller takes a target row per pose row (no broadcast of one target)
        "controller_step": lambda w, t: flexjac.controller_step(
            w, t, target if np.ndim(w) == 1 else [list(target)] * len(w), L),
    }
    port_calls = {
        "forward": lambda w, p: flexjac.forward(w, p, L, port_force_over_ei=f),
        "lever_jacobian": lambda w, p: flexjac.lever_jacobian(w, p, L),
        "fixed_port_jacobian": lambda w, p: flexjac.fixed_port_jacobian(w, p, c.arc, L,
                                                                        port_force_over_ei=f),
    }
    for calls, (x, y) in ((pose_calls, (c.wrist_pose, c.tip_pose)),
                          (port_calls, (c.wrist_pose[:2], c.port))):
        x32, y32 = x.astype(np.float32), y.astype(np.float32)
        for name, fn in calls.items():
            _agree(fn(x, y), fn(x[None], y[None]), f"{name}: one vs batch of one", row0=True)
            _agree(fn(list(x), list(y)), fn(x, y), f"{name}: list")
            _agree(fn(x[None].tolist(), y[None].tolist()), fn(x[None], y[None]), f"{name}: list batch")
            _agree(fn(x32, y32), fn(x32.astype(np.float64), y32.astype(np.float64)), f"{name}: float32")
