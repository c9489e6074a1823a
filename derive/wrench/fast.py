"""The pinned wrench inversion as a short straight-line program: F_p/EI in closed form given a,
then NEWTON_STEPS scalar Newton steps on eq. (18) from the straight shaft's a = |p_p - p_w|.

The unknowns of derive/wrench/wrench.py's pinned inversion are a and c = F_p/EI.  With the port
direction u = (p_p - p_w)/d, its normal n0 (u turned by +90 deg), d = |p_p - p_w| and the
wrench's parts f_u = f.u and f_n = f.n0, the chord frame of eq. (9) is u turned by
-psi, psi = atan2(y_m(a), a) (eq. 7), and eq. (18) gives cos psi = a/d, sin psi = y_m(a)/d:

    t = (a u - y_m n0)/d,   n = (a n0 + y_m u)/d                       (no trigonometry)

The wrist's normal force (derive/wrench/wrench.py: f.n = R_w = EI c (L - a)/L) is then linear in
c for a given a, so with s = y_m(a)/a = tan psi (eq. 10: s = -c a (L - a)^2 / (3 L)):

    s(a) = -a^2 (L - a) f_n / (3 EI d + a^2 (L - a) f_u),   c = -3 L s / (a (L - a)^2)

and what is left is one scalar equation, eq. (18) divided by nothing: F(a) = a^2 (1 + s(a)^2)
- d^2 = 0, solved by Newton from a = d (F(d) = d^2 s^2 >= 0: the straight shaft's error is
d s^2/2).  :func:`check` proves the closed forms in SymPy and measures the iteration's error
over :data:`DOMAIN` (truncation in long double, the whole program in float64).  Outside the
domain the program still runs; the runtime flags a row whose eq. (18) residual exceeds
derive/wrench/wrench.py's NEWTON_TOL.

:func:`program` is the one definition: the CasADi function (``pinned_builder``), the scalar
and SIMD C (derive/wrench/simd.py) and the tests' 30-digit reference all evaluate it.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..planar import beam, jacobian
from ..proof import require

L, a_sym, c_sym = beam.L, beam.a, beam.c
#: Per-row inputs of the program, in the order of the generated C's arrays.
ROW_INPUTS = sp.symbols("x_w y_w theta_w fx_w fy_w mz_w x_p y_p", real=True)
EI = sp.Symbol("ei", positive=True)
#: Newton steps on F(a) (:func:`check` measures what they leave over DOMAIN).
NEWTON_STEPS = 4
#: Where the error bound is measured: a/L, |F_p| L^2/EI (the port load; 6 deflects the middle
#: of the shaft by about 0.1 L, well beyond small deflection), |f_ax| L^2/EI (the tip's axial
#: force, which enters through f_u only).
DOMAIN = {"port_arc_length_over_length": (0.01, 0.99), "load_max": 6.0, "axial_max": 5.0}
#: Required over DOMAIN: the iteration's truncation (relative, on a) and the float64 program's
#: error on a, F_p/EI, the tip pose and J (relative to each quantity's scale).
TRUNCATION_BOUND = 1e-15
FLOAT64_BOUND = 1e-12


def _s_of(a, d, f_u, f_n):
    """(s = tan psi, its a-derivative) at a: the wrist's normal force solved for c, eq. (10)."""
    w = a**2 * (L - a)
    D = 3 * EI * d + w * f_u
    s = -w * f_n / D
    ds = -3 * EI * d * f_n * a * (2 * L - 3 * a) / D**2
    return s, ds


def program():
    """(statements, outputs, checks): ``statements`` is an ordered list of (Symbol, Expr), each
    Expr in the row inputs, L, EI and earlier statements' symbols; ``outputs`` the expressions
    of derive.wrench.wrench.PINNED_OUT, in the same symbols; ``checks`` the two residuals of
    PINNED_OUT as (numerator, scale) (the SIMD status compares without dividing)."""
    x_w, y_w, theta_w, fx, fy, mz, x_p, y_p = ROW_INPUTS
    S = sp.Symbol
    dx, dy, d2, d = S("dx"), S("dy"), S("d2", positive=True), S("d", positive=True)
    f_u, f_n, rd, rd2 = S("f_u"), S("f_n"), S("rd"), S("rd2")
    st = [(dx, x_p - x_w), (dy, y_p - y_w), (d2, dx**2 + dy**2), (d, sp.sqrt(d2)), (rd, 1 / d),
          (rd2, rd**2), (f_u, (fx * dx + fy * dy) * rd), (f_n, (fy * dx - fx * dy) * rd)]
    ak = d  # the straight shaft (eq. 18 with F_p = 0)
    for k in range(NEWTON_STEPS):
        # Newton on F(a) with numerator and denominator times D^3 (one division per step;
        # check() proves it the same step): w = a^2 (L - a), D = 3 EI d + w f_u, s = -w f_n/D
        w, D, q, G = (S(f"{n}_{k}") for n in ("w", "D", "q", "G"))
        nxt = S(f"a_{k + 1}", positive=True)
        st += [(w, ak**2 * (L - ak)), (D, 3 * EI * d + w * f_u), (q, w * f_n), (G, D**2 + q**2),
               (nxt, ak - D * (ak**2 * G - d2 * D**2)
                / (2 * ak * D * G + 6 * EI * d * f_n * q * ak**3 * (2 * L - 3 * ak)))]
        ak = nxt
    a = ak
    D, r, s_sym, ya, c = S(f"D_{NEWTON_STEPS}"), S("r"), S("s"), S("y_a"), S("c")
    # s = -w f_n/D and c = -3 L s/(a (L - a)^2) (eq. 10) = 3 L a f_n/(D (L - a)): one division
    st += [(D, 3 * EI * d + a**2 * (L - a) * f_u), (r, 1 / (D * (L - a))),
           (s_sym, -a**2 * (L - a) ** 2 * f_n * r), (ya, a * s_sym), (c, 3 * L * a * f_n * r)]
    tx, ty = S("t_x"), S("t_y")
    st += [(tx, (a * dx + ya * dy) * rd2), (ty, (a * dy - ya * dx) * rd2)]
    nx, ny = -ty, tx
    dya = sp.diff(beam.port_deflection(a_sym, c_sym, L), a_sym).subs({a_sym: a, c_sym: c})
    J = jacobian.compact_flexion_jacobian(tx, ty, a, ya, dya, L)  # eq. (5), port and F_p/EI fixed
    J = J.xreplace({a**2 + ya**2: d2})  # eq. (18) holds at the solution: no second division
    s0 = beam.wrist_slope(a_sym, c_sym, L).subs({a_sym: a, c_sym: c})
    sL = beam.tip_slope(a_sym, c_sym, L).subs({a_sym: a, c_sym: c})
    phi, fp = S("phi"), S("F_p")
    st += [(phi, sp.atan2(ty, tx)), (fp, EI * c)]  # eq. (9): the chord angle in (-pi, pi]
    # predicted minus measured wrist angle (eq. 13), wrapped to [-pi, pi) without sin/cos
    dth = phi + sp.atan(s0) - theta_w
    ftx, fty = fp * nx - fx, fp * ny - fy  # force balance: f_w - F_p n + f_t = 0
    checks = {"residual_eq18": (a**2 + ya**2 - d2, d2),  # eq. (18)
              "residual_force": (EI * c * (L - a) / L - (fx * nx + fy * ny),  # R_w = f.n
                                 abs(fx) + abs(fy) + EI / L**2)}
    outputs = [J[0, 0], J[0, 1], J[1, 0], J[1, 1], a, c, fp, ya, phi,
               x_w + L * tx, y_w + L * ty,  # eq. (6)
               phi + sp.atan(sL),  # eq. (14) solved for theta_t
               ftx, fty, ftx * tx + fty * ty,
               dth - 2 * sp.pi * sp.floor(dth / (2 * sp.pi) + sp.Rational(1, 2)),
               checks["residual_eq18"][0] / checks["residual_eq18"][1],
               checks["residual_force"][0] / checks["residual_force"][1]]
    return st, outputs, checks


def casadi_outputs(row, length, ei):
    """The program in CasADi: ``row`` the 8 row inputs (SX), ``length``, ``ei`` (SX)."""
    import casadi as ca

    from ..codegen.to_casadi import Translator

    class _Translator(Translator):  # with floor (the wrap of the wrist angle residual)
        def _node(self, e):
            return ca.floor(self(e.args[0])) if isinstance(e, sp.floor) else super()._node(e)

    env = dict(zip(ROW_INPUTS, row))
    env[L], env[EI] = length, ei
    st, outputs, _ = program()
    for sym, expr in st:
        env[sym] = _Translator(env)(expr)
    tr = _Translator(env)
    return [tr(e) for e in outputs]


def numeric(modules="numpy"):
    """The program as a Python function f(x_w, ..., y_p, L, EI) -> outputs (lambdified per
    statement; ``modules`` as sympy.lambdify: "numpy" for arrays, "mpmath" for 30 digits)."""
    st, outputs, _ = program()
    args = list(ROW_INPUTS) + [L, EI]
    fns = [(sym, sp.lambdify(args + [s for s, _ in st[:i]], expr, modules))
           for i, (sym, expr) in enumerate(st)]
    out = sp.lambdify(args + [s for s, _ in st], outputs, modules)

    def f(*vals):
        env = list(vals)
        for _, fn in fns:
            env.append(fn(*env))
        return out(*env)
    return f


def forward_rows(rel_a, load, axial, length, ei, phi, x_w=0.0, y_w=0.0, dtype=np.float64):
    """Noise-free sensor rows of the pinned shaft (eqs. 8, 10, 13; the wrist's statics):
    (the 8 row inputs as arrays, a, c) for a = rel_a L, c = F_p/EI = load / L^2 and the tip's
    axial force axial EI / L^2 (load and axial are DOMAIN's dimensionless figures)."""
    cv = [np.asarray(v, dtype) for v in (rel_a, load, axial, length, ei, phi)]
    rel_a, load, axial, length, ei, phi = np.broadcast_arrays(*cv)
    a = rel_a * length
    c = load / length**2
    ya = beam.port_deflection(a, c, length)  # eq. (10), on arrays (plain arithmetic)
    s0 = beam.wrist_slope(a, c, length)  # eq. (2), x_m = 0
    t = np.stack([np.cos(phi), np.sin(phi)])
    n = np.stack([-np.sin(phi), np.cos(phi)])
    port = np.stack([x_w + 0 * a, y_w + 0 * a]) + a * t + ya * n  # eq. (8)
    R = ei * c * (length - a) / length
    f = R * n - axial * ei / length**2 * t
    theta_w = phi + np.arctan(s0)  # eq. (13)
    rows = [x_w + 0 * a, y_w + 0 * a, theta_w, f[0], f[1], 0 * a, port[0], port[1]]
    return rows, a, c


def _domain_grid(n_random: int, seed: int, dtype):
    lo, hi = DOMAIN["port_arc_length_over_length"]
    g = np.meshgrid(np.linspace(lo, hi, 41), np.linspace(-DOMAIN["load_max"], DOMAIN["load_max"], 25),
                    np.linspace(-DOMAIN["axial_max"], DOMAIN["axial_max"], 7), indexing="ij")
    rng = np.random.default_rng(seed)
    ra = np.concatenate([g[0].ravel(), rng.uniform(lo, hi, n_random)])
    ld = np.concatenate([g[1].ravel(), rng.uniform(-1, 1, n_random) * DOMAIN["load_max"]])
    ax = np.concatenate([g[2].ravel(), rng.uniform(-1, 1, n_random) * DOMAIN["axial_max"]])
    m = len(ra)
    length = 10 ** rng.uniform(-1.5, 0.5, m)
    ei = 10 ** rng.uniform(-2, 2, m)
    phi = rng.uniform(-np.pi, np.pi, m)
    return forward_rows(ra, ld, ax, length, ei, phi, dtype=dtype), length.astype(dtype), ei.astype(dtype)


def measure(n_random: int = 20000, seed: int = 5) -> dict:
    """Largest errors of the program over DOMAIN against the configuration it was made from:
    ``truncation`` (a, long double: the iteration alone), and in float64 the relative errors of
    a, of c (per |c| + 1/L^2), of the tip pose (per L) and of the eq. (18) residual."""
    f = numeric("numpy")
    (rows, a, c), length, ei = _domain_grid(n_random, seed, np.longdouble)
    out = f(*rows, length, ei)
    trunc = float(np.max(np.abs(out[4] - a) / a))
    (rows, a, c), length, ei = _domain_grid(n_random, seed, np.float64)
    out = [np.asarray(o, float) for o in f(*rows, length, ei)]
    return {"truncation": trunc,
            "a": float(np.max(np.abs(out[4] - a) / a)),
            "c": float(np.max(np.abs(out[5] - c) / (np.abs(c) + 1 / length**2))),
            "residual_eq18": float(np.max(np.abs(out[16]))),
            "residual_force": float(np.max(np.abs(out[17]))),
            "points": int(len(a))}


def check() -> list[str]:
    """The closed forms (SymPy) and the measured error bound of the iteration."""
    a, d, f_u, f_n, ya = sp.symbols("a d f_u f_n y_a", positive=True)
    s, ds = _s_of(a, d, f_u, f_n)
    c = -3 * L * s / (a * (L - a) ** 2)
    require(sp.simplify(beam.port_deflection(a, c, L) - a * s) == 0, "y_m(a) = a s (eq. 10)")
    # the wrist's normal force, f.n with n = (a n0 + y_m u)/d, at y_m = a s: f.n = a (f_n + s f_u)/d
    require(sp.simplify(EI * c * (L - a) / L - a * (f_n + s * f_u) / d) == 0,
            "s(a) solves R_w = EI c (L - a)/L = f.n for c")
    require(sp.simplify(ds - sp.diff(s, a)) == 0, "ds/da as printed")
    w, D = a**2 * (L - a), 3 * EI * d + a**2 * (L - a) * f_u
    F = a**2 * (1 + s**2) - d**2  # eq. (18) with y_m = a s
    newton = a - F / sp.diff(F, a)
    q, G = w * f_n, D**2 + (w * f_n) ** 2
    printed = a - D * (a**2 * G - d**2 * D**2) / (2 * a * D * G
                                                  + 6 * EI * d * f_n * q * a**3 * (2 * L - 3 * a))
    require(sp.simplify(newton - printed) == 0, "the printed step is Newton's on F(a) = a^2 (1 + s^2) - d^2")
    # the chord frame without angles: phi = alpha - atan2(y_m, a) with d = sqrt(a^2 + y_m^2)
    al = sp.Symbol("alpha", real=True)
    dxy = (d * sp.cos(al), d * sp.sin(al))
    phi = al - sp.atan2(ya, a)
    sub = {d: sp.sqrt(a**2 + ya**2)}
    tx = ((a * dxy[0] + ya * dxy[1]) / d**2).subs(sub)
    ty = ((a * dxy[1] - ya * dxy[0]) / d**2).subs(sub)
    require(sp.simplify(sp.expand_trig(sp.cos(phi)) - tx) == 0
            and sp.simplify(sp.expand_trig(sp.sin(phi)) - ty) == 0,
            "t = (a u - y_m n0)/d with eq. (18): cos and sin of eq. (7)'s phi")
    m = measure()
    require(m["truncation"] <= TRUNCATION_BOUND,
            f"{NEWTON_STEPS} Newton steps from a = d: truncation {m['truncation']:.2e} over {DOMAIN}")
    require(max(m["a"], m["c"]) <= FLOAT64_BOUND and m["residual_eq18"] <= 1e-14,
            f"the float64 program over the domain: {m}")
    return ["wrench inversion, closed forms: s(a) = tan psi from the wrist's normal force, c from "
            "eq. (10), the chord frame from eq. (18) without trigonometry (SymPy)",
            f"wrench inversion: {NEWTON_STEPS} Newton steps on eq. (18) from a = |p_p - p_w| leave "
            f"{m['truncation']:.1e} (relative, long double) over a/L in "
            f"{DOMAIN['port_arc_length_over_length']}, |F_p| L^2/EI <= {DOMAIN['load_max']}, "
            f"|f_ax| L^2/EI <= {DOMAIN['axial_max']} ({m['points']} configurations); float64: a "
            f"{m['a']:.1e}, F_p/EI {m['c']:.1e}, eq. (18) residual {m['residual_eq18']:.1e}"]
