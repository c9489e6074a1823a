"""Fusing any subset of {wrist pose, tip pose, wrist wrench, calibrated port}: weighted least
squares over the pinned shaft's state, generated with its sensitivities.

State theta = (x_w, y_w, phi, a, c): the wrist position (m), the chord angle (eq. 9, rad), the
port arc length (m) and F_p/EI (1/m^2); the nominal EI is an input.  Every sensor axis is a
function of the state (derive/wrench/wrench.py, ``_measurements``): the wrist pose (x_w, y_w, eq. 13),
the tip pose (eqs. 6, 14), the port (eq. 8) and the wrench.  The wrench's axial part measures
only the tip's axial force, so it is profiled out: its normal part f.n(phi) = EI c (L - a)/L is
the residual, with the variance n^T diag(sd_fx^2, sd_fy^2) n; mz_w (0 for the pinned wrist)
enters the chi-square only.  A sensor is absent when its weights (1/sd^2) are 0.

``fuse`` runs FUSE_STEPS Gauss-Newton steps (Levenberg damping 1e-9 of the diagonal, which
leaves the fixed point unchanged; a component no sensor sees keeps its start) from a start
the runtime gives, and returns the state, J (derive/planar/jacobian.py's compact form at the
state's own port), the information matrix
H^T W H (the inverse is the first-order covariance of the state), dJ/dtheta and the derived
quantities with their derivatives, so the runtime propagates the covariance through
generated sensitivities only.  A singular information matrix is the flag that the subset
cannot determine the model (flexjac.fusion names the direction).

The clamped wrist (the ``wrist_clamp`` effect, ``fuse_clamped``): the state is (x_w, y_w,
theta_w, a, F_p/EI, F_t/EI), every axis from derive/wrench/wrench.py's clamped statics (the
cantilever superposition), the wrench's normal part R_w = EI (c - c_t) and its moment
mz_w = EI (a c - L c_t), the clamp moment, as residuals.  No flexion Jacobian: none is derived
for the clamped wrist.
"""

from __future__ import annotations

import casadi as ca
import sympy as sp

from ..codegen.to_casadi import Translator
from ..planar import beam, jacobian
from . import wrench

FUSE_STEPS = 10
DAMPING = 1e-9
STATE = ("x_w", "y_w", "chord_angle", "port_arc_length", "port_force_over_ei")
#: The sensor axes in the order of the ``weights`` input (1/sd^2 each; 0: absent).
AXES = ("x_w", "y_w", "theta_w", "x_t", "y_t", "theta_t", "fx_w", "fy_w", "mz_w", "x_p", "y_p")
DERIVED = ("port_x", "port_y", "tip_x", "tip_y", "tip_angle", "wrist_angle", "port_force")
FUSE_OUT = (list(STATE) + ["J11", "J12", "J21", "J22"]
            + [f"info_{i}{j}" for i in range(5) for j in range(5)]
            + [f"dJ{k}_d{j}" for k in range(4) for j in range(5)]
            + list(DERIVED) + [f"d{q}_d{j}" for q in DERIVED for j in range(5)]
            + ["chi2", "last_step"])
INPUTS = [("wrist_pose", 3), ("tip_pose", 3), ("wrist_wrench", 3), ("port_position", 2),
          ("weights", 11), ("length", 1), ("ei", 1), ("start", 5)]


def _wrap(x):
    return ca.atan2(ca.sin(x), ca.cos(x))


def model(th, length, ei):
    """(h: the 10 predicted axes but mz (the wrench axes as f.n), derived, J) at state th (SX)."""
    xw, yw, p, av, cv = (th[i] for i in range(5))
    sym = {beam.a: av, beam.c: cv, beam.L: length}
    tr = Translator(sym)
    s0 = tr(beam.wrist_slope(beam.a, beam.c, beam.L))
    sL = tr(beam.tip_slope(beam.a, beam.c, beam.L))
    ya = tr(beam.port_deflection(beam.a, beam.c, beam.L))
    dya = tr(sp.diff(beam.port_deflection(beam.a, beam.c, beam.L), beam.a))
    t = ca.vertcat(ca.cos(p), ca.sin(p))
    n = ca.vertcat(-ca.sin(p), ca.cos(p))
    wrist_angle = p + ca.atan(s0)  # eq. (13)
    tip = ca.vertcat(xw, yw) + length * t  # eq. (6)
    tip_angle = p + ca.atan(sL)  # eq. (14)
    port = ca.vertcat(xw, yw) + av * t + ya * n  # eq. (8)
    normal_force = ei * cv * (length - av) / length  # R_w = F_p (L - a)/L
    Jsym = jacobian.compact_flexion_jacobian(*sp.symbols("tx ty"), beam.a, *sp.symbols("ya dya"), beam.L)
    jt = Translator({sp.Symbol("tx"): t[0], sp.Symbol("ty"): t[1], beam.a: av, sp.Symbol("ya"): ya,
                     sp.Symbol("dya"): dya, beam.L: length})
    J = ca.vertcat(*[jt(Jsym[i, j]) for i in range(2) for j in range(2)])  # eq. (5)
    derived = ca.vertcat(port[0], port[1], tip[0], tip[1], tip_angle, wrist_angle, ei * cv)
    return (xw, yw, wrist_angle, tip[0], tip[1], tip_angle, n, normal_force, port), derived, J


def residuals(th, x):
    """(e: the 10 weighted-axis residuals z - h, w: their weights) at state th."""
    wp, tp, wr, pp, w = x["wrist_pose"], x["tip_pose"], x["wrist_wrench"], x["port_position"], x["weights"]
    (xw, yw, wa, xt, yt, ta, n, fn, port), _, _ = model(th, x["length"][0], x["ei"][0])
    e = ca.vertcat(wp[0] - xw, wp[1] - yw, _wrap(wp[2] - wa), tp[0] - xt, tp[1] - yt, _wrap(tp[2] - ta),
                   ca.dot(wr[:2], n) - fn, pp[0] - port[0], pp[1] - port[1])
    # the normal force's weight: 1 / (n^T diag(1/w_fx, 1/w_fy) n), 0 if either axis is absent
    w_n = w[6] * w[7] / (n[0] ** 2 * w[7] + n[1] ** 2 * w[6] + 1e-300)
    weights = ca.vertcat(w[0], w[1], w[2], w[3], w[4], w[5], w_n, w[9], w[10])
    return e, weights


def fuse_builder(x):
    th = x["start"]
    sym = ca.SX.sym("th", 5)
    e_s, w_s = residuals(sym, x)
    E_s = ca.jacobian(e_s, sym)

    def step(at):
        return ca.substitute([e_s, w_s, E_s], [sym], [at])
    last = ca.SX(0)
    for _ in range(FUSE_STEPS):
        e, w, E = step(th)
        A = E.T @ ca.diag(w) @ E
        g = E.T @ (w * e)
        # a component no sensor sees (a zero diagonal) keeps its start: g is exactly 0 there;
        # a regularization of the others would slow down their weakest direction
        dA = ca.diag(A)
        eps = ca.if_else(dA == 0, 1e-12 * ca.sum1(dA) + 1e-300, 0)
        A = A + ca.diag(DAMPING * dA + eps)
        delta = -ca.solve(A, g)
        th = th + delta
        last = ca.norm_inf(delta / ca.vertcat(x["length"][0], x["length"][0], 1, x["length"][0],
                                              1 / x["length"][0] ** 2))
    e, w, E = step(th)
    info = E.T @ ca.diag(w) @ E
    sym2 = ca.SX.sym("th2", 5)
    _, derived_s, J_s = model(sym2, x["length"][0], x["ei"][0])
    J, dJ, derived, dderived = ca.substitute(
        [J_s, ca.jacobian(J_s, sym2), derived_s, ca.jacobian(derived_s, sym2)], [sym2], [th])
    chi2 = ca.sum1(w * e**2) + x["weights"][8] * x["wrist_wrench"][2] ** 2
    out = [th[i] for i in range(5)] + [J[i] for i in range(4)]
    out += [info[i, j] for i in range(5) for j in range(5)]
    out += [dJ[k, j] for k in range(4) for j in range(5)]
    out += [derived[i] for i in range(len(DERIVED))]
    out += [dderived[q, j] for q in range(len(DERIVED)) for j in range(5)]
    return [ca.densify(v) for v in out + [chi2, last]]  # structural zeros as stored 0


def information_builder(x):
    """H^T W H at the state ``start`` (the runtime's a-priori test of the subset)."""
    e, w = residuals(x["start"], x)
    E = ca.jacobian(e, x["start"])
    info = E.T @ ca.diag(w) @ E
    return [ca.densify(info[i, j]) for i in range(5) for j in range(5)]


def specs():
    """The functions of the generated/wrench artifact."""
    from ..codegen.spec import Spec, sized_inputs

    return [
        Spec("pinned_inversion", "Wrist pose + wrist wrench + calibrated port -> a, F_p/EI, the loads, "
             "the tip pose and J_i (pinned wrist; F_p/EI in closed form given a, Newton on eq. 18 in a).",
             sized_inputs(wrench.INPUTS), wrench.PINNED_OUT, builder=wrench.pinned_builder),
        Spec("clamped_inversion", "Clamped wrist (wrist_clamp): a along the clamp, F_p and F_t from "
             "the wrench with its clamp moment, the tip pose, the port's lateral residual.",
             sized_inputs(wrench.INPUTS), wrench.CLAMPED_OUT, builder=wrench.clamped_builder),
        Spec("fuse", f"Weighted least squares over (x_w, y_w, phi, a, F_p/EI) from any sensor "
             f"subset ({FUSE_STEPS} Gauss-Newton steps from 'start'); J, information matrix, "
             "sensitivities.", sized_inputs(INPUTS), FUSE_OUT, builder=fuse_builder),
        Spec("information", "The information matrix H^T W H of the fused sensors at 'start' "
             "(row-major 5 x 5): singular when the subset cannot determine the model.",
             sized_inputs(INPUTS), [f"info_{i}{j}" for i in range(5) for j in range(5)],
             builder=information_builder),
        Spec("fuse_clamped", f"The clamped wrist (wrist_clamp, mz_w the clamp moment): weighted "
             f"least squares over (x_w, y_w, theta_w, a, F_p/EI, F_t/EI), {FUSE_STEPS} Gauss-Newton "
             "steps from 'start'; information matrix, derived quantities and their sensitivities.",
             sized_inputs(CLAMPED_INPUTS), CLAMPED_OUT, builder=fuse_clamped_builder),
        Spec("information_clamped", "The clamped model's information matrix at 'start' "
             "(row-major 6 x 6).", sized_inputs(CLAMPED_INPUTS),
             [f"info_{i}{j}" for i in range(6) for j in range(6)], builder=information_clamped_builder),
    ]


# --- the clamped wrist (the wrist_clamp effect): mz_w is the clamp moment ---------------------
#: State of the clamped shaft: the wrist position, the clamp angle theta_w, a, F_p/EI, F_t/EI.
CLAMPED_STATE = ("x_w", "y_w", "wrist_angle", "port_arc_length", "port_force_over_ei",
                 "tip_force_over_ei")
CLAMPED_DERIVED = ("port_x", "port_y", "tip_x", "tip_y", "tip_angle", "port_force", "tip_force",
                   "clamp_moment")
CLAMPED_OUT = (list(CLAMPED_STATE) + [f"info_{i}{j}" for i in range(6) for j in range(6)]
               + list(CLAMPED_DERIVED) + [f"d{q}_d{j}" for q in CLAMPED_DERIVED for j in range(6)]
               + ["chi2", "last_step"])


def clamped_model(th, length, ei):
    """(wrist pose, tip pose, n, wrist normal force, clamp moment, port; derived) at state th
    (SX): derive/wrench/wrench.py's clamped statics (the cantilever superposition, a free tip)."""
    xw, yw, thw, av, cv, ctv = (th[i] for i in range(6))
    left, right = wrench.clamped_deflection(beam.x_m)
    vals = {beam.a: av, beam.L: length, beam.c: cv, wrench.c_t: ctv}
    y_a = Translator({**vals, beam.x_m: av})(left)
    y_L = Translator({**vals, beam.x_m: length})(right)
    s_L = Translator({**vals, beam.x_m: length})(sp.diff(right, beam.x_m))
    t = ca.vertcat(ca.cos(thw), ca.sin(thw))
    n = ca.vertcat(-ca.sin(thw), ca.cos(thw))
    chi = ca.atan(y_L / length)  # the tip at L (cos, sin)(theta_w + chi), as clamped_builder
    tip = ca.vertcat(xw, yw) + length * ca.vertcat(ca.cos(thw + chi), ca.sin(thw + chi))
    tip_angle = thw + ca.atan(s_L)
    port = ca.vertcat(xw, yw) + av * t + y_a * n
    normal_force = ei * (cv - ctv)  # R_w = F_p - F_t (force balance)
    moment = ei * (av * cv - length * ctv)  # m_z = a F_p - L F_t (moment balance)
    derived = ca.vertcat(port[0], port[1], tip[0], tip[1], tip_angle, ei * cv, ei * ctv, moment)
    return (xw, yw, thw, tip, tip_angle, n, normal_force, moment, port), derived


def clamped_residuals(th, x):
    """(e, w): the residuals of every axis (the wrench's normal part and its moment) and weights."""
    wp, tp, wr, pp, w = x["wrist_pose"], x["tip_pose"], x["wrist_wrench"], x["port_position"], x["weights"]
    (xw, yw, thw, tip, ta, n, fn, mz, port), _ = clamped_model(th, x["length"][0], x["ei"][0])
    e = ca.vertcat(wp[0] - xw, wp[1] - yw, _wrap(wp[2] - thw), tp[0] - tip[0], tp[1] - tip[1],
                   _wrap(tp[2] - ta), ca.dot(wr[:2], n) - fn, wr[2] - mz, pp[0] - port[0],
                   pp[1] - port[1])
    w_n = w[6] * w[7] / (n[0] ** 2 * w[7] + n[1] ** 2 * w[6] + 1e-300)
    weights = ca.vertcat(w[0], w[1], w[2], w[3], w[4], w[5], w_n, w[8], w[9], w[10])
    return e, weights


def _gauss_newton(x, residual_fn, n_state, scale):
    """FUSE_STEPS damped Gauss-Newton steps from x["start"] (as fuse_builder): (state, e, w, E,
    the last step scaled by ``scale``)."""
    th = x["start"]
    sym = ca.SX.sym("th", n_state)
    e_s, w_s = residual_fn(sym, x)
    E_s = ca.jacobian(e_s, sym)
    last = ca.SX(0)
    for _ in range(FUSE_STEPS):
        e, w, E = ca.substitute([e_s, w_s, E_s], [sym], [th])
        A = E.T @ ca.diag(w) @ E
        dA = ca.diag(A)
        eps = ca.if_else(dA == 0, 1e-12 * ca.sum1(dA) + 1e-300, 0)
        delta = -ca.solve(A + ca.diag(DAMPING * dA + eps), E.T @ (w * e))
        th = th + delta
        last = ca.norm_inf(delta / scale)
    e, w, E = ca.substitute([e_s, w_s, E_s], [sym], [th])
    return th, e, w, E, last


def fuse_clamped_builder(x):
    L_ = x["length"][0]
    scale = ca.vertcat(L_, L_, 1, L_, 1 / L_**2, 1 / L_**2)
    th, e, w, E, last = _gauss_newton(x, clamped_residuals, 6, scale)
    info = E.T @ ca.diag(w) @ E
    sym2 = ca.SX.sym("th2", 6)
    _, derived_s = clamped_model(sym2, L_, x["ei"][0])
    derived, dderived = ca.substitute([derived_s, ca.jacobian(derived_s, sym2)], [sym2], [th])
    out = [th[i] for i in range(6)] + [info[i, j] for i in range(6) for j in range(6)]
    out += [derived[i] for i in range(len(CLAMPED_DERIVED))]
    out += [dderived[q, j] for q in range(len(CLAMPED_DERIVED)) for j in range(6)]
    return [ca.densify(v) for v in out + [ca.sum1(w * e**2), last]]


def information_clamped_builder(x):
    e, w = clamped_residuals(x["start"], x)
    E = ca.jacobian(e, x["start"])
    info = E.T @ ca.diag(w) @ E
    return [ca.densify(info[i, j]) for i in range(6) for j in range(6)]


CLAMPED_INPUTS = INPUTS[:-1] + [("start", 6)]
