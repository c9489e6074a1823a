"""Stage 3 of the 3-D inversion and the J it feeds, as one straight-line program with ONE division.

derive/threed/inversion.py's stage 3 (e, n, eqs. (13), (14), (12), (11), (10), (8) in the bending
plane) and derive/threed/jacobian3d.compact's J (F_p/EI held) divide by t_w.p, t_t.p, |p|, sL - s0,
2 sL + s0, sL + 2 s0, a, a^2 + y^2 and a + y dy/da: nine divisions, three levels deep once shared
(a chain a single evaluation waits for, and the divider's throughput in the SIMD loop).  All of
them are rational in four dot products of the unnormalized in-plane chord p = c - (c.b) b and
m = b x p (|m| = |p|):

    D0 = t_w.p, N0 = t_w.m, DL = t_t.p, NL = t_t.m        (s0 = N0/D0, sL = NL/DL: eqs. 13-14)
    P = D0 DL,  Delta = NL D0 - N0 DL = (sL - s0) P,
    U1 = 2 NL D0 + N0 DL = (2 sL + s0) P,  U2 = NL D0 + 2 N0 DL = (sL + 2 s0) P,
    V = NL D0 + N0 DL = (sL + s0) P,  W5 = 5 NL D0 + 4 N0 DL,
    Q1 = 9 P^2 + 4 U2^2,  Q2 = 3 P^2 + 8 U2 V.

Then (each identity checked by SymPy in :func:`check_identities`):

    a = L U1 / Delta                                       eq. (12)
    F_p/EI = -2 Delta^3 / (L^2 U1 U2 P)                    eq. (11)
    y_m(a) = 2 L U1 U2 / (3 Delta P)                       eq. (10)
    dy_m/da (F_p/EI held) = 4 V / P
    a^2 + y^2 = L^2 U1^2 Q1 / (9 Delta^2 P^2)              eq. (18)
    a + y dy = L U1 Q2 / (3 Delta P^2),  a dy - y = 2 L U1 W5 / (3 P Delta)

and, with delta = a e + y n and b x delta = a n - y e (e, n, b right-handed),
J = I + L (n g^T - b b^T / a) collapses to three coefficients over one denominator U1 Q1 Q2:

    J = I + C_e n e^T + C_n n n^T - C_b b b^T,
    C_e = 6 Delta P (U2 Q2 + 3 P^2 W5) / (U1 Q1 Q2),
    C_n = 3 Delta P^2 (4 W5 U2 - 3 Q2) / (U1 Q1 Q2),    C_b = Delta / U1 (= L/a).

So the seven reciprocals (of |p|, Delta, P, U1, U2, Q1, Q2) share one division of their product
(Montgomery's trick as a tree: three multiplication levels before the division, three after).
A straight shaft has Delta = U1 = U2 = 0: with ``guard`` those factors enter the product as 1
(so 1/|p|, 1/P and with them e, n and the slope difference stay exact: 0 for a straight shaft)
and their own reciprocals are NaN (a, y, F_p/EI and J are undefined there, as with plain
divisions); the SIMD loop takes ``guard=False`` and rechecks any row whose product is not safely
finite.
"""

from __future__ import annotations

import sympy as sp

from ..planar import beam
from ..proof import require
from . import inversion as inversion3d
from . import jacobian as jacobian3d

#: The names of the program's results the pipeline reads (symbols of the statements).
E_SYM = sp.symbols("e_x e_y e_z", real=True)
N_SYM = sp.symbols("n_x n_y n_z", real=True)
PORT_SYM = sp.symbols("port_x port_y port_z", real=True)


def program(length=None, guard: bool = True, chord=None):
    """(statements, named): the straight-line program over B_SYM, C_HAT, T_W, T_T, P_W and L.

    ``named``: e0..e2, n0..n2 (chord direction and in-plane normal), port0..port2 (eq. 8),
    a, c (F_p/EI), y (port deflection), slope_difference (sL - s0), J (a 3x3 sp.Matrix of the
    F_p/EI-held J in the statement symbols) and prod (the product of the shared denominators,
    for the SIMD loop's range test).  ``chord``: the symbols of the chord (default
    inversion3d.C_HAT); any positive multiple of the unit chord gives the same results (every
    quantity is homogeneous of degree 0 in p)."""
    L = beam.L if length is None else length
    b, ch, tw, tt = (sp.Matrix(v) for v in (inversion3d.B_SYM, chord or inversion3d.C_HAT,
                                            inversion3d.T_W, inversion3d.T_T))
    pw = inversion3d.P_W
    stmts: list[tuple[sp.Symbol, sp.Expr]] = []

    def let(name, expr):
        s_ = sp.Symbol(name, real=True)
        stmts.append((s_, expr))
        return s_

    beta = let("est_beta", b.dot(ch))
    p = sp.Matrix([let(f"est_p{k}", ch[k] - beta * b[k]) for k in range(3)])
    mm = b.cross(p)
    m = sp.Matrix([let(f"est_m{k}", mm[k]) for k in range(3)])
    D0, N0 = let("est_D0", tw.dot(p)), let("est_N0", tw.dot(m))
    DL, NL = let("est_DL", tt.dot(p)), let("est_NL", tt.dot(m))
    root_p = let("est_root_p", sp.sqrt(p.dot(p)))
    x0, xL = let("est_x0", N0 * DL), let("est_xL", NL * D0)
    P = let("est_P", D0 * DL)
    delta_ = let("est_Delta", xL - x0)
    U1 = let("est_U1", 2 * xL + x0)
    U2 = let("est_U2", xL + 2 * x0)
    V = let("est_V", xL + x0)
    W5 = let("est_W5", 5 * xL + 4 * x0)
    Q1 = let("est_Q1", 9 * P**2 + 4 * U2**2)
    Q2 = let("est_Q2", 3 * P**2 + 8 * U2 * V)

    def safe(x):  # the factor as it enters the product: 1 where it is zero
        return let(f"{x}_s", sp.Piecewise((x, sp.Abs(x) > 0), (1, True))) if guard else x

    Ds, U1s, U2s = safe(delta_), safe(U1), safe(U2)
    A, B, C = let("est_A", root_p * Ds), let("est_B", P * U1s), let("est_C", U2s * Q1)
    AB, CQ = let("est_AB", A * B), let("est_CQ", C * Q2)
    prod = let("est_prod", AB * CQ)
    q = let("est_q", 1 / prod)
    inv_AB, inv_CQ = let("est_iAB", q * CQ), let("est_iCQ", q * AB)
    inv_A, inv_B = let("est_iA", inv_AB * B), let("est_iB", inv_AB * A)
    inv_C, inv_Q2 = let("est_iC", inv_CQ * Q2), let("est_iQ2", inv_CQ * C)
    inv_p = let("est_inv_p", inv_A * Ds)
    inv_P = let("est_iP", inv_B * U1s)
    inv_Q1 = let("est_iQ1", inv_C * U2s)

    def undefined_at_zero(name, value, x):  # NaN where the factor is zero (see the docstring)
        return let(name, sp.Piecewise((value, sp.Abs(x) > 0), (sp.nan, True)) if guard else value)

    inv_D = undefined_at_zero("est_iD", inv_A * root_p, delta_)
    inv_U1 = undefined_at_zero("est_iU1", inv_B * P, U1)
    inv_U2 = undefined_at_zero("est_iU2", inv_C * Q1, U2)
    sd = let("est_sd", delta_ * inv_P)  # sL - s0, eqs. (13)-(14)
    a = let("a_v", L * U1 * inv_D)  # eq. (12)
    c = let("c_v", -2 * delta_**3 * inv_U1 * inv_U2 * inv_P / L**2)  # eq. (11)
    y = let("y_v", sp.Rational(2, 3) * L * U1 * U2 * inv_D * inv_P)  # eq. (10)
    cb = let("inv_a_L", delta_ * inv_U1)  # L/a
    e = [let(str(E_SYM[k]), p[k] * inv_p) for k in range(3)]
    n = [let(str(N_SYM[k]), m[k] * inv_p) for k in range(3)]
    port = [let(str(PORT_SYM[k]), pw[k] + a * e[k] + y * n[k]) for k in range(3)]  # eq. (8)
    common = let("j_common", delta_ * P * inv_U1 * inv_Q1 * inv_Q2)
    ce = let("j_ce", 6 * common * (U2 * Q2 + 3 * P**2 * W5))
    cn = let("j_cn", 3 * common * P * (4 * W5 * U2 - 3 * Q2))
    ev, nv, bv = sp.Matrix(e), sp.Matrix(n), b
    J = sp.eye(3) + ce * nv * ev.T + cn * nv * nv.T - cb * bv * bv.T
    named = {"a": a, "c": c, "y": y, "slope_difference": sd, "J": J,
             "prod": prod}
    named.update({f"e{k}": v for k, v in enumerate(e)})
    named.update({f"n{k}": v for k, v in enumerate(n)})
    named.update({f"port{k}": v for k, v in enumerate(port)})
    return stmts, named


def check_identities() -> list[str]:
    """The module docstring's identities, symbolically (SymPy simplify to 0)."""
    L = beam.L
    N0, D0, NL, DL = sp.symbols("N0 D0 NL DL", real=True)
    P, delta_ = D0 * DL, NL * D0 - N0 * DL
    U1, U2, V, W5 = 2 * NL * D0 + N0 * DL, NL * D0 + 2 * N0 * DL, NL * D0 + N0 * DL, 5 * NL * D0 + 4 * N0 * DL
    Q1, Q2 = 9 * P**2 + 4 * U2**2, 3 * P**2 + 8 * U2 * V
    s0, sL = N0 / D0, NL / DL
    d, u1, u2 = sL - s0, 2 * sL + s0, sL + 2 * s0
    a, c, y = L * u1 / d, -2 * d**3 / (L**2 * u1 * u2), 2 * L * u1 * u2 / (3 * d)  # eqs. (12), (11), (10)
    y_h, dy_h, _ = jacobian3d.held_derivatives("port")
    sub = {beam.a: a, jacobian3d.forward3d.force_symbol("port"): c}
    dy = dy_h.xreplace(sub)
    pairs = {"y_m(a) of eqs. (10)-(12)": (y_h.xreplace(sub), y), "a": (a, L * U1 / delta_),
             "F_p/EI": (c, -2 * delta_**3 / (L**2 * U1 * U2 * P)),
             "y": (y, 2 * L * U1 * U2 / (3 * delta_ * P)),
             "dy/da": (dy, 4 * V / P), "a^2 + y^2": (a**2 + y**2, L**2 * U1**2 * Q1 / (9 * delta_**2 * P**2)),
             "a + y dy": (a + y * dy, L * U1 * Q2 / (3 * delta_ * P**2)),
             "a dy - y": (a * dy - y, 2 * L * U1 * W5 / (3 * P * delta_))}
    for what, (lhs, rhs) in pairs.items():
        require(sp.simplify(lhs - rhs) == 0, f"staged3d identity for {what}")
    # J's three coefficients from compact's form in the in-plane frame
    ev, nv, bv = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
    Jc = jacobian3d.compact(ev, nv, bv, a * ev + y * nv, a, y, dy, 0, L)[0]
    C_e = 6 * delta_ * P * (U2 * Q2 + 3 * P**2 * W5) / (U1 * Q1 * Q2)
    C_n = 3 * delta_ * P**2 * (4 * W5 * U2 - 3 * Q2) / (U1 * Q1 * Q2)
    C_b = delta_ / U1
    want = sp.eye(3) + C_e * nv * ev.T + C_n * nv * nv.T - C_b * bv * bv.T
    require(all(sp.simplify(x) == 0 for x in Jc - want), "staged3d: J's three coefficients")
    return [f"staged 3-D estimate and J: {len(pairs)} identities in D0, N0, DL, NL and J = I + C_e n e^T + "
            "C_n n n^T - C_b b b^T equal eqs. (10)-(14), (18) and jacobian3d.compact (SymPy, exact)"]


def check(n: int = 40) -> list[str]:
    """The program equals inversion3d's stage 3 and jacobian3d.compact in float64 on random bent
    planes (relative 1e-12), guarded and unguarded; a straight shaft keeps e, n and sL - s0."""
    import numpy as np

    inv = inversion3d.invert()
    L = beam.L
    ins = list(inversion3d.B_SYM) + list(inversion3d.C_HAT) + list(inversion3d.T_W) \
        + list(inversion3d.T_T) + list(inversion3d.P_W) + [L]
    want = sp.lambdify(ins, [*inv.chord, *inv.deflection_direction, inv.tip_slope - inv.wrist_slope,
                             inv.port_arc_length, inv.port_force_over_ei, inv.port_deflection, *inv.port])
    es, ns, bs, ds = (sp.Matrix(sp.symbols(f"{k}0:3", real=True)) for k in "ENBD")
    A, Y, DY = sp.symbols("A Y DY", real=True)
    J_ref = sp.lambdify([*es, *ns, *bs, *ds, A, Y, DY, L],
                        jacobian3d.compact(es, ns, bs, ds, A, Y, DY, 0, L)[0])
    keys = ["e0", "e1", "e2", "n0", "n1", "n2", "slope_difference", "a", "c", "y", "port0", "port1", "port2"]
    _, dy_h, _ = jacobian3d.held_derivatives("port")  # dy_m/da with F_p/EI held, of (a, F_p/EI, L)
    f_dy = sp.lambdify([beam.a, jacobian3d.forward3d.force_symbol("port"), L], dy_h)
    rng = np.random.default_rng(79)

    def run(guard, vals):
        stmts, named = program(guard=guard)
        env = dict(zip(ins, vals))
        for s_, e_ in stmts:
            f = sp.lambdify(sorted(e_.free_symbols, key=str), e_)
            env[s_] = float(f(*[env[x] for x in sorted(e_.free_symbols, key=str)]))
        J = np.array(named["J"].xreplace(env), dtype=float)
        got = [env[named[k]] for k in keys]
        return got, J, float(f_dy(got[7], got[8], vals[-1]))

    worst, worst_j = 0.0, 0.0
    for _ in range(n):
        b = rng.normal(size=3)
        b /= np.linalg.norm(b)
        e0 = np.cross(b, rng.normal(size=3))
        e0 /= np.linalg.norm(e0)
        n0 = np.cross(b, e0)
        ch = e0 + 1e-3 * rng.normal() * b
        ch /= np.linalg.norm(ch)
        s0_, sL_ = rng.uniform(0.02, 0.2), -rng.uniform(0.02, 0.2)
        tw = e0 + s0_ * n0 + 1e-3 * rng.normal() * b
        tt = e0 + sL_ * n0 + 1e-3 * rng.normal() * b
        tw, tt = tw / np.linalg.norm(tw), tt / np.linalg.norm(tt)
        vals = [*b, *ch, *tw, *tt, *rng.normal(size=3) * 0.05, 0.355]
        ref = want(*vals)
        scaled = [*vals[:3], *(0.37 * ch), *vals[6:]]  # the chord of any length: the same results
        for guard, vals_ in ((True, vals), (False, vals), (True, scaled)):
            got, J, dy = run(guard, vals_)
            worst = max(worst, max(abs(g - r) / max(abs(r), 1.0) for g, r in zip(got, ref)))
            delta = np.array(got[7]) * np.array(got[:3]) + got[9] * np.array(got[3:6])
            Jr = np.array(J_ref(*got[:3], *got[3:6], *vals[:3], *delta, got[7], got[9], dy, 0.355),
                          dtype=float)
            worst_j = max(worst_j, float(np.max(np.abs(J - Jr) / np.maximum(np.abs(Jr), 1.0))))
    require(worst < 1e-12, f"the staged estimate equals inversion3d's stage 3: {worst}")
    require(worst_j < 1e-12, f"the staged J equals jacobian3d.compact: {worst_j}")
    # an exactly straight shaft: every vector the chord, b normal to it
    vals = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.355]
    got, J, _ = run(True, vals)
    require(got[:6] == [1.0, 0.0, 0.0, 0.0, 1.0, 0.0] and got[6] == 0.0 and all(np.isnan(got[7:10]))
            and np.isnan(J).all(),
            f"staged3d: a straight shaft keeps e, n, sL - s0 and has no a, y, J: {got}")
    return [f"staged 3-D estimate and J (one division): equal inversion3d's stage 3 (max rel. difference "
            f"{worst:.1e}) and jacobian3d.compact ({worst_j:.1e}), {n} random bent planes, guarded and not, "
            "unit and scaled chords; a straight shaft keeps e, n and sL - s0 = 0, and a, y, J are NaN"]
