"""Golden vectors of the planar artifacts: plausible inputs by name, at bent poses, and the
reference outputs of every function (derive/codegen/golden.py).
"""

from __future__ import annotations

import math
import random

from ..codegen.golden import reference
from . import identities

POINTS = 8


def _inputs(spec, rng: random.Random, pose: dict) -> list[list[float]]:
    """Plausible inputs by name (bent poses for the pipeline; SI units)."""
    wrist = [float(pose[s]) for _, s in identities.INPUTS[:3]]
    tip = [float(pose[s]) for _, s in identities.INPUTS[3:]]
    length = float(pose[identities.beam.L])
    out = []
    for name, syms in spec.inputs:
        width = len(syms)
        if name == "wrist_pose":
            v = wrist
        elif name == "tip_pose":
            v = tip
        elif name == "length":
            v = [length]
        elif name == "wrist_position":
            v = wrist[:2]
        elif name == "port_position":  # on the chord, between 0.2 L and 0.8 L from the wrist
            f = rng.uniform(0.2, 0.8)
            v = [wrist[0] + f * (tip[0] - wrist[0]), wrist[1] + f * (tip[1] - wrist[1])]
        elif name in ("port_arc_length", "x_m"):
            v = [rng.uniform(0.2, 0.8) * length]
        elif name in ("force_over_ei", "port_force_over_ei"):
            v = [rng.choice([-1, 1]) * rng.uniform(0.5, 8.0)]
        elif name in ("j_true", "j_est"):
            v = [1 + rng.gauss(0, 0.3), rng.gauss(0, 0.3), rng.gauss(0, 0.3), 1 + rng.gauss(0, 0.3)]
        elif name == "tip_force":
            v = [rng.uniform(-1, 1), rng.uniform(-1, 1)]
        elif name == "ei":
            v = [rng.uniform(0.8, 1.5)]
        elif name == "params":  # q N/m, beta rad, kappa, 1/k m/N[, d m, epsilon] (derive/effects/effects.py)
            v = [rng.uniform(0, 20), rng.uniform(-0.02, 0.02), rng.uniform(0.7, 1.3),
                 rng.uniform(0, 1e-3)]
            if width >= 6:  # the catalogue's sensor effects: d m, epsilon
                v += [rng.uniform(0, 0.02), rng.uniform(-0.05, 0.05)]
            v += [0.0] * (width - len(v))  # user effects (derive/effects/user_effects.py): neutral
        elif name == "wrist_wrench":  # fx, fy (N), mz (N m): derive/wrench/wrench.py
            v = [rng.uniform(-2, 2), rng.uniform(-2, 2), 0.0]
        elif name == "weights":  # 1/sd^2 of the fused sensor axes (derive/wrench/fusion.py)
            v = [1e6, 1e6, 1e5, 1e6, 1e6, 1e5, 1e4, 1e4, 1e4, 1e6, 1e6]
        elif name == "start":  # the fused state (x_w, y_w, phi, a, F_p/EI[, F_t/EI clamped])
            v = [wrist[0], wrist[1], math.atan2(tip[1] - wrist[1], tip[0] - wrist[0]),
                 0.5 * length, 1.0] + [0.5] * (width - 5)
        else:
            raise KeyError(f"golden: no input generator for {spec.name}.{name}")
        if len(v) != width:
            raise ValueError(f"golden: {spec.name}.{name} has width {width}, generator gave {len(v)}")
        out.append([float(x) for x in v])
    return out


def vectors(specs, funcs, seed: int = 5) -> dict:
    """{function name: {"reference", "inputs": [point][input][k], "outputs": [point][k]}}."""
    out = {}
    for spec, func in zip(specs, funcs):
        rng = random.Random(f"{seed}:{spec.name}")
        poses = identities.bent_points(POINTS, seed=seed)
        rows_in, rows_out, ref = [], [], ""
        for pose in poses:
            ins = _inputs(spec, rng, pose)
            vals, ref = reference(spec, func, ins)
            rows_in.append(ins)
            rows_out.append(vals)
        out[spec.name] = {"reference": ref, "input_names": [n for n, _ in spec.inputs],
                          "output_names": list(spec.outputs), "inputs": rows_in, "outputs": rows_out}
    return out
