"""The named CasADi functions of the 3-D artifact (``flexjac.casadi_function("..._3d")``).

The flat functions of derive/threed/functions.py keep one output vector (CasADi's C ABI).  For
CasADi users each is rebuilt here as an SX function with named inputs and outputs, world frame,
SI, poses (x, y, z, qx, qy, qz, qw) with the quaternion scalar last:

* ``flexion_jacobian_3d(wrist_pose 7x1, tip_pose 7x1, length, port_hint 3x1, sign_hint 3x1,
  bending_tol)`` -> ``J``, ``W``, ``W_registration``, ``J_tip_held``, ``W_tip_held`` (3x3 each,
  M[i, j] = d tip_i / d wrist_j as ``flexjac.flexion_jacobian_3d`` returns it), the estimate by
  the fields of ``flexjac.Estimate3D`` (``port_position`` 3x1, ...) and ``status``: the C API's
  return value (derive/threed/decisions.py's path code, or a negative refusal).
* ``estimate_3d(wrist_pose, tip_pose, length, sign_hint, bending_tol)`` -> the fields, ``status``.
* ``lever_jacobian_3d(wrist_position, port_position, length)`` -> ``J``, ``W`` (eq. 17 in 3-D).
* ``forward_port_force_3d`` / ``forward_tip_force_3d(wrist_position, port_position,
  load_direction, force_over_ei, length, wrist_roll)`` -> ``tip_pose`` 7x1, ``wrist_pose`` 7x1,
  ``port_arc_length``, ``residual_eq18``.

The decisions are the C API's (derive/codegen/templates/threed_api.c.in), in the same order:
refusals (length, a non-finite pose number, coinciding poses, a quaternion off the unit norm, a
given sign_hint along the shaft), the default sign hint +z falling back to +x along the shaft,
then the bend status and path code of derive/threed/decisions.py translated from their SymPy
expressions (defined once there).  A NaN ``port_hint`` / ``sign_hint`` (the defaults the runtime
binds) means none.  On the lever paths (1-3) every 3x3 output is the lever's J or W (as in the C);
elsewhere NaN.  The branches are ``if_else`` whose untaken branch is evaluated at a fixed bent
configuration (:data:`SAFE`), so its values and derivatives are finite: reverse mode multiplies
a masked adjoint (0) by the untaken branch's partials, and 0 * NaN would leak.

Each named function is a chain of steps over the flat functions (derive/codegen/templates/
threed_named_api.py.in): a stage (an SX function of the named inputs and of what came before)
gives the arguments of one flat function, whose output joins the values; a last stage names the
outputs.  casadi/api.py holds the stages and the chains; the named functions are built from that
text, so the serialized cache and the source are one function.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from ..codegen import emit_casadi
from ..codegen.template import render
from ..planar.casadi_api import _Decide
from . import decisions as D
from .functions import ESTIMATE_OUT, JACOBIAN_DECISION, PIPELINE_BLOCKS

SYMBOL = "{prefix}api_{name}"
UP, SIDE = [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]  # the C API's default sign hint and its fallback
#: Default of an input a keyword call may leave out (the runtime's CasADi default_in; text: JSON
#: has no NaN): no hint.
DEFAULTS = {"port_hint": "nan", "sign_hint": "nan", "wrist_roll": "0"}
#: A bent configuration (the forward model's: wrist (-0.25, 0, 0), port at the origin, load
#: along (0, 1, 0.2), F_p/EI = 4 / m^2, roll 0.3 rad): the inputs of an untaken branch.
SAFE = {"wrist_pose": [-0.25, 0.0, 0.0, 0.6105945112274896, 0.35830497375121617,
                       0.6047582143498739, 0.36477306756441774],
        "tip_pose": [0.10498097185088706, 0.0036041674328945996, 0.0007208334865789202,
                     0.598051536790403, 0.3720166378871972, 0.6170791070149171, 0.3509292751587074],
        "length": 0.355, "port_position": [0.0, 0.0, 0.0]}
#: Estimate3D's fields: (field, first estimate entry, width), as flexjac/threed/api.py reads them.
FIELDS = (("port_arc_length", "port_arc_length", 1), ("port_force_over_ei", "port_force_over_ei", 1),
          ("port_position", "port_x", 3), ("plane_normal", "plane_normal_x", 3),
          ("chord_direction", "chord_direction_x", 3), ("in_plane_normal", "in_plane_normal_x", 3),
          ("plane_residual", "plane_residual", 1), ("plane_definition", "plane_definition", 1),
          ("twist", "twist", 1), ("slope_difference", "slope_difference", 1),
          ("port_deflection", "port_deflection", 1))
#: The pipeline's 3x3 blocks, their public names, and the lever's block standing in on paths 1-3.
BLOCKS = (("J", "J", 0), ("W", "W", 9), ("W_reg", "W_registration", 9), ("J_tip_held", "J_tip_held", 0),
          ("W_tip_held", "W_tip_held", 9))
_START = {name: sum(w for _, w in PIPELINE_BLOCKS[:k]) for k, (name, _) in enumerate(PIPELINE_BLOCKS)}
_EST = _START["estimate"]
REFUSAL = {r.const: r.code for r in D.REFUSALS}
NAN = float("nan")


def _col(vals) -> ca.SX:
    return ca.vertcat(*vals)


def _matrix(flat) -> ca.SX:
    """Row-major 9 entries -> 3x3 (CasADi's reshape is column-major)."""
    return ca.reshape(_col(flat), 3, 3).T


def _finite(xs) -> ca.SX:
    out = ca.SX(1)
    for x in xs:
        out = ca.logic_and(out, ca.fabs(x) < ca.inf)  # false for NaN and +-Inf
    return out


def _entries(v: ca.SX) -> list:
    return [v[k] for k in range(v.numel())]


def _unit(q) -> ca.SX:
    """|q| within QUATERNION_NORM_TOL of 1, on |q|^2 against the squared bounds (as the C)."""
    n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
    return ca.logic_and(n2 >= (1 - D.QUATERNION_NORM_TOL) ** 2, n2 <= (1 + D.QUATERNION_NORM_TOL) ** 2)


def _refusal(by, off_first) -> ca.SX:
    """The C API's refusal of these inputs, in its order (0: none); ``off_first`` the sine of
    the first sign hint to the shaft axis."""
    w, t, length = by["wrist_pose"], by["tip_pose"], by["length"]
    d2 = sum((t[k] - w[k]) * (t[k] - w[k]) for k in range(3))
    eps = D.POSES_COINCIDE_REL * length
    checks = [(ca.logic_and(ca.fabs(length) < ca.inf, length > 0), "BAD_LENGTH"),
              (_finite(_entries(w) + _entries(t)), "NONFINITE_INPUT"),
              (d2 > eps * eps, "POSES_COINCIDE"),
              (_unit([w[3 + k] for k in range(4)]), "WRIST_QUATERNION"),
              (_unit([t[3 + k] for k in range(4)]), "TIP_QUATERNION")]
    if "sign_hint" in by:
        checks.append((ca.logic_or(ca.logic_not(_finite(_entries(by["sign_hint"]))),
                                   off_first >= D.HINT_OFF_SHAFT_MIN), "HINT_ALONG_SHAFT"))
    out = ca.SX(0)
    for ok, const in reversed(checks):  # the first failing check wins
        out = ca.if_else(ok, out, REFUSAL[const])
    return out


def _bend_status(est, length, tol, j_ok) -> ca.SX:
    e = {k: est[ESTIMATE_OUT.index(k)] for k in ESTIMATE_OUT}
    return _Decide({D.tw_c: e["wrist_tangent_along_chord"], D.tt_c: e["tip_tangent_along_chord"],
                    D.lam1: e["plane_residual"], D.twist: e["twist"], D.sd: e["slope_difference"],
                    D.a: e["port_arc_length"], D.L: length, D.tol: tol, D.j_ok: j_ok})(D.bend_status_expr())


def _path_code(status, has_hint, at_wrist, lever_ok) -> ca.SX:
    return _Decide({D.status: status, D.has_hint: has_hint, D.at_wrist: at_wrist,
                    D.lever_ok: lever_ok})(D.path_code_expr())


def _first_hint(by) -> ca.SX:
    h = by["sign_hint"]
    return ca.if_else(_finite(_entries(h)), h, ca.DM(UP))


class _Chain:
    """One named function as steps: each stage an SX function of placeholders (the named inputs
    and the values so far), then the flat function it feeds (None: the stage's outputs are
    values themselves); the last stage gives the named outputs."""

    def __init__(self, symbol: str, inputs: list[tuple[str, int, int]]):
        self.symbol, self.inputs = symbol, inputs
        self.vals = [(n, ca.SX.sym(n, r, c)) for n, r, c in inputs]
        self.stages: list[ca.Function] = []
        self.steps: list[tuple[str | None, str]] = []

    def by(self) -> dict:
        return dict(self.vals)

    def _stage(self, outs: list) -> str:
        name = f"{self.symbol}_s{len(self.stages)}"
        self.stages.append(ca.Function(name, [v for _, v in self.vals], outs))
        return name

    def step(self, flat: ca.Function | None, outs: list, names: list[str] | None = None) -> None:
        stage = self._stage(outs)
        if flat is None:
            self.steps.append((None, stage))
            self.vals += [(n, ca.SX.sym(n, o.size1(), o.size2())) for n, o in zip(names, outs)]
        else:
            self.steps.append((flat.name(), stage))
            self.vals.append((names[0], ca.SX.sym(names[0], flat.numel_out(0))))

    def finish(self, outs: list[tuple[str, ca.SX]]) -> str:
        last = self._stage([v for _, v in outs])
        self.names_out = [n for n, _ in outs]
        return (f"    {self.symbol!r}: ({self.inputs!r}, {self.steps!r}, {last!r}, "
                f"{tuple(self.names_out)!r}),")


def _estimate_outputs(est, refused) -> list[tuple[str, ca.SX]]:
    out = []
    for field, first, width in FIELDS:
        k = ESTIMATE_OUT.index(first)
        v = _col([ca.if_else(refused, NAN, est[k + m]) for m in range(width)])
        out.append((field, v))
    return out


def _pose_steps(chain: _Chain, pipeline_jacobian: ca.Function, pipeline: ca.Function) -> None:
    """The sign hint of the C API (the given one, or +z, then +x where +z is along the shaft)
    and the pipeline on the poses: values ``first`` (pipeline_jacobian's decision outputs at
    the first hint) and ``raw`` (the pipeline at the hint used)."""
    by = chain.by()
    poses = [by["wrist_pose"], by["tip_pose"], by["length"]]
    chain.step(pipeline_jacobian, poses + [_first_hint(by)], ["first"])
    by = chain.by()
    off = by["first"][9 + JACOBIAN_DECISION.index("hint_off_shaft")]
    given = _finite(_entries(by["sign_hint"]))
    hint = ca.if_else(ca.logic_and(ca.logic_not(given), ca.logic_not(off >= D.HINT_OFF_SHAFT_MIN)),
                      ca.DM(SIDE), _first_hint(by))
    chain.step(pipeline, poses + [hint], ["raw"])


def _decided(by):
    """(the status before refusals, the refusal) of the poses' pipeline ``raw``."""
    raw, length = by["raw"], by["length"]
    status = _bend_status([raw[_EST + k] for k in range(len(ESTIMATE_OUT))], length, by["bending_tol"],
                          _finite([raw[k] for k in range(_EST)]))
    off = by["first"][9 + JACOBIAN_DECISION.index("hint_off_shaft")]
    return status, _refusal(by, off)


def flexion_jacobian(prefix, flat) -> _Chain:
    chain = _Chain(SYMBOL.format(prefix=prefix, name="flexion_jacobian_3d"),
                   [("wrist_pose", 7, 1), ("tip_pose", 7, 1), ("length", 1, 1), ("port_hint", 3, 1),
                    ("sign_hint", 3, 1), ("bending_tol", 1, 1)])
    _pose_steps(chain, flat["pipeline_jacobian"], flat["pipeline"])
    by = chain.by()
    status, refusal = _decided(by)
    hint, wrist, length = by["port_hint"], by["wrist_pose"][:3], by["length"]
    has_hint = _finite(_entries(hint))
    lever = flat["lever_jacobian"](wrist, hint, length)
    at_wrist = ca.norm_2(hint - wrist) <= D.HINT_AT_WRIST_REL * length
    lever_ok = ca.logic_and(ca.logic_not(at_wrist), _finite(_entries(lever)))
    code = _path_code(status, has_hint, at_wrist, lever_ok)
    code = ca.if_else(refusal != 0, refusal, code)
    use_flex = code == D.CODES["FLEXION"]
    use_lever = ca.logic_and(code >= D.CODES["HINT_STRAIGHT"], code <= D.CODES["HINT_NONFINITE"])
    chain.step(None, [code, use_flex, use_lever], ["code", "use_flex", "use_lever"])
    by = chain.by()
    use_flex, use_lever = by["use_flex"], by["use_lever"]
    # the second evaluations: the inputs of the branch taken, or SAFE's
    chain.step(flat["pipeline"], [ca.if_else(use_flex, by["wrist_pose"], ca.DM(SAFE["wrist_pose"])),
                                  ca.if_else(use_flex, by["tip_pose"], ca.DM(SAFE["tip_pose"])),
                                  ca.if_else(use_flex, length, SAFE["length"]), ca.SX(ca.DM(UP))], ["flex"])
    chain.step(flat["lever_jacobian"], [ca.if_else(use_lever, wrist, ca.DM(SAFE["wrist_pose"][:3])),
                                        ca.if_else(use_lever, hint, ca.DM(SAFE["port_position"])),
                                        ca.if_else(use_lever, length, SAFE["length"])], ["lever"])
    by = chain.by()
    flex, lev = by["flex"], by["lever"]
    outs = []
    for block, public, lever_at in BLOCKS:
        k0 = _START[block]
        outs.append((public, _matrix([ca.if_else(use_flex, flex[k0 + k],
                                                 ca.if_else(use_lever, lev[lever_at + k], NAN))
                                      for k in range(9)])))
    outs += _estimate_outputs([by["raw"][_EST + k] for k in range(len(ESTIMATE_OUT))], by["code"] < 0)
    outs.append(("status", by["code"]))
    chain.recipe = chain.finish(outs)
    return chain


def estimate(prefix, flat) -> _Chain:
    chain = _Chain(SYMBOL.format(prefix=prefix, name="estimate_3d"),
                   [("wrist_pose", 7, 1), ("tip_pose", 7, 1), ("length", 1, 1), ("sign_hint", 3, 1),
                    ("bending_tol", 1, 1)])
    _pose_steps(chain, flat["pipeline_jacobian"], flat["pipeline"])
    by = chain.by()
    status, refusal = _decided(by)
    code = ca.if_else(refusal != 0, refusal, _path_code(status, ca.SX(0), ca.SX(0), ca.SX(0)))
    outs = _estimate_outputs([by["raw"][_EST + k] for k in range(len(ESTIMATE_OUT))], code < 0)
    chain.recipe = chain.finish(outs + [("status", code)])
    return chain


def lever(prefix, flat) -> _Chain:
    chain = _Chain(SYMBOL.format(prefix=prefix, name="lever_jacobian_3d"),
                   [("wrist_position", 3, 1), ("port_position", 3, 1), ("length", 1, 1)])
    by = chain.by()
    chain.step(flat["lever_jacobian"], [by["wrist_position"], by["port_position"], by["length"]], ["out"])
    out = chain.by()["out"]
    chain.recipe = chain.finish([("J", _matrix([out[k] for k in range(9)])),
                                 ("W", _matrix([out[9 + k] for k in range(9)]))])
    return chain


def forward(prefix, flat, held: str) -> _Chain:
    name = f"forward_{held}_force"
    chain = _Chain(SYMBOL.format(prefix=prefix, name=name + "_3d"),
                   [("wrist_position", 3, 1), ("port_position", 3, 1), ("load_direction", 3, 1),
                    ("force_over_ei", 1, 1), ("length", 1, 1), ("wrist_roll", 1, 1)])
    by = chain.by()
    chain.step(flat[name], [by[n] for n, _, _ in chain.inputs], ["out"])
    by = chain.by()
    out = by["out"]
    chain.recipe = chain.finish([
        ("tip_pose", _col([out[k] for k in range(7)])),
        ("wrist_pose", ca.vertcat(by["wrist_position"], _col([out[7 + k] for k in range(4)]))),
        ("port_arc_length", out[11]), ("residual_eq18", out[12])])
    return chain


DOCS = {
    "flexion_jacobian_3d": "J, W (3x3, world; W_registration, J_tip_held, W_tip_held), the estimate "
                           "by field and the path code from 6-DoF poses (flexjac.flexion_jacobian_3d).",
    "estimate_3d": "The bending plane, a, F_p/EI and the port from 6-DoF poses, with the path code.",
    "lever_jacobian_3d": "The 3-D lever about the port (eq. 17 in 3-D): J and W.",
    "forward_port_force_3d": "The 3-D forward model, port fixed, F_p/EI given: the poses (eq. 18).",
    "forward_tip_force_3d": "The 3-D forward model, port fixed, F_t/EI given (F_t L = F_p a).",
}


def _chains(funcs, prefix) -> list[_Chain]:
    flat = {f.name()[len(prefix):]: f for f in funcs}
    return [flexion_jacobian(prefix, flat), estimate(prefix, flat), lever(prefix, flat),
            forward(prefix, flat, "port"), forward(prefix, flat, "tip")]


API_ABOUT = (
    "The named 3-D functions of flexjac.casadi_function (derive/threed/casadi_api.py), rebuilt on",
    "the installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:",
    "each is a chain of the stages below (shapes, names, the decisions and their branches), each",
    "feeding one flat function, as RECIPES at the end lists them.")

_BUILT: dict = {}


def _module(funcs, prefix: str, stamp: str) -> tuple[str, dict, list]:
    """casadi/api.py's text, the namespace it defines (executed beside functions.py) and the
    named functions it builds."""
    key = (prefix, stamp, tuple(f.name() for f in funcs))
    hit = _BUILT.get(key)
    if hit is None:
        chains = _chains(funcs, prefix)
        text = (emit_casadi.emit([s for c in chains for s in c.stages], stamp, builder="_stage",
                                 about=API_ABOUT)
                + render("threed_named_api.py.in", recipes="\n".join(c.recipe for c in chains)))
        with tempfile.TemporaryDirectory() as tmp:
            (Path(tmp) / "functions.py").write_text(emit_casadi.emit(funcs, stamp))
            (Path(tmp) / "api.py").write_text(text)
            namespace = {"__file__": str(Path(tmp) / "api.py"), "__name__": "flexjac_threed_api_check"}
            exec(compile(text, "api.py", "exec"), namespace)  # noqa: S102 - the module just written
            built = [(chain, namespace["build"](chain.symbol)) for chain in chains]
        _check_safe(built[0][1])
        hit = _BUILT[key] = (text, namespace, built)
    return hit


def build(specs, funcs, prefix: str, stamp: str):
    """(the named functions, their manifest entries): built from casadi/api.py's text."""
    _, _, built = _module(funcs, prefix, stamp)
    out, entries = [], []
    for chain, fun in built:
        public = chain.symbol[len(prefix) + len("api_"):]
        out.append(fun)
        entries.append({"name": public, "symbol": fun.name(), "doc": DOCS[public],
                        "inputs": [list(i) for i in chain.inputs],
                        "outputs": [[fun.name_out(k), *fun.size_out(k)] for k in range(fun.n_out())],
                        "defaults": {n: DEFAULTS[n] for n, _, _ in chain.inputs if n in DEFAULTS},
                        "bound": [n for n, _, _ in chain.inputs if n == "bending_tol"],
                        "casadi": f"casadi/{fun.name()}.casadi"})
    return out, entries


def source(specs, funcs, prefix: str, stamp: str, api_funcs) -> str:
    """casadi/api.py; checked here: it rebuilds each of ``api_funcs`` to the same serialized
    bytes (so it and the .casadi cache are one function)."""
    text, namespace, _ = _module(funcs, prefix, stamp)
    with tempfile.TemporaryDirectory() as tmp:
        for fun in api_funcs:
            a, b = Path(tmp) / "a.casadi", Path(tmp) / "b.casadi"
            fun.save(str(a))
            namespace["build"](fun.name()).save(str(b))
            if a.read_bytes() != b.read_bytes():
                raise ArithmeticError(f"casadi/api.py rebuilds {fun.name()} differently")
    return text


def _check_safe(f: ca.Function) -> None:
    """SAFE is the flexion path, with a finite J and finite derivatives of J."""
    args = [SAFE["wrist_pose"], SAFE["tip_pose"], SAFE["length"], [NAN] * 3, [NAN] * 3, 1e-9]
    res = f(*args)
    w = ca.SX.sym("w", 7)
    J = f(w, *args[1:])[0]
    dJ = ca.Function("dJ", [w], [ca.jacobian(ca.vec(J), w)])(SAFE["wrist_pose"])
    if int(res[-1]) != D.CODES["FLEXION"] or not np.isfinite(np.array(dJ)).all():
        raise ArithmeticError(f"SAFE is not a bent configuration with finite derivatives: status {res[-1]}")
