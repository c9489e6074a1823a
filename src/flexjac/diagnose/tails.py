"""Noise heavier-tailed than declared, told apart from missing physics (docs/diagnose.md, "The
verdict"): a robust likelihood of the final model's residuals and the rows it finds out of line.

The final model's plain tip residual r_i (3: x, y, theta) and its covariance C_i under the
declared (or estimated) Gaussian sensor noise give d_i = r_i^T C_i^-1 r_i, chi^2 with 3
degrees of freedom per row when the noise is as declared.  The robust likelihood is a
**Student t** (chosen over Huber: its degrees of freedom nu say *how* heavy the tails are,
and it is a likelihood, so it is compared with the Gaussian's in nats): the whitened residual
W_i r_i is a 3-variate t with scale s (per unit of the declared sigma) and nu, fitted by
maximum likelihood on the held-out rows.

The verdict `unexplained` becomes `heavy_tailed` ("noise heavier-tailed than declared") when
all of:

- the tails are too heavy for the declared noise: more held-out rows beyond the chi^2(3)
  quantile 1 - TAIL_P than Binomial(n_test, TAIL_P) allows at the run's alpha;
- they are a t's, not a wider Gaussian's: the fitted nu <= NU_HEAVY (missing physics that
  widens most rows' residual fits a large nu);
- the bulk is near the declared noise: the t's scale s <= SCALE_MAX (a t3 on every pose
  column, carried through the lever, fits s ~ 1.3);
- the residual follows nothing: the Spearman correlation the report finds largest (of the
  standardized residual with depth, force, shaft angle and time, residuals.correlations)
  has p >= alpha / the number of pairs (Bonferroni): missing physics follows a variable.

Rows whose d_i exceeds the chi^2(3) quantile 1 - alpha / N (Bonferroni over all N rows) are
listed as outliers (0-based row indices of the dataset, file order), whatever the verdict.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import gammaln
from scipy.stats import binom, chi2

from .residuals import QUANTITIES, VARIABLES

#: The per-row tail probability of the tail count (the chi^2(3) quantile 1 - TAIL_P).
TAIL_P = 1e-3
#: A fitted t with more degrees of freedom than this is not heavy-tailed.
NU_HEAVY = 10.0
#: The largest t scale (per unit of the declared sigma) still called "the bulk as declared".
SCALE_MAX = 2.0
#: At most this many outlier rows are listed (all are counted).
MAX_LISTED = 100
DIM = 3


def mahalanobis(residual: np.ndarray, C: np.ndarray) -> np.ndarray:
    """d_i = r_i^T C_i^-1 r_i of (N, 3) residuals and (N, 3, 3) covariances (angles wrapped)."""
    r = np.array(residual, float)
    r[:, 2] = (r[:, 2] + math.pi) % (2 * math.pi) - math.pi
    return np.einsum("ni,ni->n", r, np.linalg.solve(C, r[..., None])[..., 0])


#: The degrees of freedom tried (log-spaced; the fit is profiled over them).
NU_GRID = np.geomspace(0.5, 1e4, 81)
#: Fixed-point (EM) passes of the scale at each nu.
EM_PASSES = 60


def t_nll(d: np.ndarray, nu, s):
    """Negative log-likelihood (nats, up to the whitening's log-determinant, which the Gaussian
    shares) of 3-variate Student t residuals of squared whitened norm d (n,), scale s, nu dof;
    nu and s may be arrays of one shape (then one value each)."""
    k = DIM
    nu, s = np.asarray(nu, float)[..., None], np.asarray(s, float)[..., None]
    per_row = (k * np.log(s) + 0.5 * (nu + k) * np.log1p(d / (nu * s * s))
               - (gammaln(0.5 * (nu + k)) - gammaln(0.5 * nu) - 0.5 * k * np.log(nu * math.pi)))
    return np.sum(per_row, axis=-1)


def gauss_nll(d: np.ndarray) -> float:
    """The same for the declared Gaussian (s = 1, nu = infinity)."""
    return float(0.5 * np.sum(d) + 0.5 * DIM * len(d) * math.log(2 * math.pi))


def fit_t(d: np.ndarray) -> tuple[float, float]:
    """(nu, s) of the maximum-likelihood 3-variate t: for every nu of NU_GRID the scale by the
    EM fixed point s^2 = mean(w d) / 3, w = (nu + 3) / (nu + d / s^2) (each pass raises the
    likelihood), then the nu of the lowest negative log-likelihood."""
    d = np.asarray(d, float)
    nu = NU_GRID[:, None]
    s2 = np.full((len(NU_GRID), 1), max(float(np.mean(d)) / DIM, 1e-300))
    for _ in range(EM_PASSES):
        w = (nu + DIM) / (nu + d / s2)
        s2 = np.mean(w * d, axis=1, keepdims=True) / DIM
    s = np.sqrt(s2[:, 0])
    nll = t_nll(d, NU_GRID, s)
    best = int(np.argmin(nll))
    return float(NU_GRID[best]), float(s[best])


def analyse(residual: np.ndarray, C: np.ndarray, test: np.ndarray, alpha: float,
            follows: dict | None = None) -> dict:
    """The report's ``verdict.noise_tails`` (module docstring): the t fit, the tail count, the
    outlier rows, and ``heavy_tailed`` (the four conditions).  ``follows``: the verdict's
    (residual_correlations' pair of largest |rho|, with its p_value)."""
    d_all = mahalanobis(residual, C)
    ok = np.isfinite(d_all)
    d = d_all[np.intersect1d(test, np.flatnonzero(ok))]
    n = len(d)
    q = float(chi2.isf(TAIL_P, DIM))
    beyond = int(np.sum(d > q))
    p_tail = float(binom.sf(beyond - 1, n, TAIL_P)) if beyond else 1.0
    nu, s = fit_t(d) if n >= 10 else (math.inf, math.nan)
    cut = float(chi2.isf(alpha / max(int(ok.sum()), 1), DIM))
    rows = np.flatnonzero(ok & (d_all > cut))
    rows = rows[np.argsort(-d_all[rows])]
    pairs = len(VARIABLES) * len(QUANTITIES)
    p_follow = float((follows or {}).get("p_value", 1.0))
    structured = p_follow < alpha / pairs
    heavy = bool(n >= 10 and p_tail < alpha and nu <= NU_HEAVY and s <= SCALE_MAX
                 and not structured)
    return {"likelihood": "Student t (3-variate, on the residual whitened by the declared noise)",
            "nu": nu, "scale": s,
            "nll_gain_nats": gauss_nll(d) - float(t_nll(d, nu, s)) if n >= 10 else None,
            "tail_quantile": q, "tail_p": TAIL_P, "rows_beyond": beyond,
            "rows_expected": n * TAIL_P, "tail_p_value": p_tail, "held_out_rows": n,
            "outlier_threshold": cut, "outlier_rows": rows[:MAX_LISTED].tolist(),
            "n_outliers": int(len(rows)), "outlier_d": d_all[rows[:MAX_LISTED]].tolist(),
            "structured": structured, "follows_p_value": p_follow, "heavy_tailed": heavy,
            "why": (f"{beyond} held-out rows beyond the chi2(3) {1 - TAIL_P:.3%} quantile where "
                    f"{n * TAIL_P:.2g} are expected (p = {p_tail:.2g}); Student t fit nu = {nu:.3g}, "
                    f"scale {s:.3g} x the declared noise; the residual "
                    + (f"follows {(follows or {}).get('variable')} (p = {p_follow:.2g})" if structured
                       else "follows no session variable"))}


def sentence(t: dict | None) -> str:
    """One line for the printed report ('' without the analysis)."""
    if not t:
        return ""
    listed = ", ".join(str(r) for r in t["outlier_rows"][:10])
    more = f" and {t['n_outliers'] - 10} more" if t["n_outliers"] > 10 else ""
    head = ("noise heavier-tailed than declared (not missing physics): " if t["heavy_tailed"]
            else "noise tails: ")
    return (head + t["why"] + (f"; outlier rows (0-based, d > {t['outlier_threshold']:.3g}): "
                               f"{listed}{more}" if t["n_outliers"] else "; no outlier row"))
