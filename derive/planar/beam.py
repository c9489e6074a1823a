"""Simply supported Euler-Bernoulli beam in model space, eqs. (1)-(3) and (10).

Model space: wrist at x_m = 0, tip at x_m = L, both on the x_m axis; the
port pushes with force F_p at arc length a.  Signs follow eq. (1) exactly:
a positive ``port_force_over_ei`` (F_p/EI, 1/m^2) deflects the beam to -y_m.
"""

from __future__ import annotations

import sympy as sp

from ..proof import require

x_m = sp.Symbol("x_m", real=True)
a = sp.Symbol("a", positive=True)  # port arc length from the wrist, m
L = sp.Symbol("L", positive=True)  # shaft length, m
c = sp.Symbol("c", real=True)  # port_force_over_ei = F_p / EI, 1/m^2


def macaulay(x: sp.Expr, power: int) -> sp.Expr:
    """Singularity bracket <x>^n, eq. (3): 0 for x <= 0, x^n otherwise."""
    return sp.Piecewise((0, x <= 0), (x**power, True))


def deflection(x, a, c, L):
    """y_m(x_m), eq. (1), with b = L - a."""
    b = L - a
    return -c / 6 * (L * b * x * (1 - b**2 / L**2 - x**2 / L**2) + macaulay(x - a, 3))  # eq. (1)


def slope(x, a, c, L):
    """y_m'(x_m), eq. (2)."""
    b = L - a
    return -c / 6 * (L * b * (1 - b**2 / L**2 - 3 * x**2 / L**2) + 3 * macaulay(x - a, 2))  # eq. (2)


def port_deflection(a, c, L):
    """y_m(a) in closed form, eq. (10)."""
    return -c * a**2 * (a - L) ** 2 / (3 * L)  # eq. (10)


def wrist_slope(a, c, L):
    """y_m'(0): eq. (2) at x_m = 0 (no bracket term)."""
    b = L - a
    return -c / 6 * L * b * (1 - b**2 / L**2)  # eq. (2), x_m = 0


def tip_slope(a, c, L):
    """y_m'(L): eq. (2) at x_m = L (bracket term active, L > a)."""
    b = L - a
    return -c / 6 * (L * b * (1 - b**2 / L**2 - 3) + 3 * b**2)  # eq. (2), x_m = L


def port_force_from_tip_force(tip_force_over_ei, a, L):
    """Moment balance about the wrist: F_t L = F_p a, so F_p/EI = (F_t/EI) L / a."""
    return tip_force_over_ei * L / a


def check() -> list[str]:
    """Symbolic facts of this module, proven with SymPy; returns them as text."""
    # With a, b > 0 and L = a + b SymPy can resolve the bracket at x_m = L.
    aa, bb = sp.symbols("a b", positive=True)
    LL = aa + bb
    facts = []
    require(sp.simplify(deflection(aa, aa, c, LL) - port_deflection(aa, c, LL)) == 0,
            "sp.simplify(deflection(aa, aa, c, LL) - port_deflection(aa, c, LL)) == 0")
    facts.append("eq. (10) is eq. (1) at x_m = a")
    for x_side in (aa / 2, aa + bb / 2):  # one point each side of the port
        d1 = sp.diff(deflection(x_m, aa, c, LL), x_m).subs(x_m, x_side)
        require(sp.simplify(d1 - slope(x_side, aa, c, LL)) == 0,
                "sp.simplify(d1 - slope(x_side, aa, c, LL)) == 0")
    facts.append("eq. (2) is d/dx_m of eq. (1) on both sides of the port")
    require(sp.simplify(deflection(0, aa, c, LL)) == 0,
            "sp.simplify(deflection(0, aa, c, LL)) == 0")
    require(sp.simplify(deflection(LL, aa, c, LL)) == 0,
            "sp.simplify(deflection(LL, aa, c, LL)) == 0")
    facts.append("y_m(0) = y_m(L) = 0 (simply supported)")
    require(sp.simplify(slope(0, aa, c, LL) - wrist_slope(aa, c, LL)) == 0,
            "sp.simplify(slope(0, aa, c, LL) - wrist_slope(aa, c, LL)) == 0")
    require(sp.simplify(slope(LL, aa, c, LL) - tip_slope(aa, c, LL)) == 0,
            "sp.simplify(slope(LL, aa, c, LL) - tip_slope(aa, c, LL)) == 0")
    facts.append("closed-form end slopes match eq. (2)")
    return facts
