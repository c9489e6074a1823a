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

from derive import beam, forward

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
    assert not jac.has(sp.Derivative), "implicit derivative left over"
    return jac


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
