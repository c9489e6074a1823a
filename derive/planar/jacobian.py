"""Jacobians of the tip position with respect to the wrist position.

Frame and ordering: world frame; J[i, j] = d p_t[i] / d p_w[j] with
p = (x, y), i.e. eq. (5) row by row.

- Flexion Jacobian (eq. 5 with eqs. 6, 7, 10, 18): the port p_p is fixed,
  the force is held fixed during an infinitesimal wrist motion (F_p/EI, the
  paper's assumption, or F_t/EI for comparison), and the port arc length a
  follows eq. (18).  a(d) is differentiated implicitly, so the result is a
  closed form in (p_w, p_p, a, force, L) valid wherever eq. (18) holds.
- Lever Jacobian (eq. 17 substituted into eq. 5): a rigid shaft pivoting
  about the port.  As printed, eq. (17) omits the wrist offset; the tip is
  p_t = p_w + L (p_p - p_w) / |p_p - p_w|.
- Motion error (eqs. 15-16): ||I - J Jhat^-1||_2 in closed form for 2x2.
"""

from __future__ import annotations

import sympy as sp

from ..proof import require
from . import beam, forward

x_w, y_w, x_p, y_p = forward.x_w, forward.y_w, forward.x_p, forward.y_p
L, a = beam.L, beam.a


def flexion_jacobian(held: str = "port") -> sp.Matrix:
    """J_i (2x2) with the port and the given force fixed, a from eq. (18)."""
    force = beam.c if held == "port" else forward.tip_force_over_ei
    dx, dy = x_p - x_w, y_p - y_w
    dist = sp.sqrt(dx**2 + dy**2)
    a_of_w = sp.Function("a")(x_w, y_w)  # a depends on the wrist through d only
    y_a = forward.deflection_at_port(a_of_w, force, L, held)
    phi = sp.atan2(dy, dx) - sp.atan2(y_a, a_of_w)  # eq. (7)
    tip = sp.Matrix([x_w + L * sp.cos(phi), y_w + L * sp.sin(phi)])  # eq. (6)
    jac = tip.jacobian([x_w, y_w])  # eq. (5)
    # Implicit differentiation of eq. (18), G(a, d) = a^2 + y_m(a)^2 - d^2 = 0.
    dd = sp.Symbol("d", positive=True)
    G = forward.residual_eq18(a, force, dd**2, L, held)
    da_dd = (-sp.diff(G, dd) / sp.diff(G, a)).subs(dd, dist)
    chain = {sp.Derivative(a_of_w, w): da_dd * sp.diff(dist, w) for w in (x_w, y_w)}
    jac = jac.subs(chain).subs(a_of_w, a)
    require(not jac.has(sp.Derivative), "implicit derivative left over")
    return jac


def compact_flexion_jacobian(t_x, t_y, a, y_a, dy_a, L) -> sp.Matrix:
    """The same J_i in the few quantities the pipeline has at hand (and far fewer operations).

    With the chord direction t = (cos phi, sin phi), n = (-sin phi, cos phi), the port at
    Delta = p_p - p_w = a t + y_m(a) n (eq. 8) and d^2 = a^2 + y_m(a)^2 (eq. 18), eq. (5)
    differentiated through eqs. (6), (7) and (18) is

        J = I + L n grad(phi)^T,  grad(phi) = (dY/d^2 + dX K, -dX/d^2 + dY K),
        K = dgamma/da * da/dd / d = (a y' - y) / ((a + y y') (a^2 + y^2)),

    y' = dy_m(a)/da with the force held fixed.  :func:`check` proves it equal to
    :func:`flexion_jacobian` (which differentiates the expressions themselves).
    """
    dX = a * t_x - y_a * t_y
    dY = a * t_y + y_a * t_x
    d2 = a**2 + y_a**2
    K = (a * dy_a - y_a) / ((a + y_a * dy_a) * d2)
    grad = sp.Matrix([[dY / d2 + dX * K, -dX / d2 + dY * K]])
    return sp.eye(2) + L * sp.Matrix([-t_y, t_x]) * grad


def check() -> list[str]:
    """The compact form equals the implicit derivation, for both forces held (numerically,
    at random configurations satisfying eq. 18, evaluated in 40 digits)."""
    import random

    rng = random.Random(55)
    facts = []
    for held in ("port", "tip"):
        force = beam.c if held == "port" else forward.tip_force_over_ei
        full = flexion_jacobian(held)
        y = forward.deflection_at_port(a, force, L, held)
        dy = sp.diff(y, a)
        phi = sp.Symbol("phi", real=True)
        compact = compact_flexion_jacobian(sp.cos(phi), sp.sin(phi), a, y, dy, L)
        worst = 0.0
        for _ in range(12):
            vals = {L: rng.uniform(0.2, 0.6), force: rng.uniform(-8, 8), phi: rng.uniform(-3, 3),
                    x_w: rng.uniform(-0.1, 0.1), y_w: rng.uniform(-0.1, 0.1)}
            vals[a] = rng.uniform(0.2, 0.8) * vals[L]
            y_val = y.subs(vals)
            px = vals[x_w] + vals[a] * sp.cos(vals[phi]) - y_val * sp.sin(vals[phi])  # eq. (8)
            py = vals[y_w] + vals[a] * sp.sin(vals[phi]) + y_val * sp.cos(vals[phi])
            at = {**vals, x_p: px, y_p: py}
            A = full.subs(at).evalf(40)
            B = compact.subs(vals).evalf(40)
            worst = max(worst, max(abs(float(A[i] - B[i])) for i in range(4)))
        require(worst < 1e-12,
                f"compact J_i equals eq. (5) differentiated: {(held, worst)}")
        facts.append(f"compact J_i (F_{held[0]}/EI fixed) equals the implicit derivation "
                     f"(max difference {worst:.1e} at 12 random configurations)")
    return facts


def lever_jacobian() -> sp.Matrix:
    """Eq. (17) substituted into eq. (5): p_t = p_w + L (p_p - p_w)/|p_p - p_w|."""
    dx, dy = x_p - x_w, y_p - y_w
    dist = sp.sqrt(dx**2 + dy**2)
    tip = sp.Matrix([x_w + L * dx / dist, y_w + L * dy / dist])  # eq. (17)
    return tip.jacobian([x_w, y_w])  # eq. (5)


def motion_error(j_true: sp.Matrix, j_est: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """(||I - J Jhat^-1||_2, det Jhat), eqs. (15)-(16).

    For a 2x2 G = [[g0, g1], [g2, g3]] the singular values are (p +- q)/2 with
    p = |(g0 + g3, g2 - g1)| and q = |(g0 - g3, g1 + g2)|; the largest,
    (p + q)/2, has no cancellation (unlike the eigenvalues of G^T G).
    """
    det_est = j_est.det()
    inv_est = sp.Matrix([[j_est[1, 1], -j_est[0, 1]], [-j_est[1, 0], j_est[0, 0]]]) / det_est
    G = sp.eye(2) - j_true * inv_est  # eq. (15)
    p = sp.sqrt((G[0, 0] + G[1, 1]) ** 2 + (G[1, 0] - G[0, 1]) ** 2)
    q = sp.sqrt((G[0, 0] - G[1, 1]) ** 2 + (G[0, 1] + G[1, 0]) ** 2)
    return (p + q) / 2, det_est  # eq. (16)
