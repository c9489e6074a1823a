"""The generated functions of the 3-D artifact (generated/threed): names, inputs, output layouts.

Every function takes flat double vectors and returns one flat vector (CasADi's ABI, as the
planar catalogue of derive/planar/functions.py); 3x3 matrices are row-major, M[3 i + j].

- ``pipeline``: 6-DoF wrist and tip poses (x, y, z, qx, qy, qz, qw: position m, unit
  quaternion scalar last, sensor -> world, sensor +z along the shaft tangent from the wrist
  toward the tip), L and the sign hint h -> J (F_p/EI held, the paper's reading), W (exact),
  W_reg (registration only), J and W with F_t/EI held, then the estimate
  (:data:`ESTIMATE_OUT`).  The stages are derive/threed/inversion.py's (the plane by least
  squares, eqs. 8-14 in it) and the closed forms of derive/threed/jacobian.py (mu = 0: the
  poses cannot see an axial load).
- ``forward_port_force`` / ``forward_tip_force``: the 3-D forward model (derive/threed/forward.py),
  eq. (18) by unrolled Newton as the planar forward model, then the poses.
- ``lever_jacobian``: the 3-D lever about the port (eq. 17 in 3-D): J and W.
"""

from __future__ import annotations

import functools

import casadi as ca
import sympy as sp

from ..codegen.spec import Spec, sized_inputs
from ..codegen.to_casadi import Translator as _Translator
from ..codegen.to_casadi import square
from ..planar import beam, forward
from . import forward as forward3d
from . import inversion as inversion3d
from . import jacobian as jacobian3d
from . import plane as plane3d
from . import rewrite as rewrite3d
from . import staged as staged3d

L, a, c = beam.L, beam.a, beam.c
ct = forward.tip_force_over_ei

MATRIX = [f"{i}{j}" for i in "xyz" for j in "xyz"]
#: The estimate block of the pipeline's output (units: docs/model-3d.md; world frame).
ESTIMATE_OUT = ["port_arc_length", "port_force_over_ei", "port_x", "port_y", "port_z",
                "plane_normal_x", "plane_normal_y", "plane_normal_z",
                "chord_direction_x", "chord_direction_y", "chord_direction_z",
                "in_plane_normal_x", "in_plane_normal_y", "in_plane_normal_z",
                "plane_residual", "plane_definition", "twist", "slope_difference",
                "port_deflection", "wrist_tangent_along_chord", "tip_tangent_along_chord",
                "hint_off_shaft"]
#: The pipeline's output blocks, in order: (name, width).
PIPELINE_BLOCKS = [("J", 9), ("W", 9), ("W_reg", 9), ("J_tip_held", 9), ("W_tip_held", 9),
                   ("estimate", len(ESTIMATE_OUT))]
PIPELINE_OUT = ([f"{blk}_{m}" for blk, w in PIPELINE_BLOCKS[:-1] for m in MATRIX] + ESTIMATE_OUT)
#: The single-configuration J path (flexjac_threed_jacobian): J and what the decisions read.
JACOBIAN_DECISION = ["port_arc_length", "slope_difference", "plane_residual", "twist",
                     "wrist_tangent_along_chord", "tip_tangent_along_chord", "hint_off_shaft"]
JACOBIAN_OUT = [f"J_{m}" for m in MATRIX] + JACOBIAN_DECISION
FORWARD_OUT = ["tip_x", "tip_y", "tip_z", "tip_qx", "tip_qy", "tip_qz", "tip_qw",
               "wrist_qx", "wrist_qy", "wrist_qz", "wrist_qw", "port_arc_length", "residual_eq18"]
LEVER_OUT = [f"J_{m}" for m in MATRIX] + [f"W_{m}" for m in MATRIX]

PIPELINE_INPUTS = [("wrist_pose", 7), ("tip_pose", 7), ("length", 1), ("sign_hint", 3)]
FORWARD_INPUTS = [("wrist_position", 3), ("port_position", 3), ("load_direction", 3),
                  ("force_over_ei", 1), ("length", 1), ("wrist_roll", 1)]
LEVER_INPUTS = [("wrist_position", 3), ("port_position", 3), ("length", 1)]


class Translator(_Translator):
    """derive/codegen/to_casadi.py's translation with shared reciprocals: in a product, 1/y (and
    y^-k, y^-1/2) becomes one reciprocal r = copysign(1/y, y) reused by every product, where
    CasADi would fold x * (1/y) into a division per use.  copysign(1/y, y) is 1/y exactly
    (signed zeros, infinities and NaN included); it only hides the reciprocal from that fold.
    The pipeline's 95 divisions become about a third of that (division throughput dominates
    its time)."""

    def __init__(self, symbols):
        super().__init__(symbols)
        self.recips = {}

    def _recip(self, base: sp.Expr):
        hit = self.recips.get(base)
        if hit is None:
            b = self(base)
            hit = self.recips[base] = ca.copysign(1 / b, b)
        return hit

    def _node(self, e):
        if not e.is_Mul:
            return super()._node(e)
        num, den = [], []
        for f in e.args:
            base, ex = f.as_base_exp()
            if f.is_Pow and ex.is_Rational and ex < 0 and ex.q in (1, 2):
                if ex.q == 2:  # y^(-k/2) = (1/sqrt(y))^k
                    r, k = self._recip(sp.sqrt(base)), int(-ex.p)
                else:
                    r, k = self._recip(base), int(-ex)
                den.append(r if k == 1 else ca.constpow(r, k))
            else:
                num.append(self(f))
        out = None
        for x in num + den:
            out = x if out is None else out * x
        return out


def _reciprocal(b):
    """1/b that CasADi does not fold into a division per use (Translator's copysign)."""
    return ca.copysign(1 / b, b)


def _flat(M) -> list:
    return [M[i, j] for i in range(3) for j in range(3)]


@functools.cache
def _stages():
    """The SymPy expressions of the pipeline's stages (intermediate symbols between them)."""
    inv = inversion3d.invert()
    vec = [sp.Matrix(sp.symbols(f"{k}_x {k}_y {k}_z", real=True)) for k in ("E", "N", "B", "D")]
    aa, yy, dyy, dbt = sp.symbols("a_s y_s dy_s dbeta_s", real=True)
    mats = jacobian3d.compact(*vec, aa, yy, dyy, dbt, L)  # mu = 0: a transverse load
    held = {h: jacobian3d.held_derivatives(h) for h in ("port", "tip")}
    return inv, vec, (aa, yy, dyy, dbt), mats, held


def pipeline_outputs(x: dict) -> list:
    """The pipeline on CasADi SX inputs (``x``: name -> SX vector), as a list of SX."""
    inv, vec, (aa, yy, dyy, dbt), mats, held = _stages()
    wp, tp, length, hint = x["wrist_pose"], x["tip_pose"], x["length"][0], x["sign_hint"]
    poses = dict(zip(list(inversion3d.P_W) + list(inversion3d.Q_W) + list(inversion3d.P_T)
                     + list(inversion3d.Q_T), [wp[k] for k in range(7)] + [tp[k] for k in range(7)]))
    t1 = Translator(poses)
    tw = [t1(v) for v in inv.wrist_tangent]
    tt = [t1(v) for v in inv.tip_tangent]
    sym = lambda M, vals: dict(zip(list(M), vals))  # noqa: E731
    # the twist by the swing-twist decomposition (rewrite3d.twist_half: equal to inversion3d's)
    tw_s, tw_c = [t1(v) for v in rewrite3d.twist_half(inversion3d.Q_W, inversion3d.Q_T)]
    twist = 2 * ca.atan(tw_s / tw_c)
    chord = [tp[k] - wp[k] for k in range(3)]
    env = {**sym(plane3d.CHORD, chord), **sym(inversion3d.T_W, tw), **sym(inversion3d.T_T, tt),
           **sym(inversion3d.HINT, [hint[k] for k in range(3)]),
           **sym(inversion3d.P_W, [wp[k] for k in range(3)]), L: length}

    def run(stmts):  # a straight-line program (plane3d, staged3d), statement by statement
        for s_, e_ in stmts:
            if e_.is_Pow and e_.exp == -1:  # a shared reciprocal: computed once, not per use
                env[s_] = _reciprocal(Translator(env)(e_.base))
            else:
                env[s_] = Translator(env)(e_)

    # the plane by least squares without leading normalizations, two divisions
    # (derive/threed/plane.py: equal to inversion3d's Viete and atan2 forms, checked there)
    pl_stmts, plane = plane3d.program()
    run(pl_stmts)
    lam1, lam2, off = (env[plane[k]] for k in ("lam1", "lam2", "hint_off"))
    b = [env[plane[f"b{k}"]] for k in range(3)]
    ch = [env[plane[f"chat{k}"]] for k in range(3)]
    env.update(sym(inversion3d.B_SYM, b))
    # e, n, eqs. (8)-(14) and J with one shared division (derive/threed/staged.py, checked there)
    est_stmts, named = staged3d.program(chord=plane3d.CHORD)  # scale-free: the chord as it is
    run(est_stmts)
    e = [env[named[f"e{k}"]] for k in range(3)]
    n = [env[named[f"n{k}"]] for k in range(3)]
    arc, force, y, slope_difference = (env[named[k]] for k in ("a", "c", "y", "slope_difference"))
    port = [env[named[f"port{k}"]] for k in range(3)]
    delta = [port[k] - wp[k] for k in range(3)]
    out = []
    for h in ("port", "tip"):
        y_h, dy_h, dbt_h = held[h]
        force_h = force if h == "port" else force * arc / length  # F_t L = F_p a
        th = Translator({a: arc, forward3d.force_symbol(h): force_h, L: length})
        tj = Translator({**sym(vec[0], e), **sym(vec[1], n), **sym(vec[2], b), **sym(vec[3], delta),
                         aa: arc, yy: y, dyy: th(dy_h), dbt: th(dbt_h), L: length})
        J, W_reg, W = mats
        if h == "port":  # J from the staged program's three coefficients (staged3d)
            J_out = [Translator(env)(v) for v in _flat(named["J"])]
            out += J_out + [tj(v) for v in _flat(W)] + [tj(v) for v in _flat(W_reg)]
        else:
            out += [tj(v) for v in _flat(J)] + [tj(v) for v in _flat(W)]
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]  # noqa: E731
    est = [arc, force, *port, *b, *e, *n, lam1, lam2, twist, slope_difference, y, dot(tw, ch), dot(tt, ch),
           off]
    return out + est


def jacobian_outputs(x: dict) -> list:
    """J and the decision inputs only (CasADi keeps only the operations they need)."""
    out = pipeline_outputs(x)
    n_mat = len(PIPELINE_OUT) - len(ESTIMATE_OUT)
    return out[:9] + [out[n_mat + ESTIMATE_OUT.index(k)] for k in JACOBIAN_DECISION]


def _quaternion_of(R) -> list:
    """Scalar-last unit quaternion of a rotation matrix (SX, 3x3): Shepperd's method, the
    branch of the largest of (trace, R_xx, R_yy, R_zz) picked by if_else (all four evaluated,
    the others' divisions discarded)."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    cands = []
    w = ca.sqrt(ca.fmax(1 + tr, 0)) / 2
    cands.append([(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
                  (R[1, 0] - R[0, 1]) / (4 * w), w])
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        qi = ca.sqrt(ca.fmax(1 + R[i, i] - R[j, j] - R[k, k], 0)) / 2
        q = [None] * 4
        q[i], q[j], q[k] = qi, (R[j, i] + R[i, j]) / (4 * qi), (R[k, i] + R[i, k]) / (4 * qi)
        q[3] = (R[k, j] - R[j, k]) / (4 * qi)
        cands.append(q)
    keys = [tr, R[0, 0], R[1, 1], R[2, 2]]
    best = cands[3]
    # pick the candidate of the largest key: compare in order, later ties lose
    chosen = [best[m] for m in range(4)]
    best_key = keys[3]
    for idx in (2, 1, 0):
        take = keys[idx] >= best_key
        chosen = [ca.if_else(take, cands[idx][m], chosen[m]) for m in range(4)]
        best_key = ca.if_else(take, keys[idx], best_key)
    # sign convention: w >= 0 (q and -q are the same rotation)
    sign = ca.if_else(chosen[3] < 0, -1, 1)
    return [sign * v for v in chosen]


def _forward_builder(held: str):
    force_sym = forward3d.force_symbol(held)

    def build(x):
        pw, pp, m = x["wrist_position"], x["port_position"], x["load_direction"]
        force, length, rho = x["force_over_ei"][0], x["length"][0], x["wrist_roll"][0]
        d2s = sp.Symbol("d2")
        d2 = square(pp[0] - pw[0]) + square(pp[1] - pw[1]) + square(pp[2] - pw[2])
        guess, step, g = forward.newton_iteration(force_sym, d2s, L, held)
        base = {force_sym: force, L: length, d2s: d2}
        a_k = Translator(base)(guess)
        for _ in range(forward.NEWTON_STEPS):  # unrolled Newton on eq. (18)
            a_k = Translator({**base, a: a_k})(step)
        fw = forward3d.pose(held)
        sub = {**base, a: a_k, forward3d.rho: rho,
               **dict(zip(list(forward3d.P_W) + list(forward3d.P_P) + list(forward3d.M),
                          [pw[k] for k in range(3)] + [pp[k] for k in range(3)] + [m[k] for k in range(3)]))}
        tr = Translator(sub)
        tip = [tr(v) for v in fw.tip]  # eq. (6)
        Rw = ca.SX(3, 3)
        Rt = ca.SX(3, 3)
        for i in range(3):
            for j in range(3):
                Rw[i, j] = tr(fw.wrist_frame[i, j])
                Rt[i, j] = tr(fw.tip_frame[i, j])
        return tip + _quaternion_of(Rt) + _quaternion_of(Rw) + [a_k, tr(g) / d2]

    return build


def _lever_exprs():
    J, W = jacobian3d.lever()
    return _flat(J) + _flat(W)


def catalogue() -> list[Spec]:
    """The 3-D artifact's functions (see the module docstring)."""
    lever_syms = [("wrist_position", list(forward3d.P_W)), ("port_position", list(forward3d.P_P)),
                  ("length", [L])]
    return [
        Spec("pipeline", "6-DoF poses -> J (F_p/EI held), W, W_reg, J and W (F_t/EI held), "
             "the estimate; the plane by least squares (derive/threed).",
             sized_inputs(PIPELINE_INPUTS), PIPELINE_OUT, builder=pipeline_outputs),
        Spec("pipeline_jacobian", "The pipeline's J (F_p/EI held) and the decisions' inputs only: "
             "the single-call path of the C API.",
             sized_inputs(PIPELINE_INPUTS), JACOBIAN_OUT, builder=jacobian_outputs),
        Spec("forward_port_force", "3-D forward model, port fixed, F_p/EI given: eq. (18) by Newton, "
             "then the tip pose and the wrist quaternion (derive/threed/forward3d.py).",
             sized_inputs(FORWARD_INPUTS), FORWARD_OUT, builder=_forward_builder("port")),
        Spec("forward_tip_force", "As forward_port_force with F_t/EI given (F_t L = F_p a).",
             sized_inputs(FORWARD_INPUTS), FORWARD_OUT, builder=_forward_builder("tip")),
        Spec("lever_jacobian", "The 3-D lever about the port (eq. 17 in 3-D): J and W, row-major.",
             lever_syms, LEVER_OUT, _lever_exprs()),
    ]
