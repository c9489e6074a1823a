"""The catalogue of generated functions: names, inputs, outputs, layouts.

Every function takes flat double vectors and returns one flat vector, so
the C ABI is the same for all of them (CasADi's: ``arg``/``res`` pointer
arrays, caller-owned ``iw``/``w`` work, no allocation, no mutable static
state).  Matrices are stored row-major: J = [J11, J12, J21, J22].
"""

from __future__ import annotations

import functools

import sympy as sp

from ..codegen.spec import Spec, sized_inputs
from ..codegen.to_casadi import Translator, square
from ..effects import effects
from . import appendix, beam, forward, inversion, jacobian
from . import identities as identities_mod

L, a, c = beam.L, beam.a, beam.c
ct = forward.tip_force_over_ei


# --- the inputs, as SymPy symbols -----------------------------------------
WRIST_POSE = ("wrist_pose", [inversion.x_w, inversion.y_w, inversion.theta_w])
TIP_POSE = ("tip_pose", [inversion.x_t, inversion.y_t, inversion.theta_t])
LENGTH = ("length", [L])
WRIST_POS = ("wrist_position", [forward.x_w, forward.y_w])
PORT_POS = ("port_position", [forward.x_p, forward.y_p])

ESTIMATE_OUT = ["port_arc_length", "port_force_over_ei", "port_deflection",
                "port_x", "port_y", "chord_angle", "slope_difference"]


def _estimate_exprs():
    inv = inversion.invert()
    return [inv.port_arc_length, inv.port_force_over_ei, inv.port_deflection,
            inv.port_x, inv.port_y, inv.chord_angle, inv.slope_difference]


def _pipeline_exprs(identities: bool = True):
    """Eqs. (8)-(14) feeding the fixed-port Jacobian: the paper's full pipeline.

    J uses :func:`derive.planar.jacobian.compact_flexion_jacobian` (proven equal to eq. 5
    differentiated), with the chord direction taken from the positions directly.
    ``identities=False``: as derived, without the trig identities of derive/planar/identities.py.
    """
    inv = inversion.invert()
    chord_x, chord_y = inversion.x_t - inversion.x_w, inversion.y_t - inversion.y_w
    chord_len = sp.sqrt(chord_x**2 + chord_y**2)
    a_, c_ = inv.port_arc_length, inv.port_force_over_ei
    dy = sp.diff(beam.port_deflection(a, c, L), a).xreplace({a: a_, c: c_})
    J = jacobian.compact_flexion_jacobian(chord_x / chord_len, chord_y / chord_len, a_,
                                          inv.port_deflection, dy, L)
    out = [J[0, 0], J[0, 1], J[1, 0], J[1, 1]] + _estimate_exprs()
    if not identities:
        return out
    # Exact trig identities (checked against the expressions as derived, in 40 digits):
    # tan(theta - atan2) and sin/cos of angle sums without the inverse-trig calls, which
    # dominate libm time.
    return _rewritten(tuple(out))


@functools.cache
def _rewritten(exprs: tuple) -> list:
    return identities_mod.rewrite_checked(list(exprs))[0]


def _forward_builder(held: str):
    force_sym = c if held == "port" else ct

    def build(x):
        pw, pp, force, length = x["wrist_position"], x["port_position"], x["force_over_ei"], x["length"]
        base = {forward.x_w: pw[0], forward.y_w: pw[1], forward.x_p: pp[0], forward.y_p: pp[1],
                force_sym: force[0], L: length[0]}
        d2s = sp.Symbol("d2")
        d2 = square(pp[0] - pw[0]) + square(pp[1] - pw[1])
        guess, step, g = forward.newton_iteration(force_sym, d2s, L, held)
        a_k = Translator({**base, d2s: d2})(guess)
        for _ in range(forward.NEWTON_STEPS):  # unrolled Newton on eq. (18)
            a_k = Translator({**base, d2s: d2, a: a_k})(step)
        c_port = forward.port_force_over_ei_of(a, force_sym, L, held)
        tx, ty, tth, wth = forward.pose_from_port(forward.x_w, forward.y_w, forward.x_p,
                                                  forward.y_p, a, c_port, L)
        tr = Translator({**base, d2s: d2, a: a_k})
        return [tr(tx), tr(ty), tr(tth), tr(wth), a_k, tr(g / d2s)]

    return build


def _fixed_port_exprs(held):
    J = jacobian.flexion_jacobian(held)
    return [J[0, 0], J[0, 1], J[1, 0], J[1, 1]]


def _motion_error():
    jt = sp.Matrix(2, 2, sp.symbols("jt0:4", real=True))
    je = sp.Matrix(2, 2, sp.symbols("je0:4", real=True))
    err, det = jacobian.motion_error(jt, je)
    return list(jt), list(je), [err, det]


J_OUT = ["J11", "J12", "J21", "J22"]


FORWARD_OUT = ["tip_x", "tip_y", "tip_angle", "wrist_angle", "port_arc_length", "residual_eq18"]


def catalogue() -> list[Spec]:
    jt, je, me = _motion_error()
    lever = jacobian.lever_jacobian()
    xm = beam.x_m
    return [
        Spec("estimate", "Model parameters from the endpoint poses, eqs. (8)-(14).",
             [WRIST_POSE, TIP_POSE, LENGTH], ESTIMATE_OUT, _estimate_exprs()),
        Spec("flexion_jacobian", "The paper's pipeline: eqs. (8)-(14) then J_i, eq. (5), "
             "F_p/EI fixed. Outputs J row-major, then the estimate.",
             [WRIST_POSE, TIP_POSE, LENGTH], J_OUT + ESTIMATE_OUT, _pipeline_exprs()),
        Spec("flexion_jacobian_fixed_port_force", "J_i at a known a, port and F_p/EI fixed "
             "(a must satisfy eq. 18).",
             [WRIST_POS, PORT_POS, ("port_arc_length", [a]), ("force_over_ei", [c]), LENGTH],
             J_OUT, _fixed_port_exprs("port")),
        Spec("flexion_jacobian_fixed_tip_force", "J_i at a known a, port and F_t/EI fixed "
             "(a must satisfy eq. 18).",
             [WRIST_POS, PORT_POS, ("port_arc_length", [a]), ("force_over_ei", [ct]), LENGTH],
             J_OUT, _fixed_port_exprs("tip")),
        Spec("lever_jacobian", "Rigid lever about the port, eq. (17) in eq. (5).",
             [WRIST_POS, PORT_POS, LENGTH], J_OUT, [lever[0, 0], lever[0, 1], lever[1, 0], lever[1, 1]]),
        Spec("forward_port_force", "Fixed port, F_p/EI given: eq. (18) by Newton, then (6), (7).",
             [WRIST_POS, PORT_POS, ("force_over_ei", [c]), LENGTH], FORWARD_OUT,
             builder=_forward_builder("port")),
        Spec("forward_tip_force", "Fixed port, F_t/EI given (F_t L = F_p a): eq. (18), then (6), (7).",
             [WRIST_POS, PORT_POS, ("force_over_ei", [ct]), LENGTH], FORWARD_OUT,
             builder=_forward_builder("tip")),
        Spec("motion_error", "||I - J Jhat^-1||_2 and det(Jhat), eqs. (15)-(16).",
             [("j_true", jt), ("j_est", je)], ["motion_error", "det_j_est"], me),
        Spec("beam_shape", "y_m(x_m) and y_m'(x_m), eqs. (1)-(3).",
             [("x_m", [xm]), ("port_arc_length", [a]), ("port_force_over_ei", [c]), LENGTH],
             ["deflection", "slope"], [beam.deflection(xm, a, c, L), beam.slope(xm, a, c, L)]),
        Spec("predict_pinned", "Tip pose of a dataset row, pinned wrist, every linear effect of the "
             "dataset contract as an input (params = q, beta, kappa, 1/k).",
             sized_inputs(effects.PREDICT_INPUTS), effects.PREDICT_OUTPUTS,
             builder=effects.predict_builder(clamp=False)),
        Spec("predict_clamped", "As predict_pinned, with the wrist clamped at the recorded theta_w.",
             sized_inputs(effects.PREDICT_INPUTS), effects.PREDICT_OUTPUTS,
             builder=effects.predict_builder(clamp=True)),
        Spec("appendix_corrected", "The appendix Jacobian in its corrected reading (for checks).",
             [WRIST_POS, PORT_POS, ("port_arc_length", [a]), ("force_over_ei", [c]), LENGTH],
             J_OUT, list(appendix.corrected())),
    ]
