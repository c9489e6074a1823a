"""The wrench artifact (generated/wrench): the wrist wrench and the fusion of sensors
(derive/wrench/fusion.py) on the planar writer, with the pinned SIMD kernel
(derive/wrench/simd.py) and the wrench's own facts (derive/wrench/wrench.py); the 3-D pinned
inversion (derive/wrench/threed.py) with its kernel (derive/wrench/simd3d.py)."""

from __future__ import annotations

from ..codegen.spec import STAMP
from ..planar.artifact import planar
from . import fusion, wrench
from . import simd as wrench_simd
from . import simd3d as wrench_simd3d
from . import threed as wrench3d


def _model_meta() -> dict:
    return {"reasons": wrench.REASONS, "newton_tol": wrench.NEWTON_TOL,
            "fusion_state": list(fusion.STATE), "fusion_axes": list(fusion.AXES),
            "fusion_derived": list(fusion.DERIVED), "fusion_steps": fusion.FUSE_STEPS,
            "fusion_clamped_state": list(fusion.CLAMPED_STATE),
            "fusion_clamped_derived": list(fusion.CLAMPED_DERIVED),
            "pinned_kernel": wrench_simd.manifest_entry(),
            "pinned_kernel_3d": wrench_simd3d.manifest_entry()}


def _facts() -> list[str]:
    return wrench.check() + wrench3d.check()


def _files() -> dict[str, str]:
    return {**wrench_simd.files(STAMP), **wrench_simd3d.files(STAMP)}


WRENCH = planar("wrench", "flexjac_wrench_", specs=fusion.specs, extra_facts=_facts,
                extra_files=_files, model_meta=_model_meta)
