"""The planar artifacts' description (derive/codegen/artifact.py writes it): the paper's model
(generated/paper) and, with other functions, the catalogue, the wrench and each model.toml's.

Their C has the derivatives casadi.external needs (fwd1_, adj1_) of the functions users
differentiate, but for the parametric catalogue: load_model compiles it on first use, and its
derivatives would triple that C (CasADi users of a catalogue model differentiate
casadi_function).  Only the paper's model has the SIMD loop (derive/planar/simd.py) and the
appendix report (docs/appendix-check.md).
"""

from __future__ import annotations

import functools
from collections.abc import Callable

from ..codegen.artifact import CASADI_API_SOURCE, Artifact, Built
from ..codegen.spec import STAMP
from . import c_api, decisions, forward

#: Functions users differentiate: their first forward and reverse derivatives go into the C
#: too, as fwd1_<symbol> and adj1_<symbol>, the names casadi.external looks up.
DIFFERENTIATED = ("estimate", "flexion_jacobian", "forward_port_force", "lever_jacobian")
APPENDIX_FACT = "appendix corrected reading agrees with the derivation (docs/appendix-check.md)"


@functools.lru_cache(maxsize=1)
def _facts() -> tuple[str, ...]:
    """Every symbolic fact of the planar derivation, each checked with an explicit raise (once
    per process: every planar artifact shares them)."""
    from ..effects import effects
    from . import beam, decisions, forward, inversion, jacobian

    return tuple(beam.check() + inversion.check() + forward.check() + effects.check()
                 + jacobian.check() + decisions.check())


def facts_checked() -> list[str]:
    return list(_facts())


def _catalogue() -> list:
    from . import functions

    return functions.catalogue()


def _golden(specs, funcs) -> dict:
    from . import golden

    return golden.vectors(specs, funcs)


def _named_api(specs, funcs, prefix):
    from . import casadi_api

    return casadi_api.build(specs, funcs, prefix)


def _named_api_source(specs, funcs, prefix, stamp, api_funcs) -> str:
    from . import casadi_api

    return casadi_api.source(specs, funcs, prefix, stamp, api_funcs)


def _batch(out):
    from . import simd

    return simd.write(out)


def _report(folder) -> list[str]:
    from . import appendix

    appendix.write_report(folder / "appendix-check.md")
    return [APPENDIX_FACT]


def planar(name: str = "paper", prefix: str = "flexjac_", specs: Callable[[], list] = _catalogue, *,
           batch: bool = False, report: bool = False,
           differentiated: tuple[str, ...] = DIFFERENTIATED, extra_facts: Callable[[], list[str]] = list,
           extra_files: Callable[[], dict[str, str]] | None = None,
           model_meta: Callable[[], dict] = dict, model_extra: bytes = b"") -> Artifact:
    """A planar artifact: the paper's decisions and C API (where the functions have a
    pipeline), the named CasADi functions, the planar golden inputs.  ``batch``: with the
    SIMD loop; ``report``: with the appendix report."""

    def before_files(b: Built) -> dict:
        return {"casadi_api": {"source": CASADI_API_SOURCE, "functions": b.api_entries},
                "golden": "golden.json"}

    def last(b: Built) -> dict:
        out = {"batch": b.batch_entry} if b.batch_entry is not None else {}
        if c_api.has_pipeline(b.specs):
            out["c_api"] = c_api.manifest_entry(prefix)
        return out

    return Artifact(
        name=name, prefix=prefix, specs=specs,
        facts=lambda: facts_checked() + list(extra_facts()),
        decisions=decisions, golden=_golden, before_files=before_files, last=last,
        differentiated=differentiated,
        named_api=_named_api, named_api_source=_named_api_source,
        c_api=lambda s: c_api.files(STAMP, prefix, s),
        batch=_batch if batch else None, extra_files=extra_files,
        report=_report if report else None,
        newton_steps=forward.NEWTON_STEPS, model_extra=model_extra, model_meta=model_meta)


#: The paper's model (generated/paper).
PAPER = planar(batch=True, report=True)
