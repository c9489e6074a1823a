"""The paper's pipeline as a structure-of-arrays C loop that gcc vectorizes.

Build time only, like the rest of ``derive/``.  :func:`write` (called at the
end of :func:`derive.codegen.generate`) writes ``generated/c/flexjac_batch.c``
and ``.h`` and registers them in the manifest under ``"files"`` and
``"batch"``.  The file holds two loops over ``n`` configurations::

    void flexjac_batch_flexion_jacobian(long n,
        const double *restrict xw, *yw, *thw, *xt, *yt, *tht,   (one array per coordinate)
        double length, double bending_tol,
        double *restrict j11, *j12, *j21, *j22, int *restrict status);
    void flexjac_batch_flexion_jacobian_info(... the same ..., int *restrict status,
        double *restrict port_arc_length, ... 7 estimate outputs, as derive.functions.ESTIMATE_OUT);

How the expressions are made; every step is checked before a file is written:

1. The same SymPy expressions as the scalar C (``derive.functions._pipeline_exprs``):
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
5. A branch-free status per element, the path codes of ``flexjac._results``:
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

import hashlib
import json
import math
import random
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.c import C99CodePrinter

from derive import beam, functions, inversion

STEM = "flexjac_batch"
KERNEL = "flexjac_batch_flexion_jacobian"
INFO_KERNEL = "flexjac_batch_flexion_jacobian_info"

#: Input arrays, in argument order, and the SymPy symbol each one carries.
INPUTS = (("xw", inversion.x_w), ("yw", inversion.y_w), ("thw", inversion.theta_w),
          ("xt", inversion.x_t), ("yt", inversion.y_t), ("tht", inversion.theta_t))
J_OUTPUTS = ("j11", "j12", "j21", "j22")
EST_OUTPUTS = tuple(functions.ESTIMATE_OUT)

#: Path codes (src/flexjac/_results.py; tests hold them equal).
FLEXION, NO_PORT_STRAIGHT, NO_PORT_OUTSIDE, NO_PORT_NONFINITE = 0, 4, 5, 6

#: Code 0 needs |slope difference| > bending_tol + SD_MARGIN (1 + s0^2 + sL^2).
SD_MARGIN = 1e-12
#: ... and A_MARGIN (L + |a|)(1 + s0^2 + sL^2) / |slope difference| < a < L - the same.
A_MARGIN = 1e-12
#: ... and every |J_ij| < J_LIMIT (larger entries are re-evaluated by the checked path).
J_LIMIT = 1e8

IDENTITIES = (
    "tan(theta - atan2(Y, X)) = (X tan(theta) - Y) / (X + Y tan(theta))",
    "sin/cos(sum of atan, atan2 terms) expanded by the addition theorems "
    "(sin(atan2(Y, X)) = Y/sqrt(X^2 + Y^2), cos(atan(u)) = 1/sqrt(1 + u^2), ...)",
)
IDENTITY_TOL = 1e-25


class sin_shifted(sp.Function):  # noqa: N801  (printed as a C call)
    """sin(u + pi/2), kept unevaluated so that SymPy does not turn it back into cos(u)."""


def _tan_rule(expr: sp.Expr) -> sp.Expr:
    """tan(theta - atan2(Y, X)) -> (X tan(theta) - Y) / (X + Y tan(theta)), else unchanged."""
    arg = expr.args[0]
    hits = [t for t in sp.Add.make_args(arg)
            if t.is_Mul and len(t.args) == 2 and t.args[0] == -1 and isinstance(t.args[1], sp.atan2)]
    if len(hits) != 1:
        return expr
    Y, X = hits[0].args[1].args
    t = sp.tan(arg + hits[0].args[1])
    return (X * t - Y) / (X + Y * t)


def _is_angle_sum(arg: sp.Expr) -> bool:
    """arg is a sum of +-atan / +-atan2 terms (at least one), nothing else."""
    terms = sp.Add.make_args(arg)
    def angle(t):
        t = -t if t.could_extract_minus_sign() else t
        return isinstance(t, (sp.atan, sp.atan2))
    return all(angle(t) for t in terms)


def apply_identities(expr: sp.Expr) -> sp.Expr:
    """The rewrites of :data:`IDENTITIES` (exact wherever both sides are defined)."""
    expr = expr.replace(lambda e: isinstance(e, sp.tan), _tan_rule)
    return expr.replace(lambda e: isinstance(e, (sp.sin, sp.cos)) and _is_angle_sum(e.args[0]),
                        lambda e: sp.expand_trig(e))


def _bent_points(n: int, seed: int = 11) -> list[dict]:
    """Endpoint poses of random bent shafts (eqs. 1-2 in model space, rotated and shifted)."""
    rng = random.Random(seed)
    a, c, L = beam.a, beam.c, beam.L
    s0f = sp.lambdify((a, c, L), beam.wrist_slope(a, c, L))
    sLf = sp.lambdify((a, c, L), beam.tip_slope(a, c, L))
    pts = []
    for _ in range(n):
        Lv = rng.uniform(0.2, 0.6)
        av = rng.uniform(0.15, 0.85) * Lv
        cv = rng.choice([-1, 1]) * rng.uniform(0.5, 10.0)
        phi = rng.uniform(-3.1, 3.1)
        xw, yw = rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)
        s0, sL = s0f(av, cv, Lv), sLf(av, cv, Lv)
        pts.append({inversion.x_w: xw, inversion.y_w: yw, inversion.theta_w: phi + math.atan(s0),
                    inversion.x_t: xw + Lv * math.cos(phi), inversion.y_t: yw + Lv * math.sin(phi),
                    inversion.theta_t: phi + math.atan(sL), L: Lv})
    return pts


def check_identities(original: list[sp.Expr], rewritten: list[sp.Expr], n: int = 24) -> float:
    """Largest |rewritten - original| / max(|original|, 1) at n bent points, 40 digits."""
    import mpmath

    syms = [s for _, s in INPUTS] + [beam.L]
    f0 = sp.lambdify(syms, original, modules="mpmath", cse=True)
    f1 = sp.lambdify(syms, rewritten, modules="mpmath", cse=True)
    worst = 0.0
    with mpmath.workdps(40):
        for pt in _bent_points(n):
            args = [mpmath.mpf(pt[s]) for s in syms]
            for u, v in zip(f0(*args), f1(*args)):
                worst = max(worst, float(abs(u - v) / max(abs(u), 1)))
    if not worst <= IDENTITY_TOL:
        raise AssertionError(f"rewritten pipeline differs from the derivation by {worst:.3g}")
    return worst


@dataclass
class Kernel:
    """What :func:`build` found: expressions, C text, operation counts."""

    c_text: str
    h_text: str
    operations: dict
    identity_error: float
    n_subexpressions: dict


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


def _count(exprs: list[sp.Expr]) -> dict:
    """Operation counts by kind (SymPy's count_ops of the cse'd code), and the total."""
    visual = sp.count_ops(exprs, visual=True)
    counts = {}
    for term in sp.Add.make_args(visual):
        coeff, sym = term.as_coeff_Mul()
        if sym.is_Symbol:
            counts[sym.name.lower()] = counts.get(sym.name.lower(), 0) + int(coeff)
    counts["total"] = sum(counts.values())
    return counts


def _loop(name: str, outputs: list[tuple[str, sp.Expr]], guards: dict[str, sp.Expr],
          printer: _Printer, doc: str) -> tuple[str, str, dict, int]:
    """One `#pragma omp simd` loop over the inputs: outputs, then the status of the guards."""
    exprs = [e for _, e in outputs] + list(guards.values())
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="none")
    body_exprs = _unfuse_sincos([r for _, r in repl] + list(reduced))
    repl = [(s, e) for (s, _), e in zip(repl, body_exprs[:len(repl)])]
    reduced = body_exprs[len(repl):]
    ops = _count([e for _, e in repl] + reduced[:len(outputs)])
    out_params = ", ".join(f"double *restrict {o}" for o, _ in outputs)
    in_params = ", ".join(f"const double *restrict {p}" for p, _ in INPUTS)
    proto = (f"void {name}(long n, {in_params},\n    double length, double bending_tol, "
             f"{out_params}, int *restrict status)")
    lines = [f"/* {doc} */", proto + " {", "    const double L = length;",
             "#pragma omp simd", "    for (long i = 0; i < n; ++i) {"]
    lines += [f"        const double {s.name} = {p}[i];" for p, s in INPUTS]
    lines += [f"        const double {s} = {printer.doprint(e)};" for s, e in repl]
    red = dict(zip([o for o, _ in outputs] + list(guards), reduced))
    for o, _ in outputs:
        lines.append(f"        const double v_{o} = {printer.doprint(red[o])};")
        lines.append(f"        {o}[i] = v_{o};")
    g = {k: printer.doprint(red[k]) for k in guards}
    jv = [f"v_{o}" for o in J_OUTPUTS]
    j_ok = " & ".join(f"fj_finite({v}) & (fabs({v}) < {J_LIMIT!r})" for v in jv)
    lines += [
        f"        const double sd = {g['sd']}, a = {g['a']}, s0 = {g['s0']}, sL = {g['sL']};",
        "        const double grow = 1.0 + s0*s0 + sL*sL;",
        f"        const double m_sd = {SD_MARGIN!r}*grow, m_a = {A_MARGIN!r}*(L + fabs(a))*grow;",
        "        int st = FLEXJAC_BATCH_FLEXION;",
        f"        st = ({j_ok}) ? st : FLEXJAC_BATCH_NO_PORT_NONFINITE;",
        "        st = (fj_finite(a) & fj_finite(m_a) & (a*fabs(sd) > m_a) & ((L - a)*fabs(sd) > m_a))"
        " ? st : FLEXJAC_BATCH_NO_PORT_OUTSIDE;",
        "        st = (fj_finite(sd) & fj_finite(m_sd) & (fabs(sd) > bending_tol + m_sd)) ? st"
        " : FLEXJAC_BATCH_NO_PORT_STRAIGHT;",
        "        status[i] = st;",
        "    }", "}", ""]
    return "\n".join(lines), proto + ";", ops, len(repl)


def build(identities: bool = True) -> Kernel:
    """Derive, rewrite, check and print both loops (``identities=False``: step 2 skipped)."""
    exprs = functions._pipeline_exprs()
    inv = inversion.invert()
    slopes = [inv.wrist_slope, inv.tip_slope]
    if identities:
        new = [apply_identities(e) for e in exprs + slopes]
        err = check_identities(exprs + slopes, new)
        exprs, slopes = new[:-2], new[-2:]
    else:
        err = 0.0
    J, est = exprs[:4], exprs[4:]
    guards = {"sd": est[6], "a": est[0], "s0": slopes[0], "sL": slopes[1]}
    printer = _Printer()
    k1, p1, ops1, n1 = _loop(KERNEL, list(zip(J_OUTPUTS, J)), guards, printer,
                             "J_i row-major and a status code per configuration")
    k2, p2, ops2, n2 = _loop(INFO_KERNEL, list(zip(J_OUTPUTS + EST_OUTPUTS, J + est)), guards,
                             printer, "the same, and the estimate (eqs. 8-14) per configuration")
    return Kernel(c_text="\n".join([k1, k2]), h_text="\n".join([p1, p2]),
                  operations={KERNEL: ops1, INFO_KERNEL: ops2}, identity_error=err,
                  n_subexpressions={KERNEL: n1, INFO_KERNEL: n2})


def _banner(stamp: str, src_hash: str, k: Kernel) -> str:
    o = k.operations[KERNEL]
    kinds = ", ".join(f"{v} {n}" for n, v in sorted(o.items()) if n != "total")
    return "\n".join([
        f"/* {stamp}",
        f" * Source hash (sha256 of the derive/ sources): {src_hash}",
        f" * Written by derive/simd.py (SymPy {sp.__version__}): the paper's pipeline, eqs. (8)-(14)",
        " * then J_i of eq. (5), as structure-of-arrays loops for -O3 -ffast-math -fopenmp",
        " * -march=native, linked with -lmvec (glibc's vector math).",
        f" * {KERNEL}: {o['total']} operations per configuration ({kinds}),",
        f" *   plus the status; {k.operations[INFO_KERNEL]['total']} with the estimate "
        f"({INFO_KERNEL}).",
        " * Identities applied (checked in 40-digit arithmetic, max relative difference "
        f"{k.identity_error:.1e}):",
        *[f" *   {s}" for s in IDENTITIES],
        " * status: 0 flexion (J valid); 4 straight shaft, 5 port outside (0, L), 6 J not",
        " *   finite or |J_ij| >= 1e8: J of such a row is not to be used; a row within rounding",
        " *   of a threshold is flagged too, so a caller that re-evaluates flagged rows with the",
        " *   checked scalar path returns exactly that path's codes.",
        " */", ""])


def render(src_hash: str, stamp: str, identities: bool = True) -> tuple[str, str, Kernel]:
    """(C source, header, Kernel) as :func:`write` would write them."""
    k = build(identities)
    banner = _banner(stamp, src_hash, k)
    guard = "FLEXJAC_BATCH_H_INCLUDED"
    h = (banner + f"#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
         f"#define FLEXJAC_BATCH_FLEXION {FLEXION}\n"
         f"#define FLEXJAC_BATCH_NO_PORT_STRAIGHT {NO_PORT_STRAIGHT}\n"
         f"#define FLEXJAC_BATCH_NO_PORT_OUTSIDE {NO_PORT_OUTSIDE}\n"
         f"#define FLEXJAC_BATCH_NO_PORT_NONFINITE {NO_PORT_NONFINITE}\n"
         f"#define FLEXJAC_BATCH_N_ESTIMATE {len(EST_OUTPUTS)}\n\n"
         + k.h_text.replace("restrict", "FLEXJAC_RESTRICT") + "\n\n"
         "#ifdef __cplusplus\n} /* extern \"C\" */\n#endif\n#endif\n")
    h = h.replace(f"#define {guard}\n", f"#define {guard}\n\n#if defined(__cplusplus)\n"
                  "#define FLEXJAC_RESTRICT __restrict\n#else\n#define FLEXJAC_RESTRICT restrict\n"
                  "#endif\n", 1)
    c = (banner + "#include <math.h>\n#include <stdint.h>\n#include <string.h>\n\n"
         f"#include \"{STEM}.h\"\n\n"
         "#if !defined(__FAST_MATH__) || !defined(_OPENMP)\n"
         "/* Still correct, but glibc declares its vector math only with both defined. */\n"
         "#endif\n\n"
         "/* x is neither Inf nor NaN: an integer test of the exponent, which -ffast-math\n"
         " * (that assumes finite values) cannot fold away as it may fold isfinite(). */\n"
         "static inline int fj_finite(double x) {\n"
         "    uint64_t u;\n    memcpy(&u, &x, sizeof u);\n"
         "    return (u & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;\n}\n\n"
         + k.c_text)
    return c, h, k


def write(out: Path, manifest: dict) -> dict:
    """Write c/flexjac_batch.{c,h} into ``out`` and register them in its manifest.json."""
    if manifest.get("model", "paper") != "paper":
        return manifest  # the batch loop is of the paper's pipeline only
    c, h, k = render(manifest["source_hash"], manifest["stamp"])
    cdir = Path(out) / "c"
    cdir.mkdir(parents=True, exist_ok=True)
    (cdir / f"{STEM}.c").write_text(c)
    (cdir / f"{STEM}.h").write_text(h)
    for ext in ("c", "h"):
        rel = f"c/{STEM}.{ext}"
        manifest["files"][rel] = hashlib.sha256((Path(out) / rel).read_bytes()).hexdigest()
    manifest["files"] = dict(sorted(manifest["files"].items()))
    manifest["batch"] = {
        "c_source": f"c/{STEM}.c", "c_header": f"c/{STEM}.h",
        "symbols": [KERNEL, INFO_KERNEL],
        "inputs": [p for p, _ in INPUTS] + ["length", "bending_tol"],
        "outputs": list(J_OUTPUTS), "estimate_outputs": list(EST_OUTPUTS),
        "status": {"flexion": FLEXION, "no_port_straight": NO_PORT_STRAIGHT,
                   "no_port_outside": NO_PORT_OUTSIDE, "no_port_nonfinite": NO_PORT_NONFINITE},
        "margins": {"slope_difference": SD_MARGIN, "port_arc_length": A_MARGIN, "j_limit": J_LIMIT},
        "operations": k.operations, "subexpressions": k.n_subexpressions,
        "identities": list(IDENTITIES), "identity_max_rel_difference": k.identity_error,
        "flags": "-O3 -ffast-math -fopenmp -march=native; link -lmvec -lm",
    }
    (Path(out) / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    return manifest
