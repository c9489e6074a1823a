"""The 6-axis wrist force/torque sensor in 3-D: the pinned inversion from the wrist pose, the
wrist wrench, the calibrated port and EI (no tip tracker).

Inputs (world frame, SI): the wrist pose p_w, q_w (the dataset contract: a unit quaternion
scalar last, sensor -> world, sensor +z along the shaft tangent toward the tip), the wrench
(f, m): the force (N) and the moment about the wrist point (N m) that the robot applies to the
shaft, in the world frame or in the wrist sensor's frame (then f_world = R(q_w) f, m likewise;
the sensor's origin is the wrist point), the port p_p, L and the nominal EI.

Statics (derive/threed/beam.py, the 3-D simply supported shaft; :func:`check`): force and
moment balance about the pinned wrist put the wrist's transverse load along the deflection
direction n, W_perp = F_p (L - a)/L n, and its axial part carries the tip's axial force,
W . e = -f_ax: the wrist force lies in the bending plane span(e, n), which also holds
Delta = p_p - p_w = a e + y_m(a) n (eq. 8).  So the plane is span(Delta, f), and in it, with
u = Delta/d, the force's parts f_u = f.u and f_perp = f - f_u u, n0 = f_perp/|f_perp| is the
planar program's in-plane normal (derive/wrench/fast.py, whose f_n is then |f_perp| >= 0):
a and c = F_p/EI >= 0 from eq. (18) and R_w = EI c (L - a)/L by the same Newton steps.  The
pinned wrist carries no moment: m = 0 is a consistency check (flagged far beyond its noise).

The straight limit is regular without a branch: the program needs 1/|f_perp| only as
n0 = f_perp/|f_perp|, which it forms as f_perp |f_perp|/(|f_perp|^2 + 1e-300): 0 for the
straight shaft (f_perp = 0), where y_m(a) = 0, e = u, n = 0 and J = I + L (n g^T - (I - e e^T -
n n^T)/a) is the 3-D lever I - (L/d)(I - u u^T) exactly (eq. 17 in 3-D), and 1/|f_perp| to
1e-300/|f_perp|^2 elsewhere.  Every output is a function of f_perp and |f_perp|^2 (a and c
depend on |f_perp| only through n0 |f_perp| = f_perp and |f_perp|^2).

Outputs (:data:`KERNEL_OUT`): J = d p_tip / d p_wrist (3x3, world, port and F_p/EI held,
derive/threed/jacobian.py's compact form with mu = 0), a, F_p/EI, F_p, y_m(a), the tip pose
(eq. 6; its frame the wrist sensor's frame parallel-transported along the torsion-free shaft,
q_t = q_rel (x) q_w, derive/threed/forward.py), the tip force (force balance, world), its axial
part, n and b = e x n (0 for the straight shaft), the wrist moment (world) and the angle
between the measured wrist tangent and the model's (eq. 13 in 3-D: a check, as the planar
wrist_angle_residual).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..planar import beam
from ..proof import require
from ..threed import beam as beam3d
from ..threed import forward as forward3d
from . import fast as wrench_fast

L, a_sym, c_sym = beam.L, beam.a, beam.c
EI = wrench_fast.EI
#: Per-row inputs, in the order of the generated C's arrays: wrist pose (7), wrench (6), port (3).
WRIST = sp.symbols("x_w y_w z_w qx_w qy_w qz_w qw_w", real=True)
WRENCH = sp.symbols("fx_in fy_in fz_in mx_in my_in mz_in", real=True)
PORT = sp.symbols("x_p y_p z_p", real=True)
ROW_INPUTS = WRIST + WRENCH + PORT
#: 1: the wrench is in the wrist sensor's frame, 0: in the world frame (a blend with 0/1, exact).
SENSOR = sp.Symbol("sensor", real=True)
#: Added to |f_perp|^2 where n0 divides by it: 0 gives n0 = 0 (the straight shaft), see above.
TINY = sp.Float(1e-300)
NEWTON_STEPS = wrench_fast.NEWTON_STEPS

KERNEL_OUT = ([f"J{i}{j}" for i in range(1, 4) for j in range(1, 4)]
              + ["port_arc_length", "port_force_over_ei", "port_force", "port_deflection",
                 "tip_x", "tip_y", "tip_z", "tip_qx", "tip_qy", "tip_qz", "tip_qw",
                 "tip_force_x", "tip_force_y", "tip_force_z", "tip_force_axial",
                 "n_x", "n_y", "n_z", "b_x", "b_y", "b_z",
                 "moment_x", "moment_y", "moment_z", "wrist_tangent_residual"])


def _vec(prefix: str) -> sp.Matrix:
    return sp.Matrix(sp.symbols(f"{prefix}_x {prefix}_y {prefix}_z", real=True))


def program():
    """(statements, outputs, checks) as derive/wrench/fast.py's :func:`~derive.wrench.fast.program`:
    ``statements`` (Symbol, Expr) in order, ``outputs`` the expressions of :data:`KERNEL_OUT`,
    ``checks`` {name: (numerator, scale)} for the status (eq. 18, the wrist's normal force) and
    the moment's norm."""
    S = sp.Symbol
    pw, q = sp.Matrix(WRIST[:3]), sp.Matrix(WRIST[3:])
    f_in, m_in, pp = sp.Matrix(WRENCH[:3]), sp.Matrix(WRENCH[3:]), sp.Matrix(PORT)
    st = []
    R = forward3d.quaternion_matrix(q)
    Rs = sp.Matrix(3, 3, lambda i, j: S(f"R{i}{j}"))
    st += [(Rs[i, j], R[i, j]) for i in range(3) for j in range(3)]
    f, m = _vec("f"), _vec("m")
    # sensor frame: f_world = R(q_w) f (the wrist point is the sensor's origin); a 0/1 blend
    st += [(f[i], SENSOR * (Rs * f_in)[i] + (1 - SENSOR) * f_in[i]) for i in range(3)]
    st += [(m[i], SENSOR * (Rs * m_in)[i] + (1 - SENSOR) * m_in[i]) for i in range(3)]
    D_ = _vec("Delta")
    st += [(D_[i], pp[i] - pw[i]) for i in range(3)]
    d2, d, rd, rd2 = S("d2", positive=True), S("d", positive=True), S("rd"), S("rd2")
    f_u, fn2, f_n, rn = S("f_u"), S("fn2"), S("f_n"), S("rn")
    fp = _vec("fp")
    st += [(d2, D_.dot(D_)), (d, sp.sqrt(d2)), (rd, 1 / d), (rd2, rd**2), (f_u, f.dot(D_) * rd)]
    # f_perp = ((Delta x f) x Delta)/d^2, not f - f_u u: normal to Delta to rounding of its own
    # size even where f is nearly along Delta and f_perp is rounding noise (a straight shaft)
    cx = _vec("cx")
    st += [(cx[i], D_.cross(f)[i]) for i in range(3)]
    st += [(fp[i], cx.cross(D_)[i] * rd2) for i in range(3)]
    st += [(fn2, cx.dot(cx) * rd2), (f_n, sp.sqrt(fn2)), (rn, f_n / (fn2 + TINY))]
    ak = d  # the straight shaft (eq. 18 with F_p = 0), as derive/wrench/fast.py
    for k in range(NEWTON_STEPS):
        # derive/wrench/fast.py's step with f_n q = w |f_perp|^2 (its check proves it Newton's)
        w, D, G = (S(f"{n}_{k}") for n in ("w", "D", "G"))
        nxt = S(f"a_{k + 1}", positive=True)
        st += [(w, ak**2 * (L - ak)), (D, 3 * EI * d + w * f_u), (G, D**2 + w**2 * fn2),
               (nxt, ak - D * (ak**2 * G - d2 * D**2)
                / (2 * ak * D * G + 6 * EI * d * fn2 * w * ak**3 * (2 * L - 3 * ak)))]
        ak = nxt
    a = ak
    D, r, s_sym, ya, c = S(f"D_{NEWTON_STEPS}"), S("r"), S("s"), S("y_a"), S("c")
    st += [(D, 3 * EI * d + a**2 * (L - a) * f_u), (r, 1 / (D * (L - a))),
           (s_sym, -a**2 * (L - a) ** 2 * f_n * r), (ya, a * s_sym), (c, 3 * L * a * f_n * r)]
    n0, e, n, b = _vec("n0"), _vec("e"), _vec("n"), _vec("b")
    st += [(n0[i], fp[i] * rn) for i in range(3)]
    # the planar chord frame in the plane (u, n0): e = (a u - y n0)/d, n = (a n0 + y u)/d
    st += [(e[i], (a * D_[i] - ya * d * n0[i]) * rd2) for i in range(3)]
    st += [(n[i], (a * d * n0[i] + ya * D_[i]) * rd2) for i in range(3)]
    bx = e.cross(n)
    st += [(b[i], bx[i]) for i in range(3)]
    dya = sp.diff(beam.port_deflection(a_sym, c_sym, L), a_sym).subs({a_sym: a, c_sym: c})
    K = S("K")
    # derive/threed/jacobian.py's compact J (mu = 0), b x Delta = a n - y e, b b^T = I - ee^T - nn^T
    st.append((K, (a * dya - ya) / ((a + ya * dya) * d2)))
    g = -(a * n - ya * e) / d2 + K * D_
    J = sp.eye(3) + L * (n * g.T - (sp.eye(3) - e * e.T - n * n.T) / a)
    s0 = beam.wrist_slope(a_sym, c_sym, L).subs({a_sym: a, c_sym: c})  # eq. (13)
    sL = beam.tip_slope(a_sym, c_sym, L).subs({a_sym: a, c_sym: c})  # eq. (14)
    Tw, Tt = _vec("Tw"), _vec("Tt")
    st += [(Tw[i], (e[i] + s0 * n[i]) / sp.sqrt(1 + s0**2)) for i in range(3)]
    st += [(Tt[i], (e[i] + sL * n[i]) / sp.sqrt(1 + sL**2)) for i in range(3)]
    # q_t = q_rel (x) q_w, q_rel the shortest arc from T_w to T_t (derive/threed/forward.py)
    v = Tw.cross(Tt)
    q_rel = sp.Matrix([v[0], v[1], v[2], 1 + Tw.dot(Tt)])
    qr = sp.Matrix(sp.symbols("qr_x qr_y qr_z qr_w", real=True))
    st += [(qr[i], q_rel[i]) for i in range(4)]
    qt_raw = forward3d.quaternion_product(qr, q)
    qt = sp.Matrix(sp.symbols("qt_x qt_y qt_z qt_w", real=True))
    st += [(qt[i], qt_raw[i]) for i in range(4)]
    rq = S("rq")
    st.append((rq, 1 / sp.sqrt(qt.dot(qt))))
    Fp = S("F_p")
    st.append((Fp, EI * c))
    ft = _vec("ft")
    st += [(ft[i], Fp * n[i] - f[i]) for i in range(3)]  # force balance: f - F_p n + f_t = 0
    zw = sp.Matrix([Rs[0, 2], Rs[1, 2], Rs[2, 2]])  # the measured wrist tangent
    cr = zw.cross(Tw)
    tip = pw + L * e  # eq. (6)
    outputs = list(J) + [a, c, Fp, ya, tip[0], tip[1], tip[2]] + [qt[i] * rq for i in range(4)]
    outputs += list(ft) + [ft.dot(e)] + list(n) + list(b) + list(m)
    outputs += [sp.atan2(sp.sqrt(cr.dot(cr)), zw.dot(Tw))]
    checks = {"residual_eq18": (a**2 + ya**2 - d2, d2),  # eq. (18)
              "residual_force": (EI * c * (L - a) / L - f.dot(n),  # R_w = f.n
                                 abs(f[0]) + abs(f[1]) + abs(f[2]) + EI / L**2),
              "moment": (sp.sqrt(m.dot(m)), None)}  # compared with moment_limit itself
    return st, outputs, checks


def numeric(modules="numpy"):
    """The program as f(*ROW_INPUTS, L, EI, sensor) -> (outputs, checks' numerators and scales)
    (lambdified per statement, as derive/wrench/fast.py's numeric)."""
    st, outputs, checks = program()
    args = list(ROW_INPUTS) + [L, EI, SENSOR]
    fns = [sp.lambdify(args + [s for s, _ in st[:i]], expr, modules) for i, (_, expr) in enumerate(st)]
    extra = [x for num, scale in checks.values() for x in (num, scale) if x is not None]
    out = sp.lambdify(args + [s for s, _ in st], outputs + extra, modules)

    def f(*vals):
        env = list(vals)
        for fn in fns:
            env.append(fn(*env))
        return out(*env)
    return f


def _check_statics() -> list[str]:
    """derive/threed/beam.py's balance: the wrist's load is R_w n + W_x e, R_w = F_p (L - a)/L."""
    sol = beam3d.statics()
    a, Lb = beam3d.a, beam3d.L
    P = sp.Matrix([0, sol[beam3d.Py], sol[beam3d.Pz]])
    W = sp.Matrix([sol[beam3d.Wx], sol[beam3d.Wy], sol[beam3d.Wz]])
    Fp2 = P.dot(P)  # F_p^2: the port load is -F_p n
    require(sp.simplify(W[1:, 0].dot(W[1:, 0]) - Fp2 * ((Lb - a) / Lb) ** 2) == 0
            and sp.simplify(W[1] * P[2] - W[2] * P[1]) == 0
            and sp.simplify(W[1:, 0].dot(P[1:, 0]) + Fp2 * (Lb - a) / Lb) == 0,
            "3-D statics: the wrist's transverse load is F_p (L - a)/L along n (P = -F_p n)")
    require(sp.simplify(W[0] + beam3d.Fx) == 0, "the wrist carries the tip's axial load")
    return ["3-D wrist wrench: the pinned wrist's load is F_p (L - a)/L n - f_ax e, in the bending "
            "plane span(Delta, f); its moment about the wrist is 0 (derive/threed/beam.py's balance)"]


def _configurations(k: int, seed: int):
    """k noise-free rows of derive/threed/forward.py's model: (inputs, a, c, tip, tip frame)."""
    import random

    rng = random.Random(seed)
    fw = forward3d.numeric("port")
    out = []
    for i in range(k):
        v = forward3d.random_configuration(rng, "port")
        args = forward3d._args(v, "port")
        pw, pp, _, cv, Lv, av, _ = args
        if i == 0:  # the straight shaft
            cv, av = 0.0, float(np.linalg.norm(np.subtract(pp, pw)))
            args = (pw, pp, args[2], cv, Lv, av, args[6])
        o = fw(*args)
        qw = forward3d._quaternion_from_matrix(o["wrist_frame"].tolist())
        ei, fax = rng.uniform(0.5, 2.0), rng.uniform(-2, 2)
        force = ei * cv * (Lv - av) / Lv * o["deflection_direction"] - fax * o["chord"]
        moment = np.zeros(3)
        out.append((list(pw) + list(qw), np.r_[force, moment], list(pp), Lv, ei, av, cv, o))
    return out


def _check_inversion() -> list[str]:
    """Noise-free round trips through derive/threed/forward.py, in both frames."""
    f = numeric()
    worst, lever_gap, frames = 0.0, 0.0, 0.0
    for i, (wrist, wrench, port, Lv, ei, av, cv, o) in enumerate(_configurations(12, 44)):
        got = np.array(f(*wrist, *wrench, *port, Lv, ei, 0.0), dtype=float)
        R = o["wrist_frame"]
        sensor = np.r_[R.T @ wrench[:3], R.T @ wrench[3:]]
        got_s = np.array(f(*wrist, *sensor, *port, Lv, ei, 1.0), dtype=float)
        # n and b are undefined for the straight shaft (rounding picks them): compared as c n
        keep = np.r_[0:24, 30:34]
        frames = max(frames, float(np.abs(got_s[keep] - got[keep]).max()),
                     float(np.abs(got_s[10] * got_s[24:27] - got[10] * got[24:27]).max()) * Lv**2)
        qt = got[16:20]
        Rt = np.array(forward3d.quaternion_matrix(list(qt)).tolist(), dtype=float)
        # c >= 0 along the n the force defines: the signed c of the forward model times its n
        errs = [got[9] - av, *((got[10] * got[24:27] - cv * o["deflection_direction"]) * Lv**2),
                *(got[13:16] - o["tip"]),
                *(Rt - o["tip_frame"]).ravel(), got[33]]
        worst = max(worst, float(np.abs(errs).max()))
        if i == 0:
            d = np.subtract(port, wrist[:3])
            u = d / np.linalg.norm(d)
            lever = np.eye(3) - Lv / np.linalg.norm(d) * (np.eye(3) - np.outer(u, u))
            lever_gap = float(np.abs(got[:9] - lever.ravel()).max())
    require(worst < 1e-10, f"3-D wrench inversion recovers a, F_p/EI and the tip pose: {worst}")
    require(lever_gap < 1e-12, f"straight shaft: the 3-D wrench inversion's J is the lever: {lever_gap}")
    require(frames < 1e-12, f"the sensor-frame wrench gives the world-frame results: {frames}")
    return [f"3-D wrench inversion recovers a, F_p/EI, the tip position and frame from "
            f"derive/threed/forward.py's statics (max error {worst:.1e}, 12 configurations, one "
            f"straight); straight: J is the 3-D lever ({lever_gap:.1e}); the wrench in the sensor "
            f"frame gives the same ({frames:.1e})"]


def check() -> list[str]:
    return _check_statics() + _check_inversion()
