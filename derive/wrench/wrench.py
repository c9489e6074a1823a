"""A wrist force/torque sensor as the measurement: statics, identifiability, the inversions.

The paper's Discussion: "measuring the force and torque at the robot wrist is the most
feasible".  Here the wrist pose, the wrist wrench (fx_w, fy_w, mz_w: the force and the moment
about the wrist point that the robot applies to the shaft, world frame, shared/spec/dataset.md),
the calibrated port and the nominal EI replace the tip tracker.

Statics of the pinned shaft (eq. 1's loads, small deflection: every load normal to the chord
except an axial tip force that a linear beam does not feel).  With t = (cos phi, sin phi) and
n = (-sin phi, cos phi) the chord frame of eq. (9), the port pushes the shaft with -F_p n at
arc length a (F_p > 0 deflects to -y_m, eq. 1), the tip carries F_t n + f_ax t, the wrist
R_w n - f_ax t and a moment m_z:

    force  (n):  R_w - F_p + F_t = 0           moment about the wrist:  m_z - a F_p + L F_t = 0

Pinned (m_z = 0): F_t = F_p a / L, R_w = F_p (L - a) / L, and eq. (1) carries exactly these
shears (checked below), so mz_w is a consistency check only.  Clamped (the ``wrist_clamp``
effect): m_z is the clamp moment, F_p = (L R_w - m_z) / (L - a), F_t = (a R_w - m_z) / (L - a).

Unknowns against equations (pinned; the wrist position is measured): phi, a, F_p/EI and the
tip's axial force f_ax.  The wrench gives two equations (f.n = EI c (L - a) / L, f.t = -f_ax),
the calibrated port two (eq. 8: p_p - p_w = a t + y_m(a) n), the wrist angle one (eq. 13).
Five equations, four unknowns: the port and the wrench close the model alone (the inversion
below), theta_w is then a check.  f_ax enters f.t only: it is measured, and nothing else is.
What the wrench determines that the poses do not: F_p itself (the poses give F_p/EI only, so
EI now matters), the tip force in newtons, and, with the poses too, EI.  The reverse: the
poses give F_p/EI without any EI, and the port without a calibration; a wrench without a port
leaves a and F_p/EI undetermined (:func:`identifiability`).

The straight limit is regular: at F_p -> 0 the port gives a = |p_p - p_w| (eq. 18), phi its
direction, and J the lever Jacobian (eq. 17), continuously; no port_hint path is needed.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import sympy as sp

from ..codegen.to_casadi import Translator
from ..planar import beam, forward, inversion
from ..proof import require
from . import fast as wrench_fast

L, a, c = beam.L, beam.a, beam.c
x_w, y_w, theta_w = inversion.x_w, inversion.y_w, inversion.theta_w
x_p, y_p = forward.x_p, forward.y_p
fx, fy, mz = sp.symbols("fx_w fy_w mz_w", real=True)
EI = sp.Symbol("ei", positive=True)  # nominal bending stiffness, N m^2
phi = sp.Symbol("phi", real=True)  # chord angle, eq. (9)
F_p, F_t, R_w, M_w, f_ax = sp.symbols("F_p F_t R_w M_w f_ax", real=True)
c_t = sp.Symbol("c_t", real=True)  # F_t/EI (clamped model)

# --- statics ---------------------------------------------------------------------------------
def balance(m_z=0):
    """(F_p, F_t) from the wrist's normal force R_w and moment m_z: force and moment balance."""
    sol = sp.solve([R_w - F_p + F_t, m_z - a * F_p + L * F_t], [F_p, F_t], dict=True)[0]
    return sol[F_p], sol[F_t]


def clamped_deflection(x):
    """y(x) of a shaft clamped at the wrist along theta_w (y(0) = y'(0) = 0), port load -F_p
    at a, tip load F_t, free tip: cantilever superposition, in c = F_p/EI, c_t = F_t/EI."""
    left = -c * x**2 * (3 * a - x) / 6 + c_t * x**2 * (3 * L - x) / 6
    right = -c * a**2 * (3 * x - a) / 6 + c_t * x**2 * (3 * L - x) / 6
    return left, right


def check() -> list[str]:
    """The statics and the identifiability facts of this module (SymPy, then numerically)."""
    facts = []
    aa, bb = sp.symbols("a b", positive=True)
    LL = aa + bb
    xm = beam.x_m
    bb_ = LL - aa
    left = -c / 6 * (LL * bb_ * xm * (1 - bb_**2 / LL**2 - xm**2 / LL**2))  # eq. (1), x_m < a
    right = left - c / 6 * (xm - aa) ** 3  # eq. (1), x_m > a (bracket active)
    shear0 = sp.diff(left, xm, 3) * EI
    shearL = sp.diff(right, xm, 3) * EI
    Fp = c * EI
    require(sp.simplify(shear0 - Fp * bb / LL) == 0, "EI y'''(0+) = F_p (L - a) / L (eq. 1)")
    require(sp.simplify(-shearL - Fp * aa / LL) == 0, "-EI y'''(L-) = F_p a / L (eq. 1)")
    require(sp.simplify(sp.diff(left, xm, 2).subs(xm, 0)) == 0
            and sp.simplify(sp.diff(right, xm, 2).subs(xm, LL)) == 0, "y''(0) = y''(L) = 0")
    fp, ft = balance(0)
    require(sp.simplify(fp.subs({R_w: Fp * bb / LL, L: LL, a: aa}) - Fp) == 0
            and sp.simplify(ft.subs({R_w: Fp * bb / LL, L: LL, a: aa}) - Fp * aa / LL) == 0,
            "pinned statics: the shears of eq. (1) balance with no wrist moment")
    facts.append("pinned wrist: eq. (1) carries R_w = F_p (L - a)/L at the wrist, F_t = F_p a/L at "
                 "the tip, no moment at either end: mz_w = 0 is a consistency check")
    # clamped: the superposition solves EI y'''' = 0 with its conditions, and its wrist
    # reactions are the balance of the wrench
    lft, rgt = clamped_deflection(xm)
    conds = [lft.subs(xm, 0), sp.diff(lft, xm).subs(xm, 0),
             (lft - rgt).subs(xm, a), sp.diff(lft - rgt, xm).subs(xm, a),
             sp.diff(lft - rgt, xm, 2).subs(xm, a), sp.diff(rgt, xm, 2).subs(xm, L),
             (sp.diff(rgt, xm, 3) - sp.diff(lft, xm, 3)).subs(xm, a) + c,  # shear drop F_p/EI
             -sp.diff(rgt, xm, 3).subs(xm, L) - c_t]
    require(all(sp.simplify(e) == 0 for e in conds),
            "clamped: y(0) = y'(0) = 0, continuity, shear drop F_p, y''(L) = 0, EI y'''(L) = -F_t")
    R_c = EI * sp.diff(lft, xm, 3).subs(xm, 0)
    M_c = -EI * sp.diff(lft, xm, 2).subs(xm, 0)  # EI y''(0) = -m_z (the couple on the shaft)
    fp, ft = balance(M_w)
    require(sp.simplify(fp.subs({R_w: R_c, M_w: M_c}) - c * EI) == 0
            and sp.simplify(ft.subs({R_w: R_c, M_w: M_c}) - c_t * EI) == 0,
            "clamped: F_p = (L R_w - m_z)/(L - a), F_t = (a R_w - m_z)/(L - a)")
    facts.append("clamped wrist: mz_w is the clamp moment; with the normal wrist force it gives "
                 "F_p = (L R_w - mz_w)/(L - a) and F_t = (a R_w - mz_w)/(L - a)")
    facts += [f"identifiability: {line}" for line in identifiability()]
    facts += _check_inversion()
    facts += wrench_fast.check()
    return facts


# --- identifiability -------------------------------------------------------------------------
def _measurements(clamp: bool = False):
    """Every sensor axis as a function of the unknowns (pinned: x_w, y_w, phi, a, c, f_ax, EI;
    clamped: x_w, y_w, theta_w, a, c, c_t, f_ax, EI), by sensor name."""
    if not clamp:
        s0, sL = beam.wrist_slope(a, c, L), beam.tip_slope(a, c, L)
        ya = beam.port_deflection(a, c, L)
        t, n = sp.Matrix([sp.cos(phi), sp.sin(phi)]), sp.Matrix([-sp.sin(phi), sp.cos(phi)])
        f = EI * c * (L - a) / L * n - f_ax * t
        port = sp.Matrix([x_w, y_w]) + a * t + ya * n  # eq. (8)
        return {"wrist_pose": [x_w, y_w, phi + sp.atan(s0)],  # eq. (13)
                "tip_pose": [x_w + L * sp.cos(phi), y_w + L * sp.sin(phi), phi + sp.atan(sL)],
                "wrist_wrench": [f[0], f[1], sp.Integer(0)],
                "port_position": [port[0], port[1]]}, [x_w, y_w, phi, a, c, f_ax, EI]
    _, right = clamped_deflection(beam.x_m)
    yL, sL = right.subs(beam.x_m, L), sp.diff(right, beam.x_m).subs(beam.x_m, L)
    yA = clamped_deflection(a)[0]
    t, n = sp.Matrix([sp.cos(theta_w), sp.sin(theta_w)]), sp.Matrix([-sp.sin(theta_w), sp.cos(theta_w)])
    chi = sp.atan(yL / L)
    R = EI * (c - c_t)
    M = EI * (a * c - L * c_t)
    f = R * n - f_ax * t
    port = sp.Matrix([x_w, y_w]) + a * t + yA * n
    return {"wrist_pose": [x_w, y_w, theta_w],
            "tip_pose": [x_w + L * sp.cos(theta_w + chi), y_w + L * sp.sin(theta_w + chi),
                         theta_w + sp.atan(sL)],
            "wrist_wrench": [f[0], f[1], M],
            "port_position": [port[0], port[1]]}, [x_w, y_w, theta_w, a, c, c_t, f_ax, EI]


#: (model, sensors, with EI unknown, statement): the cases :func:`identifiability` checks.
CASES = (
    ("pinned", ("wrist_pose", "tip_pose"), False, "the paper's endpoint poses"),
    ("pinned", ("wrist_pose", "wrist_wrench", "port_position"), False,
     "wrist pose + wrench + calibrated port"),
    ("pinned", ("wrist_pose", "wrist_wrench"), False, "wrist pose + wrench without the port"),
    ("pinned", ("wrist_pose", "port_position"), False, "wrist pose + calibrated port"),
    ("pinned", ("wrist_pose", "tip_pose"), True, "the endpoint poses, EI unknown"),
    ("pinned", ("wrist_pose", "tip_pose", "wrist_wrench"), True, "poses + wrench, EI unknown"),
    ("clamped", ("wrist_pose", "tip_pose"), False, "clamped wrist, the endpoint poses"),
    ("clamped", ("wrist_pose", "tip_pose", "wrist_wrench"), False, "clamped wrist, poses + wrench"),
    ("clamped", ("wrist_pose", "wrist_wrench", "port_position"), False,
     "clamped wrist, wrist pose + wrench + port"),
)


def _rank(model, sensors, ei_unknown, bent=True, seed=3):
    meas, unknowns = _measurements(model == "clamped")
    rows = [e for s in sensors for e in meas[s]]
    # the axial tip force is only an unknown where a wrench could see it
    if "wrist_wrench" not in sensors:
        unknowns = [u for u in unknowns if u is not f_ax]
    if not ei_unknown:
        unknowns = [u for u in unknowns if u is not EI]
    H = sp.Matrix(rows).jacobian(unknowns)
    rng = np.random.default_rng(seed)
    worst = []
    for _ in range(3):
        vals = {L: 0.355, EI: 1.15, phi: rng.uniform(-1, 1), theta_w: rng.uniform(-1, 1),
                x_w: rng.uniform(-0.1, 0.1), y_w: rng.uniform(-0.1, 0.1), a: rng.uniform(0.25, 0.75) * 0.355,
                c: rng.uniform(2, 8) if bent else 0.0, c_t: rng.uniform(1, 4) if bent else 0.0,
                f_ax: rng.uniform(-1, 1)}
        Hn = np.array(H.subs(vals).evalf(30).tolist(), dtype=float)
        scale = np.abs(Hn).max(axis=0)
        sv = np.linalg.svd(Hn / np.where(scale > 0, scale, 1.0), compute_uv=False)
        worst.append(int((sv > 1e-9 * sv[0]).sum()))
    return min(worst), len(unknowns), len(rows)


def identifiability() -> list[str]:
    """Rank of the sensor equations against the unknowns, per case (bent and straight)."""
    out = []
    for model, sensors, ei_unknown, what in CASES:
        rank, n_unknown, n_eq = _rank(model, sensors, ei_unknown)
        line = f"{what}: {n_eq} equations, {n_unknown} unknowns, rank {rank}"
        if model == "pinned" and not ei_unknown:
            rank0, _, _ = _rank(model, sensors, ei_unknown, bent=False)
            line += f" (straight shaft: rank {rank0})"
        out.append(line + (": determined" if rank == n_unknown else ": NOT determined"))
    expected = [True, True, False, True, False, True, False, True, True]
    got = [line.endswith(": determined") for line in out]
    require(got == expected, f"identifiability as stated in the module docstring: {out}")
    straight = [line for line in out if "(straight shaft: rank 4)" in line]
    require(any(line.startswith("the paper's endpoint poses") for line in straight)
            and "(straight shaft: rank 6)" in out[1], "the wrench + port stay determined when straight")
    return out


# --- the pinned inversion (wrist pose + wrench + port), generated -----------------------------
PINNED_OUT = ["J11", "J12", "J21", "J22", "port_arc_length", "port_force_over_ei", "port_force",
              "port_deflection", "chord_angle", "tip_x", "tip_y", "tip_angle", "tip_force_x",
              "tip_force_y", "tip_force_axial", "wrist_angle_residual", "residual_eq18",
              "residual_force"]
CLAMPED_OUT = ["port_arc_length", "port_force_over_ei", "tip_force_over_ei", "port_force",
               "tip_force_normal", "clamp_moment", "tip_x", "tip_y", "tip_angle", "tip_force_x",
               "tip_force_y", "port_lateral_residual", "port_deflection"]
INPUTS = [("wrist_pose", 3), ("wrist_wrench", 3), ("port_position", 2), ("length", 1), ("ei", 1)]
#: Why a wrench estimate is flagged (the runtime's reasons, written into the manifest).
REASONS = {
    "outside": "the port is not between the wrist and the tip: |p_p - p_w| >= L (a not in (0, L))",
    "nonfinite": "the wrench inversion is not finite (deflection beyond the model)",
    "no_convergence": "the solve of eq. (18) and the wrist's normal force did not converge "
                      "(deflection too large for the small-deflection model)",
    "moment": "mz_w contradicts the pinned wrist far beyond its noise: the wrist transmits a "
              "moment (the wrist_clamp effect); use model='clamped'",
    "no_port": "a wrist wrench without a port calibration cannot determine the model (a and F_p/EI "
               "stay free): pass port_position",
}
#: Largest accepted residual of eq. (18) (per d^2) and of the normal force (per its scale): the
#: solve of derive/wrench/fast.py leaves ~1e-15 over its domain; beyond it a row is flagged.
NEWTON_TOL = 1e-12


def _unpack(x):
    return x["wrist_pose"], x["wrist_wrench"], x["port_position"], x["length"][0], x["ei"][0]


def pinned_builder(x):
    """The pinned inversion in CasADi: derive/wrench/fast.py's program (c in closed form given
    a, Newton on eq. 18 in a alone), then the loads, the tip, J."""
    wp, wr, pp, length, ei = _unpack(x)
    row = [wp[0], wp[1], wp[2], wr[0], wr[1], wr[2], pp[0], pp[1]]
    return wrench_fast.casadi_outputs(row, length, ei)


def clamped_builder(x):
    """The clamped inversion in CasADi: a along the clamp, the loads from the wrench, the tip."""
    wp, wr, pp, length, ei = _unpack(x)
    t = ca.vertcat(ca.cos(wp[2]), ca.sin(wp[2]))
    n = ca.vertcat(-ca.sin(wp[2]), ca.cos(wp[2]))
    rel = pp - wp[:2]
    a_k, v = ca.dot(rel, t), ca.dot(rel, n)  # small deflection: the port's axial coordinate is a
    R, M = ca.dot(wr[:2], n), wr[2]
    Fp_e, Ft_e = balance(M_w)
    sub = {R_w: R, M_w: M, L: length, a: a_k}
    Fp, Ft = Translator(sub)(Fp_e), Translator(sub)(Ft_e)
    left, right = clamped_deflection(beam.x_m)
    vals = {a: a_k, L: length, c: Fp / ei, c_t: Ft / ei}
    y_a = Translator({**vals, beam.x_m: a_k})(left)
    y_L = Translator({**vals, beam.x_m: length})(right)
    s_L = Translator({**vals, beam.x_m: length})(sp.diff(right, beam.x_m))
    chi = ca.atan(y_L / length)  # the tip sits at L (cos, sin)(theta_w + chi), as derive/effects/effects.py
    tip = wp[:2] + length * ca.vertcat(ca.cos(wp[2] + chi), ca.sin(wp[2] + chi))
    f_tip = Fp * n - wr[:2]
    # y(a) in the clamp frame: the shape's deflection at the port (WrenchEstimate.port_deflection)
    return [a_k, Fp / ei, Ft / ei, Fp, Ft, M, tip[0], tip[1], wp[2] + ca.atan(s_L), f_tip[0],
            f_tip[1], v - y_a, y_a]


def _check_inversion() -> list[str]:
    """Noise-free round trips at random configurations: forward model -> wrench -> inversion."""
    rng = np.random.default_rng(21)
    sx = {n: ca.SX.sym(n, w) for n, w in INPUTS}
    fp = ca.Function("p", [sx[n] for n, _ in INPUTS], [ca.vertcat(*pinned_builder(sx))])
    fc = ca.Function("c", [sx[n] for n, _ in INPUTS], [ca.vertcat(*clamped_builder(sx))])
    meas, unknowns = _measurements(False)
    fmeas = sp.lambdify(unknowns + [L], [meas["wrist_pose"], meas["tip_pose"], meas["wrist_wrench"],
                                         meas["port_position"]])
    measc, unkc = _measurements(True)
    fmeasc = sp.lambdify(unkc + [L], [measc["wrist_pose"], measc["tip_pose"], measc["wrist_wrench"],
                                      measc["port_position"]])
    worst, worst_c, lever_gap = 0.0, 0.0, 0.0
    for k in range(12):
        Lv, ei = 0.355, rng.uniform(0.8, 1.5)
        av = rng.uniform(0.15, 0.85) * Lv
        cv = 0.0 if k == 0 else rng.uniform(-8, 8)
        ph, fa = rng.uniform(-3, 3), rng.uniform(-2, 2)
        wp, tp, wr, pp = fmeas(0.01, -0.02, ph, av, cv, fa, ei, Lv)
        out = np.asarray(fp(wp, wr, pp, Lv, ei)).ravel()
        got = [out[4], out[5], out[9], out[10], out[11]]
        want = [av, cv, tp[0], tp[1], tp[2]]
        worst = max(worst, max(abs(g - w) for g, w in zip(got, want)))
        if k == 0:  # the straight shaft: the lever Jacobian, eq. (17)
            d = np.hypot(pp[0] - wp[0], pp[1] - wp[1])
            u = (np.array(pp) - np.array(wp[:2])) / d
            lever = np.eye(2) - Lv / d * (np.eye(2) - np.outer(u, u))
            lever_gap = float(np.abs(out[:4] - lever.ravel()).max())
        cv2, ct = rng.uniform(-6, 6), rng.uniform(-3, 3)
        wp, tp, wr, pp = fmeasc(0.01, -0.02, ph, av, cv2, ct, fa, ei, Lv)
        outc = np.asarray(fc(wp, wr, pp, Lv, ei)).ravel()
        ya_c = float(clamped_deflection(a)[0].subs({a: av, c: cv2, c_t: ct, L: Lv}))
        worst_c = max(worst_c, max(abs(outc[0] - av), abs(outc[1] - cv2), abs(outc[2] - ct),
                                   abs(outc[6] - tp[0]), abs(outc[7] - tp[1]), abs(outc[8] - tp[2]),
                                   abs(outc[11]), abs(outc[12] - ya_c)))
    require(worst < 1e-10, f"pinned wrench inversion recovers a, F_p/EI and the tip: {worst}")
    require(worst_c < 1e-10, f"clamped wrench inversion recovers a, F_p, F_t and the tip: {worst_c}")
    require(lever_gap < 1e-12, f"straight shaft: the wrench inversion's J is the lever: {lever_gap}")
    return [f"pinned wrench inversion recovers a, F_p/EI and the tip pose (max error {worst:.1e}, "
            "12 random configurations, one straight)",
            f"straight shaft: its J equals the lever Jacobian (max difference {lever_gap:.1e})",
            f"clamped wrench inversion recovers a, F_p/EI, F_t/EI, y(a) and the tip pose "
            f"(max error {worst_c:.1e})"]
