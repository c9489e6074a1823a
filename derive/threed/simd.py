"""The 3-D pipeline as a C loop that gcc vectorizes (libmvec), like derive/planar/simd.py's planar one.

Build time only.  :func:`write` returns ``c/flexjac_threed_batch.{c,h}``::

    void flexjac_threed_batch(long n, const double *restrict wrist, const double *restrict tip,
                              double length, const double *restrict sign_hint, double bending_tol,
                              double *restrict out, int *restrict codes);
    void flexjac_threed_batch_j(...the same...);     (the J block only)

Structure of arrays (gcc vectorizes none of it with rows of 7 inputs and 67 outputs):
wrist[k n + i] is coordinate k of row i, out[k n + i] output k (the pipeline's layout,
derive/threed/functions.py); codes: 0 where the row is certainly the flexion path, else
FLEXJAC_THREED_BATCH_RECHECK: the caller re-evaluates those rows with the checked scalar entry
point (flexjac_threed_flexion_jacobian), which decides their path code, refusal or lever.

How the program is made: the SymPy stages of the pipeline (derive/threed/inversion.py's
stages, then jacobian3d.compact), each with common-subexpression elimination, printed as
straight-line C99 (small integer powers as products); a ``cos(u)`` whose ``sin(u)`` is also
computed is printed as ``sin(u + pi/2)`` (gcc would fuse the pair into sincos, which has no
vector variant and keeps the loop scalar).  The rows flagged for the recheck: any threshold
within a relative margin (:data:`MARGIN`) of deciding otherwise, a quaternion norm beyond
half the tolerance, a non-finite value, sum |J_ij| >= :data:`J_LIMIT`.  Meant for
``-O3 -ffast-math -fopenmp -lmvec``; finiteness is tested on the exponent bits.
"""

from __future__ import annotations

import math

import sympy as sp

from ..codegen.template import render
from ..planar import beam
from ..planar.simd import _Printer, _unfuse_sincos  # the planar loop's printer and sincos rule
from . import decisions as D
from . import inversion as inversion3d
from . import jacobian as jacobian3d
from . import plane as plane3d
from . import plane_power
from . import rewrite as rewrite3d
from . import staged as staged3d
from .functions import ESTIMATE_OUT, PIPELINE_OUT

STEM = "flexjac_threed_batch"
KERNEL = "flexjac_threed_batch"
KERNEL_J = "flexjac_threed_batch_j"
RECHECK = 100
MARGIN = 1e-9
J_LIMIT = 1e8
L = beam.L


def _stage(pr: _Printer, targets: list[str], exprs: list, tag: str) -> list[str]:
    exprs = _unfuse_sincos(list(exprs))
    subs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(f"{tag}_"), optimizations="basic")
    lines = [f"        const double {s} = {pr.doprint(e)};" for s, e in subs]
    lines += [f"        const double {t} = {pr.doprint(e)};" for t, e in zip(targets, reduced)]
    return lines


def _names(M) -> list[str]:
    return [str(s) for s in M]


def program(j_only: bool = False) -> list[str]:
    """The loop body: C statements from the inputs to the outputs (named as in the stages).
    ``j_only``: the J loop's body, to o_0..o_8 only, with the certified plane of
    derive/threed/plane_power.py instead of plane3d's eigenvalue route (and no twist: no
    test reads it, the J loop does not output it)."""
    inv = inversion3d.invert()
    pr = _Printer()
    body = []
    # the twist (an output of the full loop only) as 2 atan(s/c), s and c polynomials
    # (derive/threed/rewrite.py)
    twist_s, twist_c = rewrite3d.twist_half(inversion3d.Q_W, inversion3d.Q_T)
    extra = [] if j_only else [twist_s, twist_c]
    body += _stage(pr, _names(inversion3d.T_W) + _names(inversion3d.T_T)
                   + ([] if j_only else ["twist_s", "twist_c"]),
                   list(inv.wrist_tangent) + list(inv.tip_tangent) + extra, "s1")
    if not j_only:
        body.append("        const double twist_v = 2.0 * atan(twist_s / twist_c);")
    body += [f"        const double {c} = {d};" for c, d in
             zip(_names(plane3d.CHORD), ("(x_t - x_w)", "(y_t - y_w)", "(z_t - z_w)"))]
    if j_only:  # the certified plane by repeated squaring (derive/threed/plane_power.py)
        pp_stmts, pp = plane_power.program()
        body += [f"        const double {t} = {pr.doprint(x)};" for t, x in pp_stmts]
        body += [f"        const double {t} = {pp[f'b{k}']};"
                 for k, t in enumerate(_names(inversion3d.B_SYM))]
    else:  # the plane without leading normalizations, two divisions (derive/threed/plane.py)
        pl_stmts, plane = plane3d.program()
        body += [f"        const double {t} = {pr.doprint(x)};" for t, x in pl_stmts]
        body += [f"        const double {t} = {plane[k]};" for t, k in
                 zip(["lam1_v", "lam2_v", *_names(inversion3d.B_SYM)], ["lam1", "lam2", "b0", "b1", "b2"])]
    # e, n, eqs. (8)-(14) and J (F_p/EI held) with one shared division (derive/threed/staged.py)
    stmts, named = staged3d.program(guard=False, chord=plane3d.CHORD)
    if j_only:  # only what J and the loop's tests read
        need = set().union(*(x.free_symbols for x in named["J"])) | {named["prod"], named["a"],
                                                                     named["slope_difference"]}
        kept = []
        for t, e in reversed(stmts):
            if t in need:
                kept.append((t, e))
                need |= e.free_symbols
        stmts = kept[::-1]
    body += [f"        const double {t} = {pr.doprint(e)};" for t, e in stmts]
    e, n = sp.Matrix(staged3d.E_SYM), sp.Matrix(staged3d.N_SYM)
    b = sp.Matrix(inversion3d.B_SYM)
    av, cv, yv = named["a"], named["c"], named["y"]
    pw = inversion3d.P_W
    delta = sp.Matrix(staged3d.PORT_SYM) - pw
    J_port = named["J"]
    if j_only:
        body += _stage(pr, [f"o_{k}" for k in range(9)],
                       [J_port[i, j] for i in range(3) for j in range(3)], "s6")
        return body
    mats = []
    for held in ("port", "tip"):
        y_h, dy_h, dbt_h = jacobian3d.held_derivatives(held)
        force = cv if held == "port" else cv * av / L
        sub = {beam.a: av, jacobian3d.forward3d.force_symbol(held): force}
        J, W_reg, W = jacobian3d.compact(e, n, b, delta, av, yv, dy_h.xreplace(sub),
                                         dbt_h.xreplace(sub), L)
        mats += [J_port, W, W_reg] if held == "port" else [J, W]
    flat = [M[i, j] for M in mats for i in range(3) for j in range(3)]
    body += _stage(pr, [f"o_{k}" for k in range(len(flat))], flat, "s6")
    chat = sp.Matrix([plane[f"chat{k}"] for k in range(3)])
    off = plane["hint_off"]
    tail = [av, cv, *sp.symbols("port_x port_y port_z"), *b, *e, *n, sp.Symbol("lam1_v"),
            sp.Symbol("lam2_v"), sp.Symbol("twist_v"), named["slope_difference"], yv,
            sp.Matrix(inversion3d.T_W).dot(chat), sp.Matrix(inversion3d.T_T).dot(chat), off]
    body += _stage(pr, [f"o_{len(flat) + k}" for k in range(len(tail))], tail, "s7")
    return body


#: gcc's pre-register-allocation scheduler with register pressure: the J loop's ~250 live values
#: per row spill heavily on 16 ymm registers, and scheduling for pressure shortens it (the figure:
#: docs/performance.md, "Figures behind the code's choices"); the full loop does not gain.
SCHEDULE = """#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("schedule-insns", "sched-pressure")))
#endif
"""


def _row_start(index: str) -> str:
    """A row's loads (coordinate k at ``index`` with {k}) and the quantities every test reads."""
    loads = ([f"        const double {s} = wrist[{index.format(k=k)}];" for k, s in
              enumerate(list(inversion3d.P_W) + list(inversion3d.Q_W))]
             + [f"        const double {s} = tip[{index.format(k=k)}];" for k, s in
                enumerate(list(inversion3d.P_T) + list(inversion3d.Q_T))])
    return render("threed_row_start.c.in", loads="\n".join(loads))


def _loop_head(attribute: str, name: str) -> str:
    """A loop's signature and its row's start (both loops)."""
    return render("threed_loop_head.c.in", attribute=attribute, name=name,
                  row_start=_row_start("{k} * n + i"))


def _kernel(name: str, stored: list[int], attribute: str = "") -> str:
    """One loop storing the outputs ``stored`` (indices of the pipeline's layout); gcc drops
    whatever they do not need."""
    n_out = len(PIPELINE_OUT)
    n_mat = n_out - len(ESTIMATE_OUT)
    idx = {k: n_mat + i for i, k in enumerate(ESTIMATE_OUT)}
    stores = [f"        out[{j} * n + i] = o_{k};" for j, k in enumerate(stored)]
    stores += [f"        (void)o_{k};" for k in range(n_out) if k not in stored]
    m = MARGIN

    def o(key):
        return f"o_{idx[key]}"

    plane_tests = [
        f"({o('hint_off_shaft')} > 2.0 * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN)",
        f"({o('wrist_tangent_along_chord')} > {m!r}) & ({o('tip_tangent_along_chord')} > {m!r})",
        f"({o('plane_residual')} < FLEXJAC_THREED_PLANE_RESIDUAL_MAX * (1.0 - {m!r}))",
        "/* the plane's shared denominators far from overflow and the subnormals */",
        "(fabs(pl_prod) > 1e-150) & (fabs(pl_prod) < 1e150)"]
    return f"""{_loop_head(attribute, name)}
{chr(10).join(program())}
{chr(10).join(stores)}
{_loop_tail(plane_tests, o("slope_difference"), o("port_arc_length"), [k for k in stored if k >= 9])}"""


def _loop_tail(plane_tests: list[str], slope_difference, arc, finite_beyond_j: list[int]) -> str:
    """A loop's tests (both loops: the plane's own, ``plane_tests``, among the common ones) and its
    end: a row is 0 only where every test passes with the margin."""
    return f"""        {{
{_certain(plane_tests, slope_difference, arc, finite_beyond_j)}
            codes[i] = ok ? 0 : FLEXJAC_THREED_BATCH_RECHECK;
        }}
    }}
}}
"""


def _certain(plane_tests: list[str], slope_difference, arc, finite_beyond_j: list[int]) -> str:
    """The C of ``ok``: 1 where every test passes with the margin (the row is certainly on the
    flexion path, its outputs the checked path's), else 0.  ``finite_beyond_j``: the outputs
    after J (o_9 ...) that must be finite too; J's are through their sum."""
    m = MARGIN
    # One sum for the nine |J_ij| (it bounds each entry and is not finite where one is not):
    # one test instead of eighteen per row in the J loop.
    j_abs = " + ".join(f"fabs(o_{k})" for k in range(9))
    fin = " & ".join(["flexjac_threed_is_finite(j_abs)"]
                     + [f"flexjac_threed_is_finite(o_{k})" for k in finite_beyond_j])
    tests = "\n".join(t if t.startswith("/*") else f"& {t}" for t in plane_tests)
    tests = "\n".join(" " * 16 + line for line in tests.split("\n"))
    return render("threed_certain.c.in", j_abs=j_abs, plane_tests=tests, slope_difference=slope_difference,
                  margin=repr(m), arc=arc,
                  j_limit=repr(J_LIMIT), finite=fin)


def _kernel_j(name: str, attribute: str = "") -> str:
    """The J loop: program(j_only=True) and the tests of :func:`_kernel` in the forms its plane
    gives without a root or a division (plane_power: the certificate, c2 lam_1, the tangents on
    the unnormalized chord).  The sign hint's distance from the shaft, |h x v3| / |h| >= 2 MIN, is
    tested through b without v3: b is normal to v3, so |h x v3| >= |b.h|, and (b.h)^2 >
    4 MIN^2 (h.h) implies it (a row that fails this is rechecked)."""
    stores = [f"        out[{k} * n + i] = o_{k};" for k in range(9)]
    return f"""{_loop_head(attribute, name)}
{chr(10).join(program(j_only=True))}
{chr(10).join(stores)}
{_loop_tail(*_j_tests())}"""


def _j_tests() -> tuple[list[str], str, str, list[int]]:
    """The J loop's _certain arguments: its plane's tests, the slope difference, a, and no
    outputs beyond J."""
    _, pp = plane_power.program()
    _, named = staged3d.program(guard=False, chord=plane3d.CHORD)
    m, a, sd = MARGIN, named["a"], named["slope_difference"]
    b_h = f"({pp['b0']} * h_x + {pp['b1']} * h_y + {pp['b2']} * h_z)"
    plane_tests = [
        "/* the sign hint off the shaft: |h x v3| >= |b.h| (b normal to v3) */",
        f"({b_h} * {b_h} > 4.0 * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN * FLEXJAC_THREED_HINT_OFF_SHAFT_MIN"
        " * (h_x * h_x + h_y * h_y + h_z * h_z))",
        f"/* the plane certified (plane_power: sin angle <= {plane_power.EPSILON!r}) */",
        f"({pp['gap']} > 0.0) & ({pp['cert_lhs']} <= {pp['cert_rhs']})",
        "/* t.c_hat > margin, on the unnormalized chord */",
        f"({pp['tw_c']} > 0.0) & ({pp['tw_c']} * {pp['tw_c']} > {m * m!r} * {pp['c2']})",
        f"({pp['tt_c']} > 0.0) & ({pp['tt_c']} * {pp['tt_c']} > {m * m!r} * {pp['c2']})",
        "/* lam_1 = b^T S b below the plane residual's limit, times c2 */",
        f"({pp['c2_lam1']} < FLEXJAC_THREED_PLANE_RESIDUAL_MAX * (1.0 - {m!r}) * {pp['c2']})"]
    return plane_tests, sd, a, []


def row_function(name: str) -> str:
    """The J loop's row as a plain C function, for the C API's J entry point (emit3d): 1 with
    J[9] the flexion path's J where every test of the loop passes with the margin, else 0 (J
    undefined; the caller takes the checked path).  The default sign hint +z (the loop's
    hint test then also covers the +x fallback: a shaft near z fails it).  Plain C: correct
    with or without -ffast-math (finiteness on the exponent bits)."""
    stores = [f"    J[{k}] = o_{k};" for k in range(9)]
    body = [line[4:] for line in (_row_start("{k}") + "\n" + "\n".join(program(j_only=True))).split("\n")]
    body += [line[8:] for line in _certain(*_j_tests()).split("\n")]
    return f"""static int {name}(const double *wrist, const double *tip, double length,
                              double bending_tol, double J[9]) {{
    const double L = length, h_x = 0.0, h_y = 0.0, h_z = 1.0;
{chr(10).join(body)}
    if (!ok) return 0;
{chr(10).join(stores)}
    return 1;
}}
"""


def _source(stamp: str) -> str:
    # C99 / C++17 warning-free with and without OpenMP, as the planar loop (derive/planar/simd.py): the
    # pragma only where it is understood, restrict only in C, and sqrt(2) as a number (M_SQRT2
    # is POSIX, not C99)
    kernels = (_kernel(KERNEL, list(range(len(PIPELINE_OUT)))) + "\n"
               + _kernel_j(KERNEL_J, SCHEDULE))
    kernels = (kernels.replace("#pragma omp simd", "FLEXJAC_THREED_SIMD_LOOP")
               .replace("restrict", "FLEXJAC_THREED_RESTRICT")
               .replace("M_SQRT2", repr(math.sqrt(2.0))))
    return render("threed_batch.c.in", stamp=stamp, stem=STEM, kernels=kernels)


def _header(stamp: str) -> str:
    return render("threed_batch.h.in", stamp=stamp, kernel=KERNEL, kernel_j=KERNEL_J,
                  n_out=len(PIPELINE_OUT), recheck=RECHECK)


def write(stamp: str | None = None) -> tuple[dict, dict]:
    from ..codegen.spec import STAMP

    stamp = stamp or STAMP
    c_text = _source(stamp)
    entry = {"source": f"c/{STEM}.c", "header": f"c/{STEM}.h", "kernels": [KERNEL, KERNEL_J],
             "recheck_code": RECHECK, "margin": MARGIN, "j_limit": J_LIMIT,
             "flags": "-O3 -ffast-math -fopenmp (+ per-CPU -march), -lmvec",
             "thresholds_from": "flexjac_threed_decide.h (derive/threed/decisions3d.py)",
             "decisions": sorted(D.CODES)}
    return {f"c/{STEM}.c": c_text, f"c/{STEM}.h": _header(stamp)}, entry
