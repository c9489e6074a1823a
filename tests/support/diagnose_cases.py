"""The hidden-effect cases of tests/diagnose/test_effects.py, shared with
tools/measure/diagnose_verdict.py: which effects are hidden, alone, in pairs and in threes,
the session hiding them, and whether a report named them all."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tests.support import diagnose_sessions as D

PARAMETERLESS = ("wrist_clamp", "large_deflection")
SINGLE = ["distributed_load", "wrist_clamp", "tip_angle_bias", "stiffness_scale", "port_compliance",
          "large_deflection"]
PAIRS = [("distributed_load", "tip_angle_bias"), ("stiffness_scale", "port_compliance"),
         ("large_deflection", "tip_angle_bias")]
#: the issue's case: three hidden at once, named only with --max-effects 3 before
THREES = [("tip_angle_bias", "stiffness_scale", "port_compliance")]


def session_with(effects: tuple[str, ...], seed: int):
    """A random session hiding ``effects``, each at 2.5-4 noise sigmas on the tip."""
    rng = np.random.default_rng(seed)
    cfg = D.random_config(seed)
    values = {}
    for name in effects:  # loads first: a parameterless effect is sized by the force range
        if name in PARAMETERLESS:
            cfg = D.load_for(cfg, name, rng.uniform(2.5, 4.0))
            values[name] = None
    for name in effects:
        if name not in PARAMETERLESS:
            values[name] = D.calibrate(cfg, name, rng.uniform(2.5, 4.0))
    return replace(cfg, effects=values)


def named_all(rep, hidden) -> bool:
    """Every hidden effect is named; the only other name may be large_deflection (the truth
    is an elastica: the loads a clamp needs to show make its departure visible, so it may
    come in before the last hidden effect)."""
    named = set(rep.named_effects)
    return set(hidden) <= named and named - set(hidden) <= {"large_deflection"}
