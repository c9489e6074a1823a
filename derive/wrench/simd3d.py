"""The 3-D pinned wrench inversion (derive/wrench/threed.py's program) as plain C: one row, and
a loop over N rows that gcc vectorizes, as derive/wrench/simd.py prints the planar one.

Build time only.  :func:`files` returns ``c/flexjac_wrench3d_batch.{c,h}`` for generated/wrench::

    int flexjac_wrench3d_pinned_one(const double *wrist, const double *wrench, const double *port,
        double length, double ei, double sensor, double moment_limit, double *out);
    void flexjac_wrench3d_pinned_batch(long n, const double *wrist, long wrist_stride,
        const double *wrench, long wrench_stride, const double *port, long port_stride,
        double length, double ei, double sensor, double moment_limit, double *out, int *status);

wrist (7,) / rows of 7 = (x, y, z, qx, qy, qz, qw), wrench (6,) / rows of 6 = (f, m), port (3,)
/ rows of 3; a batch's row i starts at ``i * stride`` doubles (port_stride 0: one port for every
row).  Strides are arguments, not the constants 7 and 6: gcc 12 vectorizes a loop over rows of a
run-time stride (element-wise loads) but not over interleaved groups of 6 or 7.  ``sensor`` 1
for a wrench in the wrist sensor's frame, 0 in the world's.  ``out`` holds
:data:`derive.wrench.threed.KERNEL_OUT` (the one-row function) or the same as (K, N) planes
(column k of row i at k N + i: unit-stride stores).  The status of a row is
derive/wrench/simd.py's :data:`~derive.wrench.simd.STATUS` (the same reasons), flagged in the
same order.  The caller validates the inputs (finite, unit quaternions) first.
"""

from __future__ import annotations

import sympy as sp

from ..codegen import template
from ..planar import decisions
from . import simd as wrench_simd
from . import threed, wrench

STEM = "flexjac_wrench3d_batch"
ONE = "flexjac_wrench3d_pinned_one"
BATCH = "flexjac_wrench3d_pinned_batch"
STATUS = wrench_simd.STATUS
KERNEL_OUT = threed.KERNEL_OUT


def _statements() -> list[str]:
    st, outputs, checks = threed.program()
    for name, expr in zip(KERNEL_OUT, outputs):
        st.append((sp.Symbol(f"o_{name}"), expr))
    for name, (num, scale) in checks.items():  # compared as |num| <= tol scale (no division)
        st.append((sp.Symbol(f"o_{name}"), num))
        if scale is not None:
            st.append((sp.Symbol(f"o_{name}_scale"), scale))
    return wrench_simd.print_program(st)


def _status() -> list[str]:
    """The flags in derive/wrench/simd.py's order: outside, nonfinite, no_convergence, outside
    (a not in (0, L)), moment."""
    finite = " & ".join(f"flexjac_is_finite(o_{o})" for o in KERNEL_OUT + ["residual_eq18",
                                                                            "residual_force"])
    tol = repr(wrench.NEWTON_TOL)
    conv = " & ".join(f"(fabs(o_{r}) <= {tol}*o_{r}_scale)" for r in ("residual_eq18", "residual_force"))
    return [
        f"const double at_wrist = {decisions.HINT_AT_WRIST_REL!r}*L;",
        f"const int finite = {finite};",
        f"const int st = !((d > at_wrist) & (d < L)) ? {STATUS['outside']}"
        f" : !finite ? {STATUS['nonfinite']}"
        f" : !({conv}) ? {STATUS['no_convergence']}"
        f" : !((o_port_arc_length > 0.0) & (o_port_arc_length < L)) ? {STATUS['outside']}"
        f" : !(o_moment <= moment_limit) ? {STATUS['moment']} : {STATUS['valid']};"]


def _loads(wrist: str, wrench_: str, port: str) -> list[str]:
    src = ([f"{wrist}[{k}]" for k in range(7)] + [f"{wrench_}[{k}]" for k in range(6)]
           + [f"{port}[{k}]" for k in range(3)])
    return [f"const double {s.name} = {v};" for s, v in zip(threed.ROW_INPUTS, src)]


def render(stamp: str) -> tuple[str, str]:
    """(C source, header)."""
    body = _statements()
    status = _status()
    one_proto = (f"int {ONE}(const double *restrict wrist, const double *restrict wrench,\n"
                 "    const double *restrict port, double length, double ei, double sensor,"
                 " double moment_limit, double *restrict out)")
    batch_proto = (f"void {BATCH}(long n, const double *restrict wrist, long wrist_stride,"
                   "\n    const double *restrict wrench, long wrench_stride, const double *restrict port,"
                   " long port_stride,\n    double length, double ei, double sensor, double moment_limit,"
                   " double *restrict out, int *restrict status)")
    k_out = len(KERNEL_OUT)
    one = [f"/* The 3-D pinned inversion of one row: out[{k_out}] = {', '.join(KERNEL_OUT)}; "
           "returns the status. */", one_proto + " {", "    const double L = length;"]
    one += ["    " + ln for ln in _loads("wrist", "wrench", "port") + body + status]
    one += [f"    out[{k}] = o_{o};" for k, o in enumerate(KERNEL_OUT)] + ["    return st;", "}", ""]

    batch = [f"/* The same over n rows (row i of an input at i*stride; port_stride 0: one port); "
             f"out as {k_out} planes of n (column k of row i at k*n + i). */",
             batch_proto + " {", "    const double L = length;", "    FLEXJAC_SIMD_LOOP",
             "    for (long i = 0; i < n; ++i) {",
             "        const double *wi = wrist + wrist_stride*i, *fi = wrench + wrench_stride*i;",
             "        const double *pi_ = port + port_stride*i;"]
    batch += ["        " + ln for ln in _loads("wi", "fi", "pi_") + body + status]
    batch += [f"        out[{k}*n + i] = o_{o};" for k, o in enumerate(KERNEL_OUT)]
    batch += ["        status[i] = st;", "    }", "}", ""]
    banner = "\n".join([
        f"/* {stamp}",
        f" * Written by derive/wrench/simd3d.py (SymPy {sp.__version__}): the 3-D pinned wrench",
        f" * inversion of derive/wrench/threed.py ({threed.NEWTON_STEPS} Newton steps on eq. (18) in the "
        "bending plane span(p_p - p_w, f)),",
        " * for -O3 -ffast-math -fopenmp (+ -march per CPU level), -lmvec.",
        " * status: " + ", ".join(f"{v} {k}" for k, v in STATUS.items()),
        " *   (the keys of the manifest's model_meta.reasons).", " */", ""])
    typedefs = (one_proto.replace(f"int {ONE}(", f"typedef int {ONE}_fn(", 1) + ";\n"
                + batch_proto.replace(f"void {BATCH}(", f"typedef void {BATCH}_fn(", 1) + ";\n")
    h = template.render(
        "wrench3d_batch.h.in", banner=banner, n_out=k_out,
        prototypes=(one_proto + ";\n" + batch_proto + ";\n\n" + typedefs).replace(
            "restrict", "FLEXJAC_RESTRICT"))
    c = template.render("wrench_batch.c.in", banner=banner, stem=STEM,
                        kernels="\n".join(one + batch).replace("restrict", "FLEXJAC_RESTRICT"))
    return c, h


def files(stamp: str) -> dict[str, str]:
    """The texts of generated/wrench/c/flexjac_wrench3d_batch.{c,h} by path."""
    c, h = render(stamp)
    return {f"c/{STEM}.c": c, f"c/{STEM}.h": h}


def manifest_entry() -> dict:
    return {"c_source": f"c/{STEM}.c", "c_header": f"c/{STEM}.h", "symbols": [ONE, BATCH],
            "status": STATUS, "outputs": KERNEL_OUT, "newton_steps": threed.NEWTON_STEPS,
            "flags": "-O3 -ffast-math -fopenmp (+ -march=x86-64-v3 / -v4 per CPU level); -lmvec -lm"}
