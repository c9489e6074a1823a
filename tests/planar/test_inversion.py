"""Paper fact: eqs. (8)-(14) invert the beam model, eq. (1) — the endpoint poses
determine the port arc length a, the normalized port force F_p/EI and the port."""

import numpy as np

import flexjac


def test_inversion_recovers_port_force_and_location(bent):
    """Poses made by the forward model (eqs. 6, 7, 18) give back a, F_p/EI and the
    port to 1e-9 relative (issue 2: 'The inversion recovers ... to 1e-9 relative')."""
    est = flexjac.estimate(bent["wrist_pose"], bent["tip_pose"], bent["length"])
    assert est.valid.all()
    np.testing.assert_allclose(est.port_arc_length, bent["port_arc_length"], rtol=1e-9)
    np.testing.assert_allclose(est.port_force_over_ei, bent["port_force_over_ei"], rtol=1e-9)
    err = np.hypot(*(est.port_position - bent["port"]).T)
    assert err.max() <= 1e-9 * bent["length"]


def test_estimate_single_configuration_has_scalar_fields(bent):
    """API promise: one configuration in, scalars and (2,) out; no batch axis."""
    est = flexjac.estimate(bent["wrist_pose"][0], bent["tip_pose"][0], bent["length"])
    assert np.ndim(est.port_arc_length) == 0 and est.port_position.shape == (2,)
    assert bool(est.valid) and est.reason == ""


def test_port_deflection_sign_follows_eq1(bent):
    """Eq. (1)/(10) signs: a positive F_p/EI deflects the port to -y_m."""
    est = flexjac.estimate(bent["wrist_pose"], bent["tip_pose"], bent["length"])
    assert (np.sign(est.port_deflection) == -np.sign(est.port_force_over_ei)).all()


def test_estimate_flags_straight_shaft_and_port_outside():
    """A straight shaft (equal end slopes, eq. 12 is 0/0) and a port estimate
    outside (0, L) are reported as not valid, with a reason, not as NaN."""
    L = 0.355
    straight = flexjac.estimate([0, 0, 0.0], [L, 0, 0.0], L)
    assert not straight.valid and "straight" in straight.reason
    outside = flexjac.estimate([0, 0, 0.0], [L, 0, 0.01], L)  # a = 2L by eq. (12)
    assert not outside.valid and "outside" in outside.reason
