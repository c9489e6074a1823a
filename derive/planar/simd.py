"""The paper's pipeline as a structure-of-arrays C loop that gcc vectorizes.

Build time only, like the rest of ``derive/``.  :func:`write` (called at the
end of :func:`derive.codegen.artifact.generate`) writes ``generated/c/flexjac_batch.c``
and ``.h`` and registers them in the manifest under ``"files"`` and
``"batch"``.  The file holds three loops over ``n`` configurations and a function of one::

    void flexjac_batch_flexion_jacobian(long n,
        const double *restrict xw, *yw, *thw, *xt, *yt, *tht,   (one array per coordinate)
        double length, double bending_tol,
        double *restrict j11, *j12, *j21, *j22, int *restrict status);
    void flexjac_batch_flexion_jacobian_info(... the same ..., int *restrict status,
        double *restrict port_arc_length, ... 7 estimate outputs, as derive.planar.functions.ESTIMATE_OUT);
    int flexjac_batch_flexion_jacobian_one(const double *wrist, const double *tip,
        double length, double bending_tol, double *J);      (returns the status)
    int flexjac_batch_flexion_jacobian_rows(long n, const double *wrist, long wrist_stride,
        const double *tip, long tip_stride, double length, double bending_tol,
        double *J, int *status);                            (the first loop on (n, 3) rows)

The rows loop is the first loop reading pose rows and writing J rows itself: a batch from an
(N, 3) array needs no copy into one array per coordinate and back, which cost a 10^6-row call
from Python as much as the loop itself (docs/performance.md).  It also makes the checks of the
inputs that the others leave to the caller (finite values, wrist and tip apart): on their bits,
which -ffast-math cannot assume away, and it returns nonzero when one fails.

The one-configuration function is the same program without step 5 below (shared
divisions lengthen the chain of dependent operations, and one configuration's
latency is what a servo loop waits for).

How the expressions are made; every step is checked before a file is written:

1. The same SymPy expressions as the scalar C (``derive.planar.functions._pipeline_exprs``):
   eqs. (8)-(14), then J_i of eq. (5) with the port and F_p/EI fixed.
2. Exact identities that take transcendental calls out of the loop
   (:data:`IDENTITIES`): ``tan(theta - atan2(Y, X)) = (X tan theta - Y) / (X + Y tan theta)``
   (eqs. 13-14 need no chord angle), and sin/cos of a sum of atan/atan2 terms expanded
   by the addition theorems, SymPy evaluating ``sin(atan2(Y, X)) = Y / sqrt(X^2 + Y^2)``
   and the like (eqs. 7-8 need no angle at all).  :func:`check_identities` evaluates
   the rewritten and the original expressions in 40-digit arithmetic on random bent
   configurations and refuses a difference above 1e-25.
3. Common-subexpression elimination (``sympy.cse``) and SymPy's C99 printer, with
   small integer powers printed as products.
4. A ``cos(u)`` whose ``sin(u)`` is also computed is printed as ``sin(u + pi/2)``:
   gcc fuses such a pair into ``sincos``, which has no vector variant in glibc's
   libmvec and keeps the whole loop scalar.  (After step 2 the paper's pipeline
   has no such pair; the rule stays for models that do.)
5. Divisions shared (:func:`share_divisions`): in the vector loop the divider (which
   vdivpd and vsqrtpd share) is the bottleneck, so reciprocals that do not depend on
   one another are computed with one division (Montgomery's trick), and products of
   inverse square roots of non-negative quantities with one square root: 11
   divisions and 3 roots become 3 and 2.  :func:`check_program` evaluates the
   rewritten program against the expressions in float64 before it is printed, and
   the loop flags (status 6) any row whose products of denominators leave
   :data:`PRODUCT_RANGE`, where sharing could lose digits.
6. A branch-free status per element, the path codes of ``flexjac._results``:
   FLEXION = 0 where the fast loop's J is the answer; NO_PORT_STRAIGHT = 4,
   NO_PORT_OUTSIDE = 5, NO_PORT_NONFINITE = 6 otherwise.  Code 0 is given only
   with a margin (:data:`SD_MARGIN`, :data:`A_MARGIN`, :data:`J_LIMIT`): a row
   within rounding of a threshold is flagged, so that the caller, which
   re-evaluates every flagged row with the checked scalar path (and applies the
   port_hint lever there), returns exactly the scalar path's codes.

The loop is meant for ``-O3 -ffast-math -fopenmp -march=native -lmvec``.
-ffast-math lets the compiler assume that no value is NaN or Inf, so the
status uses an integer test of the exponent bits, which that assumption
cannot remove, and the caller validates the inputs before the loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.c import C99CodePrinter

from ..codegen import template
from ..codegen.opcount import count as _count
from ..codegen.spec import STAMP
from . import beam, decisions, functions, inversion
from . import identities as identities_mod
from .divisions import PRODUCT_RANGE, check_program, share_divisions
from .identities import IDENTITIES, INPUTS

STEM = "flexjac_batch"
KERNEL = "flexjac_batch_flexion_jacobian"
INFO_KERNEL = "flexjac_batch_flexion_jacobian_info"
ONE = "flexjac_batch_flexion_jacobian_one"
ROWS = "flexjac_batch_flexion_jacobian_rows"

J_OUTPUTS = ("j11", "j12", "j21", "j22")
EST_OUTPUTS = tuple(functions.ESTIMATE_OUT)

#: The loop's status codes: the path codes of derive/planar/decisions.py without a port_hint.
FLEXION = decisions.CODES["FLEXION"]
NO_PORT_STRAIGHT = decisions.CODES["NO_PORT_STRAIGHT"]
NO_PORT_OUTSIDE = decisions.CODES["NO_PORT_OUTSIDE"]
NO_PORT_NONFINITE = decisions.CODES["NO_PORT_NONFINITE"]

#: Code 0 needs |slope difference| > bending_tol + SD_MARGIN g, g = (1 + s0^2 + sL^2)
#: (1 + |theta_w| + |theta_t|): a bound, with room, on how far the fast loop's and the
#: scalar path's slopes (computed differently, eqs. 13-14) can differ by rounding.
SD_MARGIN = 1e-12
#: ... and A_MARGIN (L + |a|) g / |slope difference| < a < L - the same.
A_MARGIN = 1e-12
#: ... and every |J_ij| < J_LIMIT (larger entries are re-evaluated by the checked path).
J_LIMIT = 1e8
#: The rows loop refuses a call whose wrist and tip lie within this times L of each other: the
#: checked path's POSES_COINCIDE distance with room for the rounding of the squared distance
#: (so every call the checked path refuses is refused here, and it raises its own error).
ROWS_COINCIDE_REL = decisions.POSES_COINCIDE_REL * (1.0 + 1e-6)


class sin_shifted(sp.Function):  # noqa: N801  (printed as a C call)
    """sin(u + pi/2), kept unevaluated so that SymPy does not turn it back into cos(u)."""


@dataclass
class Kernel:
    """What :func:`build` found: expressions, C text, operation counts."""

    c_text: str
    h_text: str
    operations: dict
    identity_error: float
    n_subexpressions: dict
    program_error: float = 0.0


class _Printer(C99CodePrinter):
    """C99 with x**2 as x*x, x**-1 as 1.0/x, and :class:`sin_shifted`."""

    def _print_Pow(self, expr):
        base, ex = expr.as_base_exp()
        b = self.parenthesize(base, 100)  # always parenthesize the base of a product
        if ex.is_Integer and 1 < ex <= 4:
            return "(" + "*".join([b] * int(ex)) + ")"
        if ex.is_Integer and -4 <= ex <= -1:
            return "(1.0/(" + "*".join([b] * int(-ex)) + "))"
        if ex == sp.S.Half:
            return f"sqrt({self._print(base)})"
        if ex == -sp.S.Half:
            return f"(1.0/sqrt({self._print(base)}))"
        return super()._print_Pow(expr)

    def _print_sin_shifted(self, expr):
        return f"sin(({self._print(expr.args[0])}) + 1.5707963267948966)"


def _unfuse_sincos(exprs: list[sp.Expr]) -> list[sp.Expr]:
    """cos(u) -> sin_shifted(u) wherever sin(u) is computed too (see the module doc, step 4)."""
    sins = set()
    for e in exprs:
        sins |= {f.args[0] for f in e.atoms(sp.sin)}
    return [e.replace(lambda x: isinstance(x, sp.cos) and x.args[0] in sins,
                      lambda x: sin_shifted(x.args[0])) for e in exprs]


def _print_nodes(nodes, printer: _Printer) -> list[str]:
    """C statements of :func:`share_divisions`' nodes (guards of the products into ``rg``)."""
    lines = []
    for nd in nodes:
        if nd[0] == "def":
            lines.append(f"        const double {nd[1]} = {printer.doprint(nd[2])};")
            continue
        g = nd[1]
        ds = [str(d) for d, _ in g.members]
        rs = [str(r) for _, r in g.members]
        if len(ds) == 1:
            lines.append(f"        const double {rs[0]} = 1.0/{ds[0]};")
            continue
        p = [f"p{g.level}_{j}" for j in range(len(ds))]
        lines.append(f"        /* {len(ds)} reciprocals, one division (level {g.level}) */")
        prods = [f"{p[0]} = {ds[0]}"] + [f"{p[j]} = {p[j - 1]}*{ds[j]}" for j in range(1, len(ds))]
        lines.append("        const double " + ", ".join(prods) + ";")
        lines.append("        rg &= " + " & ".join(
            f"(fabs({x}) > {PRODUCT_RANGE[0]!r}) & (fabs({x}) < {PRODUCT_RANGE[1]!r})" for x in p)
            + ";")
        q = f"q{g.level}"
        lines.append(f"        double {q} = 1.0/{p[-1]};")
        for j in range(len(ds) - 1, 0, -1):
            lines.append(f"        const double {rs[j]} = {q}*{p[j - 1]}; {q} *= {ds[j]};")
        lines.append(f"        const double {rs[0]} = {q};")
    return lines


def _status_lines(indent: str) -> list[str]:
    """The status of one element: derive/planar/decisions.py's bend status (with the margins that
    flag rows within rounding of a threshold), as a path code without a port_hint."""
    jv = [f"v_{o}" for o in J_OUTPUTS]
    j_ok = " & ".join(f"flexjac_is_finite({v}) & (fabs({v}) < {J_LIMIT!r})" for v in jv)
    return [indent + ln for ln in (
        "const double sd = g_sd, a = g_a, s0 = g_s0, sL = g_sL;",
        "const double grow = (1.0 + s0*s0 + sL*sL)*(1.0 + fabs(theta_w) + fabs(theta_t));",
        f"const double m_sd = {SD_MARGIN!r}*grow, m_a = {A_MARGIN!r}*(L + fabs(a))*grow;",
        f"const int j_ok = rg & {j_ok};",
        "const int st = flexjac_path_code(flexjac_bend_status(sd, a, L, j_ok, bending_tol, m_sd, m_a),"
        " 0, 0, 0);")]


def _program(outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr], share: bool):
    """cse'd straight-line program of the outputs and guards: (nodes, ops, check)."""
    exprs = [e for _, e in outputs] + list(guards.values())
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="none")
    body_exprs = _unfuse_sincos([r for _, r in repl] + list(reduced))
    names = [sp.Symbol(f"v_{o}") for o, _ in outputs] + [sp.Symbol(f"g_{k}") for k in guards]
    stmts = [(s, e) for (s, _), e in zip(repl, body_exprs)] + list(zip(names, body_exprs[len(repl):]))
    if share:
        nodes, groups = share_divisions(stmts, {beam.L})
        check = check_program(nodes, list(zip(names, exprs)))
    else:
        nodes, groups, check = [("def", s, e) for s, e in stmts], [], 0.0
    invariant = {nd[1] for nd in nodes if nd[0] == "def" and nd[2].free_symbols <= {beam.L}}
    ops = _count([nd[2] for nd in nodes if nd[0] == "def" and nd[1] not in invariant],
                 frozenset(invariant | {beam.L}))
    ops["div"] = ops.get("div", 0) + len(groups)  # the shared divisions
    ops["mul"] = ops.get("mul", 0) + sum(3 * (len(g.members) - 1) for g in groups)
    ops.pop("total")
    ops["total"] = sum(ops.values())
    return nodes, ops, check


def _loop(name: str, outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr],
          printer: _Printer, doc: str, share: bool = True) -> tuple[str, str, dict, int, float]:
    """One `#pragma omp simd` loop over the inputs: outputs, then the status of the guards."""
    nodes, ops, check = _program(outputs, guards, share)
    out_params = ", ".join(f"double *restrict {o}" for o, _ in outputs)
    in_params = ", ".join(f"const double *restrict {p}" for p, _ in INPUTS)
    proto = (f"void {name}(long n, {in_params},\n    double length, double bending_tol, "
             f"{out_params}, int *restrict status)")
    lines = [f"/* {doc} */", proto + " {", "    const double L = length;",
             "#pragma omp simd", "    for (long i = 0; i < n; ++i) {"]
    lines += [f"        const double {s.name} = {p}[i];" for p, s in INPUTS]
    lines.append("        int rg = 1; /* every product of shared denominators in range */")
    lines += _print_nodes(nodes, printer)
    lines += [f"        {o}[i] = v_{o};" for o, _ in outputs]
    lines += _status_lines("        ") + ["        status[i] = st;", "    }", "}", ""]
    return "\n".join(lines), proto + ";", ops, len(nodes), check


def _rows(name: str, outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr],
          printer: _Printer, doc: str) -> tuple[str, str, dict, int]:
    """The loop of :func:`_loop` reading the caller's (n, 3) pose rows and writing J's (n, 2, 2)
    rows itself, so that a batch from an array of poses needs no copy into one array per
    coordinate and back (gcc vectorizes the strided loads and stores with permutes).  The inputs'
    checks the loop cannot make under -ffast-math are made here on their bits: the function
    returns nonzero when a value is not finite or a wrist and its tip coincide (within
    ROWS_COINCIDE_REL L), and the call is then the checked path's."""
    nodes, ops, _ = _program(outputs, guards, share=True)
    proto = (f"int {name}(long n, const double *restrict wrist, long wrist_stride,\n"
             "    const double *restrict tip, long tip_stride, double length, double bending_tol,\n"
             "    double *restrict J, int *restrict status)")
    src = ("wrist[wrist_stride*i]", "wrist[wrist_stride*i + 1]", "wrist[wrist_stride*i + 2]",
           "tip[tip_stride*i]", "tip[tip_stride*i + 1]", "tip[tip_stride*i + 2]")
    names = [s.name for _, s in INPUTS]
    finite = " & ".join(f"flexjac_is_finite({v})" for v in names)
    lines = [f"/* {doc} */",
             "#if defined(_OPENMP) || defined(FLEXJAC_OPENMP_SIMD)",
             '#define FLEXJAC_SIMD_LOOP_REFUSED _Pragma("omp simd reduction(|:refused)")',
             "#else", "#define FLEXJAC_SIMD_LOOP_REFUSED", "#endif",
             proto + " {", "    const double L = length;",
             f"    const double coincide = {ROWS_COINCIDE_REL!r}*L, coincide2 = coincide*coincide;",
             "    int refused = 0;", "FLEXJAC_SIMD_LOOP_REFUSED", "    for (long i = 0; i < n; ++i) {"]
    lines += [f"        const double {v} = {e};" for v, e in zip(names, src)]
    lines += ["        const double cx = x_t - x_w, cy = y_t - y_w;",
              f"        refused |= !({finite}) | (cx*cx + cy*cy <= coincide2);",
              "        int rg = 1; /* every product of shared denominators in range */"]
    lines += _print_nodes(nodes, printer)
    lines += [f"        J[4*i + {k}] = v_{o};" for k, (o, _) in enumerate(outputs)]
    lines += _status_lines("        ") + ["        status[i] = st;", "    }", "    return refused;",
                                          "}", ""]
    return "\n".join(lines), proto + ";", ops, len(nodes)


def _one(name: str, outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr],
         printer: _Printer, doc: str) -> tuple[str, str, dict, int]:
    """The same program for one configuration, without shared divisions (which lengthen the
    chain of dependent operations: one configuration's latency is what a servo loop waits for)."""
    nodes, ops, _ = _program(outputs, guards, share=False)
    proto = (f"int {name}(const double *restrict wrist, const double *restrict tip, double length,"
             "\n    double bending_tol, double *restrict J)")
    lines = [f"/* {doc} */", proto + " {", "    const double L = length;", "    const int rg = 1;"]
    src = ("wrist[0]", "wrist[1]", "wrist[2]", "tip[0]", "tip[1]", "tip[2]")
    lines += [f"    const double {s.name} = {v};" for (_, s), v in zip(INPUTS, src)]
    lines += [ln[4:] for ln in _print_nodes(nodes, printer)]
    lines += [f"    J[{k}] = v_{o};" for k, (o, _) in enumerate(outputs)]
    lines += _status_lines("    ") + ["    return st;", "}", ""]
    return "\n".join(lines), proto + ";", ops, len(nodes)


def build(identities: bool = True, share: bool = True) -> Kernel:
    """Derive, rewrite, check and print both loops (``identities=False``: step 2 skipped;
    ``share=False``: every division its own, step 4 of the module docstring skipped)."""
    exprs = functions._pipeline_exprs(identities=False)  # as derived: the identities' reference
    inv = inversion.invert()
    slopes = [inv.wrist_slope, inv.tip_slope]
    if identities:
        new, err = identities_mod.rewrite_checked(exprs + slopes)
        exprs, slopes = new[:-2], new[-2:]
    else:
        err = 0.0
    J, est = exprs[:4], exprs[4:]
    guards = {"sd": est[6], "a": est[0], "s0": slopes[0], "sL": slopes[1]}
    printer = _Printer()
    k1, p1, ops1, n1, c1 = _loop(KERNEL, list(zip(J_OUTPUTS, J)), guards, printer,
                                 "J_i row-major and a status code per configuration", share)
    k2, p2, ops2, n2, c2 = _loop(INFO_KERNEL, list(zip(J_OUTPUTS + EST_OUTPUTS, J + est)), guards,
                                 printer, "the same, and the estimate (eqs. 8-14) per configuration",
                                 share)
    k3, p3, ops3, n3 = _one(ONE, list(zip(J_OUTPUTS, J)), guards, printer,
                            "J_i row-major of one configuration (wrist[3], tip[3]); returns the status")
    k4, p4, ops4, n4 = _rows(ROWS, list(zip(J_OUTPUTS, J)), guards, printer,
                             "the loop of flexjac_batch_flexion_jacobian on rows: poses "
                             "wrist[wrist_stride*i + 0..2], tip[tip_stride*i + 0..2], J_i "
                             "row-major in J[4*i + 0..3], status[i]; returns nonzero (the "
                             "outputs not to be used) when an input is Inf or NaN or a wrist "
                             "and its tip coincide")
    return Kernel(c_text="\n".join([k1, k2, k3, k4]), h_text="\n".join([p1, p2, p3, p4]),
                  operations={KERNEL: ops1, INFO_KERNEL: ops2, ONE: ops3, ROWS: ops4},
                  identity_error=err,
                  n_subexpressions={KERNEL: n1, INFO_KERNEL: n2, ONE: n3, ROWS: n4},
                  program_error=max(c1, c2))


def _banner(stamp: str, k: Kernel) -> str:
    o = k.operations[KERNEL]
    kinds = ", ".join(f"{v} {n}" for n, v in sorted(o.items()) if n != "total")
    return "\n".join([
        f"/* {stamp}",
        f" * Written by derive/simd.py (SymPy {sp.__version__}): the paper's pipeline, eqs. (8)-(14)",
        " * then J_i of eq. (5), as structure-of-arrays loops for -O3 -ffast-math -fopenmp",
        " * (with -mavx2 -mfma or -mavx512f ... per CPU variant), linked with -lmvec (glibc's",
        " * vector math).",
        f" * {KERNEL}: {o['total']} floating-point operations per configuration",
        f" *   ({kinds}), plus the status; {k.operations[INFO_KERNEL]['total']} with the estimate "
        f"({INFO_KERNEL}).",
        " *   Divisions shared (derive/simd.py, share_divisions): the rewritten program agrees with",
        f" *   the expressions to {k.program_error:.1e} (float64, relative).",
        " * Identities applied (checked in 40-digit arithmetic, max relative difference "
        f"{k.identity_error:.1e}):",
        *[f" *   {s}" for s in IDENTITIES],
        " * status: 0 flexion (J valid); 4 straight shaft, 5 port outside (0, L), 6 J not",
        " *   finite or |J_ij| >= 1e8: J of such a row is not to be used; a row within rounding",
        " *   of a threshold is flagged too, so a caller that re-evaluates flagged rows with the",
        " *   checked scalar path returns exactly that path's codes.",
        " */", ""])


def _typedefs(k: Kernel) -> str:
    """Function types of the loops (not of the one-configuration function), so that a
    dispatcher can declare per-CPU variants (the same source compiled with other -m flags and a
    symbol suffix)."""
    out = []
    for proto in k.h_text.split(";"):
        proto = proto.strip()
        if not proto:
            continue
        kind, name = proto.split("(")[0].split()
        if name != ONE:
            out.append(proto.replace(f"{kind} {name}(", f"typedef {kind} {name}_fn(", 1) + ";")
    return "\n".join(out)


def render(stamp: str, identities: bool = True,
           share: bool = True) -> tuple[str, str, Kernel]:
    """(C source, header, Kernel) as :func:`write` would write them."""
    k = build(identities, share)
    banner = _banner(stamp, k)
    # C99/C++17 warning-free with and without OpenMP: the pragma only where it is understood
    # (-fopenmp, or -fopenmp-simd with -DFLEXJAC_OPENMP_SIMD), FLEXJAC_RESTRICT for C++.
    h = template.render(
        "planar_batch.h.in", banner=banner, flexion=FLEXION, no_port_straight=NO_PORT_STRAIGHT,
        no_port_outside=NO_PORT_OUTSIDE, no_port_nonfinite=NO_PORT_NONFINITE,
        n_estimate=len(EST_OUTPUTS),
        prototypes=(k.h_text + "\n\n" + _typedefs(k)).replace("restrict", "FLEXJAC_RESTRICT"))
    c = template.render(
        "planar_batch.c.in", banner=banner, stem=STEM,
        kernels=k.c_text.replace("restrict", "FLEXJAC_RESTRICT").replace("#pragma omp simd",
                                                                         "FLEXJAC_SIMD_LOOP"))
    return c, h, k


def write(out: Path) -> tuple[dict[str, str], dict]:
    """Write c/flexjac_batch.{c,h} into ``out``: returns their texts by path and the manifest's
    "batch" entry."""
    c, h, k = render(STAMP)
    files = {f"c/{STEM}.c": c, f"c/{STEM}.h": h}
    entry = {
        "c_source": f"c/{STEM}.c", "c_header": f"c/{STEM}.h",
        "symbols": [KERNEL, INFO_KERNEL, ONE, ROWS],
        "inputs": [p for p, _ in INPUTS] + ["length", "bending_tol"],
        "outputs": list(J_OUTPUTS), "estimate_outputs": list(EST_OUTPUTS),
        "status": {"flexion": FLEXION, "no_port_straight": NO_PORT_STRAIGHT,
                   "no_port_outside": NO_PORT_OUTSIDE, "no_port_nonfinite": NO_PORT_NONFINITE},
        "margins": {"slope_difference": SD_MARGIN, "port_arc_length": A_MARGIN, "j_limit": J_LIMIT,
                    "rows_coincide_rel": ROWS_COINCIDE_REL},
        "operations": k.operations, "statements": k.n_subexpressions,
        "division_sharing_max_rel_difference": k.program_error,
        "identities": list(IDENTITIES), "identity_max_rel_difference": k.identity_error,
        "flags": "-O3 -ffast-math -fopenmp (+ -mavx2 -mfma or -mavx512f..., dispatched at run "
                 "time); link -lmvec -lm",
    }
    return files, entry
