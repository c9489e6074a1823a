"""The symmetries the 3-D model states, as properties over random valid configurations.

1. q and -q are one rotation (docs/model-3d.md, "Twist modulo the double cover": each sensor
   picks its own quaternion sign): every public 3-D function that reads a quaternion gives the
   same answer, bit for bit, when any of them is negated, and so does a dataset recorded with
   the other sign.  The controller's orientation error is the rotation vector of the shortest
   arc (norm <= pi) whatever the signs, so its step does not turn the other way.
2. A rigid motion x -> R x + t of the whole configuration (wrist, tip, port, load, target, the
   sign hint turned with it) moves every answer with it, world frame: positions R p + t,
   directions R v, J and W (world 3x3 maps of a wrist velocity) R J R^T, the controller's step
   (a wrist displacement) R dtheta; lengths, forces, eigenvalues, slopes and path codes stay.
3. The roll the model ignores (section 2: the wrist roll is free, the tip frame is the wrist
   frame transported): turning both sensor frames about their own z axes (the shaft tangent) by
   one angle changes nothing; turning the tip's alone by any psi (a mounting roll: no gate
   refuses it, docs/noise.md) changes only the measured twist, by psi; forward_3d's wrist_roll
   turns both frames so.
4. One input, four spellings: a single pose and the batch of one, a list and its array, float32
   and its float64 upcast give the same bits.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import flexjac
from flexjac._runtime import quaternion as Q
from tests.support import strategies as S

SETTINGS = settings(max_examples=30, deadline=None)
FIELDS_MOVED = {"port_position": "point", "plane_normal": "dir", "chord_direction": "dir",
                "in_plane_normal": "dir"}  # the rest of Estimate3D is invariant


def _same(a, b, what=""):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape and a.dtype == b.dtype, what
    assert np.array_equal(a, b, equal_nan=True), f"{what}: not bit for bit: {a} vs {b}"


def _close(a, b, rtol=1e-9, what=""):
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(np.abs(b).max(initial=0.0), 1e-300)
    assert np.abs(a - b).max(initial=0.0) <= rtol * max(scale, 1.0), f"{what}: {a} vs {b}"


def _hint(c: S.Config3D) -> np.ndarray:
    """The bending plane's normal, a sign hint never along the shaft."""
    return S._unit(np.cross(c.port - c.wrist, c.load))


def _same_rotation(q1, q2, tol=1e-9, what=""):
    assert abs(abs(float(np.dot(q1, q2))) - 1.0) <= tol, f"{what}: {q1} and {q2} differ"


# --- 1. q and -q ---------------------------------------------------------------------------
flips = st.sampled_from([(True, False), (False, True), (True, True)])


def _flipped(c, fw, ft):
    return (S.flip(c.wrist_pose) if fw else c.wrist_pose), (S.flip(c.tip_pose) if ft else c.tip_pose)


@SETTINGS
@given(c=S.configurations_3d(), f=flips)
def test_jacobians_and_estimate_do_not_see_the_quaternion_signs(c, f):
    """J (both readings), W (every reading), return_info and estimate_3d: the same bits with
    either sensor's quaternion negated."""
    w2, t2 = _flipped(c, *f)
    L = c.length
    for kw in ({}, {"held": "tip"}, {"port_hint": c.port}, {"sign_hint": _hint(c)}):
        _same(flexjac.flexion_jacobian_3d(w2, t2, L, **kw),
              flexjac.flexion_jacobian_3d(c.wrist_pose, c.tip_pose, L, **kw), f"J {kw}")
    for kw in ({}, {"reading": "registration"}, {"held": "tip"}):
        _same(flexjac.orientation_jacobian(w2, t2, L, **kw),
              flexjac.orientation_jacobian(c.wrist_pose, c.tip_pose, L, **kw), f"W {kw}")
    ea, eb = flexjac.estimate_3d(w2, t2, L), flexjac.estimate_3d(c.wrist_pose, c.tip_pose, L)
    _, ia = flexjac.flexion_jacobian_3d(w2[None], t2[None], L, return_info=True)
    _, ib = flexjac.flexion_jacobian_3d(c.wrist_pose[None], c.tip_pose[None], L, return_info=True)
    for name in ea.__dataclass_fields__:
        _same(getattr(ea, name), getattr(eb, name), name)
        _same(getattr(ia.estimate, name), getattr(ib.estimate, name), f"info.estimate.{name}")
    assert int(ea.path_code) == 0


quaternions = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 4).filter(
    lambda q: np.linalg.norm(q) > 0.1 and q[3] != 0).map(lambda q: np.array(q) / np.linalg.norm(q))


@settings(max_examples=60, deadline=None)
@given(q=quaternions)
def test_the_rotation_vector_of_q_and_minus_q_is_the_shortest_arc(q):
    """to_rotvec(q) == to_rotvec(-q), bit for bit, its norm <= pi, and it is scipy's rotation
    vector of that rotation (w = 0 exactly, a half turn, has two equally short answers)."""
    a, b = Q.to_rotvec(q[None])[0], Q.to_rotvec(-q[None])[0]
    _same(a, b, "rotvec")
    assert np.linalg.norm(a) <= np.pi * (1 + 1e-15)
    _close(a, Rotation.from_quat(q).as_rotvec(), 1e-9, "scipy's rotvec")


@SETTINGS
@given(c=S.configurations_3d(), f=flips, flip_target=st.booleans(), turn=S.vectors(-0.3, 0.3))
def test_the_controller_step_does_not_turn_the_other_way_when_signs_flip(c, f, flip_target, turn):
    """controller_step_3d with the tracker's quaternion signs flipped (wrist, tip, target) commands
    the same step, with and without orientation rows: the orientation error is the short way
    round (a long-way rotation vector of -q would turn the tip the wrong way)."""
    w2, t2 = _flipped(c, *f)
    target = c.tip_pose[:3] + np.array([0.002, -0.001, 0.003])
    q_d = (Rotation.from_rotvec(turn) * Rotation.from_quat(c.tip_pose[3:])).as_quat()
    q_d2 = -q_d if flip_target else q_d
    base = flexjac.controller_step_3d(c.wrist_pose, c.tip_pose, target, c.length)
    _same(flexjac.controller_step_3d(w2, t2, target, c.length), base, "position rows")
    for reading in ("exact", "registration"):
        base = flexjac.controller_step_3d(c.wrist_pose, c.tip_pose, target, c.length,
                                          target_orientation=q_d, orientation_reading=reading)
        got = flexjac.controller_step_3d(w2, t2, target, c.length, target_orientation=q_d2,
                                         orientation_reading=reading)
        _close(got, base, 1e-12, f"with orientation rows ({reading})")


def test_a_dataset_recorded_with_the_other_quaternion_signs_gives_the_same_answers(tmp_path):
    """load_dataset_3d returns the quaternions as recorded; a file whose quaternion columns are
    all negated gives the same J and estimate row by row (and the same verdict: loads)."""
    import csv
    import shutil

    from flexjac.cli.command import main
    from flexjac.dataset.threed import QUATERNION_COLUMNS, load_dataset_3d

    assert main(["simulate-dataset", "--3d", "--effect", "none", "--samples", "12", "--seed",
                 "3", "--out", str(tmp_path / "a"), "--quiet"]) == 0
    src = tmp_path / "a" / "session.csv"
    (tmp_path / "b").mkdir()
    dst = tmp_path / "b" / "session.csv"
    shutil.copy(src.with_suffix(".json"), dst.with_suffix(".json"))
    with open(src, newline="") as fh:
        rows = list(csv.DictReader(fh))
    cols = [c for group in QUATERNION_COLUMNS.values() for c in group]
    with open(dst, "w", newline="") as fh:
        out = csv.DictWriter(fh, fieldnames=list(rows[0]))
        out.writeheader()
        for row in rows:
            out.writerow({k: (repr(-float(v)) if k in cols else v) for k, v in row.items()})
    a, b = load_dataset_3d(src), load_dataset_3d(dst)
    _same(b.wrist_pose[:, 3:], -a.wrist_pose[:, 3:], "as recorded")
    ja, ia = flexjac.flexion_jacobian_3d(a.wrist_pose, a.tip_pose, a.length_m, return_info=True)
    jb, ib = flexjac.flexion_jacobian_3d(b.wrist_pose, b.tip_pose, b.length_m, return_info=True)
    _same(jb, ja, "J")
    for name in ia.estimate.__dataclass_fields__:
        _same(getattr(ib.estimate, name), getattr(ia.estimate, name), name)


# --- 2. rigid motions ----------------------------------------------------------------------
def _moved(c: S.Config3D, R: Rotation, t: np.ndarray) -> S.Config3D:
    return S.forward3d_config(R.apply(c.wrist) + t, R.apply(c.port) + t, R.apply(c.load),
                              c.force, c.length, c.roll)


@SETTINGS
@given(c=S.configurations_3d(), R=S.rotations(), t=S.vectors(-0.3, 0.3))
def test_forward_3d_moves_with_a_rigid_motion(c, R, t):
    """forward_3d of the moved inputs: the wrist and tip poses are the moved poses (R p + t, frame
    R R_s), a, the port and both forces move as they should (a, forces unchanged)."""
    m = _moved(c, R, t)
    a = flexjac.forward_3d(c.wrist, c.port, c.load, c.force, c.length, wrist_roll=c.roll)
    b = flexjac.forward_3d(m.wrist, m.port, m.load, c.force, c.length, wrist_roll=c.roll)
    for name in ("wrist_pose", "tip_pose"):
        want, got = S.move_pose(R, t, getattr(a, name)), getattr(b, name)
        _close(got[:3], want[:3], 1e-9, name)
        _same_rotation(got[3:], want[3:], 1e-9, name)
    _close(b.port_position, R.apply(a.port_position) + t, 1e-12, "port")
    for name in ("port_arc_length", "port_force_over_ei", "tip_force_over_ei"):
        _close(getattr(b, name), getattr(a, name), 1e-9, name)


@SETTINGS
@given(c=S.configurations_3d(), R=S.rotations(), t=S.vectors(-0.3, 0.3))
def test_jacobians_and_estimate_move_with_a_rigid_motion(c, R, t):
    """From the moved poses (sign hint turned with them): J' = R J R^T, W' = R W R^T (each reading
    and held force), the lever about the moved hint likewise; the estimate's port R p + t, its
    directions R v, every other field unchanged."""
    m, M = _moved(c, R, t), R.as_matrix()
    h, h2 = _hint(c), R.apply(_hint(c))
    args, args2 = (c.wrist_pose, c.tip_pose, c.length), (m.wrist_pose, m.tip_pose, c.length)
    for kw in ({}, {"held": "tip"}):
        _close(flexjac.flexion_jacobian_3d(*args2, **kw),
               M @ flexjac.flexion_jacobian_3d(*args, **kw) @ M.T, 1e-8, f"J {kw}")
    for kw in ({}, {"reading": "registration"}, {"held": "tip"}):
        _close(flexjac.orientation_jacobian(*args2, **kw),
               M @ flexjac.orientation_jacobian(*args, **kw) @ M.T, 1e-8, f"W {kw}")
    ea, eb = flexjac.estimate_3d(*args, sign_hint=h), flexjac.estimate_3d(*args2, sign_hint=h2)
    for name in ea.__dataclass_fields__:
        va, vb = np.asarray(getattr(ea, name)), np.asarray(getattr(eb, name))
        kind = FIELDS_MOVED.get(name)
        want = (R.apply(va) + t if kind == "point" else R.apply(va) if kind == "dir" else va)
        if name in ("path_code", "valid"):
            _same(vb, va, name)
        elif name == "twist":
            _close(vb, want, 1e-9 / 1e3, name)  # ~1e-16 rad: compare absolutely
        else:
            _close(vb, want, 1e-8, name)


@SETTINGS
@given(c=S.configurations_3d(straight=True), R=S.rotations(), t=S.vectors(-0.3, 0.3))
def test_the_lever_moves_with_a_rigid_motion(c, R, t):
    """Straight shaft: J about the moved port hint is R J R^T (path code 1), and
    lever_jacobian_3d's J and W likewise."""
    m, M = _moved(c, R, t), R.as_matrix()
    J1, i1 = flexjac.flexion_jacobian_3d(c.wrist_pose, c.tip_pose, c.length, port_hint=c.port,
                                         return_info=True)
    J2, i2 = flexjac.flexion_jacobian_3d(m.wrist_pose, m.tip_pose, c.length, port_hint=m.port,
                                         return_info=True)
    assert int(i1.path_code) == int(i2.path_code) == 1
    _close(J2, M @ J1 @ M.T, 1e-9, "J about the hint")
    Ja, Wa = flexjac.lever_jacobian_3d(c.wrist, c.port, c.length, orientation=True)
    Jb, Wb = flexjac.lever_jacobian_3d(m.wrist, m.port, c.length, orientation=True)
    _close(Jb, M @ Ja @ M.T, 1e-12, "lever J")
    _close(Wb, M @ Wa @ M.T, 1e-12, "lever W")


@SETTINGS
@given(c=S.configurations_3d(), R=S.rotations(), t=S.vectors(-0.3, 0.3), turn=S.vectors(-0.2, 0.2))
def test_the_controller_step_moves_with_a_rigid_motion(c, R, t, turn):
    """controller_step_3d of the moved poses, target (R p + t) and target frame (R q_d): the
    step is R dtheta (a Cartesian wrist: the world displacement), with and without orientation."""
    m = _moved(c, R, t)
    target = c.tip_pose[:3] + np.array([0.003, 0.001, -0.002])
    q_d = Rotation.from_rotvec(turn) * Rotation.from_quat(c.tip_pose[3:])
    a = flexjac.controller_step_3d(c.wrist_pose, c.tip_pose, target, c.length)
    b = flexjac.controller_step_3d(m.wrist_pose, m.tip_pose, R.apply(target) + t, c.length)
    _close(b, R.apply(a), 1e-7, "position rows")
    a = flexjac.controller_step_3d(c.wrist_pose, c.tip_pose, target, c.length,
                                   target_orientation=q_d.as_quat())
    b = flexjac.controller_step_3d(m.wrist_pose, m.tip_pose, R.apply(target) + t, c.length,
                                   target_orientation=(R * q_d).as_quat())
    _close(b, R.apply(a), 1e-7, "with orientation rows")


# --- 3. the roll the model ignores --------------------------------------------------------
@SETTINGS
@given(c=S.configurations_3d(), psi=S.angles())
def test_one_roll_of_both_sensors_about_the_shaft_changes_nothing(c, psi):
    """Both sensor frames turned by psi about their z axes (the shaft tangent): J, W and every
    estimate field as before (the twist too: the relative roll is unchanged)."""
    w2, t2 = S.roll_pose(c.wrist_pose, psi), S.roll_pose(c.tip_pose, psi)
    L = c.length
    _close(flexjac.flexion_jacobian_3d(w2, t2, L), flexjac.flexion_jacobian_3d(c.wrist_pose, c.tip_pose, L),
           1e-9, "J")
    _close(flexjac.orientation_jacobian(w2, t2, L),
           flexjac.orientation_jacobian(c.wrist_pose, c.tip_pose, L), 1e-9, "W")
    # the plane's normal as the hint: the default (+z, +x along the shaft) can lie in the
    # bending plane, and the signs of b and F_p/EI are then rounding's
    h = _hint(c)
    ea, eb = (flexjac.estimate_3d(w2, t2, L, sign_hint=h),
              flexjac.estimate_3d(c.wrist_pose, c.tip_pose, L, sign_hint=h))
    for name in ea.__dataclass_fields__:
        _close(getattr(ea, name), getattr(eb, name), 1e-9, name)


@SETTINGS
@given(c=S.configurations_3d(), psi=st.floats(-3.0, 3.0), which=st.sampled_from(["tip", "wrist"]))
def test_a_relative_roll_changes_only_the_twist(c, psi, which):
    """One sensor turned by psi (up to 3 rad: a mounting roll; the twist gate is retired) about
    its own z axis: J, W and
    the estimate are unchanged (the model reads only the tangents), the row stays valid, and the
    twist changes by psi (+psi for the tip, -psi for the wrist)."""
    w2 = S.roll_pose(c.wrist_pose, psi) if which == "wrist" else c.wrist_pose
    t2 = S.roll_pose(c.tip_pose, psi) if which == "tip" else c.tip_pose
    L = c.length
    _close(flexjac.flexion_jacobian_3d(w2, t2, L), flexjac.flexion_jacobian_3d(c.wrist_pose, c.tip_pose, L),
           1e-9, "J")
    for reading in ("exact", "registration"):
        _close(flexjac.orientation_jacobian(w2, t2, L, reading=reading),
               flexjac.orientation_jacobian(c.wrist_pose, c.tip_pose, L, reading=reading), 1e-9, "W")
    h = _hint(c)  # as above
    ea, eb = (flexjac.estimate_3d(w2, t2, L, sign_hint=h),
              flexjac.estimate_3d(c.wrist_pose, c.tip_pose, L, sign_hint=h))
    for name in ea.__dataclass_fields__:
        if name != "twist":
            _close(getattr(ea, name), getattr(eb, name), 1e-9, name)
    sign = 1.0 if which == "tip" else -1.0
    assert abs(float(ea.twist) - float(eb.twist) - sign * psi) <= 1e-9
    assert int(ea.path_code) == 0


@SETTINGS
@given(c=S.configurations_3d(), rho=S.angles())
def test_the_wrist_roll_of_forward_3d_turns_both_frames_about_the_shaft(c, rho):
    """forward_3d(..., wrist_roll=rho): the wrist and tip frames of roll 0 turned by rho about
    their own z axes (parallel transport carries the roll to the tip); positions unchanged."""
    a = flexjac.forward_3d(c.wrist, c.port, c.load, c.force, c.length, wrist_roll=0.0)
    b = flexjac.forward_3d(c.wrist, c.port, c.load, c.force, c.length, wrist_roll=rho)
    for name in ("wrist_pose", "tip_pose"):
        want, got = S.roll_pose(getattr(a, name), rho), getattr(b, name)
        _close(got[:3], want[:3], 1e-12, name)
        _same_rotation(got[3:], want[3:], 1e-12, name)


# --- 4. one input, four spellings ---------------------------------------------------------
def _calls(c: S.Config3D):
    """Every public 3-D function as f(wrist-ish, tip-ish): the pose functions on the poses, the
    port-given ones on the positions."""
    L, target = c.length, c.tip_pose[:3] + 0.002
    return {
        "flexion_jacobian_3d": lambda w, t: flexjac.flexion_jacobian_3d(w, t, L),
        "flexion_jacobian_3d info": lambda w, t: flexjac.flexion_jacobian_3d(w, t, L, return_info=True),
        "orientation_jacobian": lambda w, t: flexjac.orientation_jacobian(w, t, L),
        "estimate_3d": lambda w, t: flexjac.estimate_3d(w, t, L),
        "controller_step_3d": lambda w, t: flexjac.controller_step_3d(w, t, target, L),
    }


def _port_calls(c: S.Config3D):
    L = c.length
    return {
        "forward_3d": lambda w, p: flexjac.forward_3d(w, p, c.load, c.force, L, wrist_roll=c.roll),
        "lever_jacobian_3d": lambda w, p: flexjac.lever_jacobian_3d(w, p, L, orientation=True),
    }


def _parts(result):
    """The arrays of a result, in a fixed order (tuples, dataclasses, info's estimate)."""
    if isinstance(result, tuple):
        return [x for r in result for x in _parts(r)]
    if hasattr(result, "__dataclass_fields__"):
        est = getattr(result, "estimate", None)
        names = [n for n in result.__dataclass_fields__ if n != "make_estimate"]
        return [np.asarray(getattr(result, n)) for n in names] + ([] if est is None else _parts(est))
    return [np.asarray(result)]


def _agree(a, b, what, row0=False):
    pa, pb = _parts(a), _parts(b)
    assert len(pa) == len(pb), what
    for x, y in zip(pa, pb):
        y = y[0] if row0 else y
        assert x.shape == y.shape and np.array_equal(x, y, equal_nan=True), f"{what}: {x} vs {y}"


@SETTINGS
@given(c=S.configurations_3d())
def test_a_pose_a_batch_of_one_a_list_and_float32_agree_bit_for_bit(c):
    """For each 3-D function: one pose and row 0 of the batch of one, a list and its array, a
    float32 array and its float64 upcast: the same bits."""
    w, t = c.wrist_pose, c.tip_pose
    w32, t32 = w.astype(np.float32), t.astype(np.float32)
    # a float32 quaternion is unit within 1e-6 (|q| - 1 ~ 1e-7 after rounding): accepted
    for name, f in _calls(c).items():
        _agree(f(w, t), f(w[None], t[None]), f"{name}: pose vs batch of one", row0=True)
        _agree(f(list(w), list(t)), f(w, t), f"{name}: list")
        _agree(f(w[None].tolist(), t[None].tolist()), f(w[None], t[None]), f"{name}: list batch")
        _agree(f(w32, t32), f(w32.astype(np.float64), t32.astype(np.float64)), f"{name}: float32")
    for name, f in _port_calls(c).items():
        pw, pp = c.wrist, c.port
        _agree(f(pw, pp), f(pw[None], pp[None]), f"{name}: single vs batch of one", row0=True)
        _agree(f(list(pw), list(pp)), f(pw, pp), f"{name}: list")
        p32 = (pw.astype(np.float32), pp.astype(np.float32))
        _agree(f(*p32), f(*(x.astype(np.float64) for x in p32)), f"{name}: float32")


@pytest.mark.parametrize("fn", ["flexion_jacobian_3d", "estimate_3d", "orientation_jacobian"])
def test_the_sign_property_holds_for_a_whole_batch(fn):
    """A batch with every other row's quaternions negated: the same bits as the batch as given
    (the SIMD loop's lanes, not only the single call)."""
    from benchmarks.threed import configurations

    w, t, L = configurations(64, seed=4)
    w2, t2 = w.copy(), t.copy()
    w2[::2, 3:] *= -1
    t2[1::3, 3:] *= -1
    f = getattr(flexjac, fn)
    _agree(f(w2, t2, L), f(w, t, L), fn)


@pytest.mark.xfail(strict=True, reason="the generated plane fit (derive/threed/plane.py) "
                   "overflows for a straight shaft 1e-40 m off its axis: plane_definition inf, "
                   "code 9 instead of 4 (a straight shaft 1e-20 or 1e-100 m off is code 4)")
@pytest.mark.parametrize("eps", [1e-40, 3.5e-46])
def test_a_straight_shaft_a_hair_off_its_axis_is_straight(eps):
    """A straight shaft (F_p/EI = 0) whose port is eps m off the world z axis: the path code of
    the straight shaft (4; 1 with a port hint, the lever), as for eps = 0, 1e-20 or 1e-100."""
    fr = flexjac.forward_3d([0, 0, 0], [0, eps, 0.25], [0, 1, 0], 0.0, 0.5)
    assert int(flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, 0.5).path_code) == 4
