"""Model parameters from the measured endpoint poses, eqs. (8)-(14).

Inputs are the wrist pose (x_w, y_w, theta_w) and the tip pose
(x_t, y_t, theta_t) in the world frame (m, rad) and the shaft length L.
Outputs: chord angle phi (eq. 9), end slopes (13)-(14), port arc length a
(12), port_force_over_ei F_p/EI (11), port deflection y_m(a) (10) and the
port position in the world (8).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..proof import require
from . import beam

x_w, y_w, theta_w = sp.symbols("x_w y_w theta_w", real=True)
x_t, y_t, theta_t = sp.symbols("x_t y_t theta_t", real=True)
L = beam.L


@dataclass(frozen=True)
class Inversion:
    chord_angle: sp.Expr  # phi, rad, eq. (9)
    wrist_slope: sp.Expr  # y_m'(0), eq. (13)
    tip_slope: sp.Expr  # y_m'(L), eq. (14)
    slope_difference: sp.Expr  # y_m'(L) - y_m'(0): the bending the poses show
    port_arc_length: sp.Expr  # a, m, eq. (12)
    port_force_over_ei: sp.Expr  # F_p/EI, 1/m^2, eq. (11)
    port_deflection: sp.Expr  # y_m(a), m, eq. (10)
    port_x: sp.Expr  # m, world, eq. (8)
    port_y: sp.Expr


def port_arc_length(s0, sL, L):
    return L * (2 * sL + s0) / (sL - s0)  # eq. (12)


def port_force_over_ei(s0, sL, a, L):
    return 2 * (s0 - sL) / (a * (a - L))  # eq. (11), divided by EI


def invert() -> Inversion:
    phi = sp.atan2(y_t - y_w, x_t - x_w)  # eq. (9)
    s0 = sp.tan(theta_w - phi)  # eq. (13)
    sL = sp.tan(theta_t - phi)  # eq. (14)
    a = port_arc_length(s0, sL, L)
    c = port_force_over_ei(s0, sL, a, L)
    y_a = beam.port_deflection(a, c, L)  # eq. (10)
    px = sp.cos(phi) * a - sp.sin(phi) * y_a + x_w  # eq. (8)
    py = sp.sin(phi) * a + sp.cos(phi) * y_a + y_w  # eq. (8)
    return Inversion(phi, s0, sL, sL - s0, a, c, y_a, px, py)


def check() -> list[str]:
    """Eqs. (11)-(12) invert the end slopes of eq. (2) exactly (symbolic proof)."""
    a, c = beam.a, beam.c
    s0 = beam.wrist_slope(a, c, L)
    sL = beam.tip_slope(a, c, L)
    a_rec = port_arc_length(s0, sL, L)
    require(sp.simplify(a_rec - a) == 0,
            "sp.simplify(a_rec - a) == 0")
    c_rec = port_force_over_ei(s0, sL, a, L)
    require(sp.simplify(c_rec - c) == 0,
            "sp.simplify(c_rec - c) == 0")
    return [
        "eq. (12) recovers a from the end slopes of eq. (2), identically in a, F_p/EI, L",
        "eq. (11) recovers F_p/EI from the end slopes of eq. (2), identically",
    ]
