"""Forward model for a fixed port, eqs. (6), (7), (10), (18).

Given the wrist position p_w, the port position p_p (world, m), the shaft
length L and one force, either ``port_force_over_ei`` F_p/EI or
``tip_force_over_ei`` F_t/EI (1/m^2, with F_t L = F_p a), find the port
arc length a from eq. (18), then the tip pose and both end angles.

Which root of eq. (18) is physical.  With d = |p_p - p_w|, eq. (18) reads
g(a) = a^2 + y_m(a)^2 - d^2 = 0, a polynomial of degree 8 (F_p fixed) or 6
(F_t fixed) in a.  g(0) = -d^2 < 0 and g(d) = y_m(d)^2 >= 0, so a root lies
in (0, d]; it is the one that tends to a = d as the force vanishes.  Where
deflections are small (|y_m y_m'| < a, the paper's regime) g' = 2a +
2 y_m y_m' > 0 on (0, L), so that root is the only one in (0, L).  The other
roots are complex, negative, or beyond the tip.  When d >= L the wrist is
farther from the port than the shaft is long; no root lies in (0, L) and
the configuration is refused (``valid`` false in the runtime).

The root is found by a fixed number of Newton steps from the fixed-point
guess a_0 = sqrt(d^2 - y_m(d)^2) <= d; the residual is an output so that
the caller can check convergence.
"""

from __future__ import annotations

import sympy as sp

from ..proof import require
from . import beam

x_w, y_w, x_p, y_p = sp.symbols("x_w y_w x_p y_p", real=True)
L, a, c = beam.L, beam.a, beam.c
tip_force_over_ei = sp.Symbol("c_t", real=True)  # F_t/EI, 1/m^2

NEWTON_STEPS = 8


def deflection_at_port(a, force, L, held: str):
    """y_m(a) with the given force held fixed: 'port' (F_p/EI) or 'tip' (F_t/EI)."""
    if held == "port":
        return beam.port_deflection(a, force, L)  # eq. (10)
    if held == "tip":
        return beam.port_deflection(a, beam.port_force_from_tip_force(force, a, L), L)
    raise ValueError(f"held must be 'port' or 'tip', not {held!r}")


def port_force_over_ei_of(a, force, L, held: str):
    return force if held == "port" else beam.port_force_from_tip_force(force, a, L)


def residual_eq18(a, force, d2, L, held: str):
    """g(a) = a^2 + y_m(a)^2 - |p_p - p_w|^2, eq. (18)."""
    y_a = deflection_at_port(a, force, L, held)
    return a**2 + y_a**2 - d2  # eq. (18)


def pose_from_port(xw, yw, xp, yp, a, c_port, L):
    """Tip pose and wrist angle for a known a and F_p/EI, eqs. (6), (7), (13), (14)."""
    y_a = beam.port_deflection(a, c_port, L)
    phi = sp.atan2(yp - yw, xp - xw) - sp.atan2(y_a, a)  # eq. (7), quadrant-safe
    tip_x = xw + L * sp.cos(phi)  # eq. (6)
    tip_y = yw + L * sp.sin(phi)
    tip_angle = phi + sp.atan(beam.tip_slope(a, c_port, L))  # eq. (14) solved for theta_t
    wrist_angle = phi + sp.atan(beam.wrist_slope(a, c_port, L))  # eq. (13)
    return tip_x, tip_y, tip_angle, wrist_angle


def newton_iteration(force, d2, L, held: str):
    """(initial guess, Newton update in ``a``, residual) for eq. (18), as SymPy expressions.

    The code generator unrolls NEWTON_STEPS updates in CasADi (derive/planar/functions.py);
    unrolling them here would grow the SymPy tree exponentially.
    """
    g = residual_eq18(a, force, d2, L, held)  # eq. (18)
    y_d = deflection_at_port(sp.sqrt(d2), force, L, held)
    # Fixed-point guess, clamped so the square root stays real for large loads.
    guess = sp.sqrt(sp.Max(d2 - y_d**2, d2 / 4))
    return guess, a - g / sp.diff(g, a), g


def check() -> list[str]:
    """Numeric facts about the roots of eq. (18) in the paper's regime."""
    import random

    rng = random.Random(18)
    facts = []
    for held in ("port", "tip"):
        for _ in range(20):
            Lv = rng.uniform(0.1, 1.0)
            dv = rng.uniform(0.05, 0.95) * Lv
            fv = rng.choice([-1, 1]) * rng.uniform(0.1, 10.0)
            poly = sp.Poly(sp.expand(residual_eq18(a, fv, dv**2, Lv, held) * (a if held == "tip" else 1)), a)
            roots = [complex(r) for r in poly.nroots(n=30)]
            inside = [r.real for r in roots if abs(r.imag) < 1e-12 and 0 < r.real < Lv]
            if held == "tip":
                inside = [r for r in inside if r > 1e-12]
            require(len(inside) == 1 and inside[0] <= dv + 1e-15,
                    f"eq. (18) has one root in (0, d]: {(held, Lv, dv, fv, inside)}")
        facts.append(f"eq. (18) with F_{held[0]}/EI fixed has exactly one root in (0, L), and it is <= d "
                     "(20 random small-deflection cases)")
    return facts
