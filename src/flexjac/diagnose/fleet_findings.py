"""Sessions unlike the rest of the fleet: findings of the fleet report (docs/diagnose.md, "Many
sessions"), each naming the session.

- **An effect named in one session only** (or, in a larger fleet, in at most ``RARE_SHARE``
  of the diagnosed sessions), among at least ``MIN_FLEET`` diagnosed sessions: a fault of that
  session (a loose tracker, a bumped sensor) or a false name, either worth a look.
- **A parameter outside the fleet's spread**: for each fitted parameter named in at least
  ``MIN_POINTS`` sessions, each session's value against the straight line (value against the
  session's time) fitted to the *other* sessions: the externally studentized residual
  t_i = r_i / (s_(i) sqrt(1 - h_ii)), Student t with n - 3 degrees of freedom when the values
  scatter normally about a line (n - 2 about a constant, when fewer than 3 distinct times);
  outside when its two-sided p-value is below ``FLEET_ALPHA`` / n (Bonferroni over the
  sessions: a fleet without an odd session has a finding with probability <= FLEET_ALPHA).
  A drifting parameter (the fleet's trend) is the line, so a drift is not an outlier.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import t as student_t

#: The fewest diagnosed sessions for "named in one session only" to mean anything.
MIN_FLEET = 4
#: An effect named in at most this share of the diagnosed sessions (and at least one) is rare.
RARE_SHARE = 0.05
#: The fewest sessions with a parameter for its outlier test (n - 3 >= 2 degrees of freedom).
MIN_POINTS = 5
#: The chance, per parameter, that a fleet with no odd session gets an outlier finding.
FLEET_ALPHA = 0.01


def rare_effects(diagnosed: list[dict]) -> list[dict]:
    """Effects named in at least one and at most max(1, RARE_SHARE n) of the n diagnosed
    sessions (n >= MIN_FLEET): [{"effect", "sessions": [names], "values", "of"}]."""
    n = len(diagnosed)
    if n < MIN_FLEET:
        return []
    limit = max(1, math.floor(RARE_SHARE * n))
    names: dict[str, list[dict]] = {}
    for s in diagnosed:
        for e in s["named_effects"]:
            names.setdefault(e, []).append(s)
    return [{"effect": e, "sessions": [s["name"] for s in found], "of": n,
             "values": [s["fitted_values"].get(e) for s in found]}
            for e, found in names.items() if len(found) <= limit]


def studentized(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, int]:
    """Externally studentized residuals of y (n,) about a straight line in x (a constant when x
    has fewer than 3 distinct values) and their degrees of freedom (n - p - 1)."""
    X = np.c_[np.ones(len(y)), x - x.mean()] if len(np.unique(x)) >= 3 else np.ones((len(y), 1))
    n, p = X.shape
    H = X @ np.linalg.pinv(X)
    h = np.clip(np.diag(H), 0.0, 1.0 - 1e-12)
    r = y - H @ y
    sse = float(r @ r)
    dof = n - p - 1
    # s_(i)^2: the scatter of the others, sse less row i's share, r_i^2 / (1 - h_i)
    s2 = np.maximum((sse - r**2 / (1 - h)) / dof, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = r / np.sqrt(s2 * (1 - h))
    return t, dof


def outliers(trends: dict) -> list[dict]:
    """The sessions whose parameter lies outside the fleet's spread (module docstring), per
    parameter of the fleet's ``trends`` (fleet_report._trend_of: points with name, x, value)."""
    found = []
    for name, trend in trends.items():
        pts = [p for p in trend["points"] if p["x"] is not None and math.isfinite(p["value"])]
        if len(pts) < MIN_POINTS:
            continue
        x = np.array([p["x"] for p in pts], float)
        y = np.array([p["value"] for p in pts], float)
        t, dof = studentized(x, y)
        if dof < 1:
            continue
        p_two = 2 * student_t.sf(np.abs(np.nan_to_num(t, nan=0.0, posinf=np.inf)), dof)
        level = FLEET_ALPHA / len(pts)
        for i in np.flatnonzero(p_two < level):
            others = np.delete(y, i)
            found.append({"parameter": name, "session": pts[i]["name"], "value": float(y[i]),
                          "unit": trend["unit"], "t": float(t[i]), "dof": dof,
                          "p_value": float(p_two[i]), "level": level,
                          "fleet_median": float(np.median(others)),
                          "fleet_range": [float(others.min()), float(others.max())]})
    return found


def sentences(rare: list[dict], odd: list[dict]) -> list[str]:
    """The fleet report's finding lines for both kinds, each naming the session(s)."""
    lines = []
    for r in rare:
        who = ", ".join(r["sessions"])
        lines.append(f"{r['effect']} named in {who} only ({len(r['sessions'])} of {r['of']} "
                     "sessions): unlike the rest of the fleet")
    for o in odd:
        unit = "" if o["unit"] in ("", "-") else f" {o['unit']}"
        lo, hi = o["fleet_range"]
        lines.append(f"{o['session']}: {o['parameter']} = {o['value']:.4g}{unit} is outside the "
                     f"fleet's spread (the others {lo:.4g} to {hi:.4g}{unit} about their line; "
                     f"studentized residual {o['t']:.3g}, p = {o['p_value']:.2g} < "
                     f"{o['level']:.2g})")
    return lines
