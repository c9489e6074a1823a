"""The 3-D forward model for a fixed port: the planar model of derive/planar/forward.py in the bending plane.

Inputs (world frame, m): the wrist p_w, the port p_p, the load direction m (any vector along
which the tip load pushes: its part transverse to the chord acts, derive/threed/beam.py), one force
(``port_force_over_ei`` F_p/EI or ``tip_force_over_ei`` F_t/EI, 1/m^2, as in the planar model;
F_t L = F_p a), the shaft length L, and the wrist sensor's roll rho about the shaft (rad).

The bending plane.  It contains the chord and the transverse load (beam3d), and the port lies
on the shaft in it, so it contains p_w, p_p and the direction m: its unit normal is
b = (Delta x m)/|Delta x m| with Delta = p_p - p_w (undefined when m is along Delta).  In that
plane, with u1 = Delta/d, u2 = b x u1 (d = |Delta|), the planar model holds unchanged: a from
eq. (18), the chord e = (a u1 - y_m(a) u2)/d (eq. 7: the chord is the wrist-to-port line turned
by -atan(y_m(a)/a)) and the deflection direction n = b x e = (a u2 + y_m(a) u1)/d, so that
Delta = a e + y_m(a) n (eq. 8) and the tip is p_w + L e (eq. 6).  With this choice n . m > 0 for
small deflections: a positive force pushes the tip along m and the port along -n (eq. 1 signs).

Frames (the dataset's convention: a unit quaternion, scalar last, rotating the sensor frame
into the world; the sensor's +z along the shaft tangent from the wrist toward the tip).  The
registration R_reg = [e, n, b] maps model space to the world.  At arc length x the sensor frame
is R_reg Rot_b(beta(x)) R0 Rz(rho) with beta = atan(y_m'(x)) the tangent's angle from the chord
about b, R0 = [[0, 0, 1], [1, 0, 0], [0, 1, 0]] (sensor x along n, y along b, z along e) and rho the
roll, the same at both ends: the shaft is torsion-free (beam3d), so the tip frame is the wrist
frame parallel-transported along the centerline, R_t = Rot_b(beta_t - beta_w) R_w, i.e.
q_t = q_rel (x) q_w with q_rel = (b sin(db/2), cos(db/2)) and db = atan(y_m'(L)) - atan(y_m'(0))
(:func:`tip_quaternion`, the shortest arc from T_w to T_t).
"""

from __future__ import annotations

import functools
import math
import random
from dataclasses import dataclass

import sympy as sp

from ..planar import beam, forward
from ..proof import require
from . import beam as beam3d

L, a, c = beam.L, beam.a, beam.c
ct = forward.tip_force_over_ei
P_W = sp.Matrix(sp.symbols("x_w y_w z_w", real=True))
P_P = sp.Matrix(sp.symbols("x_p y_p z_p", real=True))
M = sp.Matrix(sp.symbols("m_x m_y m_z", real=True))  # load direction, any length
rho = sp.Symbol("rho", real=True)  # wrist sensor roll about the shaft, rad
R0 = sp.Matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])  # sensor axes in model space at beta = 0


def force_symbol(held: str) -> sp.Symbol:
    return c if held == "port" else ct


@dataclass(frozen=True)
class Forward3D:
    normal: sp.Matrix  # b, unit normal of the bending plane (world)
    chord: sp.Matrix  # e, unit chord wrist -> tip (world)
    deflection_direction: sp.Matrix  # n = b x e (world)
    tip: sp.Matrix  # p_t, m, eq. (6)
    wrist_tangent: sp.Matrix  # T_w, eq. (13)
    tip_tangent: sp.Matrix  # T_t, eq. (14)
    registration: sp.Matrix  # R_reg = [e, n, b]
    wrist_frame: sp.Matrix  # R_w (sensor -> world)
    tip_frame: sp.Matrix  # R_t (sensor -> world)
    port_deflection: sp.Expr  # y_m(a), m
    wrist_slope: sp.Expr  # y_m'(0)
    tip_slope: sp.Expr  # y_m'(L)


def unit(v: sp.Matrix) -> sp.Matrix:
    return v / sp.sqrt(v.dot(v))


def model_frame(slope_value: sp.Expr) -> sp.Matrix:
    """Rot_b(beta) R0 with tan(beta) = slope: sensor axes in model space (x = N, y = b, z = T)."""
    cb, sb = 1 / sp.sqrt(1 + slope_value**2), slope_value / sp.sqrt(1 + slope_value**2)
    return sp.Matrix([[-sb, 0, cb], [cb, 0, sb], [0, 1, 0]])


def roll(angle: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[sp.cos(angle), -sp.sin(angle), 0], [sp.sin(angle), sp.cos(angle), 0], [0, 0, 1]])


def pose(held: str = "port", pw=P_W, pp=P_P, m=M, arc=a, length=L, force=None,
         wrist_roll=rho) -> Forward3D:
    """The 3-D forward model at a port arc length ``arc`` that satisfies eq. (18)."""
    force = force_symbol(held) if force is None else force
    delta = pp - pw
    d = sp.sqrt(delta.dot(delta))
    b = unit(delta.cross(m))
    u1 = delta / d
    u2 = b.cross(u1)
    y = forward.deflection_at_port(arc, force, length, held)  # eq. (10)
    e = (arc * u1 - y * u2) / d  # eq. (7) in the bending plane
    n = (arc * u2 + y * u1) / d  # b x e
    c_port = forward.port_force_over_ei_of(arc, force, length, held)
    s0 = beam.wrist_slope(arc, c_port, length)  # eq. (13)
    sL = beam.tip_slope(arc, c_port, length)  # eq. (14)
    reg = sp.Matrix.hstack(e, n, b)
    Rw = reg * model_frame(s0) * roll(wrist_roll)
    Rt = reg * model_frame(sL) * roll(wrist_roll)
    Tw = (e + s0 * n) / sp.sqrt(1 + s0**2)
    Tt = (e + sL * n) / sp.sqrt(1 + sL**2)
    return Forward3D(b, e, n, pw + length * e, Tw, Tt, reg, Rw, Rt, y, s0, sL)  # eq. (6)


def quaternion_product(p: sp.Matrix, q: sp.Matrix) -> sp.Matrix:
    """Hamilton product p (x) q of scalar-last quaternions (x, y, z, w)."""
    pv, qv = sp.Matrix(p[:3]), sp.Matrix(q[:3])
    v = p[3] * qv + q[3] * pv + pv.cross(qv)
    return sp.Matrix([v[0], v[1], v[2], p[3] * q[3] - pv.dot(qv)])


def tip_quaternion(q_w: sp.Matrix, registration: sp.Matrix, s0: sp.Expr, sL: sp.Expr) -> sp.Matrix:
    """q_t = q_rel (x) q_w: the wrist quaternion parallel-transported to the tip (world q_rel)."""
    qm = beam3d.relative_quaternion(s0, sL)  # model space, about z_m = b
    v = registration * sp.Matrix(qm[:3])
    return quaternion_product(sp.Matrix([v[0], v[1], v[2], qm[3]]), q_w)


def quaternion_matrix(q) -> sp.Matrix:
    """Rotation matrix of a unit quaternion (x, y, z, w), scalar last."""
    x, y, z, w = q
    return sp.Matrix([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def port_arc_length(d: float, force: float, length: float, held: str) -> float:
    """The physical root of eq. (18) in (0, d] by bisection (floats; for checks and tests)."""
    def g(s):
        if held == "port":
            y = -force * s**2 * (s - length) ** 2 / (3 * length)  # eq. (10)
        else:
            y = -force * length / s * s**2 * (s - length) ** 2 / (3 * length)
        return s * s + y * y - d * d  # eq. (18)

    lo, hi = 1e-12 * length, d
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def random_configuration(rng: random.Random, held: str = "port") -> dict:
    """A random bent configuration in a random (non-world) plane; floats keyed by symbol."""
    Lv = rng.uniform(0.2, 0.6)
    dv = rng.uniform(0.2, 0.8) * Lv
    fv = rng.choice([-1, 1]) * rng.uniform(0.5, 8.0)
    pw = [rng.uniform(-0.1, 0.1) for _ in range(3)]
    u = [rng.gauss(0, 1) for _ in range(3)]
    nu = math.sqrt(sum(t * t for t in u))
    pp = [pw[i] + dv * u[i] / nu for i in range(3)]
    m = [rng.gauss(0, 1) for _ in range(3)]
    vals = {L: Lv, force_symbol(held): fv, rho: rng.uniform(-3, 3)}
    vals.update(dict(zip(P_W, pw)))
    vals.update(dict(zip(P_P, pp)))
    vals.update(dict(zip(M, m)))
    vals[a] = port_arc_length(dv, fv, Lv, held)
    return vals


FIELDS = ("normal", "chord", "deflection_direction", "tip", "wrist_tangent", "tip_tangent",
          "registration", "wrist_frame", "tip_frame", "port_deflection", "wrist_slope", "tip_slope")


@functools.cache
def numeric(held: str = "port", exact: bool = False):
    """The forward model as a float function (pw, pp, m, force, L, a, roll) -> dict of numpy arrays.

    ``a`` must satisfy eq. (18) (:func:`port_arc_length`).  One configuration per call.
    ``exact``: evaluated in mpmath and rounded once (derive/exact.py: the golden vectors' inputs,
    the same bits on every machine); else numpy.
    """
    import numpy as np

    from .. import exact as exact_eval

    fw = pose(held)
    syms = list(P_W) + list(P_P) + list(M) + [a, force_symbol(held), L, rho]
    f = (exact_eval.lambdify if exact else sp.lambdify)(syms, [getattr(fw, k) for k in FIELDS])

    def evaluate(pw, pp, m, force, length, arc, wrist_roll=0.0):
        out = f(*pw, *pp, *m, arc, force, length, wrist_roll)
        res = {}
        for k, v in zip(FIELDS, out):
            arr = np.array(v, dtype=float)
            res[k] = arr.reshape(3) if arr.shape == (3, 1) else arr
        return res

    return evaluate


def _args(v: dict, held: str) -> tuple:
    return ([v[s] for s in P_W], [v[s] for s in P_P], [v[s] for s in M], v[force_symbol(held)],
            v[L], v[a], v[rho])


def check() -> list[str]:
    """Numeric facts of the construction at random configurations (float64, 1e-12)."""
    import numpy as np

    rng = random.Random(312)
    facts = []
    for held in ("port", "tip"):
        f = numeric(held)
        worst = 0.0
        for _ in range(20):
            v = random_configuration(rng, held)
            pw, pp, m, *_ = _args(v, held)
            o = f(*_args(v, held))
            R = o["registration"]
            errs = [o["tip"] - np.asarray(pw) - v[L] * o["chord"],
                    np.asarray(pw) + v[a] * o["chord"] + o["port_deflection"] * o["deflection_direction"]
                    - np.asarray(pp),  # eq. (8): the port lies on the shaft
                    R.T @ R - np.eye(3), [np.linalg.det(R) - 1, o["normal"] @ np.asarray(m)],
                    o["wrist_frame"][:, 2] - o["wrist_tangent"], o["tip_frame"][:, 2] - o["tip_tangent"],
                    o["wrist_frame"].T @ o["wrist_frame"] - np.eye(3)]
            require(o["deflection_direction"] @ np.asarray(m) > 0, "n . m > 0: the load pushes along +n")
            worst = max(worst, max(np.abs(np.asarray(x, dtype=float)).max() for x in errs))
        require(worst < 1e-12, f"3-D forward model consistent: {(held, worst)}")
        facts.append(f"3-D forward (F_{held[0]}/EI held): the port lies on the shaft (eq. 8), b is normal "
                     f"to m, [e n b] is a rotation, the sensor z axes are the tangents "
                     f"(max error {worst:.1e}, 20 random configurations)")
    # parallel transport: the tip frame is q_rel (x) q_w, for any roll
    fw = pose("port")
    qw = sp.Matrix(sp.symbols("q_x q_y q_z q_w", real=True))
    qt = tip_quaternion(qw, fw.registration, fw.wrist_slope, fw.tip_slope)
    syms = list(P_W) + list(P_P) + list(M) + [a, c, L, rho]
    qt_f = sp.lambdify(syms + list(qw), list(qt))
    f = numeric("port")
    worst = 0.0
    for _ in range(10):
        v = random_configuration(rng, "port")
        o = f(*_args(v, "port"))
        qv = _quaternion_from_matrix(o["wrist_frame"].tolist())
        q_t = qt_f(*[v[s] for s in syms], *qv)
        Rq = np.array(quaternion_matrix([float(t) for t in q_t]).tolist(), dtype=float)
        worst = max(worst, np.abs(Rq - o["tip_frame"]).max())
    require(worst < 1e-12, f"q_t = q_rel (x) q_w reproduces the tip frame: {worst}")
    facts.append("the tip quaternion q_t = q_rel (x) q_w (q_rel about b by the turning angle) gives the "
                 f"tip frame of the forward model for any wrist roll (max error {worst:.1e})")
    # planar reduction: everything in the world x-y plane, b = +z: derive/planar/forward.py's pose
    xw, yw, xp, yp = forward.x_w, forward.y_w, forward.x_p, forward.y_p
    planar = sp.lambdify([xw, yw, xp, yp, a, c, L], forward.pose_from_port(xw, yw, xp, yp, a, c, L))
    for _ in range(10):
        Lv, dv, cv = rng.uniform(0.2, 0.6), rng.uniform(0.2, 0.6), rng.uniform(-8, 8)
        dv *= Lv
        psi = rng.uniform(-3, 3)
        pw = [rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0.0]
        pp = [pw[0] + dv * math.cos(psi), pw[1] + dv * math.sin(psi), 0.0]
        m = [-math.sin(psi), math.cos(psi), 0.0]  # +90 deg from Delta: b = +z
        av = port_arc_length(dv, cv, Lv, "port")
        o = f(pw, pp, m, cv, Lv, av, 0.0)
        tx, ty, th_t, th_w = planar(pw[0], pw[1], pp[0], pp[1], av, cv, Lv)
        err = max(abs(o["tip"][0] - tx), abs(o["tip"][1] - ty), abs(o["tip"][2]),
                  abs(o["tip_tangent"][0] - math.cos(th_t)), abs(o["tip_tangent"][1] - math.sin(th_t)),
                  abs(o["wrist_tangent"][0] - math.cos(th_w)), abs(o["wrist_tangent"][1] - math.sin(th_w)),
                  abs(o["normal"][2] - 1))
        require(err < 1e-12, f"planar reduction of the 3-D forward model: {err}")
    facts.append("in the world x-y plane (b = +z) the 3-D forward model is derive/forward.py's "
                 "(tip, tip and wrist angles)")
    return facts


def _quaternion_from_matrix(R) -> list[float]:
    """Scalar-last unit quaternion of a rotation matrix (Shepperd's branch on the largest term)."""
    tr = R[0][0] + R[1][1] + R[2][2]
    cands = [tr, R[0][0], R[1][1], R[2][2]]
    k = max(range(4), key=lambda i: cands[i])
    if k == 0:
        w = math.sqrt(1 + tr) / 2
        return [(R[2][1] - R[1][2]) / (4 * w), (R[0][2] - R[2][0]) / (4 * w),
                (R[1][0] - R[0][1]) / (4 * w), w]
    i = k - 1
    j, l = (i + 1) % 3, (i + 2) % 3
    qi = math.sqrt(1 + R[i][i] - R[j][j] - R[l][l]) / 2
    q = [0.0, 0.0, 0.0, (R[l][j] - R[j][l]) / (4 * qi)]
    q[i], q[j], q[l] = qi, (R[j][i] + R[i][j]) / (4 * qi), (R[l][i] + R[i][l]) / (4 * qi)
    return q


def sampled_poses(rng: random.Random, f) -> tuple:
    """A random bent configuration (port fixed) through ``f`` (:func:`numeric`): its arguments,
    f's outputs, the wrist and tip quaternions and a random sign hint, drawn from ``rng`` in
    that order (the golden vectors and the inversion's check depend on it)."""
    args = _args(random_configuration(rng, "port"), "port")
    o = f(*args)
    qw = _quaternion_from_matrix(o["wrist_frame"].tolist())
    qt = _quaternion_from_matrix(o["tip_frame"].tolist())
    return args, o, qw, qt, [rng.gauss(0, 1) for _ in range(3)]
