"""The pinned wrench inversion (derive/wrench/fast.py's program) as plain C: a loop over N rows
that gcc vectorizes, and the same program for one row.

Build time only.  :func:`files` returns ``c/flexjac_wrench_batch.{c,h}`` for generated/wrench::

    int flexjac_wrench_pinned_one(const double *wrist, const double *wrench, const double *port,
        double length, double ei, double moment_limit, double *out);   (out: KERNEL_OUT; status)
    void flexjac_wrench_pinned_batch(long n, const double *wrist, const double *wrench,
        const double *port, long port_rows, double length, double ei, double moment_limit,
        double *J, double *a, ..., int *status);     (an output of k columns as (k, N) planes)

``port_rows`` 0: one port for every row (the calibrated port), else (N, 2).  The statements are
derive/wrench/fast.py's, each cse'd and printed with derive/planar/simd.py's C printer (small powers
as products, a cos(u) next to sin(u) as sin(u + pi/2) so that gcc does not fuse them into
sincos, which glibc's vector math lacks).  The status of a row, in the runtime's order of
flags (flexjac.wrench): :data:`STATUS`.  The C is meant for -O3 -ffast-math -fopenmp with
libmvec (setup.py compiles one copy per CPU level); its finiteness test is on the exponent bits,
which -ffast-math cannot fold away.  The caller validates the inputs (finite) first.
"""

from __future__ import annotations

import sympy as sp

from ..codegen import template
from ..planar import decisions, simd
from . import fast as wrench_fast
from . import wrench

STEM = "flexjac_wrench_batch"
ONE = "flexjac_wrench_pinned_one"
BATCH = "flexjac_wrench_pinned_batch"
#: Status of a row: 0 valid, else the key of derive/wrench/wrench.py's REASONS.
STATUS = {"valid": 0, "outside": 1, "nonfinite": 2, "no_convergence": 3, "moment": 4}
#: The outputs of the one-row function, in order (PINNED_OUT without the residuals, with F_t/EI).
KERNEL_OUT = wrench.PINNED_OUT[:16] + ["tip_force_over_ei"]
#: The batch's output arrays: (name, width, columns of KERNEL_OUT); the last is the wrist moment.
GROUPS = (("J", 4, KERNEL_OUT[:4]), ("port_arc_length", 1, ["port_arc_length"]),
          ("port_force_over_ei", 1, ["port_force_over_ei"]), ("port_force", 1, ["port_force"]),
          ("port_deflection", 1, ["port_deflection"]), ("chord_angle", 1, ["chord_angle"]),
          ("tip_pose", 3, ["tip_x", "tip_y", "tip_angle"]),
          ("tip_force", 2, ["tip_force_x", "tip_force_y"]), ("tip_force_axial", 1, ["tip_force_axial"]),
          ("tip_force_over_ei", 1, ["tip_force_over_ei"]),
          ("wrist_angle_residual", 1, ["wrist_angle_residual"]), ("clamp_moment", 1, None))


class _Printer(simd._Printer):
    """derive/planar/simd.py's printer with integer powers up to 8 as products (no pow calls)."""

    def _print_Pow(self, expr):
        base, ex = expr.as_base_exp()
        if ex.is_Integer and 4 < abs(ex) <= 8:
            prod = "*".join([self.parenthesize(base, 100)] * abs(int(ex)))
            return f"({prod})" if ex > 0 else f"(1.0/({prod}))"
        return super()._print_Pow(expr)

    def _print_Pi(self, expr):
        return repr(float(sp.pi))  # M_PI is not C99


def _statements():
    """(C lines of the program for one row, names of the outputs' C variables)."""
    st, outputs, checks = wrench_fast.program()
    a = st[[s.name for s, _ in st].index(f"a_{wrench_fast.NEWTON_STEPS}")][0]
    c = st[[s.name for s, _ in st].index("c")][0]
    named = dict(zip(wrench.PINNED_OUT, outputs))
    named["tip_force_over_ei"] = c * a / wrench_fast.L  # moment balance: F_t L = F_p a
    for name in KERNEL_OUT:
        st.append((sp.Symbol(f"o_{name}"), named[name]))
    for name, (num, scale) in checks.items():  # compared as |num| <= tol scale (no division)
        st += [(sp.Symbol(f"o_{name}"), num), (sp.Symbol(f"o_{name}_scale"), scale)]
    return print_program(st)


def print_program(st) -> list[str]:
    """C lines (``const double`` statements) of an ordered program [(Symbol, Expr)], cse'd."""
    exprs = simd._unfuse_sincos([e for _, e in st])
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("w"), order="none")
    # a shared subexpression is printed just before the first statement that needs it
    # (directly or through another one): sympy.cse lists them all up front, but they may
    # use the statements' own symbols
    first = {}
    for i, e in enumerate(reduced):
        for sym in e.free_symbols:
            first.setdefault(sym, i)
    for sym, e in reversed(repl):
        for inner in e.free_symbols:
            first[inner] = min(first.get(inner, len(reduced)), first.get(sym, len(reduced)))
    printer = _Printer()
    lines = []
    order = sorted(range(len(repl)), key=lambda k: (first.get(repl[k][0], len(reduced)), k))
    pending = [k for k in order]
    for i, ((sym, _), e) in enumerate(zip(st, reduced)):
        while pending and first.get(repl[pending[0]][0], len(reduced)) <= i:
            w, we = repl[pending.pop(0)]
            lines.append(f"const double {w} = {printer.doprint(we)};")
        lines.append(f"const double {sym} = {printer.doprint(e)};")
    return lines


def _status() -> list[str]:
    """derive/wrench/wrench.py's flags in the runtime's order (flexjac.wrench._rows)."""
    finite = " & ".join(f"flexjac_is_finite(o_{o})" for o in KERNEL_OUT + ["residual_eq18",
                                                                            "residual_force"])
    tol = repr(wrench.NEWTON_TOL)
    conv = " & ".join(f"(fabs(o_{r}) <= {tol}*o_{r}_scale)" for r in ("residual_eq18", "residual_force"))
    return [
        f"const double at_wrist = {decisions.HINT_AT_WRIST_REL!r}*L;",
        f"const int finite = {finite};",
        f"const int st = !((d > at_wrist) & (d < L)) ? {STATUS['outside']}"
        f" : !finite ? {STATUS['nonfinite']}"
        f" : !({conv}) ? "
        f"{STATUS['no_convergence']}"
        f" : !((o_port_arc_length > 0.0) & (o_port_arc_length < L)) ? {STATUS['outside']}"
        f" : !(fabs(mz_w) <= moment_limit) ? {STATUS['moment']} : {STATUS['valid']};"]


def _loads(wrist: str, wrench_: str, port: str) -> list[str]:
    names = [s.name for s in wrench_fast.ROW_INPUTS]
    src = [f"{wrist}[0]", f"{wrist}[1]", f"{wrist}[2]", f"{wrench_}[0]", f"{wrench_}[1]",
           f"{wrench_}[2]", f"{port}[0]", f"{port}[1]"]
    return [f"const double {n} = {v};" for n, v in zip(names, src)]


def render(stamp: str) -> tuple[str, str]:
    """(C source, header)."""
    body = _statements()
    status = _status()
    one_proto = (f"int {ONE}(const double *restrict wrist, const double *restrict wrench,\n"
                 "    const double *restrict port, double length, double ei, double moment_limit,"
                 " double *restrict out)")
    outs = ", ".join(f"double *restrict {g}" for g, *_ in GROUPS)
    batch_proto = (f"void {BATCH}(long n, const double *restrict wrist, const double *restrict wrench,"
                   "\n    const double *restrict port, long port_rows, double length, double ei,"
                   f" double moment_limit,\n    {outs}, int *restrict status)")
    one = [f"/* The pinned inversion of one row: out[{len(KERNEL_OUT)}] = {', '.join(KERNEL_OUT)}; "
           "returns the status. */", one_proto + " {", "    const double L = length;"]
    one += ["    " + ln for ln in _loads("wrist", "wrench", "port") + body + status]
    one += [f"    out[{k}] = o_{o};" for k, o in enumerate(KERNEL_OUT)] + ["    return st;", "}", ""]

    def loop(port_index: str) -> list[str]:
        out = ["    FLEXJAC_SIMD_LOOP", "    for (long i = 0; i < n; ++i) {",
               "        const double *wi = wrist + 3*i, *fi = wrench + 3*i;",
               f"        const double *pi_ = port + {port_index};"]
        out += ["        " + ln for ln in _loads("wi", "fi", "pi_") + body + status]
        for g, width, cols in GROUPS:
            if cols is None:
                out.append(f"        {g}[i] = mz_w;")
            elif width == 1:
                out.append(f"        {g}[i] = o_{cols[0]};")
            else:
                out += [f"        {g}[{k}*n + i] = o_{col};" for k, col in enumerate(cols)]
        return out + ["        status[i] = st;", "    }"]
    batch = ["/* The same over n rows: (n, 3) wrist poses and wrenches, the port (2,) "
             "(port_rows 0) or (n, 2); outputs of k columns as (k, n) planes (column j of row i "
             "at j*n + i: unit-stride stores, which the vector loop needs). */",
             batch_proto + " {", "    const double L = length;", "    if (port_rows == 0) {"]
    batch += ["    " + ln for ln in loop("0")] + ["    } else {"]
    batch += ["    " + ln for ln in loop("2*i")] + ["    }", "}", ""]
    banner = "\n".join([
        f"/* {stamp}",
        f" * Written by derive/wrench_simd.py (SymPy {sp.__version__}): the pinned wrench inversion",
        f" * of derive/wrench_fast.py ({wrench_fast.NEWTON_STEPS} Newton steps on eq. (18) from the "
        "straight shaft, F_p/EI",
        " * in closed form), for -O3 -ffast-math -fopenmp (+ -march per CPU level), -lmvec.",
        " * status: " + ", ".join(f"{v} {k}" for k, v in STATUS.items()),
        " *   (the keys of the manifest's model_meta.reasons).", " */", ""])
    typedefs = (one_proto.replace(f"int {ONE}(", f"typedef int {ONE}_fn(", 1) + ";\n"
                + batch_proto.replace(f"void {BATCH}(", f"typedef void {BATCH}_fn(", 1) + ";\n")
    h = template.render(
        "wrench_batch.h.in", banner=banner, n_out=len(KERNEL_OUT),
        status_defines="\n".join(f"#define FLEXJAC_WRENCH_STATUS_{k.upper()} {v}" for k, v in STATUS.items()),
        prototypes=(one_proto + ";\n" + batch_proto + ";\n\n" + typedefs).replace(
            "restrict", "FLEXJAC_RESTRICT"))
    c = template.render("wrench_batch.c.in", banner=banner, stem=STEM,
                        kernels="\n".join(one + batch).replace("restrict", "FLEXJAC_RESTRICT"))
    return c, h


def files(stamp: str) -> dict[str, str]:
    """The texts of generated/wrench/c/flexjac_wrench_batch.{c,h} by path."""
    c, h = render(stamp)
    return {f"c/{STEM}.c": c, f"c/{STEM}.h": h}


def manifest_entry() -> dict:
    return {"c_source": f"c/{STEM}.c", "c_header": f"c/{STEM}.h", "symbols": [ONE, BATCH],
            "status": STATUS, "outputs": KERNEL_OUT,
            "groups": [[g, w] for g, w, _ in GROUPS],
            "newton_steps": wrench_fast.NEWTON_STEPS, "domain": wrench_fast.DOMAIN,
            "flags": "-O3 -ffast-math -fopenmp (+ -march=x86-64-v3 / -v4 per CPU level); -lmvec -lm"}
