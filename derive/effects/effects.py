"""The paper's model with the missing effects of shared/spec/dataset.md as options.

Each effect changes the small-deflection beam in closed form (derived and
checked here in SymPy); only the equilibrium of the shaft through the port is
solved numerically (unrolled Newton, in the generated code):

- ``distributed_load`` q (N/m, world -y): adds the uniform-load shape to the
  beam, w = -q cos(phi) per unit length normal to the model x axis; the
  moment balance about the wrist becomes F_p a = F_t L + w L^2 / 2.
- ``wrist_clamp``: the wrist holds the recorded theta_w; the beam is a
  cantilever from the wrist (port force at a, tip force at L, load w) in the
  frame of theta_w, instead of simply supported on the chord.
- ``tip_angle_bias`` beta (rad): recorded theta_t = true theta_t + beta.
- ``stiffness_scale`` kappa: the beam bends as kappa EI.
- ``port_compliance`` k (N/m): the port sits at p_p + F_p n / k, n the
  model +y_m axis (the shaft pushes the port with F_p along +y_m).
- ``large_deflection``: no closed form (the elastica is a nonlinear
  boundary-value problem); it is evaluated numerically at run time by
  ``flexjac.elastica_model`` and is not part of the generated code.
- ``tip_sensor_offset`` d (m): the recorded tip pose is the shaft point at
  arc length s = L - d and the tangent there (:func:`sensor_pose`: the model
  shape at x_m = s, kept at the distance s from the wrist as the tip is at L).
- ``wrist_angle_scale`` epsilon: recorded theta_w = (1 + epsilon) true theta_w.
  The model takes the true angle theta_w / (1 + epsilon) (the clamp angle of a
  clamped wrist) and predicts the recorded one, (1 + epsilon) times its own
  (:func:`recorded_wrist_angle`: a clamped wrist then predicts the recorded
  value exactly, a pinned one its equilibrium angle scaled).
- ``wrench_scale`` g: the wrist force/torque sensor reads g times the wrist
  wrench plus a constant offset (:func:`recorded_wrench`).  No pose depends on
  it (``WRENCH_ONLY``): it is no parameter of the generated code, and diagnose's
  wrench section (flexjac.diagnose.wrench_check) fits it against the statics
  the poses imply (:func:`port_tilt`, :func:`clamped_port_slope`).
- ``stream_lag`` tau: couples rows (the configuration of a recorded tip pose
  is interpolated in time from its neighbours), so it is no function of one
  row and not generated: ``flexjac.stream_lag`` applies it at run time, for
  diagnose and for load_model alike.

Model frames.  Pinned wrist: the chord frame (wrist at 0, tip on the x_m
axis at L, angle phi, eqs. 6-9).  Clamped wrist: the frame of theta_w.  In
both the port sits at model coordinates (a, y_m(a)) (so a^2 + y_m(a)^2 =
d^2, eq. 18) and the tip force enters by its component normal to the
model x axis, F_t = f . n (axial force does not bend a linear beam).
"""

from __future__ import annotations

import math

import casadi as ca
import sympy as sp

from ..codegen.to_casadi import Translator
from ..planar import beam
from ..proof import require

EFFECTS = ("none", "distributed_load", "wrist_clamp", "tip_angle_bias", "stiffness_scale",
           "port_compliance", "large_deflection", "tip_sensor_offset", "stream_lag",
           "wrist_angle_scale", "wrench_scale")
#: effect -> (parameter name, unit, neutral value); None: the effect has no parameter
PARAMETERS = {
    "distributed_load": ("q_n_per_m", "N/m", 0.0),
    "tip_angle_bias": ("beta_rad", "rad", 0.0),
    "stiffness_scale": ("kappa", "-", 1.0),
    "port_compliance": ("k_n_per_m", "N/m", math.inf),
    "tip_sensor_offset": ("d_m", "m", 0.0),
    "stream_lag": ("tau_s", "s", 0.0),
    "wrist_angle_scale": ("epsilon", "-", 0.0),
    "wrench_scale": ("gain", "-", 1.0),
    "wrist_clamp": None,
    "large_deflection": None,
    "none": None,
}
#: Effects evaluated at run time, not in the generated code (see the module docstring).
RUNTIME = ("large_deflection", "stream_lag")
#: Effects of the wrist force/torque sensor's reading alone: no pose depends on them.
WRENCH_ONLY = ("wrench_scale",)
NEWTON_STEPS = 8

x, a, L = beam.x_m, beam.a, beam.L
c = beam.c  # F_p / (kappa EI), 1/m^2
w = sp.Symbol("w", real=True)  # normal load / (kappa EI), 1/m^3, +y_m positive
ct = sp.Symbol("c_t", real=True)  # F_t / (kappa EI), 1/m^2


def udl_pinned(x, w, L):
    """Simply supported beam under a uniform load w (per EI, +y_m): w x (L^3 - 2 L x^2 + x^3)/24."""
    return w * x * (L**3 - 2 * L * x**2 + x**3) / 24


def pinned_shape(x, a, c, w, L):
    """Chord-frame shape: eq. (1) (port force F_p at a) plus the uniform load."""
    return beam.deflection(x, a, c, L) + udl_pinned(x, w, L)


def clamped_branches(x, a, c, ct, w, L):
    """Cantilever from the clamped wrist, (x <= a, x >= a): port force -F_p at a,
    tip force F_t at L, uniform load w (all per kappa EI)."""
    tip = ct * x**2 * (3 * L - x) / 6
    load = w * x**2 * (6 * L**2 - 4 * L * x + x**2) / 24
    return (-c * x**2 * (3 * a - x) / 6 + tip + load, -c * a**2 * (3 * x - a) / 6 + tip + load)


def clamped_shape(x, a, c, ct, w, L):
    left, right = clamped_branches(x, a, c, ct, w, L)
    return sp.Piecewise((left, x <= a), (right, True))


def sensor_pose(y, x, s):
    """The shaft point at arc length ``s`` of the model shape ``y(x)`` (small deflection:
    arc length = x_m), as (distance from the wrist, its direction and the tangent's, both
    relative to the model x axis).  The distance is s, as the tip's is L (eq. 6 for the
    pinned chord; the clamped tip alike), so that s = L gives the tip."""
    y_s = y.subs(x, s)
    return s, sp.atan2(y_s, s), sp.atan(sp.diff(y, x).subs(x, s))


def recorded_wrist_angle(angle, epsilon):
    """The wrist encoder's reading of the true wrist angle: (1 + epsilon) angle."""
    return (1 + epsilon) * angle


def recorded_wrench(wrench, gain, offset):
    """The F/T sensor's reading of the wrist wrench (fx_w, fy_w, mz_w): gain * wrench + offset."""
    return gain * wrench + offset


def port_tilt(a, c, w, L):
    """The shaft's tangent at the port turned from the wrist-to-port line, pinned (small
    deflection): y'(a) - y(a)/a of eq. (1) + the uniform load; a frictionless port pushes
    normal to the shaft, so its force leans by this angle from the normal of that line."""
    y = pinned_shape(x, a, c, w, L)
    return sp.factor(sp.simplify((sp.diff(y, x) - y / x).subs(x, a)))


def pinned_area(a, c, w, L):
    """The integral of the pinned shape over the chord, int_0^L y dx (eq. 1 + the uniform
    load): the deflection's share of a distributed load's moment about the wrist."""
    return w * L**5 / 120 - c * a * (L**3 - 2 * L * a**2 + a**3) / 24


def clamped_port_slope(a, c, ct, w, L):
    """The clamped shaft's slope at the port in the frame of theta_w, y'(a)."""
    return sp.factor(sp.diff(clamped_branches(x, a, c, ct, w, L)[0], x).subs(x, a))


def pinned_port_force(a, ct, w, L):
    """Moment balance about the wrist pin: F_p a = F_t L + w L^2 / 2 (all per kappa EI)."""
    return (ct * L + w * L**2 / 2) / a


def check() -> list[str]:
    """The closed-form shapes solve the beam equation with their boundary conditions."""
    aa, bb = sp.symbols("a b", positive=True)
    LL = aa + bb
    facts = []
    y = udl_pinned(x, w, LL)
    require(sp.simplify(sp.diff(y, x, 4) - w) == 0,
            "sp.simplify(sp.diff(y, x, 4) - w) == 0")
    require(sp.simplify(y.subs(x, 0)) == 0 and sp.simplify(y.subs(x, LL)) == 0,
            "sp.simplify(y.subs(x, 0)) == 0 and sp.simplify(y.subs(x, LL)) == 0")
    require(sp.simplify(sp.diff(y, x, 2).subs(x, 0)) == 0 and sp.simplify(sp.diff(y, x, 2).subs(x, LL)) == 0,
            "uniform load, pinned: y'' = 0 at both ends")
    facts.append("uniform load, pinned: EI y'''' = w, y = y'' = 0 at both ends")
    yl, yr = clamped_branches(x, aa, c, ct, w, LL)
    require(sp.simplify(yl.subs(x, 0)) == 0 and sp.simplify(sp.diff(yl, x).subs(x, 0)) == 0,
            "sp.simplify(yl.subs(x, 0)) == 0 and sp.simplify(sp.diff(yl, x).subs(x, 0)) == 0")
    require(sp.simplify((yl - yr).subs(x, aa)) == 0,
            "sp.simplify((yl - yr).subs(x, aa)) == 0")
    require(sp.simplify(sp.diff(yl - yr, x).subs(x, aa)) == 0,
            "sp.simplify(sp.diff(yl - yr, x).subs(x, aa)) == 0")
    require(sp.simplify(sp.diff(yl - yr, x, 2).subs(x, aa)) == 0,
            "no moment jump at the port")
    require(sp.simplify(sp.diff(yr, x, 3).subs(x, aa) - sp.diff(yl, x, 3).subs(x, aa) + c) == 0,
            "-F_p jump")
    require(sp.simplify(sp.diff(yr, x, 2).subs(x, LL)) == 0,
            "free tip: no moment")
    require(sp.simplify(sp.diff(yr, x, 3).subs(x, LL) + ct) == 0,
            "shear at the tip = F_t")
    require(sp.simplify(sp.diff(yr, x, 4) - w) == 0,
            "sp.simplify(sp.diff(yr, x, 4) - w) == 0")
    facts.append("clamped wrist: y(0) = y'(0) = 0, continuity at the port, shear jump -F_p, "
                 "free tip (y''(L) = 0, EI y'''(L) = -F_t), EI y'''' = w")
    # the pinned moment balance.  The shape's y''(0) = 0 holds for any port force (eq. 1 is
    # simply supported), so it does not test the balance; the tip's shear does: with F_p from
    # the balance the tip support carries exactly the tip force, EI y'''(L) = -F_t (the
    # clamped branch's convention above); any other F_p leaves a residual reaction there.
    yp = pinned_shape(x, aa, pinned_port_force(aa, ct, w, LL), w, LL)
    moment = sp.diff(yp, x, 2)
    require(sp.simplify(moment.subs(x, 0)) == 0 and sp.simplify(moment.subs(x, LL)) == 0,
            "pinned: no moment at the wrist pin or the tip")
    require(sp.simplify(sp.diff(yp, x, 3).subs(x, LL) + ct) == 0,
            "pinned: the tip's shear is F_t (the moment balance about the wrist)")
    facts.append("pinned: F_p a = F_t L + w L^2/2 leaves no moment at the wrist or the tip and "
                 "the tip force as the tip's shear (EI y'''(L) = -F_t)")
    # the tip sensor: at d = 0 it is the tip (pinned: on the chord, y(L) = 0); a straight
    # shaft puts it at L - d along the axis with the axis' tangent
    dd = sp.Symbol("d", nonnegative=True)
    dist, direction, tangent = sensor_pose(yp, x, LL - dd)
    require(sp.simplify(direction.subs(dd, 0)) == 0, "pinned: the sensor at d = 0 is the tip")
    require(sp.simplify(tangent.subs(dd, 0) - sp.atan(sp.diff(yp, x).subs(x, LL))) == 0,
            "the sensor's tangent at d = 0 is the tip's")
    s_pos = sp.Symbol("s", positive=True)  # L - d > 0 (d < L / 2)
    straight = sensor_pose(sp.Integer(0) * x, x, s_pos)
    require(straight[1] == 0 and straight[2] == 0 and straight[0] == s_pos,
            "straight shaft: the sensor sits at L - d on the axis")
    facts.append("tip_sensor_offset: the shaft point at s = L - d is the tip at d = 0 and "
                 "L - d along a straight shaft")
    # the encoder: a clamped wrist holds theta / (1 + eps), whose reading is theta again
    th, eps = sp.symbols("theta epsilon", real=True)
    require(sp.simplify(recorded_wrist_angle(th / (1 + eps), eps) - th) == 0,
            "clamped: the recorded wrist angle is reproduced")
    facts.append("wrist_angle_scale: a clamped wrist at the true angle theta_w / (1 + eps) "
                 "reads theta_w")
    # the F/T sensor: at g = 1, o = 0 the reading is the wrench; (reading - o) / g undoes it
    gg, oo, ww = sp.symbols("g o W", real=True)
    require(recorded_wrench(ww, 1, 0) == ww, "wrench_scale: g = 1, o = 0 reads the wrench")
    require(sp.simplify((recorded_wrench(ww, gg, oo) - oo) / gg - ww) == 0,
            "wrench_scale: (reading - o) / g is the wrench")
    facts.append("wrench_scale: the reading g W + o is the wrench at g = 1, o = 0, and "
                 "(reading - o) / g recovers it")
    # the port force's direction: normal to the shaft at the port, which the wrist-to-port
    # line's normal misses by y'(a) - y(a)/a (eqs. 1, 2, 10; the uniform load's share added)
    tilt = port_tilt(aa, c, w, LL)
    require(sp.simplify(tilt - (c * aa**2 * bb / (3 * LL) + w * aa**2 * (3 * aa - 4 * LL) / 24)) == 0,
            "pinned: port tilt = c a^2 b / (3 L) + w a^2 (3 a - 4 L) / 24")
    require(sp.simplify(tilt.subs(w, 0) - (beam.slope(aa, aa, c, LL)
                                           - beam.port_deflection(aa, c, LL) / aa)) == 0,
            "pinned: the tilt is eq. (2) at a less eq. (10) over a")
    facts.append("pinned port tilt from the wrist-to-port line: y'(a) - y(a)/a = "
                 "c a^2 b/(3 L) + w a^2 (3a - 4L)/24 (eqs. 1, 2, 10 + the uniform load)")
    left = beam.deflection(x, aa, c, LL).subs(beam.macaulay(x - aa, 3), 0)  # x < a
    right = left - c / 6 * (x - aa) ** 3
    area = (sp.integrate(left, (x, 0, aa)) + sp.integrate(right, (x, aa, LL))
            + sp.integrate(udl_pinned(x, w, LL), (x, 0, LL)))
    require(sp.simplify(area - pinned_area(aa, c, w, LL)) == 0,
            "pinned: int_0^L y dx = w L^5/120 - c a (L^3 - 2 L a^2 + a^3)/24")
    facts.append("pinned shape's area over the chord (a distributed load's lever): "
                 "w L^5/120 - c a (L^3 - 2La^2 + a^3)/24")
    slope_c = clamped_port_slope(aa, c, ct, w, LL)
    require(sp.simplify(slope_c - (-c * aa**2 / 2 + ct * aa * (2 * LL - aa) / 2
                                   + w * aa * (3 * LL**2 - 3 * LL * aa + aa**2) / 6)) == 0,
            "clamped: y'(a) = -c a^2/2 + c_t a (2L - a)/2 + w a (3L^2 - 3La + a^2)/6")
    facts.append("clamped port slope: y'(a) = -c a^2/2 + c_t a (2L - a)/2 + "
                 "w a (3L^2 - 3La + a^2)/6")
    return facts


# --- the numeric equilibrium, in CasADi ----------------------------------------

def _shape_functions(clamp: bool):
    """SymPy -> CasADi callables y(x), y'(x) of the model frame shape."""
    if clamp:
        y = clamped_shape(x, a, c, ct, w, L)
    else:
        y = pinned_shape(x, a, c, w, L)
    dy = sp.diff(y, x)
    symbols = (x, a, c, ct, w, L)

    def make(expr):
        def f(*vals):
            return Translator(dict(zip(symbols, vals)))(expr)
        return f

    return make(y), make(dy)


def extra_shape(terms, clamp: bool, length):
    """User effects' added shapes (derive/effects/user_effects.py) as CasADi callables: y(x), y'(x)
    and the tip shear y^(3)(L), summed; ``terms``: (UserEffect, {its symbols: values})."""
    exprs = [(e.clamped if clamp else e.pinned, vals) for e, vals in terms]

    def total(order):
        def f(xv):
            out = 0
            for expr, vals in exprs:
                out = out + Translator({x: xv, L: length, **vals})(sp.diff(expr, x, order))
            return out
        return f

    return total(0), total(1), (total(3)(length) if exprs else 0)


def equilibrium(clamp: bool, p_w, theta_w, p_p, length, force_mode: str, force, q_over_ei,
                compliance_ei, steps: int = NEWTON_STEPS, offset=None, extra=()):
    """Solve the shaft through the port; returns a dict of CasADi expressions.

    force_mode "tip": ``force`` is the world tip force over kappa EI (2-vector,
    1/m^2), F_t = force . n.  force_mode "port": ``force`` is F_p/(kappa EI)
    (held fixed, as the paper does for the Jacobian).  q_over_ei: q/(kappa EI);
    compliance_ei: kappa EI / k, so that the port moves by c * compliance_ei (m).
    Unknowns: (a, phi) when pinned; when clamped (a, F_p/(kappa EI)) for a given tip
    force and (a, F_t/(kappa EI)) for a given port force.  ``offset`` d (m): also the
    pose of the shaft point at s = L - d ("sensor_x", "sensor_y", "sensor_angle_true").
    ``extra``: user effects' added shapes (:func:`extra_shape`'s terms); a pinned wrist's
    port force then balances their tip shear too (F_t = F_p a / L - EI y_add^(3)(L), the
    uniform load's rule, checked in derive/effects/user_effects.py).
    """
    y_base, dy_base = _shape_functions(clamp)
    y_add, dy_add, shear_add = extra_shape(extra, clamp, length)
    if extra:
        def y_fn(xv, *rest):
            return y_base(xv, *rest) + y_add(xv)

        def dy_fn(xv, *rest):
            return dy_base(xv, *rest) + dy_add(xv)
    else:
        y_fn, dy_fn = y_base, dy_base
    delta = p_p - p_w
    d = ca.sqrt(ca.dot(delta, delta))

    def frame(angle):
        return ca.vertcat(ca.cos(angle), ca.sin(angle)), ca.vertcat(-ca.sin(angle), ca.cos(angle))

    def loads(angle, a_, v):
        t, n = frame(angle)
        ct_ = ca.dot(force, n) if force_mode == "tip" else 0
        w_ = -q_over_ei * ca.cos(angle)
        if clamp:  # unknown v: F_p/(kappa EI) for a given tip force, else F_t/(kappa EI)
            c_ = v if force_mode == "tip" else force
            if force_mode == "port":
                ct_ = v
        else:
            balanced = ct_ + shear_add if extra else ct_  # the user effects' tip shear
            c_ = (balanced * length + w_ * length**2 / 2) / a_ if force_mode == "tip" else force
            if force_mode == "port":  # F_t follows from the moment balance
                ct_ = (c_ * a_ - w_ * length**2 / 2) / length
                ct_ = ct_ - shear_add if extra else ct_
        return t, n, c_, ct_, w_

    def residual(u):
        a_, v = u[0], u[1]
        angle = theta_w if clamp else v
        t, n, c_, ct_, w_ = loads(angle, a_, v)
        port = p_p + c_ * compliance_ei * n  # the compliant port yields along +y_m
        rel = port - p_w
        return ca.vertcat(ca.dot(rel, t) - a_, ca.dot(rel, n) - y_fn(a_, a_, c_, ct_, w_, length))

    u_sym = ca.SX.sym("u", 2)
    r_sym = residual(u_sym)
    J_sym = ca.jacobian(r_sym, u_sym)

    def jac(u):
        return ca.substitute([r_sym, J_sym], [u_sym], [u])
    if clamp:
        t0, _ = frame(theta_w)
        u = ca.vertcat(ca.dot(delta, t0), 0)
    else:
        u = ca.vertcat(d, ca.atan2(delta[1], delta[0]))
    for _ in range(steps):  # unrolled Newton on the 2x2 equilibrium
        r, J = jac(u)
        u = u - ca.solve(J, r)
    r_final = jac(u)[0]
    a_, v = u[0], u[1]
    angle = theta_w if clamp else v
    t, n, c_, ct_, w_ = loads(angle, a_, v)
    y_tip = y_fn(length, a_, c_, ct_, w_, length)
    slope_tip = dy_fn(length, a_, c_, ct_, w_, length)
    slope_wrist = dy_fn(0, a_, c_, ct_, w_, length)
    chord = angle + ca.atan2(y_tip, length)  # pinned: y_tip = 0, chord = phi (eq. 6)
    sensor = {}
    if offset is not None:
        s_ = length - offset
        y_s, dy_s = y_fn(s_, a_, c_, ct_, w_, length), dy_fn(s_, a_, c_, ct_, w_, length)
        direction = angle + ca.atan2(y_s, s_)  # sensor_pose: distance s, as the tip's is L
        sensor = {"sensor_x": p_w[0] + s_ * ca.cos(direction),
                  "sensor_y": p_w[1] + s_ * ca.sin(direction),
                  "sensor_angle_true": angle + ca.atan(dy_s)}
    return {**sensor,
        "a": a_, "chord": chord, "axis": angle, "port_force_over_kei": c_,
        "tip_x": p_w[0] + length * ca.cos(chord), "tip_y": p_w[1] + length * ca.sin(chord),
        "tip_angle_true": angle + ca.atan(slope_tip), "wrist_angle": angle + ca.atan(slope_wrist),
        "residual": ca.norm_inf(r_final) / d,
        "port_actual": p_p + c_ * compliance_ei * n,
    }


def predict_builder(clamp: bool, sensors: bool = False, user=()):
    """Generated-function builder: the tip pose a dataset row predicts, all effects as inputs.

    Inputs: wrist_pose (x_w, y_w, theta_w; theta_w is used only when clamped),
    port_position (calibrated), tip_force (world, N), ei (nominal, N m^2),
    length (m), params = (q N/m, beta rad, kappa, compliance 1/k m/N); the
    neutral params (0, 0, 1, 0) give the paper's model.  ``sensors``: params
    has two more, (d m, epsilon) of tip_sensor_offset and wrist_angle_scale
    (neutral 0, 0); theta_w is then the recorded reading and the outputs are
    what the sensors record.  ``user``: user effects (derive/effects/user_effects.py), whose values
    follow in params, in that order.
    """

    def build(xin):
        wp, pp, f = xin["wrist_pose"], xin["port_position"], xin["tip_force"]
        ei, length, prm = xin["ei"][0], xin["length"][0], xin["params"]
        q, beta, kappa, compliance = prm[0], prm[1], prm[2], prm[3]
        kei = kappa * ei
        if not sensors:
            eq = equilibrium(clamp, wp[:2], wp[2], pp, length, "tip", f / kei, q / kei,
                             compliance * kei)
            return [eq["tip_x"], eq["tip_y"], eq["tip_angle_true"] + beta, eq["wrist_angle"],
                    eq["a"], eq["port_force_over_kei"] * kappa, eq["residual"]]
        d, eps = prm[4], prm[5]
        extra = [(e, {e.kei: kei, e.value: prm[6 + i]}) for i, e in enumerate(user)]
        eq = equilibrium(clamp, wp[:2], wp[2] / (1 + eps), pp, length, "tip", f / kei, q / kei,
                         compliance * kei, offset=d, extra=extra)
        return [eq["sensor_x"], eq["sensor_y"], eq["sensor_angle_true"] + beta,
                recorded_wrist_angle(eq["wrist_angle"], eps), eq["a"],
                eq["port_force_over_kei"] * kappa, eq["residual"]]

    return build


PREDICT_INPUTS = [("wrist_pose", 3), ("port_position", 2), ("tip_force", 2), ("ei", 1), ("length", 1),
                  ("params", 4)]
PREDICT_OUTPUTS = ["tip_x", "tip_y", "tip_angle", "wrist_angle", "port_arc_length",
                   "port_force_over_ei", "residual"]
