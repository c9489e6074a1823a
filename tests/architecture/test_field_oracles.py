"""Every field of every public result type is checked against an oracle somewhere in the suite.

The user promise behind it: a number flexjac returns is right, not only present.  ORACLES names,
for each field (dataclass field or public property) of each public result type, the test that
asserts it against something independent of the code that computes it: a forward model, finite
differences, a closed form, a hand-computed value, the reference model
(tests/support/reference3d.py) or the truth simulator (src/flexjac_truth, which never imports
the model).  This test fails when

- a public result type has a field without an entry (a new field needs its check),
- an entry names a field that no longer exists,
- the named test is not defined in the named file (read by AST, nothing is imported or run),
- the named test's source (with the helpers of its own file that it calls) never mentions the
  field's name.

The public result types: the dataclasses among the names of ``flexjac._SOURCES`` and of the
``__all__`` of flexjac.effects, flexjac.diagnose and flexjac.dataset, plus EXTRA (results that a
public call returns without a public name), minus INPUTS (dataclasses the caller builds).
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import importlib
import inspect
import re
from pathlib import Path

import flexjac

ROOT = Path(__file__).resolve().parents[2]

#: Dataclasses a public call returns whose class has no public name.
EXTRA = {"ElasticaPrediction": "flexjac.effects.elastica"}  # EffectModel.predict for large_deflection
#: Public dataclasses that are inputs, not results: nothing to check against an oracle.
INPUTS = {"SensorNoise": "the standard deviations the caller passes to fuse"}

_P = "tests/planar/test_field_oracles.py::"
_T = "tests/threed/test_field_oracles_3d.py::"
_W = "tests/wrench/test_field_oracles.py::"
_WR = "tests/wrench/test_wrench.py::test_wrench_inversion_recovers_a_loads_and_tip_pose_exactly"
_FU = "tests/wrench/test_fusion.py::"
_W3 = "tests/wrench/test_wrench3d.py::"
_EL = "tests/effects/test_elastica.py::"
_EF = "tests/effects/test_field_oracles_effects.py::"
_D = "tests/dataset/test_field_oracles_dataset.py::"
_DG = "tests/diagnose/test_report_fields.py::test_diagnosis_report_fields_against_the_session_and_by_hand"


def _all(type_name: str, test: str, names: str) -> dict[str, str]:
    return {f"{type_name}.{n}": test for n in names.split()}


#: {Type.field: "path::test"}: where the field is asserted against its oracle.
ORACLES: dict[str, str] = {
    # the paper's model: the reference model in the x-y plane, eqs. 1-2 and 10 by hand
    **_all("ForwardResult", _P + "test_forward_fields_equal_the_reference_model",
           "tip_pose wrist_angle port_arc_length port_force_over_ei valid reason"),
    **_all("Estimate", _P + "test_estimate_fields_equal_the_reference_model",
           "port_arc_length port_force_over_ei port_deflection port_position chord_angle "
           "slope_difference path_code valid reason"),
    **_all("FlexionInfo", _P + "test_flexion_info_fields_name_the_path_and_the_port",
           "path_code valid port_position estimate path reason"),
    **_all("RayIntersection", _P + "test_ray_intersection_fields_by_hand",
           "port_position residual_rms angular_spread condition_number n_rays valid reason"),
    # 3-D: the independent reference model, numpy's eigenvalues, a hand-rolled tip sensor
    **_all("ForwardResult3D", _T + "test_forward_3d_fields_equal_the_reference_model",
           "wrist_pose tip_pose port_arc_length port_position port_force_over_ei tip_force_over_ei"),
    **_all("Estimate3D", _T + "test_estimate_3d_fields_equal_the_reference_model",
           "port_arc_length port_force_over_ei port_position plane_normal chord_direction "
           "in_plane_normal plane_definition slope_difference port_deflection path_code valid"),
    "Estimate3D.plane_residual": _T + "test_estimate_3d_twist_and_plane_residual_of_a_hand_made_pose",
    "Estimate3D.twist": _T + "test_estimate_3d_twist_and_plane_residual_of_a_hand_made_pose",
    **_all("FlexionInfo3D", _T + "test_flexion_info_3d_fields_are_the_path_and_the_estimate",
           "path_code valid estimate reasons"),
    # the wrench: the forward model's configurations and the statics of eq. (1), a cantilever
    **_all("WrenchEstimate", _WR, "port_arc_length port_force_over_ei port_force tip_pose "
           "tip_force tip_force_axial wrist_angle_residual jacobian"),
    **_all("WrenchEstimate", _W + "test_pinned_wrench_estimate_fields_against_the_forward_model",
           "model chord_angle port_deflection tip_force_over_ei clamp_moment valid reason"),
    # the 3-D wrench: the independent reference model's statics and central differences
    **_all("WrenchEstimate3D", _W3 + "test_reference_model_recovered_at_any_load",
           "model port_arc_length port_force_over_ei port_force port_deflection tip_pose tip_force "
           "tip_force_axial in_plane_normal plane_normal wrist_moment wrist_tangent_residual valid "
           "reason"),
    "WrenchEstimate3D.jacobian": _W3 + "test_jacobian_equals_central_differences_of_the_reference",
    # fusion: noise-free forward data (exact) and a Monte Carlo of the noise (the covariances)
    **_all("FusedEstimate", _FU + "test_fused_estimate_is_exact_on_noise_free_data",
           "jacobian tip_pose port_position port_force_over_ei determined sensors"),
    "FusedEstimate.jacobian_covariance": _FU + "test_covariance_matches_a_monte_carlo_of_the_noise",
    **_all("FusedEstimate", _FU + "test_clamped_fusion_is_exact_on_noise_free_data", "port_force model"),
    "FusedEstimate.reason": _FU + "test_a_subset_that_cannot_determine_the_model_is_flagged",
    **_all("FusedEstimate", _W + "test_fused_state_and_standard_deviations_against_a_monte_carlo",
           "state covariance port_position_sd tip_pose_sd port_force_sd derived_covariance chi2 "
           "port_arc_length"),
    # the elastica: the truth simulator, the linear beam at small loads
    **_all("ElasticaPrediction", _EL + "test_large_loads_match_the_truth_simulator",
           "tip_pose port_arc_length"),
    "ElasticaPrediction.port_force_over_ei": _EL + "test_small_loads_give_the_linear_beam",
    "ElasticaPrediction.converged": _EL + "test_unreachable_rows_are_flagged_not_raised",
    **_all("ElasticaPrediction", _EF + "test_wrist_angle_and_unknowns_against_the_truth_simulator",
           "wrist_angle unknowns"),
    # files: a model.toml and datasets written by hand, key by key and cell by cell
    **_all("ModelToml", _EF + "test_model_toml_fields_are_the_files_keys",
           "name length_m ei_n_m2 effects source user_effects"),
    **_all("Dataset", _D + "test_planar_dataset_fields_are_the_files_cells",
           "sample split length_m ei_n_m2 noise description path t wrist_wrench x_w y_w theta_w "
           "x_t y_t theta_t x_p y_p fx_t fy_t n_samples"),
    "Dataset.tracker_noise": "tests/planar/test_tracker_noise.py::"
                             "test_the_sidecar_records_the_noise_and_reads_it_back",
    "Dataset3D.tracker_noise": "tests/threed/test_tracker_gates.py::"
                               "test_a_3d_sidecar_declares_the_tracker_noise",
    **_all("Dataset3D", _D + "test_3d_dataset_fields_are_the_files_cells",
           "sample split length_m ei_n_m2 noise description path t wrist_wrench wrist_pose "
           "tip_pose port tip_force n_samples"),
    # diagnose: the session's truth, its file, the residual and its RMS by hand
    **_all("DiagnosisReport", _DG, "named_effects final fitted data train test summary"),
}


def result_types() -> dict[str, type]:
    """The public result types by name (module docstring)."""
    places = [(m, n) for m, names in flexjac._SOURCES.items() for n in names]
    for package in ("flexjac.effects", "flexjac.diagnose", "flexjac.dataset"):
        places += [(package, n) for n in importlib.import_module(package).__all__]
    places += [(m, n) for n, m in EXTRA.items()]
    found = {}
    for module, name in places:
        obj = getattr(importlib.import_module(module), name)
        if inspect.isclass(obj) and dataclasses.is_dataclass(obj) and name not in INPUTS:
            found[name] = obj
    return found


def public_fields(cls: type) -> list[str]:
    """Its dataclass fields shown in its repr (the rest are internal: lazy makers, tables) and
    its public properties."""
    names = [f.name for f in dataclasses.fields(cls) if f.repr and not f.name.startswith("_")]
    names += [k for k, v in inspect.getmembers(cls)
              if isinstance(v, (property, functools.cached_property)) and not k.startswith("_")]
    return names


@functools.cache
def _functions(path: str) -> dict[str, str]:
    """Module-level functions of a test file: name -> source."""
    text = (ROOT / path).read_text()
    return {node.name: ast.get_source_segment(text, node) for node in ast.parse(text).body
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))}


def _source_with_helpers(path: str, test: str) -> str:
    """The test's source and that of the same file's functions it calls by name."""
    functions = _functions(path)
    source = functions[test]
    called = {n.func.id for n in ast.walk(ast.parse(source))
              if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
    return "\n".join([source, *(functions[c] for c in sorted(called & set(functions)))])


def test_the_registry_finds_the_result_types():
    """The introspection is not vacuous: it sees the types the API returns, and the inputs
    it leaves out exist."""
    types = result_types()
    for name in ("Estimate", "ForwardResult3D", "WrenchEstimate", "FusedEstimate", "Dataset3D",
                 "DiagnosisReport", "ElasticaPrediction"):
        assert name in types
    assert "port_arc_length" in public_fields(types["Estimate"])
    assert "valid" in public_fields(types["Estimate"])  # a property
    assert "make_path_code" not in public_fields(types["Estimate"])
    for name in INPUTS:
        assert any(name in names for names in flexjac._SOURCES.values())


def test_every_field_of_every_result_type_has_an_oracle_test():
    """A field without an entry fails (add its check, then the entry); so does an entry whose
    field is gone."""
    fields = {f"{name}.{f}" for name, cls in result_types().items() for f in public_fields(cls)}
    missing = sorted(fields - set(ORACLES))
    stale = sorted(set(ORACLES) - fields)
    assert not missing, f"fields with no oracle test named in ORACLES: {missing}"
    assert not stale, f"ORACLES names fields that do not exist: {stale}"


def test_each_named_test_exists_and_mentions_its_field():
    """The test is defined in its file (AST), and its source or its own helpers name the field."""
    problems = []
    for key, where in sorted(ORACLES.items()):
        path, _, test = where.partition("::")
        if not (ROOT / path).is_file() or test not in _functions(path):
            problems.append(f"{key}: {where} is not a test defined in that file")
            continue
        field = key.split(".", 1)[1]
        if not re.search(rf"\b{re.escape(field)}\b", _source_with_helpers(path, test)):
            problems.append(f"{key}: {where} never mentions {field!r}")
    assert not problems, "\n".join(problems)
