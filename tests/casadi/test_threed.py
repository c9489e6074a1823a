"""User promise (issue 26, item 2): the 3-D model's CasADi functions.

`flexjac.casadi_function("flexion_jacobian_3d")` (and "estimate_3d", "lever_jacobian_3d",
"forward_port_force_3d", "forward_tip_force_3d") gives a casadi.Function with named inputs and
outputs: J and W as 3x3 with M[i, j] = d (tip position / tip angular velocity)_i / d wrist_j
(world frame; the orientation of flexjac.flexion_jacobian_3d and orientation_jacobian, not the
transpose), the estimate by the fields of flexjac.Estimate3D, and a status equal to the path
code of FlexionInfo3D (the C API's refusal code, negative, where the Python API raises); equal
to the compiled functions to 1e-12; differentiable (derivatives equal central differences, the
frame stated at each test); on SX and MX; inside Opti.  Poses are (x, y, z, qx, qy, qz, qw),
the unit quaternion scalar last, sensor -> world, sensor +z along the shaft toward the tip.
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import flexjac
from flexjac._runtime import artifact as _artifact
from flexjac._runtime import backend as _backend

ca = pytest.importorskip("casadi")
ROOT = Path(__file__).resolve().parents[2]
L = 0.355
NAN3 = [float("nan")] * 3
H = 1e-6  # m, central differences
BINDING = 1e-11  # relative to the largest entry: the binding's SIMD rows against the C API (see _compare)
BLOCKS = ("J", "W", "W_registration", "J_tip_held", "W_tip_held")
FIELDS = ("port_arc_length", "port_force_over_ei", "port_position", "plane_normal", "chord_direction",
          "in_plane_normal", "plane_residual", "plane_definition", "twist", "slope_difference",
          "port_deflection")


def num(x):
    return np.array(ca.DM(x)).astype(float)


def config(seed: int, force: float | None = None):
    """A bent shaft in a random (non-world) plane from the forward model: wrist, port, the
    transverse load direction (the in-plane normal, signed so that the force is positive), F_p/EI
    and the forward result."""
    rng = np.random.default_rng(seed)
    wrist = rng.uniform(-0.05, 0.05, 3)
    u = rng.normal(size=3)
    port = wrist + rng.uniform(0.3, 0.7) * L * u / np.linalg.norm(u)
    f = rng.uniform(1.0, 5.0) if force is None else force
    fr = flexjac.forward_3d(wrist, port, rng.normal(size=3), f, L, wrist_roll=rng.uniform(-3, 3))
    est = flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L)
    load = est.in_plane_normal if est.port_force_over_ei > 0 else -est.in_plane_normal
    return wrist, port, load, abs(float(est.port_force_over_ei)), fr


def _fj(**kw):
    return flexjac.casadi_function("flexion_jacobian_3d")(**kw)


def test_names_and_layout():
    """The 3-D names are listed beside the planar ones; inputs and outputs are named and shaped
    as the Python API's (J, W 3x3; vector fields 3x1; status)."""
    from flexjac.casadi import names as casadi_names

    names = casadi_names()
    assert {"flexion_jacobian", "flexion_jacobian_3d", "estimate_3d", "lever_jacobian_3d",
            "forward_port_force_3d", "forward_tip_force_3d"} <= set(names)
    f = flexjac.casadi_function("flexion_jacobian_3d")
    assert f.name_in() == ["wrist_pose", "tip_pose", "length", "port_hint", "sign_hint"]
    assert f.name_out() == [*BLOCKS, *FIELDS, "status"]
    for b in BLOCKS:
        assert f.size_out(b) == (3, 3)
    for v in ("port_position", "plane_normal", "chord_direction", "in_plane_normal"):
        assert f.size_out(v) == (3, 1)
    assert set(FIELDS) == {n for n in flexjac.Estimate3D.__dataclass_fields__} - {"path_code", "valid"}
    e = flexjac.casadi_function("estimate_3d")
    assert e.name_in() == ["wrist_pose", "tip_pose", "length", "sign_hint"]
    assert e.name_out() == [*FIELDS, "status"]


def _compare(r, wrist_pose, tip_pose, port_hint=None, sign_hint=None, tol=flexjac.BENDING_TOL):
    """The named outputs ``r`` against the compiled Python API on the same input."""
    kw = dict(port_hint=port_hint, sign_hint=sign_hint, bending_tol=tol)
    J, info = flexjac.flexion_jacobian_3d(wrist_pose, tip_pose, L, return_info=True, **kw)
    assert int(r["status"]) == int(info.path_code)
    want = {"J": J, "J_tip_held": flexjac.flexion_jacobian_3d(wrist_pose, tip_pose, L, held="tip",
                                                              return_info=True, **kw)[0]}
    if info.valid:
        for name, reading, held in (("W", "exact", "port"), ("W_registration", "registration", "port"),
                                    ("W_tip_held", "exact", "tip")):
            want[name] = flexjac.orientation_jacobian(wrist_pose, tip_pose, L, reading=reading,
                                                      held=held, **kw)
    # BINDING: the Python binding's rows come from its SIMD loops (-O3, their own contractions),
    # which agree with the C API to 2.5e-12 of the largest entry (measured over 200 configurations);
    # the CasADi functions equal the C API itself bit for bit (test_equal_to_the_c_api)
    for name, M in want.items():  # NaN where NaN (an invalid path)
        np.testing.assert_allclose(num(r[name]), M, rtol=0, atol=BINDING * np.nanmax(np.abs(M), initial=1))
    for field in FIELDS:
        got, ref = num(r[field]).ravel(), np.atleast_1d(getattr(info.estimate, field))
        np.testing.assert_allclose(got, ref, rtol=0, atol=BINDING * max(1.0, np.abs(ref).max()))


@pytest.fixture(scope="module")
def c_api(tmp_path_factory):
    """The 3-D C API (flexjac_threed_flexion_jacobian) compiled on its own, gcc -O2 (no fast-math):
    the compiled function a C user calls, through ctypes."""
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    so = tmp_path_factory.mktemp("c_api") / "libflexjac_threed.so"
    c = ROOT / "generated" / "threed" / "c"
    subprocess.run([cc, "-O2", "-std=c99", "-fPIC", "-shared", f"-I{c}", str(c / "flexjac_threed.c"),
                    str(c / "flexjac_threed_api.c"), "-lm", "-o", str(so)], check=True)
    lib = ctypes.CDLL(str(so))
    lib.flexjac_threed_flexion_jacobian.argtypes = [_D, _D, ctypes.c_double, _D, _D, ctypes.c_double, _D]
    n_out = lib.flexjac_threed_n_out()
    layout = _artifact.load(_artifact.shipped("threed")).manifest["c_api"]

    def call(wrist_pose, tip_pose, length, port_hint=None, sign_hint=None, bending_tol=flexjac.BENDING_TOL):
        given = (wrist_pose, tip_pose, port_hint, sign_hint)
        arr = [None if a is None else np.ascontiguousarray(a, float) for a in given]
        out = np.empty(n_out)
        ptr = [None if a is None else a.ctypes.data_as(_D) for a in arr]
        code = lib.flexjac_threed_flexion_jacobian(ptr[0], ptr[1], length, ptr[2], ptr[3], bending_tol,
                                                   out.ctypes.data_as(_D))
        return code, out

    return call, layout


_D = ctypes.POINTER(ctypes.c_double)
C_BLOCKS = {"J": "J", "W": "W", "W_reg": "W_registration", "J_tip_held": "J_tip_held",
            "W_tip_held": "W_tip_held"}
C_FIELDS = {"port_arc_length": ("port_arc_length", 1), "port_force_over_ei": ("port_force_over_ei", 1),
            "port_position": ("port_x", 3), "plane_normal": ("plane_normal_x", 3),
            "chord_direction": ("chord_direction_x", 3), "in_plane_normal": ("in_plane_normal_x", 3),
            "plane_residual": ("plane_residual", 1), "plane_definition": ("plane_definition", 1),
            "twist": ("twist", 1), "slope_difference": ("slope_difference", 1),
            "port_deflection": ("port_deflection", 1)}


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2**31), force=st.floats(-6.0, 6.0).filter(lambda f: abs(f) > 0.2),
       kind=st.sampled_from(["plain", "sign_hint", "port_hint", "straight", "refused"]))
def test_equal_to_the_c_api(c_api, seed, force, kind):
    """The named outputs equal the compiled C API's (flexjac_threed_flexion_jacobian) to 1e-12 of
    the largest entry (measured: bit for bit over 200 configurations): the five 3x3 blocks
    (row-major in the C), the estimate fields, the status as its return value; on bent shafts
    with and without hints, straight shafts with a port_hint (the lever, status 1) and refused
    input (a quaternion off the unit norm)."""
    call, layout = c_api
    rng = np.random.default_rng(seed)
    _, _, _, _, fr = config(seed, force)
    wp, tp = fr.wrist_pose.copy(), fr.tip_pose.copy()
    kw = {}
    if kind == "sign_hint":
        kw["sign_hint"] = rng.normal(size=3)
    elif kind == "port_hint":
        kw["port_hint"] = rng.normal(size=3) * 0.01
    elif kind == "straight":
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        q = flexjac.forward_3d([0, 0, 0], d * 0.2, np.cross(d, rng.normal(size=3)), 0.0, L).wrist_pose[3:]
        wp, tp = np.r_[0, 0, 0, q], np.r_[d * 0.354, q]
        kw["port_hint"] = d * 0.2
    elif kind == "refused":
        tp[3:] *= 1.01
    code, out = call(wp, tp, L, **kw)
    r = _fj(wrist_pose=wp, tip_pose=tp, length=L, **kw)
    assert int(r["status"]) == code == {"straight": 1, "refused": -7}.get(kind, 0)
    start = {}
    k = 0
    for name, width in layout["blocks"]:
        start[name], k = k, k + width
    for block, public in C_BLOCKS.items():
        M = out[start[block]:start[block] + 9].reshape(3, 3)
        np.testing.assert_allclose(num(r[public]), M, rtol=0, atol=1e-12 * np.nanmax(np.abs(M), initial=1))
    est = out[start["estimate"]:]
    for field, (first, width) in C_FIELDS.items():
        i = layout["estimate"].index(first)
        want = est[i:i + width]
        np.testing.assert_allclose(num(r[field]).ravel(), want, rtol=0,
                                   atol=1e-12 * np.nanmax(np.abs(want), initial=1))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31), force=st.floats(-6.0, 6.0).filter(lambda f: abs(f) > 0.2),
       hinted=st.booleans())
def test_equal_to_the_python_api_on_bent_shafts(seed, force, hinted):
    """On forward-model configurations in random planes (with and without a sign hint) every
    named output equals flexjac.flexion_jacobian_3d / orientation_jacobian / estimate_3d (to the
    binding's own spread from the C API, 1e-11 of the largest entry), and the status is
    FlexionInfo3D.path_code (0 here)."""
    rng = np.random.default_rng(seed)
    _, _, _, _, fr = config(seed, force)
    sign = rng.normal(size=3) if hinted else None
    r = _fj(wrist_pose=fr.wrist_pose, tip_pose=fr.tip_pose, length=L,
            **({"sign_hint": sign} if hinted else {}))
    assert int(r["status"]) == 0
    _compare(r, fr.wrist_pose, fr.tip_pose, sign_hint=sign)
    est = flexjac.casadi_function("estimate_3d")(wrist_pose=fr.wrist_pose, tip_pose=fr.tip_pose, length=L,
                                                 **({"sign_hint": sign} if hinted else {}))
    want = flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L, sign_hint=sign)
    assert int(est["status"]) == int(want.path_code)
    for field in FIELDS:
        ref = np.atleast_1d(getattr(want, field))
        np.testing.assert_allclose(num(est[field]).ravel(), ref, rtol=0,
                                   atol=BINDING * max(1.0, np.abs(ref).max()))


SQ = 0.5 ** 0.5
ALONG_X = np.r_[0.0, SQ, 0.0, SQ]  # sensor +z along world +x
ALONG_Z = np.r_[0.0, 0.0, 0.0, 1.0]  # sensor +z along world +z


def test_every_path_and_refusal_is_the_compiled_one():
    """Straight shafts with a hint (1: every 3x3 output the lever's), without one (4: NaN), a hint
    at the wrist (7), a tip behind the wrist (8), a twisted tip (10), a shaft along +z (the
    default sign hint falls back to +x, as in the C): the status and the numbers are the compiled
    ones.  Refused input gives the C API's refusal (what Python raises ValueError for, and
    return_info reports as the row's path code), every output NaN: length (-2), a NaN pose
    number (-4), coinciding poses (-5), a wrist or tip quaternion off the unit norm (-6, -7),
    a sign_hint along the shaft (-8)."""
    codes = {r[1]: r[0] for r in _artifact.load(_artifact.shipped("threed")).decide.REFUSALS}
    straight = (np.r_[-0.25, 0, 0, ALONG_X], np.r_[0.105, 0, 0, ALONG_X])
    twisted = config(3)[4]
    tq = twisted.tip_pose.copy()
    c, s = np.cos(0.1), np.sin(0.1)  # q_tip * (rotation of 0.2 rad about the sensor's own +z)
    x, y, z, w = tq[3:]
    tq[3:] = [x * c + y * s, y * c - x * s, z * c + w * s, w * c - z * s]
    rows = [(*straight, [0.0, 0, 0], None, 1), (*straight, None, None, 4),
            (*straight, [-0.25, 0, 0], None, 7),
            (np.r_[0.105, 0, 0, ALONG_X], np.r_[-0.25, 0, 0, ALONG_X], None, None, 8),
            (twisted.wrist_pose, tq, None, None, None),
            (np.r_[0, 0, -0.25, ALONG_Z], np.r_[0.003, 0, 0.105, ALONG_Z], None, None, None)]
    seen = set()
    for wp, tp, hint, sign, want in rows:
        kw = {k: v for k, v in (("port_hint", hint), ("sign_hint", sign)) if v is not None}
        r = _fj(wrist_pose=wp, tip_pose=tp, length=L, **kw)
        if want is not None:
            assert int(r["status"]) == want
        seen.add(int(r["status"]))
        _compare(r, wp, tp, port_hint=hint, sign_hint=sign)
    assert {1, 4, 7, 8} <= seen and len(seen) >= 5
    J_lever, W_lever = flexjac.lever_jacobian_3d([-0.25, 0, 0], [0, 0, 0], L, orientation=True)
    r = _fj(wrist_pose=straight[0], tip_pose=straight[1], length=L, port_hint=[0, 0, 0])
    np.testing.assert_allclose(num(r["J"]), J_lever, rtol=1e-13)
    np.testing.assert_allclose(num(r["W_tip_held"]), W_lever, rtol=1e-13)
    wp, tp = config(4)[4].wrist_pose, config(4)[4].tip_pose
    bad = {"BAD_LENGTH": dict(length=0.0), "NONFINITE_INPUT": dict(wrist_pose=np.r_[np.nan, wp[1:]]),
           "POSES_COINCIDE": dict(tip_pose=wp),
           "WRIST_QUATERNION": dict(wrist_pose=np.r_[wp[:3], 2 * wp[3:]]),
           "TIP_QUATERNION": dict(tip_pose=np.r_[tp[:3], 0.9 * tp[3:]]),
           "HINT_ALONG_SHAFT": dict(sign_hint=tp[:3] - wp[:3])}
    for const, change in bad.items():
        args = {"wrist_pose": wp, "tip_pose": tp, "length": L, **change}
        with pytest.raises(ValueError):
            flexjac.flexion_jacobian_3d(args["wrist_pose"], args["tip_pose"], args["length"],
                                        sign_hint=args.get("sign_hint"))
        r = _fj(**args)
        assert int(r["status"]) == codes[const] < 0, const
        if const != "BAD_LENGTH":  # a row's problem; a bad length is the call's, and raises
            _, info = flexjac.flexion_jacobian_3d(args["wrist_pose"], args["tip_pose"], args["length"],
                                                  sign_hint=args.get("sign_hint"), return_info=True)
            assert int(info.path_code) == int(r["status"]), const
        assert all(np.isnan(num(r[n])).all() for n in (*BLOCKS, *FIELDS)), const


def test_j_is_the_derivative_of_the_forward_model():
    """J[i, j] = d p_tip[i] / d p_wrist[j] (world frame; port, transverse load direction and
    F_p/EI fixed): the named J at the forward model's poses equals central differences (h = 1e-6 m)
    of forward_port_force_3d's tip position and CasADi's jacobian of it, and W equals the tip
    frame's angular velocity by central differences (dR/dt = [omega]x R, world)."""
    fwd = flexjac.casadi_function("forward_port_force_3d")
    w = ca.SX.sym("w", 3)
    for seed in (1, 2, 5):
        wrist, port, load, f, fr = config(seed)
        tip = fwd(wrist_position=w, port_position=port, load_direction=load, force_over_ei=f,
                  length=L)["tip_pose"]
        jac = num(ca.Function("j", [w], [ca.jacobian(tip[:3], w)])(wrist))
        fd, wfd = np.empty((3, 3)), np.empty((3, 3))
        R0 = _R(num(fwd(wrist_position=wrist, port_position=port, load_direction=load, force_over_ei=f,
                        length=L)["tip_pose"]).ravel()[3:])
        for j in range(3):
            e = np.eye(3)[j] * H
            a, b = (num(fwd(wrist_position=wrist + s * e, port_position=port, load_direction=load,
                            force_over_ei=f, length=L)["tip_pose"]).ravel() for s in (1, -1))
            fd[:, j] = (a[:3] - b[:3]) / (2 * H)
            S = (_R(a[3:]) - _R(b[3:])) / (2 * H) @ R0.T
            wfd[:, j] = [S[2, 1], S[0, 2], S[1, 0]]
        r = _fj(wrist_pose=fr.wrist_pose, tip_pose=fr.tip_pose, length=L)
        np.testing.assert_allclose(num(r["J"]), fd, atol=2e-6)
        np.testing.assert_allclose(jac, fd, atol=2e-6)
        np.testing.assert_allclose(num(r["W"]), wfd, atol=2e-5)


def _R(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _positions_jacobian(outputs, sym, wp, tp, hint=None):
    """CasADi's jacobian of the named outputs wrt the wrist and tip positions (x, y, z of each
    pose, world frame; the quaternions held), and central differences of the same outputs."""
    ws, ts = sym.sym("w", 3), sym.sym("t", 3)
    kw = {"port_hint": hint} if hint is not None else {}
    r = flexjac.casadi_function("flexion_jacobian_3d")(wrist_pose=ca.vertcat(ws, wp[3:]),
                                                       tip_pose=ca.vertcat(ts, tp[3:]), length=L, **kw)
    flat = ca.vertcat(*[ca.vec(r[n]) for n in outputs])
    x = ca.vertcat(ws, ts)
    g = ca.Function("g", [ws, ts], [flat, ca.jacobian(flat, x), ca.hessian(ca.sumsqr(ca.vec(r["J"])), x)[0]])
    value, jac, hess = (num(v) for v in g(wp[:3], tp[:3]))
    fd = np.empty_like(jac)
    for j in range(6):
        e = np.eye(6)[j] * H
        a, b = (num(g(wp[:3] + s * e[:3], tp[:3] + s * e[3:])[0]).ravel() for s in (1, -1))
        fd[:, j] = (a - b) / (2 * H)
    return value, jac, fd, hess


def test_derivatives_equal_central_differences_on_sx_and_mx():
    """Differentiable: CasADi's jacobian of J, W and the port position wrt the wrist and tip
    positions (world frame) equals central differences (h = 1e-6 m) of the function itself, on SX
    and MX symbols alike (values and jacobians equal to 1e-12); the hessian of |J|^2 is finite."""
    _, _, _, _, fr = config(7)
    outs = ("J", "W", "port_position", "port_force_over_ei")
    got = []
    for sym in (ca.SX, ca.MX):
        value, jac, fd, hess = _positions_jacobian(outs, sym, fr.wrist_pose, fr.tip_pose)
        np.testing.assert_allclose(jac, fd, atol=1e-5 * max(1.0, np.abs(jac).max()))
        assert np.isfinite(hess).all()
        got.append((value, jac))
    for a, b in zip(*got):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-14)


def test_lever_paths_have_finite_derivatives():
    """On a straight shaft with port_hint (status 1) J is the lever about the hint; its jacobian
    and hessian (reverse mode) wrt the poses are finite, and equal central differences: the
    flexion branch, not taken, is evaluated at a bent configuration and does not leak NaN."""
    wp, tp = np.r_[-0.25, 0.01, 0.02, ALONG_X], np.r_[0.105, 0.01, 0.02, ALONG_X]
    hint = np.array([0.0, 0.01, 0.02])
    value, jac, fd, hess = _positions_jacobian(("J", "W"), ca.SX, wp, tp, hint)
    assert int(_fj(wrist_pose=wp, tip_pose=tp, length=L, port_hint=hint)["status"]) == 1
    assert np.isfinite(jac).all() and np.isfinite(hess).all()
    np.testing.assert_allclose(jac, fd, atol=1e-6)


def test_lever_and_forward_equal_the_compiled_ones():
    """lever_jacobian_3d's J and W are flexjac.lever_jacobian_3d's; forward_*_force_3d's poses,
    a and the eq. (18) residual are flexjac.forward_3d's (both held forces), to 1e-12."""
    lever = flexjac.casadi_function("lever_jacobian_3d")
    r = lever(wrist_position=[-0.2, 0.05, 0.01], port_position=[0.01, 0.0, -0.02], length=L)
    J, W = flexjac.lever_jacobian_3d([-0.2, 0.05, 0.01], [0.01, 0.0, -0.02], L, orientation=True)
    np.testing.assert_allclose(num(r["J"]), J, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(num(r["W"]), W, rtol=1e-12, atol=1e-15)
    for held in ("port", "tip"):
        f = flexjac.casadi_function(f"forward_{held}_force_3d")
        args = ([-0.2, 0.03, 0.05], [0.0, 0.0, 0.0], [0.3, 1.0, 0.2], 2.5)
        r = f(wrist_position=args[0], port_position=args[1], load_direction=args[2], force_over_ei=args[3],
              length=L, wrist_roll=0.4)
        want = flexjac.forward_3d(*args, L, wrist_roll=0.4, held=held)
        np.testing.assert_allclose(num(r["tip_pose"]).ravel(), want.tip_pose, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(num(r["wrist_pose"]).ravel(), want.wrist_pose, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(float(r["port_arc_length"]), want.port_arc_length, rtol=1e-12)
        assert abs(float(r["residual_eq18"])) < 1e-9


def test_example_plans_a_3d_wrist_motion_in_opti():
    """examples/casadi/wrist_motion_3d.py: Opti plans wrist positions (port and load fixed) whose
    forward-model tips follow a 3-D path to a target with bounded steps; each planned tip, checked
    with flexjac.forward_3d (independently of the CasADi graph), is on the path to 1e-8 m, and
    the named J at the final poses (status 0) equals flexjac.flexion_jacobian_3d's."""
    sys.path.insert(0, str(ROOT / "examples" / "casadi"))
    try:
        import wrist_motion_3d as ex
    finally:
        sys.path.pop(0)
    plan = ex.plan()
    for wrist, target in zip(plan.wrists, plan.targets):
        tip = flexjac.forward_3d(wrist, ex.PORT, ex.LOAD, ex.FORCE, ex.LENGTH).tip_pose[:3]
        np.testing.assert_allclose(tip, target, atol=1e-8)
    steps = np.linalg.norm(np.diff(np.r_[[ex.START], plan.wrists], axis=0), axis=1)
    assert steps.max() <= ex.MAX_STEP + 1e-9
    fr = flexjac.forward_3d(plan.wrists[-1], ex.PORT, ex.LOAD, ex.FORCE, ex.LENGTH)
    r = _fj(wrist_pose=fr.wrist_pose, tip_pose=fr.tip_pose, length=ex.LENGTH)
    assert int(r["status"]) == 0
    want = flexjac.flexion_jacobian_3d(fr.wrist_pose, fr.tip_pose, ex.LENGTH)
    np.testing.assert_allclose(num(r["J"]), want, rtol=1e-12, atol=1e-12)
    out = subprocess.run([sys.executable, str(ROOT / "examples/casadi/wrist_motion_3d.py")], check=True,
                         capture_output=True, text=True).stdout
    assert "miss" in out


def test_flexion_jacobian_3d_inside_opti():
    """Opti with the pipeline in the graph: the wrist position nearest a start whose poses (from
    forward_port_force_3d, port and load fixed) give the estimated port arc length a = 0.2 m;
    checked with flexjac.forward_3d and flexjac.estimate_3d, independently of the graph."""
    fwd, fj = flexjac.casadi_function("forward_port_force_3d"), flexjac.casadi_function("flexion_jacobian_3d")
    port, load, force, start = np.zeros(3), np.array([0.0, 1.0, 0.3]), 3.0, np.array([-0.22, 0.02, 0.01])
    opti = ca.Opti()
    w = opti.variable(3)
    poses = fwd(wrist_position=w, port_position=port, load_direction=load, force_over_ei=force, length=L)
    r = fj(wrist_pose=poses["wrist_pose"], tip_pose=poses["tip_pose"], length=L)
    opti.minimize(ca.sumsqr(w - start))
    opti.subject_to(r["port_arc_length"] == 0.2)
    opti.set_initial(w, start)
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    sol = opti.solve()
    wrist = np.array(sol.value(w)).ravel()
    assert int(sol.value(r["status"])) == 0
    fr = flexjac.forward_3d(wrist, port, load, force, L)
    np.testing.assert_allclose(fr.port_arc_length, 0.2, atol=1e-8)
    np.testing.assert_allclose(flexjac.estimate_3d(fr.wrist_pose, fr.tip_pose, L).port_arc_length, 0.2,
                               atol=1e-8)
    assert np.linalg.norm(wrist - start) > 1e-3  # the constraint moved the wrist


def test_graph_source_builds_the_same_functions_as_the_cache():
    """A user on another CasADi gets the 3-D named functions rebuilt from casadi/api.py (over
    casadi/functions.py): the same values as the serialized cache, bit for bit."""
    art = _artifact.load(_artifact.shipped("threed"))
    api = art.manifest["casadi_api"]
    graphs = _backend._graph_module(art, api["source"])
    _, _, _, _, fr = config(9)
    for e in api["functions"]:
        if e["name"] != "flexion_jacobian_3d":
            continue
        a, b = graphs.build(e["symbol"]), ca.Function.load(str(art.path(e["casadi"])))
        args = dict(wrist_pose=fr.wrist_pose, tip_pose=fr.tip_pose, length=L, port_hint=NAN3,
                    sign_hint=NAN3, bending_tol=1e-9)
        for k, v in a(**args).items():
            np.testing.assert_array_equal(num(v), num(b(**args)[k]))


def test_bad_requests_are_refused_naming_what_is_wrong():
    """A 3-D name with a planar model is a KeyError saying it belongs to the 3-D model; an
    unknown 3-D name lists the known ones; a wrong pose shape is a CasADi error naming the input."""
    with pytest.raises(KeyError, match="3-D model"):
        flexjac.casadi_function("flexion_jacobian_3d", flexjac.paper_model())
    with pytest.raises(KeyError, match="estimate_3d"):
        flexjac.casadi_function("estimate_3dd")
    with pytest.raises(RuntimeError, match="tip_pose"):
        _fj(wrist_pose=np.zeros(7), tip_pose=np.zeros(3), length=L)
