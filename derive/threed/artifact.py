"""The 3-D artifact's description, generated/threed (derive/codegen/artifact.py writes it).

The same layout as the planar artifacts: c/flexjac_threed.{c,h} (CasADi's C of every
function of derive/threed/functions.py, symbol prefix flexjac_threed_), c/flexjac_threed_decide.h
and decide.py (derive/threed/decisions.py), c/flexjac_threed_api.{c,h} (derive/threed/c_api.py),
c/flexjac_threed_batch.{c,h} (the SIMD loop, derive/threed/simd.py), casadi/functions.py
(rebuilds every function on the installed CasADi) and casadi/api.py (the named functions of
flexjac.casadi_function, derive/threed/casadi_api.py) with the serialized cache, golden.json and
manifest.json (stamped, hashed, op counts, the path table).

Golden vectors: the pipeline's reference is the SymPy stages evaluated independently of the
CasADi translation (derive/threed/inversion.numeric and jacobian.numeric_from_frame), each
stage in mpmath and rounded to float64 (derive/exact.py: numpy's float64 loops differ between
CPU levels, and the committed vectors must not); the lever's is its SymPy expressions in 30
digits; the forward model's (unrolled Newton) is its CasADi graph in float64, as for the planar
forward model.  The configurations come from the forward model in mpmath too.
"""

from __future__ import annotations

import random

import mpmath
import numpy as np

from .. import exact
from ..codegen import golden
from ..codegen.artifact import CASADI_API_SOURCE, Artifact, Built
from ..codegen.spec import STAMP
from ..planar import forward
from . import c_api as emit3d
from . import decisions as decisions3d
from . import forward as forward3d
from . import functions as functions3d
from . import simd as simd3d

PREFIX = "flexjac_threed_"
STEM = "flexjac_threed"
DECIDE_H = "c/flexjac_threed_decide.h"
POINTS = 8


def _configurations(seed: int = 31):
    """Noise-free bent configurations in random (non-world) planes: forward-model poses."""
    rng = random.Random(seed)
    f = forward3d.numeric("port", exact=True)
    out = []
    for _ in range(POINTS):
        (pw, pp, m, force, length, _, roll), o, qw, qt, hint = forward3d.sampled_poses(rng, f)
        out.append({"wrist": list(pw) + qw, "tip": [float(t) for t in o["tip"]] + qt, "L": length,
                    "hint": hint, "pw": list(pw), "pp": list(pp), "m": list(m), "force": force,
                    "roll": roll})
    return out


def _dot(u, v) -> float:
    """u . v rounded once (numpy's dot goes to a BLAS whose kernel, and so its rounding, is per CPU)."""
    with mpmath.workdps(exact.DIGITS):
        return float(mpmath.fsum(mpmath.mpf(float(x)) * mpmath.mpf(float(y)) for x, y in zip(u, v)))


def _hint_sine(hint, scatter) -> float:
    """|hint x v3| / |hint|, v3 the scatter's largest eigenvector (mpmath's, not LAPACK's)."""
    with mpmath.workdps(exact.DIGITS):
        values, vectors = mpmath.eigsy(mpmath.matrix([[float(x) for x in row] for row in scatter]))
        k = max(range(3), key=lambda i: values[i])
        v3 = [vectors[i, k] for i in range(3)]
        h = [mpmath.mpf(float(x)) for x in hint]
        cross = [h[1] * v3[2] - h[2] * v3[1], h[2] * v3[0] - h[0] * v3[2], h[0] * v3[1] - h[1] * v3[0]]
        norm = lambda u: mpmath.sqrt(mpmath.fsum(x * x for x in u))  # noqa: E731
        return float(norm(cross) / norm(h))


def _pipeline_reference(cfg) -> list[float]:
    from . import inversion as inversion3d
    from . import jacobian as jacobian3d

    pw = np.array(cfg["wrist"][:3])
    r = inversion3d.numeric(exact=True)(cfg["wrist"][:3], cfg["wrist"][3:], cfg["tip"][:3],
                                        cfg["tip"][3:], cfg["L"], cfg["hint"])
    delta = r["port"] - pw
    Jp, Wrp, Wp = jacobian3d.numeric_from_frame("port", exact=True)(
        r["chord"], r["deflection_direction"], r["normal"], delta, r["port_arc_length"],
        r["port_force_over_ei"], cfg["L"])
    Jt, _, Wt = jacobian3d.numeric_from_frame("tip", exact=True)(
        r["chord"], r["deflection_direction"], r["normal"], delta, r["port_arc_length"],
        r["port_force_over_ei"] * r["port_arc_length"] / cfg["L"], cfg["L"])
    ch, tw, tt = r["chord_direction"], r["wrist_tangent"], r["tip_tangent"]
    est = [r["port_arc_length"], r["port_force_over_ei"], *r["port"], *r["normal"], *r["chord"],
           *r["deflection_direction"], r["eigenvalues"][0], r["eigenvalues"][1], r["twist"],
           r["tip_slope"] - r["wrist_slope"], r["port_deflection"], _dot(tw, ch), _dot(tt, ch),
           _hint_sine(cfg["hint"], r["scatter"])]
    blocks = [Jp, Wp, Wrp, Jt, Wt]
    return [repr(float(x)) for B in blocks for x in np.asarray(B).ravel()] + [repr(float(x)) for x in est]


def vectors(specs, funcs) -> dict:
    out = {}
    cfgs = _configurations()
    for spec, func in zip(specs, funcs):
        rows_in, rows_out = [], []
        for cfg in cfgs:
            if spec.name in ("pipeline", "pipeline_jacobian"):
                ins = [cfg["wrist"], cfg["tip"], [cfg["L"]], cfg["hint"]]
                vals = _pipeline_reference(cfg)
                ref = ("sympy stages (inversion3d.numeric, jacobian3d.numeric_from_frame), "
                       "mpmath rounded to float64")
                if spec.name == "pipeline_jacobian":
                    n_mat = len(functions3d.PIPELINE_OUT) - len(functions3d.ESTIMATE_OUT)
                    vals = vals[:9] + [vals[n_mat + functions3d.ESTIMATE_OUT.index(k)]
                                       for k in functions3d.JACOBIAN_DECISION]
            else:
                if spec.name == "lever_jacobian":
                    ins = [cfg["pw"], cfg["pp"], [cfg["L"]]]
                else:
                    force = cfg["force"] if spec.name.endswith("port_force") else cfg["force"] / 2
                    ins = [cfg["pw"], cfg["pp"], cfg["m"], [force], [cfg["L"]], [cfg["roll"]]]
                vals, ref = golden.reference(spec, func, ins)
            rows_in.append([[float(x) for x in v] for v in ins])
            rows_out.append(vals)
        out[spec.name] = {"reference": ref, "input_names": [n for n, _ in spec.inputs],
                          "output_names": list(spec.outputs), "inputs": rows_in, "outputs": rows_out}
    return out


def facts() -> list[str]:
    from . import beam as beam3d
    from . import inversion as inversion3d
    from . import jacobian as jacobian3d
    from . import plane as plane3d
    from . import plane_power
    from . import rewrite as rewrite3d
    from . import staged as staged3d

    return (beam3d.check() + forward3d.check() + inversion3d.check()
            + jacobian3d.check(readings=()) + rewrite3d.check() + plane3d.check() + plane_power.check()
            + staged3d.check_identities() + staged3d.check() + decisions3d.check())


def _before_files(b: Built) -> dict:
    return {"casadi_api": {"source": CASADI_API_SOURCE, "functions": b.api_entries},
            "golden": "golden.json",
            "c_api": {"header": emit3d.API_H, "source": emit3d.API_C,
                      "entry": PREFIX + "flexion_jacobian", "n_out": len(functions3d.PIPELINE_OUT),
                      "blocks": functions3d.PIPELINE_BLOCKS, "estimate": functions3d.ESTIMATE_OUT},
            "batch": b.batch_entry}


def _after_paths(_: Built) -> dict:
    return {"refusals": [{"code": r.code, "const": r.const, "argument": r.argument, "reason": r.reason}
                         for r in decisions3d.REFUSALS],
            "thresholds": {"plane_residual_max": decisions3d.PLANE_RESIDUAL_MAX,
                           "quaternion_norm_tol": decisions3d.QUATERNION_NORM_TOL,
                           "quaternion_exact_tol": decisions3d.QUATERNION_EXACT_TOL,
                           "scalar_first_angle": decisions3d.SCALAR_FIRST_ANGLE,
                           "hint_off_shaft_min": decisions3d.HINT_OFF_SHAFT_MIN,
                           "default_bending_tol": decisions3d.DEFAULT_BENDING_TOL}}


def _named_api(specs, funcs, prefix):
    from . import casadi_api

    return casadi_api.build(specs, funcs, prefix, STAMP)


def _named_api_source(specs, funcs, prefix, stamp, api_funcs) -> str:
    from . import casadi_api

    return casadi_api.source(specs, funcs, prefix, stamp, api_funcs)


#: The 3-D model (generated/threed): no derivatives in its C; the named CasADi functions of
#: derive/threed/casadi_api.py (casadi/api.py).
THREED = Artifact(
    name="threed", prefix=PREFIX, specs=functions3d.catalogue, facts=facts, decisions=decisions3d,
    golden=vectors, before_files=_before_files, after_paths=_after_paths, decide_h=DECIDE_H,
    c_api=lambda _: emit3d.files(STAMP), batch=lambda _: simd3d.write(),
    named_api=_named_api, named_api_source=_named_api_source, newton_steps=forward.NEWTON_STEPS)
