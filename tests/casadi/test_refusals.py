"""User promise: the named CasADi functions refuse what the C API refuses.  A ``length`` that
is not a finite number > 0 is FLEXJAC_ERR_BAD_LENGTH in the C API (a negative status, no
Jacobian), a pose number that is Inf or NaN NONFINITE_INPUT, wrist and tip within 1e-12 L
POSES_COINCIDE; ``casadi_function('flexion_jacobian')`` and ``casadi_function('estimate')``
give the same code as ``status`` and a NaN J, never a valid status with finite numbers (a
NaN tip or coinciding poses gave status 1 and a finite lever J).  The codes are the ones the
manifest's C API lists (derive/planar/decisions.py defines them once)."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac

ca = pytest.importorskip("casadi")

WRIST, TIP, HINT = [-0.25, 0.0, -0.0131], [0.105, 0.0039, 0.0428], [0.0, 0.0]
BAD_LENGTHS = [0.0, -1.0, -0.355, float("nan"), float("inf"), -float("inf")]


def _code(const: str) -> int:
    refusals = flexjac.paper_model().artifact.manifest["c_api"]["refusals"]
    return next(r["code"] for r in refusals if r["const"] == const)


def _bad_length_code(model) -> int:
    return _code("BAD_LENGTH")


@pytest.mark.parametrize("length", BAD_LENGTHS)
def test_flexion_jacobian_status_refuses_a_bad_length_as_the_c_api_does(length):
    model = flexjac.paper_model()
    f = flexjac.casadi_function("flexion_jacobian")
    r = f(wrist_pose=WRIST, tip_pose=TIP, length=length, port_hint=HINT)
    assert int(r["status"]) == _bad_length_code(model) < 0
    assert np.isnan(np.array(r["J"])).all()
    with pytest.raises(ValueError, match="length"):
        flexjac.flexion_jacobian(WRIST, TIP, length, port_hint=HINT)


@pytest.mark.parametrize("length", BAD_LENGTHS)
def test_estimate_status_refuses_a_bad_length(length):
    r = flexjac.casadi_function("estimate")(wrist_pose=WRIST, tip_pose=TIP, length=length)
    assert int(r["status"]) == _bad_length_code(flexjac.paper_model())


def test_a_good_length_keeps_its_path_and_finite_derivatives():
    """The refusal is a branch of its own: a good length still gives path 0 and J whose
    derivative in length is finite."""
    f = flexjac.casadi_function("flexion_jacobian")
    r = f(wrist_pose=WRIST, tip_pose=TIP, length=0.355, port_hint=HINT)
    assert int(r["status"]) == 0
    np.testing.assert_allclose(np.array(r["J"]), flexjac.flexion_jacobian(WRIST, TIP, 0.355),
                               rtol=1e-12, atol=1e-14)
    L = ca.SX.sym("L")
    J = f(wrist_pose=WRIST, tip_pose=TIP, length=L, port_hint=HINT)["J"]
    dJ = ca.Function("dJ", [L], [ca.jacobian(ca.vec(J), L)])(0.355)
    assert np.isfinite(np.array(dJ)).all()


@pytest.mark.parametrize("effects", [{"distributed_load": 0.8}, {"wrist_clamp": None}])
def test_effect_models_refuse_a_bad_length_too(tmp_path, effects):
    from tests.support.model_files import write_model

    model = flexjac.load_model(write_model(tmp_path, effects))
    f = flexjac.casadi_function("flexion_jacobian", model)
    kw = {"port_position": HINT} if "wrist_clamp" in effects else {"port_hint": HINT}
    r = f(wrist_pose=WRIST, tip_pose=TIP, length=0.0, **kw)
    assert int(r["status"]) == _bad_length_code(flexjac.paper_model())
    assert np.isnan(np.array(r["J"])).all()


NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("wrist, tip, const", [
    ([NAN, 0.0, -0.0131], TIP, "NONFINITE_INPUT"),
    (WRIST, [0.105, NAN, 0.0428], "NONFINITE_INPUT"),
    (WRIST, [0.105, 0.0039, INF], "NONFINITE_INPUT"),
    ([-0.25, 0.0, NAN], TIP, "NONFINITE_INPUT"),
    (WRIST, WRIST, "POSES_COINCIDE"),
    (WRIST, [-0.25 + 1e-14, 0.0, 0.1], "POSES_COINCIDE"),
], ids=["nan-wrist-x", "nan-tip-y", "inf-tip-angle", "nan-wrist-angle", "same", "1e-14-apart"])
@pytest.mark.parametrize("fn", ["flexion_jacobian", "estimate"])
def test_poses_the_c_api_refuses_are_refused_in_the_status(wrist, tip, const, fn):
    f = flexjac.casadi_function(fn)
    kw = {"port_hint": HINT} if fn == "flexion_jacobian" else {}
    r = f(wrist_pose=wrist, tip_pose=tip, length=0.355, **kw)
    assert int(r["status"]) == _code(const) < 0
    if fn == "flexion_jacobian":
        assert np.isnan(np.array(r["J"])).all()
    with pytest.raises(ValueError):
        flexjac.flexion_jacobian(wrist, tip, 0.355, port_hint=HINT)


def test_a_nan_port_hint_stays_no_hint_not_a_refusal():
    """NaN is the port_hint default (no hint): a bent shaft keeps its flexion path."""
    r = flexjac.casadi_function("flexion_jacobian")(wrist_pose=WRIST, tip_pose=TIP, length=0.355,
                                                    port_hint=[NAN, NAN])
    assert int(r["status"]) == 0
