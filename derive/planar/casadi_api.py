"""The named CasADi functions of an artifact: matrix shapes, named fields, a status output.

The generated functions (derive/planar/functions.py) keep one flat output ``out`` so that the C ABI
is the same for all of them.  For CasADi users each is rebuilt here, at build time, as an
SX function with named inputs and outputs (``flexjac.casadi_function`` loads them):

* ``J11 J12 J21 J22`` become ``J``, 2x2 with J[i, j] = d tip_i / d wrist_j (the orientation
  of ``flexjac.flexion_jacobian``); ``port_x, port_y`` become ``port_position`` (2x1),
  ``tip_x, tip_y`` ``tip_position`` (2x1); 2x2 inputs (``j_true``, ``j_est``) likewise.
* ``flexion_jacobian`` gains the inputs ``port_hint`` (2x1) and ``bending_tol`` and the
  output ``status``: the path code of derive/planar/decisions.py, translated from its SymPy
  expressions (:func:`decisions.bend_status_expr`, :func:`decisions.path_code_expr`), so
  the decision is defined once.  ``J`` is the flexion Jacobian on path 0, the lever
  Jacobian about ``port_hint`` on paths 1-3 (a straight shaft, a port outside, J not
  finite), NaN on the invalid paths (4-9; a NaN ``port_hint``, the default, means none).
  The branches are CasADi ``if_else``: the branch not taken (and its derivatives) is
  masked, never propagated.  A model whose port is an input (clamped wrist) uses it as
  the hint, with the straight-shaft test off, as the Python runtime does.
* ``estimate`` gains ``bending_tol`` and ``status`` (the path code of ``Estimate.path``).
* Input the C API refuses gives its refusal code as ``status`` (negative, never a path) and a
  NaN ``J``: a length that is not a finite number > 0 (BAD_LENGTH, -2), a pose number that is
  Inf or NaN (NONFINITE_INPUT, -4), wrist and tip closer than 1e-12 L (POSES_COINCIDE, -5).

Inputs the runtime binds as constants (``ei``, ``params`` of the parametric catalogue,
``bending_tol``) are listed under "bound" in the manifest entry.
"""

from __future__ import annotations

import casadi as ca
import sympy as sp

from ..codegen.to_casadi import Translator
from . import decisions as D

#: Functions of derive/planar/functions.py kept for checks only (no named version).
SKIP = ("appendix_corrected",)
SYMBOL = "{prefix}api_{name}"
GROUPS = {("J11", "J12", "J21", "J22"): "J", ("port_x", "port_y"): "port_position",
          ("tip_x", "tip_y"): "tip_position"}
MATRIX_INPUTS = ("j_true", "j_est")  # 4 entries, row-major -> 2x2
#: Default value of an input a caller may leave out of a keyword call (CasADi's default_in).
#: (NaN for port_hint: no hint, codes 4-6.)  Stored as text in the manifest (JSON has no NaN).
DEFAULTS = {"port_hint": "nan"}


class _Decide(Translator):
    """The Translator with the logic of decisions.py: is_finite, ==, !=, And, Or, Not."""

    def _node(self, e):
        if isinstance(e, D.is_finite):
            return ca.fabs(self(e.args[0])) < ca.inf  # false for NaN and +-Inf
        if isinstance(e, (sp.Eq, sp.Ne)):
            lhs, rhs = self(e.lhs), self(e.rhs)
            return lhs == rhs if isinstance(e, sp.Eq) else lhs != rhs
        if isinstance(e, (sp.And, sp.Or)):
            fold = ca.logic_and if isinstance(e, sp.And) else ca.logic_or
            out = self(e.args[0])
            for arg in e.args[1:]:
                out = fold(out, self(arg))
            return out
        if isinstance(e, sp.Not):
            return ca.logic_not(self(e.args[0]))
        return super()._node(e)


def bend_status(sd, a, length, j_ok, tol):
    return _Decide({D.sd: sd, D.a: a, D.L: length, D.j_ok: j_ok, D.tol: tol, D.m_sd: ca.SX(0),
                    D.m_a: ca.SX(0)})(D.bend_status_expr())


def path_code(status, has_hint, at_wrist, lever_ok):
    return _Decide({D.status: status, D.has_hint: has_hint, D.at_wrist: at_wrist,
                    D.lever_ok: lever_ok})(D.path_code_expr())


def refused(code, by):
    """``code``, or the C API's refusal (negative: no path, J NaN) of the named inputs ``by``
    (length, wrist_pose, tip_pose) where it refuses them (:func:`decisions.refusal_expr`)."""
    wrist, tip, length = by["wrist_pose"], by["tip_pose"], by["length"]
    poses = [wrist[k] for k in range(3)] + [tip[k] for k in range(3)]
    values = {D.L: length, D.poses_finite: _all_finite(poses),
              D.chord: ca.hypot(tip[0] - wrist[0], tip[1] - wrist[1])}
    refusal = _Decide(values)(D.refusal_expr())
    return ca.if_else(refusal != 0, refusal, code)


#: A bent configuration (the README's): the inputs of the branch not taken.
SAFE = {"wrist_pose": [-0.25, 0.0, -0.0131], "tip_pose": [0.105, 0.0039, 0.0428], "length": [0.355]}


def _safe(use, name, m):
    return ca.if_else(use, m, SAFE[name]) if name in SAFE else m


def _all_finite(xs):
    out = ca.SX(1)
    for x in xs:
        out = ca.logic_and(out, ca.fabs(x) < ca.inf)
    return out


def _group(names, values):
    """Named outputs: runs of GROUPS become matrices, the rest stay scalars."""
    out, i = [], 0
    while i < len(names):
        for run, label in GROUPS.items():
            if tuple(names[i:i + len(run)]) == run:
                v = values[i:i + len(run)]
                out.append((label, ca.vertcat(ca.horzcat(*v[:2]), ca.horzcat(*v[2:])) if len(run) == 4
                            else ca.vertcat(*v)))
                i += len(run)
                break
        else:
            out.append((names[i], values[i]))
            i += 1
    return out


def _flatten(m):
    """A named input as the flat function takes it (2x2 matrices row-major)."""
    return ca.vertcat(m[0, 0], m[0, 1], m[1, 0], m[1, 1]) if m.size2() == 2 else m


def _inputs(spec):
    """The named inputs: the spec's (2x2 for MATRIX_INPUTS), then port_hint and bending_tol
    where the function decides a path; and which kind of function it is."""
    ins = []
    for name, syms in spec.inputs:
        width = len(syms)
        shape = (2, 2) if name in MATRIX_INPUTS and width == 4 else (width, 1)
        ins.append((name, ca.SX.sym(name, *shape)))
    is_flex = spec.name.endswith("flexion_jacobian") and spec.outputs[:4] == ["J11", "J12", "J21", "J22"]
    is_est = spec.name.endswith("estimate")
    needs_port = "port_position" in [n for n, _ in ins]  # clamped wrist: the port is an input
    n_flat = len(ins)
    if (is_flex or is_est) and not needs_port:
        tol = ca.SX.sym("bending_tol")
        if is_flex:
            ins.append(("port_hint", ca.SX.sym("port_hint", 2)))
        ins.append(("bending_tol", tol))
    return ins, n_flat, is_flex, is_est, needs_port


def _choose(ins, n_flat, values, lever, needs_port):
    """The flexion Jacobian's path (first stage): its code, and the inputs of the second
    evaluations: a fixed, bent configuration unless its branch is taken, so that the branch
    not taken has finite values and derivatives (a masked 0/0 would still give 0 * NaN = NaN
    in the derivatives)."""
    by = dict(ins)
    length = by["length"]
    a, sd = values[4], values[4 + 6]
    if needs_port:
        hint = by["port_position"]
        status = bend_status(ca.SX(1), a, length, _all_finite(values[:4]), ca.SX(0))
    else:
        hint = by["port_hint"]
        status = bend_status(sd, a, length, _all_finite(values[:4]), by["bending_tol"])
    wrist = by["wrist_pose"][:2]
    jl = lever(wrist, hint, length)
    lever_v = [jl[k] for k in range(4)]
    at_wrist = ca.norm_2(hint - wrist) <= D.HINT_AT_WRIST_REL * length
    code = refused(path_code(status, _all_finite([hint[0], hint[1]]), at_wrist,
                             _all_finite(lever_v)), by)
    use_flex = code == D.CODES["FLEXION"]
    use_lever = ca.logic_and(code >= D.CODES["HINT_STRAIGHT"], code <= D.CODES["HINT_NONFINITE"])
    safe_flat = [_flatten(_safe(use_flex, name, m)) for name, m in ins[:n_flat]]
    wl, pl = ca.if_else(use_lever, wrist, SAFE["wrist_pose"][:2]), ca.if_else(use_lever, hint, [0, 0])
    return [code, use_flex, use_lever], safe_flat, [wl, pl, ca.if_else(use_lever, length, SAFE["length"][0])]


def _outputs(spec, ins, values, needs_port, is_flex, is_est, chosen=None, jf=None, jl=None):
    """The named outputs (second stage): the flat outputs grouped and renamed, and for the
    decided functions J by path and the status."""
    by = dict(ins)
    values = list(values)
    extra_out = []
    if is_flex:
        code, use_flex, use_lever = chosen
        values[:4] = [ca.if_else(use_flex, jf[k],
                                 ca.if_else(use_lever, jl[k], ca.SX(float("nan")))) for k in range(4)]
        extra_out.append(("status", code))
    elif is_est:
        tol = ca.SX(0) if needs_port else by["bending_tol"]
        code = refused(path_code(bend_status(values[6], values[0], by["length"], ca.SX(1), tol),
                                 ca.SX(0), ca.SX(0), ca.SX(0)), by)
        extra_out.append(("status", code))
    # a clamped wrist's port (at rest) is an input: the estimate's (loaded) port is renamed
    names_in = [n for n, _ in ins]
    outs = [(n + "_estimate" if n in names_in else n, v) for n, v in _group(spec.outputs, values)]
    return outs + extra_out


def named(spec, f: ca.Function, prefix: str, lever: ca.Function | None):
    """The named SX function of ``spec`` (flat function ``f``) and its manifest entry."""
    ins, n_flat, is_flex, is_est, needs_port = _inputs(spec)
    raw = f(*[_flatten(m) for _, m in ins[:n_flat]])
    values = [raw[k] for k in range(raw.numel())]
    chosen = jf = jl = None
    if is_flex:
        chosen, safe_flat, lever_args = _choose(ins, n_flat, values, lever, needs_port)
        jf, jl = f(*safe_flat), lever(*lever_args)
    outs = _outputs(spec, ins, values, needs_port, is_flex, is_est, chosen, jf, jl)
    fun = ca.Function(SYMBOL.format(prefix=prefix, name=spec.name), [m for _, m in ins],
                      [v for _, v in outs], [n for n, _ in ins], [n for n, _ in outs])
    entry = {"name": spec.name, "symbol": fun.name(), "doc": spec.doc,
             "inputs": [[n, m.size1(), m.size2()] for n, m in ins],
             "outputs": [[n, v.size1(), v.size2()] for n, v in outs],
             "defaults": {n: DEFAULTS[n] for n, _ in ins if n in DEFAULTS},
             "bound": [n for n, _ in ins if n in ("ei", "params", "bending_tol")],
             "casadi": f"casadi/{fun.name()}.casadi"}
    return fun, entry


def build(specs, funcs, prefix: str):
    """(functions, manifest entries) of every spec but SKIP."""
    by_name = {s.name: f for s, f in zip(specs, funcs)}
    lever = by_name.get("lever_jacobian")
    if lever is None and any(s.name.endswith("flexion_jacobian") for s in specs):
        raise ValueError("flexion_jacobian needs lever_jacobian in the same artifact")
    out = [named(s, f, prefix, lever) for s, f in zip(specs, funcs) if s.name not in SKIP]
    return [f for f, _ in out], [e for _, e in out]


def _stages(spec, f: ca.Function, lever: ca.Function | None, symbol: str) -> list[ca.Function]:
    """The stages of :func:`named` as SX functions of placeholders (the named inputs, the flat
    output ``raw`` and, for the flexion Jacobian, what :func:`_choose` chose and the second
    evaluations), for casadi/api.py to compose over casadi/functions.py."""
    ins, n_flat, is_flex, is_est, needs_port = _inputs(spec)
    raw = ca.SX.sym("raw", f.numel_out(0))
    values = [raw[k] for k in range(raw.numel())]
    args, out = [m for _, m in ins] + [raw], []
    chosen = jf = jl = None
    if is_flex:
        chosen, safe_flat, lever_args = _choose(ins, n_flat, values, lever, needs_port)
        out.append(ca.Function(symbol + "_choose", args, chosen + safe_flat + lever_args))
        chosen = [ca.SX.sym(n) for n in ("code", "use_flex", "use_lever")]
        jf, jl = ca.SX.sym("jf", f.numel_out(0)), ca.SX.sym("jl", lever.numel_out(0))
        args += chosen + [jf, jl]
    outs = _outputs(spec, ins, values, needs_port, is_flex, is_est, chosen, jf, jl)
    out.append(ca.Function(symbol + "_outputs", args, [v for _, v in outs]))
    return out


API_ABOUT = (
    "The named functions of flexjac.casadi_function (derive/planar/casadi_api.py), rebuilt on the",
    "installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:",
    "each calls its flat function (and, deciding a path, the flat function and the lever again)",
    "through the stages below, which hold only what the named function adds (shapes, names, the",
    "path code and its branches).")


def source(specs, funcs, prefix: str, stamp: str, api_funcs) -> str:
    """casadi/api.py: the stages of every named function and the recipe that composes them
    over casadi/functions.py.  Checked here: on this CasADi it rebuilds each of ``api_funcs``
    to the same serialized bytes, so it and the .casadi cache are one function."""
    import tempfile
    from pathlib import Path

    from ..codegen import emit_casadi
    from ..codegen.template import render

    lever = {s.name: f for s, f in zip(specs, funcs)}.get("lever_jacobian")
    stages, recipes = [], []
    for (spec, f), fun in zip([(s, f) for s, f in zip(specs, funcs) if s.name not in SKIP], api_funcs):
        ins, n_flat, is_flex, _, _ = _inputs(spec)
        stages += _stages(spec, f, lever, fun.name())
        inputs = [(n, m.size1(), m.size2()) for n, m in ins]
        recipes.append(f"    {fun.name()!r}: ({f.name()!r}, {lever.name() if is_flex else None!r}, "
                       f"{inputs!r}, {n_flat}, {tuple(fun.name_out())!r}),")
    text = (emit_casadi.emit(stages, stamp, builder="_stage", about=API_ABOUT)
            + render("named_api.py.in", recipes="\n".join(recipes)))
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "functions.py").write_text(emit_casadi.emit(funcs, stamp))
        (Path(tmp) / "api.py").write_text(text)
        namespace = {"__file__": str(Path(tmp) / "api.py"), "__name__": "flexjac_api_check"}
        exec(compile(text, "api.py", "exec"), namespace)  # noqa: S102 - the module just written
        for fun in api_funcs:
            a, b = Path(tmp) / "a.casadi", Path(tmp) / "b.casadi"
            fun.save(str(a))
            namespace["build"](fun.name()).save(str(b))
            if a.read_bytes() != b.read_bytes():
                raise ArithmeticError(f"casadi/api.py rebuilds {fun.name()} differently")
    return text
