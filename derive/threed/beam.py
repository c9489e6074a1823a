"""The 3-D simply supported shaft: which plane it bends in, and that it bends as eq. (1) there.

Model space in 3-D: the chord from the wrist (x_m = 0) to the tip (x_m = L) is the x_m axis
with unit vector e; the transverse plane is spanned by (y_m, z_m).  The supports are the
paper's, now in 3-D (linear Euler-Bernoulli theory, small deflections):

- wrist: a spherical pin, a force W = (W_x, W_y, W_z) and no moment;
- port: a frictionless contact at arc length a, a force P normal to the shaft (in linear
  theory normal to the chord, P = (0, P_y, P_z)), in any transverse direction;
- tip: a force F_t = (F_x, F_y, F_z) in any direction, no moment.

Statics (:func:`statics`): force and moment balance about the pinned wrist give
P = -(L/a) F_t_perp and W_perp = (L/a - 1) F_t_perp, so all three transverse loads are
parallel to one transverse direction n.  The bending plane is span(e, n): it contains the
chord and the transverse tip force.  The axial parts (F_x, W_x) do not bend the shaft in
linear theory.

Beam equations (:func:`beam_solution`): each transverse deflection component solves
EI v'''' = 0 on (0, a) and (a, L) with v = v'' = 0 at both ends (pin, no end moments, both ends
on the chord axis), v, v', v'' continuous at the port and EI [v'''] = (port load component)
there.  The component along b = e x n carries no load, so it vanishes identically; the component
along n is eq. (1) with F_p = -(port load along n): the 3-D shape is the planar shape of
derive/planar/beam.py rotated into the world about the chord.

Torsion (:func:`torsion_free`): every load acts on the centerline and lies in the bending
plane, so every internal moment is along b: no twisting moment.  The sensor frame at the tip
is then the wrist frame parallel-transported along the bent centerline, which for a plane curve
is the rotation about b by the tangent's turning angle atan(y_m'(L)) - atan(y_m'(0))
(:func:`parallel_transport`).
"""

from __future__ import annotations

import sympy as sp

from ..planar import beam
from ..proof import require

a, L, c = beam.a, beam.L, beam.c
x = beam.x_m
Fx, Fy, Fz = sp.symbols("F_x F_y F_z", real=True)  # tip load on the shaft, N
Py, Pz = sp.symbols("P_y P_z", real=True)  # port load on the shaft, transverse, N
Wx, Wy, Wz = sp.symbols("W_x W_y W_z", real=True)  # wrist pin load on the shaft, N
EI = sp.Symbol("EI", positive=True)  # bending stiffness, N m^2


def statics() -> dict[sp.Symbol, sp.Expr]:
    """Port and wrist loads from force and moment balance about the pinned wrist (model space)."""
    e = sp.Matrix([1, 0, 0])
    F, P, W = sp.Matrix([Fx, Fy, Fz]), sp.Matrix([0, Py, Pz]), sp.Matrix([Wx, Wy, Wz])
    forces = W + P + F  # sum of forces = 0
    moments = (a * e).cross(P) + (L * e).cross(F)  # about the wrist pin (it carries none)
    sol = sp.solve(list(forces) + list(moments), [Py, Pz, Wx, Wy, Wz], dict=True)
    require(len(sol) == 1, "the balance of a simply supported 3-D shaft has one solution")
    return sol[0]


def beam_solution(load: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(v on (0, a), v on (a, L)) for one transverse component with port load ``load``/EI.

    Piecewise cubics (EI v'''' = 0 away from the port); eight conditions: v = v'' = 0 at
    x_m = 0 and x_m = L, v, v', v'' continuous at a, and v'''(a+) - v'''(a-) = load/EI
    (the shear jump of a point load).
    """
    k = sp.symbols("k0:8")
    left = sum(k[i] * x**i for i in range(4))
    right = sum(k[4 + i] * x**i for i in range(4))
    d = lambda f, n: sp.diff(f, x, n)  # noqa: E731
    eqs = [left.subs(x, 0), d(left, 2).subs(x, 0), right.subs(x, L), d(right, 2).subs(x, L)]
    eqs += [(d(right, n) - d(left, n)).subs(x, a) for n in range(3)]
    eqs.append((d(right, 3) - d(left, 3)).subs(x, a) - load / EI)
    A, rhs = sp.linear_eq_to_matrix(eqs, k)
    require(sp.factor(A.det()) != 0, "the beam boundary-value problem is uniquely solvable")
    sol = A.LUsolve(rhs)
    return (sp.simplify(left.subs(dict(zip(k, sol)))), sp.simplify(right.subs(dict(zip(k, sol)))))


def torsion_free() -> sp.Matrix:
    """Moment about the wrist of loads in the plane span(e, n) applied at points of that plane."""
    X, Y, G, H = sp.symbols("X Y G H", real=True)  # point (X, Y, 0), force (G, H, 0)
    return sp.Matrix([X, Y, 0]).cross(sp.Matrix([G, H, 0]))


def tangent(slope_value: sp.Expr) -> sp.Matrix:
    """Unit tangent (model space) where the slope y_m' is ``slope_value``."""
    return sp.Matrix([1, slope_value, 0]) / sp.sqrt(1 + slope_value**2)


def parallel_transport() -> tuple[sp.Matrix, sp.Expr]:
    """(T x dT/dx_m, d/dx_m atan(y_m')) for the tangent T of the planar shape (both sides).

    A twist-free (Bishop) frame along a curve turns with angular velocity T x T' per unit
    parameter; for the planar shape this is the turning rate of the tangent angle about b.
    """
    s = sp.Function("s")(x)  # the slope y_m'(x_m), any smooth function
    T = tangent(s)
    omega = T.cross(sp.diff(T, x))
    return omega, sp.diff(sp.atan(s), x)


def relative_quaternion(s0: sp.Expr, sL: sp.Expr) -> sp.Matrix:
    """The tip-from-wrist rotation (qx, qy, qz, qw), scalar last, model space.

    The shortest arc from T_w to T_t, (T_w x T_t, 1 + T_w . T_t) normalized; both tangents are
    normal to b = z_m, so it is the rotation about b by the turning angle.
    """
    Tw, Tt = tangent(s0), tangent(sL)
    v, w = Tw.cross(Tt), 1 + Tw.dot(Tt)
    q = sp.Matrix([v[0], v[1], v[2], w])
    return q / sp.sqrt(q.dot(q))


def check() -> list[str]:
    """The facts of the module docstring, proven in SymPy."""
    facts = []
    sol = statics()
    require(sp.simplify(sol[Py] + L / a * Fy) == 0 and sp.simplify(sol[Pz] + L / a * Fz) == 0,
            "moment balance: port load = -(L/a) x transverse tip load")
    P = sp.Matrix([sol[Py], sol[Pz]])
    Wp = sp.Matrix([sol[Wy], sol[Wz]])
    Ft = sp.Matrix([Fy, Fz])
    cross2 = lambda u, v: sp.simplify(u[0] * v[1] - u[1] * v[0])  # noqa: E731
    require(cross2(P, Ft) == 0 and cross2(Wp, Ft) == 0,
            "port, wrist and transverse tip loads are parallel (one bending plane)")
    require(sp.simplify(sol[Wx] + Fx) == 0, "the axial tip load is carried by the wrist pin")
    facts.append("3-D statics: the port and wrist loads are parallel to the transverse tip load, "
                 "P = -(L/a) F_t_perp: the shaft bends in the plane of the chord and F_t_perp")
    # In the plane: port load -F_p along n reproduces eq. (1) on both sides of the port.
    Fp = c * EI
    left, right = beam_solution(-Fp)
    for side, pt in ((left, a / 3), (right, a + (L - a) / 3)):
        diff = sp.simplify(side.subs(x, pt) - beam.deflection(pt, a, c, L).subs(L, L))
        require(sp.simplify(diff.subs(L, a + sp.Symbol("bb", positive=True))) == 0,
                "in-plane solution of EI v'''' = load is eq. (1)")
    facts.append("the in-plane beam equation with pin/no-moment ends and the port load solves "
                 "to eq. (1) (the planar model) on both sides of the port")
    out_l, out_r = beam_solution(0)
    require(out_l == 0 and out_r == 0, "out-of-plane deflection vanishes")
    facts.append("the out-of-plane component (no load along b = e x n) is identically zero: "
                 "the 3-D shape is the planar shape rotated about the chord")
    M = torsion_free()
    require(M[0] == 0 and M[1] == 0, "in-plane loads give moments along b only")
    facts.append("loads in the bending plane applied on the centerline have moments along b only: "
                 "no twisting moment, the shaft is torsion-free")
    omega, rate = parallel_transport()
    require(sp.simplify(omega[0]) == 0 and sp.simplify(omega[1]) == 0
            and sp.simplify(omega[2] - rate) == 0,
            "T x T' = d atan(y')/dx b")
    facts.append("the twist-free frame turns about b at d/dx_m atan(y_m'): parallel transport "
                 "from wrist to tip is the rotation about b by atan(y_m'(L)) - atan(y_m'(0))")
    s0, sL = sp.symbols("s_0 s_L", real=True)
    q = relative_quaternion(s0, sL)
    half = (sp.atan(sL) - sp.atan(s0)) / 2
    vals = [{s0: sp.Rational(p, 7), sL: sp.Rational(r, 5)} for p, r in ((1, -2), (-3, 4), (5, 1))]
    for v in vals:
        want = [0, 0, sp.sin(half), sp.cos(half)]
        require(all(abs(sp.N((q[i] - want[i]).subs(v), 30)) < 1e-25 for i in range(4)),
                "shortest-arc quaternion is the rotation about b by the turning angle")
    facts.append("the tip-from-wrist quaternion (T_w x T_t, 1 + T_w.T_t)/norm is "
                 "(0, 0, sin(db/2), cos(db/2)) in model space, db = atan(y_m'(L)) - atan(y_m'(0))")
    return facts
