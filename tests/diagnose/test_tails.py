"""Issue 25, situation 4: heavy-tailed tracker noise is reported as noise, not as missing
physics (flexjac.diagnose.tails; docs/diagnose.md, "The verdict").

Promises: the robust likelihood (a 3-variate Student t on the residual whitened by the
declared noise) recovers nu and the scale of t-distributed residuals; Gaussian residuals as
declared are called heavy-tailed at most at the run's alpha; a wider Gaussian (missing
physics that widens every row) and a residual that follows a session variable are not; the
issue's session (t3 noise on every pose column, 1 % of the rows 10 sigma off) ends
`heavy_tailed` with nothing named and the planted rows listed as outliers.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.diagnose import diagnose
from flexjac.diagnose import tails as T
from tests.support.heavy_tails import heavy_session


def _t_d(rng, n: int, nu: float, s: float) -> np.ndarray:
    """Squared norms of 3-variate t draws (scale s, nu dof): s^2 |z|^2 / (chi2_nu / nu)."""
    z = rng.normal(0, 1, (n, 3))
    return s * s * np.sum(z**2, axis=1) / (rng.chisquare(nu, n) / nu)


def test_mahalanobis_is_the_quadratic_form_by_hand_with_the_angle_wrapped():
    """d = r^T C^-1 r per row; an angle residual of 2 pi + 0.1 counts as 0.1."""
    r = np.array([[1.0, 2.0, 2 * np.pi + 0.1]])
    C = np.diag([4.0, 1.0, 0.01])[None]
    assert T.mahalanobis(r, C)[0] == pytest.approx(0.25 + 4.0 + 1.0, rel=1e-9)


def test_the_t_fit_recovers_nu_and_the_scale():
    """Maximum likelihood on 4000 draws of a 3-variate t (nu 3, scale 1.3): nu within 25 %,
    the scale within 5 %; on chi2(3) draws (the declared Gaussian) nu is large and s ~ 1."""
    rng = np.random.default_rng(3)
    nu, s = T.fit_t(_t_d(rng, 4000, 3.0, 1.3))
    assert nu == pytest.approx(3.0, rel=0.25) and s == pytest.approx(1.3, rel=0.05)
    nu, s = T.fit_t(rng.chisquare(3, 4000))
    assert nu > 30 and s == pytest.approx(1.0, rel=0.05)


def _analyse(d: np.ndarray, follows=None) -> dict:
    """analyse() on residuals whose squared norms are d (identity covariance)."""
    r = np.c_[np.sqrt(d), np.zeros((len(d), 2))]
    C = np.broadcast_to(np.eye(3), (len(d), 3, 3))
    return T.analyse(r, C, np.arange(len(d)), 0.01, follows)


def test_declared_gaussian_noise_is_heavy_tailed_at_most_at_alpha():
    """2000 sessions of 120 held-out rows whose residual is the declared Gaussian: the share
    called heavy-tailed is <= alpha (0.01) + 3 binomial sd."""
    rng = np.random.default_rng(5)
    heavy = sum(_analyse(rng.chisquare(3, 120))["heavy_tailed"] for _ in range(2000))
    assert heavy / 2000 <= 0.01 + 3 * np.sqrt(0.01 * 0.99 / 2000)


def test_tails_are_told_apart_from_a_wider_residual_and_from_structure():
    """A t3 residual (scale 1.2) with 1 % of rows 10 sigma off: heavy-tailed, the far rows
    listed (largest first).  A Gaussian 2.5x wider (missing physics in every row): not (nu large).  The
    same t3 residual when it follows insertion depth (p = 1e-9): not."""
    rng = np.random.default_rng(9)
    d = _t_d(rng, 400, 3.0, 1.2)
    d[:4] = 100.0 + rng.uniform(0, 10, 4)
    out = _analyse(d)
    assert out["heavy_tailed"] and set(range(4)) <= set(out["outlier_rows"])
    assert list(d[out["outlier_rows"]]) == sorted(d[out["outlier_rows"]], reverse=True)
    assert not _analyse(6.25 * rng.chisquare(3, 400))["heavy_tailed"]
    follows = {"variable": "depth_m", "quantity": "angle_rad", "rho": 0.4, "p_value": 1e-9}
    structured = _analyse(d, follows)
    assert structured["structured"] and not structured["heavy_tailed"]
    assert "follows depth_m" in structured["why"]


def test_the_issues_heavy_tailed_session_is_reported_as_noise(tmp_path):
    """The issue's case: t3 noise on every pose column (scale the declared sigma), 1 % of the
    rows 10 sigma off.  Nothing is named, the verdict is heavy_tailed (not unexplained), the
    planted rows are listed, the printed report says so."""
    path, planted = heavy_session(tmp_path, 0, 400, 0.01)
    rep = diagnose(path, progress=None, plots=False, draws=200)
    v = rep.summary["verdict"]
    assert v["verdict"] == "heavy_tailed" and rep.named_effects == []
    assert planted <= set(v["noise_tails"]["outlier_rows"])
    assert "NOISE HEAVIER-TAILED THAN DECLARED" in rep.table() and "outlier rows" in rep.table()
