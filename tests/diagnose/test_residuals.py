"""The residual report of `flexjac diagnose` (flexjac.diagnose.residuals), on rows whose residual
direction is known by construction of the test.

Promise checked (docs/diagnose.md, the module doc): the position residual is resolved in the
shaft frame, t the unit vector from the wrist to the port and n = t rotated by +90 degrees
(world frame, counter-clockwise), as "normal" = n . r and "axial" = t . r, each divided by its
own noise standard deviation sqrt(n^T P n), sqrt(t^T P t) (P the tip position covariance);
every standardized quantity is rank-correlated with the insertion depth |p_t - p_p|, the tip
force, the shaft angle and the sample order.  The rows here have a normal residual growing
with the depth and an axial one growing with the sample order (independent of the depth),
so the report must say "normal follows depth" and "axial follows time" with the values a
rank correlation written out here gives.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.diagnose.candidates import Rows
from flexjac.diagnose.residuals import components, correlations, explanatory


def spearman(x, y) -> float:
    """Spearman's rho without ties: Pearson's correlation of the ranks."""
    rx, ry = np.argsort(np.argsort(x)), np.argsort(np.argsort(y))
    return float(np.corrcoef(rx, ry)[0, 1])


@pytest.fixture(scope="module")
def known():
    """60 rows around a port; depth and sample order independent (shuffled); residual
    r = 2e-4 depth/L n + 1e-6 k t (k the sample index) + 3e-4 (angle), anisotropic noise."""
    rng = np.random.default_rng(5)
    n_rows, length = 60, 0.3
    port = np.array([0.01, -0.02]) + rng.normal(0, 1e-3, (n_rows, 2))
    angle = rng.uniform(0.2, 1.2, n_rows)
    u = np.c_[np.cos(angle), np.sin(angle)]
    wrist_dist = rng.uniform(0.05, 0.25, n_rows)
    depth = rng.permutation(np.linspace(0.02, 0.2, n_rows))
    wrist = np.c_[port - wrist_dist[:, None] * u, angle]
    tip = np.c_[port + depth[:, None] * u, angle]
    force = rng.normal(0, 1.0, (n_rows, 2))
    rows = Rows(wrist, port, force, tip, length, 1.0)
    t, n = u, np.c_[-u[:, 1], u[:, 0]]
    normal = 2e-4 * depth / length
    axial = 1e-6 * np.arange(n_rows)
    residual = np.c_[normal[:, None] * n + axial[:, None] * t, np.full(n_rows, 3e-4)]
    C = np.zeros((n_rows, 3, 3))
    C[:, 0, 0], C[:, 1, 1], C[:, 2, 2] = 4e-8, 1e-8, 1e-6  # sigma_x 2e-4, sigma_y 1e-4 m
    return rows, residual, C, dict(t=t, n=n, normal=normal, axial=axial, depth=depth, angle=angle)


def test_components_are_the_shaft_frame_projections(known):
    """normal = n . r, axial = t . r (m), |position| = |r_xy|, angle unchanged; standardized by
    sqrt(n^T P n), sqrt(t^T P t), sqrt(tr P), sqrt(C_33) per row."""
    rows, residual, C, k = known
    raw = components(residual, rows)
    np.testing.assert_allclose(raw["position_normal_m"], k["normal"], rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(raw["position_axial_m"], k["axial"], rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(raw["position_abs_m"], np.hypot(k["normal"], k["axial"]), rtol=1e-12)
    np.testing.assert_array_equal(raw["angle_rad"], residual[:, 2])
    std = components(residual, rows, C)
    t, n = k["t"], k["n"]
    sig_n = np.sqrt(4e-8 * n[:, 0] ** 2 + 1e-8 * n[:, 1] ** 2)
    sig_t = np.sqrt(4e-8 * t[:, 0] ** 2 + 1e-8 * t[:, 1] ** 2)
    np.testing.assert_allclose(std["position_normal_m"], k["normal"] / sig_n, rtol=1e-9)
    np.testing.assert_allclose(std["position_axial_m"], k["axial"] / sig_t, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(std["position_abs_m"], np.hypot(k["normal"], k["axial"]) / np.sqrt(5e-8),
                               rtol=1e-9)
    np.testing.assert_allclose(std["angle_rad"], 3e-4 / 1e-3, rtol=1e-12)


def test_explanatory_variables(known):
    """Depth |p_t - p_p|, |f_t|, the wrist-to-port direction (rad) and the sample index."""
    rows, _, _, k = known
    v = explanatory(rows)
    np.testing.assert_allclose(v["insertion_depth_m"], k["depth"], rtol=1e-12)
    np.testing.assert_allclose(v["tip_force_n"], np.hypot(*rows.force.T), rtol=1e-12)
    np.testing.assert_allclose(v["shaft_angle_rad"], k["angle"], rtol=1e-9)
    np.testing.assert_array_equal(v["sample_order"], np.arange(len(rows)))


def test_report_says_normal_follows_depth_and_axial_follows_time(known):
    """The correlation table's values are Spearman's rho of the standardized components
    written out here; the normal residual follows the depth, the axial one the time, and the
    pair reported as followed most is the table's largest |rho|."""
    rows, residual, C, k = known
    rep = correlations(residual, rows, C)
    table = rep["spearman"]
    std = components(residual, rows, C)
    variables = explanatory(rows)
    for v in ("insertion_depth_m", "shaft_angle_rad", "sample_order", "tip_force_n"):
        for q in ("position_normal_m", "position_axial_m", "position_abs_m"):
            assert table[v][q] == pytest.approx(spearman(variables[v], std[q]), abs=1e-9), (v, q)
    assert table["insertion_depth_m"]["position_normal_m"] > 0.9
    assert abs(table["insertion_depth_m"]["position_axial_m"]) < 0.5
    assert table["sample_order"]["position_axial_m"] > 0.9
    assert abs(table["sample_order"]["position_normal_m"]) < 0.5
    assert table["insertion_depth_m"]["angle_rad"] == 0.0  # a constant angle residual: no rank
    top = max(((v, q) for v in table for q in table[v]), key=lambda vq: abs(table[vq[0]][vq[1]]))
    assert (rep["follows"]["variable"], rep["follows"]["quantity"]) == top
    assert rep["follows"]["variable"] == "insertion_depth_m"  # normal and |position| follow r
    assert abs(rep["follows"]["rho"]) > 0.9 and rep["standardized"] is True
