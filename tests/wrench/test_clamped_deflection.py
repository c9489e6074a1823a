"""User promise: ``estimate_from_wrench(model='clamped')`` gives every field of WrenchEstimate as
documented, ``port_deflection`` included: the clamp frame's y(a), the shaft's deflection at the
port, m.  It was NaN on every valid row.  Checked against an independent computation of the
clamped shaft: its curvature from statics (kappa(s) = M(s)/EI, the clamp at s = 0, the port
load -F_p at a, the tip load F_t at L) integrated twice numerically from y(0) = y'(0) = 0; the
port and the wrench the sensors would read are made from that shape and those loads."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac

L, EI = 0.355, 1.15


def _y_at_port(a: float, c: float, c_t: float) -> float:
    """y(a) = int_0^a (a - s) kappa(s) ds with kappa(s) = c_t (L - s) - c (a - s) for s < a."""
    s = np.linspace(0.0, a, 20001)
    kappa = c_t * (L - s) - c * (a - s)
    f = (a - s) * kappa
    return float(np.sum((f[1:] + f[:-1]) * np.diff(s)) / 2)


def _sensors(x_w, y_w, theta_w, a, c, c_t, f_ax=0.3):
    """wrist pose, wrist wrench (fx, fy, mz) and port of a clamped shaft in static balance."""
    t, n = np.array([np.cos(theta_w), np.sin(theta_w)]), np.array([-np.sin(theta_w), np.cos(theta_w)])
    y_a = _y_at_port(a, c, c_t)
    port = np.array([x_w, y_w]) + a * t + y_a * n
    F_p, F_t = c * EI, c_t * EI
    R_w = F_p - F_t  # force balance along n
    m_z = a * F_p - L * F_t  # moment balance about the wrist
    force = R_w * n - f_ax * t
    return np.array([x_w, y_w, theta_w]), np.r_[force, m_z], port, y_a


TRUTH = [(0.01, -0.02, 0.4, 0.2, 5.0, 2.0), (0.03, 0.01, -1.0, 0.1, -3.0, 0.5),
         (-0.02, 0.0, 2.0, 0.3, 2.0, -1.0), (0.0, 0.0, 0.0, 0.15, 0.0, 0.0)]


@pytest.mark.parametrize("truth", TRUTH)
def test_clamped_port_deflection_is_the_shape_at_the_port(truth):
    wrist, wrench, port, y_a = _sensors(*truth)
    est = flexjac.estimate_from_wrench(wrist, wrench, port, L, EI, model="clamped")
    assert bool(est.valid), est.reason
    assert np.isfinite(est.port_deflection)
    np.testing.assert_allclose(est.port_deflection, y_a, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(est.port_arc_length, truth[3], rtol=1e-12)


def test_clamped_batch_has_the_same_deflection_as_each_row():
    rows = [_sensors(*t) for t in TRUTH]
    wrist, wrench, port = (np.array([r[k] for r in rows]) for k in range(3))
    est = flexjac.estimate_from_wrench(wrist, wrench, port, L, EI, model="clamped")
    assert est.valid.all()
    np.testing.assert_allclose(est.port_deflection, [r[3] for r in rows], rtol=1e-8, atol=1e-12)
    for k in range(len(rows)):
        one = flexjac.estimate_from_wrench(wrist[k], wrench[k], port[k], L, EI, model="clamped")
        assert one.port_deflection == est.port_deflection[k]
