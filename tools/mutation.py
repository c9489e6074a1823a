"""flexjac's own mutation check (`make mutation`): does the suite catch plausible bugs?

Each mutation below is one plausible bug (sign flip, index shift, dropped term, swapped
product, off-by-one, wrong comparison) at an exact piece of source text.  For each one:
the worktree is copied to a scratch folder (the worktree's files are never modified), the
old text is replaced there by the new one, the listed tests run in the scratch copy with it
first on the import path (PYTHONPATH=scratch/src:scratch, which wins over the venv's editable
install), and the copy is discarded.  A mutation is *killed* when its tests fail, *survives*
when they pass, and is an ERROR when its old text is not found exactly once (the tree moved
under it: reported and counted apart, never skipped silently).

Mutations of derive/ change the generated code, so there the check is derive's own: the
scratch copy is re-derived (`python -m derive --out scratch/generated`, which runs every
symbolic check and raises on a failed one), and then the listed numeric tests run against
the re-derived, re-compiled model (finite differences, inversion round trips).  Mutations of
the C binding compile into a scratch cache ($FLEXJAC_CACHE_DIR) so that the user's cache is
untouched.  The 3-D binding (flexjac._threed) is compiled at install only, so mutations of
derive/threed and of its C rebuild the scratch's extensions in place (setup.py build_ext).

    .venv/bin/python tools/mutation.py [--only ID ...] [--list] [--check] [--json PATH] [--keep]

Prints the score (killed / applied) and the survivors; writes a JSON report (default
out/mutation.json).  Exit status 0 when nothing survived and nothing errored, else 1.
Too slow for CI (about 15-25 minutes on 2 cores: the 3-D mutations rebuild the scratch's extensions).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IGNORE = shutil.ignore_patterns(".venv", ".git", "out", "__pycache__", "*.egg-info", "build",
                                ".pytest_cache", ".ruff_cache", "bench")
TIMEOUT_S = 600


@dataclass(frozen=True)
class Mutation:
    id: str
    file: str
    old: str
    new: str
    tests: tuple[str, ...]
    description: str


M = Mutation
DERIVE_NUMERIC = ("tests/planar/test_jacobian.py", "tests/planar/test_inversion.py",
                  "tests/planar/test_limits.py", "tests/planar/test_appendix.py")
RUNTIME = ("tests/runtime/test_runtime.py", "tests/planar/test_jacobian.py", "tests/planar/test_limits.py",
           "tests/planar/test_per_row_inputs.py")
CONTROL = ("tests/planar/test_control.py",)
DIAG = ("tests/diagnose/test_residuals.py", "tests/diagnose/test_effects.py")
TRUTH = ("tests/truth/test_elastica.py",)
DATASET = ("tests/dataset/test_planar.py",)
THREED = ("tests/threed/test_runtime.py", "tests/threed/test_entry.py", "tests/threed/test_generated.py",
          "tests/threed/test_certified.py")

MUTATIONS: tuple[Mutation, ...] = (
    # ---- derive/: the symbolic model (checked by derive itself, then numerically)
    M("beam-eq1-sign", "derive/planar/beam.py",
      "return -c / 6 * (L * b * x * (1 - b**2 / L**2 - x**2 / L**2) + macaulay(x - a, 3))",
      "return -c / 6 * (L * b * x * (1 - b**2 / L**2 + x**2 / L**2) + macaulay(x - a, 3))",
      DERIVE_NUMERIC, "eq. (1): sign of the x^2/L^2 term flipped"),
    M("beam-eq10-power", "derive/planar/beam.py",
      "return -c * a**2 * (a - L) ** 2 / (3 * L)  # eq. (10)",
      "return -c * a**2 * (a - L) ** 2 / (6 * L)  # eq. (10)",
      DERIVE_NUMERIC, "eq. (10): port deflection halved (3L -> 6L)"),
    M("beam-tip-slope-term", "derive/planar/beam.py",
      "return -c / 6 * (L * b * (1 - b**2 / L**2 - 3) + 3 * b**2)  # eq. (2), x_m = L",
      "return -c / 6 * (L * b * (1 - b**2 / L**2 - 3) + 2 * b**2)  # eq. (2), x_m = L",
      DERIVE_NUMERIC, "tip slope: bracket term 3 b^2 -> 2 b^2"),
    M("beam-moment-balance", "derive/planar/beam.py",
      "return tip_force_over_ei * L / a", "return tip_force_over_ei * a / L",
      DERIVE_NUMERIC, "F_t L = F_p a inverted (F_p = F_t a / L)"),
    M("inversion-eq12", "derive/planar/inversion.py",
      "return L * (2 * sL + s0) / (sL - s0)  # eq. (12)",
      "return L * (2 * sL + s0) / (sL + s0)  # eq. (12)",
      DERIVE_NUMERIC, "eq. (12): denominator sign flipped"),
    M("inversion-eq11", "derive/planar/inversion.py",
      "return 2 * (s0 - sL) / (a * (a - L))  # eq. (11), divided by EI",
      "return 2 * (sL - s0) / (a * (a - L))  # eq. (11), divided by EI",
      DERIVE_NUMERIC, "eq. (11): slope difference reversed (force sign)"),
    M("inversion-eq8-y", "derive/planar/inversion.py",
      "py = sp.sin(phi) * a + sp.cos(phi) * y_a + y_w  # eq. (8)",
      "py = sp.sin(phi) * a - sp.cos(phi) * y_a + y_w  # eq. (8)",
      DERIVE_NUMERIC, "eq. (8): port y with the deflection's sign flipped"),
    M("inversion-eq14-angle", "derive/planar/inversion.py",
      "sL = sp.tan(theta_t - phi)  # eq. (14)", "sL = sp.tan(theta_t + phi)  # eq. (14)",
      DERIVE_NUMERIC, "eq. (14): tip slope relative to the chord with the wrong sign"),
    M("jacobian-eq7", "derive/planar/jacobian.py",
      "phi = sp.atan2(dy, dx) - sp.atan2(y_a, a_of_w)  # eq. (7)",
      "phi = sp.atan2(dy, dx) + sp.atan2(y_a, a_of_w)  # eq. (7)",
      DERIVE_NUMERIC, "eq. (7) in the flexion Jacobian: deflection angle added, not subtracted"),
    M("jacobian-implicit", "derive/planar/jacobian.py",
      "da_dd = (-sp.diff(G, dd) / sp.diff(G, a)).subs(dd, dist)",
      "da_dd = (sp.diff(G, dd) / sp.diff(G, a)).subs(dd, dist)",
      DERIVE_NUMERIC, "implicit derivative da/dd of eq. (18) with the sign dropped"),
    M("jacobian-lever-eq17", "derive/planar/jacobian.py",
      "tip = sp.Matrix([x_w + L * dx / dist, y_w + L * dy / dist])  # eq. (17)",
      "tip = sp.Matrix([x_w + L * dx / dist, y_w + L * dx / dist])  # eq. (17)",
      DERIVE_NUMERIC, "lever eq. (17): y component uses dx (index shift)"),
    M("jacobian-metric-q", "derive/planar/jacobian.py",
      "q = sp.sqrt((G[0, 0] - G[1, 1]) ** 2 + (G[0, 1] + G[1, 0]) ** 2)",
      "q = sp.sqrt((G[0, 0] - G[1, 1]) ** 2 + (G[0, 1] - G[1, 0]) ** 2)",
      DERIVE_NUMERIC + ("tests/planar/test_control.py",), "eq. (16): 2x2 singular value with a swapped sign"),
    M("forward-eq18", "derive/planar/forward.py",
      "return a**2 + y_a**2 - d2  # eq. (18)", "return a**2 - y_a**2 - d2  # eq. (18)",
      DERIVE_NUMERIC, "eq. (18): a^2 - y^2 instead of a^2 + y^2"),
    M("forward-wrist-angle", "derive/planar/forward.py",
      "wrist_angle = phi + sp.atan(beam.wrist_slope(a, c_port, L))  # eq. (13)",
      "wrist_angle = phi - sp.atan(beam.wrist_slope(a, c_port, L))  # eq. (13)",
      DERIVE_NUMERIC, "eq. (13) solved for theta_w with the slope's sign flipped"),
    M("effects-udl", "derive/effects/effects.py",
      "return w * x * (L**3 - 2 * L * x**2 + x**3) / 24",
      "return w * x * (L**3 - 2 * L * x**2 + x**3) / 12",
      ("tests/effects/test_model.py",), "uniform-load deflection doubled (/24 -> /12)"),
    M("effects-pinned-balance", "derive/effects/effects.py",
      "return (ct * L + w * L**2 / 2) / a", "return (ct * L + w * L**2) / a",
      ("tests/effects/test_model.py",),
      # pinned_port_force is used only inside effects.check(); its old assertion (y''(0) = 0)
      # held for any port force, so this survived until the check tested the tip's shear
      "pinned moment balance: w L^2 / 2 -> w L^2 (effects.check's tip shear)"),
    # ---- the C binding (controller_step and the pipeline's branches)
    M("c-per-row-robot-jacobian", "src/flexjac/csrc/flexjac_ext.c",
      "const double *r = jr ? jr + (nj ? 4 * i : 0) : NULL;", "const double *r = jr;",
      ("tests/planar/test_per_row_inputs.py",), "controller_step reads J_r of row 0 for every row"),
    # eq. (4) is the generated C API's (its template, derive/codegen/templates/planar_api.c.in),
    # which the binding calls
    M("c-product-order", "derive/codegen/templates/planar_api.c.in",
      "M[0] = j[0] * r[0] + j[1] * r[2]; M[1] = j[0] * r[1] + j[1] * r[3];",
      "M[0] = j[0] * r[0] + j[1] * r[1]; M[1] = j[0] * r[2] + j[1] * r[3];",
      ("tests/planar/test_per_row_inputs.py",), "J_i J_r with J_r transposed in the first row"),
    M("c-per-row-hint-step", "src/flexjac/csrc/flexjac_ext.c",
      "int code = FN(step)(p.wrist + 3 * i, t + 3 * i, gd + 2 * i, p.length, h, p.tol, r,",
      "int code = FN(step)(p.wrist + 3 * i, t + 3 * i, gd + 2 * i, p.length, p.hint, p.tol, r,",
      ("tests/planar/test_per_row_inputs.py",), "controller_step uses row 0's port_hint for every row"),
    M("c-step-sign", "derive/codegen/templates/planar_api.c.in",
      "step[1] = (-M[2] * ex + M[0] * ey) / det;",
      "step[1] = (M[2] * ex + M[0] * ey) / det;",
      ("tests/planar/test_per_row_inputs.py", "tests/planar/test_control.py"),
      "eq. (4) inverse: sign of M[2]"),
    # the decisions are derive/planar/decisions.py's (generated into C and Python): mutated there
    M("decide-outside-comparison", "derive/planar/decisions.py",
      "(L - a) * sp.Abs(sd) > m_a)",
      "(L + a) * sp.Abs(sd) > m_a)",
      DERIVE_NUMERIC, "a port estimate beyond the tip (a > L) no longer counts as outside"),
    M("decide-straight-test", "derive/planar/decisions.py",
      "sp.Abs(sd) > tol + m_sd)",
      "sd > tol + m_sd)",
      DERIVE_NUMERIC + ("tests/runtime/test_artifact.py",), "negative bending taken for a straight shaft"),
    # ---- the runtime (Python)
    M("model-numpy-product", "src/flexjac/planar/eq4.py",
      "        J = J @ jr\n", "        J = jr @ J\n",
      ("tests/planar/test_per_row_inputs.py",), "numpy controller_step: J_r J_i instead of J_i J_r"),
    M("validate-positive", "src/flexjac/_runtime/validate.py",
      "if not (np.isfinite(value) and value > 0):", "if not (np.isfinite(value) and value >= 0):",
      ("tests/planar/test_limits.py", "tests/runtime/test_runtime.py"), "length 0 accepted"),
    M("validate-rows", "src/flexjac/_runtime/validate.py",
      "    if len(x_a) != len(x_b):\n", "    if len(x_a) < len(x_b):\n",
      ("tests/planar/test_limits.py", "tests/runtime/test_runtime.py"),
      "row-count mismatch only caught one way"),
    # ---- control.py
    M("control-lever-product", "src/flexjac/reproduce/control.py",
      "J = j_lever if robot_jacobian is None else j_lever @ robot_jacobian",
      "J = j_lever if robot_jacobian is None else robot_jacobian @ j_lever",
      CONTROL, "lever controller: J_r J_i instead of J_i J_r"),
    M("control-arm-jacobian", "src/flexjac/reproduce/control.py",
      "return np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])",
      "return np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c1]])",
      CONTROL, "two-link J_r: c12 -> c1 in the last entry"),
    M("control-ratio-shift", "src/flexjac/reproduce/control.py",
      "ratio[:m] = err_meas[1:m + 1] / err_meas[:m]", "ratio[:m] = err_meas[1:m + 1] / err_meas[1:m + 1]",
      CONTROL, "error ratio divides by the wrong step (index shift)"),
    M("control-converge-comparison", "src/flexjac/reproduce/control.py",
      "if np.linalg.norm(err) > diverge_factor * e0:", "if np.linalg.norm(err) > diverge_factor:",
      CONTROL, "divergence test drops the initial error"),
    # ---- rays.py
    M("rays-tol-check", "src/flexjac/planar/rays.py",
      "    if not (V.is_real_number(parallel_tol) and np.isfinite(float(parallel_tol))\n"
      "            and float(parallel_tol) >= 0):\n"
      "        raise ValueError(f\"parallel_tol must be a finite angle >= 0 (rad), got {parallel_tol!r}\")\n",
      "", ("tests/planar/test_rays.py",), "the parallel_tol check removed"),
    M("rays-projection", "src/flexjac/planar/rays.py",
      "proj = np.eye(2)[None] - u[:, :, None] * u[:, None, :]",
      "proj = np.eye(2)[None] - u[:, None, :] * u[:, None, :]",
      ("tests/planar/test_rays.py",), "I - u u^T with a broadcast index shifted"),
    M("rays-parallel-comparison", "src/flexjac/planar/rays.py",
      "if not spread > parallel_tol:", "if not spread > 10 * parallel_tol:",
      ("tests/planar/test_rays.py",), "parallel test 10x too strict"),
    # ---- diagnose/
    M("residuals-swap", "src/flexjac/diagnose/residuals.py",
      "out = {\"position_normal_m\": np.sum(n * residual[:, :2], axis=1),\n"
      "           \"position_axial_m\": np.sum(t * residual[:, :2], axis=1),",
      "out = {\"position_normal_m\": np.sum(t * residual[:, :2], axis=1),\n"
      "           \"position_axial_m\": np.sum(n * residual[:, :2], axis=1),",
      DIAG, "normal and axial residual components swapped"),
    M("residuals-normal-sign", "src/flexjac/diagnose/residuals.py",
      "    n = np.c_[-t[:, 1], t[:, 0]]\n    out =", "    n = np.c_[t[:, 1], t[:, 0]]\n    out =",
      DIAG, "shaft normal not perpendicular (sign dropped)"),
    M("residuals-depth", "src/flexjac/diagnose/residuals.py",
      "np.hypot(*(rows.tip[:, :2] - rows.port).T)", "np.hypot(*(rows.tip[:, :2] - rows.wrist[:, :2]).T)",
      DIAG, "insertion depth measured from the wrist instead of the port"),
    M("select-alpha", "src/flexjac/diagnose/select.py",
      "DEFAULT_ALPHA = 0.01", "DEFAULT_ALPHA = 0.05",
      ("tests/diagnose/test_none.py",), "false-naming rate 0.05 instead of the promised 0.01"),
    M("search-rms", "src/flexjac/diagnose/search.py",
      "\"tip_position_rms_m\": float(np.sqrt(np.mean(r[:, 0] ** 2 + r[:, 1] ** 2))),",
      "\"tip_position_rms_m\": float(np.sqrt(np.mean(r[:, 0] ** 2))),",
      ("tests/diagnose/test_effects.py", "tests/diagnose/test_cli.py"), "held-out RMS drops y"),
    # ---- dataset.py
    M("dataset-unwrap", "src/flexjac/dataset/planar.py",
      "tt = tw + _wrap(np.asarray(theta_t, dtype=float) - tw)",
      "tt = chord + _wrap(np.asarray(theta_t, dtype=float) - chord)",
      DATASET, "theta_t unwrapped about the chord, not about theta_w"),
    M("dataset-positive", "src/flexjac/dataset/common.py",
      "    if number <= 0:\n", "    if number < 0:\n",
      DATASET, "a zero length/EI accepted"),
    # ---- the 3-D model: derive/threed re-derived, the scratch's _threed rebuilt
    M("threed-j-out-of-plane-sign", "derive/threed/jacobian.py",
      "J = sp.eye(3) + length * (n * g.T - b * b.T / arm)",
      "J = sp.eye(3) + length * (n * g.T + b * b.T / arm)",
      ("tests/threed/test_jacobian.py",),
      "3-D J: the plane's rotation about the port line with the wrong sign"),
    M("threed-quaternion-norm-tol", "derive/threed/decisions.py",
      "QUATERNION_NORM_TOL = 1e-3", "QUATERNION_NORM_TOL = 1e-6",
      ("tests/threed/test_tracker_gates.py",),
      "4-decimal tracker quaternions refused again (the 1e-6 gate)"),
    M("threed-quaternion-renormalize", "derive/codegen/templates/threed_api.c.in",
      "    wrist = flexjac_threed_unit_pose(wrist, wrist_unit);\n"
      "    tip = flexjac_threed_unit_pose(tip, tip_unit);\n    arg[0]",
      "    arg[0]",
      ("tests/threed/test_tracker_gates.py",),
      "an accepted quaternion used without dividing by its norm"),
    M("threed-plane-certificate", "derive/threed/plane_power.py",
      "EPSILON = 1e-14", "EPSILON = 1e-6",
      THREED, "the SIMD plane certified at sin angle 1e-6 instead of 1e-14"),
    M("threed-certain-gate", "derive/threed/simd.py",
      "    if (!ok) return 0;\n", "    (void)ok;\n",
      THREED, "the C API's J entry answers from the J loop's row even where a test failed"),
    M("threed-certain-store", "derive/threed/simd.py",
      'stores = [f"    J[{k}] = o_{k};" for k in range(9)]',
      'stores = [f"    J[{k}] = o_{[0, 3, 2, 1, 4, 5, 6, 7, 8][k]};" for k in range(9)]',
      THREED, "the C API's J entry stores J[0, 1] and J[1, 0] swapped"),
    M("threed-transpose-column-8", "src/flexjac/csrc/flexjac_threed_chunks.h",
      "q[8] = so[8 * m + r], q[17] = so[8 * m + r + 1],", "q[8] = so[8 * m + r + 1], q[17] = so[8 * m + r],",
      ("tests/threed/test_runtime.py",), "the batch's AVX2 store swaps J[2, 2] of two rows"),
    M("threed-workers-hint-offset", "src/flexjac/csrc/flexjac_threed_workers.h",
      "ph ? ph + ph_stride * i0 : NULL, sh,", "ph, sh,",
      ("tests/threed/test_workers.py",), "every worker reads the first range's port hints"),
    M("planar-workers-range-offset", "src/flexjac/csrc/flexjac_batch_workers.h",
      "ranges[k].off = whole->off + start[k];", "ranges[k].off = whole->off;",
      ("tests/planar/test_batch_args.py",), "every planar worker runs the first range's rows"),
    M("planar-entry-hand-back", "src/flexjac/csrc/flexjac_ext.c",
      "    if (r == Py_NotImplemented) {\n        Py_DECREF(r);\n        return NULL;\n    }\n",
      "",
      ("tests/planar/test_entry.py",),
      "flexjac.flexion_jacobian's C entry returns NotImplemented for a large batch instead of "
      "handing it to the SIMD loop"),
    M("planar-entry-tol", "src/flexjac/csrc/flexjac_public.h",
      "    s->tol = PyFloat_AS_DOUBLE(args[2]);\n    s->block = block;",
      "    s->tol = PyFloat_AS_DOUBLE(args[2]);\n    s->block = block;\n"
      "    Py_SETREF(s->tol_obj, PyFloat_FromDouble(1e-6));",
      ("tests/planar/test_entry.py",),
      "the planar C entry decides straight shafts with bending_tol 1e-6, not the default 1e-9"),
    M("step-entry-robot-jacobian", "src/flexjac/csrc/flexjac_ext.c",
      "    return py_controller_step(NULL, all, 7);\n",
      "    all[6] = Py_None;\n    return py_controller_step(NULL, all, 7);\n",
      ("tests/planar/test_entry.py",), "controller_step's C entry ignores robot_jacobian"),
    M("wrench-entry-model", "src/flexjac/csrc/flexjac_wrench_ext.c",
      'if (model && (!PyUnicode_CheckExact(model) || !key_is(model, "pinned"))) return NULL;',
      'if (model && !PyUnicode_CheckExact(model)) return NULL;',
      ("tests/wrench/test_entry.py",),
      "estimate_from_wrench's C entry answers model='clamped' with the pinned inversion"),
    M("entry-key-prefix", "src/flexjac/csrc/flexjac_public.h",
      "return (size_t)PyUnicode_GET_LENGTH(key) == n && memcmp(",
      "return (size_t)PyUnicode_GET_LENGTH(key) >= n && memcmp(",
      ("tests/planar/test_entry.py", "tests/wrench/test_entry.py"),
      "a keyword the C entries take is matched by its prefix (port_hint_x as port_hint)"),
    M("gil-never-released", "src/flexjac/csrc/flexjac_gil.h",
      "#define FLEXJAC_GIL_ROWS 32", "#define FLEXJAC_GIL_ROWS ((Py_ssize_t)1 << 40)",
      ("tests/runtime/test_gil.py",), "the bindings hold the GIL through a batch of any size"),
    M("threed-info-column", "src/flexjac/csrc/flexjac_threed_ext.c",
      "result_float64(out[col[2 * f]])", "result_float64(out[col[2 * f] + 1])",
      ("tests/threed/test_entry.py",),
      "the 3-D C entry's return_info reads each scalar from the next column"),
    M("threed-info-leak", "src/flexjac/csrc/flexjac_threed_ext.c",
      "    Py_XDECREF(J);\n    Py_XDECREF(info);\n    return pair;",
      "    Py_XDECREF(info);\n    return pair;",
      ("tests/runtime/test_slots_layout.py",), "the 3-D C entry's return_info leaks its J"),
    M("threed-hint-dropped", "src/flexjac/csrc/flexjac_threed_ext.c",
      "if (run_batch(1, w, t, length, hint, 0, NULL, tol, block + 9, out, &code))",
      "if (run_batch(1, w, t, length, NULL, 0, NULL, tol, block + 9, out, &code))",
      ("tests/threed/test_entry.py",),
      "the 3-D C entry drops port_hint (a straight shaft goes back to Python)"),
    M("threed-hint-width", "src/flexjac/csrc/flexjac_threed_ext.c",
      "if (run_batch(1, w, t, length, hint, 0, NULL, tol, block + 9, out, &code))",
      "if (run_batch(1, w, t, length, hint, 0, NULL, tol, 9, out, &code))",
      ("tests/threed/test_entry.py",), "the 3-D C entry's hinted row computes J only, W read unset"),
    M("slots-layout-leak", "src/flexjac/csrc/flexjac_slots.h",
      "*(PyObject **)((char *)obj + l->offset[k]) = values[k];",
      "*(PyObject **)((char *)obj + l->offset[k]) = Py_NewRef(values[k]);",
      ("tests/runtime/test_slots_layout.py",), "a result made in C holds each field twice (a leak)"),
    M("slots-layout-readonly", "src/flexjac/csrc/flexjac_slots.h",
      "if (!m || m->type != FLEXJAC_T_OBJECT_EX || (m->flags & READONLY) ||",
      "if (!m ||", ("tests/runtime/test_slots_layout.py",),
      "layout() takes any member, read-only or not an object"),
    # ---- flexjac_truth/
    M("truth-rk4-weight", "src/flexjac_truth/elastica.py",
      "x = x + h6 * (c1 + 2 * c2 + 2 * c3 + c4)", "x = x + h6 * (c1 + 2 * c2 + c3 + 2 * c4)",
      TRUTH, "RK4 weights swapped in x"),
    M("truth-shear", "src/flexjac_truth/elastica.py",
      "dth1, dm1 = m * i_a, nx * s1 - ny_a * c1", "dth1, dm1 = m * i_a, nx * s1 + ny_a * c1",
      TRUTH, "m' = n_x sin - n_y cos with a sign flipped (first RK stage)"),
    M("truth-noise", "src/flexjac_truth/sessions.py",
      "\"theta_t\": _wrap(sensor_theta + bias + noise[\"theta_t\"]),",
      "\"theta_t\": _wrap(sensor_theta + bias + noise[\"theta_w\"]),",
      ("tests/truth/test_simulate_dataset.py",), "tip angle noise reuses the wrist's draw"),
)



def _extensions():
    """src/flexjac/csrc/extensions.py, the reader of the table of compiled parts, by its path
    (the tool runs with the worktree's sources, whichever flexjac the venv installed)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("flexjac_extensions",
                                                  ROOT / "src" / "flexjac" / "csrc" / "extensions.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


EXTENSIONS = _extensions()
#: what the extensions compiled at install (setup.py) are built from, by csrc/extensions.json:
#: the 3-D binding has no build on first use, and a binding's source or header feeds more than
#: one extension (flexjac_public.h: _core, _wrench_fast and _threed), so a mutation of any of
#: them rebuilds the scratch's extensions, as `make install` would; derive/threed/ rewrites
#: generated/threed/c, which only the install-time build compiles
BUILT_AT_INSTALL = ("derive/threed/", *sorted(str(p) for p in EXTENSIONS.depends(ROOT)
                                             if str(p).startswith("src/flexjac/csrc/")))
#: the compiled modules of the package (csrc/extensions.json's), blanked in the scratch
MODULES = tuple(e["module"] for e in EXTENSIONS.table()["extensions"])


def scratch_copy(dest: Path) -> None:
    shutil.copytree(ROOT, dest, ignore=IGNORE, symlinks=True)


def run(cmd, cwd: Path, env: dict, timeout: float) -> tuple[int, str]:
    try:
        proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
        return proc.returncode, (proc.stdout + proc.stderr)[-4000:]
    except subprocess.TimeoutExpired as exc:
        return -1, f"timeout after {timeout} s: {exc}"


def apply_one(m: Mutation, python: str, keep: bool) -> dict:
    t0 = time.perf_counter()
    tmp = Path(tempfile.mkdtemp(prefix=f"flexjac-mut-{m.id}-"))
    scratch = tmp / "tree"
    try:
        scratch_copy(scratch)
        target = scratch / m.file
        text = target.read_text()
        count = text.count(m.old)
        if count != 1:
            return {"id": m.id, "status": "error", "reason": f"old text found {count} times in {m.file}",
                    "seconds": time.perf_counter() - t0}
        target.write_text(text.replace(m.old, m.new))
        env = {**os.environ, "PYTHONPATH": f"{scratch / 'src'}{os.pathsep}{scratch}",
               "PYTHONDONTWRITEBYTECODE": "1"}
        if m.file.startswith("derive/") or m.file.startswith("src/flexjac/csrc/"):
            env["FLEXJAC_CACHE_DIR"] = str(tmp / "cache")
            # The venv's editable install would serve the working tree's prebuilt core and
            # artifacts (its finder maps flexjac._core and flexjac.artifacts there when the
            # scratch package lacks them): the scratch gets its own artifacts package, and
            # unloadable cores, so that the runtime compiles the scratch's mutated sources.
            (scratch / "src" / "flexjac" / "artifacts").symlink_to(scratch / "generated")
            for module in MODULES:
                for lib in (scratch / "src" / "flexjac").glob(f"{module}.*.so"):
                    lib.write_bytes(b"not a library: rebuilt from the mutated sources\n")
        check = [python, "-c", "import flexjac, flexjac_truth, derive, sys; "
                 "roots = [m.__file__ for m in (flexjac, flexjac_truth, derive)]; "
                 f"sys.exit(0 if all(r.startswith({str(scratch)!r}) for r in roots) else 3)"]
        rc, out = run(check, scratch, env, 120)
        if rc != 0:
            return {"id": m.id, "status": "error", "reason": f"scratch copy not first on the path: {out}",
                    "seconds": time.perf_counter() - t0}
        if m.file.startswith("derive/") and m.file != "derive/effects/effects.py":
            rc, out = run([python, "-m", "derive", "--out", str(scratch / "generated")], scratch, env,
                          TIMEOUT_S)
            if rc != 0:
                return {"id": m.id, "status": "killed", "by": "python -m derive (its own checks)",
                        "output": out, "seconds": time.perf_counter() - t0}
        if m.file.startswith(BUILT_AT_INSTALL):
            # the scratch's extensions built in place from its (re-derived, mutated) sources
            rc, out = run([python, "setup.py", "-q", "build_ext", "--inplace", "--force"], scratch, env,
                          TIMEOUT_S)
            if rc != 0:
                return {"id": m.id, "status": "error", "reason": f"the scratch's build failed: {out}",
                        "seconds": time.perf_counter() - t0}
        rc, out = run([python, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", *m.tests],
                      scratch, env, TIMEOUT_S)
        status = "survived" if rc == 0 else "killed"
        return {"id": m.id, "status": status, "by": " ".join(m.tests) if rc else None,
                "timeout": rc == -1, "output": out, "seconds": time.perf_counter() - t0}
    finally:
        if keep:
            print(f"  kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="tools/mutation.py", description=__doc__.split("\n\n")[0])
    p.add_argument("--only", nargs="*", help="mutation ids to run (default: all)")
    p.add_argument("--list", action="store_true", help="list the mutations and exit")
    p.add_argument("--check", action="store_true",
                   help="check that each mutation's old text is found exactly once, run nothing")
    p.add_argument("--json", type=Path, default=ROOT / "out" / "mutation.json")
    p.add_argument("--keep", action="store_true", help="keep the scratch copies")
    args = p.parse_args(argv)
    ids = [m.id for m in MUTATIONS]
    assert len(set(ids)) == len(ids), "duplicate mutation ids"
    chosen = [m for m in MUTATIONS if not args.only or m.id in args.only]
    if args.list:
        for m in chosen:
            print(f"{m.id:28s} {m.file:38s} {m.description}")
        return 0
    if args.check:
        stale = [(m, (ROOT / m.file).read_text().count(m.old) if (ROOT / m.file).exists() else 0)
                 for m in chosen]
        stale = [(m, n) for m, n in stale if n != 1]
        for m, n in stale:
            print(f"  ERROR    {m.id}: old text found {n} times in {m.file}")
        print(f"{len(chosen) - len(stale)}/{len(chosen)} mutations apply")
        return 1 if stale else 0
    python = sys.executable
    t0 = time.perf_counter()
    results = []
    for k, m in enumerate(chosen, 1):
        r = apply_one(m, python, args.keep)
        r.update(file=m.file, description=m.description, tests=list(m.tests))
        results.append(r)
        print(f"[{k:2d}/{len(chosen)}] {r['status']:8s} {m.id:28s} {r['seconds']:6.1f} s  {m.description}",
              flush=True)
    killed = [r for r in results if r["status"] == "killed"]
    survived = [r for r in results if r["status"] == "survived"]
    errors = [r for r in results if r["status"] == "error"]
    applied = len(killed) + len(survived)
    total = time.perf_counter() - t0
    print(f"\nmutation score: {len(killed)}/{applied} killed"
          f" ({100.0 * len(killed) / max(applied, 1):.0f} %), {len(errors)} error(s), {total:.0f} s")
    for r in survived:
        print(f"  SURVIVED {r['id']}: {r['description']} ({r['file']})")
    for r in errors:
        print(f"  ERROR    {r['id']}: {r['reason']}")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"killed": len(killed), "applied": applied, "errors": len(errors),
                                     "seconds": total, "results": results}, indent=1))
    print(f"report: {args.json}")
    return 0 if not survived and not errors else 1


if __name__ == "__main__":
    sys.exit(main())
