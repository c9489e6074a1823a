"""User promises of the planar input checks: bad input is a ValueError that names the argument
and says what is wrong, never a NaN or a number from outside the model's domain, never numpy's
or the interpreter's own message (OverflowError, "inhomogeneous shape")."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from tests.support.configurations import bent_configurations

L = 0.355


@pytest.mark.parametrize("a", [0.0, 5e-324, -1e-3, -1.0, L, L * (1 + 1e-15), 1.0, 1e300, -1e300])
@pytest.mark.parametrize("held", ["port", "tip"])
def test_fixed_port_jacobian_refuses_a_outside_the_shaft_or_a_nan_j(a, held):
    """port_arc_length must lie in (0, L) open; where J would not be finite anyway (a within
    rounding of 0) it is refused too, naming port_arc_length."""
    with pytest.raises(ValueError, match="port_arc_length"):
        flexjac.fixed_port_jacobian([0.0, 0.0], [0.1, 0.0], a, L, **{f"{held}_force_over_ei": 1.0})


def test_fixed_port_jacobian_names_the_row_of_a_batch():
    cfg = bent_configurations(5, seed=2)
    a = cfg["port_arc_length"].copy()
    J = flexjac.fixed_port_jacobian(cfg["wrist_pose"][:, :2], cfg["port"], a, L,
                                    port_force_over_ei=cfg["port_force_over_ei"])
    assert np.isfinite(J).all()
    a[3] = -0.1
    with pytest.raises(ValueError, match=r"port_arc_length.*row 3"):
        flexjac.fixed_port_jacobian(cfg["wrist_pose"][:, :2], cfg["port"], a, L,
                                    port_force_over_ei=cfg["port_force_over_ei"])


@pytest.mark.parametrize("workers", [2**31, 2**63, 2**64, 10**30])
@pytest.mark.parametrize("n", [1, 65, 20000])
def test_a_huge_workers_is_a_value_error_naming_it(workers, n):
    cfg = bent_configurations(n, seed=1)
    with pytest.raises(ValueError, match="workers"):
        flexjac.flexion_jacobian(cfg["wrist_pose"], cfg["tip_pose"], L, workers=workers)


@pytest.mark.parametrize("n", [1, 65, 20000])
def test_an_unaligned_float64_batch_is_computed_as_the_aligned_one_bit_for_bit(n):
    """A packed structured array's float64 field (unaligned) is copied once, then computed by
    the same kernel as the aligned C-order array: the same bits (the SIMD loop for a large
    batch, not the scalar path's last-bit differences)."""
    cfg = bent_configurations(n, seed=4)
    rec = np.zeros(n, dtype=np.dtype([("pad", "u1"), ("w", "f8", (3,)), ("t", "f8", (3,))]))
    rec["w"], rec["t"] = cfg["wrist_pose"], cfg["tip_pose"]
    assert not rec["w"].flags.aligned
    for kw in ({}, {"return_info": True}):
        got = flexjac.flexion_jacobian(rec["w"], rec["t"], L, **kw)
        want = flexjac.flexion_jacobian(cfg["wrist_pose"], cfg["tip_pose"], L, **kw)
        g, w = (got[0], want[0]) if kw else (got, want)
        assert g.tobytes() == w.tobytes()
    est = flexjac.estimate(rec["w"], rec["t"], L)
    assert est.port_arc_length.tobytes() == flexjac.estimate(cfg["wrist_pose"], cfg["tip_pose"],
                                                             L).port_arc_length.tobytes()


def test_an_unaligned_row_is_not_refused_with_a_false_message():
    cfg = bent_configurations(1, seed=4)
    rec = np.zeros(1, dtype=np.dtype([("pad", "u1"), ("w", "f8", (3,))]))
    rec["w"] = cfg["wrist_pose"]
    J = flexjac.flexion_jacobian(rec["w"][0], cfg["tip_pose"][0], L)
    assert J.tobytes() == flexjac.flexion_jacobian(cfg["wrist_pose"][0], cfg["tip_pose"][0], L).tobytes()


@pytest.mark.parametrize("kw, name", [
    (dict(wrist_position=[[0.0, 0.0], [0.1]], port_position=[0.1, 0.0], port_force_over_ei=1.0),
     "wrist_position"),
    (dict(wrist_position=[0.0, 0.0], port_position=[[0.1, 0.0], [0.2]], port_force_over_ei=1.0),
     "port_position"),
    (dict(wrist_position=[[0.0, 0.0]] * 2, port_position=[0.1, 0.0], port_force_over_ei=[1.0, [2.0]]),
     "port_force_over_ei"),
    (dict(wrist_position=[[0.0, 0.0]] * 2, port_position=[0.1, 0.0], tip_force_over_ei=[[1.0], 2.0]),
     "tip_force_over_ei"),
])
def test_forward_names_a_ragged_list(kw, name):
    with pytest.raises(ValueError, match=f"{name}.*ragged"):
        flexjac.forward(length=L, **kw)


@pytest.mark.parametrize("value", [True, np.True_, np.array(True), np.complex128(L), L + 0j,
                                   np.array(L + 0j), np.timedelta64(1, "s")])
@pytest.mark.parametrize("n", [1, 65, 20000])
def test_length_that_is_no_real_number_is_refused_on_every_path(value, n):
    """The scalar C path, the SIMD loop of a large batch and the checked path refuse it alike
    (a numpy complex length's imaginary part was dropped, True was 1 m)."""
    cfg = bent_configurations(n, seed=1)
    w, t = (cfg["wrist_pose"], cfg["tip_pose"]) if n > 1 else (cfg["wrist_pose"][0], cfg["tip_pose"][0])
    for kw in ({}, {"return_info": True}):
        with pytest.raises(ValueError, match="length"):
            flexjac.flexion_jacobian(w, t, value, **kw)
    with pytest.raises(ValueError, match="length"):
        flexjac.estimate(w, t, value)
    with pytest.raises(ValueError, match="length"):
        flexjac.lever_jacobian(w[..., :2], w[..., :2] + 0.1, value)
