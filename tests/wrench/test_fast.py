"""The fast pinned wrench inversion (issue 13, "generated and fast like the rest"):
derive/wrench/fast.py's program (F_p/EI in closed form given a, NEWTON_STEPS Newton steps on
eq. 18 from a = |p_p - p_w|), printed as generated/wrench/c/flexjac_wrench_batch.c and called
through flexjac._wrench_fast.  It must recover the model exactly on noise-free forward data
over its stated domain, its C, CasADi and SymPy forms must agree, its iteration must leave no
more than the bound the manifest states, the batch must give each row's single call, and bad
input must still be refused or flagged with its reason."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import flexjac
from derive.wrench import fast as WF
from flexjac.wrench import api as W
from tests.support.wrench_rows import pinned_rows

ROOT = Path(__file__).resolve().parents[2]


def _fields(est) -> dict:
    """A WrenchEstimate's fields by name (slots: it has no __dict__)."""
    return {f.name: getattr(est, f.name) for f in dataclasses.fields(est)}


def _grid():
    lo, hi = WF.DOMAIN["port_arc_length_over_length"]
    g = np.meshgrid(np.linspace(lo, hi, 9), np.linspace(-1, 1, 7) * WF.DOMAIN["load_max"],
                    np.linspace(-1, 1, 3) * WF.DOMAIN["axial_max"], indexing="ij")
    return [x.ravel() for x in g]


def test_fast_path_serves_the_shipped_artifact():
    """The package's flexjac._wrench_fast was built from the shipped generated/wrench C (hash)
    and is what estimate_from_wrench uses for the pinned wrist."""
    assert W._fast(), "flexjac._wrench_fast missing or built from another generated/wrench"


@pytest.mark.parametrize("length, ei, phi", [(0.355, 1.15, 0.7), (0.05, 0.02, -2.9), (2.0, 80.0, 3.1)])
def test_noise_free_rows_over_the_domain_are_recovered_exactly(length, ei, phi):
    """Over DOMAIN (a/L to its edges, |F_p| L^2/EI <= 6, |f_ax| L^2/EI <= 5), from forward
    data: a, F_p/EI and the tip pose (eqs. 6, 14) to 1e-12, J_i equal to the pose pipeline's
    J at the true tip (eq. 5, port and F_p/EI fixed), single and batch."""
    rel_a, load, axial = _grid()
    wrist, wrench, port, a, c, tip = pinned_rows(rel_a, load, axial, length, ei, phi)
    est = flexjac.estimate_from_wrench(wrist, wrench, port, length, ei)
    assert est.valid.all(), set(est.reason)
    np.testing.assert_allclose(est.port_arc_length, a, rtol=1e-12, atol=0)
    np.testing.assert_allclose(est.port_force_over_ei, c, rtol=0, atol=1e-12 / length**2 * 10)
    np.testing.assert_allclose(est.port_force, ei * c, rtol=0, atol=1e-11 * ei / length**2)
    d = est.tip_pose - tip
    d[:, 2] = np.angle(np.exp(1j * d[:, 2]))  # the same angle mod 2 pi
    assert np.abs(d[:, :2]).max() <= 1e-12 * length and np.abs(d[:, 2]).max() <= 1e-12
    bent = np.abs(load) > 0.5  # the pose pipeline is 0/0 when straight
    J = flexjac.flexion_jacobian(wrist[bent], tip[bent], length)
    np.testing.assert_allclose(est.jacobian[bent], J, rtol=0, atol=1e-7)
    for i in (0, len(a) // 2, len(a) - 1):  # the single call: the same numbers
        one = flexjac.estimate_from_wrench(wrist[i], wrench[i], port[i], length, ei)
        assert one.valid
        np.testing.assert_allclose(one.jacobian, est.jacobian[i], rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(one.tip_pose, est.tip_pose[i], rtol=1e-13, atol=1e-15)


def test_c_casadi_and_sympy_agree():
    """The same program three ways, to 1e-12: the generated C (one row and the SIMD batch,
    flexjac._wrench_fast), CasADi's C of it (flexjac._wrench, the checked path), the CasADi
    Function and SymPy's statements in 30-digit arithmetic (mpmath)."""
    mpmath = pytest.importorskip("mpmath")
    wrist, wrench, port, *_ = pinned_rows(np.array([0.05, 0.3, 0.6, 0.97]), np.array([-5.0, 2.0, -0.7, 4.0]),
                                          np.array([3.0, -1.0, 0.0, -4.5]),
                                          phi=np.array([0.3, -2.5, 1.9, 3.0]))
    length, ei = 0.355, 1.15
    cols = list(range(16))  # PINNED_OUT up to the wrist angle residual
    b = W.backend()
    checked = b.evaluate("pinned_inversion", [wrist, wrench, port, np.array([[length]]),
                                              np.array([[ei]])], len(wrist))[:, cols]
    fast = flexjac.estimate_from_wrench(wrist, wrench, port, length, ei)

    def flat(e, i=None):
        g = (lambda x: np.asarray(x)) if i is None else (lambda x: np.asarray(x)[i])
        return np.r_[g(e.jacobian).ravel(), g(e.port_arc_length), g(e.port_force_over_ei),
                     g(e.port_force), g(e.port_deflection), g(e.chord_angle), g(e.tip_pose).ravel(),
                     g(e.tip_force).ravel(), g(e.tip_force_axial), g(e.wrist_angle_residual)]
    mp = WF.numeric("mpmath")
    with mpmath.workdps(30):
        for i in range(len(wrist)):
            ref = np.array([float(v) for v in mp(*map(mpmath.mpf, [*wrist[i], *wrench[i], *port[i]]),
                                                  mpmath.mpf(length), mpmath.mpf(ei))])[cols]
            scale = np.maximum(np.abs(ref), 1.0)
            one = flat(flexjac.estimate_from_wrench(wrist[i], wrench[i], port[i], length, ei))
            for got in (one, flat(fast, i), checked[i]):
                assert np.abs((got - ref) / scale).max() <= 1e-12
    ca = pytest.importorskip("casadi")
    f = W.casadi_function("pinned_inversion")
    out = f(wrist_pose=wrist[1], wrist_wrench=wrench[1], port_position=port[1], length=length, ei=ei)
    np.testing.assert_allclose(np.asarray(out["J"]).ravel(), fast.jacobian[1].ravel(), rtol=1e-12)
    assert isinstance(f, ca.Function)


def test_the_iteration_stays_within_its_stated_error_bound():
    """NEWTON_STEPS steps leave at most TRUNCATION_BOUND (relative, long double, the
    iteration alone) and FLOAT64_BOUND in float64 over DOMAIN; the manifest states the
    measured bound; beyond the domain a row is flagged (no_convergence), not a silent number."""
    m = WF.measure(n_random=2000, seed=11)
    assert m["truncation"] <= WF.TRUNCATION_BOUND
    assert max(m["a"], m["c"]) <= WF.FLOAT64_BOUND and m["residual_eq18"] <= 1e-14
    facts = json.loads((ROOT / "generated" / "wrench" / "manifest.json").read_text())["facts"]
    assert any(f"{WF.NEWTON_STEPS} Newton steps on eq. (18)" in f and "long double" in f for f in facts)
    wrist, wrench, port, *_ = pinned_rows(np.array([0.4, 0.4]), np.array([40.0, 2.0]), np.array([0.0, 0.0]))
    est = flexjac.estimate_from_wrench(wrist, wrench, port, 0.355, 1.15)
    assert list(est.valid) == [False, True] and "did not converge" in est.reason[0]
    assert np.isnan(est.jacobian[0]).all()
    one = flexjac.estimate_from_wrench(wrist[0], wrench[0], port[0], 0.355, 1.15)
    assert not one.valid and one.reason == est.reason[0]


def test_batch_is_the_single_call_row_by_row():
    """Every row of a batch (valid, port outside, a moment beyond the noise, straight) is what
    the single call gives for it, to 1e-13 (relative, or absolute near 0) with the same flags
    and reasons; one calibrated port (2,) for all rows is the same as repeating it."""
    wrist, wrench, port, *_ = pinned_rows(np.linspace(0.1, 0.9, 6),
                                          np.array([3.0, -2.0, 0.0, 1.0, 5.0, -4.0]), np.zeros(6))
    wrench[2, 2] = 0.01  # a moment: the wrist is not pinned
    port[4] = wrist[4, :2] + [0.5, 0.0]  # farther than L
    batch = flexjac.estimate_from_wrench(wrist, wrench, port, 0.355, 1.15)
    assert list(batch.valid) == [True, True, False, True, False, True]
    for i in range(len(wrist)):
        one = flexjac.estimate_from_wrench(wrist[i], wrench[i], port[i], 0.355, 1.15)
        for k, v in _fields(batch).items():
            if k == "model":
                continue
            got = np.asarray(getattr(one, k))
            assert got.shape == np.asarray(v)[i].shape, k
            if got.dtype.kind == "f":
                np.testing.assert_allclose(got, np.asarray(v)[i], rtol=1e-13, atol=1e-13, err_msg=k)
            else:
                assert got == np.asarray(v)[i], k
    same = np.broadcast_to(port[0], port.shape)
    a = flexjac.estimate_from_wrench(wrist, wrench, port[0], 0.355, 1.15)
    b = flexjac.estimate_from_wrench(wrist, wrench, np.ascontiguousarray(same), 0.355, 1.15)
    for k, v in _fields(a).items():
        if np.asarray(v).dtype.kind == "f":
            np.testing.assert_allclose(v, getattr(b, k), rtol=1e-13, atol=1e-13, err_msg=k)
        else:
            assert np.array_equal(np.asarray(v), np.asarray(getattr(b, k))), k


def test_bad_input_is_still_refused_or_flagged():
    """Through the fast path too: a wrench without a port calibration (error naming
    port_position), a moment contradicting the pinned wrist (flagged, J NaN, reason names
    mz_w), non-finite values (error naming the input), an undetermined sensor subset (fuse
    flags it)."""
    wrist, wrench, port, *_ = pinned_rows(np.array([0.5, 0.6]), np.array([2.0, 1.0]), np.zeros(2))
    with pytest.raises(ValueError, match="port_position is required"):
        flexjac.estimate_from_wrench(wrist[0], wrench[0], None, 0.355, 1.15)
    with pytest.raises(ValueError, match="port_position is required"):
        flexjac.estimate_from_wrench(wrist, wrench, None, 0.355, 1.15)
    moment = wrench + [0.0, 0.0, 0.01]
    for est in (flexjac.estimate_from_wrench(wrist[0], moment[0], port[0], 0.355, 1.15),
                flexjac.estimate_from_wrench(wrist, moment, port, 0.355, 1.15)):
        assert not np.any(est.valid) and np.isnan(est.jacobian).all()
        assert all("mz_w" in r and "model='clamped'" in r for r in np.atleast_1d(est.reason))
    bad = wrench.copy()
    bad[1, 0] = np.inf
    with pytest.raises(ValueError, match="wrist_wrench"):
        flexjac.estimate_from_wrench(wrist, bad, port, 0.355, 1.15)
    with pytest.raises(ValueError, match="moment_sd"):
        flexjac.estimate_from_wrench(wrist, wrench, port, 0.355, 1.15, moment_sd=-1.0)
    est = flexjac.fuse(0.355, 1.15, wrist_pose=wrist[0], wrist_wrench=wrench[0])
    assert not est.determined and "pass port_position" in est.reason
