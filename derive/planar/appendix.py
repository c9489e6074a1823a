"""The appendix Jacobian as printed, its corrected reading, and the check.

As printed, with gamma = atan(y_m(a)/a), dX = x_p - x_w, dY = y_p - y_w,
L_meas = |p_p - p_w|:

    J11 = 1 + L sin(gamma - phi) ( dY/L_meas^2 + dX (temp2 - temp1)/temp3)
    J12 =     L sin(gamma - phi) (-dX/L_meas^2 + dY (temp2 - temp1)/temp3)
    J21 =   - L cos(gamma - phi) (-dY/L_meas^2 + dX (temp1 - temp2)/temp3)
    J22 = 1 - L cos(gamma - phi) ( dX/L_meas^2 + dY (temp1 - temp2)/temp3)
    temp1 = 3 L y_m(a);  temp2 = (2a - L) temp1
    temp3 = (3 L a + temp2 y_m(a)) (a^2 + y_m(a)^2)

temp2 - temp1 subtracts m^2 from m^3 and temp3 adds m^2 to m^4, so the
printed temps cannot be right.  The derivation in :mod:`derive.planar.jacobian`
gives the same four-entry structure with phi read as the wrist-to-port
angle psi = atan2(dY, dX) (not the chord angle of eq. 9) and with

    (temp2 - temp1)/temp3  ->  a (temp2 + a temp1) / ((3 L a^2 (a - L) + 2 temp2 y_m(a)) (a^2 + y_m(a)^2))

which is dgamma/da * da/dd / d for F_p/EI held fixed.  :func:`write_report`
measures all of this and writes docs/appendix-check.md.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import sympy as sp

from ..proof import require
from . import beam, forward, jacobian

x_w, y_w, x_p, y_p = forward.x_w, forward.y_w, forward.x_p, forward.y_p
L, a, c = beam.L, beam.a, beam.c
Y = beam.port_deflection(a, c, L)  # y_m(a), eq. (10)
dX, dY = x_p - x_w, y_p - y_w
L_meas2 = dX**2 + dY**2
psi = sp.atan2(dY, dX)  # wrist-to-port angle
gamma = sp.atan(Y / a)
chord = psi - gamma  # eq. (7): the chord angle, the phi of eq. (9)


def appendix_matrix(phi, ratio_12, ratio_21):
    """The appendix's four entries for a reading of phi and of the temp ratio."""
    s, co = sp.sin(gamma - phi), sp.cos(gamma - phi)
    return sp.Matrix([
        [1 + L * s * (dY / L_meas2 + dX * ratio_12), L * s * (-dX / L_meas2 + dY * ratio_12)],
        [-L * co * (-dY / L_meas2 + dX * ratio_21), 1 - L * co * (dX / L_meas2 + dY * ratio_21)],
    ])


def printed_temps():
    temp1 = 3 * L * Y
    temp2 = (2 * a - L) * temp1
    temp3 = (3 * L * a + temp2 * Y) * (a**2 + Y**2)
    return temp1, temp2, temp3


def printed(phi=chord) -> sp.Matrix:
    """The appendix verbatim; phi defaults to the chord angle of eq. (9)."""
    t1, t2, t3 = printed_temps()
    return appendix_matrix(phi, (t2 - t1) / t3, (t1 - t2) / t3)


def corrected() -> sp.Matrix:
    """The corrected reading: phi is psi, and the temp ratio is dgamma/da da/dd / d."""
    t1, t2, _ = printed_temps()
    ratio = a * (t2 + a * t1) / ((3 * L * a**2 * (a - L) + 2 * t2 * Y) * (a**2 + Y**2))
    return appendix_matrix(psi, ratio, -ratio)


def random_cases(n: int, seed: int = 5):
    """(inputs dict) of bent configurations satisfying eq. (18), in the paper's regime."""
    rng = random.Random(seed)
    g = sp.lambdify((a, c, L, sp.Symbol("d2")), forward.residual_eq18(a, c, sp.Symbol("d2"), L, "port"))
    cases = []
    while len(cases) < n:
        Lv = rng.uniform(0.2, 0.6)
        dv = rng.uniform(0.15, 0.85) * Lv
        cv = rng.choice([-1, 1]) * rng.uniform(0.5, 10.0)
        lo, hi = 1e-9, dv  # g(lo) < 0 <= g(hi): bisect to the physical root
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if g(mid, cv, Lv, dv**2) < 0 else (lo, mid)
        ang = rng.uniform(-math.pi, math.pi)
        xw, yw = rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)
        cases.append({x_w: xw, y_w: yw, x_p: xw + dv * math.cos(ang), y_p: yw + dv * math.sin(ang),
                      a: 0.5 * (lo + hi), c: cv, L: Lv})
    return cases


def _max_rel(Ja, Jb, cases, entry=None):
    """max over cases of |Ja - Jb| / max|Jb| (per entry if given)."""
    worst = 0.0
    fa = sp.lambdify(list(cases[0]), Ja)
    fb = sp.lambdify(list(cases[0]), Jb)
    for case in cases:
        va = [[float(v) for v in row] for row in fa(*case.values())]
        vb = [[float(v) for v in row] for row in fb(*case.values())]
        scale = max(abs(v) for row in vb for v in row)
        idx = [entry] if entry is not None else [(i, j) for i in range(2) for j in range(2)]
        for i, j in idx:
            worst = max(worst, abs(va[i][j] - vb[i][j]) / scale)
    return worst


def measure(n: int = 200) -> dict:
    """The numbers docs/appendix-check.md reports (all against the derivation)."""
    cases = random_cases(n)
    J = jacobian.flexion_jacobian("port")
    Jt = jacobian.flexion_jacobian("tip").subs(forward.tip_force_over_ei, c * a / L)
    lever = jacobian.lever_jacobian()
    t1, t2, t3 = printed_temps()
    # The ratio the derivation implies: dgamma/da * da/dd / d (eq. 18 implicit).
    K_derived = sp.simplify((a * sp.diff(Y, a) - Y) / ((a + Y * sp.diff(Y, a)) * (a**2 + Y**2)))
    out = {
        "cases": n,
        "corrected_vs_derived": _max_rel(corrected(), J, cases),
        "printed_chord_phi_vs_derived": _max_rel(printed(chord), J, cases),
        "printed_psi_phi_vs_derived": _max_rel(printed(psi), J, cases),
        "printed_psi_phi_vs_lever": _max_rel(printed(psi), lever, cases),
        "lever_vs_derived": _max_rel(lever, J, cases),
        "tip_force_held_vs_derived": _max_rel(Jt, J, cases),
        "corrected_chord_phi_vs_derived": _max_rel(
            appendix_matrix(chord, *[s * corrected_ratio() for s in (1, -1)]), J, cases),
    }
    ratio_printed = sp.lambdify(list(cases[0]), (t2 - t1) / t3)
    ratio_true = sp.lambdify(list(cases[0]), K_derived)
    rel = [abs(ratio_printed(*cs.values()) / ratio_true(*cs.values())) for cs in cases]
    out["printed_ratio_over_derived_ratio"] = (min(rel), sorted(rel)[len(rel) // 2], max(rel))
    require(sp.simplify(K_derived - corrected_ratio()) == 0,
            "sp.simplify(K_derived - corrected_ratio()) == 0")
    out["corrected_ratio_is_derived_symbolically"] = True
    return out


def corrected_ratio():
    t1, t2, _ = printed_temps()
    return a * (t2 + a * t1) / ((3 * L * a**2 * (a - L) + 2 * t2 * Y) * (a**2 + Y**2))


REPORT = Path(__file__).resolve().parents[2] / "docs" / "appendix-check.md"


def write_report(path: Path = REPORT) -> dict:
    m = measure()
    lo, med, hi = m["printed_ratio_over_derived_ratio"]
    text = f"""# The appendix Jacobian, checked against the derivation

Generated by `python -m derive` from `derive/planar/appendix.py` (do not edit).
All numbers: the largest entry error of the 2x2 Jacobian relative to its
largest entry, max over {m['cases']} random bent configurations that satisfy
eq. (18) (L in [0.2, 0.6] m, d/L in [0.15, 0.85], |F_p/EI| in [0.5, 10] 1/m^2).
The reference is `derive/planar/jacobian.py`: eq. (5) differentiated with the port
and F_p/EI fixed and a following eq. (18) (implicit differentiation).

## What agrees
- The structure: each entry is the lever term (1 or 0) plus
  L sin or L cos of (gamma - phi) times (the wrist-to-port direction term
  +-dX/L_meas^2, +-dY/L_meas^2, exactly as printed) plus a term in the temps.
- The direction terms dY/L_meas^2, -dX/L_meas^2 and the prefactors
  L sin(gamma - phi), -L cos(gamma - phi) agree with the derivation,
  provided phi is read as the wrist-to-port angle psi (next section).

## The two meanings of phi
In eq. (9) phi is the chord angle, atan((y_t - y_w)/(x_t - x_w)); eq. (7)
writes the same angle as psi - gamma with psi = atan((y_p - y_w)/(x_p - x_w)).
The appendix's sin(gamma - phi) is right only if its phi is psi: then
sin(gamma - psi) = -sin(chord). Read with the chord angle of eq. (9) the
appendix (even with corrected temps) is off by
{m['corrected_chord_phi_vs_derived']:.3g} (it uses the angle 2 gamma - psi).

## What differs, and by how much
- temp2 - temp1 = 3 L y_m(a) (2a - L - 1) and temp3 = 3 L (a + (2a - L) y_m(a)^2)(a^2 + y_m(a)^2)
  add quantities of different units; the printed ratio (temp2 - temp1)/temp3
  is between {lo:.3g} and {hi:.3g} times the derived one (median {med:.3g}).
- The appendix verbatim, phi = chord angle (eq. 9): {m['printed_chord_phi_vs_derived']:.3g}.
- The appendix verbatim, phi = psi: {m['printed_psi_phi_vs_derived']:.3g}.
- For scale: the lever Jacobian (eq. 17) against the derived one: {m['lever_vs_derived']:.3g};
  the appendix verbatim (phi = psi) against the lever: {m['printed_psi_phi_vs_lever']:.3g}.
- For scale: holding F_t/EI instead of F_p/EI fixed: {m['tip_force_held_vs_derived']:.3g}.

## The corrected reading
With phi = psi (the wrist-to-port angle) and

    (temp2 - temp1)/temp3  ->  a (temp2 + a temp1) / ((3 L a^2 (a - L) + 2 temp2 y_m(a)) (a^2 + y_m(a)^2))
    (temp1 - temp2)/temp3  ->  minus the same

(temp1 = 3 L y_m(a) and temp2 = (2a - L) temp1 as printed) the appendix
agrees with the derivation to {m['corrected_vs_derived']:.3g}, and SymPy proves the
corrected ratio identical to the derived d(gamma)/da * (da/dd) / d (eq. 18 differentiated
implicitly, F_p/EI fixed). Its units are consistent: the numerator is m^4, the
denominator m^4 * m^2, so the ratio is 1/m^2 like the direction terms dX/L_meas^2.

## Also noted
- Eq. (17) as printed omits the wrist offset; the lever tip is
  p_t = p_w + L (p_p - p_w)/|p_p - p_w| (derive/planar/jacobian.py).
- Tan^-1 in eqs. (7) and (9) is implemented quadrant-safe (atan2).
- `tests/planar/test_appendix.py` holds the same facts.
"""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return m


if __name__ == "__main__":
    import json

    print(json.dumps(write_report(), indent=1, default=str))
