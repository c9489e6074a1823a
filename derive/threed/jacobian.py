"""The 3-D Jacobians of the tip with respect to the wrist position, port fixed.

Frame and ordering: world frame; J[i, j] = d p_t[i] / d p_w[j] (3x3); the orientation Jacobian
W[i, j] = omega_t[i] per unit wrist velocity along world axis j (rad/m), omega_t the tip
frame's angular velocity in the world frame (dR_t/dt = [omega_t]x R_t); stacked [J; W] (6x3).

What is held during an infinitesimal wrist motion (the 3-D readings of the planar
derive/planar/jacobian.py): the port p_p, the load direction m in the world (so the transverse load
keeps its world direction), and one force magnitude, F_p/EI (the paper's reading) or F_t/EI
(the tip-force-held reading of the planar Fig. 6 analysis).  a follows eq. (18).

The rotating plane (the paper's Discussion).  A wrist motion along the plane normal b leaves
d = |p_p - p_w| (hence a, by eq. 18) and the force unchanged to first order, so the shape moves
rigidly, about the fixed port: omega x (p_w - p_p) = b.  That gives omega = (b x Delta)/d^2 +
lam Delta/d for any lam: every such axis is a line through the port in the bending plane.  The
held load direction fixes lam: the transverse load direction n = (m - (m.e)e)/|..| must turn
with the shaft as the rigid rotation carries it, which gives omega = (n + mu e)/(a - mu y),
mu = (m.e)/(m.n): **the plane rotates about the line through the port point p_p along the
held load direction m.  For a transverse load (mu = 0: the port force, always normal to the
shaft, and a tip force without axial part, the only reading the poses support since an axial
load does not bend the shaft) that is the line through the port along n, the in-plane normal
to the chord (the port force's line of action), at 1/a rad per metre of out-of-plane wrist
motion.**  The tip then moves by (1 - L/a) along b: a lever about the port with arm a, the
port's arc length, not d.  (lam = 0, the line through the port normal to the
wrist-port line, the torque axis of an out-of-plane wrist force about the port, would turn the
load out of its direction; it gives 1 - L a/d^2 instead: :func:`alternative_out_of_plane_gain`.)

Compact forms (:func:`compact`), with e, n, b the chord, deflection direction and plane normal,
Delta = p_p - p_w = a e + y n (y = y_m(a), eq. 8), d^2 = a^2 + y^2 (eq. 18), y' = dy_m(a)/da
with the force held, K = (a y' - y)/((a + y y') d^2) (derive/planar/jacobian.py):

    g = -(b x Delta)/d^2 + K Delta          (the gradient of the in-plane chord angle)
    J = I + L (n g^T - b b^T / (a - mu y))
    W_reg = b g^T + (n + mu e) b^T / (a - mu y)    (registration only: the paper's reading)
    W = W_reg - b (d beta_t/da) Delta^T / (a + y y')

beta_t = atan(y_m'(L)) with the force held.  The paper's "moving the wrist does not change the
shape" is exact for out-of-plane motion (a is stationary) and for in-plane motion normal to the
wrist-port line; along that line d changes, a follows eq. (18) and the tip slope changes: the
last term, which W_reg omits.
"""

from __future__ import annotations

import functools
import random

import sympy as sp

from ..planar import beam, forward
from ..proof import require
from . import forward as forward3d

L, a, c = beam.L, beam.a, beam.c
P_W, P_P, M = forward3d.P_W, forward3d.P_P, forward3d.M


def skew(v: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def vee(S: sp.Matrix) -> sp.Matrix:
    """The vector of the skew part of S (omega from dR R^T)."""
    return sp.Matrix([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]]) / 2


def held_derivatives(held: str, arc=a, length=L, force=None):
    """(y, dy/da, d beta_t/da) at the port arc length with the given force held."""
    force = forward3d.force_symbol(held) if force is None else force
    y = forward.deflection_at_port(a, force, L, held)
    c_port = forward.port_force_over_ei_of(a, force, L, held)
    beta_t = sp.atan(beam.tip_slope(a, c_port, L))
    sub = {a: arc, L: length}
    return (y.xreplace(sub), sp.diff(y, a).xreplace(sub), sp.diff(beta_t, a).xreplace(sub))


def compact(e, n, b, delta, arc, y, dy, dbeta_t, length, mu=0) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """(J, W_reg, W): the closed forms of the module docstring (column vectors in, 3x3 out).

    ``mu`` = (m.e)/(m.n): the load direction's axial part per unit transverse part (0 for a
    transverse load, the reading the poses support; see the module docstring).
    """
    d2 = arc**2 + y**2  # eq. (18)
    K = (arc * dy - y) / ((arc + y * dy) * d2)
    g = -b.cross(delta) / d2 + K * delta
    arm = arc - mu * y  # out-of-plane lever arm: the plane turns about m through the port
    J = sp.eye(3) + length * (n * g.T - b * b.T / arm)
    W_reg = b * g.T + (n + mu * e) * b.T / arm
    W = W_reg - b * delta.T * dbeta_t / (arc + y * dy)
    return J, W_reg, W


def lever(pw=P_W, pp=P_P, length=L) -> tuple[sp.Matrix, sp.Matrix]:
    """The 3-D lever (eq. 17 in 3-D) about the port: (J, W), a rigid straight shaft."""
    delta = pp - pw
    d = sp.sqrt(delta.dot(delta))
    u = delta / d
    J = sp.eye(3) - length / d * (sp.eye(3) - u * u.T)
    return J, -skew(u) / d


def alternative_out_of_plane_gain(arc, y, length):
    """d p_t.b / d p_w.b if the plane turned about the port's line normal to Delta (lam = 0)."""
    return 1 - length * arc / (arc**2 + y**2)


@functools.cache
def composed(held: str = "port"):
    """(J, W_reg, W) by differentiating derive/threed/forward.py's expressions, a(d) implicit.

    The chain rule through a: d/dp_w = (partial at fixed a) + (partial in a) (da/dd) (dd/dp_w),
    da/dd from eq. (18), G(a, d) = a^2 + y_m(a)^2 - d^2 = 0, differentiated implicitly.
    """
    fw = forward3d.pose(held)
    dd = sp.Symbol("d", positive=True)
    G = forward.residual_eq18(a, forward3d.force_symbol(held), dd**2, L, held)
    delta = P_P - P_W
    dist = sp.sqrt(delta.dot(delta))
    da_dd = (-sp.diff(G, dd) / sp.diff(G, a)).subs(dd, dist)
    grad_a = [da_dd * sp.diff(dist, w) for w in P_W]

    def total(X, j):
        return sp.diff(X, P_W[j]) + sp.diff(X, a) * grad_a[j]

    J = sp.Matrix.hstack(*[total(fw.tip, j) for j in range(3)])
    W_reg = sp.Matrix.hstack(*[vee(total(fw.registration, j) * fw.registration.T) for j in range(3)])
    W = sp.Matrix.hstack(*[vee(total(fw.tip_frame, j) * fw.tip_frame.T) for j in range(3)])
    return J, W_reg, W


@functools.cache
def numeric_compact(held: str = "port"):
    """Float function (pw, pp, m, force, L, a) -> (J, W_reg, W) from :func:`compact`."""
    import numpy as np

    fw = forward3d.pose(held)
    y, dy, dbt = held_derivatives(held)
    mu = M.dot(fw.chord) / M.dot(fw.deflection_direction)
    out = compact(fw.chord, fw.deflection_direction, fw.normal, P_P - P_W, a, y, dy, dbt, L, mu)
    f = sp.lambdify(list(P_W) + list(P_P) + list(M) + [forward3d.force_symbol(held), L, a], list(out))
    return lambda pw, pp, m, force, length, arc: [np.array(X, dtype=float)
                                                  for X in f(*pw, *pp, *m, force, length, arc)]


def check(readings: tuple[str, ...] = ("port", "tip")) -> list[str]:
    """The compact forms equal the differentiated forward model (for ``readings``: the symbolic
    differentiation takes seconds per reading); the rotating-plane line; the straight limit is
    the 3-D lever whatever the (then undefined) plane."""
    import numpy as np

    facts = []
    rng = random.Random(1203)
    for held in readings:
        full = composed(held)
        syms = list(P_W) + list(P_P) + list(M) + [forward3d.force_symbol(held), L, a]
        f_full = sp.lambdify(syms + [forward3d.rho], full, cse=True)
        f_comp = numeric_compact(held)
        worst = 0.0
        for _ in range(8):
            v = forward3d.random_configuration(rng, held)
            args = [v[s] for s in syms]
            A = [np.array(X, dtype=float) for X in f_full(*args, v[forward3d.rho])]
            B = f_comp(args[:3], args[3:6], args[6:9], *args[9:])
            worst = max(worst, max(np.abs(x - y).max() / max(1.0, np.abs(y).max()) for x, y in zip(A, B)))
        require(worst < 1e-11,
                f"compact 3-D Jacobians equal the differentiated forward model: {(held, worst)}")
        facts.append(f"3-D (F_{held[0]}/EI held): J, W_reg and W in closed form equal the forward model "
                     f"differentiated (a(d) implicit), max rel. difference {worst:.1e} at 8 configurations")
    # the rotating-plane line, in model space (e, n, b the axes): omega x (p_w - p_p) = b
    lam, yy, mu, eps = sp.symbols("lambda y mu epsilon", real=True)
    e, n, b = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
    delta = a * e + yy * n
    omega = b.cross(delta) / (a**2 + yy**2) + lam * delta
    require(sp.simplify(omega.cross(-delta) - b) == sp.zeros(3, 1), "every omega moves the wrist along b")
    m = mu * e + n  # the held load direction (any length), mu = m.e / m.n
    e_new = e + eps * omega.cross(e)
    n_new = forward3d.unit(m - m.dot(e_new) * e_new)
    dn = sp.diff(n_new, eps).subs(eps, 0)  # the transverse load direction as the chord turns
    lam_held = sp.solve(sp.simplify((dn - omega.cross(n))[2]), lam)
    require(len(lam_held) == 1, "one rotation keeps the load direction")
    omega_held = sp.simplify(omega.subs(lam, lam_held[0]))
    require(sp.simplify(omega_held - m / (a - mu * yy)) == sp.zeros(3, 1), "omega = m / (a - mu y)")
    require(sp.simplify((dn - omega.cross(n)).subs(lam, lam_held[0])) == sp.zeros(3, 1),
            "the rigid rotation carries n as the held direction does")
    gain = sp.simplify((b + L * omega_held.cross(e)).dot(b))
    require(sp.simplify(gain - (1 - L / (a - mu * yy))) == 0, "out-of-plane tip gain 1 - L/(a - mu y)")
    facts.append("an out-of-plane wrist motion with the port fixed and the load direction m held turns "
                 "the plane about the line through the port along m, at |m|/(a - mu y) per metre "
                 "(mu = m.e/m.n); for a transverse load (mu = 0) about the line through the port along n "
                 "at 1/a per metre; tip gain 1 - L/(a - mu y)")
    # straight limit: at zero force J, W_reg, W are the 3-D lever about the port, for any plane
    th = sp.Symbol("theta", real=True)
    n_t, b_t = sp.cos(th) * n + sp.sin(th) * b, -sp.sin(th) * n + sp.cos(th) * b
    for held in ("port", "tip"):
        y, dy, dbt = held_derivatives(held)
        force = forward3d.force_symbol(held)
        y0, dy0, dbt0 = [sp.simplify(t.subs(force, 0)) for t in (y, dy, dbt)]
        J0, Wr0, W0 = compact(e, n_t, b_t, a * e + y0 * n_t, a, y0, dy0, dbt0, L)
        Jl, Wl = lever(sp.zeros(3, 1), a * e, L)
        require(all(sp.simplify(X - Y) == sp.zeros(3, 3) for X, Y in ((J0, Jl), (Wr0, Wl), (W0, Wl))),
                "straight limit is the 3-D lever")
    facts.append("at zero force J, W_reg and W equal the 3-D lever (J = I - (L/d)(I - u u^T), "
                 "W = -[u]x/d) for every orientation of the bending plane about the chord: the limit "
                 "is continuous although the plane is undefined")
    return facts


@functools.cache
def numeric_from_frame(held: str = "port", exact: bool = False):
    """Float function (e, n, b, delta, a, force, L, mu=0) -> (J, W_reg, W): the closed forms at an
    estimate (derive/threed/inversion.py gives e, n, b, a and F_p/EI; delta = port - p_w).
    ``exact``: in mpmath, rounded once (derive/exact.py: the golden vectors); else numpy."""
    import numpy as np

    from .. import exact as exact_eval

    vecs = [sp.Matrix(sp.symbols(f"{k}_x {k}_y {k}_z", real=True)) for k in ("e", "n", "b", "Delta")]
    mu = sp.Symbol("mu", real=True)
    force = forward3d.force_symbol(held)
    y, dy, dbt = held_derivatives(held)
    out = compact(*vecs, a, y, dy, dbt, L, mu)
    f = (exact_eval.lambdify if exact else sp.lambdify)([s for v in vecs for s in v] + [a, force, L, mu],
                                                         list(out), cse=True)

    def evaluate(e, n, b, delta, arc, force_value, length, mu_value=0.0):
        return [np.array(X, dtype=float) for X in f(*e, *n, *b, *delta, arc, force_value, length, mu_value)]

    return evaluate
