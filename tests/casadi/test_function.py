"""User promise (issue 10, item 1): `flexjac.casadi_function(name, model=None)` gives a
casadi.Function with named inputs and outputs: J as 2x2 with J[i, j] = d tip_i / d wrist_j
(world frame, the orientation of flexjac.flexion_jacobian), the estimate by field, and a
status equal to the path code of FlexionInfo; for the paper's model and load_model models;
on SX and MX, in Opti and nlpsol, under jacobian and hessian; at the straight shaft the
lever Jacobian about port_hint with status 1, never a silent NaN.  The generated C carries
fwd1_/adj1_ derivatives that casadi.external uses."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flexjac
from flexjac._runtime import backend as _backend

ca = pytest.importorskip("casadi")
ROOT = Path(__file__).resolve().parents[2]
L = 0.355


def bent(n=6, seed=1):
    """Configurations from the forward model (port, F_p/EI known): wrist pose, tip pose, port, c."""
    rng = np.random.default_rng(seed)
    port = rng.uniform(-0.01, 0.01, (n, 2))
    ang = rng.uniform(-0.6, 0.6, n)
    wrist = port - rng.uniform(0.35, 0.7, n)[:, None] * L * np.c_[np.cos(ang), np.sin(ang)]
    c = rng.choice([-1, 1], n) * rng.uniform(1.0, 6.0, n)
    res = flexjac.forward(wrist, port, L, port_force_over_ei=c)
    return np.c_[wrist, res.wrist_angle], np.asarray(res.tip_pose), port, c


def num(x):
    return np.array(ca.DM(x)).astype(float)


def test_import_flexjac_does_not_import_casadi():
    """`import flexjac` (and the attribute casadi_function) never imports casadi."""
    code = "import sys, flexjac; flexjac.casadi_function; assert 'casadi' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


def test_named_layout_and_orientation_match_the_python_api():
    """J is 2x2 as flexjac.flexion_jacobian returns it (not its transpose); every estimate
    field equals flexjac.estimate's; status 0 on a bent shaft."""
    f = flexjac.casadi_function("flexion_jacobian")
    assert f.name_in() == ["wrist_pose", "tip_pose", "length", "port_hint"]
    assert f.name_out() == ["J", "port_arc_length", "port_force_over_ei", "port_deflection",
                            "port_position", "chord_angle", "slope_difference", "status"]
    assert f.size_out("J") == (2, 2) and f.size_out("port_position") == (2, 1)
    wrist, tip, port, _ = bent()
    for w, t, p in zip(wrist, tip, port):
        r = f(wrist_pose=w, tip_pose=t, length=L, port_hint=p)
        J = flexjac.flexion_jacobian(w, t, L)
        assert abs(J[0, 1] - J[1, 0]) > 1e-3  # asymmetric: a transpose would be caught
        np.testing.assert_allclose(num(r["J"]), J, rtol=1e-12, atol=1e-14)
        est = flexjac.estimate(w, t, L)
        for field in ("port_arc_length", "port_force_over_ei", "port_deflection", "chord_angle",
                      "slope_difference"):
            np.testing.assert_allclose(float(r[field]), getattr(est, field), rtol=1e-12)
        np.testing.assert_allclose(num(r["port_position"]).ravel(), est.port_position, rtol=1e-10,
                                   atol=1e-15)
        assert int(r["status"]) == 0


def test_flexion_j_is_the_derivative_of_the_forward_model_central_differences():
    """J[i, j] = d tip_i / d wrist_j, port and F_p/EI fixed (world frame): the named J at the
    poses equals central differences (h = 1e-6 m) of forward_port_force's tip_position, and
    CasADi's jacobian of that tip_position wrt wrist_position equals both."""
    f, fwd = flexjac.casadi_function("flexion_jacobian"), flexjac.casadi_function("forward_port_force")
    w = ca.SX.sym("w", 2)
    p_, c_ = ca.SX.sym("p", 2), ca.SX.sym("c")
    tip = fwd(wrist_position=w, port_position=p_, force_over_ei=c_, length=L)["tip_position"]
    jac = ca.Function("dtip_dwrist", [w, p_, c_], [ca.jacobian(tip, w)])
    wrist, tipp, port, c = bent()
    h = 1e-6
    for wp, t, p, ck in zip(wrist, tipp, port, c):
        fd = np.empty((2, 2))
        for j in range(2):
            e = np.eye(2)[j] * h
            tp, tm = (num(fwd(wrist_position=wp[:2] + s * e, port_position=p, force_over_ei=ck,
                              length=L)["tip_position"]) for s in (1, -1))
            fd[:, j] = (tp - tm).ravel() / (2 * h)
        J = num(f(wrist_pose=wp, tip_pose=t, length=L, port_hint=p)["J"])
        np.testing.assert_allclose(J, fd, atol=1e-7)
        np.testing.assert_allclose(num(jac(wp[:2], p, ck)), fd, atol=1e-7)


STRAIGHT = (np.array([-0.25, 0.01, 0.0]), np.array([0.105, 0.01, 0.0]), np.array([0.0, 0.01]))


def test_straight_shaft_gives_the_lever_about_port_hint_with_status_1_and_finite_derivatives():
    """The straight-shaft decision: no bending -> J is the lever Jacobian about port_hint,
    status 1 (HINT_STRAIGHT); its jacobian and hessian wrt the poses are finite (the 0/0
    flexion branch is masked, not propagated).  Without a hint: status 4 and NaN J (not
    silent: the status says it); a hint at the wrist: status 7."""
    f = flexjac.casadi_function("flexion_jacobian")
    lever = flexjac.casadi_function("lever_jacobian")
    w, t, p = STRAIGHT
    r = f(wrist_pose=w, tip_pose=t, length=L, port_hint=p)
    assert int(r["status"]) == flexjac.paper_model().decide.HINT_STRAIGHT == 1
    np.testing.assert_allclose(num(r["J"]), flexjac.lever_jacobian(w[:2], p, L), rtol=1e-13)
    np.testing.assert_allclose(num(r["J"]), num(lever(wrist_position=w[:2], port_position=p, length=L)["J"]))
    ws, ts = ca.SX.sym("w", 3), ca.SX.sym("t", 3)
    J = f(wrist_pose=ws, tip_pose=ts, length=L, port_hint=p)["J"]
    d = ca.Function("d", [ws, ts], [ca.jacobian(ca.vec(J), ca.vertcat(ws, ts)),
                                    ca.hessian(ca.sumsqr(J), ws)[0]])
    for out in d(w, t):
        assert np.isfinite(num(out)).all()
    missing = f(wrist_pose=w, tip_pose=t, length=L)  # port_hint left out: NaN, no hint
    assert int(missing["status"]) == 4 and np.isnan(num(missing["J"])).all()
    assert int(f(wrist_pose=w, tip_pose=t, length=L, port_hint=w[:2])["status"]) == 7


def test_status_is_the_path_code_of_flexion_info():
    """status equals FlexionInfo.path of flexjac.flexion_jacobian(..., return_info=True) on
    bent, straight, port-outside and noisy configurations, with and without bending_tol; a
    gently bent row (slope difference 0.003, between the two tolerances) is the flexion path
    (0) at the default tolerance and the lever about port_hint (1) at 1e-2, so the second
    tolerance decides a row (and a function cached without its bending_tol would fail it)."""
    wrist, tip, port, _ = bent(8, seed=3)
    gentle_port = np.array([0.0, 0.0])
    gentle_wrist = np.array([-0.6 * L, 0.0])
    gentle = flexjac.forward(gentle_wrist, gentle_port, L, port_force_over_ei=0.2)
    assert 1e-3 < abs(flexjac.estimate(np.r_[gentle_wrist, gentle.wrist_angle], gentle.tip_pose,
                                       L).slope_difference) < 1e-2
    w = np.r_[wrist, STRAIGHT[0][None], [[-0.25, 0.0, 0.0]], [[-0.1, 0.0, 0.3]],
              [np.r_[gentle_wrist, gentle.wrist_angle]]]
    t = np.r_[tip, STRAIGHT[1][None], [[0.105, 1e-12, 0.0]], [[0.2, 0.0, -0.4]],
              [np.asarray(gentle.tip_pose)]]
    hint = np.r_[port, [[0.0, 0.01], [0.0, 0.0], [0.05, 0.0]], [gentle_port]]
    statuses = {}
    for tol in (flexjac.BENDING_TOL, 1e-2):
        f = flexjac.casadi_function("flexion_jacobian", bending_tol=tol)
        J, info = flexjac.flexion_jacobian(w, t, L, port_hint=hint, return_info=True, bending_tol=tol)
        got = [int(f(wrist_pose=a, tip_pose=b, length=L, port_hint=h)["status"])
               for a, b, h in zip(w, t, hint)]
        assert got == list(info.path_code)
        assert len(set(got)) >= 2
        statuses[tol] = got
    assert statuses[flexjac.BENDING_TOL][-1] == 0 and statuses[1e-2][-1] == 1
    e = flexjac.casadi_function("estimate")
    est = flexjac.estimate(w, t, L)
    assert [int(e(wrist_pose=a, tip_pose=b, length=L)["status"]) for a, b in zip(w, t)] == list(est.path_code)


def test_mx_symbols_and_function_derivatives_agree_with_sx():
    """Called on MX symbols the function (and its jacobian) evaluates as on SX."""
    f = flexjac.casadi_function("flexion_jacobian")
    wrist, tip, port, _ = bent(2)
    outs = []
    for sym in (ca.SX, ca.MX):
        ws, ts = sym.sym("w", 3), sym.sym("t", 3)
        J = f(wrist_pose=ws, tip_pose=ts, length=L, port_hint=port[0])["J"]
        g = ca.Function("g", [ws, ts], [J, ca.jacobian(ca.vec(J), ws)])
        outs.append([num(x) for x in g(wrist[0], tip[0])])
    for a, b in zip(*outs):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-14)


def test_nlpsol_with_exact_hessian_reaches_the_target():
    """nlpsol (ipopt, exact Hessian of the SX graph): the wrist whose predicted tip is the
    target; the solution is checked against flexjac.forward."""
    fwd = flexjac.casadi_function("forward_port_force")
    w = ca.SX.sym("w", 2)
    target = np.array([0.1, -0.01])
    tip = fwd(wrist_position=w, port_position=[0, 0], force_over_ei=-3.0, length=L)["tip_position"]
    solver = ca.nlpsol("s", "ipopt", {"x": w, "f": ca.sumsqr(tip - target)},
                       {"print_time": False, "ipopt": {"print_level": 0, "sb": "yes"}})
    sol = num(solver(x0=[-0.25, 0.0])["x"]).ravel()
    got = flexjac.forward(sol, [0, 0], L, port_force_over_ei=-3.0).tip_pose[:2]
    np.testing.assert_allclose(got, target, atol=1e-8)


def test_example_opti_problem_reaches_its_target():
    """examples/casadi/reach_target.py: Opti finds the wrist position whose forward-model tip
    is the target (checked with flexjac.forward, independently of the CasADi graph)."""
    sys.path.insert(0, str(ROOT / "examples" / "casadi"))
    try:
        import reach_target
    finally:
        sys.path.pop(0)
    target = np.array([0.09, -0.015])
    wrist = reach_target.solve(target)
    tip = flexjac.forward(wrist, reach_target.PORT, L, port_force_over_ei=reach_target.FORCE).tip_pose
    np.testing.assert_allclose(tip[:2], target, atol=1e-8)
    out = subprocess.run([sys.executable, str(ROOT / "examples/casadi/reach_target.py")], check=True,
                         capture_output=True, text=True).stdout
    assert "miss" in out


@pytest.mark.parametrize("effects", [{"distributed_load": 0.8}, {"wrist_clamp": None}])
def test_load_model_models_bind_their_parameters(tmp_path, effects):
    """A load_model model's functions take no ei/params inputs (bound as constants) and agree
    with the model's own Python API: J (same orientation), estimate fields and status."""
    from tests.support.model_files import write_model

    model = flexjac.load_model(write_model(tmp_path, effects))
    f = flexjac.casadi_function("flexion_jacobian", model)
    assert "ei" not in f.name_in() and "params" not in f.name_in()
    wrist, tip, port, c = bent(4)
    clamped = "wrist_clamp" in effects
    if clamped:  # the clamped model's own forward gives its poses
        res = model.forward(np.c_[wrist[:, :2], wrist[:, 2]], port, L, port_force_over_ei=c)
        tip = np.asarray(res.tip_pose)
    for w, t, p in zip(wrist, tip, port):
        kw = {"port_position": p} if clamped else {"port_hint": p}
        r = f(wrist_pose=w, tip_pose=t, length=L, **kw)
        J, info = model.flexion_jacobian(w, t, L, port_hint=p, return_info=True)
        np.testing.assert_allclose(num(r["J"]), J, rtol=1e-10, atol=1e-12)
        assert int(r["status"]) == int(info.path_code)
    fwd = flexjac.casadi_function("forward_port_force", model)
    assert "wrist_pose" in fwd.name_in() and "params" not in fwd.name_in()


def test_graph_source_builds_the_same_functions_as_the_cache():
    """A user on another CasADi gets the named functions rebuilt from casadi/api.py: the
    same values as the serialized cache."""
    art = flexjac.paper_model().artifact
    api = art.manifest["casadi_api"]
    graphs = _backend._graph_module(art, api["source"])
    wrist, tip, port, _ = bent(1)
    for e in api["functions"]:
        if e["name"] != "flexion_jacobian":
            continue
        a, b = graphs.build(e["symbol"]), ca.Function.load(str(art.path(e["casadi"])))
        args = dict(wrist_pose=wrist[0], tip_pose=tip[0], length=L, port_hint=port[0], bending_tol=1e-9)
        for k, v in a(**args).items():
            np.testing.assert_array_equal(num(v), num(b(**args)[k]))


def test_bad_input_is_refused_naming_the_input():
    """Wrong shapes are a CasADi error naming the input; an unknown name a KeyError listing
    the known ones; a negative bending_tol a ValueError."""
    f = flexjac.casadi_function("flexion_jacobian")
    with pytest.raises(RuntimeError, match="tip_pose"):
        f(wrist_pose=[0, 0, 0], tip_pose=[1, 2], length=L, port_hint=[0, 0])
    with pytest.raises(KeyError, match="flexion_jacobian"):
        flexjac.casadi_function("flexion_jacobain")
    with pytest.raises(ValueError, match="bending_tol"):
        flexjac.casadi_function("flexion_jacobian", bending_tol=-1.0)


def test_bent_shaft_without_hint_has_finite_derivatives():
    """On a bent shaft with port_hint left out (NaN) the lever branch, not taken, does not
    leak NaN into the jacobian or hessian of J."""
    f = flexjac.casadi_function("flexion_jacobian")
    wrist, tip, _, _ = bent(1)
    ws = ca.SX.sym("w", 3)
    J = f(wrist_pose=ws, tip_pose=tip[0], length=L)["J"]
    d = ca.Function("d", [ws], [ca.jacobian(ca.vec(J), ws), ca.hessian(ca.sumsqr(J), ws)[0]])
    for out in d(wrist[0]):
        assert np.isfinite(num(out)).all()


def test_casadi_external_differentiates_the_generated_c(tmp_path):
    """item 2: generated/paper/c/flexjac.c compiled to a shared library; casadi.external's
    jacobian of flexjac_flexion_jacobian (through fwd1_/adj1_ in the C) equals the SX
    function's jacobian (1e-12) and central differences (h = 1e-6, 1e-6 abs) of its flat
    output (J row-major, then the estimate) wrt (wrist_pose, tip_pose)."""
    so = tmp_path / "libflexjac.so"
    subprocess.run([os.environ.get("CC", "cc"), "-O1", "-fPIC", "-shared", "-o", str(so),
                    str(ROOT / "generated/paper/c/flexjac.c"), "-lm"], check=True)
    art = flexjac.paper_model().artifact
    for name in ("flexion_jacobian", "lever_jacobian", "estimate", "forward_port_force"):
        sx = _backend.casadi_function(art, name)
        ext = ca.external(f"flexjac_{name}", str(so))
        xs = [ca.MX.sym(n, *sx.size_in(i)) for i, n in enumerate(sx.name_in())]
        x = ca.vertcat(*xs[:2])
        ones = ca.DM.ones(sx.size1_out(0))  # reverse mode (adj1_): J^T 1, the column sums
        jac_ext = ca.Function("je", xs, [ca.jacobian(ext(*xs), x), ca.jtimes(ext(*xs), x, ones, True)])
        jac_sx = ca.Function("js", xs, [ca.jacobian(sx(*xs), x)])
        if name in ("flexion_jacobian", "estimate"):
            wrist, tip, _, _ = bent(1)
            args = [wrist[0], tip[0], L]
        else:
            args = [[-0.25, 0.01], [0.0, 0.0]] + ([3.0] if name == "forward_port_force" else []) + [L]
        je, jt = (num(v) for v in jac_ext(*args))
        np.testing.assert_allclose(je, num(jac_sx(*args)), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(jt.ravel(), je.sum(axis=0), rtol=1e-12, atol=1e-12)
        flat = np.concatenate([np.atleast_1d(np.asarray(a, float)) for a in args[:2]])
        fd = np.empty_like(je)
        h = 1e-6
        n0 = len(np.atleast_1d(args[0]))
        for j in range(len(flat)):
            out = []
            for s in (h, -h):
                z = flat.copy()
                z[j] += s
                out.append(num(sx(z[:n0], z[n0:], *args[2:])).ravel())
            fd[:, j] = (out[0] - out[1]) / (2 * h)
        np.testing.assert_allclose(je, fd, atol=1e-6 * max(1.0, np.abs(je).max()))
