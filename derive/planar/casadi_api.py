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

Inputs the runtime binds as constants (``ei``, ``params`` of the parametric catalogue,
``bending_tol``) are listed under "bound" in the manifest entry.
"""

from __future__ import annotations

import casadi as ca
import sympy as sp

from derive.codegen.to_casadi import Translator
from derive.planar import decisions as D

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


def named(spec, f: ca.Function, prefix: str, lever: ca.Function | None):
    """The named SX function of ``spec`` (flat function ``f``) and its manifest entry."""
    ins, flat = [], []
    for name, syms in spec.inputs:
        width = len(syms)
        if name in MATRIX_INPUTS and width == 4:
            m = ca.SX.sym(name, 2, 2)
            flat.append(ca.vertcat(m[0, 0], m[0, 1], m[1, 0], m[1, 1]))
        else:
            m = ca.SX.sym(name, width)
            flat.append(m)
        ins.append((name, m))
    raw = f(*flat)
    values = [raw[k] for k in range(raw.numel())]
    is_flex = spec.name.endswith("flexion_jacobian") and spec.outputs[:4] == ["J11", "J12", "J21", "J22"]
    is_est = spec.name.endswith("estimate")
    names_in = [n for n, _ in ins]
    needs_port = "port_position" in names_in  # clamped wrist: the port is an input
    extra_out = []
    if is_flex or is_est:
        length = ins[names_in.index("length")][1]
        off = 4 if is_flex else 0
        a, sd = values[off], values[off + 6]
        if needs_port:
            tol = ca.SX(0)
        else:
            tol = ca.SX.sym("bending_tol")
        if is_flex:
            if needs_port:
                hint = ins[names_in.index("port_position")][1]
                status = bend_status(ca.SX(1), a, length, _all_finite(values[:4]), ca.SX(0))
            else:
                hint = ca.SX.sym("port_hint", 2)
                ins.append(("port_hint", hint))
                status = bend_status(sd, a, length, _all_finite(values[:4]), tol)
            wrist = ins[names_in.index("wrist_pose")][1][:2]
            jl = lever(wrist, hint, length)
            lever_v = [jl[k] for k in range(4)]
            at_wrist = ca.norm_2(hint - wrist) <= D.HINT_AT_WRIST_REL * length
            code = path_code(status, _all_finite([hint[0], hint[1]]), at_wrist, _all_finite(lever_v))
            # J from a second evaluation whose inputs are a fixed, bent configuration unless
            # its branch is taken, so the branch not taken has finite values and derivatives
            # (a masked 0/0 would still give 0 * NaN = NaN in the derivatives).
            use_flex = code == D.CODES["FLEXION"]
            use_lever = ca.logic_and(code >= D.CODES["HINT_STRAIGHT"], code <= D.CODES["HINT_NONFINITE"])
            safe = [_safe(use_flex, name, m) for (name, m) in ins[:len(flat)]]
            safe_flat = [ca.vertcat(m[0, 0], m[0, 1], m[1, 0], m[1, 1]) if m.size2() == 2 else m
                         for m in safe]
            jf = f(*safe_flat)
            wl, pl = ca.if_else(use_lever, wrist, SAFE["wrist_pose"][:2]), ca.if_else(use_lever, hint, [0, 0])
            jl = lever(wl, pl, ca.if_else(use_lever, length, SAFE["length"][0]))
            values[:4] = [ca.if_else(use_flex, jf[k],
                                     ca.if_else(use_lever, jl[k], ca.SX(float("nan")))) for k in range(4)]
        else:
            code = path_code(bend_status(sd, a, length, ca.SX(1), tol), ca.SX(0), ca.SX(0), ca.SX(0))
        if not needs_port:
            ins.append(("bending_tol", tol))
        extra_out.append(("status", code))
    # a clamped wrist's port (at rest) is an input: the estimate's (loaded) port is renamed
    outs = [(n + "_estimate" if n in names_in else n, v) for n, v in _group(spec.outputs, values)]
    outs += extra_out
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
